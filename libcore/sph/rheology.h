/* Effective viscosity of the landslide material, paper section 2.2.
 *
 * Yield stress, Mohr-Coulomb eq (19): tau_y = c + max(p, 0) tan(phi).
 * Cross model, eqs (15)-(18) with m = 1: mu_inf = mu_B, mu0 = ratio mu_B
 * (eq 20: ratio 1000), K = mu0 / tau_y,
 *   mu_eff = (mu0 + K gdot mu_B) / (1 + K gdot);
 * with tau_y = 0 the material is Newtonian with mu_B.
 * Bingham, eq (14), unregularised: mu_eff = mu_B + tau_y / max(gdot, floor).
 * Newtonian: mu_eff = mu_B. */
#ifndef LSPH_SPH_RHEOLOGY_H
#define LSPH_SPH_RHEOLOGY_H

#include "lsph/solver.h"

static inline double sph_yield_stress(double cohesion, double tan_phi, double p) {
  return cohesion + (p > 0.0 ? p : 0.0) * tan_phi;
}

static inline double sph_effective_viscosity(int model, double mu_b, double mu0_ratio,
                                             double gdot_floor, double tau_y,
                                             double gdot) {
  if (model == LSPH_RHEO_NEWTONIAN || tau_y <= 0.0) return mu_b;
  if (model == LSPH_RHEO_BINGHAM)
    return mu_b + tau_y / (gdot > gdot_floor ? gdot : gdot_floor);
  double mu0 = mu0_ratio * mu_b;
  double kg = mu0 / tau_y * gdot;
  return (mu0 + kg * mu_b) / (1.0 + kg);
}

#endif
