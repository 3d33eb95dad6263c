/* A growing text buffer and printf into it: the report's JSON and TSV
 * (report_format.c), the pictures' gnuplot variables (plots.c), a study's
 * samples, Makefile and Slurm script (ensemble/sample.c). */
#ifndef LSPH_TEXT_H
#define LSPH_TEXT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lsph_text {
  char *s;      /* NUL-terminated once anything was written; NULL before */
  size_t n;     /* characters in s, without the NUL */
  size_t cap;   /* bytes allocated */
  int failed;   /* set when an allocation or a format failed: later writes
                   do nothing and s holds what came before */
} lsph_text;

/* Append the formatted text to t. */
void lsph_text_printf(lsph_text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Free t's buffer and empty it. */
void lsph_text_free(lsph_text *t);

#ifdef __cplusplus
}
#endif
#endif
