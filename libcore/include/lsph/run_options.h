/* lsph-run's command line, parsed by the library from an argv (as GDAL's
 * utilities' *_lib functions do), so that the tool and a C caller take the
 * same strings. Every option, its default, range and help text come from
 * the table in lsph/run_controls.h. The library never prints: the help and
 * the option list are returned as text. */
#ifndef LSPH_RUN_OPTIONS_H
#define LSPH_RUN_OPTIONS_H

#include <stddef.h>

#include "lsph/run.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a command line asks for: the controls (C rows of the table), the
 * request (rq: input, output, checkpoint, resume, threads, dry run) and the
 * tool's own options (O rows). */
typedef struct lsph_run_options {
  lsph_solver_controls c;
  lsph_run_request rq;   /* rq.input: the positional IN (NULL when none);
                            rq.output: -o (NULL when not given) */
  double target_error;   /* --target-error; 0: not asked */
  int quiet;
  int help, version, list_options; /* the action asked for; parsing stopped there */
} lsph_run_options;

/* Defaults of every row (lsph_solver_defaults for c). */
void lsph_run_options_init(lsph_run_options *o);

/* Parse argv[1..argc-1] (getopt_long, which may permute argv) into o, with
 * the range checks of the table and the rules between options (one of
 * --time, --until-rest, --max-steps; --target-error only with --dry-run;
 * no physics option with --resume, whose file supplies them; IN or
 * --resume). LSPH_OK, or LSPH_EUSAGE with one line in e such as
 * "--poisson-ratio: 0.5 is not in [0, 0.49]". After --help, --version or
 * --list-options it stops with that member set and LSPH_OK. */
int lsph_run_options_parse(int argc, char **argv, lsph_run_options *o, lsph_error *e);

/* lsph-run's --help text, generated from the table; NULL when out of
 * memory. The caller frees it. */
char *lsph_run_options_help(void);
/* The options getopt_long is given, one a line ("--time", and "-o" for a
 * short option), --list-options itself included; the caller frees it. */
char *lsph_run_options_list(void);

/* What lsph-run prints after a dry run (sum from lsph_run_file with
 * rq.dry_run): counts, memory and the estimated steps and wall time, and
 * with target > 0 (--target-error) the run-out error the validation ladder
 * measured at the file's resolution and the coarsest spacing that meets
 * target (lsph/accuracy.h). *status: 0, or with a target 3 when the file
 * does not meet it, 4 when it is below what the ladder reached. NULL when
 * out of memory; the caller frees the text. */
char *lsph_run_dry_run_report(const lsph_run_summary *sum, const lsph_solver_controls *c,
                              double target, int *status);

/* One row of the table, for callers that walk it (tests, documentation). */
typedef struct lsph_run_control {
  const char *option;    /* long option without "--", NULL: the file's only */
  int letter;            /* short option or 0 */
  int kind;              /* enum lsph_rc_kind */
  size_t offset;         /* of the member in lsph_run_options */
  const char *member;    /* its name ("c.cfl", "rq.threads") */
  const char *meta;      /* the argument's name; ENUM: the names */
  double dflt, lo, hi;
  int bounds;            /* enum lsph_rc_bounds */
  const char *units;
  int group;             /* enum lsph_rc_group */
  int file;              /* enum lsph_rc_file */
  const char *help;
} lsph_run_control;

const lsph_run_control *lsph_run_control_table(size_t *n);

/* The name of value v of an ENUM row's names ("cubic|wendland"), copied
 * into out; -1 when v is not one of them. */
int lsph_run_control_enum_name(const char *names, int v, char *out, size_t size);

#ifdef __cplusplus
}
#endif
#endif
