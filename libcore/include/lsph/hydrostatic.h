/* The initial state of a mass at rest: hydrostatic pressure below the local
 * free surface and the density the Tait equation of state (paper eq 11)
 * gives for it, so that `run` starts in equilibrium with the same c0. */
#ifndef LSPH_HYDROSTATIC_H
#define LSPH_HYDROSTATIC_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LSPH_GRAVITY 9.81     /* m/s^2, along -z */
#define LSPH_TAIT_GAMMA 7.0   /* paper eq 11 */
#define LSPH_SOUND_BETA 10.0  /* c0 = beta sqrt(g h_max), paper eq 11 */

/* Reference speed of sound c0 = beta sqrt(g h_max). */
static inline double lsph_sound_speed(double h_max) {
  return LSPH_SOUND_BETA * sqrt(LSPH_GRAVITY * h_max);
}

/* p = rho0 g depth (depth >= 0 below the local free surface). */
static inline double lsph_hydrostatic_pressure(double rho0, double depth) {
  return rho0 * LSPH_GRAVITY * (depth > 0 ? depth : 0.0);
}

/* Inverse of the Tait EOS p = c0^2 rho0/gamma ((rho/rho0)^gamma - 1):
 * rho = rho0 (1 + gamma p / (rho0 c0^2))^(1/gamma). */
static inline double lsph_tait_density(double rho0, double c0, double p) {
  return rho0 * pow(1.0 + LSPH_TAIT_GAMMA * p / (rho0 * c0 * c0), 1.0 / LSPH_TAIT_GAMMA);
}

#ifdef __cplusplus
}
#endif
#endif
