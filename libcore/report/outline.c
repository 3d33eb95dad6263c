/* The deposit outline: in 3D the CGAL alpha shape of the deposit particles'
 * centres (polygons with holes, local coordinates); in 2D the runs of
 * deposit bins along the profile, as polylines on the profile's trace. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/cgal_shim.h"
#include "post_internal.h"

void post_outline_free(post_outline *o) {
  lsph_polygons_free(&o->polygons);
  free(o->start);
  free(o->x);
  free(o->y);
  memset(o, 0, sizeof *o);
}

static int outline_3d(const post_run *run, const post_deposit *d, double alpha,
                      post_outline *o, lsph_error *e) {
  const lsph_fluid *s = &run->state;
  double *x = malloc((d->nparticles + 1) * sizeof *x);
  double *y = malloc((d->nparticles + 1) * sizeof *y);
  if (!x || !y) {
    free(x);
    free(y);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory for the outline",
                     lsph_file_name(run->file));
  }
  size_t k = 0;
  for (size_t i = 0; i < s->n; i++)
    if (d->particle[i]) {
      x[k] = s->x[i];
      y[k] = s->y[i];
      k++;
    }
  int st = lsph_cgal_alpha_outline(x, y, k, alpha, &o->polygons, &o->area, e);
  free(x);
  free(y);
  return st;
}

/* Append the profile's trace between distances a and b as one part. */
static int add_trace(const post_run *run, double a, double b, post_outline *o,
                     size_t *cap) {
  const double *s = run->prof_s;
  size_t n = run->nprofile;
  size_t need = o->start[o->nparts] + n + 2;
  if (need > *cap) {
    size_t c = need * 2;
    double *nx = realloc(o->x, c * sizeof *nx);
    if (!nx) return -1;
    o->x = nx;
    double *ny = realloc(o->y, c * sizeof *ny);
    if (!ny) return -1;
    o->y = ny;
    *cap = c;
  }
  size_t k = o->start[o->nparts];
  for (int end = 0; end < 2; end++) {
    double q = end ? b : a;
    size_t i = 0;
    while (i + 2 < n && s[i + 1] < q) i++;
    if (end) /* the profile vertices strictly inside (a, b) */
      for (size_t j = 0; j < n; j++)
        if (s[j] > a && s[j] < b) {
          o->x[k] = run->prof_x[j];
          o->y[k] = run->prof_y[j];
          k++;
        }
    double f = (q - s[i]) / (s[i + 1] - s[i]);
    o->x[k] = run->prof_x[i] + f * (run->prof_x[i + 1] - run->prof_x[i]);
    o->y[k] = run->prof_y[i] + f * (run->prof_y[i + 1] - run->prof_y[i]);
    k++;
  }
  o->start[++o->nparts] = k;
  return 0;
}

static int outline_2d(const post_run *run, const post_deposit *d, post_outline *o,
                      lsph_error *e) {
  const lsph_grid *g = &run->grid;
  size_t cap = 0;
  o->start = calloc((size_t)g->nx + 2, sizeof *o->start);
  if (!o->start) return lsph_fail(e, LSPH_ENOMEM, "out of memory for the outline");
  for (int c = 0; c < g->nx; c++) {
    if (!d->cell[c] || (c > 0 && d->cell[c - 1])) continue;
    int c1 = c;
    while (c1 + 1 < g->nx && d->cell[c1 + 1]) c1++;
    double a = g->gt[0] + c * g->gt[1], b = g->gt[0] + (c1 + 1) * g->gt[1];
    o->area += b - a;
    if (add_trace(run, a, b, o, &cap))
      return lsph_fail(e, LSPH_ENOMEM, "out of memory for the outline");
  }
  return LSPH_OK;
}

int post_outline_compute(const post_run *run, const post_deposit *d,
                         double alpha_radius, post_outline *o, lsph_error *e) {
  memset(o, 0, sizeof *o);
  int st = run->meta.dim == 3 ? outline_3d(run, d, alpha_radius, o, e)
                              : outline_2d(run, d, o, e);
  if (st) post_outline_free(o);
  return st;
}
