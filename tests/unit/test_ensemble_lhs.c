/* The ensemble's sampling (lsph/ensemble.h): the Latin hypercube covers
 * each input's strata exactly once, a fixed seed gives the same design and
 * another seed another one; the inverse CDFs against tabulated values. */
#include <stdlib.h>
#include <string.h>

#include "lsph/ensemble.h"
#include "test_util.h"

static void check_strata(const double *u, size_t n, int k, const char *what) {
  int *seen = calloc(n, sizeof *seen);
  for (int j = 0; j < k; j++) {
    memset(seen, 0, n * sizeof *seen);
    int inside = 1;
    for (size_t i = 0; i < n; i++) {
      double x = u[i * (size_t)k + (size_t)j];
      if (!(x > 0 && x < 1)) inside = 0;
      size_t s = (size_t)(x * (double)n);
      if (s < n) seen[s]++;
    }
    int once = 1;
    for (size_t s = 0; s < n; s++) once &= seen[s] == 1;
    CHECK(inside, "%s: input %d: every point inside (0, 1)", what, j);
    CHECK(once, "%s: input %d: each of the %zu strata holds exactly one point", what, j, n);
  }
  free(seen);
}

int main(void) {
  lsph_error e = {0};
  const size_t sizes[] = {1, 2, 7, 100, 1000};
  for (size_t c = 0; c < sizeof sizes / sizeof *sizes; c++) {
    size_t n = sizes[c];
    int k = 4;
    double *a = malloc(n * (size_t)k * sizeof *a), *b = malloc(n * (size_t)k * sizeof *b);
    double *d = malloc(n * (size_t)k * sizeof *d);
    CHECK(lsph_lhs(n, k, 42, a, &e) == LSPH_OK, "lhs n=%zu: %s", n, e.msg);
    char what[64];
    snprintf(what, sizeof what, "lhs n=%zu seed 42", n);
    check_strata(a, n, k, what);
    CHECK(lsph_lhs(n, k, 42, b, &e) == LSPH_OK, "lhs again");
    CHECK(!memcmp(a, b, n * (size_t)k * sizeof *a), "n=%zu: the same seed gives the same design",
          n);
    CHECK(lsph_lhs(n, k, 43, d, &e) == LSPH_OK, "lhs seed 43");
    check_strata(d, n, k, "lhs seed 43");
    CHECK(memcmp(a, d, n * (size_t)k * sizeof *a), "n=%zu: another seed, another design", n);
    /* the inputs are drawn independently: two columns are not one permutation */
    if (n >= 7) {
      int same = 1;
      for (size_t i = 0; i < n; i++)
        same &= (size_t)(a[i * 4] * n) == (size_t)(a[i * 4 + 1] * n);
      CHECK(!same, "n=%zu: inputs 0 and 1 are permuted independently", n);
    }
    free(a);
    free(b);
    free(d);
  }

  /* the standard normal quantile: Phi^-1(0.975) = 1.959963984540054,
     Phi^-1(0.8413447460685429) = 1 (Phi(1)), Phi^-1(1e-10) =
     -6.361340902404056 (tabulated to 16 digits; the refined Acklam
     approximation is good to ~1e-15 relative) */
  CHECK_CLOSE(lsph_normal_quantile(0.975), 1.959963984540054, 1e-13, "Phi^-1(0.975)");
  CHECK_CLOSE(lsph_normal_quantile(0.5), 0.0, 1e-15, "Phi^-1(0.5)");
  CHECK_CLOSE(lsph_normal_quantile(0.8413447460685429), 1.0, 1e-13, "Phi^-1(Phi(1))");
  CHECK_CLOSE(lsph_normal_quantile(1e-10), -6.361340902404056, 1e-12, "Phi^-1(1e-10)");

  /* each distribution's inverse CDF */
  lsph_ensemble_input u = {.dist = LSPH_DIST_UNIFORM, .a = 10, .b = 30};
  CHECK_CLOSE(lsph_ensemble_value(&u, 0.25), 15.0, 1e-12, "uniform 10..30 at 0.25");
  lsph_ensemble_input nrm = {.dist = LSPH_DIST_NORMAL, .a = 100, .b = 10, .lo = -INFINITY,
                             .hi = INFINITY};
  CHECK_CLOSE(lsph_ensemble_value(&nrm, 0.975), 100 + 10 * 1.959963984540054, 1e-10,
              "normal(100, 10) at 0.975");
  /* truncated to [100, inf): the median of the half normal, 100 + 10 Phi^-1(0.75) */
  nrm.lo = 100;
  CHECK_CLOSE(lsph_ensemble_value(&nrm, 0.5), 100 + 10 * 0.6744897501960817, 1e-10,
              "normal(100, 10) truncated at 100, median");
  lsph_ensemble_input lgn = {.dist = LSPH_DIST_LOGNORMAL, .a = log(1000), .b = 0.5,
                             .lo = -INFINITY, .hi = INFINITY};
  CHECK_CLOSE(lsph_ensemble_value(&lgn, 0.5), 1000.0, 1e-9, "lognormal median exp(mu)");
  /* a choice of two equal weights over 10 strata: 5 members each */
  lsph_ensemble_input ch = {.dist = LSPH_DIST_CHOICE, .nchoices = 2, .weight = {0.5, 0.5}};
  double c10[10];
  CHECK(lsph_lhs(10, 1, 9, c10, &e) == LSPH_OK, "lhs for the choice");
  int count[2] = {0, 0};
  for (int i = 0; i < 10; i++) count[(int)lsph_ensemble_value(&ch, c10[i])]++;
  CHECK(count[0] == 5 && count[1] == 5, "choice of 2 over 10 members: %d and %d (5 and 5)",
        count[0], count[1]);
  /* Saltelli's design: A and B hypercubes, AB_i = A with B's column i */
  {
    size_t n = 50;
    int k = 3;
    double *u = malloc(n * (size_t)(k + 2) * (size_t)k * sizeof *u);
    CHECK(lsph_saltelli(n, k, 11, u, &e) == LSPH_OK, "saltelli: %s", e.msg);
    check_strata(u, n, k, "saltelli A");
    check_strata(u + n * (size_t)k, n, k, "saltelli B");
    int shape = 1, differ = 0;
    for (int i = 0; i < k; i++)
      for (size_t r = 0; r < n; r++)
        for (int j = 0; j < k; j++) {
          double ab = u[((2 + (size_t)i) * n + r) * (size_t)k + (size_t)j];
          double want = u[((j == i ? n : 0) + r) * (size_t)k + (size_t)j];
          shape &= ab == want;
          differ |= u[r * (size_t)k + (size_t)j] != u[(n + r) * (size_t)k + (size_t)j];
        }
    CHECK(shape && differ, "AB_i is A with column i from B, and B is not A");
    free(u);
  }
  /* Sobol indices of the Ishigami function, f = sin x1 + a sin^2 x2 +
     b x3^4 sin x1 on [-pi, pi]^3 with a = 7, b = 0.1, against its analytic
     partial variances: V1 = (1 + b pi^4 / 5)^2 / 2, V2 = a^2 / 8,
     V13 = 8 b^2 pi^8 / 225, V = V1 + V2 + V13 (S1 0.3139, S2 0.4424, S3 0;
     ST1 0.5576, ST2 0.4424, ST3 0.2437). Tolerance 0.03: the estimators'
     Monte Carlo error at n = 20000 base rows, measured over seeds 1..10,
     is at most 0.013 (Saltelli 2010's S_i, Jansen's ST_i). */
  {
    size_t n = 20000;
    int k = 3;
    double a = 7, b = 0.1;
    double *u = malloc(n * (size_t)(k + 2) * (size_t)k * sizeof *u);
    double *f = malloc(n * (size_t)(k + 2) * sizeof *f);
    CHECK(lsph_saltelli(n, k, 5, u, &e) == LSPH_OK, "saltelli n=20000");
    for (size_t r = 0; r < n * (size_t)(k + 2); r++) {
      double x1 = -M_PI + 2 * M_PI * u[r * 3], x2 = -M_PI + 2 * M_PI * u[r * 3 + 1],
             x3 = -M_PI + 2 * M_PI * u[r * 3 + 2];
      f[r] = sin(x1) + a * sin(x2) * sin(x2) + b * pow(x3, 4) * sin(x1);
    }
    double p4 = pow(M_PI, 4), v1 = 0.5 * (1 + b * p4 / 5) * (1 + b * p4 / 5), v2 = a * a / 8,
           v13 = 8 * b * b * p4 * p4 / 225, v = v1 + v2 + v13;
    double S[3], ST[3];
    size_t used;
    lsph_sobol_indices(f, n, k, S, ST, &used);
    CHECK(used == n, "all %zu base rows used", used);
    CHECK_CLOSE(S[0], v1 / v, 0.03, "Ishigami S1");
    CHECK_CLOSE(S[1], v2 / v, 0.03, "Ishigami S2");
    CHECK_CLOSE(S[2], 0.0, 0.03, "Ishigami S3");
    CHECK_CLOSE(ST[0], (v1 + v13) / v, 0.03, "Ishigami ST1");
    CHECK_CLOSE(ST[1], v2 / v, 0.03, "Ishigami ST2");
    CHECK_CLOSE(ST[2], v13 / v, 0.03, "Ishigami ST3");
    if (getenv("LSPH_SOBOL_SPREAD")) /* the spread the tolerance rests on */
      for (uint64_t seed = 1; seed <= 10; seed++) {
        lsph_saltelli(n, k, seed, u, &e);
        for (size_t r = 0; r < n * (size_t)(k + 2); r++) {
          double x1 = -M_PI + 2 * M_PI * u[r * 3], x2 = -M_PI + 2 * M_PI * u[r * 3 + 1],
                 x3 = -M_PI + 2 * M_PI * u[r * 3 + 2];
          f[r] = sin(x1) + a * sin(x2) * sin(x2) + b * pow(x3, 4) * sin(x1);
        }
        lsph_sobol_indices(f, n, k, S, ST, &used);
        printf("seed %2d: S %+.4f %+.4f %+.4f  ST %+.4f %+.4f %+.4f (errors)\n", (int)seed,
               S[0] - v1 / v, S[1] - v2 / v, S[2], ST[0] - (v1 + v13) / v, ST[1] - v2 / v,
               ST[2] - v13 / v);
      }
    /* a failed member drops its base row */
    f[2 * n + 7] = NAN;
    lsph_sobol_indices(f, n, k, S, ST, &used);
    CHECK(used == n - 1, "a NaN member drops its base row: %zu used", used);
    free(u);
    free(f);
  }
  return test_summary("ensemble_lhs");
}
