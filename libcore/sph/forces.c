/* The fluid passes of one evaluation, each a gather over neighbours (no
 * scattered sums, so results do not depend on the thread count), over the
 * neighbour lists of the evaluation (pairs.h):
 *  1. pressure from the Tait EOS (eq 11), and the per-particle factors of
 *     the pair sums (volume, p/rho^2, sound speed);
 *  2. velocity gradient (fluid + friction walls with the Adami no-slip
 *     velocity), strain rate, effective viscosity, viscous stress
 *     tau = 2 mu_eff D' (D' the deviatoric strain rate), the renormalised
 *     density gradient for delta-SPH, and the distance to the nearest fluid
 *     neighbour (for the pairing guard);
 *  3. the rates: continuity with delta-SPH (eqs 7-8) and momentum (eqs 9-10,
 *     23-24, or with --viscous-form morris the viscous part as Morris et al.
 *     1997's Laplacian with mu_eff) with gravity; the elasto-plastic model
 *     (plasticity.h) takes both, its stress in the stress form and its
 *     viscosity in Morris's, and bounds the wall's shear by the Coulomb
 *     friction boundary (coulomb_bound).
 * With the elasto-plastic model pass 2 also gives the stress rate (the
 * Jaumann rate from the velocity gradient's symmetric and antisymmetric
 * parts, gradient_sums.h) that integrate.c moves the stress state with.
 * Both passes take a pair's kernel factor F = (dW/dr)/r from the current
 * positions, by one function (chunk_factors): the lists hold no per-pair
 * values. The pair loops over fluid neighbours (both passes) and over boundary
 * neighbours (pass 2) are SIMD loops; the rates' boundary loop is scalar (a
 * SIMD form of it was no faster: its short lists' loads bound it;
 * docs/performance.md). */
/* Generic tuning for this file: with the tuning -march=native picks on the
 * development machine (znver3 with GCC 12) the compiler uses the hardware
 * gather instructions for the loads by index in the SIMD pair loops, and
 * those are slower there than scalar loads put into vectors (a stand-alone
 * loop like the gradient pass's: 3.8 against 2.5 ns a pair, CPU time;
 * docs/performance.md). */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC target("tune=generic")
#endif

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "eos.h"
#include "plasticity.h"
#include "rheology.h"
#include "state.h"
#include "viscosity.h"

void sph_fluid_pressure(lsph_sim *s) {
  sph_fluid_state *f = &s->f;
  const double c0 = s->c0;
  const int plastic = s->plastic;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < f->n; i++) {
    double rho = f->rho[i], rho0 = sph_rho_ref(s, i);
    f->p[i] = sph_eos_pressure(rho, rho0, c0);
    /* the elasto-plastic model's tension cut-off (plasticity.h) */
    if (plastic && f->p[i] < 0.0) f->p[i] = 0.0;
    f->vol[i] = f->m[i] / rho;
    f->p_rho2[i] = f->p[i] / (rho * rho);
    f->sound[i] = sph_eos_sound(rho, rho0, c0);
  }
}

/* Solve M^T g = r for a 3x3 M (2D: the x-z block); 0 when ill-conditioned. */
static void renormalise(int dim, double M[3][3], const double r[3], double g[3]) {
  g[0] = g[1] = g[2] = 0.0;
  if (dim == 2) {
    double a = M[0][0], b = M[0][2], c = M[2][0], d = M[2][2];
    double det = a * d - b * c;
    if (fabs(det) < 0.05) return;
    /* M^T = [[a c],[b d]] */
    g[0] = (d * r[0] - c * r[2]) / det;
    g[2] = (-b * r[0] + a * r[2]) / det;
    return;
  }
  double T[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) T[i][j] = M[j][i];
  double c00 = T[1][1] * T[2][2] - T[1][2] * T[2][1];
  double c01 = T[1][2] * T[2][0] - T[1][0] * T[2][2];
  double c02 = T[1][0] * T[2][1] - T[1][1] * T[2][0];
  double det = T[0][0] * c00 + T[0][1] * c01 + T[0][2] * c02;
  if (fabs(det) < 0.02) return;
  double inv[3][3];
  inv[0][0] = c00;
  inv[1][0] = c01;
  inv[2][0] = c02;
  inv[0][1] = T[0][2] * T[2][1] - T[0][1] * T[2][2];
  inv[1][1] = T[0][0] * T[2][2] - T[0][2] * T[2][0];
  inv[2][1] = T[0][1] * T[2][0] - T[0][0] * T[2][1];
  inv[0][2] = T[0][1] * T[1][2] - T[0][2] * T[1][1];
  inv[1][2] = T[0][2] * T[1][0] - T[0][0] * T[1][2];
  inv[2][2] = T[0][0] * T[1][1] - T[0][1] * T[1][0];
  for (int i = 0; i < 3; i++)
    g[i] = (inv[i][0] * r[0] + inv[i][1] * r[1] + inv[i][2] * r[2]) / det;
}

/* The pair loops below are written for SIMD over the neighbours of one
 * particle (`omp simd` with the sums as reductions into scalars): no
 * branches in a pair's arithmetic (selects instead), the options that differ
 * per run fixed by the callers as constants (these functions are inlined into
 * one copy per combination), and a pair outside the support (F = 0, a pair
 * of the lists' skin) made to add exactly nothing by selecting its terms to
 * 0, not by multiplying with F, so that no inf or NaN of a far pair gets in.
 * The lanes' partial sums are added in a fixed order: a sum depends on the
 * list only, not on the thread count. */
#define SPH_INLINE static inline __attribute__((always_inline))

/* The pair loops take a list in chunks of CHUNK entries (a multiple of
 * SPH_PAIRS_BLOCK) whose indices are first widened to 64 bits: with no
 * 32-bit values in it, a loop is vectorised 8 doubles wide (with the 32-bit
 * indices GCC takes 16 pairs at a time and runs out of registers). */
#define CHUNK 64

/* Lanes k..k+7 of the buffers nb[f][.] (f < 8) from the packed rows of the
 * 8 neighbours j[0..7] (pack + stride j: a 64-byte line of
 * sph_pairs.pack_r): 8 row loads and a transposition
 * of the 8x8 block, where the compiler has vector extensions; else copies. */
#if defined(__GNUC__) && !defined(__clang__)
typedef double v8d __attribute__((vector_size(64)));
typedef long long v8i __attribute__((vector_size(64)));
static inline void load_block(const double *pack, int stride, const uint32_t *j,
                              double nb[8][CHUNK], int k) {
  v8d r[8], t[8], u[8], o[8];
  for (int l = 0; l < 8; l++) memcpy(&r[l], pack + stride * (size_t)j[l], sizeof r[l]);
  for (int q = 0; q < 4; q++) { /* t[2q]: r[2q], r[2q+1] interleaved, even and odd */
    t[2 * q] = __builtin_shuffle(r[2 * q], r[2 * q + 1], (v8i){0, 8, 2, 10, 4, 12, 6, 14});
    t[2 * q + 1] = __builtin_shuffle(r[2 * q], r[2 * q + 1], (v8i){1, 9, 3, 11, 5, 13, 7, 15});
  }
  for (int q = 0; q < 2; q++) {
    const int a = 4 * q;
    u[a] = __builtin_shuffle(t[a], t[a + 2], (v8i){0, 1, 8, 9, 4, 5, 12, 13});
    u[a + 1] = __builtin_shuffle(t[a + 1], t[a + 3], (v8i){0, 1, 8, 9, 4, 5, 12, 13});
    u[a + 2] = __builtin_shuffle(t[a], t[a + 2], (v8i){2, 3, 10, 11, 6, 7, 14, 15});
    u[a + 3] = __builtin_shuffle(t[a + 1], t[a + 3], (v8i){2, 3, 10, 11, 6, 7, 14, 15});
  }
  for (int f = 0; f < 4; f++) {
    o[f] = __builtin_shuffle(u[f], u[f + 4], (v8i){0, 1, 2, 3, 8, 9, 10, 11});
    o[f + 4] = __builtin_shuffle(u[f], u[f + 4], (v8i){4, 5, 6, 7, 12, 13, 14, 15});
  }
  for (int f = 0; f < 8; f++) memcpy(&nb[f][k], &o[f], sizeof o[f]);
}
#else
static inline void load_block(const double *pack, int stride, const uint32_t *j,
                              double nb[8][CHUNK], int k) {
  for (int l = 0; l < 8; l++)
    for (int f = 0; f < 8; f++) nb[f][k + l] = pack[stride * (size_t)j[l] + f];
}
#endif

/* All bits set where cond holds, none elsewhere. */
static inline uint64_t lane_mask(int cond) { return (uint64_t)0 - (uint64_t)(cond != 0); }

/* x where the mask is set, +0 elsewhere (whatever x is, inf or NaN
 * included): the select of a pair's term, as bits, so that the compiler
 * keeps the loads of x unconditional (a load under a condition becomes a
 * masked load, which the SIMD loops cannot take). */
static inline double keep(double x, uint64_t mask) {
  uint64_t u;
  memcpy(&u, &x, sizeof u);
  u &= mask;
  memcpy(&x, &u, sizeof x);
  return x;
}

/* The kernel factors F = (dW/dr)/r of a chunk of cn entries of a fluid
 * particle's list at (xi, yi, zi), into F[]: the neighbours' positions in
 * the chunk's buffers (x[t], y[t], z[t]), or gathered by index from the
 * boundary's arrays (j[t]: x[j[t]]..); 0 for the entries from `valid` on
 * (the pads) and beyond the support. The lists keep no per-pair values
 * (pairs.h): both passes take a pair's F from here, in a loop of its own,
 * so that both have the same F to the last bit (computed inside each
 * pass's sums, it is folded into their terms differently, and some pairs'
 * F differed in the last bit between the passes; from here none did, in a
 * pair-by-pair comparison over 20 steps of the 3D dam break with the cubic
 * and the Wendland kernel, made once, not kept as a test). */
SPH_INLINE void chunk_factors(const sph_kernel *k, const int kernel, double xi, double yi,
                              double zi, const double *x, const double *y, const double *z,
                              int64_t valid, int cn, double F[CHUNK]) {
#pragma omp simd
  for (int64_t t = 0; t < cn; t++) {
    const double dx = xi - x[t], dy = yi - y[t], dz = zi - z[t];
    F[t] = t < valid ? sph_kernel_f_r2(k, kernel, dx * dx + dy * dy + dz * dz) : 0.0;
  }
}
SPH_INLINE void chunk_factors_gather(const sph_kernel *k, const int kernel, double xi, double yi,
                                     double zi, const double *x, const double *y,
                                     const double *z, const uint64_t *j, int64_t valid, int cn,
                                     double F[CHUNK]) {
#pragma omp simd
  for (int64_t t = 0; t < cn; t++) {
    const double dx = xi - x[j[t]], dy = yi - y[j[t]], dz = zi - z[j[t]];
    F[t] = t < valid ? sph_kernel_f_r2(k, kernel, dx * dx + dy * dy + dz * dz) : 0.0;
  }
}

#define GRADIENT_SPIN 0
#include "gradient_sums.h"
#undef GRADIENT_SPIN
#define GRADIENT_SPIN 1
#include "gradient_sums.h"
#undef GRADIENT_SPIN

/* gradient_sums with the kernel, the delta-SPH form and whether the scene
 * has a viscous stress as constants. */
static void gradient_sums_of_run(lsph_sim *s, size_t i, double S[3][3], double M[3][3],
                                 double gr[3], double w[3], double *near2) {
  const int wendland = s->k.type == LSPH_KERNEL_WENDLAND;
  const int marrone = s->c.delta_form == LSPH_DELTA_MARRONE;
  const int viscous = s->plastic ? 2 : s->viscous;
#define GRADIENT_CASE(W, D, V)                                                                \
  if (wendland == (W) && marrone == (D) && viscous == (V)) {                                \
    if ((V) == 2)                                                                           \
      gradient_sums_spin(s, i, (W) ? LSPH_KERNEL_WENDLAND : LSPH_KERNEL_CUBIC, (D), 1, S, M, \
                         gr, w, near2);                                                     \
    else                                                                                    \
      gradient_sums(s, i, (W) ? LSPH_KERNEL_WENDLAND : LSPH_KERNEL_CUBIC, (D), (V), S, M,   \
                    gr, w, near2);                                                          \
    return;                                                                                 \
  }
  GRADIENT_CASE(0, 1, 1)
  GRADIENT_CASE(0, 1, 0)
  GRADIENT_CASE(0, 0, 1)
  GRADIENT_CASE(0, 0, 0)
  GRADIENT_CASE(1, 1, 1)
  GRADIENT_CASE(1, 1, 0)
  GRADIENT_CASE(1, 0, 1)
  GRADIENT_CASE(1, 0, 0)
  GRADIENT_CASE(0, 1, 2)
  GRADIENT_CASE(0, 0, 2)
  GRADIENT_CASE(1, 1, 2)
  GRADIENT_CASE(1, 0, 2)
#undef GRADIENT_CASE
}

/* The boundary list of fluid particle a (its indices), fetched while the
 * fluid sums of the particles before it run: taken after the fluid sums, the short rows far
 * apart are cache misses the hardware prefetcher does not foresee. */
SPH_PREFETCH_INLINE void prefetch_boundary_list(const sph_pairs *P, size_t a) {
  const int n = P->fb_n[a];
  sph_pairs_prefetch(sph_pairs_fb(P, a), n * sizeof *P->fb_j, 0);
}

void sph_fluid_gradients(lsph_sim *s) {
  sph_fluid_state *f = &s->f;
  const int dim = s->dim;
  const int marrone = s->c.delta_form == LSPH_DELTA_MARRONE;
  const double ratio = s->c.mu0_ratio, floor_ = s->c.shear_floor;
  const int model = s->c.rheology, plastic = s->plastic;
  double *pack = s->pairs.pack_r; /* its first line (pairs.h) */
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < f->n; i++) {
    double *r = pack + 24 * i;
    r[0] = f->x[i], r[1] = f->y[i], r[2] = f->z[i];
    r[3] = f->vx[i], r[4] = f->vy[i], r[5] = f->vz[i];
    r[6] = f->vol[i], r[7] = f->rho[i];
  }
#pragma omp parallel for schedule(dynamic, 64)
  for (size_t i = 0; i < f->n; i++) {
    if (f->frozen[i]) { /* held at rest: its values stand (rest.c), its stress too */
      if (plastic)
        for (int t = 0; t < T_N; t++) f->dsig[t][i] = 0.0;
      continue;
    }
    const double ri = f->rho[i];
    double S[3][3], M[3][3], gr[3], w[3], near2;
    prefetch_boundary_list(&s->pairs, i + 2 < f->n ? i + 2 : i);
    gradient_sums_of_run(s, i, S, M, gr, w, &near2);
    /* strain rate D = (G + G^T)/2 = S/2 off the diagonal, deviatoric in the
     * space dimension */
    double D[T_N];
    D[T_XX] = S[0][0];
    D[T_YY] = dim == 2 ? 0.0 : S[1][1];
    D[T_ZZ] = S[2][2];
    D[T_XY] = dim == 2 ? 0.0 : 0.5 * S[0][1];
    D[T_XZ] = 0.5 * S[0][2];
    D[T_YZ] = dim == 2 ? 0.0 : 0.5 * S[1][2];
    /* the elasto-plastic model takes the 3D deviator (plane strain in 2D) */
    double tr = (D[T_XX] + D[T_YY] + D[T_ZZ]) / (plastic ? 3 : dim);
    D[T_XX] -= tr;
    D[T_ZZ] -= tr;
    if (dim == 3 || plastic) D[T_YY] -= tr;
    double dd = D[T_XX] * D[T_XX] + D[T_YY] * D[T_YY] + D[T_ZZ] * D[T_ZZ] +
                2.0 * (D[T_XY] * D[T_XY] + D[T_XZ] * D[T_XZ] + D[T_YZ] * D[T_YZ]);
    double gdot = sqrt(2.0 * dd);
    const sph_material_row *mr = &s->mat[f->mat[i]];
    double mu;
    f->near2[i] = near2;
    if (plastic) {
      /* the stress of the state, and its rate (plasticity.h); the
       * viscosity (mu_B and the damping) acts in Morris's form in the rates
       * pass */
      double sg[T_N], wh[3] = {0.5 * w[0], 0.5 * w[1], 0.5 * w[2]}, rate[T_N];
      for (int t = 0; t < T_N; t++) sg[t] = f->sig[t][i];
      sph_ep_rate(sg, D, wh, mr->shear_modulus, rate);
      /* the damping viscosity acts below yield only: elastic waves are
       * damped, a flow at yield keeps its plastic strength alone */
      double ty = sph_ep_strength(mr->cohesion, mr->tan_phi, f->p[i]);
      int at_yield = sph_ep_sqrt_j2(sg) >= (1.0 - 1e-9) * ty;
      mu = mr->mu_b + (at_yield ? 0.0 : mr->mu_damping);
      for (int t = 0; t < T_N; t++) {
        f->dsig[t][i] = rate[t];
        f->tau[t][i] = sg[t];
        f->tau_rho2[t][i] = f->tau[t][i] / (ri * ri);
      }
    } else {
      double tau_y = sph_yield_stress(mr->cohesion, mr->tan_phi, f->p[i]);
      mu = sph_effective_viscosity(model, mr->mu_b, ratio, floor_, tau_y, gdot);
      for (int t = 0; t < T_N; t++) {
        f->tau[t][i] = 2.0 * mu * D[t];
        f->tau_rho2[t][i] = f->tau[t][i] / (ri * ri);
      }
    }
    f->gdot[i] = gdot;
    f->mu[i] = mu;
    if (marrone) {
      double gg[3];
      renormalise(dim, M, gr, gg);
      f->grho[0][i] = gg[0];
      f->grho[1][i] = gg[1];
      f->grho[2][i] = gg[2];
    }
  }
}

/* tau . v for a symmetric tensor stored as components. */
static inline void tensor_dot(const double t[T_N], const double v[3], double out[3]) {
  out[0] = t[T_XX] * v[0] + t[T_XY] * v[1] + t[T_XZ] * v[2];
  out[1] = t[T_XY] * v[0] + t[T_YY] * v[1] + t[T_YZ] * v[2];
  out[2] = t[T_XZ] * v[0] + t[T_YZ] * v[1] + t[T_ZZ] * v[2];
}

/* The Coulomb friction boundary of the elasto-plastic model, on the
 * forces a fluid particle takes from the wall (per unit mass): the shear
 * part ws (the wall-stress sum) is added with its component along the
 * particle's wall normal n (the kernel-weighted normal of its wall
 * neighbours, wn) in full, and its tangential component bounded by
 *   |ws_t| <= tan(phi_b) max((wp + ws) . n, 0),
 * wp the pressure and artificial-viscosity part of the wall's force: the
 * base's friction never exceeds tan(phi_b) times the normal force that
 * presses the particle on it. n and the scale r of the tangential part are
 * kept (wall_n, wall_r) for the obstacle force (walls.c). */
static inline void coulomb_bound(double tan_phi_b, const double wp[3], const double wn[3],
                                 const double ws[3], double acc[3], double n_out[3],
                                 double *r_out) {
  double nm = sqrt(wn[0] * wn[0] + wn[1] * wn[1] + wn[2] * wn[2]);
  n_out[0] = n_out[1] = n_out[2] = 0.0;
  *r_out = 1.0;
  if (!(nm > 0.0)) {
    for (int d = 0; d < 3; d++) acc[d] += ws[d];
    return;
  }
  const double n[3] = {wn[0] / nm, wn[1] / nm, wn[2] / nm};
  double sn = ws[0] * n[0] + ws[1] * n[1] + ws[2] * n[2];
  double t[3] = {ws[0] - sn * n[0], ws[1] - sn * n[1], ws[2] - sn * n[2]};
  double tm = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  double pn = wp[0] * n[0] + wp[1] * n[1] + wp[2] * n[2] + sn;
  double bound = tan_phi_b * (pn > 0.0 ? pn : 0.0);
  double r = tm > bound ? bound / tm : 1.0;
  for (int d = 0; d < 3; d++) acc[d] += sn * n[d] + r * t[d];
  for (int d = 0; d < 3; d++) n_out[d] = n[d];
  *r_out = r;
}

/* The fluid neighbours' sums of the rates pass of fluid particle i: the
 * continuity rate with the delta-SPH term (delta: its form) and the
 * acceleration (visc: 0 none, 1 the viscous stress, 2 Morris's form), over
 * the padded list with the kernel factors of chunk_factors (a pad has
 * F = 0), in chunks whose neighbours' values are first transposed from
 * pack_r into contiguous buffers. */
SPH_INLINE void rates_fluid_sums(const lsph_sim *s, size_t i, const int kernel, const int delta,
                                 const int visc, double *drho_out, double acc_out[3]) {
  const sph_fluid_state *f = &s->f;
  const sph_pairs *P = &s->pairs;
  const sph_kernel kc = s->k, *k = &kc; /* a copy: no store in the loops can alias it */
  const double h = s->k.h, h2 = h * h, h2v = 0.01 * h2;
  const double alpha = s->c.alpha_pi, beta = s->c.beta_pi;
  const double dcoef = s->c.delta_xi * h * s->c0, deps = s->c.delta_eps * h2;
  const double xi = f->x[i], yi = f->y[i], zi = f->z[i];
  const double vxi = f->vx[i], vyi = f->vy[i], vzi = f->vz[i];
  const double ri = f->rho[i], Pi = f->p_rho2[i], ci = f->sound[i], mui = f->mu[i];
  const double t0 = f->tau_rho2[T_XX][i], t1 = f->tau_rho2[T_YY][i], t2 = f->tau_rho2[T_ZZ][i],
               t3 = f->tau_rho2[T_XY][i], t4 = f->tau_rho2[T_XZ][i], t5 = f->tau_rho2[T_YZ][i];
  const double gi0 = delta == LSPH_DELTA_MARRONE ? f->grho[0][i] : 0.0,
               gi1 = delta == LSPH_DELTA_MARRONE ? f->grho[1][i] : 0.0,
               gi2 = delta == LSPH_DELTA_MARRONE ? f->grho[2][i] : 0.0;
  double drho = 0.0, ax = 0.0, ay = 0.0, az = 0.0;
  const uint32_t *fj = sph_pairs_ff(P, i);
  const int nff = P->ff_n[i], eff = sph_pairs_padded(nff);
  const int64_t nff64 = nff;
  const double *pack = P->pack_r;
  for (int c0 = 0; c0 < eff; c0 += CHUNK) {
    const int cn = eff - c0 < CHUNK ? eff - c0 : CHUNK;
    double na[8][CHUNK] __attribute__((aligned(64))); /* x y z vx vy vz vol rho */
    double nc[8][CHUNK] __attribute__((aligned(64))); /* grho c p/rho^2 m mu */
    double nt[8][CHUNK] __attribute__((aligned(64))); /* tau/rho^2 */
    for (int t = 0; t < cn; t += SPH_PAIRS_BLOCK) {
      load_block(pack, 24, fj + c0 + t, na, t);
      load_block(pack + 8, 24, fj + c0 + t, nc, t);
      if (visc == 1 || visc == 3) load_block(pack + 16, 24, fj + c0 + t, nt, t);
    }
    double nF[CHUNK] __attribute__((aligned(64)));
    chunk_factors(k, kernel, xi, yi, zi, na[0], na[1], na[2], nff64 - c0, cn, nF);
#pragma omp simd reduction(+ : drho, ax, ay, az)
    for (int64_t t = 0; t < cn; t++) { /* 64-bit: no 32-bit lanes in the loop */
      const double F = nF[t];
      const uint64_t in = lane_mask(F != 0.0); /* 0: a pair of the skin or a pad */
      const double dx = xi - na[0][t], dy = yi - na[1][t], dz = zi - na[2][t];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double gx = dx * F, gy = dy * F, gz = dz * F;
      const double rj = na[7][t], mj = nc[5][t];
      const double ux = vxi - na[3][t], uy = vyi - na[4][t], uz = vzi - na[5][t];
      double d = mj * (ux * gx + uy * gy + uz * gz);
      if (delta != LSPH_DELTA_NONE) {
        double psi = 2.0 * (rj - ri);
        if (delta == LSPH_DELTA_MARRONE)
          psi += (gi0 + nc[0][t]) * dx + (gi1 + nc[1][t]) * dy + (gi2 + nc[2][t]) * dz;
        d -= dcoef * psi * r2 * F / (r2 + deps) * na[6][t];
      }
      const double vr = ux * dx + uy * dy + uz * dz;
      const double phi = h * vr / (r2 + h2v);
      const double Pij = keep((-alpha * 0.5 * (ci + nc[3][t]) * phi + beta * phi * phi) /
                                  (0.5 * (ri + rj)),
                              lane_mask(vr < 0.0));
      const double coef = mj * (Pi + nc[4][t] + Pij);
      double tx = -coef * gx, ty = -coef * gy, tz = -coef * gz;
      if (visc == 2 || visc == 3) {
        /* Morris et al. 1997: m_j (mu_i + mu_j) x.gradW / (rho_i rho_j (r^2 + 0.01 h^2)) v_ij */
        const double cm = mj * (mui + nc[6][t]) / (ri * rj) * r2 * F / (r2 + h2v);
        tx += cm * ux, ty += cm * uy, tz += cm * uz;
      }
      if (visc == 1 || visc == 3) {
        const double S0 = t0 + nt[0][t], S1 = t1 + nt[1][t], S2 = t2 + nt[2][t],
                     S3 = t3 + nt[3][t], S4 = t4 + nt[4][t], S5 = t5 + nt[5][t];
        tx += mj * (S0 * gx + S3 * gy + S4 * gz);
        ty += mj * (S3 * gx + S1 * gy + S5 * gz);
        tz += mj * (S4 * gx + S5 * gy + S2 * gz);
      }
      drho += keep(d, in);
      ax += keep(tx, in), ay += keep(ty, in), az += keep(tz, in);
    }
  }
  *drho_out = drho;
  acc_out[0] = ax, acc_out[1] = ay, acc_out[2] = az;
}

/* rates_fluid_sums with the delta-SPH form and viscous form of the run as
 * constants. */
static void rates_fluid_sums_of_run(const lsph_sim *s, size_t i, int viscous, double *drho,
                                    double acc[3]) {
  const int wendland = s->k.type == LSPH_KERNEL_WENDLAND;
  const int form = s->c.delta_form;
  const int visc = s->plastic                                 ? 3
                   : !viscous                                  ? 0
                   : s->c.viscous_form == LSPH_VISCOUS_MORRIS ? 2
                                                               : 1;
#define RATES_CASE(W, D, V)                                                            \
  if (wendland == (W) && form == (D) && visc == (V)) {                                 \
    rates_fluid_sums(s, i, (W) ? LSPH_KERNEL_WENDLAND : LSPH_KERNEL_CUBIC, (D), (V), drho, \
                     acc);                                                             \
    return;                                                                            \
  }
#define RATES_CASES(W)              \
  RATES_CASE(W, LSPH_DELTA_MARRONE, 1) \
  RATES_CASE(W, LSPH_DELTA_MARRONE, 2) \
  RATES_CASE(W, LSPH_DELTA_MARRONE, 0) \
  RATES_CASE(W, LSPH_DELTA_PLAIN, 1)   \
  RATES_CASE(W, LSPH_DELTA_PLAIN, 2)   \
  RATES_CASE(W, LSPH_DELTA_PLAIN, 0)   \
  RATES_CASE(W, LSPH_DELTA_NONE, 1)    \
  RATES_CASE(W, LSPH_DELTA_NONE, 2)    \
  RATES_CASE(W, LSPH_DELTA_NONE, 0)    \
  RATES_CASE(W, LSPH_DELTA_MARRONE, 3) \
  RATES_CASE(W, LSPH_DELTA_PLAIN, 3)   \
  RATES_CASE(W, LSPH_DELTA_NONE, 3)
  RATES_CASES(0)
  RATES_CASES(1)
#undef RATES_CASES
#undef RATES_CASE
}

void sph_fluid_rates(lsph_sim *s) {
  sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  const sph_pairs *P = &s->pairs;
  const double h = s->k.h, h2 = h * h;
  const double c0 = s->c0;
  const double alpha = s->c.alpha_pi, beta = s->c.beta_pi;
  const int marrone = s->c.delta_form == LSPH_DELTA_MARRONE;
  const int wall_shear = !s->c.free_slip;
  const int morris = s->c.viscous_form == LSPH_VISCOUS_MORRIS;
  const double grav = s->gravity;
  const int viscous = s->viscous;
  const int plastic = s->plastic;
  const sph_kernel kc = s->k;
  const int wendland = kc.type == LSPH_KERNEL_WENDLAND;
  /* sph_wall_av_slip of the two friction flags (viscosity.h) */
  const int av_slip[2] = {sph_wall_av_slip(wall_shear, 0, plastic),
                          sph_wall_av_slip(wall_shear, 1, plastic)};
  double *pack = s->pairs.pack_r;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < f->n; i++) {
    double *r = pack + 24 * i; /* the first line is the gradient pass's */
    r[8] = marrone ? f->grho[0][i] : 0.0, r[9] = marrone ? f->grho[1][i] : 0.0;
    r[10] = marrone ? f->grho[2][i] : 0.0;
    r[11] = f->sound[i], r[12] = f->p_rho2[i], r[13] = f->m[i], r[14] = f->mu[i];
    r[15] = 0.0;
    for (int t = 0; t < T_N; t++) r[16 + t] = f->tau_rho2[t][i];
    r[22] = r[23] = 0.0;
  }
#pragma omp parallel for schedule(dynamic, 64)
  for (size_t i = 0; i < f->n; i++) {
    if (f->frozen[i]) { /* held at rest (rest.c) */
      f->ax[i] = f->ay[i] = f->az[i] = f->drho[i] = 0.0;
      continue;
    }
    const double xi = f->x[i], yi = f->y[i], zi = f->z[i];
    const double vi[3] = {f->vx[i], f->vy[i], f->vz[i]};
    const double ri = f->rho[i];
    const double Pi = f->p_rho2[i];
    const double ci = f->sound[i];
    const double mui = f->mu[i];
    double ti[T_N];
    for (int t = 0; t < T_N; t++) ti[t] = f->tau_rho2[t][i];
    double acc[3], drho;
    double wp[3] = {0, 0, 0}, wn[3] = {0, 0, 0}, ws[3] = {0, 0, 0}; /* plastic */
    double best_r2 = s->k.support2, gap = INFINITY; /* within the support only */
    double gap_kind = LSPH_BND_TERRAIN;
    rates_fluid_sums_of_run(s, i, viscous, &drho, acc);
    const uint32_t *bj = sph_pairs_fb(P, i);
    const int nfb = P->fb_n[i], efb = sph_pairs_padded(nfb);
    for (int b0 = 0; b0 < efb; b0 += CHUNK) {
      /* the kernel factors as the gradient pass has them: the same chunks of
       * the padded list */
      const int cn = efb - b0 < CHUNK ? efb - b0 : CHUNK;
      uint64_t jj[CHUNK];
      double nF[CHUNK] __attribute__((aligned(64)));
      for (int t = 0; t < cn; t++) jj[t] = bj[b0 + t];
      if (wendland)
        chunk_factors_gather(&kc, LSPH_KERNEL_WENDLAND, xi, yi, zi, b->x, b->y, b->z, jj, nfb - b0,
                             cn, nF);
      else
        chunk_factors_gather(&kc, LSPH_KERNEL_CUBIC, xi, yi, zi, b->x, b->y, b->z, jj, nfb - b0, cn,
                             nF);
      for (int t = 0, tn = nfb - b0 < cn ? nfb - b0 : cn; t < tn; t++) {
        size_t j = jj[t];
        double dx[3] = {xi - b->x[j], yi - b->y[j], zi - b->z[j]};
        double F = nF[t];
        if (F == 0.0) continue; /* a pair of the lists' skin */
        double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
        if (b->layer[j] == 0 && r2 < best_r2) {
          best_r2 = r2;
          gap = dx[0] * b->nx[j] + dx[1] * b->ny[j] + dx[2] * b->nz[j];
          gap_kind = b->kind[j];
        }
        double gw[3] = {dx[0] * F, dx[1] * F, dx[2] * F};
        double rb = b->rho[j], mb = b->rho0[j] * b->vol[j];
        drho += mb * (vi[0] * gw[0] + vi[1] * gw[1] + vi[2] * gw[2]);
        double vr = sph_wall_approach(vi, dx, b->nx[j], b->ny[j], b->nz[j],
                                      av_slip[b->friction[j] != 0]);
        double Pib = vr < 0.0 ? sph_artificial_viscosity(
                                    alpha, beta, h, h2, vr, r2,
                                    0.5 * (ci + sph_eos_sound(rb, b->rho0[j], c0)), 0.5 * (ri + rb))
                              : 0.0;
        double coef = mb * (Pi + b->p[j] / (rb * rb) + Pib);
        const double a0[3] = {acc[0], acc[1], acc[2]};
        acc[0] -= coef * gw[0];
        acc[1] -= coef * gw[1];
        acc[2] -= coef * gw[2];
        if (plastic) {
          /* the pressure part and the normals, for the friction bound: as the
           * change of acc, so that the compiler shares no product with it
           * (a shared coef * gw would no longer be fused into acc's update,
           * and the other models' sums would change in their last bits) */
          for (int d = 0; d < 3; d++) wp[d] += acc[d] - a0[d];
          wn[0] -= b->nx[j] * F, wn[1] -= b->ny[j] * F, wn[2] -= b->nz[j] * F;
        }
        if (plastic && wall_shear && b->friction[j]) {
          /* the elasto-plastic model: its damping viscosity (Morris's form)
           * and the stress, the shear that the friction boundary bounds
           * (coulomb_bound) */
          double cm = mb * 2.0 * mui / (ri * rb) * r2 * F / (r2 + 0.01 * h2);
          double S[T_N], o[3];
          for (int tt = 0; tt < T_N; tt++) S[tt] = ti[tt] + b->tau[tt][j] / (rb * rb);
          tensor_dot(S, gw, o);
          const double bv[3] = {b->vx[j], b->vy[j], b->vz[j]};
          for (int d = 0; d < 3; d++) ws[d] += mb * o[d] + cm * (vi[d] - bv[d]);
        } else if (viscous && morris && wall_shear && b->friction[j]) {
          /* the wall moves at the Adami no-slip velocity and takes mu_i */
          double cm = mb * 2.0 * mui / (ri * rb) * r2 * F / (r2 + 0.01 * h2);
          acc[0] += cm * (vi[0] - b->vx[j]);
          acc[1] += cm * (vi[1] - b->vy[j]);
          acc[2] += cm * (vi[2] - b->vz[j]);
        } else if (viscous && wall_shear && b->friction[j]) {
          double S[T_N], o[3];
          double irb2 = 1.0 / (rb * rb);
          for (int tt = 0; tt < T_N; tt++) S[tt] = ti[tt] + b->tau[tt][j] * irb2;
          tensor_dot(S, gw, o);
          acc[0] += mb * o[0];
          acc[1] += mb * o[1];
          acc[2] += mb * o[2];
        }
      }
    }
    if (plastic) {
      double nb[3];
      coulomb_bound(s->mat[f->mat[i]].tan_phi_basal, wp, wn, ws, acc, nb, &f->wall_r[i]);
      for (int d = 0; d < 3; d++) f->wall_n[d][i] = nb[d];
    }
    f->ax[i] = acc[0];
    f->ay[i] = acc[1];
    f->az[i] = acc[2] - grav;
    f->drho[i] = drho;
    f->wall_gap[i] = gap;
    f->wall_kind[i] = gap_kind;
  }
}
