/* lsph-ensemble's command line, parsed by the library from an argv (GDAL's
 * pattern, as lsph/post_cli.h does for lsph-post), from one option table
 * (ensemble/ensemble_cli.c) that also makes --help and the hidden
 * --list-options. The library never prints and never runs a program: the
 * tool runs make for calibrate's members and gnuplot for --plots. */
#ifndef LSPH_ENSEMBLE_CLI_H
#define LSPH_ENSEMBLE_CLI_H

#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The subcommand. */
enum lsph_ensemble_command {
  LSPH_ENSEMBLE_NONE,     /* none parsed (--help, --version, --list-options) */
  LSPH_ENSEMBLE_SAMPLE,   /* sample STUDY.toml -o DIR */
  LSPH_ENSEMBLE_PRODUCTS, /* products DIR [-o OUTDIR] */
  LSPH_ENSEMBLE_CALIBRATE /* calibrate STUDY.toml -o DIR */
};

/* What a command line asks for. */
typedef struct lsph_ensemble_cli {
  int command;     /* enum lsph_ensemble_command */
  const char *arg; /* the subcommand's operand: STUDY.toml, or products' DIR */
  const char *out; /* -o: the study folder, or products' folder; NULL when not given */
  int overwrite;   /* --overwrite (--force): sample, calibrate */
  int plots;       /* --plots: products */
  int quiet;
  int help, version, list_options; /* the action asked for; parsing stopped there */
} lsph_ensemble_cli;

/* Parse argv[1..argc-1] (getopt_long, which may permute argv) into c: the
 * options, then one subcommand and its one operand, and the rules between
 * them (-o required by sample and calibrate, --plots only for products,
 * --overwrite not for products). LSPH_OK, or LSPH_EUSAGE with one line in e
 * ("option -o needs a value", "sample: -o DIR is required"). After --help
 * or --version it stops with that member set and LSPH_OK, as with the
 * hidden --list-options when it is the only argument. */
int lsph_ensemble_cli_parse(int argc, char **argv, lsph_ensemble_cli *c, lsph_error *e);

/* lsph-ensemble's --help text; NULL when out of memory. The caller frees it. */
char *lsph_ensemble_cli_help(void);
/* The options getopt_long is given, one a line: the long names
 * ("--overwrite"), then the letters ("-o"); the caller frees it. */
char *lsph_ensemble_cli_list(void);

#ifdef __cplusplus
}
#endif
#endif
