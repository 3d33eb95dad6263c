/* Predictor-corrector, paper eqs (25)-(27), with positions moved alongside:
 *   predictor:  rho* = rho^n + dt/2 drho^n,  v* = v^n + dt/2 a^n,
 *               x* = x^n + dt/2 v^n;           evaluate the rates at *;
 *   corrector:  rho' = rho^n + dt/2 drho*,   v' = v^n + dt/2 a*,
 *               x' = x^n + dt/2 v';
 *   final:      rho^{n+1} = 2 rho' - rho^n,  v^{n+1} = 2 v' - v^n,
 *               x^{n+1} = 2 x' - x^n = x^n + dt (v^n + v^{n+1}) / 2.
 * With the pc integrator the rates at n come from an evaluation at n
 * (sim.c, prepare): two evaluations a step. With pec the predictor takes
 * the rates of the last step's mid-point instead, a* of step n-1 for a^n
 * (predict-evaluate-correct, as PySPH's PECIntegrator): one evaluation a
 * step. The positions' predictor takes v^n either way, so for forces of
 * the positions alone the two are the same step; what lags is the
 * prediction of v and rho (docs/solver.md, "Time integration"). */
#include <stdlib.h>
#include <string.h>

#include "eos.h"
#include "plasticity.h"
#include "state.h"

/* The elasto-plastic stress of particle i moved as its density is
 * (predictor: from sig0 by h dsig; corrector: 2 (sig0 + h dsig) - sig0,
 * with h = dt/2, the form of eqs 25-27), each stage returned onto the yield
 * surface at the pressure of the stage's density (plasticity.h); a density
 * below the reference density (rho0, less the dilation) is raised to it
 * (the tension cut-off, p >= 0): a mass that opens does not pull. The
 * corrector also adds the step's plastic shear strain and dilation. */
static void stress_stage(lsph_sim *s, size_t i, double h, int corrector) {
  sph_fluid_state *f = &s->f;
  const sph_material_row *m = &s->mat[f->mat[i]];
  const double r0 = sph_rho_ref(s, i);
  if (f->rho[i] < r0) f->rho[i] = r0; /* the tension cut-off */
  const double p = sph_eos_pressure(f->rho[i], r0, s->c0);
  double sg[T_N];
  if (corrector) { /* the step's plastic flow and dilation, from its elastic trial */
    for (int t = 0; t < T_N; t++) sg[t] = f->sig0[t][i] + 2.0 * h * f->dsig[t][i];
    sph_ep_flow(sg, m, p, &f->gp[i], &f->evp[i]);
  }
  for (int t = 0; t < T_N; t++) sg[t] = f->sig0[t][i] + h * f->dsig[t][i];
  if (corrector) {
    sph_ep_return(sg, m->cohesion, m->tan_phi, p);
    for (int t = 0; t < T_N; t++) sg[t] = 2.0 * sg[t] - f->sig0[t][i];
  }
  sph_ep_return(sg, m->cohesion, m->tan_phi, p);
  for (int t = 0; t < T_N; t++) f->sig[t][i] = sg[t];
}

int sph_integrate(lsph_sim *s, double dt, lsph_error *e) {
  sph_fluid_state *f = &s->f;
  const size_t n = f->n;
  const double hdt = 0.5 * dt;
  const int plastic = s->plastic;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; i++) {
    f->x0[i] = f->x[i];
    f->y0[i] = f->y[i];
    f->z0[i] = f->z[i];
    f->vx0[i] = f->vx[i];
    f->vy0[i] = f->vy[i];
    f->vz0[i] = f->vz[i];
    f->rho_0[i] = f->rho[i];
    f->x[i] += hdt * f->vx[i];
    f->y[i] += hdt * f->vy[i];
    f->z[i] += hdt * f->vz[i];
    f->vx[i] += hdt * f->ax[i];
    f->vy[i] += hdt * f->ay[i];
    f->vz[i] += hdt * f->az[i];
    f->rho[i] += hdt * f->drho[i];
    if (plastic) {
      for (int t = 0; t < T_N; t++) f->sig0[t][i] = f->sig[t][i];
      stress_stage(s, i, hdt, 0);
    }
  }
  s->have_good = 1;
  s->good_time = s->time;
  int rc = sph_guard_finite(s, "predictor", e);
  if (rc) return rc;
  const int pec = s->c.integrator == LSPH_INTEGRATOR_PEC;
  rc = sph_evaluate(s, pec, e);
  if (rc) return rc;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; i++) {
    double vx = f->vx0[i] + hdt * f->ax[i];
    double vy = f->vy0[i] + hdt * f->ay[i];
    double vz = f->vz0[i] + hdt * f->az[i];
    double rh = f->rho_0[i] + hdt * f->drho[i];
    f->x[i] = f->x0[i] + dt * vx;
    f->y[i] = f->y0[i] + dt * vy;
    f->z[i] = f->z0[i] + dt * vz;
    f->vx[i] = 2.0 * vx - f->vx0[i];
    f->vy[i] = 2.0 * vy - f->vy0[i];
    f->vz[i] = 2.0 * vz - f->vz0[i];
    f->rho[i] = 2.0 * rh - f->rho_0[i];
    if (plastic) stress_stage(s, i, hdt, 1);
  }
  if (s->dim == 2)
    for (size_t i = 0; i < n; i++) f->y[i] = f->vy[i] = 0.0;
  sph_terrain_hold(s);
  s->time += dt;
  s->steps++;
  s->evaluated = 0;
  s->lagged = pec;
  return LSPH_OK;
}

/* a[k] = a[ord[k]] for an array of n elements of size bytes, through tmp
 * (an element is copied as the integer of its size: bit for bit) */
static inline void permute(void *a, size_t size, const size_t *ord, size_t n, void *tmp) {
  switch (size) {
  case 8: {
    uint64_t *v = a, *t = tmp;
    for (size_t k = 0; k < n; k++) t[k] = v[ord[k]];
    break;
  }
  case 4: {
    uint32_t *v = a, *t = tmp;
    for (size_t k = 0; k < n; k++) t[k] = v[ord[k]];
    break;
  }
  default: {
    uint8_t *v = a, *t = tmp;
    for (size_t k = 0; k < n; k++) t[k] = v[ord[k]];
    break;
  }
  }
  memcpy(a, tmp, n * size);
}

/* Sort the fluid arrays into cell order (the order of the last binning):
 * every field of fluid_fields.h marked SPH_KEPT (the state, and what an
 * evaluation leaves for the next step); the fresh ones are derived anew. */
void sph_reorder(lsph_sim *s) {
  sph_fluid_state *f = &s->f;
  const size_t n = f->n;
  if (!n || !s->cells.fitem) return;
  const size_t *ord = s->cells.fitem;
  void *tmp = s->scratch;
#define REORDER_SCALAR(type, name, n_, model, kept, ck, col, units, desc)                       \
  if (kept == SPH_KEPT && (model == SPH_ALL || s->plastic))                                     \
    permute(f->name, sizeof(type), ord, n, tmp);
#define REORDER_VECTOR(type, name, n_, model, kept, ck, col, units, desc)                       \
  for (int k = 0; k < n_ && kept == SPH_KEPT && (model == SPH_ALL || s->plastic); k++)          \
    permute(f->name[k], sizeof(type), ord, n, tmp);
  SPH_FLUID_SCALARS(REORDER_SCALAR)
  SPH_FLUID_VECTORS(REORDER_VECTOR)
#undef REORDER_SCALAR
#undef REORDER_VECTOR
  s->evaluated = 0;
  s->pairs.valid = 0;
}
