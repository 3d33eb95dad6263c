/* lsph-ensemble: a study of many members (docs/ensembles.md): `sample`
 * draws the design and writes the table, a Makefile and a Slurm job
 * array; `products` turns the members' results into probabilities,
 * distributions and rank correlations; `calibrate` searches the inputs
 * for the best match of an observed deposit. The options are parsed by
 * libcore (lsph/ensemble_cli.h); the programs are run here: make for each
 * of calibrate's evaluations (make_member.c), gnuplot for the maps
 * (plotter.c). */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

#include "lsph/ensemble.h"
#include "lsph/ensemble_cli.h"
#include "make_member.h"
#include "plotter.h"
#include "tool_common.h"

int main(int argc, char **argv) {
  tool_init("ensemble");
  lsph_ensemble_cli c;
  lsph_error e;
  lsph_error_clear(&e);
  int st = lsph_ensemble_cli_parse(argc, argv, &c, &e);
  if (st == LSPH_EUSAGE) tool_usage_error("%s", e.msg);
  if (st) return tool_report(st, &e);
  int info = tool_info(c.help, c.list_options, c.version, lsph_ensemble_cli_help,
                       lsph_ensemble_cli_list);
  if (info >= 0) return info;
  lsph_log lg = tool_log(c.quiet);
  char programs[PATH_MAX];
  tool_programs_dir(argv[0], programs, sizeof programs);
  if (c.command == LSPH_ENSEMBLE_SAMPLE) {
    lsph_sample_options o = {.study = c.arg, .dir = c.out, .programs = programs,
                             .overwrite = c.overwrite};
    return tool_report(lsph_ensemble_sample(&o, &lg, &e), &e);
  }
  if (c.command == LSPH_ENSEMBLE_PRODUCTS) {
    lsph_products_options o = {.dir = c.arg, .out = c.out};
    tool_plotter plotter;
    if (c.plots) { /* gnuplot and the scripts found before any work */
      if (tool_plotter_init(&plotter, &e)) return tool_report(e.code, &e);
      o.plot = tool_plotter_draw;
      o.plot_ctx = &plotter;
    }
    lsph_products_result r;
    st = lsph_ensemble_products(&o, &r, &lg, &e);
    if (!st && r.failed)
      fprintf(stderr, "ensemble: %ld of %ld members did not finish: %s\n", r.failed, r.members,
              r.failed_list);
    return tool_report(st, &e);
  }
  lsph_calibrate_options o = {.study = c.arg, .dir = c.out, .programs = programs,
                              .overwrite = c.overwrite, .run_member = tool_make_member,
                              .user = &c.quiet};
  lsph_calibrate_result r;
  if ((st = lsph_ensemble_calibrate(&o, &r, &lg, &e))) return tool_report(st, &e);
  char *line = lsph_calibrate_summary(&r);
  if (!line) return tool_report(lsph_fail(&e, LSPH_ENOMEM, "out of memory"), &e);
  fprintf(stderr, "calibrate: %s\n", line);
  free(line);
  return 0;
}
