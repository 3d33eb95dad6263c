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
 * below rho0 is raised to it (the tension cut-off, p >= 0): a mass that
 * opens does not pull. */
static void stress_stage(lsph_sim *s, size_t i, double h, int corrector) {
  sph_fluid_state *f = &s->f;
  const sph_material_row *m = &s->mat[f->mat[i]];
  if (f->rho[i] < m->rho0) f->rho[i] = m->rho0; /* the tension cut-off */
  const double p = sph_eos_pressure(f->rho[i], m->rho0, s->c0);
  double sg[T_N];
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

/* Sort the fluid arrays into cell order (the order of the last binning). */
void sph_reorder(lsph_sim *s) {
  sph_fluid_state *f = &s->f;
  const size_t n = f->n;
  if (!n || !s->cells.fitem) return;
  const size_t *ord = s->cells.fitem;
  double *tmp = s->scratch;
#define PERMUTE_D(a)                                          \
  do {                                                        \
    for (size_t k = 0; k < n; k++) tmp[k] = f->a[ord[k]];     \
    memcpy(f->a, tmp, n * sizeof *tmp);                       \
  } while (0)
  PERMUTE_D(x); PERMUTE_D(y); PERMUTE_D(z);
  PERMUTE_D(vx); PERMUTE_D(vy); PERMUTE_D(vz);
  PERMUTE_D(rho); PERMUTE_D(m);
  PERMUTE_D(x0); PERMUTE_D(y0); PERMUTE_D(z0);
  PERMUTE_D(vx0); PERMUTE_D(vy0); PERMUTE_D(vz0); PERMUTE_D(rho_0);
  PERMUTE_D(still);
  /* the rates and what the guards read, which a lagged step keeps */
  PERMUTE_D(ax); PERMUTE_D(ay); PERMUTE_D(az); PERMUTE_D(drho);
  PERMUTE_D(p); PERMUTE_D(mu); PERMUTE_D(wall_gap); PERMUTE_D(wall_kind); PERMUTE_D(near2);
  /* what a particle held at rest keeps for its neighbours (rest.c) */
  PERMUTE_D(gdot);
  for (int a = 0; a < 3; a++) PERMUTE_D(grho[a]);
  for (int t = 0; t < T_N; t++) {
    PERMUTE_D(tau[t]); PERMUTE_D(tau_rho2[t]);
  }
  if (s->plastic) { /* the stress of the state, its lagged rate, its wall bound */
    for (int t = 0; t < T_N; t++) {
      PERMUTE_D(sig[t]); PERMUTE_D(sig0[t]); PERMUTE_D(dsig[t]);
    }
    for (int a = 0; a < 3; a++) PERMUTE_D(wall_n[a]);
    PERMUTE_D(wall_r);
  }
#undef PERMUTE_D
  int64_t *ti = (int64_t *)tmp;
  for (size_t k = 0; k < n; k++) ti[k] = f->id[ord[k]];
  memcpy(f->id, ti, n * sizeof *ti);
  int32_t *tm = (int32_t *)tmp;
  for (size_t k = 0; k < n; k++) tm[k] = f->mat[ord[k]];
  memcpy(f->mat, tm, n * sizeof *tm);
  uint8_t *tb = (uint8_t *)tmp;
  for (size_t k = 0; k < n; k++) tb[k] = f->frozen[ord[k]];
  memcpy(f->frozen, tb, n);
  s->evaluated = 0;
  s->pairs.valid = 0;
}
