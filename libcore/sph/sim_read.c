/* What a scene's state holds, copied out in the input's particle order
 * (lsph/solver.h): the fluid (the current state or the last good one), the
 * elasto-plastic model's strains, stress and yield ratio, and the pressure
 * near a point. */
#include <math.h>
#include <stddef.h>

#include "eos.h"
#include "plasticity.h"
#include "state.h"

int lsph_sim_fluid(const lsph_sim *s, int which, lsph_fluid *out) {
  const sph_fluid_state *f = &s->f;
  if (lsph_fluid_alloc(out, f->n)) return LSPH_ENOMEM;
  int old = which == 1 && s->have_good;
  for (size_t i = 0; i < f->n; i++) {
    size_t o = (size_t)f->id[i];
    out->x[o] = old ? f->x0[i] : f->x[i];
    out->y[o] = old ? f->y0[i] : f->y[i];
    out->z[o] = old ? f->z0[i] : f->z[i];
    out->vx[o] = old ? f->vx0[i] : f->vx[i];
    out->vy[o] = old ? f->vy0[i] : f->vy[i];
    out->vz[o] = old ? f->vz0[i] : f->vz[i];
    out->rho[o] = old ? f->rho_0[i] : f->rho[i];
    out->p[o] = sph_eos_pressure(out->rho[o], sph_rho_ref(s, i), s->c0);
    out->m[o] = f->m[i];
    out->material[o] = f->mat[i];
  }
  return LSPH_OK;
}

int lsph_sim_is_plastic(const lsph_sim *s) { return s->plastic; }

int lsph_sim_plastic_strain(const lsph_sim *s, double *shear, double *volume, lsph_error *e) {
  if (!s->plastic)
    return lsph_fail(e, LSPH_EUSAGE, "plastic strain: the run is not elasto-plastic");
  const sph_fluid_state *f = &s->f;
  for (size_t i = 0; i < f->n; i++) {
    const size_t o = (size_t)f->id[i];
    if (shear) shear[o] = f->gp[i];
    if (volume) volume[o] = f->evp[i];
  }
  return LSPH_OK;
}

int lsph_sim_plastic_state(const lsph_sim *s, int which, double *stress, double *yield,
                           lsph_error *e) {
  if (!s->plastic)
    return lsph_fail(e, LSPH_EUSAGE, "stress: the run is not elasto-plastic");
  const sph_fluid_state *f = &s->f;
  const int old = which == 1 && s->have_good;
  /* XDMF's Tensor6 order of the components T_XX..T_YZ */
  static const int order[T_N] = {T_XX, T_XY, T_XZ, T_YY, T_YZ, T_ZZ};
  for (size_t i = 0; i < f->n; i++) {
    const size_t o = (size_t)f->id[i];
    double sg[T_N];
    for (int t = 0; t < T_N; t++) sg[t] = old ? f->sig0[t][i] : f->sig[t][i];
    if (stress)
      for (int k = 0; k < T_N; k++) stress[T_N * o + k] = sg[order[k]];
    if (yield) {
      const sph_material_row *m = &s->mat[f->mat[i]];
      const double rho = old ? f->rho_0[i] : f->rho[i];
      const double ty = sph_ep_strength(m->cohesion, m->tan_phi,
                                        sph_eos_pressure(rho, sph_rho_ref(s, i), s->c0));
      const double j = sph_ep_sqrt_j2(sg);
      yield[o] = ty > 0 ? j / ty : (j > 0 ? 1.0 : 0.0);
    }
  }
  return LSPH_OK;
}

double lsph_sim_probe_pressure(const lsph_sim *s, double x, double y, double z, double r) {
  const sph_fluid_state *f = &s->f;
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < f->n; i++) {
    double dx = f->x[i] - x, dy = f->y[i] - y, dz = f->z[i] - z;
    if (dx * dx + dy * dy + dz * dz <= r * r) {
      sum += sph_eos_pressure(f->rho[i], sph_rho_ref(s, i), s->c0);
      n++;
    }
  }
  return n ? sum / (double)n : NAN;
}
