/* lsph-seed's options parsed by libcore (lsph/seed_cli.h): the defaults,
 * the material of a preset with single values over it (before any source
 * for all, after a source for that one), the messages of values out of
 * range and of missing materials, and that every row of the material table
 * (lsph/material_values.h) is an option, a --help line and a preset key. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/material.h"
#include "lsph/seed_cli.h"
#include "test_util.h"

static char shuicheng[1024];

TEST_CLI_PARSE(lsph_seed_cli, "lsph-seed", lsph_seed_cli_parse)

#define REFUSED(want_rc, want, ...)                                                          \
  do {                                                                                       \
    int rc_ = parse(&c, &e, __VA_ARGS__, (char *)NULL);                                      \
    CHECK(rc_ == want_rc && !strcmp(e.msg, want), "want '%s', got %d '%s'", want, rc_, e.msg); \
    lsph_seed_cli_free(&c);                                                                  \
  } while (0)

static void parsed(void) {
  lsph_seed_cli c;
  lsph_error e;

  /* the defaults, and a preset for every source */
  int rc = parse(&c, &e, "bnd.h5", "--release", "a.geojson", "--thickness", "5", "--material",
                 shuicheng, (char *)NULL);
  CHECK(rc == LSPH_OK, "plain: %s", e.msg);
  CHECK(c.input && !strcmp(c.input, "bnd.h5") && !c.output && !c.quiet && !c.help &&
            !c.version && !c.list_options,
        "in, out, actions");
  CHECK(c.o.tolerance == 0.05 && c.o.gravity == 0 && c.o.c0_beta == 0 &&
            !c.o.normal_thickness && !c.o.replace,
        "defaults: tolerance %g gravity %g c0_beta %g", c.o.tolerance, c.o.gravity,
        c.o.c0_beta);
  CHECK(c.o.nsources == 1 && c.o.sources[0].kind == LSPH_SOURCE_POLYGON &&
            !strcmp(c.o.sources[0].path, "a.geojson") && c.o.sources[0].thickness == 5 &&
            c.o.sources[0].material == 0,
        "one polygon, 5 m, material 0");
  /* Table 3 of the reference paper, as the preset holds it */
  CHECK(c.o.nmaterials == 1 && !strcmp(c.o.materials[0].name, "shuicheng") &&
            c.o.materials[0].density == 2150 && c.o.materials[0].viscosity == 255 &&
            c.o.materials[0].cohesion == 30000 && c.o.materials[0].friction_angle_deg == 30,
        "the preset's material");
  lsph_seed_cli_free(&c);

  /* single values over the preset: before any source they change the
   * default; after a source, that source's own material */
  rc = parse(&c, &e, "--material", shuicheng, "--cohesion", "5000", "--release", "a.geojson",
             "--thickness", "5", "--release", "b.geojson", "--thickness", "3",
             "--friction-angle", "20", "--material-name", "wet", "--tolerance", "2", "-o",
             "out.h5", "-q", (char *)NULL);
  CHECK(rc == LSPH_OK, "overrides: %s", e.msg);
  CHECK(c.o.nsources == 2 && c.o.nmaterials == 2 && c.o.sources[0].material == 0 &&
            c.o.sources[1].material == 1,
        "two materials: %zu", c.o.nmaterials);
  CHECK(c.o.materials[0].cohesion == 5000 && c.o.materials[0].density == 2150 &&
            c.o.materials[0].friction_angle_deg == 30 &&
            !strcmp(c.o.materials[0].name, "shuicheng"),
        "the default: the preset with --cohesion 5000");
  CHECK(c.o.materials[1].cohesion == 5000 && c.o.materials[1].friction_angle_deg == 20 &&
            c.o.materials[1].viscosity == 255 && !strcmp(c.o.materials[1].name, "wet"),
        "source 2: the default with --friction-angle 20, named wet");
  CHECK(c.o.tolerance == 0.02 && c.quiet && !strcmp(c.output, "out.h5") && !c.input,
        "tolerance 2%% = %g, -q, -o", c.o.tolerance);
  lsph_seed_cli_free(&c);

  /* a material of options alone, in the table's order */
  rc = parse(&c, &e, "--release", "a.geojson", "--thickness", "5", "--density", "1800",
             "--viscosity", "10", "--cohesion", "0", "--friction-angle", "35", (char *)NULL);
  CHECK(rc == LSPH_OK && c.o.nmaterials == 1 && !strcmp(c.o.materials[0].name, "custom") &&
            c.o.materials[0].density == 1800 && c.o.materials[0].viscosity == 10 &&
            c.o.materials[0].friction_angle_deg == 35,
        "options alone: %s", e.msg);
  /* the ranges are lsph_seed's check (exit 1, like a preset's): the value
   * is kept as given, and the table's range refuses it */
  lsph_seed_cli_free(&c);
  rc = parse(&c, &e, "--release", "a.geojson", "--thickness", "5", "--material", shuicheng,
             "--friction-angle", "90", (char *)NULL);
  CHECK(rc == LSPH_OK && c.o.materials[0].friction_angle_deg == 90, "phi 90 parsed: %s", e.msg);
  rc = lsph_material_validate(&c.o.materials[0], "options", &e);
  CHECK(rc == LSPH_EDATA && !strcmp(e.msg, "options: friction angle 90 degrees is not in [0, 90)"),
        "phi 90 refused: '%s'", e.msg);
  lsph_seed_cli_free(&c);

}

/* values out of range of the options themselves, missing materials, the
 * actions */
static void refusals(void) {
  lsph_seed_cli c;
  lsph_error e;
  int rc;
  REFUSED(LSPH_EUSAGE, "--tolerance: -1 must be positive", "--release", "a.geojson", "--tolerance",
          "-1");
  REFUSED(LSPH_EUSAGE, "--thickness: 0 must be positive", "--release", "a.geojson", "--thickness",
          "0");
  REFUSED(LSPH_EUSAGE, "--density: 'x' is not a number", "--density", "x");
  REFUSED(LSPH_EUSAGE,
          "no material: give --material FILE, or --density, --viscosity, --cohesion and "
          "--friction-angle",
          "--release", "a.geojson", "--thickness", "5");
  REFUSED(LSPH_EUSAGE, "incomplete material (missing --viscosity, --friction-angle; or give "
                       "--material FILE)",
          "--density", "2000", "--cohesion", "0", "--release", "a.geojson", "--thickness", "5");
  REFUSED(LSPH_EUSAGE, "source 1: incomplete material (missing --cohesion; or give --material "
                       "FILE)",
          "--release", "a.geojson", "--thickness", "5", "--density", "2000", "--viscosity", "1",
          "--friction-angle", "3");
  REFUSED(LSPH_EUSAGE, "--release-range: S1 20 must be less than S2 10", "--release-range",
          "20,10");
  REFUSED(LSPH_EUSAGE, "--release-range: '1,2,3' has more than 2 numbers", "--release-range",
          "1,2,3");
  REFUSED(LSPH_EUSAGE, "--thickness-field must follow --release", "--thickness-field", "d");
  REFUSED(LSPH_EUSAGE, "unknown option '--bogus'", "--bogus");
  REFUSED(LSPH_EUSAGE, "option '--thickness' needs a value", "--release", "a", "--thickness");
  REFUSED(LSPH_EUSAGE, "no source: give --release, --thickness-raster, --failure-surface, "
                       "--pre-failure, --mesh or --release-range",
          "--material", shuicheng);
  REFUSED(LSPH_EIO, "nothere.toml: No such file or directory", "--material", "nothere.toml");
  rc = parse(&c, &e, "--help", "--bogus", (char *)NULL);
  CHECK(rc == LSPH_OK && c.help, "--help stops parsing");
  lsph_seed_cli_free(&c);
  rc = parse(&c, &e, "--list-options", (char *)NULL);
  CHECK(rc == LSPH_OK && c.list_options, "--list-options alone");
  lsph_seed_cli_free(&c);

}

/* every row of the table: an option of the list, a line of --help with
 * its range, a key of the preset reader's list */
static void table_rows(void) {
  char *help = lsph_seed_cli_help(), *list = lsph_seed_cli_list();
  CHECK(help && list, "help and list");
  char flat[8192] = ""; /* --help with its line breaks and indents as one space */
  for (size_t i = 0, n = 0; help && help[i] && n + 1 < sizeof flat; i++)
    if (!(help[i] == '\n' || (help[i] == ' ' && n && flat[n - 1] == ' '))) flat[n++] = help[i];
    else if (n && flat[n - 1] != ' ') flat[n++] = ' ';
  const lsph_material_value *v = lsph_material_values();
  for (size_t k = 0; help && list && k < LSPH_MATERIAL_NVALUES; k++) {
    char line[160], range[80], opt[80];
    lsph_material_range(k, range, sizeof range);
    snprintf(opt, sizeof opt, "--%s\n", v[k].option);
    snprintf(line, sizeof line, "  --%s %s", v[k].option, v[k].meta);
    const char *at = strstr(help, line);
    const char *eol = at ? strchr(at, '\n') : NULL;
    CHECK(strstr(list, opt), "%s listed", v[k].option);
    CHECK(at && eol && strstr(at, range) && strstr(at, range) < eol, "--help: %s with %s",
          v[k].option, range);
    char key[80];
    snprintf(key, sizeof key, ", %s", v[k].key);
    CHECK(strstr(flat, key), "--material's keys: %s", v[k].key);
  }
  CHECK(help && strstr(help, "  --density KG_M3          density rho, in [1, 100000]\n"),
        "the density line");
  free(help);
  free(list);
}

int main(void) {
  const char *src = getenv("LSPH_SOURCE");
  snprintf(shuicheng, sizeof shuicheng, "%s/data/materials/shuicheng.toml", src ? src : ".");
  parsed();
  refusals();
  table_rows();
  return test_summary("seed_cli");
}
