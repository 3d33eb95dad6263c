/* A growing text buffer (lsph/text.h). */
#include "lsph/text.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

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
