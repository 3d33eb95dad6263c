/* A 2D terrain: the grid sampled along a polyline, and boundary particles in
 * the profile's (s, z) plane spaced dp along the curve (s, z(s)). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/terrain.h"

void lsph_profile_free(lsph_profile *p) {
  free(p->s);
  free(p->z);
  free(p->x);
  free(p->y);
  memset(p, 0, sizeof *p);
}

/* Plan length of the polyline; fails on fewer than two vertices or a
 * zero-length segment. */
static int polyline_length(const double *vx, const double *vy, size_t nv,
                           double *len, lsph_error *e) {
  if (nv < 2)
    return lsph_fail(e, LSPH_EUSAGE, "profile: need at least two vertices");
  double L = 0.0;
  for (size_t i = 0; i + 1 < nv; i++) {
    double d = hypot(vx[i + 1] - vx[i], vy[i + 1] - vy[i]);
    if (!(d > 0.0))
      return lsph_fail(e, LSPH_EUSAGE, "profile: vertices %zu and %zu coincide",
                       i + 1, i + 2);
    L += d;
  }
  *len = L;
  return LSPH_OK;
}

/* Plan point at distance s along the polyline; *seg gets the segment. */
static void polyline_at(const double *vx, const double *vy, size_t nv,
                        double s, double *x, double *y) {
  double acc = 0.0;
  for (size_t i = 0; i + 1 < nv; i++) {
    double d = hypot(vx[i + 1] - vx[i], vy[i + 1] - vy[i]);
    if (s <= acc + d || i + 2 == nv) {
      double t = (s - acc) / d;
      if (t < 0.0) t = 0.0;
      if (t > 1.0) t = 1.0;
      *x = vx[i] + t * (vx[i + 1] - vx[i]);
      *y = vy[i] + t * (vy[i + 1] - vy[i]);
      return;
    }
    acc += d;
  }
  *x = vx[nv - 1];
  *y = vy[nv - 1];
}

static double elevation_at(const lsph_grid *g, const double *vx, const double *vy,
                           size_t nv, double s) {
  double x, y;
  polyline_at(vx, vy, nv, s, &x, &y);
  return lsph_grid_sample(g, x, y);
}

int lsph_profile_sample(const lsph_grid *g, const double *vx, const double *vy,
                        size_t nv, double step, lsph_profile *out,
                        lsph_error *e) {
  memset(out, 0, sizeof *out);
  double L;
  int rc = polyline_length(vx, vy, nv, &L, e);
  if (rc) return rc;
  if (!(step > 0.0)) return lsph_fail(e, LSPH_EUSAGE, "profile: bad sample step");
  size_t n = (size_t)ceil(L / step) + nv + 1;
  out->s = malloc(n * sizeof *out->s);
  out->z = malloc(n * sizeof *out->z);
  out->x = malloc(n * sizeof *out->x);
  out->y = malloc(n * sizeof *out->y);
  if (!out->s || !out->z || !out->x || !out->y) {
    lsph_profile_free(out);
    return lsph_fail(e, LSPH_ENOMEM, "profile: out of memory");
  }
  size_t k = 0;
  double acc = 0.0;
  for (size_t i = 0; i + 1 < nv; i++) {
    double d = hypot(vx[i + 1] - vx[i], vy[i + 1] - vy[i]);
    size_t m = (size_t)ceil(d / step);
    for (size_t j = 0; j < m; j++) {
      double t = (double)j / m;
      out->s[k] = acc + t * d;
      out->x[k] = vx[i] + t * (vx[i + 1] - vx[i]);
      out->y[k] = vy[i] + t * (vy[i + 1] - vy[i]);
      k++;
    }
    acc += d;
  }
  out->s[k] = L;
  out->x[k] = vx[nv - 1];
  out->y[k] = vy[nv - 1];
  k++;
  for (size_t i = 0; i < k; i++) out->z[i] = lsph_grid_sample(g, out->x[i], out->y[i]);
  out->n = k;
  out->length = L;
  return LSPH_OK;
}

int lsph_boundary_from_profile(const lsph_grid *g, const double *vx,
                               const double *vy, size_t nv,
                               const lsph_terrain_options *o,
                               lsph_boundary *out, const lsph_log *lg,
                               lsph_error *e) {
  memset(out, 0, sizeof *out);
  double dp = o->spacing;
  int layers = o->layers;
  int rc0 = lsph_terrain_options_check(o, e);
  if (rc0) return rc0;
  double L;
  int rc = polyline_length(vx, vy, nv, &L, e);
  if (rc) return rc;
  double cell = fmin(fabs(g->gt[1]), fabs(g->gt[5]));
  double h = fmin(cell, dp) / 8.0;
  size_t nsteps = (size_t)ceil(L / h);
  h = L / (double)nsteps;

  /* refuse before allocating: the curve is at most as long as the sum of
     its fine chords */
  double arc_total = 0.0, zprev = elevation_at(g, vx, vy, nv, 0.0);
  for (size_t i = 1; i <= nsteps; i++) {
    double z = elevation_at(g, vx, vy, nv, i * h);
    arc_total += (!isnan(z) && !isnan(zprev)) ? hypot(h, z - zprev) : h;
    zprev = z;
  }
  double estimate = (arc_total / dp + 1.0) * layers;
  double bpp = (double)lsph_boundary_bytes_per_particle();
  double limit = o->max_bytes > 0.0 ? o->max_bytes : lsph_memory_limit();
  if (estimate * bpp * 1.5 > limit)
    return lsph_fail(e, LSPH_ENOMEM,
                     "spacing: %g m needs about %.3g particles (%.3g GB), more "
                     "than the %.3g GB allowed; use a larger spacing", dp,
                     estimate, estimate * bpp * 1.5 / 1e9, limit / 1e9);

  /* the surface particles: s where the arc length reaches i dp */
  size_t cap = (size_t)(arc_total / dp) + 2, n0 = 0;
  double *ps = malloc(cap * sizeof *ps);
  if (!ps) return lsph_fail(e, LSPH_ENOMEM, "profile: out of memory");
  double arc = 0.0, next = 0.0;
  zprev = elevation_at(g, vx, vy, nv, 0.0);
  for (size_t i = 0; i < nsteps && n0 < cap; i++) {
    double s0 = i * h, s1 = (i + 1) * h;
    double z1 = elevation_at(g, vx, vy, nv, s1);
    double seg = (!isnan(z1) && !isnan(zprev)) ? hypot(h, z1 - zprev) : h;
    while (next < arc + seg && n0 < cap) {
      double s = s0 + (next - arc) / seg * h, x, y;
      polyline_at(vx, vy, nv, s, &x, &y);
      if (!isnan(lsph_grid_sample(g, x, y)) && lsph_terrain_in_region(o, x, y))
        ps[n0++] = s;
      next += dp;
    }
    arc += seg;
    zprev = z1;
  }
  if (next <= arc + 1e-9 * dp && n0 < cap) { /* the last vertex */
    double x = vx[nv - 1], y = vy[nv - 1];
    if (!isnan(lsph_grid_sample(g, x, y)) && lsph_terrain_in_region(o, x, y))
      ps[n0++] = L;
  }
  if (n0 == 0) {
    free(ps);
    return lsph_fail(e, LSPH_EDATA, "profile: the line crosses no terrain with data");
  }
  size_t n = n0 * (size_t)layers;
  if (lsph_boundary_alloc(out, n)) {
    free(ps);
    return lsph_fail(e, LSPH_ENOMEM, "profile: out of memory for %zu particles", n);
  }
  double hs = cell; /* central differences along s, one cell each side */
  uint8_t fr = o->friction ? 1 : 0;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n0; i++) {
    double s = ps[i];
    double z = elevation_at(g, vx, vy, nv, s);
    double sp = fmin(s + hs, L), sm = fmax(s - hs, 0.0);
    double zp = elevation_at(g, vx, vy, nv, sp), zm = elevation_at(g, vx, vy, nv, sm);
    double dzds = 0.0;
    if (!isnan(zp) && !isnan(zm) && sp > sm) dzds = (zp - zm) / (sp - sm);
    else if (!isnan(zp) && sp > s) dzds = (zp - z) / (sp - s);
    else if (!isnan(zm) && s > sm) dzds = (z - zm) / (s - sm);
    double inv = 1.0 / sqrt(1.0 + dzds * dzds);
    double nx = -dzds * inv, nz = inv;
    for (int l = 0; l < layers; l++) { /* (k + 1/2) dp below, as in 3D */
      size_t k = (size_t)l * n0 + i;
      double d = (l + 0.5) * dp;
      out->x[k] = s - d * nx;
      out->y[k] = 0.0;
      out->z[k] = z - d * nz - o->origin[2];
      out->nx[k] = nx;
      out->ny[k] = 0.0;
      out->nz[k] = nz;
      out->volume[k] = dp * dp;
      out->kind[k] = LSPH_BND_TERRAIN;
      out->friction[k] = fr;
      out->layer[k] = (uint8_t)l;
    }
  }
  free(ps);
  lsph_logf(lg, LSPH_LOG_INFO, "profile %.6g m long (%.6g m along the surface): "
            "%zu boundary particles (%zu per layer)", L, arc, n, n0);
  return LSPH_OK;
}
