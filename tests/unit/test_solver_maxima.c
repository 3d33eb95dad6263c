/* Per-cell maxima on the terrain grid of a 3D run, through the whole
 * pipeline in-process: a plane DEM written with GDAL (25 degrees, descending
 * along +x, 0.2 m cells), lsph_dem2bnd (dp = 0.1 m), lsph_seed_file with a
 * thickness raster (a 0.8 m square, 0.3 m thick), lsph_run_file for 0.7 s.
 * Checks: the four maxima grids (max_depth, max_speed, max_pressure,
 * arrival_time) have the shape and geotransform of /terrain/elevation; they
 * are NaN where the flow never went (upslope of the source and along the
 * side edges) and positive where it did; under the source the max depth is
 * the seeded thickness normal to the plane (the state at t = 0, arrival time
 * 0); no max_pressure is negative (tension counts as 0); downslope the
 * arrival time grows with the distance. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lsph/grid.h"
#include "lsph/pipefile.h"
#include "lsph/seed.h"
#include "lsph/run.h"
#include "lsph/terrain.h"
#include "test_util.h"

#define X0 500000.0
#define Y0 4000000.0
#define CELL 0.2
#define NX 40
#define NY 15
static const double slope = 25, thick = 0.3, dp = 0.1;
/* the source square in map coordinates */
static const double sx0 = X0 + 0.6, sx1 = X0 + 1.4, sy0 = Y0 + 1.1, sy1 = Y0 + 1.9;

static double plane(double x, double y, void *u) {
  (void)y, (void)u;
  return 100.0 - tan(slope * M_PI / 180) * (x - X0);
}

static double source(double x, double y, void *u) {
  (void)u;
  return x > sx0 && x < sx1 && y > sy0 && y < sy1 ? thick : 0.0;
}

static int read_grid(lsph_file *f, const char *path, lsph_grid *g) {
  lsph_error e = {0};
  memset(g, 0, sizeof *g);
  int rc = lsph_file_read_grid(f, path, g, &e);
  CHECK(rc == 0, "%s: %s", path, e.msg);
  return rc;
}

int main(void) {
  const char *dir = test_tmpdir();
  char dem[1024], tif[1024], bnd[1024], seeded[1024], out[1024], xmf[1100];
  snprintf(dem, sizeof dem, "%s/plane.tif", dir);
  snprintf(tif, sizeof tif, "%s/thickness.tif", dir);
  snprintf(bnd, sizeof bnd, "%s/plane.h5", dir);
  snprintf(seeded, sizeof seeded, "%s/seeded.h5", dir);
  snprintf(out, sizeof out, "%s/run.h5", dir);
  snprintf(xmf, sizeof xmf, "%s.xmf", out);
  double gt[6] = {X0, CELL, 0, Y0 + NY * CELL, 0, -CELL};
  CHECK(test_write_dem(dem, NX, NY, gt, 32633, plane, NULL) == 0, "write %s", dem);
  CHECK(test_write_dem(tif, NX, NY, gt, 32633, source, NULL) == 0, "write %s", tif);

  lsph_error e = {0};
  lsph_dem2bnd_options bo;
  memset(&bo, 0, sizeof bo);
  bo.dem = dem;
  bo.output = bnd;
  bo.spacing = dp;
  bo.layers = 3;
  int rc = lsph_dem2bnd(&bo, NULL, &e);
  CHECK(rc == 0, "dem2bnd: %s", e.msg);

  lsph_source src;
  memset(&src, 0, sizeof src);
  src.kind = LSPH_SOURCE_RASTER;
  src.path = tif;
  src.thickness = NAN;
  lsph_material mud = {"mud", 1500, 2.0, 0, 0, 0, 0.05};
  lsph_seed_options so;
  memset(&so, 0, sizeof so);
  so.nsources = 1;
  so.sources = &src;
  so.nmaterials = 1;
  so.materials = &mud;
  so.tolerance = 0.2;
  lsph_seed_report sr;
  if (!rc) {
    rc = lsph_seed_file(bnd, seeded, &so, "test_solver_maxima", 0, NULL, NULL, &sr, &e);
    CHECK(rc == 0, "seed: %s", e.msg);
  }
  if (!rc) printf("seeded %zu particles, %.4g m^3, tallest column %.3f m\n", sr.particles,
                  sr.seeded_volume, sr.thickness_max);

  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.end_time = 0.7;
  c.series_every = 0.01;
  lsph_run_request rq;
  memset(&rq, 0, sizeof rq);
  rq.input = seeded;
  rq.output = out;
  rq.program = "test_solver_maxima";
  lsph_run_summary sum;
  if (!rc) {
    rc = lsph_run_file(&rq, &c, NULL, &sum, &e);
    CHECK(rc == 0, "run: %s", e.msg);
  }
  lsph_file *f = NULL;
  if (!rc) {
    rc = lsph_file_load(out, &f, &e);
    CHECK(rc == 0, "%s: %s", out, e.msg);
  }
  if (rc) return test_summary("solver_maxima");
  printf("run: %s, %ld steps to t = %.3f s\n", sum.status, sum.steps, sum.end_time);

  lsph_grid elev, g[4];
  const char *names[4] = {"/run/maxima/max_depth", "/run/maxima/max_speed",
                          "/run/maxima/max_pressure", "/run/maxima/arrival_time"};
  rc = read_grid(f, "/terrain/elevation", &elev);
  for (int k = 0; k < 4; k++) rc |= read_grid(f, names[k], &g[k]);
  lsph_file_close(f);
  if (rc) return test_summary("solver_maxima");
  for (int k = 0; k < 4; k++) {
    CHECK(g[k].nx == elev.nx && g[k].ny == elev.ny, "%s: %dx%d vs terrain %dx%d", names[k],
          g[k].nx, g[k].ny, elev.nx, elev.ny);
    CHECK(memcmp(g[k].gt, elev.gt, sizeof elev.gt) == 0, "%s: geotransform of the terrain",
          names[k]);
  }
  CHECK(elev.nx == NX && elev.ny == NY, "terrain grid %dx%d", elev.nx, elev.ny);
  if (g[0].nx != elev.nx || g[0].ny != elev.ny) return test_summary("solver_maxima");

  const double thick_normal = thick * cos(slope * M_PI / 180);
  size_t n_src = 0, src_bad = 0, reached = 0, not_positive = 0, n_far = 0, far_bad = 0;
  size_t nan_mixed = 0, p_negative = 0;
  double pmin = INFINITY;
  double dmin = INFINITY, dmax = -INFINITY, xfront = -INFINITY;
  for (int r = 0; r < elev.ny; r++)
    for (int col = 0; col < elev.nx; col++) {
      size_t i = (size_t)r * elev.nx + col;
      double x = elev.gt[0] + (col + 0.5) * elev.gt[1], y = elev.gt[3] + (r + 0.5) * elev.gt[5];
      double d = g[0].z[i], v = g[1].z[i], p = g[2].z[i], t = g[3].z[i];
      int nans = isnan(d) + isnan(v) + isnan(p) + isnan(t);
      if (nans != 0 && nans != 4) nan_mixed++;
      if (p < 0) p_negative++;
      if (p < pmin) pmin = p;
      if (!isnan(t)) {
        reached++;
        if (!(d > 0 && v > 0 && t >= 0)) not_positive++;
        if (x > xfront) xfront = x;
      }
      /* cells wholly under the source */
      if (x - CELL / 2 > sx0 && x + CELL / 2 < sx1 && y - CELL / 2 > sy0 && y + CELL / 2 < sy1) {
        n_src++;
        if (d < dmin) dmin = d;
        if (d > dmax) dmax = d;
        /* the depth is normal to the terrain: the seeded vertical columns
           (three particles, 0.3 m exactly) are thick * cos(slope) */
        if (!(fabs(d - thick_normal) <= 0.1 * thick_normal) || t != 0 || !(p > 0)) src_bad++;
      }
      /* where the flow cannot have gone: well upslope, and the side strips */
      if (x < sx0 - 0.4 || y < Y0 + 0.3 || y > Y0 + NY * CELL - 0.3) {
        n_far++;
        if (nans != 4) far_bad++;
      }
    }
  printf("%zu cells reached; source cells: max depth %.3f-%.3f m (seeded %.2f m); front cell "
         "at x = %.2f m from the DEM edge\n", reached, dmin, dmax, thick, xfront - X0);
  printf("source cells' normal thickness %.4f m (seeded %.2f m vertical)\n", thick_normal, thick);
  /* max_pressure is the largest compressive pressure, max(p, 0)
     (docs/post.md): without the clip this run has 6 cells whose particles
     were only ever in tension (down to -661 Pa) */
  printf("max_pressure: %zu cells negative, lowest %g Pa\n", p_negative, pmin);
  CHECK(p_negative == 0, "%zu cells of max_pressure negative (lowest %g Pa)", p_negative, pmin);
  CHECK(nan_mixed == 0, "%zu cells NaN in some grids only", nan_mixed);
  CHECK(not_positive == 0, "%zu reached cells with a depth, speed or arrival not positive",
        not_positive);
  CHECK(n_src >= 4 && src_bad == 0, "%zu of %zu source cells off the seeded thickness, not "
        "reached at t = 0, or without pressure", src_bad, n_src);
  CHECK(n_far > 50 && far_bad == 0, "%zu of %zu cells out of the flow's way not NaN", far_bad,
        n_far);
  CHECK(xfront > sx1 + 0.3, "the flow went downslope (front cell at %.2f m)", xfront - X0);
  /* arrival time along the centre line grows downslope of the source */
  int rmid = (int)((Y0 + NY * CELL - 0.5 * (sy0 + sy1)) / CELL);
  size_t inversions = 0, nline = 0;
  double last = -1;
  for (int col = 0; col < elev.nx; col++) {
    double x = elev.gt[0] + (col + 0.5) * elev.gt[1];
    double t = g[3].z[(size_t)rmid * elev.nx + col];
    if (x < sx1 || isnan(t)) continue;
    nline++;
    if (t < last - 0.02) inversions++;
    if (t > last) last = t;
  }
  CHECK(nline >= 3 && inversions == 0, "arrival time grows downslope (%zu inversions in %zu "
        "cells)", inversions, nline);
  lsph_grid_free(&elev);
  for (int k = 0; k < 4; k++) lsph_grid_free(&g[k]);
  remove(dem), remove(tif), remove(bnd), remove(seeded), remove(out), remove(xmf);
  rmdir(dir);
  return test_summary("solver_maxima");
}
