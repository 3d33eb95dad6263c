#ifndef LSPH_SPH_XDMF_H
#define LSPH_SPH_XDMF_H

#include <stddef.h>

#include "lsph/status.h"

/* Write xmf_path describing `count` snapshot groups of n particles in the
 * HDF5 file h5_path (referred to by its base name); stress[k] (or NULL for
 * none) says that group k holds the elasto-plastic model's
 * deviatoric_stress and yield_ratio. */
int sph_xdmf_write(const char *xmf_path, const char *h5_path, size_t n, size_t count,
                   const char *const *groups, const double *times, const int *stress,
                   lsph_error *e);

#endif
