/* lsph-case: validation scenes (tank, dam break, incline, granular column
 * collapse, tilted channel, film on a plate, sand flume) written as a
 * seeded pipeline file, so that they run through the real file contract
 * and the real lsph-run. The options are parsed, and the scenes built, by
 * libcore (lsph/case_cli.h). */

#include "lsph/case_cli.h"
#include "tool_common.h"

int main(int argc, char **argv) {
  tool_init("case");
  lsph_case_cli c;
  lsph_error e;
  lsph_error_clear(&e);
  int st = lsph_case_cli_parse(argc, argv, &c, &e);
  if (st == LSPH_EUSAGE) tool_usage_error("%s", e.msg);
  if (st) return tool_report(st, &e);
  int info = tool_info(c.help, c.list_options, c.version, lsph_case_cli_help,
                       lsph_case_cli_list);
  if (info >= 0) return info;
  const char *out = tool_output(c.output);
  return tool_report(lsph_case_write(&c, out, argc, argv, &e), &e);
}
