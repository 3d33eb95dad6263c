/* The controls of a run as attributes of /run (so a run can be repeated or
 * resumed from its file alone): the rows of lsph/run_controls.h whose file
 * column is not NONE, each under its member's name. */
#ifndef LSPH_SPH_CONTROLS_IO_H
#define LSPH_SPH_CONTROLS_IO_H

#include "lsph/pipefile.h"
#include "lsph/solver.h"

int sph_controls_write(lsph_file *f, const lsph_solver_controls *c, lsph_error *e);
int sph_controls_read(lsph_file *f, lsph_solver_controls *c, lsph_error *e);
/* The resume rule: a resumed run keeps the controls read from its file but
 * for the RUN group's (stopping and output), which are the caller's. */
void sph_controls_resume(lsph_solver_controls *c, const lsph_solver_controls *caller);

#endif
