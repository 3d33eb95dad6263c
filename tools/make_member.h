/* lsph-ensemble's members run by make: libcore's calibration loop asks for
 * each evaluation through a callback, and libcore runs no program; this is
 * where make is run, and where the Makefile learns the programs' folder. */
#ifndef LSPH_TOOLS_MAKE_MEMBER_H
#define LSPH_TOOLS_MAKE_MEMBER_H

#include <stddef.h>

#include "lsph/status.h"

/* The folder of this program, with a trailing '/' ("" when unknown). */
void tool_programs_dir(const char *argv0, char *out, size_t len);

/* An lsph_calibrate_options.run_member (user: an int, quiet): one member
 * through the folder's Makefile, as make -C DIR member-NNN (the target a
 * Slurm task runs). Its "member NNN: done" goes to stderr (nowhere when
 * quiet); a member that fails is no error (its failed file says why), make
 * that cannot be run is. */
int tool_make_member(void *user, const char *dir, const char *id, lsph_error *e);

#endif
