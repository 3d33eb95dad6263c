/* The ladder's accuracy table (lsph/accuracy.h): its rows against
 * docs/validation.md's generated results table (both written from the
 * ladder's results.csv); the bound at a resolution is the worst error of
 * the table's columns at that or any finer resolution, log-log between each
 * column's spacings, none outside the table; the coarsest resolution that
 * meets a target; and the particles across a release, on a column on a
 * floor, on a slab laid along a slope and on vertical columns on a slope
 * (the way lsph-seed fills a release). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/accuracy.h"
#include "test_util.h"

/* the error of a series' row at particles n (exact row match) */
static double row_error(const char *series, double n) {
  const lsph_accuracy_row *rows;
  size_t k = lsph_accuracy_table(&rows);
  for (size_t i = 0; i < k; i++)
    if (!strcmp(rows[i].series, series) && rows[i].particles == n)
      return lsph_accuracy_row_error(&rows[i]);
  return NAN;
}

/* log-log between two rows, written out independently of the library */
static double loglog(double n0, double e0, double n1, double e1, double n) {
  return e0 * pow(n / n0, log(e1 / e0) / log(n1 / n0));
}

static void check_table(void) {
  const lsph_accuracy_row *rows;
  size_t k = lsph_accuracy_table(&rows);
  CHECK(k == 9, "9 rows, got %zu", k);
  for (size_t i = 0; i < k; i++) {
    /* a series' rows together, coarse to fine (the interpolation's order) */
    if (i > 0 && !strcmp(rows[i].series, rows[i - 1].series))
      CHECK(rows[i].particles > rows[i - 1].particles, "row %zu finer than row %zu", i, i - 1);
    else
      for (size_t j = 0; j < i; j++)
        CHECK(strcmp(rows[j].series, rows[i].series), "row %zu: series %s split by another", i,
              rows[i].series);
    const char *eq = strchr(rows[i].series, '=');
    double a = eq ? strtod(eq + 1, NULL) : NAN, h0 = a * 0.1; /* L0 = 0.1 m */
    CHECK(fabs(rows[i].particles * rows[i].dp / h0 - 1) < 1e-9 &&
              fabs(rows[i].reference / (1.2 * a) - 1) < 1e-12,
          "row %zu: particles x dp is H0 = a L0 and the reference Lube's 1.2 a", i);
    CHECK(strstr(rows[i].source, "docs/validation.md") && strstr(rows[i].source, "2026-12-14"),
          "row %zu cites the ladder and its date", i);
  }
  CHECK(lsph_accuracy_coarsest_measured() == 4 && lsph_accuracy_finest_measured() == 48,
        "range 4 to 48");
}

/* the fields of a markdown table line "| a | b |", trimmed, cut in place;
 * their count (0 for any other line) */
static int split_row(char *line, char **field, int max) {
  if (line[0] != '|') return 0;
  int n = 0;
  char *p = line + 1, *bar;
  while (n < max && (bar = strchr(p, '|'))) {
    *bar = 0;
    while (*p == ' ') p++;
    for (char *e = bar; e > p && e[-1] == ' ';) *--e = 0;
    field[n++] = p;
    p = bar + 1;
  }
  return n;
}

/* The table (libcore/run/accuracy_table.h, generated) is docs/validation.md's:
 * every row of the doc's generated results table of its kind (column, 2D,
 * cubic/a=A with A <= 1.8, runout) is in the table, once, and every table
 * row is in the doc, with the run-out and the reference the doc prints (3
 * significant figures, as summarise.py writes them) and the error. */
#define DOC_BEGIN "<!-- generated: begin -->"
#define DOC_END "<!-- generated: end -->"
static void check_doc(void) {
  const lsph_accuracy_row *rows;
  size_t k = lsph_accuracy_table(&rows);
  const char *src = getenv("LSPH_SOURCE");
  char path[1024];
  snprintf(path, sizeof path, "%s/docs/validation.md", src ? src : ".");
  FILE *f = fopen(path, "r");
  CHECK(f != NULL, "%s: cannot read (LSPH_SOURCE: the source tree)", path);
  if (!f) return;
  int found[64] = {0};
  CHECK(k <= 64, "%zu rows", k);
  char line[8192], buf[64];
  int in = 0, done = 0, doc_rows = 0;
  while (k <= 64 && fgets(line, sizeof line, f)) {
    line[strcspn(line, "\n")] = 0;
    if (!strcmp(line, DOC_BEGIN)) in = 1;
    if (!strcmp(line, DOC_END)) done = in, in = 0;
    /* | case | dim | dp (m) | options | metric | reference (source) | lsph | error | ... */
    char *fl[16];
    if (!in || split_row(line, fl, 16) < 8) continue;
    if (strcmp(fl[0], "column") || strcmp(fl[1], "2D") || strcmp(fl[4], "runout") ||
        strncmp(fl[3], "cubic/a=", 8))
      continue;
    char *end;
    double a = strtod(fl[3] + 8, &end);
    if (*end || !(a <= 1.8)) continue;
    doc_rows++;
    char series[64];
    snprintf(series, sizeof series, "column a=%g", a);
    size_t i = 0;
    for (; i < k; i++) {
      snprintf(buf, sizeof buf, "%.4g", rows[i].dp); /* the doc's dp */
      if (!strcmp(rows[i].series, series) && !strcmp(buf, fl[2])) break;
    }
    CHECK(i < k, "the doc's %s at dp = %s is not in the table", fl[3], fl[2]);
    if (i == k) continue;
    found[i]++;
    snprintf(buf, sizeof buf, "%.3g", rows[i].value);
    CHECK(!strcmp(buf, fl[6]), "%s at dp = %s: run-out %.6g in the table (%s), %s in the doc",
          fl[3], fl[2], rows[i].value, buf, fl[6]);
    snprintf(buf, sizeof buf, "%.3g", rows[i].reference);
    CHECK(!strncmp(fl[5], buf, strlen(buf)) && fl[5][strlen(buf)] == ':',
          "%s at dp = %s: reference %s in the table, '%s' in the doc", fl[3], fl[2], buf, fl[5]);
    /* the error to half a unit of the doc's third digit */
    double e = lsph_accuracy_row_error(&rows[i]), de = strtod(fl[7], NULL);
    double half = de > 0 ? 0.5 * pow(10, floor(log10(de)) - 2) : 0;
    CHECK(fabs(e - de) <= half * (1 + 1e-9), "%s at dp = %s: error %.6g in the table, %s in the doc",
          fl[3], fl[2], e, fl[7]);
  }
  fclose(f);
  CHECK(done, "%s: no generated table (" DOC_BEGIN " ... " DOC_END ")", path);
  CHECK(doc_rows > 0, "%s: no column runout rows in the generated table", path);
  for (size_t i = 0; i < k && i < 64; i++)
    CHECK(found[i] == 1, "the table's %s at dp = %g: %d times in the doc's table (%s)",
          rows[i].series, rows[i].dp, found[i], path);
}

static void check_bound(void) {
  double e05_16 = row_error("column a=0.5", 16);
  double e15_12 = row_error("column a=1.5", 12), e15_24 = row_error("column a=1.5", 24);
  double e15_48 = row_error("column a=1.5", 48);
  lsph_accuracy_bound b = lsph_accuracy_bound_at(3.9);
  CHECK(isnan(b.error) && b.range == -1, "coarser than the ladder: no bound");
  /* a = 0.5's error grows with resolution: its finest sets the bound from 4
   * to 16 particles across */
  b = lsph_accuracy_bound_at(4);
  CHECK(b.range == 0 && fabs(b.error - e05_16) < 1e-12 && b.at_particles == 16 &&
            !strcmp(b.series, "column a=0.5"),
        "at 4: a=0.5's 16 (%g at %g, %s)", b.error, b.at_particles, b.series);
  b = lsph_accuracy_bound_at(16);
  CHECK(fabs(b.error - e05_16) < 1e-12, "at 16: a=0.5's 16");
  /* past a = 0.5's finest: a = 1.5 between its rows, log-log */
  b = lsph_accuracy_bound_at(18);
  CHECK_CLOSE(b.error, loglog(12, e15_12, 24, e15_24, 18), 1e-12, "at 18: a=1.5 log-log");
  CHECK(!strcmp(b.series, "column a=1.5") && b.at_particles == 18, "at 18 from a=1.5 itself");
  b = lsph_accuracy_bound_at(24);
  CHECK_CLOSE(b.error, e15_24, 1e-12, "at 24: a=1.5's row");
  b = lsph_accuracy_bound_at(48);
  CHECK(b.range == 0 && fabs(b.error - e15_48) < 1e-12, "at 48: the finest row");
  b = lsph_accuracy_bound_at(100);
  CHECK(b.range == 1 && fabs(b.error - e15_48) < 1e-12, "finer than the ladder: its finest");
  /* never increasing with resolution */
  double last = INFINITY;
  int up = 0;
  for (double n = 4; n <= 48; n *= 1.001) {
    double e = lsph_accuracy_bound_at(n).error;
    if (e > last * (1 + 1e-12)) up++;
    last = e;
  }
  CHECK(up == 0, "the bound rises %d times from 4 to 48", up);
}

static void check_particles_for(void) {
  double e05_16 = row_error("column a=0.5", 16);
  double e15_12 = row_error("column a=1.5", 12), e15_24 = row_error("column a=1.5", 24);
  double e15_48 = row_error("column a=1.5", 48);
  CHECK(lsph_accuracy_particles_for(0.2) == 4, "20%%: the ladder's coarsest");
  CHECK(lsph_accuracy_particles_for(e05_16) == 4, "exactly the bound at 4");
  CHECK(lsph_accuracy_particles_for(0.02) == 0, "2%%: below what the ladder reached");
  CHECK(lsph_accuracy_particles_for(0.999 * e15_48) == 0, "just below the finest's error");
  CHECK_CLOSE(lsph_accuracy_particles_for(e15_48), 48, 1e-6, "the finest's error: 48");
  /* 5%: where a = 1.5's log-log line crosses 0.05 */
  double expect = 12 * pow(0.05 / e15_12, log(2) / log(e15_24 / e15_12));
  double got = lsph_accuracy_particles_for(0.05);
  CHECK_CLOSE(got, expect, 1e-6 * expect, "5%%");
  CHECK(lsph_accuracy_bound_at(got).error <= 0.05 &&
            lsph_accuracy_bound_at(got * 0.999).error > 0.05,
        "5%%: met at the answer, missed just below");
  /* 6%: met just past a = 0.5's finest (the bound drops there) */
  got = lsph_accuracy_particles_for(0.06);
  CHECK(got > 16 && got < 16.001, "6%%: just past 16, got %.9g", got);
  CHECK(lsph_accuracy_particles_for(0) == 0 && lsph_accuracy_particles_for(NAN) == 0,
        "no target, no answer");
}

/* boundary surface particles on a plane through the origin with normal n,
 * a grid of m x m (m in 2D) at spacing dp, one layer, plus a wall */
static void plane(lsph_boundary *b, int dim, const double n[3], int m, double dp) {
  size_t count = (size_t)(dim == 3 ? m * m : m) + 5;
  lsph_boundary_alloc(b, count);
  size_t k = 0;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < (dim == 3 ? m : 1); j++) {
      double x = (i + 0.5) * dp, y = dim == 3 ? (j + 0.5) * dp : 0;
      b->x[k] = x, b->y[k] = y, b->z[k] = -(n[0] * x + n[1] * y) / n[2];
      b->nx[k] = n[0], b->ny[k] = n[1], b->nz[k] = n[2];
      k++;
    }
  for (; k < count; k++) { /* a vertical wall: not terrain */
    b->x[k] = 0, b->y[k] = 0, b->z[k] = (double)k * dp;
    b->nx[k] = 1, b->ny[k] = 0, b->nz[k] = 0;
  }
}

static void check_particles_across(void) {
  double dp = 0.1;
  /* 2D column 8 wide, 8 high on a floor: H0/dp = 8 */
  lsph_boundary b;
  lsph_fluid f;
  double up[3] = {0, 0, 1}, nrm[3];
  plane(&b, 2, up, 20, dp);
  lsph_fluid_alloc(&f, 64);
  for (int i = 0; i < 8; i++)
    for (int l = 0; l < 8; l++)
      f.x[i * 8 + l] = (i + 0.5) * dp, f.z[i * 8 + l] = (l + 0.5) * dp;
  CHECK_CLOSE(lsph_release_particles_across(&f, &b, 2, dp, nrm), 8, 1e-12, "2D column");
  CHECK_CLOSE(nrm[2], 1, 1e-12, "2D floor normal");
  lsph_fluid_free(&f);
  lsph_boundary_free(&b);

  /* 3D: a slab 5 layers thick laid along a 30 deg slope (lattice along the
   * slope): 5 */
  double th = M_PI / 6, n30[3] = {-sin(th), 0, cos(th)};
  double t[3] = {cos(th), 0, sin(th)}; /* down-dip tangent, uphill */
  plane(&b, 3, n30, 60, dp);
  int m = 20, layers = 5;
  lsph_fluid_alloc(&f, (size_t)(m * m * layers));
  size_t k = 0;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++)
      for (int l = 0; l < layers; l++, k++) {
        double s = (i + 0.5) * dp + 1.0, y = (j + 0.5) * dp + 1.0, d = (l + 0.5) * dp;
        f.x[k] = s * t[0] + d * n30[0];
        f.y[k] = y;
        f.z[k] = s * t[2] + d * n30[2];
      }
  CHECK_CLOSE(lsph_release_particles_across(&f, &b, 3, dp, nrm), 5, 1e-9, "slab on a slope");
  CHECK_CLOSE(nrm[0], n30[0], 1e-9, "slope normal x");
  lsph_fluid_free(&f);

  /* 3D: vertical columns of 4 on the same slope (as lsph-seed fills a
   * vertical thickness): 4 cos 30 deg across, within the footprint's edge
   * (one projected cell in 30) */
  m = 40;
  lsph_fluid_alloc(&f, (size_t)(m * m * 4));
  k = 0;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++)
      for (int l = 0; l < 4; l++, k++) {
        double x = (i + 0.5) * dp + 0.5, y = (j + 0.5) * dp + 0.5;
        f.x[k] = x, f.y[k] = y, f.z[k] = x * tan(th) + (l + 0.5) * dp;
      }
  double got = lsph_release_particles_across(&f, &b, 3, dp, NULL);
  CHECK(fabs(got / (4 * cos(th)) - 1) < 0.05, "vertical columns on a slope: %g vs %g", got,
        4 * cos(th));
  lsph_fluid_free(&f);
  lsph_boundary_free(&b);
  f.n = 0;
  CHECK(lsph_release_particles_across(&f, NULL, 3, dp, NULL) == 0, "no fluid: 0");
}

int main(void) {
  check_table();
  check_doc();
  check_bound();
  check_particles_for();
  check_particles_across();
  return test_summary("accuracy");
}
