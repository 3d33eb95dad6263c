#ifndef LSPH_SPH_XDMF_H
#define LSPH_SPH_XDMF_H

#include <stddef.h>

#include "lsph/pipefile.h"
#include "lsph/status.h"

/* What the sidecar's grids hold: particle counts, filled by
 * sph_xdmf_datasets for sph_xdmf_write. */
typedef struct sph_xdmf_layout {
  size_t fluid;    /* rows of every state and of /run/xdmf/particle_id */
  size_t boundary; /* rows of /boundary; 0: no boundary grid */
} sph_xdmf_layout;

/* Write into the run file what the sidecar reads that the file does not hold
 * yet (docs/file-format.md, "/run/xdmf"): /run/xdmf/particle_id,
 * /run/xdmf/boundary_id and /run/xdmf/boundary_position (replaced), and
 * GROUP/absolute_position for each of the count state groups that lacks it.
 * Called before the file is saved, so that a run file sent down a pipe holds
 * the same datasets as one on disk. */
int sph_xdmf_datasets(lsph_file *f, size_t count, const char *const *groups,
                      sph_xdmf_layout *out, lsph_error *e);

/* Write xmf_path, the sidecar of the HDF5 file h5_path (referred to by its
 * base name) whose states are groups[k] at times[k] in the order they were
 * written: a temporal collection with one step per distinct time (a state
 * whose time is not later than the last one kept is left out: /run/final
 * when the last snapshot has its time), each step a spatial collection of
 * the fluid grid and the boundary grid. A state that holds
 * deviatoric_stress gets it and yield_ratio as attributes. */
int sph_xdmf_write(lsph_file *f, const char *xmf_path, const char *h5_path,
                   const sph_xdmf_layout *lay, size_t count, const char *const *groups,
                   const double *times, lsph_error *e);

#endif
