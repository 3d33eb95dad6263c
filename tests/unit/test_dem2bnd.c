/* Boundary particles from analytic DEMs written through GDAL: a tilted plane
 * (normals exact, spacing along the surface, layers), a paraboloid and a
 * cone (normals against the analytic gradient), a nodata hole, a DEM in
 * lon/lat (reprojected to UTM), a clip polygon, a 2D profile, and the
 * refusals (window outside, all nodata, memory). */
#include <math.h>
#include <ogr_srs_api.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lsph/grid_io.h"
#include "lsph/pipefile.h"
#include "lsph/terrain.h"
#include "test_util.h"

/* ---- analytic terrains ---- */
typedef struct plane { double a, b, c, x0, y0; } plane;
static double plane_z(double x, double y, void *u) {
  const plane *p = u;
  return p->c + p->a * (x - p->x0) + p->b * (y - p->y0);
}

typedef struct bowl { double x0, y0, k, z0; } bowl; /* z0 + k r^2 */
static double bowl_z(double x, double y, void *u) {
  const bowl *p = u;
  double dx = x - p->x0, dy = y - p->y0;
  return p->z0 + p->k * (dx * dx + dy * dy);
}

typedef struct cone { double x0, y0, h, s; } cone; /* h - s r */
static double cone_z(double x, double y, void *u) {
  const cone *p = u;
  return p->h - p->s * hypot(x - p->x0, y - p->y0);
}

typedef struct holed { plane pl; double hx, hy, r; } holed;
static double holed_z(double x, double y, void *u) {
  const holed *p = u;
  if (hypot(x - p->hx, y - p->hy) < p->r) return NAN;
  return plane_z(x, y, (void *)&p->pl);
}

static double lonlat_z(double lon, double lat, void *u) {
  (void)u;
  return 800.0 + 4000.0 * (lon - 10.0) + 2000.0 * (lat - 47.0);
}
static double nodata_z(double x, double y, void *u) {
  (void)x, (void)y, (void)u;
  return NAN;
}

/* ---- helpers ---- */

/* Nearest-neighbour distance of every particle of layer 0 (brute force over
 * a cell hash in x, y of size dp). */
static void nn_stats(const lsph_boundary *b, double dp, double *mean,
                     double *lo, double *hi, double *frac_within) {
  size_t n = 0;
  for (size_t i = 0; i < b->n; i++) n += b->layer[i] == 0;
  double *d = malloc(n * sizeof *d);
  size_t *idx = malloc(n * sizeof *idx);
  size_t k = 0;
  for (size_t i = 0; i < b->n; i++)
    if (b->layer[i] == 0) idx[k++] = i;
#pragma omp parallel for schedule(dynamic, 64)
  for (size_t a = 0; a < n; a++) {
    size_t i = idx[a];
    double best = INFINITY;
    for (size_t c = 0; c < n; c++) {
      if (c == a) continue;
      size_t j = idx[c];
      double dx = b->x[j] - b->x[i];
      if (fabs(dx) > 2 * dp) continue;
      double dy = b->y[j] - b->y[i];
      if (fabs(dy) > 2 * dp) continue;
      double dz = b->z[j] - b->z[i];
      double r = sqrt(dx * dx + dy * dy + dz * dz);
      if (r < best) best = r;
    }
    d[a] = best;
  }
  double s = 0, mn = INFINITY, mx = 0;
  size_t within = 0;
  for (size_t a = 0; a < n; a++) {
    s += d[a];
    if (d[a] < mn) mn = d[a];
    if (d[a] > mx) mx = d[a];
    within += fabs(d[a] - dp) <= 0.02 * dp;
  }
  *mean = s / n;
  *lo = mn;
  *hi = mx;
  *frac_within = (double)within / n;
  free(d);
  free(idx);
}

/* The largest distance from a point of the surface (plan points every
 * dp/2 over [x0,x1] x [y0,y1], lifted by f) to the nearest layer-0 particle
 * (edges excluded: the last row may sit up to dp inside the data's edge):
 * a lattice of side dp without gaps keeps it under dp/sqrt(2). */
static double coverage_gap(const lsph_boundary *b, const double origin[3],
                           double dp, double x0, double y0, double x1, double y1,
                           test_dem_fn f, void *u) {
  int nbx = (int)ceil((x1 - x0) / dp) + 3, nby = (int)ceil((y1 - y0) / dp) + 3;
  size_t nb = (size_t)nbx * nby;
  size_t *start = calloc(nb + 1, sizeof *start), *items = malloc(b->n * sizeof *items);
  size_t *fill = calloc(nb, sizeof *fill);
#define BIN(i) ((size_t)((int)floor((b->y[i] + origin[1] - y0) / dp) + 1) * nbx + \
                (size_t)((int)floor((b->x[i] + origin[0] - x0) / dp) + 1))
  for (size_t i = 0; i < b->n; i++) {
    if (b->layer[i] != 0) continue;
    double X = b->x[i] + origin[0], Y = b->y[i] + origin[1];
    if (X < x0 - dp || X > x1 + dp || Y < y0 - dp || Y > y1 + dp) continue;
    start[BIN(i) + 1]++;
  }
  for (size_t k = 0; k < nb; k++) start[k + 1] += start[k];
  for (size_t i = 0; i < b->n; i++) {
    if (b->layer[i] != 0) continue;
    double X = b->x[i] + origin[0], Y = b->y[i] + origin[1];
    if (X < x0 - dp || X > x1 + dp || Y < y0 - dp || Y > y1 + dp) continue;
    size_t k = BIN(i);
    items[start[k] + fill[k]++] = i;
  }
#undef BIN
  double worst = 0.0;
  int nx = (int)floor((x1 - x0) / (0.5 * dp)), ny = (int)floor((y1 - y0) / (0.5 * dp));
  for (int r = 0; r <= ny; r++)
    for (int c = 0; c <= nx; c++) {
      double X = x0 + c * 0.5 * dp, Y = y0 + r * 0.5 * dp, Z = f(X, Y, u);
      int bx = (int)floor((X - x0) / dp) + 1, by = (int)floor((Y - y0) / dp) + 1;
      double best = INFINITY;
      for (int j = by - 1; j <= by + 1; j++)
        for (int i = bx - 1; i <= bx + 1; i++) {
          if (i < 0 || j < 0 || i >= nbx || j >= nby) continue;
          size_t k = (size_t)j * nbx + i;
          for (size_t q = start[k]; q < start[k + 1]; q++) {
            size_t p = items[q];
            /* the surface point of a layer-0 particle: dp/2 up its normal */
            double dx = b->x[p] + 0.5 * dp * b->nx[p] + origin[0] - X,
                   dy = b->y[p] + 0.5 * dp * b->ny[p] + origin[1] - Y,
                   dz = b->z[p] + 0.5 * dp * b->nz[p] + origin[2] - Z;
            best = fmin(best, sqrt(dx * dx + dy * dy + dz * dz));
          }
        }
      worst = fmax(worst, best);
    }
  free(start);
  free(items);
  free(fill);
  return worst;
}

static size_t count_layer(const lsph_boundary *b, int l) {
  size_t n = 0;
  for (size_t i = 0; i < b->n; i++) n += b->layer[i] == l;
  return n;
}

static int read_dem(const char *path, lsph_dem *d) {
  lsph_error e;
  int rc = lsph_dem_read(path, NULL, d, NULL, &e);
  if (rc) fprintf(stderr, "read %s: %s\n", path, e.msg);
  return rc;
}

static lsph_terrain_options options(const lsph_dem *d, double dp, int layers) {
  lsph_terrain_options o;
  memset(&o, 0, sizeof o);
  o.spacing = dp;
  o.layers = layers;
  o.friction = 1;
  o.footprint = &d->footprint;
  return o;
}

/* ---- the cases ---- */

static void tilted_plane(const char *dir, double a, double b, const char *name) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s.tif", dir, name);
  plane p = {a, b, 300.0, 500000.0, 4000000.0};
  double gt[6] = {500000.0, 10.0, 0.0, 4000400.0, 0.0, -10.0};
  CHECK(test_write_dem(path, 60, 40, gt, 32633, plane_z, &p) == 0, "write %s", path);
  lsph_dem d;
  if (read_dem(path, &d)) {
    CHECK(0, "read");
    return;
  }
  CHECK(!d.reprojected, "%s: a projected DEM is kept", name);
  double dp = 4.0;
  lsph_terrain_options o = options(&d, dp, 3);
  o.origin[0] = 500300.0;
  o.origin[1] = 4000200.0;
  o.origin[2] = 250.0;
  lsph_boundary bd;
  lsph_error e;
  int rc = lsph_boundary_from_grid(&d.grid, &o, &bd, NULL, &e);
  CHECK(rc == 0, "%s: from_grid: %s", name, e.msg);
  if (rc) {
    lsph_dem_free(&d);
    return;
  }
  /* normals: exact to 1e-6 */
  double inv = 1.0 / sqrt(1 + a * a + b * b);
  double nerr = 0.0, derr = 0.0;
  int bad_layer = 0;
  for (size_t i = 0; i < bd.n; i++) {
    nerr = fmax(nerr, fabs(bd.nx[i] + a * inv));
    nerr = fmax(nerr, fabs(bd.ny[i] + b * inv));
    nerr = fmax(nerr, fabs(bd.nz[i] - inv));
    /* signed distance to the plane: -(layer + 1/2) dp */
    double x = bd.x[i] + o.origin[0], y = bd.y[i] + o.origin[1], z = bd.z[i] + o.origin[2];
    double dist = (z - plane_z(x, y, &p)) * inv;
    derr = fmax(derr, fabs(dist + (bd.layer[i] + 0.5) * dp));
    if (bd.layer[i] > 2) bad_layer = 1;
    if (bd.volume[i] != dp * dp * dp || bd.kind[i] != LSPH_BND_TERRAIN || bd.friction[i] != 1)
      bad_layer = 1;
  }
  CHECK(nerr < 1e-6, "%s: normal error %g", name, nerr);
  CHECK(derr < 1e-6, "%s: layer depth error %g", name, derr);
  CHECK(!bad_layer, "%s: layer, volume, kind or friction wrong", name);
  size_t n0 = count_layer(&bd, 0);
  CHECK(count_layer(&bd, 1) == n0 && count_layer(&bd, 2) == n0 && bd.n == 3 * n0,
        "%s: 3 layers of %zu, total %zu", name, n0, bd.n);
  /* spacing along the surface */
  double mean, lo, hi, within;
  nn_stats(&bd, dp, &mean, &lo, &hi, &within);
  CHECK(fabs(mean - dp) <= 0.02 * dp, "%s: mean spacing %g vs %g", name, mean, dp);
  CHECK(lo >= 0.98 * dp && hi <= 1.02 * dp, "%s: spacing %g..%g vs %g", name, lo, hi, dp);
  /* density: surface area / dp^2 (the footprint is the hull of cell
     centres, 590 x 390 m in plan) */
  double area = 590.0 * 390.0 / inv;
  double expect = area / (dp * dp);
  CHECK(fabs(n0 - expect) < 0.03 * expect, "%s: %zu particles per layer, area "
        "says %.0f", name, n0, expect);
  /* no gaps (the last row may sit up to dp inside the footprint's edge) */
  double gap = coverage_gap(&bd, o.origin, dp, 500005.0 + dp, 4000005.0 + dp,
                            500595.0 - dp, 4000395.0 - dp, plane_z, &p);
  CHECK(gap < 0.75 * dp, "%s: a point of the surface %g m from any particle", name, gap);
  printf("%s: %zu per layer, spacing mean %.6f min %.6f max %.6f, gap %.3f dp, "
         "normal error %.2g\n", name, n0, mean, lo, hi, gap / dp, nerr);
  lsph_boundary_free(&bd);
  lsph_dem_free(&d);
}

static void curved(const char *dir) {
  char path[512];
  /* paraboloid: the one-cell central differences of the bilinear surface
     give the exact gradient of a quadratic: tolerance 1e-6 */
  snprintf(path, sizeof path, "%s/bowl.tif", dir);
  bowl bw = {500000.0, 4000000.0, 0.002, 100.0};
  double gt[6] = {499700.0, 10.0, 0.0, 4000300.0, 0.0, -10.0};
  CHECK(test_write_dem(path, 60, 60, gt, 32633, bowl_z, &bw) == 0, "write bowl");
  lsph_dem d;
  if (!read_dem(path, &d)) {
    lsph_terrain_options o = options(&d, 5.0, 1);
    lsph_boundary b;
    lsph_error e;
    int rc = lsph_boundary_from_grid(&d.grid, &o, &b, NULL, &e);
    CHECK(rc == 0, "bowl: %s", e.msg);
    double err = 0.0;
    size_t used = 0;
    for (size_t i = 0; rc == 0 && i < b.n; i++) {
      /* the surface point the particle stands for: dp/2 up its normal */
      double x = b.x[i] + 2.5 * b.nx[i], y = b.y[i] + 2.5 * b.ny[i];
      /* one-sided differences within a cell of the data's edge */
      if (x < 499700 + 15 || x > 500300 - 15 || y < 3999700 + 15 || y > 4000300 - 15)
        continue;
      double gx = 2 * bw.k * (x - bw.x0), gy = 2 * bw.k * (y - bw.y0);
      double inv = 1 / sqrt(1 + gx * gx + gy * gy);
      err = fmax(err, fabs(b.nx[i] + gx * inv) + fabs(b.ny[i] + gy * inv) +
                          fabs(b.nz[i] - inv));
      used++;
    }
    CHECK(used > 1000 && err < 1e-6, "bowl: normal error %g over %zu", err, used);
    double mean, lo, hi, within;
    if (rc == 0) {
      nn_stats(&b, 5.0, &mean, &lo, &hi, &within);
      CHECK(fabs(mean - 5.0) < 0.02 * 5.0 && within > 0.95,
            "bowl: spacing mean %g, %.3f within 2%%", mean, within);
      double origin[3] = {0, 0, 0};
      double gap = coverage_gap(&b, origin, 5.0, 499710.0, 3999710.0, 500290.0,
                                4000290.0, bowl_z, &bw);
      CHECK(gap < 0.75 * 5.0, "bowl: a point of the surface %g m from any particle", gap);
      printf("bowl: normal error %.3g, spacing mean %.4f (min %.4f max %.4f), "
             "%.1f%% within 2%%, gap %.3f dp\n", err, mean, lo, hi, 100 * within, gap / 5.0);
    }
    lsph_boundary_free(&b);
    lsph_dem_free(&d);
  }

  /* cone (slope 0.8, 38.7 degrees): the gradient is not polynomial; the
     one-cell differences of the bilinear surface are within 1.5 degrees of
     the analytic normal more than 3 cells from the apex */
  snprintf(path, sizeof path, "%s/cone.tif", dir);
  cone cn = {500000.0, 4000000.0, 400.0, 0.8};
  CHECK(test_write_dem(path, 60, 60, gt, 32633, cone_z, &cn) == 0, "write cone");
  if (!read_dem(path, &d)) {
    lsph_terrain_options o = options(&d, 5.0, 1);
    lsph_boundary b;
    lsph_error e;
    int rc = lsph_boundary_from_grid(&d.grid, &o, &b, NULL, &e);
    CHECK(rc == 0, "cone: %s", e.msg);
    double worst = 0.0, sum = 0.0;
    size_t used = 0;
    for (size_t i = 0; rc == 0 && i < b.n; i++) {
      double x = b.x[i], y = b.y[i], r = hypot(x - cn.x0, y - cn.y0);
      if (r < 30.0) continue;
      if (x < 499700 + 15 || x > 500300 - 15 || y < 3999700 + 15 || y > 4000300 - 15)
        continue;
      double gx = -cn.s * (x - cn.x0) / r, gy = -cn.s * (y - cn.y0) / r;
      double inv = 1 / sqrt(1 + gx * gx + gy * gy);
      double dot = -b.nx[i] * gx * inv - b.ny[i] * gy * inv + b.nz[i] * inv;
      double ang = acos(fmin(1.0, dot)) * 180.0 / M_PI;
      worst = fmax(worst, ang);
      sum += ang;
      used++;
    }
    CHECK(used > 1000 && worst < 1.5, "cone: worst normal %g degrees", worst);
    if (used) printf("cone: normals within %.3f degrees (mean %.3f)\n", worst, sum / used);
    lsph_boundary_free(&b);
    lsph_dem_free(&d);
  }
}

static int log_count;
static char log_last[1024];
static void capture(int level, const char *line, void *user) {
  (void)user;
  if (level == LSPH_LOG_WARN) {
    log_count++;
    snprintf(log_last, sizeof log_last, "%s", line);
  }
}

static void nodata_hole(const char *dir) {
  char path[512], out[512];
  snprintf(path, sizeof path, "%s/hole.tif", dir);
  snprintf(out, sizeof out, "%s/hole.h5", dir);
  holed hp = {{0.2, 0.1, 300.0, 500000.0, 4000000.0}, 500200.0, 4000200.0, 45.0};
  double gt[6] = {500000.0, 10.0, 0.0, 4000400.0, 0.0, -10.0};
  CHECK(test_write_dem(path, 40, 40, gt, 32633, holed_z, &hp) == 0, "write hole");
  size_t holes = 0;
  for (int r = 0; r < 40; r++)
    for (int c = 0; c < 40; c++)
      holes += isnan(holed_z(gt[0] + (c + 0.5) * 10, gt[3] - (r + 0.5) * 10, &hp));
  lsph_dem2bnd_options o;
  memset(&o, 0, sizeof o);
  o.dem = path;
  o.output = out;
  o.spacing = 4.0;
  o.layers = 2;
  lsph_log lg = {capture, NULL, NULL};
  lsph_error e;
  log_count = 0;
  int rc = lsph_dem2bnd(&o, &lg, &e);
  CHECK(rc == 0, "hole: %s", e.msg);
  char want[64];
  snprintf(want, sizeof want, "%zu cells without data", holes);
  CHECK(log_count == 1 && strstr(log_last, want), "hole: log '%s' wants '%s'",
        log_last, want);
  lsph_file *f = NULL;
  if (rc == 0 && lsph_file_load(out, &f, &e) == 0) {
    lsph_boundary b;
    int64_t nd = -1;
    CHECK(lsph_file_read_boundary(f, &b, &e) == 0, "read boundary: %s", e.msg);
    CHECK(lsph_file_get_attr_i64(f, "/terrain", "nodata_cells", &nd, &e) == 0 &&
              nd == (int64_t)holes, "nodata_cells %lld vs %zu", (long long)nd, holes);
    lsph_meta m;
    CHECK(lsph_file_get_meta(f, &m, &e) == 0 && m.dim == 3, "hole: dim");
    /* the hole loses half a cell more to the bilinear interpolation: no
       particle within 45 m of its centre */
    size_t inside = 0;
    for (size_t i = 0; i < b.n; i++)
      if (b.layer[i] == 0 &&
          hypot(b.x[i] + m.origin[0] - hp.hx, b.y[i] + m.origin[1] - hp.hy) < hp.r)
        inside++;
    CHECK(b.n > 1000 && inside == 0, "hole: %zu particles in the hole of %zu", inside, b.n);
    lsph_meta_free(&m);
    lsph_boundary_free(&b);
    lsph_file_close(f);
  } else {
    CHECK(0, "hole: load %s", e.msg);
  }
}

static void geographic(const char *dir) {
  char path[512], out[512];
  snprintf(path, sizeof path, "%s/lonlat.tif", dir);
  snprintf(out, sizeof out, "%s/lonlat.h5", dir);
  double cs = 1.0 / 1200.0; /* 3 arc-seconds */
  double gt[6] = {10.0, cs, 0.0, 47.05, 0.0, -cs};
  CHECK(test_write_dem(path, 60, 60, gt, 4326, lonlat_z, NULL) == 0, "write lonlat");
  lsph_dem d;
  if (read_dem(path, &d) == 0) {
    CHECK(d.reprojected, "lonlat: reprojected");
    OGRSpatialReferenceH s = OSRNewSpatialReference(NULL);
    CHECK(OSRSetFromUserInput(s, d.grid.crs_wkt) == OGRERR_NONE && OSRIsProjected(s),
          "lonlat: grid CRS projected");
    const char *code = OSRGetAuthorityCode(s, NULL);
    CHECK(code && !strcmp(code, "32632"), "lonlat: UTM 32N, got %s", code ? code : "none");
    OSRDestroySpatialReference(s);
    /* 3" of longitude at 47 N is 63.2 m, of latitude 92.6 m: square cells
       keep the finer */
    CHECK(d.grid.gt[1] > 62.5 && d.grid.gt[1] < 63.5 && d.grid.gt[5] == -d.grid.gt[1],
          "lonlat: cell %g x %g", d.grid.gt[1], d.grid.gt[5]);
    /* values: bilinear resampling of a field linear in lon/lat is exact
       inside the footprint */
    double err = 0.0;
    size_t nchk = 0;
    for (int r = 0; r < d.grid.ny; r += 3)
      for (int c = 0; c < d.grid.nx; c += 3) {
        double z = lsph_grid_at(&d.grid, c, r);
        if (isnan(z)) continue;
        double x = d.grid.gt[0] + (c + 0.5) * d.grid.gt[1];
        double y = d.grid.gt[3] + (r + 0.5) * d.grid.gt[5];
        /* past the hull of source cell centres GDAL extrapolates */
        if (!lsph_polygons_contain(&d.footprint, x, y)) continue;
        lsph_error e;
        if (lsph_crs_transform(d.grid.crs_wkt, "EPSG:4326", 1, &x, &y, &e)) continue;
        err = fmax(err, fabs(z - lonlat_z(x, y, NULL)));
        nchk++;
      }
    CHECK(nchk > 100 && err < 1e-3, "lonlat: resampled values off by %g (%zu)", err, nchk);
    /* no cell inside the footprint is reported without data */
    lsph_terrain_options o = options(&d, 40.0, 3);
    CHECK(lsph_grid_count_nodata(&d.grid, &o) == 0, "lonlat: %zu nodata cells",
          lsph_grid_count_nodata(&d.grid, &o));
    lsph_boundary b;
    lsph_error e;
    int rc = lsph_boundary_from_grid(&d.grid, &o, &b, NULL, &e);
    CHECK(rc == 0, "lonlat: %s", e.msg);
    if (rc == 0) {
      double mean, lo, hi, within;
      nn_stats(&b, 40.0, &mean, &lo, &hi, &within);
      CHECK(fabs(mean - 40.0) < 0.02 * 40.0 && within > 0.98,
            "lonlat: spacing %g (%.3f within 2%%)", mean, within);
      printf("lonlat: %zu particles, spacing mean %.4f m (min %.4f max %.4f)\n", b.n,
             mean, lo, hi);
    }
    lsph_boundary_free(&b);
    lsph_dem_free(&d);
  }
  /* a window in the output (UTM) CRS crops the reprojected grid */
  {
    double x = 10.025, y = 47.025;
    lsph_error e;
    CHECK(lsph_crs_transform("EPSG:4326", "EPSG:32632", 1, &x, &y, &e) == 0, "transform");
    lsph_dem_request rq = {NULL, NULL, 1, {x - 500.0, y - 300.0, x + 500.0, y + 300.0}};
    lsph_dem dw;
    int rc = lsph_dem_read(path, &rq, &dw, NULL, &e);
    CHECK(rc == 0, "lonlat window: %s", e.msg);
    if (rc == 0) {
      double fb[4];
      lsph_polygons_bounds(&dw.footprint, fb);
      CHECK(fabs(fb[0] - rq.window[0]) < 1e-6 && fabs(fb[3] - rq.window[3]) < 1e-6,
            "lonlat window footprint %f %f", fb[0], fb[3]);
      CHECK(dw.grid.nx * dw.grid.gt[1] < 1000.0 + 4 * 63.3 &&
                dw.grid.ny * dw.grid.gt[1] < 600.0 + 4 * 63.3, "lonlat window grid %d x %d",
            dw.grid.nx, dw.grid.ny);
      lsph_terrain_options o = options(&dw, 20.0, 1);
      lsph_boundary b;
      rc = lsph_boundary_from_grid(&dw.grid, &o, &b, NULL, &e);
      CHECK(rc == 0, "lonlat window particles: %s", e.msg);
      size_t out = 0;
      for (size_t i = 0; rc == 0 && i < b.n; i++) { /* surface points: dp/2 up */
        double x = b.x[i] + 10.0 * b.nx[i], y = b.y[i] + 10.0 * b.ny[i];
        out += x < rq.window[0] || x > rq.window[2] || y < rq.window[1] || y > rq.window[3];
      }
      CHECK(rc == 0 && out == 0 && b.n > 0.9 * 1000 * 600 / 400.0,
            "lonlat window: %zu particles, %zu outside", b.n, out);
      lsph_boundary_free(&b);
      lsph_dem_free(&dw);
    }
    lsph_dem_request far = {NULL, NULL, 1, {0.0, 0.0, 100.0, 100.0}};
    rc = lsph_dem_read(path, &far, &dw, NULL, &e);
    CHECK(rc == LSPH_EDATA && strstr(e.msg, "outside the DEM"), "lonlat far window: %s", e.msg);
  }

  /* through the stage: the file's CRS is projected */
  lsph_dem2bnd_options so;
  memset(&so, 0, sizeof so);
  so.dem = path;
  so.output = out;
  so.spacing = 50.0;
  so.layers = 3;
  so.free_slip = 1;
  lsph_error e;
  int rc = lsph_dem2bnd(&so, NULL, &e);
  CHECK(rc == 0, "lonlat stage: %s", e.msg);
  lsph_file *f = NULL;
  if (rc == 0 && lsph_file_load(out, &f, &e) == 0) {
    lsph_meta m;
    CHECK(lsph_file_get_meta(f, &m, &e) == 0, "meta");
    OGRSpatialReferenceH s = OSRNewSpatialReference(NULL);
    CHECK(OSRSetFromUserInput(s, m.crs_wkt) == OGRERR_NONE && OSRIsProjected(s),
          "lonlat: file CRS projected");
    OSRDestroySpatialReference(s);
    CHECK(m.spacing == 50.0 && m.origin[0] > 400000 && m.origin[0] < 900000 &&
              m.origin[1] > 5000000, "lonlat: origin %f %f", m.origin[0], m.origin[1]);
    lsph_boundary b;
    CHECK(lsph_file_read_boundary(f, &b, &e) == 0, "read");
    int slip = 1;
    for (size_t i = 0; i < b.n; i++) slip &= b.friction[i] == 0;
    CHECK(b.n > 0 && slip, "lonlat: free slip everywhere");
    double zmin = INFINITY;
    for (size_t i = 0; i < b.n; i++)
      if (b.layer[i] == 0) zmin = fmin(zmin, b.z[i] + 25.0 * b.nz[i]); /* surface */
    CHECK(zmin >= 0.0 && zmin < 50.0, "lonlat: origin z below the terrain (%g)", zmin);
    lsph_boundary_free(&b);
    lsph_meta_free(&m);
    lsph_file_close(f);
  }
}

static void clip_polygon(const char *dir) {
  char path[512], poly[512], out[512];
  snprintf(path, sizeof path, "%s/clipdem.tif", dir);
  snprintf(poly, sizeof poly, "%s/clip.geojson", dir);
  snprintf(out, sizeof out, "%s/clip.h5", dir);
  plane p = {0.25, 0.0, 300.0, 500000.0, 4000000.0};
  double gt[6] = {500000.0, 10.0, 0.0, 4000400.0, 0.0, -10.0};
  CHECK(test_write_dem(path, 40, 40, gt, 32633, plane_z, &p) == 0, "write");
  /* a 200 x 100 m rectangle with a 50 x 50 m hole */
  FILE *fp = fopen(poly, "w");
  fprintf(fp, "{\"type\":\"FeatureCollection\",\"crs\":{\"type\":\"name\",\"properties\":"
              "{\"name\":\"urn:ogc:def:crs:EPSG::32633\"}},\"features\":[{\"type\":"
              "\"Feature\",\"properties\":{},\"geometry\":{\"type\":\"Polygon\","
              "\"coordinates\":[[[500100,4000100],[500300,4000100],[500300,4000200],"
              "[500100,4000200],[500100,4000100]],[[500175,4000125],[500225,4000125],"
              "[500225,4000175],[500175,4000175],[500175,4000125]]]}}]}\n");
  fclose(fp);
  lsph_dem2bnd_options o;
  memset(&o, 0, sizeof o);
  o.dem = path;
  o.output = out;
  o.spacing = 5.0;
  o.layers = 1;
  o.clip = poly;
  lsph_error e;
  int rc = lsph_dem2bnd(&o, NULL, &e);
  CHECK(rc == 0, "clip: %s", e.msg);
  lsph_file *f = NULL;
  if (rc == 0 && lsph_file_load(out, &f, &e) == 0) {
    lsph_meta m;
    lsph_boundary b;
    lsph_file_get_meta(f, &m, &e);
    CHECK(lsph_file_read_boundary(f, &b, &e) == 0, "read");
    size_t outside = 0;
    for (size_t i = 0; i < b.n; i++) {
      double x = b.x[i] + m.origin[0], y = b.y[i] + m.origin[1];
      int in_rect = x >= 500100 && x <= 500300 && y >= 4000100 && y <= 4000200;
      int in_hole = x > 500175 && x < 500225 && y > 4000125 && y < 4000175;
      outside += !in_rect || in_hole;
    }
    double area = (200.0 * 100.0 - 50.0 * 50.0) * sqrt(1 + 0.25 * 0.25);
    CHECK(outside == 0, "clip: %zu particles outside the polygon", outside);
    CHECK(fabs(b.n - area / 25.0) < 0.1 * area / 25.0, "clip: %zu particles, area "
          "says %.0f", b.n, area / 25.0);
    lsph_boundary_free(&b);
    lsph_meta_free(&m);
    lsph_file_close(f);
  }
}

static void profile_2d(const char *dir) {
  char path[512], out[512];
  snprintf(path, sizeof path, "%s/prof.tif", dir);
  snprintf(out, sizeof out, "%s/prof.h5", dir);
  plane p = {0.4, -0.3, 300.0, 500000.0, 4000000.0};
  double gt[6] = {500000.0, 10.0, 0.0, 4000400.0, 0.0, -10.0};
  CHECK(test_write_dem(path, 40, 40, gt, 32633, plane_z, &p) == 0, "write");
  double pv[6] = {500020.0, 4000030.0, 500300.0, 4000250.0, 500380.0, 4000100.0};
  lsph_dem2bnd_options o;
  memset(&o, 0, sizeof o);
  o.dem = path;
  o.output = out;
  o.spacing = 3.0;
  o.layers = 3;
  o.profile = pv;
  o.profile_vertices = 3;
  lsph_error e;
  int rc = lsph_dem2bnd(&o, NULL, &e);
  CHECK(rc == 0, "profile: %s", e.msg);
  lsph_file *f = NULL;
  if (rc == 0 && lsph_file_load(out, &f, &e) == 0) {
    lsph_meta m;
    lsph_boundary b;
    CHECK(lsph_file_get_meta(f, &m, &e) == 0 && m.dim == 2, "profile: dim %d", m.dim);
    CHECK(m.origin[0] == pv[0] && m.origin[1] == pv[1], "profile: origin at vertex 1");
    CHECK(lsph_file_has(f, "/terrain/profile/s") && lsph_file_has(f, "/terrain/profile/z"),
          "profile datasets");
    CHECK(lsph_file_read_boundary(f, &b, &e) == 0, "read");
    size_t n0 = count_layer(&b, 0);
    CHECK(b.n == 3 * n0 && n0 > 100, "profile: %zu = 3 x %zu", b.n, n0);
    /* slopes along the two segments */
    double L1 = hypot(pv[2] - pv[0], pv[3] - pv[1]);
    double m1 = (p.a * (pv[2] - pv[0]) + p.b * (pv[3] - pv[1])) / L1;
    double m2 = (p.a * (pv[4] - pv[2]) + p.b * (pv[5] - pv[3])) /
                hypot(pv[4] - pv[2], pv[5] - pv[3]);
    double serr = 0.0, nerr = 0.0, yabs = 0.0;
    size_t used = 0;
    for (size_t i = 0; i + 1 < n0; i++) {
      /* between the surface points (dp/2 up the normals) */
      double d = hypot(b.x[i + 1] + 1.5 * b.nx[i + 1] - b.x[i] - 1.5 * b.nx[i],
                       b.z[i + 1] + 1.5 * b.nz[i + 1] - b.z[i] - 1.5 * b.nz[i]);
      if (b.x[i + 1] < L1 - 3.0 * 1.01 || b.x[i] > L1 + 10.0) /* a straight part */
        serr = fmax(serr, fabs(d - 3.0));
      yabs = fmax(yabs, fabs(b.y[i]) + fabs(b.ny[i]));
      /* normals away from the bend (one cell each side) */
      double s = b.x[i], mm;
      if (s < L1 - 10.0) mm = m1;
      else if (s > L1 + 10.0) mm = m2;
      else continue;
      double inv = 1 / sqrt(1 + mm * mm);
      nerr = fmax(nerr, fabs(b.nx[i] + mm * inv) + fabs(b.nz[i] - inv));
      used++;
    }
    CHECK(serr < 1e-6, "profile: spacing error %g", serr);
    CHECK(nerr < 1e-6 && used > 100, "profile: normal error %g", nerr);
    CHECK(yabs == 0.0, "profile: y components");
    /* layers: k dp along the normal */
    double lerr = 0.0;
    for (size_t i = 0; i < n0; i++)
      for (int l = 1; l < 3; l++) {
        size_t k = l * n0 + i;
        lerr = fmax(lerr, fabs(hypot(b.x[k] - b.x[i], b.z[k] - b.z[i]) - l * 3.0));
      }
    CHECK(lerr < 1e-9, "profile: layer offsets %g", lerr);
    lsph_boundary_free(&b);
    lsph_meta_free(&m);
    lsph_file_close(f);
  }
}

static void refusals(const char *dir) {
  char path[512], nd[512], out[512];
  snprintf(path, sizeof path, "%s/small.tif", dir);
  snprintf(nd, sizeof nd, "%s/allnodata.tif", dir);
  snprintf(out, sizeof out, "%s/refused.h5", dir);
  plane p = {0.1, 0.1, 300.0, 0.0, 0.0};
  double gt[6] = {500000.0, 10.0, 0.0, 4000400.0, 0.0, -10.0};
  CHECK(test_write_dem(path, 20, 20, gt, 32633, plane_z, &p) == 0, "write");
  CHECK(test_write_dem(nd, 20, 20, gt, 32633, nodata_z, NULL) == 0, "write");
  lsph_dem d;
  lsph_error e;
  lsph_dem_request rq = {NULL, NULL, 1, {0.0, 0.0, 100.0, 100.0}};
  int rc = lsph_dem_read(path, &rq, &d, NULL, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "outside the DEM"), "window outside: %d %s", rc, e.msg);
  rc = lsph_dem_read(nd, NULL, &d, NULL, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "nodata"), "all nodata: %d %s", rc, e.msg);
  /* a window inside the DEM crops it */
  lsph_dem_request rq2 = {NULL, NULL, 1, {500050.0, 4000250.0, 500125.0, 4000350.0}};
  rc = lsph_dem_read(path, &rq2, &d, NULL, &e);
  CHECK(rc == 0 && d.grid.nx == 8 && d.grid.ny == 10 && d.grid.gt[0] == 500050.0,
        "window crop: %d x %d at %g", d.grid.nx, d.grid.ny, d.grid.gt[0]);
  if (rc == 0) lsph_dem_free(&d);

  /* memory: refused with the estimate, before allocating (fast) */
  lsph_dem2bnd_options o;
  memset(&o, 0, sizeof o);
  o.dem = path;
  o.output = out;
  o.spacing = 1e-4;
  o.layers = 3;
  clock_t t0 = clock();
  rc = lsph_dem2bnd(&o, NULL, &e);
  double secs = (double)(clock() - t0) / CLOCKS_PER_SEC;
  CHECK(rc == LSPH_ENOMEM && strstr(e.msg, "particles"), "memory: %d %s", rc, e.msg);
  CHECK(secs < 5.0, "memory: refusal took %g s", secs);
  FILE *f = fopen(out, "rb");
  CHECK(!f, "memory: no output file left");
  if (f) fclose(f);
  /* an explicit cap */
  o.spacing = 5.0;
  o.max_bytes = 1000.0;
  rc = lsph_dem2bnd(&o, NULL, &e);
  CHECK(rc == LSPH_ENOMEM, "memory cap: %d %s", rc, e.msg);
  o.max_bytes = 0.0;
  o.spacing = 0.0;
  rc = lsph_dem2bnd(&o, NULL, &e);
  CHECK(rc == LSPH_EUSAGE, "spacing 0: %d", rc);
  /* no CRS and none stated */
  char nocrs[512];
  snprintf(nocrs, sizeof nocrs, "%s/nocrs.tif", dir);
  CHECK(test_write_dem(nocrs, 20, 20, gt, 0, plane_z, &p) == 0, "write");
  rc = lsph_dem_read(nocrs, NULL, &d, NULL, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "no CRS"), "no CRS: %d %s", rc, e.msg);
  lsph_dem_request rq3 = {"EPSG:32633", NULL, 0, {0}};
  rc = lsph_dem_read(nocrs, &rq3, &d, NULL, &e);
  CHECK(rc == 0 && !d.reprojected && strlen(d.grid.crs_wkt) > 10, "s_srs: %d %s", rc, e.msg);
  if (rc == 0) lsph_dem_free(&d);
}

int main(void) {
  const char *dir = test_tmpdir();
  tilted_plane(dir, 0.3, 0.2, "plane_diag");
  tilted_plane(dir, 0.0, -0.7, "plane_y");
  tilted_plane(dir, 1.2, 1.1, "plane_steep");
  curved(dir);
  nodata_hole(dir);
  geographic(dir);
  clip_polygon(dir);
  profile_2d(dir);
  refusals(dir);
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd)) fprintf(stderr, "could not remove %s\n", dir);
  return test_summary("dem2bnd");
}
