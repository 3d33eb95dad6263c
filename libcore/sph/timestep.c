/* Time step, paper eq (28), recomputed every step from the current maxima:
 *   dt = min(cfl h / (c_max + |v|_max), visc h^2 / nu_max, force sqrt(h / |a|_max))
 * with c the local sound speed, nu = mu_eff / rho, and |a| the largest
 * acceleration (gravity included) instead of the paper's |g|. */
#include <math.h>

#include "eos.h"
#include "state.h"
#include "plasticity.h"

double sph_time_step(lsph_sim *s, int *limit) {
  const sph_fluid_state *f = &s->f;
  double cmax = 0, v2max = 0, numax = 0, a2max = 0;
#pragma omp parallel for schedule(static) reduction(max : cmax, v2max, numax, a2max)
  for (size_t i = 0; i < f->n; i++) {
    double c = sph_eos_sound(f->rho[i], sph_rho_ref(s, i), s->c0);
    /* the elasto-plastic model: the P-wave speed (plasticity.h) */
    if (s->plastic) c = sqrt(c * c + 4.0 * s->mat[f->mat[i]].shear_modulus / (3.0 * f->rho[i]));
    if (c > cmax) cmax = c;
    double v2 = f->vx[i] * f->vx[i] + f->vy[i] * f->vy[i] + f->vz[i] * f->vz[i];
    if (v2 > v2max) v2max = v2;
    double nu = f->mu[i] / f->rho[i];
    if (nu > numax) numax = nu;
    double a2 = f->ax[i] * f->ax[i] + f->ay[i] * f->ay[i] + f->az[i] * f->az[i];
    if (a2 > a2max) a2max = a2;
  }
  s->max_c = cmax;
  s->max_v = sqrt(v2max);
  s->max_nu = numax;
  s->max_a = sqrt(a2max);
  const double h = s->k.h;
  double dt = s->c.cfl * h / (cmax + s->max_v);
  int lim = LSPH_DT_CFL;
  if (numax > 0) {
    double dv = s->c.viscous_factor * h * h / numax;
    if (dv < dt) {
      dt = dv;
      lim = LSPH_DT_VISCOUS;
    }
  }
  if (s->max_a > 0) {
    double da = s->c.force_factor * sqrt(h / s->max_a);
    if (da < dt) {
      dt = da;
      lim = LSPH_DT_FORCE;
    }
  }
  if (limit) *limit = lim;
  return dt;
}
