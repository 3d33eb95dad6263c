/* The controls of a run as attributes of /run (so a run can be repeated or
 * resumed from its file alone). */
#ifndef LSPH_SPH_CONTROLS_IO_H
#define LSPH_SPH_CONTROLS_IO_H

#include "lsph/pipefile.h"
#include "lsph/solver.h"

int sph_controls_write(lsph_file *f, const lsph_solver_controls *c, lsph_error *e);
int sph_controls_read(lsph_file *f, lsph_solver_controls *c, lsph_error *e);

#endif
