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

/* The height the speed of sound is sized on and the speed itself, paper
 * eq 11, as lsph-seed and lsph-run both take them: h_max the given one
 * (> 0), else the larger of the mass's thickness (its vertical extent + dp)
 * and its fall height (lsph_fall_height, lsph/reach.h); c0 the given one
 * (> 0), else beta sqrt(g h_max). Returns c0 and sets *h_max. */
static inline double lsph_sound_speed_sized(double thickness, double fall, double h_max_given,
                                            double c0_given, double beta, double g,
                                            double *h_max) {
  *h_max = h_max_given > 0 ? h_max_given : (fall > thickness ? fall : thickness);
  return c0_given > 0 ? c0_given : beta * sqrt(g * *h_max);
}

/* p = rho0 g depth (depth >= 0 below the local free surface). */
static inline double lsph_hydrostatic_pressure(double rho0, double g, double depth) {
  return rho0 * g * (depth > 0 ? depth : 0.0);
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
