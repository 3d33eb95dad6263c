/* lsph-seed: fill the landslide volume of a boundary file with fluid
 * particles and their material (docs/seed.md). The options are parsed by
 * libcore (lsph/seed_cli.h). */
#include <stdio.h>
#include <stdlib.h>

#include "lsph/seed_cli.h"
#include "tool_common.h"

int main(int argc, char **argv) {
  tool_init("seed");
  lsph_seed_cli c;
  lsph_error e;
  lsph_error_clear(&e);
  int st = lsph_seed_cli_parse(argc, argv, &c, &e);
  if (st) {
    lsph_seed_cli_free(&c);
    if (st == LSPH_EUSAGE) tool_usage_error("%s", e.msg);
    return tool_report(st, &e);
  }
  int info = tool_info(c.help, c.list_options, c.version, lsph_seed_cli_help,
                       lsph_seed_cli_list);
  if (info >= 0) return info;
  c.input = tool_input(c.input);
  c.output = tool_output(c.output);
  tool_refuse_same_file(c.input, c.output);
  lsph_log lg = tool_log(c.quiet);
  lsph_seed_report rep;
  st = lsph_seed_file(c.input, c.output, &c.o, "seed", argc, argv, &lg, &rep, &e);
  tool_progress_done();
  lsph_seed_cli_free(&c);
  return tool_report(st, &e);
}
