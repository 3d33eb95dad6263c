/* lsph-post: run-out, deposition area and volume of a run, as a report on
 * stdout and as GIS products and pictures. The options are parsed by
 * libcore (lsph/post_cli.h); the pictures are drawn here, by gnuplot
 * (plotter.c): libcore runs no program. */
#include <stdio.h>
#include <stdlib.h>

#include "lsph/post_cli.h"
#include "plotter.h"
#include "tool_common.h"

int main(int argc, char **argv) {
  tool_init("post");
  lsph_post_cli c;
  lsph_error e;
  lsph_error_clear(&e);
  int st = lsph_post_cli_parse(argc, argv, &c, &e);
  if (st == LSPH_EUSAGE) tool_usage_error("%s", e.msg);
  if (st) return tool_report(st, &e);
  int info = tool_info(c.help, c.list_options, c.version, lsph_post_cli_help,
                       lsph_post_cli_list);
  if (info >= 0) return info;
  const char *in = tool_input(c.input);
  lsph_log lg = tool_log(c.quiet);
  tool_plotter plotter;
  if (c.opt.plots_dir) { /* before any work: gnuplot and its scripts */
    if ((st = tool_plotter_init(&plotter, &e))) return tool_report(st, &e);
    c.opt.plot = tool_plotter_draw;
    c.opt.plot_ctx = &plotter;
  }
  lsph_report r;
  st = lsph_post_run(in, &c.opt, &r, &lg, &e);
  tool_progress_done();
  if (st) return tool_report(st, &e);
  char *text = lsph_report_format(&r, c.json);
  if (!text) return tool_report(lsph_fail(&e, LSPH_ENOMEM, "out of memory"), &e);
  fputs(text, stdout);
  free(text);
  if (fflush(stdout) || ferror(stdout))
    return tool_report(lsph_fail(&e, LSPH_EIO, "stdout: write failed"), &e);
  return 0;
}
