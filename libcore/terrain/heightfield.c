/* The terrain of a pipeline file as a height function (lsph/heightfield.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/heightfield.h"

void lsph_heightfield_free(lsph_heightfield *t) {
  free(t->crs_wkt);
  lsph_grid_free(&t->elev);
  free(t->s);
  free(t->z);
  free(t->x);
  free(t->y);
  memset(t, 0, sizeof *t);
}

static int read_profile_column(lsph_file *f, const char *name, double **v, size_t *n,
                               lsph_error *e) {
  char path[64];
  snprintf(path, sizeof path, "/terrain/profile/%s", name);
  size_t dims[1];
  int st = lsph_file_read_array(f, path, LSPH_F64, 1, dims, (void **)v, e);
  if (st) return st;
  if (*n && dims[0] != *n)
    return lsph_fail(e, LSPH_EDATA, "%s: %s has %zu samples, not %zu", lsph_file_name(f),
                     path, dims[0], *n);
  *n = dims[0];
  return LSPH_OK;
}

int lsph_heightfield_load(lsph_file *f, lsph_heightfield *t, lsph_error *e) {
  memset(t, 0, sizeof *t);
  t->name = lsph_file_name(f);
  lsph_meta m;
  int st = lsph_file_get_meta(f, &m, e);
  if (st) return st;
  t->dim = m.dim;
  memcpy(t->origin, m.origin, sizeof t->origin);
  t->dp = m.spacing;
  t->crs_wkt = m.crs_wkt;
  if (t->dim == 3) {
    if ((st = lsph_file_require(f, "/terrain/elevation", "a 3D boundary file", e)) ||
        (st = lsph_file_read_grid(f, "/terrain/elevation", &t->elev, e))) {
      lsph_heightfield_free(t);
      return st;
    }
    if (t->elev.gt[2] != 0 || t->elev.gt[4] != 0 || !(t->elev.gt[1] > 0) ||
        !(t->elev.gt[5] < 0)) {
      lsph_heightfield_free(t);
      return lsph_fail(e, LSPH_EDATA, "%s: /terrain/elevation is not a north-up grid",
                       lsph_file_name(f));
    }
    return LSPH_OK;
  }
  if ((st = lsph_file_require(f, "/terrain/profile", "a 2D boundary file", e)) ||
      (st = read_profile_column(f, "s", &t->s, &t->np, e)) ||
      (st = read_profile_column(f, "z", &t->z, &t->np, e)) ||
      (st = read_profile_column(f, "x", &t->x, &t->np, e)) ||
      (st = read_profile_column(f, "y", &t->y, &t->np, e))) {
    lsph_heightfield_free(t);
    return st;
  }
  if (t->np < 2) {
    lsph_heightfield_free(t);
    return lsph_fail(e, LSPH_EDATA, "%s: /terrain/profile has fewer than 2 samples",
                     lsph_file_name(f));
  }
  for (size_t i = 1; i < t->np; i++)
    if (!(t->s[i] > t->s[i - 1])) {
      lsph_heightfield_free(t);
      return lsph_fail(e, LSPH_EDATA,
                       "%s: /terrain/profile/s does not increase (sample %zu)",
                       lsph_file_name(f), i);
    }
  return LSPH_OK;
}

/* Segment of the profile holding s: index a with s[a] <= s <= s[a+1];
 * -1 outside. */
static long profile_segment(const lsph_heightfield *t, double s) {
  if (!(s >= t->s[0] && s <= t->s[t->np - 1])) return -1;
  size_t lo = 0, hi = t->np - 1;
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (t->s[mid] <= s) lo = mid;
    else hi = mid;
  }
  return (long)lo;
}

static double profile_lerp(const lsph_heightfield *t, const double *v, double s) {
  long a = profile_segment(t, s);
  if (a < 0) return NAN;
  double u = (s - t->s[a]) / (t->s[a + 1] - t->s[a]);
  return v[a] + u * (v[a + 1] - v[a]);
}

double lsph_heightfield_z(const lsph_heightfield *t, double x, double y) {
  if (t->dim == 2) return profile_lerp(t, t->z, x) - t->origin[2];
  return lsph_grid_sample(&t->elev, x + t->origin[0], y + t->origin[1]) - t->origin[2];
}

/* The terrain's slope (dz/dx, dz/dy) at local (x, y) (2D: dz/ds, 0); -1
 * off the terrain. 3D: central differences over one cell of the bilinear
 * surface (one-sided at its edge). */
static int slope(const lsph_heightfield *t, double x, double y, double g[2]) {
  if (t->dim == 2) {
    long a = profile_segment(t, x);
    if (a < 0) return -1;
    g[0] = (t->z[a + 1] - t->z[a]) / (t->s[a + 1] - t->s[a]);
    g[1] = 0;
    return 0;
  }
  double z0 = lsph_heightfield_z(t, x, y);
  if (isnan(z0)) return -1;
  double hx = t->elev.gt[1], hy = -t->elev.gt[5];
  for (int d = 0; d < 2; d++) {
    double h = d ? hy : hx;
    double zp = d ? lsph_heightfield_z(t, x, y + h) : lsph_heightfield_z(t, x + h, y);
    double zm = d ? lsph_heightfield_z(t, x, y - h) : lsph_heightfield_z(t, x - h, y);
    if (!isnan(zp) && !isnan(zm)) g[d] = (zp - zm) / (2 * h);
    else if (!isnan(zp)) g[d] = (zp - z0) / h;
    else if (!isnan(zm)) g[d] = (z0 - zm) / h;
    else g[d] = 0;
  }
  return 0;
}

double lsph_heightfield_nz(const lsph_heightfield *t, double x, double y) {
  double g[2];
  if (slope(t, x, y, g)) return NAN;
  return 1.0 / sqrt(1.0 + g[0] * g[0] + g[1] * g[1]);
}

int lsph_heightfield_normal(const lsph_heightfield *t, double x, double y, double n[3]) {
  double g[2];
  if (slope(t, x, y, g)) return -1;
  double r = 1.0 / sqrt(1.0 + g[0] * g[0] + g[1] * g[1]);
  n[0] = -g[0] * r;
  n[1] = -g[1] * r;
  n[2] = r;
  return 0;
}

void lsph_heightfield_crs_xy(const lsph_heightfield *t, double x, double y, double *cx,
                         double *cy) {
  if (t->dim == 2) {
    *cx = profile_lerp(t, t->x, x);
    *cy = profile_lerp(t, t->y, x);
    return;
  }
  *cx = x + t->origin[0];
  *cy = y + t->origin[1];
}
