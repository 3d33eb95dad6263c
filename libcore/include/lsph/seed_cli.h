/* lsph-seed's command line, parsed by the library from an argv (GDAL's
 * pattern, as lsph_run_options_parse does for lsph-run), so that the tool
 * and a C caller take the same strings. The material options come from the
 * table of lsph/material_values.h. The library never prints: the help and
 * the option list are returned as text. */
#ifndef LSPH_SEED_CLI_H
#define LSPH_SEED_CLI_H

#include <stddef.h>

#include "lsph/seed.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a command line asks for. */
typedef struct lsph_seed_cli {
  const char *input, *output; /* the positional IN and -o; NULL when not given */
  lsph_seed_options o;        /* what lsph_seed takes: the sources and their
                                 materials (held by the members below), the
                                 thickness rule, tolerance, replace, gravity, c0 */
  int quiet;
  int help, version, list_options; /* the action asked for; parsing stopped there */
  lsph_source *sources;            /* o.sources, o.nsources of them */
  lsph_material *materials;        /* o.materials */
} lsph_seed_cli;

/* Parse argv[1..argc-1] (getopt_long, which may permute argv) into c:
 * sources with the options after each, the default material and each
 * source's (a --material preset, read here, then single values such as
 * --density), the checks between options (a thickness for each polygon or
 * range, a complete material for each source). LSPH_OK; LSPH_EUSAGE with
 * one line in e ("no material: give --material FILE, or ..."); or the
 * status of a preset that cannot be read (LSPH_EIO, LSPH_EDATA). The
 * values' ranges are checked by lsph_seed (lsph_material_validate). After
 * --help or --version it stops with that member set and LSPH_OK, as with
 * the hidden --list-options when it is the only argument. Free c with
 * lsph_seed_cli_free, also after a failure. */
int lsph_seed_cli_parse(int argc, char **argv, lsph_seed_cli *c, lsph_error *e);
void lsph_seed_cli_free(lsph_seed_cli *c);

/* lsph-seed's --help text; NULL when out of memory. The caller frees it. */
char *lsph_seed_cli_help(void);
/* The options getopt_long is given, one a line ("--release", and "-o" for
 * a short option); the caller frees it. */
char *lsph_seed_cli_list(void);

#ifdef __cplusplus
}
#endif
#endif
