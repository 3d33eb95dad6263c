/* The TOML subset of lsph's input files (material presets, study files):
 * one `key = value` per line, `#` starts a comment outside quotes, `[table]`
 * and `[a.b]` headers name the table of the keys below. Values are numbers,
 * "quoted strings" (no escapes), true/false, or one-line arrays of those,
 * [1, 2] or ["a", "b"]. One reader for every file, so that a file's mistakes
 * are reported the same way ("PATH: line N: ..."). */
#ifndef LSPH_KEYVALUE_H
#define LSPH_KEYVALUE_H

#include <stdio.h>

#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lsph_kv_line {
  long line;          /* 1-based line number */
  char table[128];    /* the last [header]'s name, "" before any */
  char *key, *value;  /* trimmed, inside buf; printable (others become '?') */
  int header;         /* 1 for a [table] line: table updated, no key/value */
  int eof;            /* 1 when the file has no more lines */
  char buf[1024];
} lsph_kv_line;

/* Read the next non-blank line of fp into ln (the table carries over from
 * the previous call: start with a zeroed ln). Returns LSPH_OK with a line
 * or, at the end of the file, with ln->eof set; or a status with e set ("path: line N: expected 'key =
 * value'", a line too long, a bad header). */
int lsph_kv_next(FILE *fp, const char *path, lsph_kv_line *ln, lsph_error *e);

/* The value as a finite number; status with "path: line N: KEY: 'V' is not
 * a number" otherwise. */
int lsph_kv_number(const lsph_kv_line *ln, const char *path, double *v, lsph_error *e);

/* The value as a string: the inside of "..." (quotes required unless
 * bare_ok); out holds len bytes. */
int lsph_kv_string(const lsph_kv_line *ln, const char *path, int bare_ok, char *out,
                   size_t len, lsph_error *e);

/* The value as a one-line array: its items split in place (quotes removed
 * from string items, *quoted set to 1 when they were all quoted, 0 when all
 * bare); at most max items. Returns the status; *n the count (0 for []). */
int lsph_kv_array(lsph_kv_line *ln, const char *path, char **items, int max, int *n,
                  int *quoted, lsph_error *e);

#ifdef __cplusplus
}
#endif
#endif
