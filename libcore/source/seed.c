/* The seed stage: run every source over the terrain of a boundary file,
 * check each source's seeded volume against the volume it describes, catch
 * overlaps, set the hydrostatic state and write /fluid, /materials and
 * /source. */
#include "lsph/seed.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lsph/hydrostatic.h"
#include "lsph/material.h"
#include "lsph/reach.h"
#include "seed_internal.h"

const char *lsph_source_kind_name(enum lsph_source_kind k) {
  switch (k) {
    case LSPH_SOURCE_POLYGON: return "polygon";
    case LSPH_SOURCE_RASTER: return "raster";
    case LSPH_SOURCE_FAILURE_SURFACE: return "failure-surface";
    case LSPH_SOURCE_PRE_FAILURE: return "pre-failure";
    case LSPH_SOURCE_MESH: return "mesh";
    case LSPH_SOURCE_RANGE: return "range";
  }
  return "unknown";
}

static const char *source_label(const lsph_source *s, char *buf, size_t len) {
  if (s->kind == LSPH_SOURCE_RANGE)
    snprintf(buf, len, "--release-range %g,%g", s->range[0], s->range[1]);
  else
    snprintf(buf, len, "%s", s->path ? s->path : "?");
  return buf;
}

int seed_source_material(const seed_context *c, const lsph_source *s, int32_t *row,
                         lsph_error *e) {
  const lsph_seed_options *o = c->options;
  char lb[300];
  if (s->material < 0 || (size_t)s->material >= o->nmaterials)
    return lsph_fail(e, LSPH_EUSAGE, "%s: no material (give --material FILE, or "
                     "--density, --viscosity, --cohesion and --friction-angle)",
                     source_label(s, lb, sizeof lb));
  long r = lsph_materials_intern(c->table, &o->materials[s->material]);
  if (r < 0) return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  *row = (int32_t)r;
  return LSPH_OK;
}

int seed_named_material(const seed_context *c, const lsph_source *s, const char *name,
                        int32_t *row, lsph_error *e) {
  const lsph_seed_options *o = c->options;
  for (size_t k = 0; k < o->nmaterials; k++)
    if (!strcmp(o->materials[k].name, name)) {
      long r = lsph_materials_intern(c->table, &o->materials[k]);
      if (r < 0) return lsph_fail(e, LSPH_ENOMEM, "out of memory");
      *row = (int32_t)r;
      return LSPH_OK;
    }
  return lsph_fail(e, LSPH_EDATA,
                   "%s: %s '%s' names no material given (--material presets are "
                   "matched by their name)", s->path, s->material_field, name);
}

/* Particles that fit in half the physical memory, counting what seeding
 * holds per particle (the lattice record and the fluid set). */
static size_t particle_limit(void) {
  long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || size <= 0) return 0;
  double bytes = 0.5 * (double)pages * (double)size;
  size_t per = 4 * sizeof(double) + 2 * sizeof(int32_t) + 2 * sizeof(int64_t) +
               lsph_fluid_bytes_per_particle();
  return (size_t)(bytes / (double)per);
}

static int cmp_key(const void *a, const void *b) {
  int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
  return x < y ? -1 : x > y;
}

/* Two particles on one lattice site: two sources (or two features of one)
 * cover the same place. */
static int check_overlap(const seed_particles *p, const lsph_seed_options *o,
                         lsph_error *e) {
  if (p->n < 2) return LSPH_OK;
  int64_t *k = malloc(p->n * 2 * sizeof *k);
  if (!k) return lsph_fail(e, LSPH_ENOMEM, "out of memory checking overlaps");
  /* pairs (key, source) sorted by key */
  for (size_t i = 0; i < p->n; i++) {
    k[2 * i] = p->key[i];
    k[2 * i + 1] = p->source[i];
  }
  qsort(k, p->n, 2 * sizeof *k, cmp_key);
  int st = LSPH_OK;
  for (size_t i = 1; i < p->n; i++)
    if (k[2 * i] == k[2 * i - 2]) {
      const lsph_source *a = &o->sources[k[2 * i - 1]], *b = &o->sources[k[2 * i + 1]];
      char la[300], lb[300];
      if (a == b)
        st = lsph_fail(e, LSPH_EDATA, "%s: features overlap (two polygons cover the same "
                       "ground)", source_label(a, la, sizeof la));
      else
        st = lsph_fail(e, LSPH_EDATA, "%s and %s overlap (the same ground twice)",
                       source_label(a, la, sizeof la), source_label(b, lb, sizeof lb));
      break;
    }
  free(k);
  return st;
}

static int run_source(const seed_context *c, const lsph_source *s, seed_particles *p,
                      double *described, lsph_error *e) {
  switch (s->kind) {
    case LSPH_SOURCE_POLYGON: return seed_polygon(c, s, p, described, e);
    case LSPH_SOURCE_RASTER: return seed_raster(c, s, p, described, e);
    case LSPH_SOURCE_FAILURE_SURFACE:
    case LSPH_SOURCE_PRE_FAILURE: return seed_failure_surface(c, s, p, described, e);
    case LSPH_SOURCE_MESH: return seed_mesh(c, s, p, described, e);
    case LSPH_SOURCE_RANGE: return seed_range(c, s, p, described, e);
  }
  return lsph_fail(e, LSPH_EUSAGE, "unknown source kind %d", (int)s->kind);
}

/* Positions, at rest, mass rho0 dp^dim (the state without its pressure). */
static int make_fluid(const seed_particles *p, const lsph_materials *table, int dim,
                      double dp, lsph_fluid *fl) {
  if (lsph_fluid_alloc(fl, p->n)) return LSPH_ENOMEM;
  double cell = dim == 3 ? dp * dp * dp : dp * dp;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < p->n; i++) {
    fl->x[i] = p->x[i];
    fl->y[i] = p->y[i];
    fl->z[i] = p->z[i];
    fl->vx[i] = fl->vy[i] = fl->vz[i] = 0;
    fl->m[i] = table->m[p->material[i]].density * cell;
    fl->material[i] = p->material[i];
  }
  return LSPH_OK;
}

/* Hydrostatic pressure below the local free surface at gravity g, and the
 * Tait density of it at c0: the mass at rest in the run's EOS. */
static void set_hydrostatic(const seed_particles *p, const lsph_materials *table, double g,
                            double c0, lsph_fluid *fl) {
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < p->n; i++) {
    double rho0 = table->m[p->material[i]].density;
    fl->p[i] = lsph_hydrostatic_pressure(rho0, g, p->depth[i]);
    fl->rho[i] = lsph_tait_density(rho0, c0, fl->p[i]);
  }
}

/* The gravity and the beta of c0 = beta sqrt(g h_max) the options ask for
 * (0: the paper's 9.81 m/s^2 and 10). */
static double seed_gravity(const lsph_seed_options *o) {
  return o->gravity > 0 ? o->gravity : LSPH_GRAVITY;
}
static double seed_beta(const lsph_seed_options *o) {
  return o->c0_beta > 0 ? o->c0_beta : LSPH_SOUND_BETA;
}

static int write_source(lsph_file *f, const lsph_seed_options *o, const lsph_seed_report *r,
                        lsph_error *e) {
  char method[256] = "";
  for (size_t k = 0; k < o->nsources; k++) {
    const char *nm = lsph_source_kind_name(o->sources[k].kind);
    if (strstr(method, nm)) continue;
    if (method[0]) strncat(method, ",", sizeof method - strlen(method) - 1);
    strncat(method, nm, sizeof method - strlen(method) - 1);
  }
  double g = seed_gravity(o), gamma = LSPH_TAIT_GAMMA, beta = seed_beta(o);
  int st;
  if ((st = lsph_file_make_group(f, "/source", e)) ||
      (st = lsph_file_set_attr_str(f, "/source", "method", method, e)) ||
      (st = lsph_file_set_attr_str(f, "/source", "thickness",
                                   o->normal_thickness ? "normal" : "vertical", e)) ||
      (st = lsph_file_set_attr_f64(f, "/source", "described_volume", 1,
                                   &r->described_volume, e)) ||
      (st = lsph_file_set_attr_f64(f, "/source", "seeded_volume", 1, &r->seeded_volume,
                                   e)) ||
      (st = lsph_file_set_attr_i64(f, "/source", "particles", (int64_t)r->particles, e)) ||
      (st = lsph_file_set_attr_f64(f, "/source", "h_max", 1, &r->h_max, e)) ||
      (st = lsph_file_set_attr_f64(f, "/source", "thickness_max", 1, &r->thickness_max,
                                   e)) ||
      (st = lsph_file_set_attr_f64(f, "/source", "c0", 1, &r->c0, e)) ||
      (st = lsph_file_set_attr_f64(f, "/source", "gravity", 1, &g, e)) ||
      (st = lsph_file_set_attr_f64(f, "/source", "tait_gamma", 1, &gamma, e)) ||
      (st = lsph_file_set_attr_f64(f, "/source", "sound_beta", 1, &beta, e)) ||
      (st = lsph_file_set_attr_f64(f, "/source", "volume_tolerance", 1, &o->tolerance, e)))
    return st;
  return LSPH_OK;
}

int lsph_seed(lsph_file *f, const lsph_seed_options *o, const lsph_log *lg,
              lsph_seed_report *r, lsph_error *e) {
  memset(r, 0, sizeof *r);
  const char *name = lsph_file_name(f);
  if (o->nsources == 0)
    return lsph_fail(e, LSPH_EUSAGE, "no source: give --release, --thickness-raster, "
                     "--failure-surface, --pre-failure, --mesh or --release-range");
  if (!(o->tolerance > 0))
    return lsph_fail(e, LSPH_EUSAGE, "volume tolerance %g must be positive", o->tolerance);
  int st = lsph_file_require(f, "/boundary", "a boundary file", e);
  if (st) return st;
  if (lsph_file_has(f, "/run"))
    return lsph_fail(e, LSPH_EDATA, "%s: already holds a run (/run); seed the boundary "
                     "file it came from", name);
  if (lsph_file_has(f, "/fluid") && !o->replace)
    return lsph_fail(e, LSPH_EDATA, "%s: already seeded (/fluid exists); give --replace "
                     "to seed it again", name);
  for (size_t k = 0; k < o->nmaterials; k++) {
    char what[128];
    snprintf(what, sizeof what, "material '%s'", o->materials[k].name);
    if ((st = lsph_material_validate(&o->materials[k], what, e))) return st;
  }
  lsph_heightfield t;
  if ((st = lsph_heightfield_load(f, &t, e))) return st;
  const double dp = t.dp, cell = t.dim == 3 ? dp * dp * dp : dp * dp;
  const char *unit = t.dim == 3 ? "m^3" : "m^2";

  lsph_materials table = {0, NULL};
  seed_particles p;
  memset(&p, 0, sizeof p);
  p.limit = particle_limit();
  double described_total = 0;
  for (size_t k = 0; k < o->nsources && st == LSPH_OK; k++) {
    const lsph_source *s = &o->sources[k];
    seed_context c = {&t, o, &table, lg, (int)k};
    char lb[300];
    source_label(s, lb, sizeof lb);
    if (lsph_progress(lg, (double)k / (double)o->nsources, lb)) {
      st = lsph_fail(e, LSPH_EINTR, "interrupted");
      break;
    }
    if (o->normal_thickness && (s->kind == LSPH_SOURCE_FAILURE_SURFACE ||
                                s->kind == LSPH_SOURCE_PRE_FAILURE ||
                                s->kind == LSPH_SOURCE_MESH))
      lsph_logf(lg, LSPH_LOG_WARN, "%s: --normal-thickness does not apply to a %s "
                "(its geometry is given)", lb, s->kind == LSPH_SOURCE_MESH ? "mesh"
                                                                           : "DEM pair");
    size_t before = p.n;
    double described = 0;
    if ((st = run_source(&c, s, &p, &described, e))) break;
    size_t n = p.n - before;
    double seeded = (double)n * cell;
    double diff = described > 0 ? (seeded - described) / described : 0;
    lsph_logf(lg, LSPH_LOG_INFO,
              "%s (%s): %zu particles, seeded %.6g %s, described %.6g %s (%+.2f%%)", lb,
              lsph_source_kind_name(s->kind), n, seeded, unit, described, unit,
              100 * diff);
    if (n == 0)
      st = lsph_fail(e, LSPH_EDATA,
                     "%s: no particles: the source (%.6g %s) is smaller or thinner than "
                     "the spacing %g m allows", lb, described, unit, dp);
    else if (fabs(diff) > o->tolerance)
      st = lsph_fail(e, LSPH_EDATA,
                     "%s: seeded volume %.6g %s differs from the described %.6g %s by "
                     "%+.1f%% (tolerance %g%%): the source is too small or too thin for "
                     "the spacing %g m (a column holds round(thickness/dp) particles)", lb,
                     seeded, unit, described, unit, 100 * diff, 100 * o->tolerance, dp);
    described_total += described;
  }
  if (st == LSPH_OK) st = check_overlap(&p, o, e);

  lsph_fluid fl;
  memset(&fl, 0, sizeof fl);
  if (st == LSPH_OK && make_fluid(&p, &table, t.dim, dp, &fl))
    st = lsph_fail(e, LSPH_ENOMEM, "out of memory for %zu particles", p.n);
  if (st == LSPH_OK) {
    /* h_max and c0 as run takes them (lsph_sound_speed_sized): the larger
     * of the mass's height (vertical extent + dp) and its fall height to
     * the lowest terrain it can reach (lsph_fall_height), so that c0 =
     * beta sqrt(g h_max) bounds the speeds it reaches and the run's EOS
     * finds the mass at rest */
    double col = 0, fz0 = INFINITY, fz1 = -INFINITY;
    for (size_t i = 0; i < p.n; i++) {
      if (p.depth[i] + 0.5 * dp > col) col = p.depth[i] + 0.5 * dp;
      if (p.z[i] < fz0) fz0 = p.z[i];
      if (p.z[i] > fz1) fz1 = p.z[i];
    }
    lsph_boundary b;
    double fall = 0;
    if ((st = lsph_file_read_boundary(f, &b, e)) == LSPH_OK) {
      fall = lsph_fall_height(t.dim, &b, &fl, &table);
      lsph_boundary_free(&b);
    }
    const double g = seed_gravity(o);
    r->particles = p.n;
    r->seeded_volume = (double)p.n * cell;
    r->described_volume = described_total;
    r->thickness_max = col;
    r->c0 = lsph_sound_speed_sized(fz1 - fz0 + dp, fall, 0, 0, seed_beta(o), g, &r->h_max);
    r->materials = table.n;
    if (st == LSPH_OK) set_hydrostatic(&p, &table, g, r->c0, &fl);
  }
  if (st == LSPH_OK && o->replace) {
    if ((st = lsph_file_remove(f, "/fluid", e)) == LSPH_OK &&
        (st = lsph_file_remove(f, "/materials", e)) == LSPH_OK)
      st = lsph_file_remove(f, "/source", e);
  }
  if (st == LSPH_OK && (st = lsph_file_write_fluid(f, "/fluid", &fl, e)) == LSPH_OK &&
      (st = lsph_file_write_materials(f, &table, e)) == LSPH_OK)
    st = write_source(f, o, r, e);
  if (st == LSPH_OK) {
    lsph_progress(lg, 1.0, "done");
    lsph_logf(lg, LSPH_LOG_INFO,
              "%zu particles, seeded volume %.6g %s, described %.6g %s, thickest "
              "column %.4g m, h_max %.4g m, c0 %.4g m/s", r->particles, r->seeded_volume,
              unit, r->described_volume, unit, r->thickness_max, r->h_max, r->c0);
  }
  lsph_fluid_free(&fl);
  seed_particles_free(&p);
  lsph_materials_free(&table);
  lsph_heightfield_free(&t);
  return st;
}

int lsph_seed_file(const char *in, const char *out, const lsph_seed_options *o,
                   const char *program, int argc, char *const argv[],
                   const lsph_log *lg, lsph_seed_report *r, lsph_error *e) {
  lsph_file *f;
  int st = lsph_file_load(in, &f, e);
  if (st) return st;
  if ((st = lsph_seed(f, o, lg, r, e)) == LSPH_OK &&
      (st = lsph_file_append_history(f, program, argc, argv, e)) == LSPH_OK)
    st = lsph_file_save(f, out, e);
  lsph_file_close(f);
  return st;
}
