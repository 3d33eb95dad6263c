/* lsph-case's options parsed by libcore (lsph/case_cli.h): the defaults
 * (water, dp 0.05, 2D), the material options of lsph/material_values.h,
 * the messages of bad values, of each scene's rules and of usage errors,
 * and the help and option list made from the one table. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/case_cli.h"
#include "test_util.h"

TEST_CLI_PARSE(lsph_case_cli, "lsph-case", lsph_case_cli_parse)

#define REFUSED(want, ...)                                                              \
  do {                                                                                  \
    lsph_case_cli c_;                                                                   \
    lsph_error e_;                                                                      \
    int rc_ = parse(&c_, &e_, __VA_ARGS__, (char *)NULL);                               \
    CHECK(rc_ == LSPH_EUSAGE && !strcmp(e_.msg, want), "want '%s', got %d '%s'", want, rc_, \
          e_.msg);                                                                      \
  } while (0)

static void parsed(void) {
  lsph_case_cli c;
  lsph_error e;
  int rc = parse(&c, &e, "tank", (char *)NULL);
  CHECK(rc == LSPH_OK && !strcmp(c.scene, "tank") && !c.output, "tank: %s", e.msg);
  lsph_material w;
  lsph_material_defaults(&w);
  CHECK(c.dim == 2 && c.layers == 3 && !c.no_fluid && c.dp == 0.05 && c.column == 0.5 &&
            c.angle == 30 && c.aspect == 2 && c.wall_height == 0.15 && c.width == -1 &&
            c.height == -1 && c.length == -1,
        "defaults");
  CHECK(!strcmp(c.material.name, "water") && c.material.density == w.density &&
            c.material.viscosity == w.viscosity && c.material.cohesion == w.cohesion &&
            c.material.friction_angle_deg == w.friction_angle_deg,
        "water: the material table's defaults");
  CHECK(!c.help && !c.version && !c.list_options, "no action");
  rc = parse(&c, &e, "-o", "x.h5", "--dim", "3", "--dp", "0.02", "--width", "1", "--height", "2",
             "--length", "3", "--column", "0.6", "--angle", "20", "--aspect", "1.5",
             "--wall-height", "0.2", "--layers", "4", "--no-fluid", "--density", "2000",
             "--friction-angle", "35", "column", (char *)NULL);
  CHECK(rc == LSPH_OK && !strcmp(c.output, "x.h5") && c.dim == 3 && c.dp == 0.02 &&
            c.width == 1 && c.height == 2 && c.length == 3 && c.column == 0.6 && c.angle == 20 &&
            c.aspect == 1.5 && c.wall_height == 0.2 && c.layers == 4 && c.no_fluid &&
            c.material.density == 2000 && c.material.friction_angle_deg == 35 &&
            !strcmp(c.scene, "column"),
        "every value: %s", e.msg);
}

static void refusals(void) {
  REFUSED("--dp: 'x' is not a number", "tank", "--dp", "x");
  REFUSED("--dim: 'x' is not an integer", "tank", "--dim", "x");
  REFUSED("--dim: must be 2 or 3", "tank", "--dim", "4");
  REFUSED("--layers: must be 1 to 20", "tank", "--layers", "21");
  REFUSED("--aspect: must be positive (H0/L0)", "column", "--aspect", "0");
  REFUSED("--wall-height: must be positive", "flume", "--wall-height", "-1");
  REFUSED("--density: 'x' is not a number", "tank", "--density", "x");
  REFUSED("--dp, --column and --density must be positive", "tank", "--density", "0");
  REFUSED("--dp, --column and --density must be positive", "tank", "--dp", "0");
  REFUSED("give a scene: tank, dam-break, incline, column, channel, film or flume", "--dp", "1");
  REFUSED("unexpected argument 'more'", "tank", "more");
  REFUSED("unknown scene 'pond' (tank, dam-break, incline, column, channel, film, flume)", "pond");
  REFUSED("--length: the tank (0.5 m) must be longer than the column (0.6 m)", "dam-break",
          "--column", "0.6", "--length", "0.5");
  REFUSED("channel: a 2D scene (--dim 2)", "channel", "--dim", "3");
  REFUSED("flume: a 2D scene (--dim 2)", "flume", "--dim", "3");
  REFUSED("--angle: must be between 0 and 90 degrees", "film", "--angle", "90");
  REFUSED("--height and --length must be positive", "channel", "--height", "0");
  REFUSED("unknown option '--bogus'", "tank", "--bogus");
  REFUSED("option '-o' needs a value", "tank", "-o");
  lsph_case_cli c;
  lsph_error e;
  CHECK(parse(&c, &e, "--help", "--bogus", (char *)NULL) == LSPH_OK && c.help, "--help stops");
  CHECK(parse(&c, &e, "--version", (char *)NULL) == LSPH_OK && c.version, "--version");
  CHECK(parse(&c, &e, "--list-options", (char *)NULL) == LSPH_OK && c.list_options,
        "--list-options alone");
}

/* every listed option is named in --help's option lines */
static void texts(void) {
  char *help = lsph_case_cli_help(), *list = lsph_case_cli_list();
  CHECK(help && list, "help and list");
  if (!help || !list) return;
  const char *opts = strstr(help, "\nOptions:\n");
  CHECK(opts, "an Options section");
  if (!opts) return;
  CHECK(strstr(opts, "\n  --width M, --height M, --length M, --column M, --angle DEG\n"),
        "the sizes share a line");
  CHECK(strstr(opts, "\n  --help, --version\nExample:"), "--help, --version, then the example");
  CHECK(strstr(opts, "\n  --density KG_M3 --viscosity PA_S --cohesion PA --friction-angle DEG "
                     "--dilatancy-angle DEG --dilatancy-limit EV\n"
                     "                       the material (water:"),
        "the material's line");
  int n = 0;
  for (char *s = list; *s; n++) {
    char *eol = strchr(s, '\n');
    char name[64];
    snprintf(name, sizeof name, " %.*s", (int)(eol - s), s);
    const char *at = strstr(opts, name);
    CHECK(at && (at[strlen(name)] == ' ' || at[strlen(name)] == ',' || at[strlen(name)] == '\n'),
          "%s in --help's options", name + 1);
    s = eol + 1;
  }
  CHECK(n == 15 + LSPH_MATERIAL_NVALUES, "14 options, %d material values and -o listed, not %d",
        (int)LSPH_MATERIAL_NVALUES, n);
  free(help);
  free(list);
}

int main(void) {
  parsed();
  refusals();
  texts();
  return test_summary("case_cli");
}
