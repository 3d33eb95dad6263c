/* Thickness rasters: a grid of vertical thickness (m) on any grid GDAL
 * reads, resampled into the terrain's CRS when it is in another one. The
 * described volume is the raster's integral (thickness x cell area over
 * its positive cells); each plan lattice point takes the thickness of the
 * cell it falls in. */
#include <math.h>
#include <ogr_srs_api.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/grid_io.h"
#include "seed_internal.h"

static double cell_value(const lsph_grid *g, double cx, double cy) {
  double fc = (cx - g->gt[0]) / g->gt[1], fr = (cy - g->gt[3]) / g->gt[5];
  if (!(fc >= 0 && fr >= 0 && fc < g->nx && fr < g->ny)) return NAN;
  return lsph_grid_at(g, (int)fc, (int)fr);
}

int seed_thickness_grid(const seed_context *c, const lsph_source *s,
                        const lsph_grid *g, int bilinear, int normal,
                        seed_particles *p, double *described, lsph_error *e) {
  const lsph_heightfield *t = c->terrain;
  const double dp = t->dp;
  *described = 0;
  int32_t mat;
  int st = seed_source_material(c, s, &mat, e);
  if (st) return st;

  /* integral and extent of the positive cells */
  double cell_area = fabs(g->gt[1] * g->gt[5]);
  double b[4] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  double vol = 0;
  for (int r = 0; r < g->ny; r++)
    for (int q = 0; q < g->nx; q++) {
      double h = lsph_grid_at(g, q, r);
      if (!(h > 0)) continue;
      double cx = g->gt[0] + (q + 0.5) * g->gt[1], cy = g->gt[3] + (r + 0.5) * g->gt[5];
      if (normal) {
        double lx, ly;
        lsph_heightfield_local_xy(t, cx, cy, &lx, &ly);
        double nz = lsph_heightfield_nz(t, lx, ly);
        if (nz > 0) h /= nz;
      }
      vol += h * cell_area;
      double x0 = g->gt[0] + q * g->gt[1], x1 = x0 + g->gt[1];
      double y1 = g->gt[3] + r * g->gt[5], y0 = y1 + g->gt[5];
      if (x0 < b[0]) b[0] = x0;
      if (y0 < b[1]) b[1] = y0;
      if (x1 > b[2]) b[2] = x1;
      if (y1 > b[3]) b[3] = y1;
    }
  *described = vol;
  if (!(vol > 0)) return LSPH_OK; /* the caller names what is missing */

  double lx0, ly0, lx1, ly1;
  lsph_heightfield_local_xy(t, b[0], b[1], &lx0, &ly0);
  lsph_heightfield_local_xy(t, b[2], b[3], &lx1, &ly1);
  long i0, i1, j0, j1;
  seed_lattice_range(lx0, lx1, dp, &i0, &i1);
  seed_lattice_range(ly0, ly1, dp, &j0, &j1);
  long ni = i1 - i0 + 1, nj = j1 - j0 + 1;
  if (ni <= 0 || nj <= 0) return LSPH_OK;
  if ((st = seed_plan_fits(p, ni, nj, s->path, dp, e))) return st;
  long *layers = malloc((size_t)ni * (size_t)nj * sizeof *layers);
  if (!layers) return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", s->path);
#pragma omp parallel for schedule(dynamic, 4)
  for (long jj = 0; jj < nj; jj++) {
    double y = seed_lattice_coord(j0 + jj, dp);
    for (long ii = 0; ii < ni; ii++) {
      double x = seed_lattice_coord(i0 + ii, dp), cx, cy;
      lsph_heightfield_crs_xy(t, x, y, &cx, &cy);
      double h = bilinear ? lsph_grid_sample(g, cx, cy) : cell_value(g, cx, cy);
      long *l = &layers[jj * ni + ii];
      if (!(h > 0)) {
        *l = -1;
        continue;
      }
      double zb = lsph_heightfield_z(t, x, y);
      if (isnan(zb)) {
        *l = -2;
        continue;
      }
      if (normal) h /= lsph_heightfield_nz(t, x, y);
      *l = seed_column_layers(h, dp);
    }
  }
  size_t off = 0, inside = 0;
  for (long jj = 0; jj < nj && st == LSPH_OK; jj++)
    for (long ii = 0; ii < ni && st == LSPH_OK; ii++) {
      long l = layers[jj * ni + ii];
      if (l == -2) off++;
      if (l < 0) continue;
      inside++;
      st = seed_fill_column(p, t, i0 + ii, j0 + jj, l, mat, c->index);
      if (st) st = seed_particles_error(p, s->path, dp, st, e);
    }
  free(layers);
  if (st) return st;
  if (off && !inside)
    return lsph_fail(e, LSPH_EDATA, "%s: the thickness lies outside the terrain", s->path);
  if (off)
    return lsph_fail(e, LSPH_EDATA,
                     "%s: the thickness extends beyond the terrain (%zu of %zu lattice "
                     "points have no terrain below them)", s->path, off, off + inside);
  return LSPH_OK;
}

/* 1 when both WKTs name the same CRS. */
static int same_crs(const char *a, const char *b) {
  if (!strcmp(a, b)) return 1;
  OGRSpatialReferenceH sa = OSRNewSpatialReference(a), sb = OSRNewSpatialReference(b);
  int same = sa && sb && OSRIsSame(sa, sb);
  if (sa) OSRDestroySpatialReference(sa);
  if (sb) OSRDestroySpatialReference(sb);
  return same;
}

int seed_raster(const seed_context *c, const lsph_source *s, seed_particles *p,
                double *described, lsph_error *e) {
  const lsph_heightfield *t = c->terrain;
  *described = 0;
  int st;
  if (t->dim == 2) {
    /* along the profile: resampled onto a grid around it */
    lsph_grid target, g2;
    if ((st = seed_profile_target(t, &target, e))) return st;
    st = lsph_grid_read_onto(s->path, &target, &g2, e);
    lsph_grid_free(&target);
    if (st) return st;
    size_t neg = 0;
    for (size_t k = 0; k < (size_t)g2.nx * (size_t)g2.ny; k++) neg += g2.z[k] < 0;
    if (!neg) st = seed_profile_grid(c, s, &g2, 0, p, described, e);
    lsph_grid_free(&g2);
    if (neg)
      return lsph_fail(e, LSPH_EDATA, "%s: the raster has negative thicknesses", s->path);
    if (st == LSPH_OK && !(*described > 0))
      st = lsph_fail(e, LSPH_EDATA, "%s: no positive thickness along the profile",
                     s->path);
    return st;
  }
  lsph_grid g;
  if ((st = lsph_grid_read(s->path, &g, e))) return st;
  if (t->crs_wkt[0] && !g.crs_wkt[0]) {
    lsph_grid_free(&g);
    return lsph_fail(e, LSPH_EDATA, "%s: the raster has no CRS (the terrain has one)",
                     s->path);
  }
  int north_up = g.gt[2] == 0 && g.gt[4] == 0 && g.gt[1] > 0 && g.gt[5] < 0;
  if ((t->crs_wkt[0] && !same_crs(t->crs_wkt, g.crs_wkt)) || !north_up) {
    /* another CRS, or not north-up: resample onto the terrain's grid */
    lsph_grid_free(&g);
    if ((st = lsph_grid_read_onto(s->path, &t->elev, &g, e))) return st;
  }
  if (g.gt[2] != 0 || g.gt[4] != 0 || !(g.gt[1] > 0) || !(g.gt[5] < 0)) {
    lsph_grid_free(&g);
    return lsph_fail(e, LSPH_EDATA, "%s: the raster is rotated or not north-up", s->path);
  }
  size_t neg = 0;
  double lo = 0;
  for (size_t k = 0; k < (size_t)g.nx * (size_t)g.ny; k++)
    if (g.z[k] < 0) {
      neg++;
      if (g.z[k] < lo) lo = g.z[k];
    }
  if (neg) {
    lsph_grid_free(&g);
    return lsph_fail(e, LSPH_EDATA,
                     "%s: %zu cells have a negative thickness (down to %g m)", s->path,
                     neg, lo);
  }
  st = seed_thickness_grid(c, s, &g, 0, c->options->normal_thickness, p, described, e);
  lsph_grid_free(&g);
  if (st == LSPH_OK && !(*described > 0))
    st = lsph_fail(e, LSPH_EDATA, "%s: no cell has a positive thickness", s->path);
  return st;
}
