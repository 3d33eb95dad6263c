/* The fluid passes of one evaluation, each a gather over neighbours (no
 * scattered sums, so results do not depend on the thread count), over the
 * neighbour lists of the evaluation (pairs.h):
 *  1. pressure from the Tait EOS (eq 11), and the per-particle factors of
 *     the pair sums (volume, p/rho^2, sound speed);
 *  2. the kernel gradients of the fluid's pairs at the current positions
 *     (stored in the lists for pass 3), velocity gradient (fluid + friction
 *     walls with the Adami no-slip
 *     velocity), strain rate, effective viscosity, viscous stress
 *     tau = 2 mu_eff D' (D' the deviatoric strain rate), the renormalised
 *     density gradient for delta-SPH, and the distance to the nearest fluid
 *     neighbour (for the pairing guard);
 *  3. the rates: continuity with delta-SPH (eqs 7-8) and momentum (eqs 9-10,
 *     23-24, or with --viscous-form morris the viscous part as Morris et al.
 *     1997's Laplacian with mu_eff) with gravity. */
#include <math.h>

#include "eos.h"
#include "rheology.h"
#include "state.h"
#include "viscosity.h"

void sph_fluid_pressure(lsph_sim *s) {
  sph_fluid_state *f = &s->f;
  const double c0 = s->c0;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < f->n; i++) {
    double rho = f->rho[i], rho0 = s->mat[f->mat[i]].rho0;
    f->p[i] = sph_eos_pressure(rho, rho0, c0);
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

void sph_fluid_gradients(lsph_sim *s) {
  sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  sph_pairs *P = &s->pairs;
  const sph_kernel *k = &s->k;
  const double sup2 = k->support2;
  const int dim = s->dim;
  const int marrone = s->c.delta_form == LSPH_DELTA_MARRONE;
  const int wall_shear = !s->c.free_slip;
  const double ratio = s->c.mu0_ratio, floor_ = s->c.shear_floor;
  const int model = s->c.rheology;
#pragma omp parallel for schedule(dynamic, 64)
  for (size_t i = 0; i < f->n; i++) {
    if (f->frozen[i]) continue; /* held at rest: its values stand (rest.c) */
    const double xi = f->x[i], yi = f->y[i], zi = f->z[i];
    const double vi[3] = {f->vx[i], f->vy[i], f->vz[i]};
    const double ri = f->rho[i];
    double G[3][3] = {{0}}, M[3][3] = {{0}}, gr[3] = {0, 0, 0};
    double near2 = INFINITY;
    const uint32_t *fj = P->ff_j + i * (size_t)P->slots_ff;
    double *fF = P->ff_f + i * (size_t)P->slots_ff;
    for (int n = 0, nn = P->ff_n[i]; n < nn; n++) {
      size_t j = fj[n];
      double dx[3] = {xi - f->x[j], yi - f->y[j], zi - f->z[j]};
      double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      if (r2 < near2) near2 = r2;
      double F = r2 < sup2 ? sph_kernel_f(k, sqrt(r2)) : 0.0;
      fF[n] = F;
      if (F == 0.0) continue;
      double gw[3] = {dx[0] * F, dx[1] * F, dx[2] * F};
      double Vj = f->vol[j];
      double dv[3] = {f->vx[j] - vi[0], f->vy[j] - vi[1], f->vz[j] - vi[2]};
      for (int a = 0; a < 3; a++)
        for (int bb = 0; bb < 3; bb++) G[a][bb] += Vj * dv[a] * gw[bb];
      if (marrone) {
        double dr = Vj * (f->rho[j] - ri);
        for (int a = 0; a < 3; a++) {
          gr[a] += dr * gw[a];
          for (int bb = 0; bb < 3; bb++) M[a][bb] -= Vj * dx[a] * gw[bb];
        }
      }
    }
    const uint32_t *bj = P->fb_j + i * (size_t)P->slots_fb;
    double *bF = P->fb_f + i * (size_t)P->slots_fb;
    for (int n = 0, nn = P->fb_n[i]; n < nn; n++) {
      size_t j = bj[n];
      double dx[3] = {xi - b->x[j], yi - b->y[j], zi - b->z[j]};
      double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      double F = r2 < sup2 ? sph_kernel_f(k, sqrt(r2)) : 0.0;
      bF[n] = F;
      if (F == 0.0) continue;
      double gw[3] = {dx[0] * F, dx[1] * F, dx[2] * F};
      double Vj = b->vol[j];
      if (wall_shear && b->friction[j]) {
        double dv[3] = {b->vx[j] - vi[0], b->vy[j] - vi[1], b->vz[j] - vi[2]};
        for (int a = 0; a < 3; a++)
          for (int bb = 0; bb < 3; bb++) G[a][bb] += Vj * dv[a] * gw[bb];
      }
      if (marrone) {
        double dr = Vj * (b->rho[j] - ri);
        for (int a = 0; a < 3; a++) {
          gr[a] += dr * gw[a];
          for (int bb = 0; bb < 3; bb++) M[a][bb] -= Vj * dx[a] * gw[bb];
        }
      }
    }
    /* strain rate D = (G + G^T)/2, deviatoric in the space dimension */
    double D[T_N];
    D[T_XX] = G[0][0];
    D[T_YY] = dim == 2 ? 0.0 : G[1][1];
    D[T_ZZ] = G[2][2];
    D[T_XY] = dim == 2 ? 0.0 : 0.5 * (G[0][1] + G[1][0]);
    D[T_XZ] = 0.5 * (G[0][2] + G[2][0]);
    D[T_YZ] = dim == 2 ? 0.0 : 0.5 * (G[1][2] + G[2][1]);
    double tr = (D[T_XX] + D[T_YY] + D[T_ZZ]) / dim;
    D[T_XX] -= tr;
    D[T_ZZ] -= tr;
    if (dim == 3) D[T_YY] -= tr;
    double dd = D[T_XX] * D[T_XX] + D[T_YY] * D[T_YY] + D[T_ZZ] * D[T_ZZ] +
                2.0 * (D[T_XY] * D[T_XY] + D[T_XZ] * D[T_XZ] + D[T_YZ] * D[T_YZ]);
    double gdot = sqrt(2.0 * dd);
    const sph_material_row *mr = &s->mat[f->mat[i]];
    double tau_y = sph_yield_stress(mr->cohesion, mr->tan_phi, f->p[i]);
    double mu = sph_effective_viscosity(model, mr->mu_b, ratio, floor_, tau_y, gdot);
    f->gdot[i] = gdot;
    f->mu[i] = mu;
    f->near2[i] = near2;
    for (int t = 0; t < T_N; t++) {
      f->tau[t][i] = 2.0 * mu * D[t];
      f->tau_rho2[t][i] = f->tau[t][i] / (ri * ri);
    }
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

void sph_fluid_rates(lsph_sim *s) {
  sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  const sph_pairs *P = &s->pairs;
  const double h = s->k.h, h2 = h * h;
  const double c0 = s->c0;
  const double alpha = s->c.alpha_pi, beta = s->c.beta_pi;
  const int delta = s->c.delta_form != LSPH_DELTA_NONE;
  const int marrone = s->c.delta_form == LSPH_DELTA_MARRONE;
  const double dcoef = s->c.delta_xi * h * c0, deps = s->c.delta_eps * h2;
  const int wall_shear = !s->c.free_slip;
  const int morris = s->c.viscous_form == LSPH_VISCOUS_MORRIS;
  const double grav = s->gravity;
  int viscous = 0;
  for (size_t q = 0; q < s->nmat; q++)
    if (s->mat[q].mu_b > 0) viscous = 1;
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
    const double gi[3] = {marrone ? f->grho[0][i] : 0, marrone ? f->grho[1][i] : 0,
                          marrone ? f->grho[2][i] : 0};
    double acc[3] = {0, 0, 0}, drho = 0.0;
    double best_r2 = s->k.support2, gap = INFINITY; /* within the support only */
    const uint32_t *fj = P->ff_j + i * (size_t)P->slots_ff;
    const double *fF = P->ff_f + i * (size_t)P->slots_ff;
    for (int n = 0, nn = P->ff_n[i]; n < nn; n++) {
      size_t j = fj[n];
      double dx[3] = {xi - f->x[j], yi - f->y[j], zi - f->z[j]};
      double F = fF[n];
      if (F == 0.0) continue; /* a pair of the lists' skin */
      double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      double gw[3] = {dx[0] * F, dx[1] * F, dx[2] * F};
      double rj = f->rho[j], mj = f->m[j];
      double vij[3] = {vi[0] - f->vx[j], vi[1] - f->vy[j], vi[2] - f->vz[j]};
      drho += mj * (vij[0] * gw[0] + vij[1] * gw[1] + vij[2] * gw[2]);
      if (delta) {
        double psi = 2.0 * (rj - ri);
        if (marrone)
          psi += (gi[0] + f->grho[0][j]) * dx[0] + (gi[1] + f->grho[1][j]) * dx[1] +
                 (gi[2] + f->grho[2][j]) * dx[2];
        drho -= dcoef * psi * r2 * F / (r2 + deps) * f->vol[j];
      }
      double vr = vij[0] * dx[0] + vij[1] * dx[1] + vij[2] * dx[2];
      double Pij = sph_artificial_viscosity(alpha, beta, h, h2, vr, r2,
                                            0.5 * (ci + f->sound[j]), 0.5 * (ri + rj));
      double coef = mj * (Pi + f->p_rho2[j] + Pij);
      acc[0] -= coef * gw[0];
      acc[1] -= coef * gw[1];
      acc[2] -= coef * gw[2];
      if (viscous && morris) {
        /* Morris et al. 1997: m_j (mu_i + mu_j) x.gradW / (rho_i rho_j (r^2 + 0.01 h^2)) v_ij */
        double cm = mj * (mui + f->mu[j]) / (ri * rj) * r2 * F / (r2 + 0.01 * h2);
        acc[0] += cm * vij[0];
        acc[1] += cm * vij[1];
        acc[2] += cm * vij[2];
      } else if (viscous) {
        double S[T_N], o[3];
        for (int tt = 0; tt < T_N; tt++) S[tt] = ti[tt] + f->tau_rho2[tt][j];
        tensor_dot(S, gw, o);
        acc[0] += mj * o[0];
        acc[1] += mj * o[1];
        acc[2] += mj * o[2];
      }
    }
    const uint32_t *bj = P->fb_j + i * (size_t)P->slots_fb;
    const double *bF = P->fb_f + i * (size_t)P->slots_fb;
    for (int n = 0, nn = P->fb_n[i]; n < nn; n++) {
      size_t j = bj[n];
      double dx[3] = {xi - b->x[j], yi - b->y[j], zi - b->z[j]};
      double F = bF[n];
      if (F == 0.0) continue; /* a pair of the lists' skin */
      double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      if (b->layer[j] == 0 && r2 < best_r2) {
        best_r2 = r2;
        gap = dx[0] * b->nx[j] + dx[1] * b->ny[j] + dx[2] * b->nz[j];
      }
      double gw[3] = {dx[0] * F, dx[1] * F, dx[2] * F};
      double rb = b->rho[j], mb = b->rho0[j] * b->vol[j];
      drho += mb * (vi[0] * gw[0] + vi[1] * gw[1] + vi[2] * gw[2]);
      double vr = sph_wall_approach(vi, dx, b->nx[j], b->ny[j], b->nz[j],
                                    !(wall_shear && b->friction[j]));
      double Pib = vr < 0.0 ? sph_artificial_viscosity(
                                  alpha, beta, h, h2, vr, r2,
                                  0.5 * (ci + sph_eos_sound(rb, b->rho0[j], c0)), 0.5 * (ri + rb))
                            : 0.0;
      double coef = mb * (Pi + b->p[j] / (rb * rb) + Pib);
      acc[0] -= coef * gw[0];
      acc[1] -= coef * gw[1];
      acc[2] -= coef * gw[2];
      if (viscous && morris && wall_shear && b->friction[j]) {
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
    f->ax[i] = acc[0];
    f->ay[i] = acc[1];
    f->az[i] = acc[2] - grav;
    f->drho[i] = drho;
    f->wall_gap[i] = gap;
  }
}
