/* lsph-dem2bnd: a DEM to boundary particles with normals (the terrain
 * stage). A thin main over lsph_dem2bnd; the options are parsed by libcore
 * (lsph/dem2bnd_cli.h). */

#include "lsph/dem2bnd_cli.h"
#include "tool_common.h"

int main(int argc, char **argv) {
  tool_init("dem2bnd");
  static lsph_dem2bnd_cli c; /* holds the profile's vertices */
  lsph_error e;
  lsph_error_clear(&e);
  int st = lsph_dem2bnd_cli_parse(argc, argv, &c, &e);
  if (st == LSPH_EUSAGE) tool_usage_error("%s", e.msg);
  if (st) return tool_report(st, &e);
  int info = tool_info(c.help, c.list_options, c.version, lsph_dem2bnd_cli_help,
                       lsph_dem2bnd_cli_list);
  if (info >= 0) return info;
  c.o.output = tool_output(c.o.output);
  tool_refuse_same_file(c.o.dem, c.o.output);
  lsph_log lg = tool_log(c.quiet);
  st = lsph_dem2bnd(&c.o, &lg, &e);
  tool_progress_done();
  return tool_report(st, &e);
}
