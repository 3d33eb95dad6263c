/* Tait equation of state, paper eq (11), gamma = 7:
 * p = c0^2 rho0 / gamma ((rho/rho0)^gamma - 1), its inverse, and the local
 * speed of sound c = c0 (rho/rho0)^((gamma-1)/2). */
#ifndef LSPH_SPH_EOS_H
#define LSPH_SPH_EOS_H

#include <math.h>

#define SPH_GAMMA 7.0

static inline double sph_pow7(double x) {
  double x2 = x * x;
  return x2 * x2 * x2 * x;
}

static inline double sph_eos_pressure(double rho, double rho0, double c0) {
  return c0 * c0 * rho0 / SPH_GAMMA * (sph_pow7(rho / rho0) - 1.0);
}

static inline double sph_eos_density(double p, double rho0, double c0) {
  double b = 1.0 + SPH_GAMMA * p / (rho0 * c0 * c0);
  if (b < 1e-6) b = 1e-6;
  return rho0 * pow(b, 1.0 / SPH_GAMMA);
}

static inline double sph_eos_sound(double rho, double rho0, double c0) {
  double r = rho / rho0;
  return c0 * r * r * r; /* (gamma - 1)/2 = 3 */
}

#endif
