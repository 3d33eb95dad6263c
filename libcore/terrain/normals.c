/* Surface gradient and outward normal of the bilinear terrain surface. */
#include <math.h>

#include "lsph/terrain.h"

/* Central difference over one cell each side; one-sided where a side has
 * no data. A bilinear surface through a plane or a quadratic gives the
 * exact slope with this step (the differences of node values are linear,
 * and linear interpolation keeps them). */
static int slope(const lsph_grid *g, double x, double y, double z0, double dx,
                 double dy, double step, double *out) {
  double zp = lsph_grid_sample(g, x + dx, y + dy);
  double zm = lsph_grid_sample(g, x - dx, y - dy);
  if (!isnan(zp) && !isnan(zm)) *out = (zp - zm) / (2.0 * step);
  else if (!isnan(zp)) *out = (zp - z0) / step;
  else if (!isnan(zm)) *out = (z0 - zm) / step;
  else return -1;
  return 0;
}

int lsph_grid_gradient(const lsph_grid *g, double x, double y, double grad[2]) {
  double z0 = lsph_grid_sample(g, x, y);
  grad[0] = grad[1] = 0.0;
  if (isnan(z0)) return -1;
  double hx = fabs(g->gt[1]), hy = fabs(g->gt[5]);
  /* a grid one cell wide in a direction has no slope in it */
  if (g->nx > 1 && slope(g, x, y, z0, hx, 0.0, hx, &grad[0])) grad[0] = 0.0;
  if (g->ny > 1 && slope(g, x, y, z0, 0.0, hy, hy, &grad[1])) grad[1] = 0.0;
  return 0;
}

int lsph_grid_normal(const lsph_grid *g, double x, double y, double n[3]) {
  double gr[2];
  if (lsph_grid_gradient(g, x, y, gr)) {
    n[0] = n[1] = 0.0;
    n[2] = 1.0;
    return -1;
  }
  double inv = 1.0 / sqrt(1.0 + gr[0] * gr[0] + gr[1] * gr[1]);
  n[0] = -gr[0] * inv;
  n[1] = -gr[1] * inv;
  n[2] = inv;
  return 0;
}
