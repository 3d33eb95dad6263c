/* lsph-dem2bnd's command line, parsed by the library from an argv (GDAL's
 * pattern, as lsph/seed_cli.h does for lsph-seed), from one option table
 * (terrain/dem2bnd_cli.c) that also makes --help and the hidden
 * --list-options. The library never prints: the texts are returned. */
#ifndef LSPH_DEM2BND_CLI_H
#define LSPH_DEM2BND_CLI_H

#include "lsph/status.h"
#include "lsph/terrain.h"

#ifdef __cplusplus
extern "C" {
#endif

#define LSPH_DEM2BND_MAX_PROFILE_VERTICES 256

/* What a command line asks for. o.profile points into profile: move the
 * struct by parsing again, not by copying it. */
typedef struct lsph_dem2bnd_cli {
  lsph_dem2bnd_options o; /* what lsph_dem2bnd takes; o.dem: the positional
                             DEM, o.output: -o (NULL when not given),
                             o.argc, o.argv: the command line as typed */
  int quiet;
  int help, version, list_options; /* the action asked for; parsing stopped there */
  double profile[2 * LSPH_DEM2BND_MAX_PROFILE_VERTICES]; /* --profile's vertices */
} lsph_dem2bnd_cli;

/* Parse argv[1..argc-1] into c (argv is left as typed: getopt works on a
 * copy), with the options' ranges (--spacing > 0, --layers 1..255, a
 * non-empty --window, ...) and the rules between them (--spacing and one
 * DEM required; --reach with --reach-thickness, and not with --profile).
 * LSPH_OK, LSPH_EUSAGE with one line in e ("--layers: must be 1..255, not
 * 0"), or LSPH_ENOMEM. After --help or --version it stops with that member
 * set and LSPH_OK, as with the hidden --list-options when it is the only
 * argument. */
int lsph_dem2bnd_cli_parse(int argc, char **argv, lsph_dem2bnd_cli *c, lsph_error *e);

/* lsph-dem2bnd's --help text; NULL when out of memory. The caller frees it. */
char *lsph_dem2bnd_cli_help(void);
/* The options getopt_long is given, one a line ("--spacing", "-s"); the
 * caller frees it. */
char *lsph_dem2bnd_cli_list(void);

#ifdef __cplusplus
}
#endif
#endif
