/* The one conversion of an untrusted count or size (read from a file's
 * header or from text) to a size_t. Every reader of such a number passes it
 * through here with a bound of what the input can hold, so that no corrupt
 * or hostile value reaches an allocation, a loop or a cast unchecked. */
#ifndef LSPH_CHECKED_H
#define LSPH_CHECKED_H

#include <stddef.h>
#include <stdint.h>

#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* *out := v when v is a whole number from 0 to max; otherwise LSPH_EDATA
 * with the line "input: what V is not a whole number from 0 to MAX"
 * (input names the file, what the number, e.g. "PLY element count").
 * NaN and infinities are refused; out is untouched on failure. */
int lsph_size_from_f64(double v, size_t max, const char *input, const char *what,
                       size_t *out, lsph_error *e);

/* The same for an integer (HDF5 dims are unsigned, counts may be -1 for
 * an error). */
int lsph_size_from_u64(uint64_t v, size_t max, const char *input, const char *what,
                       size_t *out, lsph_error *e);
int lsph_size_from_i64(int64_t v, size_t max, const char *input, const char *what,
                       size_t *out, lsph_error *e);

#ifdef __cplusplus
}
#endif
#endif
