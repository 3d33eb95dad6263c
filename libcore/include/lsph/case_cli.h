/* lsph-case's command line, parsed by the library from an argv (GDAL's
 * pattern, as lsph/seed_cli.h does for lsph-seed), from one option table
 * (source/case_cli.c, the material options from lsph/material_values.h)
 * that also makes --help and the hidden --list-options; and the scenes
 * themselves, built from lsph/box.h and written as a seeded pipeline file.
 * The library never prints: the texts are returned. */
#ifndef LSPH_CASE_CLI_H
#define LSPH_CASE_CLI_H

#include "lsph/material.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a command line asks for. */
typedef struct lsph_case_cli {
  const char *scene;  /* the positional SCENE (checked: one of the seven) */
  const char *output; /* -o; NULL when not given */
  int dim, layers, no_fluid;
  double dp, column, angle, aspect, wall_height;
  double width, height, length; /* -1: the scene's default */
  lsph_material material;       /* water, with the material options given */
  int help, version, list_options; /* the action asked for; parsing stopped there */
} lsph_case_cli;

/* Parse argv[1..argc-1] (getopt_long, which may permute argv) into c, with
 * the options' ranges and each scene's own rules (a 2D scene, an angle
 * between 0 and 90 degrees, a tank longer than the column). LSPH_OK, or
 * LSPH_EUSAGE with one line in e ("--layers: must be 1 to 20"). The
 * material's ranges are lsph_case_write's check (exit 1). After --help or
 * --version it stops with that member set and LSPH_OK, as with the hidden
 * --list-options when it is the only argument. */
int lsph_case_cli_parse(int argc, char **argv, lsph_case_cli *c, lsph_error *e);

/* Build c's scene and write it to output (a file or "-"), with argc, argv
 * as the file's history. LSPH_OK; LSPH_EDATA for a material out of range;
 * the box builders' and the file's statuses. */
int lsph_case_write(const lsph_case_cli *c, const char *output, int argc, char **argv,
                    lsph_error *e);

/* lsph-case's --help text; NULL when out of memory. The caller frees it. */
char *lsph_case_cli_help(void);
/* The options getopt_long is given, one a line ("--dp", "-o"); the caller
 * frees it. */
char *lsph_case_cli_list(void);

#ifdef __cplusplus
}
#endif
#endif
