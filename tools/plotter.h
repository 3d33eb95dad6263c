/* The pictures of lsph-post and lsph-ensemble: gnuplot draws what libcore
 * prepares (lsph_plot_job: the tables and variables files it writes beside
 * each picture). libcore runs no program; this is where gnuplot is found
 * and run. */
#ifndef LSPH_TOOLS_PLOTTER_H
#define LSPH_TOOLS_PLOTTER_H

#include <stddef.h>

#include "lsph/report.h"

typedef struct tool_plotter {
  char gnuplot[4096]; /* its full path */
  char scripts[4096]; /* the folder of scripts/plots: deposit.gp, probability.gp, ... */
} tool_plotter;

/* Find gnuplot on PATH and the plot scripts (LSPH_PLOT_SCRIPTS, else the
 * installed copy, else the source tree), before any work: a failure names
 * the fix. */
int tool_plotter_init(tool_plotter *pl, lsph_error *e);

/* An lsph_plot_fn (ctx: a tool_plotter): gnuplot -e ASSIGNMENTS SCRIPT; its
 * chatter is read and dropped, a failure quotes its first line. */
int tool_plotter_draw(void *ctx, const lsph_plot_job *job, lsph_error *e);

#endif
