/* lsph-post's command line, parsed by the library from an argv (GDAL's
 * pattern, as lsph/seed_cli.h does for lsph-seed), from one option table
 * (report/post_cli.c) that also makes --help and the hidden
 * --list-options. The library never prints and never runs a program:
 * --plots only sets opt.plots_dir, and the caller gives opt.plot (the tool:
 * gnuplot, tools/plotter.c). */
#ifndef LSPH_POST_CLI_H
#define LSPH_POST_CLI_H

#include "lsph/report.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a command line asks for. */
typedef struct lsph_post_cli {
  const char *input;     /* the positional RUN; NULL when not given */
  int json, quiet;
  int help, version, list_options; /* the action asked for; parsing stopped there */
  lsph_post_options opt; /* lsph_post_options_init's, with the options given;
                            opt.plot is left NULL */
} lsph_post_cli;

/* Parse argv[1..argc-1] (getopt_long, which may permute argv) into c, with
 * the options' ranges (--at >= 0, --min-thickness and --alpha > 0,
 * --rest-fraction in (0, 1)) and one RUN at most. LSPH_OK, or LSPH_EUSAGE
 * with one line in e ("--alpha: 'x' is not a number"). After --help or
 * --version it stops with that member set and LSPH_OK, as with the hidden
 * --list-options when it is the only argument. */
int lsph_post_cli_parse(int argc, char **argv, lsph_post_cli *c, lsph_error *e);

/* lsph-post's --help text; NULL when out of memory. The caller frees it. */
char *lsph_post_cli_help(void);
/* The options getopt_long is given, one a line ("--json", "-q"); the
 * caller frees it. */
char *lsph_post_cli_list(void);

#ifdef __cplusplus
}
#endif
#endif
