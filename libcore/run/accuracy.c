/* The validation ladder's run-out accuracy against resolution, and the
 * resolution of a scene in the same terms (lsph/accuracy.h). */
#include "lsph/accuracy.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* The ladder's column-collapse run-out rows, static const lsph_accuracy_row
 * table[]: generated from its results.csv (see that file's head). */
#include "accuracy_table.h"

#define NROWS (sizeof table / sizeof table[0])

size_t lsph_accuracy_table(const lsph_accuracy_row **rows) {
  if (rows) *rows = table;
  return NROWS;
}

double lsph_accuracy_row_error(const lsph_accuracy_row *r) {
  return fabs(r->value / r->reference - 1.0);
}

const char *lsph_accuracy_basis(void) {
  return "column-collapse run-out (a = 0.5, 1, 1.5), Lube et al. 2005";
}

double lsph_accuracy_coarsest_measured(void) {
  double m = INFINITY;
  for (size_t i = 0; i < NROWS; i++)
    if (table[i].particles < m) m = table[i].particles;
  return m;
}

double lsph_accuracy_finest_measured(void) {
  double m = 0;
  for (size_t i = 0; i < NROWS; i++)
    if (table[i].particles > m) m = table[i].particles;
  return m;
}

/* relative slack on comparisons of particle counts, so that a resolution
 * given as a ratio of spacings lands on the table's rows */
#define SLACK 1e-9

/* The error of the series rows [a, b) at n (rows[a].particles <= n <=
 * rows[b-1].particles), log-log between neighbouring rows. */
static double series_error(size_t a, size_t b, double n) {
  if (n <= table[a].particles) return lsph_accuracy_row_error(&table[a]);
  for (size_t i = a; i + 1 < b; i++) {
    double n0 = table[i].particles, n1 = table[i + 1].particles;
    if (n > n1) continue;
    double e0 = lsph_accuracy_row_error(&table[i]), e1 = lsph_accuracy_row_error(&table[i + 1]);
    if (n == n1) return e1; /* a row: its own number, not a rounding of it */
    double s = log(n / n0) / log(n1 / n0);
    if (e0 > 0 && e1 > 0) return exp(log(e0) + s * (log(e1) - log(e0)));
    return e0 + s * (e1 - e0); /* an error of 0 has no logarithm */
  }
  return lsph_accuracy_row_error(&table[b - 1]);
}

lsph_accuracy_bound lsph_accuracy_bound_at(double particles) {
  lsph_accuracy_bound r = {NAN, NAN, NULL, 0};
  double lo = lsph_accuracy_coarsest_measured(), hi = lsph_accuracy_finest_measured();
  if (!(particles >= lo * (1 - SLACK))) {
    r.range = -1;
    return r;
  }
  double n = particles;
  if (n > hi * (1 + SLACK)) {
    r.range = 1;
    n = hi;
  }
  double worst = -1;
  for (size_t a = 0; a < NROWS;) {
    size_t b = a + 1;
    while (b < NROWS && !strcmp(table[b].series, table[a].series)) b++;
    double first = table[a].particles, last = table[b - 1].particles;
    if (n <= last * (1 + SLACK)) {
      /* the worst of this series from n (or its coarsest) to its finest: the
       * interpolation is monotonic between rows, so the start or a row */
      double start = n > first ? n : first;
      double e = series_error(a, b, start), at = start;
      for (size_t i = a; i < b; i++) {
        double ei = lsph_accuracy_row_error(&table[i]);
        if (table[i].particles > start && ei > e) {
          e = ei;
          at = table[i].particles;
        }
      }
      if (e > worst) {
        worst = e;
        r.error = e;
        r.at_particles = at;
        r.series = table[a].series;
      }
    }
    a = b;
  }
  return r;
}

double lsph_accuracy_particles_for(double target) {
  double lo = lsph_accuracy_coarsest_measured(), hi = lsph_accuracy_finest_measured();
  if (!(target > 0)) return 0;
  if (lsph_accuracy_bound_at(lo).error <= target) return lo;
  if (lsph_accuracy_bound_at(hi).error > target) return 0;
  /* the bound does not increase with particles: bisect in log between a
   * resolution that misses (lo) and one that meets (hi) */
  for (int it = 0; it < 200 && hi > lo * (1 + 1e-12); it++) {
    double mid = sqrt(lo * hi);
    if (lsph_accuracy_bound_at(mid).error <= target) hi = mid;
    else lo = mid;
  }
  return hi;
}

static int cmp_u64(const void *a, const void *b) {
  uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return x < y ? -1 : x > y;
}

double lsph_release_particles_across(const lsph_fluid *f, const lsph_boundary *b, int dim,
                                     double dp, double normal[3]) {
  double nrm[3] = {0, 0, 1};
  if (normal) normal[0] = 0, normal[1] = 0, normal[2] = 1;
  if (!f || !f->n || !(dp > 0)) return 0;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (size_t i = 0; i < f->n; i++) {
    if (f->x[i] < x0) x0 = f->x[i];
    if (f->x[i] > x1) x1 = f->x[i];
    if (f->y[i] < y0) y0 = f->y[i];
    if (f->y[i] > y1) y1 = f->y[i];
  }
  /* the terrain under the fluid: surface boundary particles facing up
   * (steeper than about 78 deg counts as a wall) inside its horizontal
   * extent */
  double s[3] = {0, 0, 0};
  for (size_t i = 0; b && i < b->n; i++) {
    if (b->layer[i] != 0 || b->nz[i] < 0.2) continue;
    if (b->x[i] < x0 - 0.5 * dp || b->x[i] > x1 + 0.5 * dp) continue;
    if (dim == 3 && (b->y[i] < y0 - 0.5 * dp || b->y[i] > y1 + 0.5 * dp)) continue;
    s[0] += b->nx[i];
    s[1] += dim == 3 ? b->ny[i] : 0;
    s[2] += b->nz[i];
  }
  double len = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  if (len > 0)
    for (int k = 0; k < 3; k++) nrm[k] = s[k] / len;
  if (normal)
    for (int k = 0; k < 3; k++) normal[k] = nrm[k];
  /* u (and v in 3D): directions along the terrain */
  double u[3], v[3] = {0, 0, 0};
  if (dim == 2) {
    u[0] = nrm[2], u[1] = 0, u[2] = -nrm[0];
  } else {
    double a[3] = {fabs(nrm[0]) < 0.9 ? 1.0 : 0.0, fabs(nrm[0]) < 0.9 ? 0.0 : 1.0, 0};
    double an = a[0] * nrm[0] + a[1] * nrm[1] + a[2] * nrm[2];
    for (int k = 0; k < 3; k++) u[k] = a[k] - an * nrm[k];
    double ul = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (int k = 0; k < 3; k++) u[k] /= ul;
    v[0] = nrm[1] * u[2] - nrm[2] * u[1];
    v[1] = nrm[2] * u[0] - nrm[0] * u[2];
    v[2] = nrm[0] * u[1] - nrm[1] * u[0];
  }
  double u0 = INFINITY, v0 = INFINITY, v1 = -INFINITY;
  for (size_t i = 0; i < f->n; i++) {
    double pu = f->x[i] * u[0] + f->y[i] * u[1] + f->z[i] * u[2];
    double pv = f->x[i] * v[0] + f->y[i] * v[1] + f->z[i] * v[2];
    if (pu < u0) u0 = pu;
    if (pv < v0) v0 = pv;
    if (pv > v1) v1 = pv;
  }
  uint64_t *key = malloc(f->n * sizeof *key);
  if (!key) return 0;
  /* cells dp wide centred on the first particle's projection, so that a
   * lattice aligned with the terrain puts one column in each */
  uint64_t nv = (uint64_t)floor((v1 - v0) / dp + 0.5) + 1;
  for (size_t i = 0; i < f->n; i++) {
    double pu = f->x[i] * u[0] + f->y[i] * u[1] + f->z[i] * u[2];
    double pv = f->x[i] * v[0] + f->y[i] * v[1] + f->z[i] * v[2];
    uint64_t iu = (uint64_t)floor((pu - u0) / dp + 0.5);
    uint64_t iv = (uint64_t)floor((pv - v0) / dp + 0.5);
    key[i] = iu * nv + iv;
  }
  qsort(key, f->n, sizeof *key, cmp_u64);
  size_t cells = 1;
  for (size_t i = 1; i < f->n; i++)
    if (key[i] != key[i - 1]) cells++;
  free(key);
  return (double)f->n / (double)cells;
}
