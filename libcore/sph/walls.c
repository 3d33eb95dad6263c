/* The boundary passes of one evaluation, over the active boundary only
 * (particles in cells next to fluid), each a gather over its fluid
 * neighbours from the lists of the evaluation (pairs.h).
 *
 * Adami et al. 2012 generalized wall condition (paper eq 21), static walls:
 *   p_b = sum_f (p_f + rho_f (g - a_b).(x_b - x_f)) W_bf / sum_f W_bf,
 * clipped at 0 (a wall never pulls the flow); rho_b from the inverse Tait
 * EOS with the kernel-weighted rho0 of the neighbouring materials; the
 * no-slip velocity v_b = 2 v_wall - sum v_f W / sum W, used in the velocity
 * gradient of friction walls. Friction boundary, eq (22): the wall shear
 * stress tau_b = sum tau_f W / sum W. */
#include <math.h>

#include "eos.h"
#include "state.h"
#include "viscosity.h"

/* The list of active boundary particle q (indices and kernel values),
 * fetched while the particles before it are summed: the rows are short and
 * far apart, a cache miss each for the hardware prefetcher. */
SPH_PREFETCH_INLINE void prefetch_list(const sph_pairs *P, size_t q) {
  const int n = P->bf_n[q];
  sph_pairs_prefetch(P->bf_i + q * (size_t)P->slots_bf, n * sizeof *P->bf_i, 0);
  sph_pairs_prefetch(P->bf_w + q * (size_t)P->slots_bf, n * sizeof *P->bf_w, 0);
}

void sph_wall_extrapolate(lsph_sim *s) {
  const sph_fluid_state *f = &s->f;
  sph_boundary_state *b = &s->b;
  const sph_cells *g = &s->cells;
  const sph_pairs *P = &s->pairs;
  const double grav = s->gravity, c0 = s->c0;
  const double rho0_default = s->mat[0].rho0;
#pragma omp parallel for schedule(dynamic, 64)
  for (size_t q = 0; q < g->nbactive; q++) {
    size_t j = g->bactive[q];
    prefetch_list(P, q + 2 < g->nbactive ? q + 2 : q);
    double sw = 0, sp = 0, sv[3] = {0, 0, 0}, sr0 = 0;
    const uint32_t *fi = P->bf_i + q * (size_t)P->slots_bf;
    const double *fw = P->bf_w + q * (size_t)P->slots_bf;
    for (int n = 0, nn = P->bf_n[q]; n < nn; n++) {
      size_t i = fi[n];
      double dz = b->z[j] - f->z[i];
      double w = fw[n];
      sw += w;
      /* (g - a_wall) . r_bf with g = (0, 0, -grav), a_wall = 0 */
      sp += (f->p[i] - f->rho[i] * grav * dz) * w;
      sv[0] += f->vx[i] * w;
      sv[1] += f->vy[i] * w;
      sv[2] += f->vz[i] * w;
      sr0 += s->mat[f->mat[i]].rho0 * w;
    }
    b->sumw[j] = sw;
    if (sw > 0.0) {
      double p = sp / sw;
      b->p[j] = p > 0.0 ? p : 0.0;
      b->rho0[j] = sr0 / sw;
      b->vx[j] = -sv[0] / sw;
      b->vy[j] = -sv[1] / sw;
      b->vz[j] = -sv[2] / sw;
    } else {
      b->p[j] = 0.0;
      b->rho0[j] = rho0_default;
      b->vx[j] = b->vy[j] = b->vz[j] = 0.0;
    }
    b->rho[j] = sph_eos_density(b->p[j], b->rho0[j], c0);
  }
}

void sph_wall_stress(lsph_sim *s) {
  const sph_fluid_state *f = &s->f;
  sph_boundary_state *b = &s->b;
  const sph_cells *g = &s->cells;
  const sph_pairs *P = &s->pairs;
  if (s->c.free_slip || !s->viscous) return; /* tau_b stays 0 */
#pragma omp parallel for schedule(dynamic, 64)
  for (size_t q = 0; q < g->nbactive; q++) {
    size_t j = g->bactive[q];
    double st[T_N] = {0};
    prefetch_list(P, q + 2 < g->nbactive ? q + 2 : q);
    if (b->friction[j] && b->sumw[j] > 0.0) {
      const uint32_t *fi = P->bf_i + q * (size_t)P->slots_bf;
      const double *fw = P->bf_w + q * (size_t)P->slots_bf;
      for (int n = 0, nn = P->bf_n[q]; n < nn; n++) {
        size_t i = fi[n];
        double w = fw[n];
        for (int tt = 0; tt < T_N; tt++) st[tt] += f->tau[tt][i] * w;
      }
      for (int tt = 0; tt < T_N; tt++) st[tt] /= b->sumw[j];
    }
    for (int tt = 0; tt < T_N; tt++) b->tau[tt][j] = st[tt];
  }
}

/* The force the fluid puts on obstacle boundaries (kind 1): minus the sum of
 * the pressure, artificial-viscosity and wall-shear forces the obstacle
 * particles put on the fluid. Per-particle gathers, then a serial sum. */
void sph_wall_obstacle_force(lsph_sim *s, double out[3]) {
  const sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  const sph_cells *g = &s->cells;
  const sph_pairs *P = &s->pairs;
  const sph_kernel *k = &s->k;
  const double h = k->h, h2 = h * h, c0 = s->c0;
  const int wall_shear = !s->c.free_slip;
  out[0] = out[1] = out[2] = 0.0;
  for (size_t q = 0; q < g->nbactive; q++) {
    size_t j = g->bactive[q];
    if (b->kind[j] != LSPH_BND_OBSTACLE || b->sumw[j] <= 0.0) continue;
    double rb = b->rho[j], mb = b->rho0[j] * b->vol[j];
    double Pb = b->p[j] / (rb * rb);
    double cb = sph_eos_sound(rb, b->rho0[j], c0);
    const uint32_t *fi = P->bf_i + q * (size_t)P->slots_bf;
    const double *fF = P->bf_f + q * (size_t)P->slots_bf;
    {
      for (int n = 0, nn = P->bf_n[q]; n < nn; n++) {
        size_t i = fi[n];
        double dx[3] = {f->x[i] - b->x[j], f->y[i] - b->y[j], f->z[i] - b->z[j]};
        double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
        double F = fF[n];
        double gw[3] = {dx[0] * F, dx[1] * F, dx[2] * F};
        double ri = f->rho[i], mi = f->m[i];
        const double vi[3] = {f->vx[i], f->vy[i], f->vz[i]};
        double vr = sph_wall_approach(vi, dx, b->nx[j], b->ny[j], b->nz[j],
                                      sph_wall_av_slip(wall_shear, b->friction[j], s->plastic));
        double visc = vr < 0.0 ? sph_artificial_viscosity(
                                     s->c.alpha_pi, s->c.beta_pi, h, h2, vr, r2,
                                     0.5 * (sph_eos_sound(ri, s->mat[f->mat[i]].rho0, c0) + cb),
                                     0.5 * (ri + rb))
                               : 0.0;
        double coef = mi * mb * (f->p[i] / (ri * ri) + Pb + visc);
        double fo[3] = {coef * gw[0], coef * gw[1], coef * gw[2]};
        if (wall_shear && b->friction[j]) {
          double S[T_N];
          for (int tt = 0; tt < T_N; tt++)
            S[tt] = f->tau[tt][i] / (ri * ri) + b->tau[tt][j] / (rb * rb);
          double o[3] = {S[T_XX] * gw[0] + S[T_XY] * gw[1] + S[T_XZ] * gw[2],
                         S[T_XY] * gw[0] + S[T_YY] * gw[1] + S[T_YZ] * gw[2],
                         S[T_XZ] * gw[0] + S[T_YZ] * gw[1] + S[T_ZZ] * gw[2]};
          if (s->plastic) {
            /* its damping viscosity, and the Coulomb bound the fluid
             * particle took (forces.c) */
            double cm = 2.0 * f->mu[i] / (ri * rb) * r2 * F / (r2 + 0.01 * h2);
            const double bv[3] = {b->vx[j], b->vy[j], b->vz[j]};
            for (int d = 0; d < 3; d++) o[d] += cm * (vi[d] - bv[d]);
            const double n[3] = {f->wall_n[0][i], f->wall_n[1][i], f->wall_n[2][i]};
            double on = o[0] * n[0] + o[1] * n[1] + o[2] * n[2];
            for (int d = 0; d < 3; d++) o[d] = on * n[d] + f->wall_r[i] * (o[d] - on * n[d]);
          }
          for (int d = 0; d < 3; d++) fo[d] -= mi * mb * o[d];
        }
        for (int d = 0; d < 3; d++) out[d] += fo[d];
      }
    }
  }
}
