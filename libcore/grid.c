#include "lsph/grid.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int lsph_grid_alloc(lsph_grid *g, int nx, int ny) {
  memset(g, 0, sizeof *g);
  if (nx <= 0 || ny <= 0) return -1;
  g->z = malloc((size_t)nx * (size_t)ny * sizeof *g->z);
  g->crs_wkt = calloc(1, 1);
  if (!g->z || !g->crs_wkt) {
    lsph_grid_free(g);
    return -1;
  }
  g->nx = nx;
  g->ny = ny;
  return 0;
}

void lsph_grid_free(lsph_grid *g) {
  free(g->z);
  free(g->crs_wkt);
  memset(g, 0, sizeof *g);
}

double lsph_grid_sample(const lsph_grid *g, double x, double y) {
  /* fractional index of cell centres */
  double fc = (x - g->gt[0]) / g->gt[1] - 0.5;
  double fr = (y - g->gt[3]) / g->gt[5] - 0.5;
  if (!(fc >= 0.0 && fr >= 0.0 && fc <= g->nx - 1 && fr <= g->ny - 1)) return NAN;
  int c0 = (int)floor(fc), r0 = (int)floor(fr);
  if (c0 > g->nx - 2) c0 = g->nx - 2;
  if (r0 > g->ny - 2) r0 = g->ny - 2;
  if (c0 < 0) c0 = 0;
  if (r0 < 0) r0 = 0;
  double tc = fc - c0, tr = fr - r0;
  int c1 = g->nx > 1 ? c0 + 1 : c0, r1 = g->ny > 1 ? r0 + 1 : r0;
  double z00 = lsph_grid_at(g, c0, r0), z10 = lsph_grid_at(g, c1, r0);
  double z01 = lsph_grid_at(g, c0, r1), z11 = lsph_grid_at(g, c1, r1);
  return (1 - tr) * ((1 - tc) * z00 + tc * z10) + tr * ((1 - tc) * z01 + tc * z11);
}
