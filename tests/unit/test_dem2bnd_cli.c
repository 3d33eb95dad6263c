/* lsph-dem2bnd's options parsed by libcore (lsph/dem2bnd_cli.h): the
 * defaults, every option's value, the argv kept as typed for the file's
 * history, the messages of bad values and usage errors, and the help and
 * option list made from the one table; and the shared parsers of
 * lsph/cli.h (numbers, lists, help lines). */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/cli.h"
#include "lsph/dem2bnd_cli.h"
#include "test_util.h"

static char *argv_[64];

/* parse a command line given as words; returns the status */
static int parse(lsph_dem2bnd_cli *c, lsph_error *e, ...) {
  va_list ap;
  va_start(ap, e);
  int argc = test_argv(argv_, 64, "lsph-dem2bnd", ap);
  va_end(ap);
  memset(e, 0, sizeof *e);
  return lsph_dem2bnd_cli_parse(argc, argv_, c, e);
}

static lsph_dem2bnd_cli c;

#define REFUSED(want, ...)                                                              \
  do {                                                                                  \
    lsph_error e_;                                                                      \
    int rc_ = parse(&c, &e_, __VA_ARGS__, (char *)NULL);                                \
    CHECK(rc_ == LSPH_EUSAGE && !strcmp(e_.msg, want), "want '%s', got %d '%s'", want, rc_, \
          e_.msg);                                                                      \
  } while (0)

static void parsed(void) {
  lsph_error e;
  int rc = parse(&c, &e, "dem.tif", "-s", "7.5", (char *)NULL);
  CHECK(rc == LSPH_OK, "plain: %s", e.msg);
  const lsph_dem2bnd_options *o = &c.o;
  CHECK(!strcmp(o->dem, "dem.tif") && o->spacing == 7.5 && !o->output, "DEM, spacing, no -o");
  CHECK(o->layers == LSPH_TERRAIN_DEFAULT_LAYERS && o->layers == 3 && !o->free_slip &&
            !o->has_window && !o->clip && !o->reach && o->reach_thickness == 0 &&
            o->reach_margin == 0 && !o->s_srs && !o->t_srs && !o->profile &&
            o->profile_vertices == 0 && o->max_bytes == 0,
        "defaults: layers %d", o->layers);
  CHECK(!c.quiet && !c.help && !c.version && !c.list_options, "no action");

  /* every option; the DEM last, after options (getopt's permutation is on
   * a copy: argv stays as typed, for the file's history) */
  rc = parse(&c, &e, "--spacing", "5", "-o", "out.h5", "--layers", "4", "--window",
             "0,10,100,200", "--clip", "c.gpkg", "--s_srs", "EPSG:32648", "--t_srs",
             "EPSG:3857", "--free-slip", "--max-memory", "2.5", "-q", "dem.tif", (char *)NULL);
  CHECK(rc == LSPH_OK, "all: %s", e.msg);
  CHECK(o->spacing == 5 && !strcmp(o->output, "out.h5") && o->layers == 4 && o->has_window &&
            o->window[0] == 0 && o->window[1] == 10 && o->window[2] == 100 &&
            o->window[3] == 200 && !strcmp(o->clip, "c.gpkg") && !strcmp(o->s_srs, "EPSG:32648") &&
            !strcmp(o->t_srs, "EPSG:3857") && o->free_slip && o->max_bytes == 2.5e9 && c.quiet &&
            !strcmp(o->dem, "dem.tif"),
        "every value");
  CHECK(o->argc == 20 && o->argv == argv_ && !strcmp(argv_[1], "--spacing") &&
            !strcmp(argv_[19], "dem.tif"),
        "argv as typed: argc %d, argv[1] '%s'", o->argc, argv_[1]);

  rc = parse(&c, &e, "dem.tif", "-s", "5", "--profile", "1,2,3,4,5,6", (char *)NULL);
  CHECK(rc == LSPH_OK && o->profile == c.profile && o->profile_vertices == 3 &&
            o->profile[4] == 5 && o->profile[5] == 6,
        "--profile: three vertices: %s", e.msg);
  rc = parse(&c, &e, "dem.tif", "-s", "5", "--reach", "r.geojson", "--reach-thickness", "20",
             "--reach-margin", "1", (char *)NULL);
  CHECK(rc == LSPH_OK && !strcmp(o->reach, "r.geojson") && o->reach_thickness == 20 &&
            o->reach_margin == 1,
        "--reach: %s", e.msg);
}

static void refusals(void) {
  /* values */
  REFUSED("--spacing: 'five' is not a number", "dem.tif", "-s", "five");
  REFUSED("--spacing: '1e400' is not a number", "dem.tif", "-s", "1e400");
  REFUSED("--spacing: must be a positive length in metres, not 0", "dem.tif", "-s", "0");
  REFUSED("--layers: 'two' is not an integer", "dem.tif", "-s", "5", "--layers", "two");
  REFUSED("--layers: must be 1..255, not 256", "dem.tif", "-s", "5", "--layers", "256");
  REFUSED("--window: want XMIN,YMIN,XMAX,YMAX, not '1,2,3'", "dem.tif", "-s", "5", "--window",
          "1,2,3");
  REFUSED("--window: '3,2,1,4' is empty (want XMIN,YMIN,XMAX,YMAX)", "dem.tif", "-s", "5",
          "--window", "3,2,1,4");
  REFUSED("--window: '1,2,3,4,5' has more than 4 numbers", "dem.tif", "-s", "5", "--window",
          "1,2,3,4,5");
  REFUSED("--profile: '1,2,3,4,' is not a comma-separated list of numbers", "dem.tif", "-s", "5",
          "--profile", "1,2,3,4,");
  REFUSED("--profile: want X1,Y1,X2,Y2[,...] (pairs, at least two), not '1,2,3'", "dem.tif",
          "-s", "5", "--profile", "1,2,3");
  REFUSED("--reach-thickness: must be a positive length, not -1", "dem.tif", "-s", "5",
          "--reach", "r", "--reach-thickness", "-1");
  REFUSED("--reach-margin: must be at least 1, not 0.5", "dem.tif", "-s", "5", "--reach", "r",
          "--reach-thickness", "10", "--reach-margin", "0.5");
  REFUSED("--max-memory: must be positive, not -1", "dem.tif", "-s", "5", "--max-memory", "-1");
  /* usage */
  REFUSED("no DEM given", "-s", "5");
  REFUSED("one DEM only, got also 'b.tif'", "a.tif", "b.tif", "-s", "5");
  REFUSED("--spacing is required", "dem.tif");
  REFUSED("--reach needs --reach-thickness", "dem.tif", "-s", "5", "--reach", "r");
  REFUSED("--reach-thickness and --reach-margin need --reach", "dem.tif", "-s", "5",
          "--reach-margin", "2");
  REFUSED("--reach applies to a 3D terrain, not --profile", "dem.tif", "-s", "5", "--reach", "r",
          "--reach-thickness", "10", "--profile", "1,2,3,4");
  REFUSED("unknown option '--bogus'", "dem.tif", "-s", "5", "--bogus");
  REFUSED("unknown option '-x'", "dem.tif", "-s", "5", "-x");
  REFUSED("option '-s' needs a value", "dem.tif", "-s");
  REFUSED("option '--layers' needs a value", "dem.tif", "-s", "5", "--layers");
  /* the actions stop parsing */
  lsph_error e;
  CHECK(parse(&c, &e, "--help", "--bogus", (char *)NULL) == LSPH_OK && c.help, "--help stops");
  CHECK(parse(&c, &e, "-V", (char *)NULL) == LSPH_OK && c.version, "-V");
  CHECK(parse(&c, &e, "--list-options", (char *)NULL) == LSPH_OK && c.list_options,
        "--list-options alone");
  REFUSED("unknown option '--list-options'", "dem.tif", "-s", "5", "--list-options");
}

/* every listed option is named at the head of a --help line, with the
 * text's column and the default layers */
static void texts(void) {
  char *help = lsph_dem2bnd_cli_help(), *list = lsph_dem2bnd_cli_list();
  CHECK(help && list, "help and list");
  if (!help || !list) return;
  CHECK(!strncmp(help, "Usage: lsph-dem2bnd DEM -s|--spacing M", 38), "usage first");
  CHECK(strstr(help, "\n  -s, --spacing M    particle spacing dp in metres, measured along the\n"
                     "                     surface (required, > 0)"),
        "the spacing lines");
  CHECK(strstr(help, "\n      --layers N     particle layers, the surface one included (default 3:\n"),
        "the layers line, its default");
  CHECK(strstr(help, "\n      --window XMIN,YMIN,XMAX,YMAX\n                     keep only this"),
        "a long head: the text below it");
  int n = 0;
  for (char *s = list; *s; n++) {
    char *eol = strchr(s, '\n');
    char name[64], a[80], b[80];
    snprintf(name, sizeof name, "%.*s", (int)(eol - s), s);
    snprintf(a, sizeof a, name[1] == '-' ? "  %s " : "\n  %s, ", name);
    snprintf(b, sizeof b, name[1] == '-' ? ", %s " : "\n  %s, ", name);
    CHECK(strstr(help, a) || strstr(help, b), "%s at the head of a --help line", name);
    s = eol + 1;
  }
  CHECK(n == 21, "16 options and 5 letters listed, not %d", n);
  free(help);
  free(list);
}

/* lsph/cli.h's parsers and help lines */
static void shared(void) {
  lsph_error e;
  double v = -1, l[3];
  long k = -1;
  int n = -1;
  CHECK(lsph_cli_number("--x", "2.5e3", &v, &e) == LSPH_OK && v == 2500, "2.5e3");
  CHECK(lsph_cli_number("--x", "", &v, &e) == LSPH_EUSAGE && !strcmp(e.msg, "--x: '' is not a number") &&
            v == 2500,
        "empty: '%s', value kept", e.msg);
  CHECK(lsph_cli_number("--x", "nan", &v, &e) == LSPH_EUSAGE, "nan");
  CHECK(lsph_cli_long("--n", "12", &k, &e) == LSPH_OK && k == 12, "12");
  CHECK(lsph_cli_long("--n", "1.5", &k, &e) == LSPH_EUSAGE &&
            !strcmp(e.msg, "--n: '1.5' is not an integer"),
        "1.5: '%s'", e.msg);
  CHECK(lsph_cli_numbers("--l", "1,-2,3e1", l, 3, &n, &e) == LSPH_OK && n == 3 && l[2] == 30,
        "a list of three");
  CHECK(lsph_cli_numbers("--l", "1,,2", l, 3, &n, &e) == LSPH_EUSAGE, "an empty item");
  static const lsph_cli_option o[] = {{"aa", 'a', 1, 'a', "N", "one\ntwo"},
                                      {"bbbbbbbb", 0, 0, 300, "", "three"},
                                      {"ccc", 0, 1, 301, "LONGNAME", "\nbelow"},
                                      {"d", 0, 1, 302, "M", NULL},
                                      {"e", 0, 0, 303, "", "shared"},
                                      {"f", 0, 0, 304, "", NULL},
                                      {"g", 0, 0, 305, "", ""}};
  lsph_text t = {0};
  lsph_cli_help_lines(&t, o, 7, 16, 1);
  const char *want = "  -a, --aa N    one\n"
                     "                two\n"
                     "      --bbbbbbbb  three\n"
                     "      --ccc LONGNAME\n"
                     "                below\n"
                     "      --d M, --e  shared\n"
                     "      --f, --g\n";
  CHECK(t.s && !strcmp(t.s, want), "help lines:\n%s", t.s ? t.s : "(none)");
  lsph_text_free(&t);
  char *list = lsph_cli_list(o, 3);
  CHECK(list && !strcmp(list, "--aa\n-a\n--bbbbbbbb\n--ccc\n"), "list: %s", list ? list : "");
  free(list);
}

int main(void) {
  parsed();
  refusals();
  texts();
  shared();
  return test_summary("dem2bnd_cli");
}
