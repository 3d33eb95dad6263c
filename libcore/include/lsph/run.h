/* The run driver (docs/solver.md, the run wing run/ over the numerical
 * core of lsph/solver.h): lsph_run_file reads a seeded pipeline file, runs
 * it with checkpoints, series and snapshots, and writes /run; the
 * controls' defaults from the table of lsph/run_controls.h. */
#ifndef LSPH_RUN_H
#define LSPH_RUN_H

#include <signal.h>
#include <stddef.h>

#include "lsph/log.h"
#include "lsph/solver.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* lsph_run_file warns once when the terrain holds more than this share of
 * the fluid in one step (docs/solver.md, "Terrain that holds"). */
#define LSPH_TERRAIN_HELD_WARN 0.01

/* The defaults of every control (the table's, the paper's values). */
void lsph_solver_defaults(lsph_solver_controls *c);

/* ---- a pipeline file ---- */

typedef struct lsph_run_request {
  const char *input;        /* seeded file, "-" for stdin (ignored with resume) */
  const char *output;       /* run file, "-" for stdout */
  const char *resume;       /* a checkpoint or run file to continue, or NULL */
  const char *checkpoint;   /* where checkpoints go, NULL for none */
  double checkpoint_every;  /* s of wall time between checkpoints (0: none) */
  int threads;              /* OpenMP threads, 0: the default */
  int dry_run;              /* estimate only, write nothing */
  volatile sig_atomic_t *stop; /* set by a signal handler: checkpoint and stop */
  int argc;
  char *const *argv;        /* for the file's history */
  const char *program;
} lsph_run_request;

typedef struct lsph_run_summary {
  size_t fluid, boundary, active_boundary;
  /* dry run: the peak resident memory expected, bytes, and its parts: the
   * process before the file (libraries), the sim (lsph_sim_memory), the
   * file images and copies at the peak (docs/performance.md, "Memory") */
  double memory_bytes, memory_base, memory_sim, memory_file;
  int memory_when;          /* the peak: 0 at the load, 1 in the step loop, 2 at
                               the output's save (the sim freed before it) */
  double memory_short;      /* the peak of a short run (a few reorders): the
                               fluid's boundary lists as first written */
  double h, c0, h_max, dt0;
  double est_steps, est_seconds; /* dry run: estimated steps and wall time */
  double est_step_first, est_step_rest; /* dry run: s, the first step (a reorder and
                                           a list build), the mean of those after it */
  int dim;                  /* 2 or 3 */
  double dp;                /* m, the file's particle spacing */
  int dt0_limit;            /* enum lsph_dt_limit of the first step */
  /* dry run: the release's mean thickness normal to the terrain, in
   * particles (lsph_release_particles_across), and that normal */
  double release_particles, release_normal[3];
  double end_time;
  long steps;
  char status[256];         /* completed, rest, or the guard message */
} lsph_run_summary;

/* With resume, the physics controls come from the file; c supplies only the
 * stopping and output controls (the RUN group of lsph/run_controls.h).
 * A blow-up returns LSPH_EBLOWUP ("FILE: blow-up at step ...; last good
 * state (t = T s) kept in OUT"), with the last good state written to OUT as
 * the last snapshot and the guard's line as /run/status and sum->status. */
int lsph_run_file(const lsph_run_request *rq, const lsph_solver_controls *c,
                  const lsph_log *lg, lsph_run_summary *sum, lsph_error *e);

#ifdef __cplusplus
}
#endif
#endif
