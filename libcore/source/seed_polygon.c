/* Release polygons with a thickness (one for all features, or a numeric
 * attribute per feature): columns above every plan lattice point inside a
 * polygon. The described volume is the sum of area x thickness. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/vectors.h"
#include "seed_internal.h"

int seed_polygon(const seed_context *c, const lsph_source *s, seed_particles *p,
                 double *described, lsph_error *e) {
  const lsph_heightfield *t = c->terrain;
  const double dp = t->dp;
  const int normal = c->options->normal_thickness;
  *described = 0;
  if (!s->thickness_field && !(s->thickness > 0))
    return lsph_fail(e, LSPH_EUSAGE, "%s: thickness %g m must be positive", s->path,
                     s->thickness);
  lsph_polygons polys = {0, NULL};
  int st = lsph_polygons_read_ex(s->path, t->crs_wkt[0] ? t->crs_wkt : NULL,
                                 s->thickness_field, s->material_field, &polys, e);
  if (st) return st;

  size_t inside = 0, off = 0;
  for (size_t q = 0; q < polys.n && st == LSPH_OK; q++) {
    const lsph_polygon *poly = &polys.p[q];
    double thick = s->thickness_field ? poly->value : s->thickness;
    if (isnan(thick)) {
      st = lsph_fail(e, LSPH_EDATA, "%s: feature %ld has no %s value", s->path,
                     poly->feature, s->thickness_field);
      break;
    }
    if (!(thick > 0)) {
      st = lsph_fail(e, LSPH_EDATA, "%s: feature %ld: thickness %g m must be positive",
                     s->path, poly->feature, thick);
      break;
    }
    int32_t mat;
    st = s->material_field ? seed_named_material(c, s, poly->name, &mat, e)
                           : seed_source_material(c, s, &mat, e);
    if (st) break;

    double b[4], lx0, ly0, lx1, ly1;
    lsph_polygon_bounds(poly, b);
    lsph_heightfield_local_xy(t, b[0], b[1], &lx0, &ly0);
    lsph_heightfield_local_xy(t, b[2], b[3], &lx1, &ly1);
    long i0, i1, j0, j1;
    seed_lattice_range(lx0, lx1, dp, &i0, &i1);
    seed_lattice_range(ly0, ly1, dp, &j0, &j1);
    long ni = i1 - i0 + 1, nj = j1 - j0 + 1;
    if (ni <= 0 || nj <= 0) {
      /* smaller than one lattice cell: described, but nothing to seed */
      *described += lsph_polygon_area(poly) * thick;
      continue;
    }
    /* layers per plan point: -1 outside the polygon, -2 inside but off the
     * terrain; filled in parallel, emitted in lattice order */
    if ((st = seed_plan_fits(p, ni, nj, s->path, dp, e))) break;
    long *layers = malloc((size_t)ni * (size_t)nj * sizeof *layers);
    double *secant = malloc((size_t)nj * sizeof *secant);
    size_t *count = malloc((size_t)nj * sizeof *count);
    if (!layers || !secant || !count) {
      free(layers);
      free(secant);
      free(count);
      st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", s->path);
      break;
    }
#pragma omp parallel for schedule(dynamic, 4)
    for (long jj = 0; jj < nj; jj++) {
      secant[jj] = 0;
      count[jj] = 0;
      double y = seed_lattice_coord(j0 + jj, dp);
      for (long ii = 0; ii < ni; ii++) {
        double x = seed_lattice_coord(i0 + ii, dp), cx, cy;
        long *l = &layers[jj * ni + ii];
        lsph_heightfield_crs_xy(t, x, y, &cx, &cy);
        if (!lsph_polygon_contains(poly, cx, cy)) {
          *l = -1;
          continue;
        }
        double zb = lsph_heightfield_z(t, x, y);
        if (isnan(zb)) {
          *l = -2;
          continue;
        }
        double h = thick;
        if (normal) {
          double nz = lsph_heightfield_nz(t, x, y);
          h /= nz;
          secant[jj] += 1.0 / nz;
        }
        count[jj]++;
        *l = seed_column_layers(h, dp);
      }
    }
    size_t n_in = 0;
    double sec = 0;
    for (long jj = 0; jj < nj; jj++) {
      n_in += count[jj];
      sec += secant[jj];
    }
    for (long jj = 0; jj < nj && st == LSPH_OK; jj++)
      for (long ii = 0; ii < ni && st == LSPH_OK; ii++) {
        long l = layers[jj * ni + ii];
        if (l == -2) off++;
        if (l < 0) continue;
        inside++;
        st = seed_fill_column(p, t, i0 + ii, j0 + jj, l, mat, c->index);
        if (st) st = seed_particles_error(p, s->path, dp, st, e);
      }
    /* thickness along the normal: the volume is thickness x surface area,
     * the plan area times the mean secant of the slope */
    double area = lsph_polygon_area(poly);
    *described += area * thick * (normal && n_in ? sec / (double)n_in : 1.0);
    free(layers);
    free(secant);
    free(count);
  }
  size_t npoly = polys.n;
  lsph_polygons_free(&polys);
  if (st) return st;
  if (off && !inside)
    return lsph_fail(e, LSPH_EDATA, "%s: release polygon%s outside the terrain", s->path,
                     npoly > 1 ? "s lie" : " lies");
  if (off)
    return lsph_fail(e, LSPH_EDATA,
                     "%s: release area extends beyond the terrain (%zu of %zu lattice "
                     "points have no terrain below them)", s->path, off, off + inside);
  return LSPH_OK;
}
