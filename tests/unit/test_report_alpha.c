/* The CGAL alpha-shape outline (lsph_cgal_alpha_outline): a lattice with a
 * hole, two separate patches, degenerate input, and random points whose
 * rings must add up to the triangle area and form valid OGR polygons. */
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_api.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/cgal_shim.h"
#include "test_util.h"

static double ring_area(const lsph_polygon *p, size_t r) {
  double s = 0.0;
  size_t a = p->ring_start[r], b = p->ring_start[r + 1];
  for (size_t i = a; i < b; i++) {
    size_t j = i + 1 < b ? i + 1 : a;
    s += p->x[i] * p->y[j] - p->x[j] * p->y[i];
  }
  return 0.5 * s;
}

static int valid_ogr(const lsph_polygon *p) {
  OGRGeometryH poly = OGR_G_CreateGeometry(wkbPolygon);
  for (size_t r = 0; r < p->nrings; r++) {
    OGRGeometryH ring = OGR_G_CreateGeometry(wkbLinearRing);
    for (size_t k = p->ring_start[r]; k < p->ring_start[r + 1]; k++)
      OGR_G_AddPoint_2D(ring, p->x[k], p->y[k]);
    OGR_G_AddPoint_2D(ring, p->x[p->ring_start[r]], p->y[p->ring_start[r]]);
    OGR_G_AddGeometryDirectly(poly, ring);
  }
  int ok = OGR_G_IsValid(poly);
  OGR_G_DestroyGeometry(poly);
  return ok;
}

int main(void) {
  CPLPushErrorHandler(CPLQuietErrorHandler);
  lsph_error e;
  double x[2000], y[2000], area;
  size_t n = 0;
  /* 10 x 10 lattice without its 3 x 3 middle: a 4 x 4 hole less the four
   * corner triangles (circumradius 0.71 < 1) */
  for (int i = 0; i < 10; i++)
    for (int j = 0; j < 10; j++)
      if (!(i >= 3 && i <= 5 && j >= 3 && j <= 5)) {
        x[n] = i;
        y[n] = j;
        n++;
      }
  lsph_polygons s = {0, NULL};
  int st = lsph_cgal_alpha_outline(x, y, n, 1.0, &s, &area, &e);
  CHECK(st == 0, "lattice: %s", e.msg);
  CHECK_CLOSE(area, 81.0 - 14.0, 1e-9, "area of the lattice less its hole");
  CHECK(s.n == 1 && s.p[0].nrings == 2, "one polygon with one hole: %zu", s.n);
  if (s.n == 1 && s.p[0].nrings == 2) {
    CHECK_CLOSE(ring_area(&s.p[0], 0), 81.0, 1e-9, "outer ring, counter-clockwise");
    CHECK_CLOSE(ring_area(&s.p[0], 1), -14.0, 1e-9, "hole, clockwise");
    CHECK_CLOSE(s.p[0].value, 67.0, 1e-9, "polygon value is its area");
  }
  lsph_polygons_free(&s);
  /* a large radius fills the hole */
  st = lsph_cgal_alpha_outline(x, y, n, 5.0, &s, &area, &e);
  CHECK(st == 0 && s.n == 1 && s.p[0].nrings == 1, "hole filled at radius 5");
  CHECK_CLOSE(area, 81.0, 1e-9, "filled area");
  lsph_polygons_free(&s);

  /* two patches 10 apart: two polygons */
  n = 0;
  for (int k = 0; k < 2; k++)
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < 4; j++) {
        x[n] = i + 10.0 * k;
        y[n] = j;
        n++;
      }
  st = lsph_cgal_alpha_outline(x, y, n, 1.0, &s, &area, &e);
  CHECK(st == 0 && s.n == 2, "two patches: %zu polygons", s.n);
  CHECK_CLOSE(area, 18.0, 1e-9, "two 3 x 3 squares");
  lsph_polygons_free(&s);

  /* degenerate: collinear and duplicate points give nothing, no error */
  double lx[4] = {0, 1, 2, 2}, ly[4] = {0, 0, 0, 0};
  st = lsph_cgal_alpha_outline(lx, ly, 4, 1.0, &s, &area, &e);
  CHECK(st == 0 && s.n == 0 && area == 0.0, "collinear points");
  st = lsph_cgal_alpha_outline(lx, ly, 4, -1.0, &s, &area, &e);
  CHECK(st == LSPH_EUSAGE, "negative radius refused");

  /* random points in a disc: rings add up to the triangles; valid polygons */
  srand(7);
  n = 0;
  while (n < 2000) {
    double u = 2.0 * rand() / RAND_MAX - 1.0, v = 2.0 * rand() / RAND_MAX - 1.0;
    if (u * u + v * v > 1.0) continue;
    x[n] = 30.0 * u;
    y[n] = 30.0 * v;
    n++;
  }
  for (double r = 0.5; r <= 3.0; r += 0.25) {
    st = lsph_cgal_alpha_outline(x, y, n, r, &s, &area, &e);
    CHECK(st == 0, "random r=%g: %s", r, e.msg);
    double sum = 0.0;
    int valid = 1;
    for (size_t i = 0; i < s.n; i++) {
      for (size_t k = 0; k < s.p[i].nrings; k++) sum += ring_area(&s.p[i], k);
      if (!valid_ogr(&s.p[i])) valid = 0;
    }
    CHECK_CLOSE(sum, area, 1e-6 * area + 1e-9, "rings add up to the triangle area");
    CHECK(valid, "every polygon valid for OGR at r=%g", r);
    CHECK(area > 0.0 && area <= 3.14159265 * 900.0, "area in the disc: %g", area);
    lsph_polygons_free(&s);
  }
  return test_summary("report_alpha");
}
