/* A growing text buffer (lsph/text.h). */
#include "lsph/text.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void lsph_text_printf(lsph_text *t, const char *fmt, ...) {
  if (t->failed) return;
  for (;;) {
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(t->s ? t->s + t->n : NULL, t->s ? t->cap - t->n : 0, fmt, ap);
    va_end(ap);
    if (k < 0) {
      t->failed = 1;
      return;
    }
    if (t->s && t->n + (size_t)k < t->cap) {
      t->n += (size_t)k;
      return;
    }
    size_t cap = 2 * t->cap + (size_t)k + 256;
    char *s = realloc(t->s, cap);
    if (!s) {
      t->failed = 1;
      return;
    }
    if (!t->s) s[0] = '\0';
    t->s = s;
    t->cap = cap;
  }
}

void lsph_text_free(lsph_text *t) {
  free(t->s);
  t->s = NULL;
  t->n = t->cap = 0;
}

void lsph_text_g(double v, char *out, size_t size) {
  if (isinf(v)) {
    snprintf(out, size, "%s", v > 0 ? "inf" : "-inf");
    return;
  }
  char t[64];
  snprintf(t, sizeof t, "%g", v);
  char *x = strchr(t, 'e');
  if (x) {
    char *d = x + 1, *s = x + 1;
    if (*s == '+') s++;
    else if (*s == '-') *d++ = *s++;
    while (*s == '0' && s[1]) s++;
    memmove(d, s, strlen(s) + 1);
  }
  snprintf(out, size, "%s", t);
}

void lsph_text_range(double lo, double hi, int lo_closed, int hi_closed, char *out,
                     size_t size) {
  char a[32], b[32];
  lsph_text_g(lo, a, sizeof a);
  lsph_text_g(hi, b, sizeof b);
  snprintf(out, size, "%c%s, %s%c", lo_closed ? '[' : '(', a, b, hi_closed ? ']' : ')');
}

char *lsph_text_take(lsph_text *t) {
  if (t->failed) lsph_text_free(t);
  return t->s;
}
