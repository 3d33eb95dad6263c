#ifndef LSPH_SPH_XDMF_H
#define LSPH_SPH_XDMF_H

#include <stddef.h>

#include "lsph/status.h"

/* Write xmf_path describing `count` snapshot groups of n particles in the
 * HDF5 file h5_path (referred to by its base name). */
int sph_xdmf_write(const char *xmf_path, const char *h5_path, size_t n, size_t count,
                   const char *const *groups, const double *times, lsph_error *e);

#endif
