/* A growing text buffer and printf into it: the report's JSON and TSV
 * (report_format.c), the pictures' gnuplot variables (plots.c), a study's
 * samples, Makefile and Slurm script (ensemble/sample.c), lsph-seed's
 * --help (source/seed_cli.c); and the short form of numbers and ranges of
 * options' messages and help (run/run_options.c, source/material.c). */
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

/* t's text, handed to the caller to free; NULL, with t freed, when a write
 * failed (or nothing was written). */
char *lsph_text_take(lsph_text *t);

/* v as %g without the exponent's '+' and leading zeros (1e-9, 1e12; inf,
 * -inf), into out: how option ranges and defaults are written. */
void lsph_text_g(double v, char *out, size_t size);
/* The interval "[lo, hi]", "[lo, hi)", "(lo, hi]" or "(lo, hi)", its
 * bounds as lsph_text_g writes them, into out. */
void lsph_text_range(double lo, double hi, int lo_closed, int hi_closed, char *out,
                     size_t size);

#ifdef __cplusplus
}
#endif
#endif
