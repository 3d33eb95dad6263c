/* Raster and vector readers: DEM values and nodata, south-up rasters, ESRI
 * ASCII grids, resampling onto a grid in another CRS, crops, UTM zones, the
 * refusals (missing, not a raster, truncated GeoTIFF), and OGR polygons
 * (holes, multipolygons, attributes, reprojection, invalid geometries). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/grid_io.h"
#include "lsph/vectors.h"
#include "test_util.h"

static double plane(double x, double y, void *u) {
  (void)u;
  return 100.0 + 0.5 * (x - 500000.0) - 0.25 * (y - 4000000.0);
}
static double plane_hole(double x, double y, void *u) {
  if (x > 500040 && x < 500060 && y > 4000140 && y < 4000160) return NAN;
  return plane(x, y, u);
}
static double lonlat(double lon, double lat, void *u) {
  (void)u;
  return 1000.0 + 3000.0 * (lon - 10.0) - 1500.0 * (lat - 47.0);
}

static void write_text(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  if (!f) return;
  fputs(text, f);
  fclose(f);
}

static void rasters(const char *dir) {
  char p[512];
  lsph_error e;
  lsph_grid g;
  double gt[6] = {500000.0, 10.0, 0.0, 4000200.0, 0.0, -10.0};

  snprintf(p, sizeof p, "%s/hole.tif", dir);
  CHECK(test_write_dem(p, 12, 20, gt, 32633, plane_hole, NULL) == 0, "write");
  int rc = lsph_grid_read(p, &g, &e);
  CHECK(rc == 0, "read: %s", e.msg);
  if (rc == 0) {
    CHECK(g.nx == 12 && g.ny == 20 && g.gt[0] == 500000.0 && g.gt[5] == -10.0, "geometry");
    CHECK(strstr(g.crs_wkt, "UTM") != NULL, "crs: %.60s", g.crs_wkt);
    size_t nan = 0;
    double err = 0;
    for (int r = 0; r < g.ny; r++)
      for (int c = 0; c < g.nx; c++) {
        double z = lsph_grid_at(&g, c, r);
        double x = gt[0] + (c + 0.5) * 10, y = gt[3] - (r + 0.5) * 10;
        if (isnan(z)) nan++;
        else err = fmax(err, fabs(z - plane(x, y, NULL)));
      }
    CHECK(nan == 4 && err < 1e-9, "nodata %zu (want 4), values off %g", nan, err);
    /* bilinear sampling of a plane is exact */
    CHECK_CLOSE(lsph_grid_sample(&g, 500017.3, 4000111.1), plane(500017.3, 4000111.1, NULL),
                1e-9, "sample");
    lsph_grid c;
    double rect[4] = {500021.0, 4000050.0, 500049.0, 4000099.0};
    CHECK(lsph_grid_crop(&g, rect, &c, &e) == 0 && c.nx == 3 && c.ny == 5 &&
              c.gt[0] == 500020.0 && c.gt[3] == 4000100.0 &&
              lsph_grid_at(&c, 0, 0) == lsph_grid_at(&g, 2, 10),
          "crop %d x %d at %g %g", c.nx, c.ny, c.gt[0], c.gt[3]);
    lsph_grid_free(&c);
    double off[4] = {0, 0, 10, 10};
    CHECK(lsph_grid_crop(&g, off, &c, &e) == LSPH_EDATA, "crop outside");
    lsph_grid_free(&g);
  }

  /* south-up raster: read north-up, same surface */
  snprintf(p, sizeof p, "%s/southup.tif", dir);
  double gs[6] = {500000.0, 10.0, 0.0, 4000000.0, 0.0, 10.0};
  CHECK(test_write_dem(p, 12, 20, gs, 32633, plane, NULL) == 0, "write");
  if (lsph_grid_read(p, &g, &e) == 0) {
    CHECK(g.gt[5] < 0 && g.gt[3] == 4000200.0, "north-up: %g %g", g.gt[3], g.gt[5]);
    CHECK_CLOSE(lsph_grid_sample(&g, 500033.0, 4000177.0), plane(500033.0, 4000177.0, NULL),
                1e-9, "south-up sample");
    lsph_grid_free(&g);
  } else {
    CHECK(0, "south-up: %s", e.msg);
  }

  /* ESRI ASCII grid */
  snprintf(p, sizeof p, "%s/grid.asc", dir);
  write_text(p, "ncols 3\nnrows 2\nxllcorner 100\nyllcorner 200\ncellsize 5\n"
                "NODATA_value -9999\n1 2 3\n4 -9999 6\n");
  rc = lsph_grid_read(p, &g, &e);
  CHECK(rc == 0, "asc: %s", e.msg);
  if (rc == 0) {
    CHECK(g.nx == 3 && g.ny == 2 && g.gt[3] == 210.0 && lsph_grid_at(&g, 2, 1) == 6.0 &&
              isnan(lsph_grid_at(&g, 1, 1)) && g.crs_wkt[0] == '\0',
          "asc contents");
    lsph_grid_free(&g);
  }

  /* resampling onto a grid in another CRS: a field linear in lon/lat */
  snprintf(p, sizeof p, "%s/ll.tif", dir);
  double cs = 1.0 / 1200.0;
  double gl[6] = {10.0, cs, 0.0, 47.05, 0.0, -cs};
  CHECK(test_write_dem(p, 40, 40, gl, 4326, lonlat, NULL) == 0, "write");
  lsph_grid t;
  memset(&t, 0, sizeof t);
  lsph_grid_alloc(&t, 30, 30);
  free(t.crs_wkt);
  t.crs_wkt = lsph_crs_wkt_from_user("EPSG:32632", "test", &e);
  CHECK(t.crs_wkt != NULL, "crs from user");
  double cx = 10.0 + 20 * cs, cy = 47.05 - 20 * cs;
  lsph_crs_transform("EPSG:4326", t.crs_wkt, 1, &cx, &cy, &e);
  double tg[6] = {floor(cx) - 750.0, 50.0, 0.0, floor(cy) + 750.0, 0.0, -50.0};
  memcpy(t.gt, tg, sizeof tg);
  lsph_grid o;
  rc = lsph_grid_read_onto(p, &t, &o, &e);
  CHECK(rc == 0, "onto: %s", e.msg);
  if (rc == 0) {
    double err = 0.0;
    size_t used = 0, nans = 0;
    for (int r = 0; r < o.ny; r++)
      for (int c = 0; c < o.nx; c++) {
        double x = tg[0] + (c + 0.5) * 50, y = tg[3] - (r + 0.5) * 50;
        lsph_crs_transform(t.crs_wkt, "EPSG:4326", 1, &x, &y, &e);
        /* inside the hull of source cell centres */
        int in = x > 10.0 + cs && x < 10.0 + 39 * cs && y < 47.05 - cs && y > 47.05 - 39 * cs;
        double z = lsph_grid_at(&o, c, r);
        if (isnan(z)) nans++;
        if (!in) continue;
        err = fmax(err, fabs(z - lonlat(x, y, NULL)));
        used++;
      }
    CHECK(used > 400 && err < 1e-6, "onto: error %g over %zu", err, used);
    CHECK(o.nx == 30 && !strcmp(o.crs_wkt, t.crs_wkt), "onto geometry");
    lsph_grid_free(&o);
  }
  /* a raster without a CRS onto a grid with one */
  snprintf(p, sizeof p, "%s/nocrs.tif", dir);
  CHECK(test_write_dem(p, 12, 20, gt, 0, plane, NULL) == 0, "write");
  rc = lsph_grid_read_onto(p, &t, &o, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "no CRS"), "onto no CRS: %s", e.msg);
  lsph_grid_free(&t);

  CHECK(lsph_utm_epsg(10.5, 47.0) == 32632, "utm 32N");
  CHECK(lsph_utm_epsg(-84.25, 36.6) == 32616, "utm 16N (Jacksboro)");
  CHECK(lsph_utm_epsg(-70.6, -33.4) == 32719, "utm 19S");
  CHECK(lsph_utm_epsg(5.3, 60.4) == 32632, "utm Norway exception");
  CHECK(lsph_crs_wkt_from_user("EPSG:999999", "t_srs", &e) == NULL &&
            e.code == LSPH_EUSAGE, "bad CRS");
}

static void refusals(const char *dir) {
  char p[512], cmd[1200];
  lsph_error e;
  lsph_grid g;
  lsph_dem d;
  snprintf(p, sizeof p, "%s/none.tif", dir);
  int rc = lsph_grid_read(p, &g, &e);
  CHECK(rc == LSPH_EIO && strstr(e.msg, "none.tif") && strstr(e.msg, "No such file"),
        "missing: %s", e.msg);
  CHECK(lsph_dem_read(p, NULL, &d, NULL, &e) != 0, "missing dem");
  snprintf(p, sizeof p, "%s/notes.txt", dir);
  write_text(p, "this is not a raster\n");
  rc = lsph_dem_read(p, NULL, &d, NULL, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "not a raster"), "text: %s", e.msg);
  /* a truncated GeoTIFF */
  char full[512];
  snprintf(full, sizeof full, "%s/full.tif", dir);
  snprintf(p, sizeof p, "%s/cut.tif", dir);
  double gt[6] = {500000.0, 10.0, 0.0, 4002000.0, 0.0, -10.0};
  CHECK(test_write_dem(full, 200, 200, gt, 32633, plane, NULL) == 0, "write");
  snprintf(cmd, sizeof cmd, "head -c 100000 '%s' > '%s'", full, p);
  CHECK(system(cmd) == 0, "truncate");
  rc = lsph_dem_read(p, NULL, &d, NULL, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "cut.tif") && strchr(e.msg, '\n') == NULL,
        "truncated: %d %s", rc, e.msg);
  rc = lsph_grid_read(p, &g, &e);
  CHECK(rc == LSPH_EDATA, "truncated grid: %s", e.msg);
}

static void vectors(const char *dir) {
  char p[512];
  lsph_error e;
  lsph_polygons s;
  snprintf(p, sizeof p, "%s/areas.geojson", dir);
  write_text(p,
             "{\"type\":\"FeatureCollection\",\"crs\":{\"type\":\"name\",\"properties\":"
             "{\"name\":\"urn:ogc:def:crs:EPSG::32633\"}},\"features\":["
             "{\"type\":\"Feature\",\"properties\":{\"thick\":12.5,\"mat\":\"clay\"},"
             "\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[500000,4000000],"
             "[500100,4000000],[500100,4000100],[500000,4000100],[500000,4000000]],"
             "[[500040,4000040],[500060,4000040],[500060,4000060],[500040,4000060],"
             "[500040,4000040]]]}},"
             "{\"type\":\"Feature\",\"properties\":{\"thick\":3,\"mat\":\"sand\"},"
             "\"geometry\":{\"type\":\"MultiPolygon\",\"coordinates\":[[[[500200,4000000],"
             "[500210,4000000],[500210,4000010],[500200,4000000]]],[[[500300,4000000],"
             "[500330,4000000],[500330,4000030],[500300,4000030],[500300,4000000]]]]}},"
             "{\"type\":\"Feature\",\"properties\":{\"thick\":null,\"mat\":\"x\"},"
             "\"geometry\":{\"type\":\"Point\",\"coordinates\":[500000,4000000]}}]}\n");
  char *utm = lsph_crs_wkt_from_user("EPSG:32633", "t", &e);
  int rc = lsph_polygons_read_ex(p, utm, "thick", "mat", &s, &e);
  CHECK(rc == 0, "read: %s", e.msg);
  if (rc == 0) {
    CHECK(s.n == 3, "3 polygons (points ignored), got %zu", s.n);
    if (s.n == 3) {
      CHECK(s.p[0].nrings == 2 && s.p[0].ring_start[1] == 4, "rings: %zu", s.p[0].nrings);
      CHECK_CLOSE(lsph_polygon_area(&s.p[0]), 10000.0 - 400.0, 1e-6, "area with hole");
      CHECK_CLOSE(lsph_polygon_area(&s.p[1]), 50.0, 1e-6, "triangle");
      CHECK_CLOSE(lsph_polygon_area(&s.p[2]), 900.0, 1e-6, "square");
      CHECK(s.p[0].value == 12.5 && s.p[1].value == 3.0 && s.p[2].value == 3.0,
            "values %g %g %g", s.p[0].value, s.p[1].value, s.p[2].value);
      CHECK(!strcmp(s.p[0].name, "clay") && !strcmp(s.p[2].name, "sand"), "names");
      CHECK(lsph_polygon_contains(&s.p[0], 500010, 4000010), "inside");
      CHECK(!lsph_polygon_contains(&s.p[0], 500050, 4000050), "hole is outside");
      CHECK(!lsph_polygon_contains(&s.p[0], 500150, 4000050), "outside");
      CHECK(lsph_polygons_contain(&s, 500310, 4000010), "second part");
      double b[4];
      lsph_polygon_bounds(&s.p[0], b);
      CHECK(b[0] == 500000 && b[1] == 4000000 && b[2] == 500100 && b[3] == 4000100, "bounds");
      lsph_polygons_bounds(&s, b);
      CHECK(b[2] == 500330, "all bounds");
    }
    lsph_polygons_free(&s);
  }
  /* reprojected to lon/lat: vertices agree with a point transform */
  char *ll = lsph_crs_wkt_from_user("EPSG:4326", "t", &e);
  rc = lsph_polygons_read(p, ll, NULL, &s, &e);
  CHECK(rc == 0 && s.n == 3, "read in lon/lat: %s", e.msg);
  if (rc == 0) {
    double x = 500100, y = 4000100;
    lsph_crs_transform(utm, ll, 1, &x, &y, &e);
    CHECK_CLOSE(s.p[0].x[2], x, 1e-9, "lon");
    CHECK_CLOSE(s.p[0].y[2], y, 1e-9, "lat");
    CHECK(x > 14.9 && x < 15.1 && isnan(s.p[0].value), "lon of UTM 33 centre: %g", x);
    lsph_polygons_free(&s);
  }
  rc = lsph_polygons_read(p, utm, "depth", &s, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "depth"), "missing field: %s", e.msg);

  /* a bow-tie */
  snprintf(p, sizeof p, "%s/bowtie.geojson", dir);
  write_text(p, "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\","
                "\"properties\":{},\"geometry\":{\"type\":\"Polygon\",\"coordinates\":"
                "[[[0,0],[1,1],[1,0],[0,1],[0,0]]]}}]}\n");
  rc = lsph_polygons_read(p, NULL, NULL, &s, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "not a valid polygon"), "bow-tie: %s", e.msg);
  /* no CRS while the target has one */
  snprintf(p, sizeof p, "%s/nocrs.csv", dir);
  write_text(p, "WKT,id\n\"POLYGON ((0 0,1 0,1 1,0 0))\",1\n");
  rc = lsph_polygons_read(p, utm, NULL, &s, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "no CRS"), "no CRS: %s", e.msg);
  rc = lsph_polygons_read(p, NULL, NULL, &s, &e);
  CHECK(rc == 0 && s.n == 1, "no CRS, no target: %s", e.msg);
  if (rc == 0) lsph_polygons_free(&s);
  /* an empty geometry */
  snprintf(p, sizeof p, "%s/empty.geojson", dir);
  write_text(p, "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\","
                "\"properties\":{},\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[]}}]}\n");
  rc = lsph_polygons_read(p, NULL, NULL, &s, &e);
  CHECK(rc == LSPH_EDATA && strstr(e.msg, "empty"), "empty: %s", e.msg);
  snprintf(p, sizeof p, "%s/missing.geojson", dir);
  rc = lsph_polygons_read(p, NULL, NULL, &s, &e);
  CHECK(rc != 0 && strstr(e.msg, "missing.geojson"), "missing: %s", e.msg);
  free(utm);
  free(ll);
}

int main(void) {
  const char *dir = test_tmpdir();
  rasters(dir);
  refusals(dir);
  vectors(dir);
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd)) fprintf(stderr, "could not remove %s\n", dir);
  return test_summary("grid_io");
}
