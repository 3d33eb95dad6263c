/* The elasto-plastic material (docs/solver.md, "Elasto-plastic"): after
 * Bui et al. 2008 (Int. J. Numer. Anal. Meth. Geomech. 32:1537), with the
 * pressure from the EOS of the weakly compressible scheme and a
 * hypoelastic, perfectly plastic deviatoric stress s:
 *
 *   Jaumann rate:  ds/dt = 2 G D' + W s - s W,
 *     D' = D - tr(D)/3 I the deviatoric strain rate (3D deviator; in 2D
 *     plane strain, D_yy = 0), W = (L - L^T)/2 the spin, L = grad v;
 *   yield, Drucker-Prager matched to Mohr-Coulomb in simple shear:
 *     sqrt(J2) <= tau_y = c + p tan(phi),  J2 = s:s / 2,
 *     so that a mass sheared along a plane with equal normal stresses
 *     mobilises tau = c + sigma_n tan(phi) on it (Coulomb's law, and the
 *     paper's eq 19 measured as the Cross model measures it);
 *   return mapping, non-associated: s is scaled back radially onto the
 *     yield surface;
 *   dilatancy psi (a material value, default 0: the plastic flow keeps the
 *     volume): the plastic shear strain of a step dilates the particle by
 *     tan(psi_m) per unit, psi_m falling to 0 at the critical state (the
 *     material's dilatancy limit of plastic volumetric strain, evp); the
 *     dilation enters the EOS as its reference density rho0 exp(-evp), so
 *     that the pressure follows the elastic volume change alone;
 *   tension cut-off: the mass takes no mean tension, p >= 0 (its density
 *     is held at rho0 or above: a mass that opens cracks, it does not
 *     pull), so the strength is tau_y = c + p tan(phi) >= c, the paper's
 *     eq 19 with p clipped at 0. It is the model's cure for SPH's
 *     tensile instability: no mean tension, so no pressure that pulls
 *     particles into clumps; tension is left to principal stresses of the
 *     deviator, at most about c. The price: a vertical cut stands to the
 *     tension-crack height 2 c / (rho g) tan(45 + phi/2), half the
 *     H_c = 4 c / (rho g) tan(45 + phi/2) of a material with tensile
 *     strength (docs/solver.md).
 * The time step adds the shear wave to the sound speed: the P-wave speed
 * sqrt(c^2 + 4 G / (3 rho)) enters the CFL condition. */
#ifndef LSPH_SPH_PLASTICITY_H
#define LSPH_SPH_PLASTICITY_H

#include <math.h>

#include "state.h"

/* The reference density of particle i's EOS: its material's rho0, less its
 * plastic dilation: rho0 exp(-evp) (exactly rho0 while evp is 0, and for
 * every model but the elasto-plastic one, which has no evp). */
static inline double sph_rho_ref(const lsph_sim *s, size_t i) {
  const double r0 = s->mat[s->f.mat[i]].rho0;
  const double *ev = s->f.evp;
  return ev && ev[i] != 0.0 ? r0 * exp(-ev[i]) : r0;
}

/* The Drucker-Prager strength sqrt(J2) at pressure p (p >= 0 after the
 * tension cut-off; below 0 it counts as 0). */
static inline double sph_ep_strength(double cohesion, double tan_phi, double p) {
  return cohesion + (p > 0.0 ? p : 0.0) * tan_phi;
}

/* sqrt(J2) of a deviatoric stress s (components T_XX..T_YZ). */
static inline double sph_ep_sqrt_j2(const double s[T_N]) {
  double d = s[T_XX] * s[T_XX] + s[T_YY] * s[T_YY] + s[T_ZZ] * s[T_ZZ] +
             2.0 * (s[T_XY] * s[T_XY] + s[T_XZ] * s[T_XZ] + s[T_YZ] * s[T_YZ]);
  return sqrt(0.5 * d);
}

/* The return mapping: s scaled back onto the yield surface at pressure p.
 * Returns 1 when s was at or beyond yield (plastic), 0 when elastic. */
static inline int sph_ep_return(double s[T_N], double cohesion, double tan_phi, double p) {
  double ty = sph_ep_strength(cohesion, tan_phi, p);
  double j = sph_ep_sqrt_j2(s);
  if (j <= ty) return 0;
  double r = j > 0.0 ? ty / j : 0.0;
  for (int t = 0; t < T_N; t++) s[t] *= r;
  return 1;
}

/* The plastic flow of one step: the step's elastic trial stress s_trial (s
 * at its start plus dt times its rate) beyond yield by sqrt(J2) - tau_y
 * flows by the plastic shear strain
 *   dgamma = (sqrt(J2) - tau_y) / (G + K tan(psi_m) tan(phi))
 * (in simple shear sqrt(J2) is the shear stress, so dgamma is the plastic
 * part of the engineering shear strain; the K term, with dilation only, is
 * the consistent linearisation: the dilation raises p by K dev, and tau_y
 * with it), and dilates by dev = tan(psi_m) dgamma, the mobilised angle
 *   tan(psi_m) = tan(psi) (1 - evp / limit)
 * falling to 0 at the critical state evp = limit (a dense soil sheared
 * dilates until it reaches its critical void ratio, then flows at constant
 * volume: Roscoe, Schofield & Wroth 1958; the linear decay is the simplest
 * such law, evp approaching the limit exponentially in the plastic shear
 * strain). Adds dgamma to *gp and dev to *evp. */
static inline void sph_ep_flow(const double s_trial[T_N], const sph_material_row *m, double p,
                               double *gp, double *evp) {
  const double j = sph_ep_sqrt_j2(s_trial), ty = sph_ep_strength(m->cohesion, m->tan_phi, p);
  if (j <= ty) return;
  const double tm = m->tan_psi > 0.0 && m->dilatancy_limit > *evp
                        ? m->tan_psi * (1.0 - *evp / m->dilatancy_limit)
                        : 0.0;
  const double dg = (j - ty) / (m->shear_modulus + m->bulk_modulus * tm * m->tan_phi);
  *gp += dg;
  *evp += tm * dg;
}

/* The Jaumann rate of s: 2 G D' + W s - s W, with D' the deviatoric strain
 * rate (components T_XX..T_YZ) and the spin w = (L - L^T)/2 given by its
 * three components w_xy, w_xz, w_yz (w_ab = (dv_a/dx_b - dv_b/dx_a)/2). */
static inline void sph_ep_rate(const double s[T_N], const double Dd[T_N], const double w[3],
                               double G, double out[T_N]) {
  /* full matrices: S symmetric, W antisymmetric */
  const double S[3][3] = {{s[T_XX], s[T_XY], s[T_XZ]},
                          {s[T_XY], s[T_YY], s[T_YZ]},
                          {s[T_XZ], s[T_YZ], s[T_ZZ]}};
  const double W[3][3] = {{0.0, w[0], w[1]}, {-w[0], 0.0, w[2]}, {-w[1], -w[2], 0.0}};
  static const int ia[T_N] = {0, 1, 2, 0, 0, 1}, ib[T_N] = {0, 1, 2, 1, 2, 2};
  for (int t = 0; t < T_N; t++) {
    const int a = ia[t], b = ib[t];
    double r = 0.0;
    for (int c = 0; c < 3; c++) r += W[a][c] * S[c][b] - S[a][c] * W[c][b];
    out[t] = 2.0 * G * Dd[t] + r;
  }
}

#endif
