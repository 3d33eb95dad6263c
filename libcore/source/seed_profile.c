/* 2D sources from rasters: a thickness raster or a DEM pair sampled along
 * the profile of a 2D boundary file (its samples' CRS coordinates). The
 * described area is the thickness integrated along the profile (trapezoids
 * over its samples). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "seed_internal.h"

int seed_profile_target(const lsph_heightfield *t, lsph_grid *g, lsph_error *e) {
  double b[4] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (size_t k = 0; k < t->np; k++) {
    if (t->x[k] < b[0]) b[0] = t->x[k];
    if (t->y[k] < b[1]) b[1] = t->y[k];
    if (t->x[k] > b[2]) b[2] = t->x[k];
    if (t->y[k] > b[3]) b[3] = t->y[k];
  }
  /* cells of dp/2, coarser when the profile's box would need too many */
  double cell = 0.5 * t->dp;
  double area = (b[2] - b[0] + 4 * cell) * (b[3] - b[1] + 4 * cell);
  if (area / (cell * cell) > 4e6) cell = sqrt(area / 4e6);
  int nx = (int)ceil((b[2] - b[0]) / cell) + 4, ny = (int)ceil((b[3] - b[1]) / cell) + 4;
  if (lsph_grid_alloc(g, nx, ny))
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", t->name);
  double gt[6] = {b[0] - 2 * cell, cell, 0, b[3] + 2 * cell, 0, -cell};
  memcpy(g->gt, gt, sizeof gt);
  free(g->crs_wkt);
  g->crs_wkt = malloc(strlen(t->crs_wkt) + 1);
  if (!g->crs_wkt) {
    lsph_grid_free(g);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", t->name);
  }
  strcpy(g->crs_wkt, t->crs_wkt);
  for (size_t k = 0; k < (size_t)nx * (size_t)ny; k++) g->z[k] = NAN;
  return LSPH_OK;
}

static double cell_value(const lsph_grid *g, double cx, double cy) {
  double fc = (cx - g->gt[0]) / g->gt[1], fr = (cy - g->gt[3]) / g->gt[5];
  if (!(fc >= 0 && fr >= 0 && fc < g->nx && fr < g->ny)) return NAN;
  return lsph_grid_at(g, (int)fc, (int)fr);
}

/* Thickness at profile distance s (terrain_abs: the terrain's elevation
 * there); 0 where there is none. */
static double thickness_at(const lsph_heightfield *t, const lsph_grid *g, int mode, double s,
                           double terrain_abs, int normal) {
  double cx, cy;
  lsph_heightfield_crs_xy(t, s, 0, &cx, &cy);
  double h;
  if (mode == 0) h = cell_value(g, cx, cy);
  else {
    double v = lsph_grid_sample(g, cx, cy);
    h = mode == 1 ? terrain_abs - v : v - terrain_abs;
  }
  if (!(h > 0)) return 0;
  if (normal) h /= lsph_heightfield_nz(t, s, 0);
  return h;
}

int seed_profile_grid(const seed_context *c, const lsph_source *s, const lsph_grid *g,
                      int mode, seed_particles *p, double *described, lsph_error *e) {
  const lsph_heightfield *t = c->terrain;
  const double dp = t->dp;
  const int normal = mode == 0 && c->options->normal_thickness;
  *described = 0;
  int32_t mat;
  int st = seed_source_material(c, s, &mat, e);
  if (st) return st;
  double area = 0, prev = 0;
  for (size_t k = 0; k < t->np; k++) {
    double h = thickness_at(t, g, mode, t->s[k], t->z[k], normal);
    if (k) area += 0.5 * (h + prev) * (t->s[k] - t->s[k - 1]);
    prev = h;
  }
  *described = area;
  long i0, i1;
  seed_lattice_range(t->s[0], t->s[t->np - 1], dp, &i0, &i1);
  for (long i = i0; i <= i1 && st == LSPH_OK; i++) {
    double x = seed_lattice_coord(i, dp);
    double zb = lsph_heightfield_z(t, x, 0);
    if (isnan(zb)) continue;
    double h = thickness_at(t, g, mode, x, zb + t->origin[2], normal);
    if (h > 0) st = seed_fill_column(p, t, i, 0, seed_column_layers(h, dp), mat, c->index);
    if (st) st = seed_particles_error(p, s->path, dp, st, e);
  }
  return st;
}
