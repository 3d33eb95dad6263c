/* Latin hypercube sampling and the inverse CDFs of the study's
 * distributions (lsph/ensemble.h). */
#include <math.h>
#include <stdlib.h>

#include "lsph/ensemble.h"

static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void lsph_rng_seed(lsph_rng *r, uint64_t seed) {
  for (int i = 0; i < 4; i++) r->s[i] = splitmix64(&seed);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t lsph_rng_next(lsph_rng *r) {
  uint64_t *s = r->s;
  uint64_t out = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return out;
}

double lsph_rng_uniform(lsph_rng *r) { return (double)(lsph_rng_next(r) >> 11) * 0x1p-53; }

/* Uniform integer in [0, n) without modulo bias (Lemire's rejection). */
static uint64_t below(lsph_rng *r, uint64_t n) {
  uint64_t lim = -n % n; /* 2^64 mod n */
  for (;;) {
    uint64_t x = lsph_rng_next(r);
    __uint128_t m = (__uint128_t)x * n;
    if ((uint64_t)m >= lim) return (uint64_t)(m >> 64);
  }
}

int lsph_lhs(size_t n, int k, uint64_t seed, double *u, lsph_error *e) {
  size_t *perm = malloc(n * sizeof *perm);
  if (!perm) return lsph_fail(e, LSPH_ENOMEM, "Latin hypercube of %zu members: out of memory", n);
  lsph_rng r;
  lsph_rng_seed(&r, seed);
  for (int j = 0; j < k; j++) {
    for (size_t i = 0; i < n; i++) perm[i] = i;
    for (size_t i = n; i > 1; i--) { /* Fisher-Yates */
      size_t t = (size_t)below(&r, i), x = perm[i - 1];
      perm[i - 1] = perm[t];
      perm[t] = x;
    }
    for (size_t i = 0; i < n; i++) {
      /* the point's place in its stratum, in (0, 1): never on an edge, so
         floor(u n) is the stratum and inverse CDFs stay finite */
      double w = ((double)(lsph_rng_next(&r) >> 11) + 0.5) * 0x1p-53;
      u[i * (size_t)k + (size_t)j] = ((double)perm[i] + w) / (double)n;
    }
  }
  free(perm);
  return LSPH_OK;
}

int lsph_saltelli(size_t n, int k, uint64_t seed, double *u, lsph_error *e) {
  double *ab = malloc(n * 2 * (size_t)k * sizeof *ab);
  if (!ab) return lsph_fail(e, LSPH_ENOMEM, "Saltelli design of %zu rows: out of memory", n);
  int st = lsph_lhs(n, 2 * k, seed, ab, e);
  if (st) {
    free(ab);
    return st;
  }
  size_t kk = (size_t)k;
  for (size_t r = 0; r < n; r++)
    for (size_t j = 0; j < kk; j++) {
      double a = ab[r * 2 * kk + j], b = ab[r * 2 * kk + kk + j];
      u[r * kk + j] = a;              /* A */
      u[(n + r) * kk + j] = b;        /* B */
      for (size_t i = 0; i < kk; i++) /* AB_i: A, column i from B */
        u[((2 + i) * n + r) * kk + j] = j == i ? b : a;
    }
  free(ab);
  return LSPH_OK;
}

void lsph_sobol_indices(const double *f, size_t n, int k, double *S, double *ST,
                        size_t *used) {
  size_t m = 0;
  double mean = 0;
  for (size_t r = 0; r < n; r++) {
    int ok = 1;
    for (int b = 0; b < k + 2; b++) ok &= isfinite(f[(size_t)b * n + r]) != 0;
    if (!ok) continue;
    m++;
    mean += f[r] + f[n + r];
  }
  *used = m;
  for (int i = 0; i < k; i++) S[i] = ST[i] = NAN;
  if (m < 2) return;
  mean /= (double)(2 * m);
  double var = 0;
  for (size_t r = 0; r < n; r++) {
    int ok = 1;
    for (int b = 0; b < k + 2; b++) ok &= isfinite(f[(size_t)b * n + r]) != 0;
    if (ok) var += (f[r] - mean) * (f[r] - mean) + (f[n + r] - mean) * (f[n + r] - mean);
  }
  var /= (double)(2 * m - 1);
  if (!(var > 0)) return;
  for (int i = 0; i < k; i++) {
    double s1 = 0, st = 0;
    for (size_t r = 0; r < n; r++) {
      int ok = 1;
      for (int b = 0; b < k + 2; b++) ok &= isfinite(f[(size_t)b * n + r]) != 0;
      if (!ok) continue;
      double fa = f[r], fb = f[n + r], fab = f[(2 + (size_t)i) * n + r];
      s1 += fb * (fab - fa);
      st += (fa - fab) * (fa - fab);
    }
    S[i] = s1 / (double)m / var;
    ST[i] = st / (double)m / (2 * var);
  }
}

double lsph_normal_quantile(double p) {
  if (!(p > 0 && p < 1)) return p == 0 ? -INFINITY : p == 1 ? INFINITY : NAN;
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                             -2.759285104469687e+02, 1.383577518672690e+02,
                             -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                             -1.556989798598866e+02, 6.680131188771972e+01,
                             -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                             -2.400758277161838e+00, -2.549732539343734e+00,
                             4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                             2.445134137142996e+00, 3.754408661907416e+00};
  double x, q, t;
  if (p < 0.02425) {
    q = sqrt(-2 * log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p > 1 - 0.02425) {
    q = sqrt(-2 * log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else {
    q = p - 0.5;
    t = q * q;
    x = (((((a[0] * t + a[1]) * t + a[2]) * t + a[3]) * t + a[4]) * t + a[5]) * q /
        (((((b[0] * t + b[1]) * t + b[2]) * t + b[3]) * t + b[4]) * t + 1);
  }
  /* one Halley step on Phi(x) - p, Phi from erfc */
  double err = 0.5 * erfc(-x / sqrt(2)) - p;
  double g = err * sqrt(2 * M_PI) * exp(x * x / 2);
  return x - g / (1 + x * g / 2);
}

static double phi(double x) { return 0.5 * erfc(-x / sqrt(2)); }

double lsph_ensemble_value(const lsph_ensemble_input *in, double u) {
  switch (in->dist) {
  case LSPH_DIST_UNIFORM:
    return in->a + u * (in->b - in->a);
  case LSPH_DIST_NORMAL:
  case LSPH_DIST_LOGNORMAL: {
    int ln = in->dist == LSPH_DIST_LOGNORMAL;
    double lo = isfinite(in->lo) ? ((ln ? log(in->lo) : in->lo) - in->a) / in->b : -INFINITY;
    double hi = isfinite(in->hi) ? ((ln ? log(in->hi) : in->hi) - in->a) / in->b : INFINITY;
    double plo = isfinite(lo) ? phi(lo) : 0, phi_hi = isfinite(hi) ? phi(hi) : 1;
    /* truncated to [lo, hi]: u maps onto [Phi(lo), Phi(hi)] */
    double z = lsph_normal_quantile(plo + u * (phi_hi - plo));
    double x = in->a + in->b * z;
    if (ln) x = exp(x);
    if (x < in->lo) x = in->lo;
    if (x > in->hi) x = in->hi;
    return x;
  }
  case LSPH_DIST_CHOICE: {
    double c = 0;
    for (int i = 0; i < in->nchoices; i++) {
      c += in->weight[i];
      if (u < c || i == in->nchoices - 1) return i;
    }
    return in->nchoices - 1;
  }
  }
  return NAN;
}
