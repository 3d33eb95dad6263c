/* The deposit as a thickness grid: every particle spreads its volume m/rho
 * uniformly over a dp x dp footprint (a dp segment in 2D) centred on it, and
 * each grid cell takes the share its area overlaps. A regular lattice of
 * particles thus gives the exact thickness of the layer it fills. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "post_internal.h"

void post_deposit_free(post_deposit *d) {
  lsph_grid_free(&d->thickness);
  free(d->cell);
  free(d->particle);
  memset(d, 0, sizeof *d);
}

long post_grid_cell(const lsph_grid *g, int dim, double X, double Y) {
  double fc = floor((X - g->gt[0]) / g->gt[1]);
  double fr = dim == 2 ? 0.0 : floor((Y - g->gt[3]) / g->gt[5]);
  if (!(fc >= 0.0 && fc < g->nx && fr >= 0.0 && fr < g->ny)) return -1;
  return (long)fr * g->nx + (long)fc;
}

/* Length of [a, b] inside [lo, hi]. */
static inline double overlap(double a, double b, double lo, double hi) {
  double l = fmax(a, lo), h = fmin(b, hi);
  return h > l ? h - l : 0.0;
}

int post_deposit_compute(const post_run *run, double threshold, post_deposit *d,
                         lsph_error *e) {
  memset(d, 0, sizeof *d);
  const lsph_grid *g = &run->grid;
  const lsph_fluid *s = &run->state;
  const int dim = run->meta.dim;
  const double dp = run->meta.spacing;
  /* 2D particles' x is the distance along the profile, the bins' axis */
  const double ox = dim == 3 ? run->meta.origin[0] : 0.0;
  const double oy = dim == 3 ? run->meta.origin[1] : 0.0;
  const double cw = g->gt[1], ch = dim == 2 ? 1.0 : -g->gt[5];
  const size_t ncell = (size_t)g->nx * (size_t)g->ny;
  d->threshold = threshold;
  d->cell_area = cw * ch;
  if (lsph_grid_alloc(&d->thickness, g->nx, g->ny) ||
      !(d->cell = calloc(ncell, 1)) || !(d->particle = calloc(s->n ? s->n : 1, 1))) {
    post_deposit_free(d);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory for the deposit grid",
                     lsph_file_name(run->file));
  }
  memcpy(d->thickness.gt, g->gt, sizeof g->gt);
  free(d->thickness.crs_wkt);
  d->thickness.crs_wkt = strdup(g->crs_wkt ? g->crs_wkt : "");
  double *t = d->thickness.z;
  memset(t, 0, ncell * sizeof *t);

  const double foot = dim == 2 ? dp : dp * dp; /* footprint area (length in 2D) */
  double vol_state = 0.0, vol_binned = 0.0;
  /* one thread, in particle order: the sums (and each cell's thickness,
   * summed over particles) then have the same bits on every run and any
   * number of threads; the loop is cheap next to reading the file */
  for (size_t i = 0; i < s->n; i++) {
    double v = s->m[i] / s->rho[i];
    vol_state += v;
    double X = s->x[i] + ox, Y = s->y[i] + oy;
    double xa = X - 0.5 * dp, xb = X + 0.5 * dp;
    int c0 = (int)floor((xa - g->gt[0]) / cw), c1 = (int)floor((xb - g->gt[0]) / cw);
    int r0 = 0, r1 = 0;
    double ya = 0.0, yb = 0.0;
    if (dim == 3) {
      ya = Y - 0.5 * dp;
      yb = Y + 0.5 * dp;
      r0 = (int)floor((g->gt[3] - yb) / ch);
      r1 = (int)floor((g->gt[3] - ya) / ch);
    }
    if (c0 < 0) c0 = 0;
    if (c1 > g->nx - 1) c1 = g->nx - 1;
    if (r0 < 0) r0 = 0;
    if (r1 > g->ny - 1) r1 = g->ny - 1;
    for (int r = r0; r <= r1; r++) {
      double fy = 1.0;
      if (dim == 3) {
        double top = g->gt[3] - r * ch;
        fy = overlap(ya, yb, top - ch, top);
      }
      for (int c = c0; c <= c1; c++) {
        double left = g->gt[0] + c * cw;
        double a = overlap(xa, xb, left, left + cw) * fy; /* overlap area */
        if (a <= 0.0) continue;
        double share = v * a / foot;
        t[(size_t)r * g->nx + c] += share / d->cell_area;
        vol_binned += share;
      }
    }
  }
  d->volume_state = vol_state;
  d->volume_off_grid = vol_state - vol_binned;
  if (fabs(d->volume_off_grid) < 1e-12 * fmax(vol_state, 1e-300)) d->volume_off_grid = 0.0;

  for (size_t k = 0; k < ncell; k++) {
    if (t[k] > d->max_thickness) d->max_thickness = t[k];
    if (t[k] > 0.0 && t[k] >= threshold) {
      d->cell[k] = 1;
      d->ncells++;
      d->volume_grid += t[k] * d->cell_area;
    } else {
      d->volume_thin += t[k] * d->cell_area;
    }
  }
  d->area = (double)d->ncells * d->cell_area;
  for (size_t i = 0; i < s->n; i++) {
    long k = post_grid_cell(g, dim, s->x[i] + ox, s->y[i] + oy);
    if (k >= 0 && d->cell[k]) {
      d->particle[i] = 1;
      d->nparticles++;
      d->volume_particles += s->m[i] / s->rho[i];
    }
  }
  return LSPH_OK;
}
