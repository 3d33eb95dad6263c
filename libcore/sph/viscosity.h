/* Monaghan's artificial viscosity (paper eq 10):
 *   Pi_ij = (-alpha c_bar phi + beta phi^2) / rho_bar  when v_ij . x_ij < 0,
 *   phi = h v_ij . x_ij / (r^2 + 0.01 h^2),
 * and what of a fluid-wall pair's velocity enters it: the whole velocity on
 * friction walls, only its part along the wall normal on walls that take no
 * shear (free slip), so that Pi resists approach there but not slip. */
#ifndef LSPH_SPH_VISCOSITY_H
#define LSPH_SPH_VISCOSITY_H

static inline double sph_artificial_viscosity(double alpha, double beta, double h, double h2,
                                              double vr, double r2, double c_bar,
                                              double rho_bar) {
  if (vr >= 0.0) return 0.0;
  double phi = h * vr / (r2 + 0.01 * h2);
  return (-alpha * c_bar * phi + beta * phi * phi) / rho_bar;
}

/* Whether a fluid-wall pair's artificial viscosity takes the normal velocity
 * only: on walls without shear (free slip: the wall particle's friction
 * flag off, or every wall with --free-slip), and on every wall with the
 * elasto-plastic model, whose Coulomb friction boundary alone resists slip. */
static inline int sph_wall_av_slip(int wall_shear, int friction, int plastic) {
  return !(wall_shear && friction) || plastic;
}

/* v . x for a fluid particle of velocity v at x = x_f - x_b from a wall
 * particle at rest with normal n; slip: a wall without shear. */
static inline double sph_wall_approach(const double v[3], const double dx[3], double nx,
                                       double ny, double nz, int slip) {
  if (!slip) return v[0] * dx[0] + v[1] * dx[1] + v[2] * dx[2];
  return (v[0] * nx + v[1] * ny + v[2] * nz) * (dx[0] * nx + dx[1] * ny + dx[2] * nz);
}

#endif
