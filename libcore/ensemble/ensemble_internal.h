/* What the ensemble's files share (not public). */
#ifndef LSPH_ENSEMBLE_INTERNAL_H
#define LSPH_ENSEMBLE_INTERNAL_H

#include <stdarg.h>
#include <stddef.h>

#include "lsph/ensemble.h"

/* Digits of a member id (at least 3): 000 .. n-1. */
int lsph_member_width(long n);
/* The whole file, malloc'd, NUL-terminated; NULL with errno set. */
char *lsph_slurp(const char *path, size_t *len);
/* path written through path.tmp and a rename; mode 0 keeps the default. */
int lsph_write_atomic(const char *path, const char *text, size_t len, int mode,
                      lsph_error *e);

#endif
