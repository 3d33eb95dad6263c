/* How well the deposit matches an observed one: both on the terrain grid
 * (a cell is observed when its centre lies in the observed polygons), the
 * critical success index CSI = hits / (hits + misses + false alarms), which
 * is the intersection over union of the two areas, the missed and false
 * areas, and the difference of the run-outs measured from the same crown. */
#include <math.h>
#include <stdlib.h>

#include "post_internal.h"

int post_score(const post_run *run, const post_deposit *d, const char *path,
               lsph_report *r, lsph_error *e) {
  lsph_polygons obs = {0, NULL};
  int st = lsph_polygons_read(path, run->meta.crs_wkt, NULL, &obs, e);
  if (st) return st;
  const lsph_grid *g = &run->grid;
  const int dim = run->meta.dim;
  double b[4];
  lsph_polygons_bounds(&obs, b);
  size_t hits = 0, misses = 0, falses = 0, observed = 0;
  double obs_runout = NAN;
  if (dim == 3) {
#pragma omp parallel for collapse(2) reduction(+ : hits, misses, falses, observed)
    for (int row = 0; row < g->ny; row++)
      for (int c = 0; c < g->nx; c++) {
        double X = g->gt[0] + (c + 0.5) * g->gt[1];
        double Y = g->gt[3] + (row + 0.5) * g->gt[5];
        int o = X >= b[0] && X <= b[2] && Y >= b[1] && Y <= b[3] &&
                lsph_polygons_contain(&obs, X, Y);
        int p = d->cell[(size_t)row * g->nx + c];
        hits += o && p;
        misses += o && !p;
        falses += !o && p;
        observed += o;
      }
    for (size_t i = 0; i < obs.n; i++) {
      const lsph_polygon *p = &obs.p[i];
      for (size_t k = 0; k < p->ring_start[1]; k++) {
        double dist = hypot(p->x[k] - r->crown[0], p->y[k] - r->crown[1]);
        if (!(dist <= obs_runout)) obs_runout = dist;
      }
    }
  } else {
    /* the crown's distance along the profile */
    double crown_s = 0.0;
    {
      double best = INFINITY;
      for (size_t i = 0; i < run->nprofile; i++) {
        double dd = hypot(run->prof_x[i] - r->crown[0], run->prof_y[i] - r->crown[1]);
        if (dd < best) {
          best = dd;
          crown_s = run->prof_s[i];
        }
      }
    }
    for (int c = 0; c < g->nx; c++) {
      int o = lsph_polygons_contain(&obs, run->prof_x[c], run->prof_y[c]);
      int p = d->cell[c];
      hits += o && p;
      misses += o && !p;
      falses += !o && p;
      observed += o;
      if (o) {
        double dist = fabs(run->prof_s[c] - crown_s);
        if (!(dist <= obs_runout)) obs_runout = dist;
      }
    }
  }
  lsph_polygons_free(&obs);
  if (observed == 0)
    return lsph_fail(e, LSPH_EDATA,
                     "%s: the observed deposit covers no cell of the run's terrain "
                     "(another place, or a CRS mismatch?)",
                     path);
  r->observed = 1;
  r->csi = (double)hits / (double)(hits + misses + falses);
  r->hit_area_m2 = (double)hits * d->cell_area;
  r->missed_area_m2 = (double)misses * d->cell_area;
  r->false_area_m2 = (double)falses * d->cell_area;
  r->observed_area_m2 = (double)observed * d->cell_area;
  r->observed_runout_m = obs_runout;
  r->runout_difference_m = r->runout_m - obs_runout;
  return LSPH_OK;
}
