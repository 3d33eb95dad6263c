/* lsph-post's pictures: gnuplot draws what libcore prepares (lsph_plot_job:
 * the tables and variables files it writes under --plots DIR). libcore runs
 * no program; this is where gnuplot is found and run. */
#ifndef LSPH_TOOLS_POST_PLOTS_H
#define LSPH_TOOLS_POST_PLOTS_H

#include <stddef.h>

#include "lsph/report.h"

typedef struct post_plotter {
  char gnuplot[4096]; /* its full path */
  char scripts[4096]; /* the folder of deposit.gp, profile.gp, motion.gp, energy.gp */
} post_plotter;

/* Find gnuplot on PATH and the plot scripts (LSPH_PLOT_SCRIPTS, else the
 * installed copy, else the source tree), before any work: a failure names
 * the fix. */
int post_plotter_init(post_plotter *pl, lsph_error *e);

/* An lsph_plot_fn (ctx: a post_plotter): gnuplot -e ASSIGNMENTS SCRIPT; its
 * chatter is read and dropped, a failure quotes its first line. */
int post_plotter_draw(void *ctx, const lsph_plot_job *job, lsph_error *e);

#endif
