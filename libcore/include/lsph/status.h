/* Status codes and the error record every libcore call fills on failure.
 * The library never prints or exits: a failing call returns a non-zero
 * status and leaves one line "input: what is wrong" in the lsph_error. */
#ifndef LSPH_STATUS_H
#define LSPH_STATUS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum lsph_status {
  LSPH_OK = 0,
  LSPH_EDATA = 1,   /* bad or inconsistent input data, run-time failure */
  LSPH_EUSAGE = 2,  /* bad option values (the caller's mistake) */
  LSPH_ENOMEM = 3,  /* allocation failed or would exceed the memory limit */
  LSPH_EIO = 4,     /* reading or writing a file failed */
  LSPH_EINTR = 5,   /* interrupted by the user (signal, progress callback) */
  LSPH_EBLOWUP = 6  /* a run stopped by a guard of the solver (libcore/sph/guards.c:
                     * a non-finite or out-of-band state, a particle through a
                     * boundary or out of the domain, a collapsed time step,
                     * pairing over its limit); its line starts "blow-up at step" */
};

typedef struct lsph_error {
  int code;
  char msg[1024];
} lsph_error;

/* Record an error and return its code (so `return lsph_fail(e, ...)` works).
 * e may be NULL. The message should read "input: what is wrong". */
int lsph_fail(lsph_error *e, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Clear an error record. */
void lsph_error_clear(lsph_error *e);

/* Exit status a tool should use for a library status: 0, 1 (data/run-time,
 * a blow-up included) or 2 (usage). */
int lsph_exit_code(int status);

#ifdef __cplusplus
}
#endif
#endif
