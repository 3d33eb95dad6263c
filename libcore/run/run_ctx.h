/* What the run driver's parts share (solver.c: load, start, step loop and
 * finish; dry_run_estimate.c: the dry run): the run's context, and the
 * wall clock. */
#ifndef LSPH_RUN_RUN_CTX_H
#define LSPH_RUN_RUN_CTX_H

#include <time.h>

#include "checkpoint.h"
#include "lsph/pipefile.h"
#include "lsph/run.h"
#include "series.h"

static inline double wall_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

typedef struct run_ctx {
  lsph_file *f;
  lsph_sim *s;
  sph_series ser;
  sph_maxima max;
  sph_run_counters k;
  lsph_solver_controls c;
  double dp;
  char **groups;
  double *times;
  size_t ngroups, capgroups;
  /* the driver's: the request, the log, the summary, and what load found */
  const lsph_run_request *rq;
  const lsph_log *lg;
  lsph_run_summary *sum;
  const char *name; /* the input's name; belongs to f */
  int dim;
  double origin[3];
  double end;        /* the time the run aims at (max_time with until_rest) */
  lsph_sim_stats st; /* the current state's statistics */
  /* the step loop's clocks (wall time) and warnings given */
  double wall0, last_progress, last_ck, t_start;
  long steps_start;
  int pairing_told, held_told;
  double base_rss; /* bytes resident at the start (the peak so far) */
} run_ctx;

/* The dry run (dry_run_estimate.c): the memory the run takes, and its
 * steps and wall time from the first time step and the time of an
 * evaluation, into r->sum. */
void sph_run_dry_run(run_ctx *r, lsph_error *e);

#endif
