/* A scene in memory: set-up (kernel, c0, lattice, domain, travel direction),
 * one evaluation of the rates, one step, and the statistics of a state
 * (what a state holds, copied out: sim_read.c). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "eos.h"
#include "lsph/hydrostatic.h"
#include "lsph/reach.h"
#include "plasticity.h"
#include "state.h"

#define MAX_GRID_CELLS ((size_t)1 << 27)

/* The fluid's arrays, from the table of fluid_fields.h: every field, and
 * the elasto-plastic model's only for it (NULL otherwise). */
static void fluid_free(sph_fluid_state *f) {
#define FREE_SCALAR(type, name, n_, model, kept, ck, col, units, desc) free(f->name);
#define FREE_VECTOR(type, name, n_, model, kept, ck, col, units, desc)                          \
  for (int k = 0; k < n_; k++) free(f->name[k]);
  SPH_FLUID_SCALARS(FREE_SCALAR)
  SPH_FLUID_VECTORS(FREE_VECTOR)
#undef FREE_SCALAR
#undef FREE_VECTOR
  memset(f, 0, sizeof *f);
}

static int fluid_alloc(sph_fluid_state *f, size_t n, int plastic) {
  memset(f, 0, sizeof *f);
  f->n = n;
  const size_t cap = n ? n : 1;
  int bad = 0;
#define ALLOC_SCALAR(type, name, n_, model, kept, ck, col, units, desc)                         \
  if ((model == SPH_ALL || plastic) && !(f->name = calloc(cap, sizeof(type)))) bad = 1;
#define ALLOC_VECTOR(type, name, n_, model, kept, ck, col, units, desc)                         \
  for (int k = 0; k < n_ && (model == SPH_ALL || plastic); k++)                                 \
    if (!(f->name[k] = calloc(cap, sizeof(type)))) bad = 1;
  SPH_FLUID_SCALARS(ALLOC_SCALAR)
  SPH_FLUID_VECTORS(ALLOC_VECTOR)
#undef ALLOC_SCALAR
#undef ALLOC_VECTOR
  if (bad) fluid_free(f);
  return bad ? -1 : 0;
}

static void boundary_free(sph_boundary_state *b) {
#define FREE_B(type, name, written) free(b->name);
  SPH_BOUNDARY_ARRAYS(FREE_B)
#undef FREE_B
  memset(b, 0, sizeof *b);
}

static int boundary_alloc(sph_boundary_state *b, size_t n) {
  memset(b, 0, sizeof *b);
  b->n = n;
  size_t m = n ? n : 1;
  int bad = 0;
#define ALLOC_B(type, name, written)                                                             \
  if (!(b->name = calloc(m, sizeof(type)))) bad = 1;
  SPH_BOUNDARY_ARRAYS(ALLOC_B)
#undef ALLOC_B
  if (bad) boundary_free(b);
  return bad ? -1 : 0;
}

/* The boundary's pointers, from x to the last of tau, are the arrays of
 * SPH_BOUNDARY_ARRAYS: a member added without its row fails to compile. */
#define COUNT_B(type, name, written) +1
_Static_assert(sizeof(sph_boundary_state) - offsetof(sph_boundary_state, x) ==
                   (0 SPH_BOUNDARY_ARRAYS(COUNT_B)) * sizeof(void *),
               "sph_boundary_state: an array not in SPH_BOUNDARY_ARRAYS");
#undef COUNT_B

/* The bytes of the sim's heap, from the same tables its arrays are
 * allocated from (fluid_fields.h, SPH_BOUNDARY_ARRAYS, the lists' and the
 * grid's tables in pairs.c and cells.c): docs/performance.md, "Memory". */
size_t lsph_sim_memory(const lsph_sim *s, int resident) {
  const sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  size_t bytes = sizeof *s + s->nmat * sizeof *s->mat, nf = f->n, nb = b->n;
#define MEM_SCALAR(type, name, n_, model, kept, ck, col, units, desc)                           \
  if (f->name) bytes += nf * sizeof(type);
#define MEM_VECTOR(type, name, n_, model, kept, ck, col, units, desc)                           \
  for (int k = 0; k < n_; k++)                                                                   \
    if (f->name[k]) bytes += nf * sizeof(type);
  SPH_FLUID_SCALARS(MEM_SCALAR)
  SPH_FLUID_VECTORS(MEM_VECTOR)
#undef MEM_SCALAR
#undef MEM_VECTOR
  /* the extrapolated values are written on the active boundary only */
  const size_t nba = resident && s->cells.nbactive < nb ? s->cells.nbactive : nb;
#define MEM_B(type, name, written)                                                               \
  if (b->name) bytes += (written == SPH_BND_ACTIVE ? nba : nb) * sizeof(type);
  SPH_BOUNDARY_ARRAYS(MEM_B)
#undef MEM_B
  /* the reorder's scratch: the boundary's sort writes nb of perm, a
   * reorder nf of both (one element of scratch a double at most) */
  if (resident)
    bytes += (nb > nf ? nb : nf) * sizeof *s->perm + nf * sizeof *s->scratch;
  else
    bytes += (nb + nf + 1) * (sizeof *s->perm + sizeof *s->scratch);
  bytes += sph_cells_bytes(&s->cells, nf) + sph_pairs_bytes(s, resident);
  if (s->terrain) {
    const lsph_heightfield *t = s->terrain;
    bytes += sizeof *t + (size_t)t->elev.nx * (size_t)t->elev.ny * sizeof *t->elev.z;
    bytes += t->np * (sizeof *t->s + sizeof *t->z + (t->x ? sizeof *t->x : 0) +
                      (t->y ? sizeof *t->y : 0));
  }
  return bytes;
}

void lsph_sim_free(lsph_sim *s) {
  if (!s) return;
  fluid_free(&s->f);
  boundary_free(&s->b);
  sph_cells_free(&s->cells);
  sph_pairs_free(&s->pairs);
  lsph_sim_set_terrain(s, NULL);
  free(s->mat);
  free(s->perm);
  free(s->scratch);
  free(s);
}

int sph_cells_bin(lsph_sim *s, lsph_error *e) {
  const sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  return sph_cells_build(&s->cells, &s->lat, f->n, f->x, f->y, f->z, b->n, b->key, b->x,
                         b->y, b->z, MAX_GRID_CELLS, e);
}

int sph_evaluate(lsph_sim *s, int record, lsph_error *e) {
  int rc = sph_pairs_update(s, e);
  if (rc) return rc;
  s->evals_total += (double)s->f.n;
  s->evals_skipped += (double)s->frozen;
  sph_fluid_pressure(s);
  sph_wall_extrapolate(s);
  sph_fluid_gradients(s);
  sph_wall_stress(s);
  sph_fluid_rates(s);
  if (record) sph_wall_obstacle_force(s, s->obstacle_force);
  return LSPH_OK;
}

/* Travel direction at the start: the mean horizontal part of the surface
 * normals of the boundary under the mass (it points downhill); none on
 * flat ground. */
static void initial_direction(lsph_sim *s) {
  const sph_cells *g = &s->cells;
  const sph_boundary_state *b = &s->b;
  double sx = 0, sy = 0;
  size_t cnt = 0;
  for (size_t q = 0; q < g->nbactive; q++) {
    size_t j = g->bactive[q];
    if (b->layer[j] != 0 || b->sumw[j] <= 0) continue;
    if (b->kind[j] != LSPH_BND_TERRAIN && b->nz[j] < 0.5) continue;
    sx += b->nx[j];
    sy += b->ny[j];
    cnt++;
  }
  s->direction[0] = 1.0;
  s->direction[1] = s->direction[2] = 0.0;
  s->direction_fixed = 0;
  if (!cnt) return;
  sx /= (double)cnt;
  sy /= (double)cnt;
  double m = sqrt(sx * sx + sy * sy);
  if (m > 0.0175) { /* about 1 degree */
    s->direction[0] = sx / m;
    s->direction[1] = sy / m;
    s->direction_fixed = 1;
  }
}

/* The scene's and the controls' checks, before anything is allocated. */
static int check_scene(int dim, double dp, const lsph_fluid *fin, const lsph_materials *mat,
                       const lsph_solver_controls *c, lsph_error *e) {
  if (dim != 2 && dim != 3) return lsph_fail(e, LSPH_EDATA, "scene: dim %d is not 2 or 3", dim);
  if (!(dp > 0)) return lsph_fail(e, LSPH_EDATA, "scene: particle spacing %g is not positive", dp);
  if (!fin || !fin->n) return lsph_fail(e, LSPH_EDATA, "scene: no fluid particles");
  if (!mat || !mat->n) return lsph_fail(e, LSPH_EDATA, "scene: no materials");
  for (size_t q = 0; q < mat->n; q++) {
    if (!(mat->m[q].density > 0) || mat->m[q].viscosity < 0 || mat->m[q].cohesion < 0 ||
        !(mat->m[q].friction_angle_deg >= 0 && mat->m[q].friction_angle_deg < 90))
      return lsph_fail(e, LSPH_EDATA,
                       "materials: row %zu (%s) has density %g, viscosity %g, cohesion %g, "
                       "friction angle %g",
                       q, mat->m[q].name, mat->m[q].density, mat->m[q].viscosity,
                       mat->m[q].cohesion, mat->m[q].friction_angle_deg);
  }
  for (size_t i = 0; i < fin->n; i++)
    if (fin->material[i] < 0 || (size_t)fin->material[i] >= mat->n)
      return lsph_fail(e, LSPH_EDATA, "fluid: particle %zu has material %d, not a row of the "
                       "%zu materials", i, fin->material[i], mat->n);
  if (c->integrator != LSPH_INTEGRATOR_PC && c->integrator != LSPH_INTEGRATOR_PEC)
    return lsph_fail(e, LSPH_EUSAGE, "controls: integrator %d is not pc or pec", c->integrator);
  if (!(c->cfl > 0) || !(c->viscous_factor > 0) || !(c->force_factor > 0))
    return lsph_fail(e, LSPH_EUSAGE, "controls: time-step factors must be positive");
  if (c->rheology < LSPH_RHEO_CROSS || c->rheology > LSPH_RHEO_ELASTOPLASTIC)
    return lsph_fail(e, LSPH_EUSAGE, "controls: rheology %d is not cross, bingham, newtonian or "
                     "elastoplastic", c->rheology);
  const int plastic = c->rheology == LSPH_RHEO_ELASTOPLASTIC;
  if (plastic && !(c->poisson_ratio >= 0.0 && c->poisson_ratio < 0.5))
    return lsph_fail(e, LSPH_EUSAGE, "controls: Poisson's ratio %g is not in [0, 0.5)",
                     c->poisson_ratio);
  if (plastic && !(c->shear_modulus >= 0.0 && isfinite(c->shear_modulus)))
    return lsph_fail(e, LSPH_EUSAGE, "controls: shear modulus %g Pa is not >= 0",
                     c->shear_modulus);
  if (plastic && !(c->basal_friction_deg < 90.0))
    return lsph_fail(e, LSPH_EUSAGE, "controls: basal friction angle %g is not below 90 degrees",
                     c->basal_friction_deg);
  if (plastic && c->viscous_form == LSPH_VISCOUS_MORRIS)
    return lsph_fail(e, LSPH_EUSAGE, "controls: the elasto-plastic model takes the stress "
                     "form of the viscous force, not morris");
  return LSPH_OK;
}

/* The sim (*out, also on failure, for the caller to free) with its arrays,
 * the controls, the kernel and the materials' constants. */
static int sim_alloc(int dim, double dp, size_t nb, size_t nf, const lsph_materials *mat,
                     const lsph_solver_controls *c, lsph_sim **out, lsph_error *e) {
  const int plastic = c->rheology == LSPH_RHEO_ELASTOPLASTIC;
  lsph_sim *s = *out = calloc(1, sizeof *s);
  if (!s) return lsph_fail(e, LSPH_ENOMEM, "scene: out of memory");
  s->dim = dim;
  s->dp = dp;
  s->c = *c;
  if (s->c.reorder_every <= 0) s->c.reorder_every = 20;
  s->gravity = c->gravity;
  double hf = c->h_factor > 0 ? c->h_factor : (c->kernel == LSPH_KERNEL_WENDLAND ? 1.5 : 1.3);
  s->c.h_factor = hf;
  sph_kernel_init(&s->k, c->kernel, dim, hf * dp);
  s->nmat = mat->n;
  s->mat = calloc(mat->n, sizeof *s->mat);
  if (!s->mat || fluid_alloc(&s->f, nf, plastic) || boundary_alloc(&s->b, nb) ||
      !(s->perm = calloc(nb + nf + 1, sizeof *s->perm)) ||
      !(s->scratch = calloc(nb + nf + 1, sizeof *s->scratch)))
    return lsph_fail(e, LSPH_ENOMEM, "scene: out of memory for %zu particles", nb + nf);
  for (size_t q = 0; q < mat->n; q++) {
    s->mat[q].rho0 = mat->m[q].density;
    s->mat[q].mu_b = mat->m[q].viscosity;
    s->mat[q].cohesion = mat->m[q].cohesion;
    s->mat[q].tan_phi = tan(mat->m[q].friction_angle_deg * M_PI / 180.0);
    s->mat[q].tan_psi = plastic ? tan(mat->m[q].dilatancy_angle_deg * M_PI / 180.0) : 0.0;
    s->mat[q].dilatancy_limit = mat->m[q].dilatancy_limit;
    /* rheology.h: with mu_B = 0 only plain Bingham's tau_y / gdot is not 0;
     * the elasto-plastic stress is never 0 under load */
    if (s->mat[q].mu_b > 0 || plastic ||
        (c->rheology == LSPH_RHEO_BINGHAM && (s->mat[q].cohesion > 0 || s->mat[q].tan_phi > 0)))
      s->viscous = 1;
    double phib = c->basal_friction_deg >= 0 ? c->basal_friction_deg
                                             : mat->m[q].friction_angle_deg;
    s->mat[q].tan_phi_basal = tan(phib * M_PI / 180.0);
  }
  s->plastic = plastic;
  return LSPH_OK;
}

/* The scene's extent: the fluid's box and height range, the boundary's
 * box; a non-finite position is refused. */
typedef struct scene_box {
  double lo[3], hi[3];   /* the fluid */
  double blo[3], bhi[3]; /* the boundary */
  double fz0, fz1;       /* the fluid's lowest and highest z */
} scene_box;

static int scene_extent(int dim, const lsph_boundary *bin, const lsph_fluid *fin, scene_box *x,
                        lsph_error *e) {
  size_t nb = bin ? bin->n : 0, nf = fin->n;
  x->fz0 = INFINITY, x->fz1 = -INFINITY;
  for (int a = 0; a < 3; a++) x->lo[a] = x->blo[a] = INFINITY, x->hi[a] = x->bhi[a] = -INFINITY;
  for (size_t i = 0; i < nf; i++) {
    double p[3] = {fin->x[i], dim == 2 ? 0.0 : fin->y[i], fin->z[i]};
    for (int a = 0; a < 3; a++) {
      if (!isfinite(p[a]))
        return lsph_fail(e, LSPH_EDATA, "fluid: particle %zu has a non-finite position", i);
      if (p[a] < x->lo[a]) x->lo[a] = p[a];
      if (p[a] > x->hi[a]) x->hi[a] = p[a];
    }
    if (fin->z[i] < x->fz0) x->fz0 = fin->z[i];
    if (fin->z[i] > x->fz1) x->fz1 = fin->z[i];
  }
  for (size_t i = 0; i < nb; i++) {
    double p[3] = {bin->x[i], dim == 2 ? 0.0 : bin->y[i], bin->z[i]};
    for (int a = 0; a < 3; a++) {
      if (!isfinite(p[a]))
        return lsph_fail(e, LSPH_EDATA, "boundary: particle %zu has a non-finite position", i);
      if (p[a] < x->blo[a]) x->blo[a] = p[a];
      if (p[a] > x->bhi[a]) x->bhi[a] = p[a];
    }
  }
  return LSPH_OK;
}

/* c0 from the mass's thickness and its fall height to the lowest terrain
 * within its reach (h_max, fall_height.c), and the elasto-plastic moduli
 * and damping that follow from it. */
static int sound_speed(lsph_sim *s, const lsph_boundary *bin, const lsph_fluid *fin,
                       const lsph_materials *mat, const scene_box *x, lsph_error *e) {
  const lsph_solver_controls *c = &s->c;
  const int plastic = s->plastic;
  double thick = x->fz1 - x->fz0 + s->dp, fall = lsph_fall_height(s->dim, bin, fin, mat);
  s->c0 = lsph_sound_speed_sized(thick, fall, c->h_max, c->c0, c->c0_beta, s->gravity, &s->h_max);
  if (!(s->c0 > 0))
    return lsph_fail(e, LSPH_EUSAGE, "controls: speed of sound %g is not positive", s->c0);
  /* G from the given modulus or from the EOS's bulk modulus K = rho0 c0^2
   * and Poisson's ratio (plasticity.h) */
  for (size_t q = 0; q < s->nmat; q++) {
    double nu = c->poisson_ratio, K = s->mat[q].rho0 * s->c0 * s->c0;
    s->mat[q].shear_modulus = !plastic               ? 0.0
                              : c->shear_modulus > 0 ? c->shear_modulus
                                                     : 1.5 * (1.0 - 2.0 * nu) / (1.0 + nu) * K;
    /* the damping viscosity: Morris's form with nu_d = a h c0 / 8, the
     * shear viscosity Monaghan's artificial viscosity of alpha = a has */
    s->mat[q].mu_damping = plastic ? c->ep_damping * s->mat[q].rho0 * s->k.h * s->c0 / 8.0 : 0.0;
    s->mat[q].bulk_modulus = plastic ? K : 0.0;
  }
  return LSPH_OK;
}

/* The cell lattice over boundary and fluid, and the domain the guards keep
 * the fluid in (none without a boundary). */
static int lattice_domain(lsph_sim *s, size_t nb, const scene_box *x, lsph_error *e) {
  double llo[3], lhi[3];
  for (int a = 0; a < 3; a++) {
    llo[a] = nb && x->blo[a] < x->lo[a] ? x->blo[a] : x->lo[a];
    lhi[a] = nb && x->bhi[a] > x->hi[a] ? x->bhi[a] : x->hi[a];
  }
  sph_lattice_init(&s->lat, s->dim, s->k.support + SPH_PAIRS_SKIN * s->k.h, llo, lhi);
  if (!nb) return LSPH_OK;
  double cells = 1;
  for (int a = 0; a < 3; a++) cells *= (double)s->lat.n[a];
  if (cells > 9e18)
    return lsph_fail(e, LSPH_EDATA, "boundary: extent too large for the cell lattice");
  s->has_domain = 1;
  for (int a = 0; a < 3; a++) {
    s->dom_lo[a] = x->blo[a] - 2.0 * s->k.support;
    s->dom_hi[a] = x->bhi[a] + 2.0 * s->k.support;
  }
  s->dom_lo[2] = x->blo[2] - s->k.support;
  if (s->dim == 2) s->dom_lo[1] = -1.0, s->dom_hi[1] = 1.0;
  return LSPH_OK;
}

/* The boundary, sorted by lattice cell, with unit normals. */
static int load_boundary(lsph_sim *s, const lsph_boundary *bin, lsph_error *e) {
  sph_boundary_state *b = &s->b;
  const size_t nb = bin ? bin->n : 0;
  const int dim = s->dim;
  const double dp = s->dp;
  if (!nb) return LSPH_OK;
  if (sph_lattice_sort(&s->lat, nb, bin->x, bin->y, bin->z, b->key, s->perm))
    return lsph_fail(e, LSPH_ENOMEM, "boundary: out of memory");
  for (size_t k = 0; k < nb; k++) {
    size_t i = s->perm[k];
    b->x[k] = bin->x[i];
    b->y[k] = dim == 2 ? 0.0 : bin->y[i];
    b->z[k] = bin->z[i];
    double nn = sqrt(bin->nx[i] * bin->nx[i] + bin->ny[i] * bin->ny[i] + bin->nz[i] * bin->nz[i]);
    if (!(nn > 0)) nn = 1;
    b->nx[k] = bin->nx[i] / nn;
    b->ny[k] = bin->ny[i] / nn;
    b->nz[k] = bin->nz[i] / nn;
    b->vol[k] = bin->volume[i] > 0 ? bin->volume[i] : (dim == 2 ? dp * dp : dp * dp * dp);
    b->kind[k] = bin->kind[i];
    b->friction[k] = bin->friction[i];
    b->layer[k] = bin->layer[i];
    b->rho0[k] = s->mat[0].rho0;
    b->rho[k] = s->mat[0].rho0;
  }
  return LSPH_OK;
}

/* The fluid in the file's order; the density follows the file's pressure
 * through this run's EOS when a pressure is given. Then the initial centre
 * of mass. */
static void load_fluid(lsph_sim *s, const lsph_fluid *fin) {
  sph_fluid_state *f = &s->f;
  const size_t nf = fin->n;
  const int dim = s->dim;
  const double dp = s->dp;
  int has_p = 0;
  for (size_t i = 0; i < nf; i++)
    if (fin->p[i] != 0.0) has_p = 1;
  for (size_t i = 0; i < nf; i++) {
    f->x[i] = fin->x[i];
    f->y[i] = dim == 2 ? 0.0 : fin->y[i];
    f->z[i] = fin->z[i];
    f->vx[i] = fin->vx[i];
    f->vy[i] = dim == 2 ? 0.0 : fin->vy[i];
    f->vz[i] = fin->vz[i];
    f->mat[i] = fin->material[i];
    double rho0 = s->mat[f->mat[i]].rho0;
    f->m[i] = fin->m[i] > 0 ? fin->m[i] : rho0 * (dim == 2 ? dp * dp : dp * dp * dp);
    if (has_p)
      f->rho[i] = sph_eos_density(fin->p[i] > 0 ? fin->p[i] : 0.0, rho0, s->c0);
    else
      f->rho[i] = fin->rho[i] > 0 ? fin->rho[i] : rho0;
    f->id[i] = (int64_t)i;
  }
  double mt = 0;
  s->com0[0] = s->com0[1] = s->com0[2] = 0;
  for (size_t i = 0; i < nf; i++) {
    mt += f->m[i];
    s->com0[0] += f->m[i] * f->x[i];
    s->com0[1] += f->m[i] * f->y[i];
    s->com0[2] += f->m[i] * f->z[i];
  }
  for (int a = 0; a < 3; a++) s->com0[a] /= mt;
}

/* Checks, allocation, the scene's extent, c0, the lattice and domain, the
 * boundary and the fluid, then the first evaluation; one cleanup. */
int lsph_sim_create(int dim, double dp, const lsph_boundary *bin, const lsph_fluid *fin,
                    const lsph_materials *mat, const lsph_solver_controls *c,
                    lsph_sim **out, lsph_error *e) {
  *out = NULL;
  int rc = check_scene(dim, dp, fin, mat, c, e);
  if (rc) return rc;
  const size_t nb = bin ? bin->n : 0;
  lsph_sim *s = NULL;
  scene_box x;
  if (!(rc = sim_alloc(dim, dp, nb, fin->n, mat, c, &s, e)) &&
      !(rc = scene_extent(dim, bin, fin, &x, e)) &&
      !(rc = sound_speed(s, bin, fin, mat, &x, e)) && !(rc = lattice_domain(s, nb, &x, e)) &&
      !(rc = load_boundary(s, bin, e))) {
    load_fluid(s, fin);
    rc = sph_guard_finite(s, NULL, e);
    if (!rc) rc = sph_evaluate(s, 1, e);
  }
  if (rc) {
    lsph_sim_free(s);
    return rc;
  }
  initial_direction(s);
  s->evaluated = 0;
  *out = s;
  return LSPH_OK;
}

/* Make sure the current state has its rates (evaluated, or those of the
 * last step's mid-point with the pec integrator) and passes the guards, and
 * take the next time step from them. */
static int prepare(lsph_sim *s, lsph_error *e) {
  if (s->evaluated) return LSPH_OK;
  int rc = sph_guard_finite(s, NULL, e);
  if (rc) return rc;
  if (s->steps % s->c.reorder_every == 0) {
    rc = sph_cells_bin(s, e);
    if (rc) return rc;
    sph_reorder(s);
  }
  if (!s->lagged) {
    rc = sph_evaluate(s, 1, e);
    if (rc) return rc;
  }
  rc = sph_guard_state(s, e);
  if (rc) return rc;
  s->dt = sph_time_step(s, &s->dt_limit);
  if (!(s->dt > 0) || !isfinite(s->dt))
    return lsph_fail(e, LSPH_EBLOWUP, "blow-up at step %ld, t = %.6g s: time step %g", s->steps,
                     s->time, s->dt);
  rc = sph_guard_time_step(s, e);
  if (rc) return rc;
  rc = sph_guard_pairing(s, e);
  if (rc) return rc;
  s->evaluated = 1;
  return LSPH_OK;
}

int lsph_sim_step(lsph_sim *s, lsph_error *e) {
  int rc = prepare(s, e);
  if (rc) return rc;
  rc = sph_integrate(s, s->dt, e);
  if (rc) return rc;
  sph_rest_update(s);
  return LSPH_OK;
}

int lsph_sim_advance_to(lsph_sim *s, double t, lsph_error *e) {
  while (s->time < t) {
    int rc = lsph_sim_step(s, e);
    if (rc) return rc;
  }
  return LSPH_OK;
}

int lsph_sim_stats_get(lsph_sim *s, lsph_sim_stats *st, lsph_error *e) {
  int rc = prepare(s, e);
  if (rc) return rc;
  const sph_fluid_state *f = &s->f;
  memset(st, 0, sizeof *st);
  st->time = s->time;
  st->dt = s->dt;
  st->dt_limit = s->dt_limit;
  st->steps = s->steps;
  st->h = s->k.h;
  st->c0 = s->c0;
  st->h_max = s->h_max;
  double com[3] = {0, 0, 0}, pmax = -INFINITY, v2max = 0;
  for (size_t i = 0; i < f->n; i++) {
    double m = f->m[i];
    double v2 = f->vx[i] * f->vx[i] + f->vy[i] * f->vy[i] + f->vz[i] * f->vz[i];
    st->kinetic_energy += 0.5 * m * v2;
    if (v2 > v2max) v2max = v2;
    st->mass += m;
    st->momentum[0] += m * f->vx[i];
    st->momentum[1] += m * f->vy[i];
    st->momentum[2] += m * f->vz[i];
    com[0] += m * f->x[i];
    com[1] += m * f->y[i];
    com[2] += m * f->z[i];
    if (f->p[i] > pmax) pmax = f->p[i];
  }
  st->max_speed = sqrt(v2max);
  st->max_pressure = pmax;
  double d[3] = {s->direction[0], s->direction[1], 0.0};
  if (!s->direction_fixed) {
    double dx = com[0] / st->mass - s->com0[0], dy = com[1] / st->mass - s->com0[1];
    double m = sqrt(dx * dx + dy * dy);
    if (m > 1e-6 * s->dp) {
      d[0] = dx / m;
      d[1] = dy / m;
    } else {
      d[0] = 1.0;
      d[1] = 0.0;
    }
  }
  memcpy(st->direction, d, sizeof d);
  double fr = -INFINITY, re = INFINITY;
  for (size_t i = 0; i < f->n; i++) {
    double pr = f->x[i] * d[0] + f->y[i] * d[1];
    if (pr > fr) fr = pr;
    if (pr < re) re = pr;
  }
  double fs = 0, rs = 0;
  size_t fn = 0, rn = 0;
  for (size_t i = 0; i < f->n; i++) {
    double pr = f->x[i] * d[0] + f->y[i] * d[1];
    double vp = f->vx[i] * d[0] + f->vy[i] * d[1];
    if (pr >= fr - s->dp) fs += vp, fn++;
    if (pr <= re + s->dp) rs += vp, rn++;
  }
  st->front = fr;
  st->rear = re;
  st->front_speed = fn ? fs / (double)fn : 0.0;
  st->rear_speed = rn ? rs / (double)rn : 0.0;
  memcpy(st->obstacle_force, s->obstacle_force, sizeof st->obstacle_force);
  st->active_boundary = s->cells.nbactive;
  st->terrain_held = (double)s->terrain_held;
  st->terrain_held_total = s->terrain_held_total;
  st->terrain_held_steps = s->terrain_held_steps;
  size_t paired = 0, closest = 0;
  sph_pairing(s, &paired, &closest);
  st->paired_share = f->n ? (double)paired / (double)f->n : 0.0;
  st->closest_pair_m = f->n ? sqrt(f->near2[closest]) : INFINITY;
  st->closest_particle = f->n ? (long)f->id[closest] : -1;
  return LSPH_OK;
}
