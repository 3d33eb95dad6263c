/* The checked conversion of untrusted counts and sizes (lsph/checked.h). */
#include "lsph/checked.h"

#include <math.h>
#include <stdio.h>

static int refuse(const char *input, const char *what, const char *value, size_t max,
                  lsph_error *e) {
  return lsph_fail(e, LSPH_EDATA, "%s: %s %s is not a whole number from 0 to %zu",
                   input, what, value, max);
}

int lsph_size_from_f64(double v, size_t max, const char *input, const char *what,
                       size_t *out, lsph_error *e) {
  /* range first, as a double: (size_t)v is undefined unless 0 <= v < 2^64 */
  if (!(v >= 0 && v < 18446744073709551616.0 && v == floor(v) && (size_t)v <= max)) {
    char s[40];
    snprintf(s, sizeof s, "%.6g", v);
    return refuse(input, what, s, max, e);
  }
  *out = (size_t)v;
  return LSPH_OK;
}

int lsph_size_from_u64(uint64_t v, size_t max, const char *input, const char *what,
                       size_t *out, lsph_error *e) {
  if (v > (uint64_t)max) {
    char s[40];
    snprintf(s, sizeof s, "%llu", (unsigned long long)v);
    return refuse(input, what, s, max, e);
  }
  *out = (size_t)v;
  return LSPH_OK;
}

int lsph_size_from_i64(int64_t v, size_t max, const char *input, const char *what,
                       size_t *out, lsph_error *e) {
  if (v < 0) {
    char s[40];
    snprintf(s, sizeof s, "%lld", (long long)v);
    return refuse(input, what, s, max, e);
  }
  return lsph_size_from_u64((uint64_t)v, max, input, what, out, e);
}
