/* Tait equation of state, paper eq (11), gamma = 7:
 * p = c0^2 rho0 / gamma ((rho/rho0)^gamma - 1), its inverse, and the local
 * speed of sound c = c0 (rho/rho0)^((gamma-1)/2). */
#ifndef LSPH_SPH_EOS_H
#define LSPH_SPH_EOS_H

#include <math.h>

#include "lsph/hydrostatic.h"

/* gamma, and the inverse below, are lsph/hydrostatic.h's, which seed uses
 * for the initial state: one definition of the law */
#define SPH_GAMMA LSPH_TAIT_GAMMA

static inline double sph_pow7(double x) {
  double x2 = x * x;
  return x2 * x2 * x2 * x;
}

static inline double sph_eos_pressure(double rho, double rho0, double c0) {
  return c0 * c0 * rho0 / SPH_GAMMA * (sph_pow7(rho / rho0) - 1.0);
}

/* the inverse, with the base of the power floored at 1e-6 (a tension the
 * EOS cannot give) */
static inline double sph_eos_density(double p, double rho0, double c0) {
  double b = 1.0 + SPH_GAMMA * p / (rho0 * c0 * c0);
  if (b < 1e-6) return rho0 * pow(1e-6, 1.0 / SPH_GAMMA);
  return lsph_tait_density(rho0, c0, p);
}

static inline double sph_eos_sound(double rho, double rho0, double c0) {
  double r = rho / rho0;
  return c0 * r * r * r; /* (gamma - 1)/2 = 3 */
}

#endif
