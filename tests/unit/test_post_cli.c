/* lsph-post's options parsed by libcore (lsph/post_cli.h): the defaults
 * (lsph_post_options_init's), every option's value, --plots recorded and
 * no plotter set (the tool runs gnuplot, the library none), the messages of
 * bad values and usage errors, and the help and option list made from the
 * one table. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/post_cli.h"
#include "test_util.h"

TEST_CLI_PARSE(lsph_post_cli, "lsph-post", lsph_post_cli_parse)

#define REFUSED(want, ...)                                                              \
  do {                                                                                  \
    lsph_post_cli c_;                                                                   \
    lsph_error e_;                                                                      \
    int rc_ = parse(&c_, &e_, __VA_ARGS__, (char *)NULL);                               \
    CHECK(rc_ == LSPH_EUSAGE && !strcmp(e_.msg, want), "want '%s', got %d '%s'", want, rc_, \
          e_.msg);                                                                      \
  } while (0)

static void parsed(void) {
  lsph_post_cli c;
  lsph_error e;
  int rc = parse(&c, &e, (char *)NULL);
  CHECK(rc == LSPH_OK && !c.input && !c.json && !c.quiet && !c.help && !c.version &&
            !c.list_options,
        "nothing: %s", e.msg);
  lsph_post_options d;
  lsph_post_options_init(&d);
  CHECK(isnan(c.opt.at_time) && c.opt.min_thickness == d.min_thickness &&
            c.opt.alpha_radius == d.alpha_radius && c.opt.rest_fraction == d.rest_fraction &&
            !c.opt.rasters_dir && !c.opt.outline_path && !c.opt.plots_dir &&
            !c.opt.series_path && !c.opt.observed_path && !c.opt.plot && !c.opt.plot_ctx,
        "the defaults are lsph_post_options_init's");

  rc = parse(&c, &e, "--json", "--at", "12.5", "--rasters", "r/", "--outline", "o.gpkg",
             "--plots", "p/", "--series", "s.tsv", "--observed", "obs.geojson",
             "--min-thickness", "0.5", "--alpha", "20", "--rest-fraction", "0.05", "-q", "run.h5",
             (char *)NULL);
  CHECK(rc == LSPH_OK, "all: %s", e.msg);
  CHECK(c.json && c.quiet && !strcmp(c.input, "run.h5") && c.opt.at_time == 12.5 &&
            !strcmp(c.opt.rasters_dir, "r/") && !strcmp(c.opt.outline_path, "o.gpkg") &&
            !strcmp(c.opt.series_path, "s.tsv") && !strcmp(c.opt.observed_path, "obs.geojson") &&
            c.opt.min_thickness == 0.5 && c.opt.alpha_radius == 20 &&
            c.opt.rest_fraction == 0.05,
        "every value");
  CHECK(c.opt.plots_dir && !strcmp(c.opt.plots_dir, "p/") && !c.opt.plot && !c.opt.plot_ctx,
        "--plots recorded, no plotter set");
  rc = parse(&c, &e, "run.h5", "--at", "0", (char *)NULL);
  CHECK(rc == LSPH_OK && c.opt.at_time == 0, "--at 0: %s", e.msg);
}

static void refusals(void) {
  REFUSED("--at: 'later' is not a number", "--at", "later");
  REFUSED("--at: time -1 must not be negative", "--at", "-1");
  REFUSED("--min-thickness: 0 must be positive", "--min-thickness", "0");
  REFUSED("--alpha: 'x' is not a number", "--alpha", "x");
  REFUSED("--alpha: -3 must be positive", "--alpha", "-3");
  REFUSED("--rest-fraction: 1 must lie between 0 and 1", "--rest-fraction", "1");
  REFUSED("--rest-fraction: 0 must lie between 0 and 1", "--rest-fraction", "0");
  REFUSED("one run file only (extra argument 'b.h5')", "a.h5", "b.h5");
  REFUSED("unknown option '--bogus'", "--bogus", "run.h5");
  REFUSED("unknown option '-x'", "-x");
  REFUSED("option '--rasters' needs a value", "run.h5", "--rasters");
  lsph_post_cli c;
  lsph_error e;
  CHECK(parse(&c, &e, "--help", "--bogus", (char *)NULL) == LSPH_OK && c.help, "--help stops");
  CHECK(parse(&c, &e, "-V", (char *)NULL) == LSPH_OK && c.version, "-V");
  CHECK(parse(&c, &e, "--list-options", (char *)NULL) == LSPH_OK && c.list_options,
        "--list-options alone");
}

/* every listed option is named at the head of a --help line */
static void texts(void) {
  char *help = lsph_post_cli_help(), *list = lsph_post_cli_list();
  CHECK(help && list, "help and list");
  if (!help || !list) return;
  CHECK(!strncmp(help, "Usage: lsph-post [RUN]", 22), "usage first");
  CHECK(strstr(help, "\nOptions:\n  --json              one JSON object on stdout instead of TSV lines\n"),
        "the first option line, the text's column");
  CHECK(strstr(help, "\n  --rest-fraction F   at rest once the kinetic energy stays below F times its\n"
                     "                      peak (default 0.01); duration_s is that time\n"),
        "a line of two, its default");
  int n = 0;
  for (char *s = list; *s; n++) {
    char *eol = strchr(s, '\n');
    char name[64], a[80], b[80];
    snprintf(name, sizeof name, "%.*s", (int)(eol - s), s);
    snprintf(a, sizeof a, name[1] == '-' ? "\n  %s " : "\n  %s, ", name);
    snprintf(b, sizeof b, name[1] == '-' ? ", %s " : "\n  %s, ", name);
    CHECK(strstr(help, a) || strstr(help, b), "%s at the head of a --help line", name);
    s = eol + 1;
  }
  CHECK(n == 16, "13 options and 3 letters listed, not %d", n);
  free(help);
  free(list);
}

int main(void) {
  parsed();
  refusals();
  texts();
  return test_summary("post_cli");
}
