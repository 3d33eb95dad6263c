/* lsph-ensemble's options parsed by libcore (lsph/ensemble_cli.h): each
 * subcommand with its operand and options, the rules between them (-o for
 * sample and calibrate, --plots for products alone, --overwrite not for
 * products) in the order the tool checks them, the messages of bad
 * command lines, and the help and option list made from the one table. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/ensemble_cli.h"
#include "test_util.h"

TEST_CLI_PARSE(lsph_ensemble_cli, "lsph-ensemble", lsph_ensemble_cli_parse)

#define REFUSED(want, ...)                                                              \
  do {                                                                                  \
    lsph_ensemble_cli c_;                                                               \
    lsph_error e_;                                                                      \
    int rc_ = parse(&c_, &e_, __VA_ARGS__, (char *)NULL);                               \
    CHECK(rc_ == LSPH_EUSAGE && !strcmp(e_.msg, want), "want '%s', got %d '%s'", want, rc_, \
          e_.msg);                                                                      \
  } while (0)

static void parsed(void) {
  lsph_ensemble_cli c;
  lsph_error e;
  int rc = parse(&c, &e, "sample", "s.toml", "-o", "d", (char *)NULL);
  CHECK(rc == LSPH_OK && c.command == LSPH_ENSEMBLE_SAMPLE && !strcmp(c.arg, "s.toml") &&
            !strcmp(c.out, "d") && !c.overwrite && !c.plots && !c.quiet && !c.help &&
            !c.version && !c.list_options,
        "sample: %s", e.msg);
  rc = parse(&c, &e, "--force", "calibrate", "-q", "s.toml", "-od", (char *)NULL);
  CHECK(rc == LSPH_OK && c.command == LSPH_ENSEMBLE_CALIBRATE && !strcmp(c.arg, "s.toml") &&
            !strcmp(c.out, "d") && c.overwrite && c.quiet,
        "calibrate, options after the operand, --force for --overwrite: %s", e.msg);
  rc = parse(&c, &e, "products", "d", "--plots", (char *)NULL);
  CHECK(rc == LSPH_OK && c.command == LSPH_ENSEMBLE_PRODUCTS && !strcmp(c.arg, "d") && !c.out &&
            c.plots,
        "products without -o: %s", e.msg);
  rc = parse(&c, &e, "--over", "sample", "s.toml", "-o", "d", (char *)NULL);
  CHECK(rc == LSPH_OK && c.overwrite, "a long option's unique prefix: %s", e.msg);
}

static void refusals(void) {
  REFUSED("no command (sample, products or calibrate)", "-q");
  REFUSED("unknown option --bogus", "--bogus", "sample", "s.toml");
  REFUSED("unknown option -x", "-qx");
  REFUSED("option -o needs a value", "sample", "s.toml", "-o");
  REFUSED("unknown option --overwrite=3", "--overwrite=3");
  REFUSED("unknown option --list-options", "--list-options", "x");
  REFUSED("sample takes one STUDY.toml", "sample");
  REFUSED("products takes one DIR", "products", "a", "b");
  REFUSED("calibrate takes one STUDY.toml", "calibrate");
  REFUSED("sample: -o DIR is required", "sample", "s.toml");
  REFUSED("calibrate: -o DIR is required", "calibrate", "s.toml");
  REFUSED("products: --overwrite belongs to sample", "products", "d", "--force");
  REFUSED("--plots belongs to products", "sample", "s.toml", "--plots");
  REFUSED("--plots belongs to products", "foo", "x", "--plots");
  REFUSED("unknown command 'foo' (sample, products or calibrate)", "foo", "x");
  lsph_ensemble_cli c;
  lsph_error e;
  CHECK(parse(&c, &e, "--help", "--bogus", (char *)NULL) == LSPH_OK && c.help && !c.command,
        "--help stops");
  CHECK(parse(&c, &e, "-qV", (char *)NULL) == LSPH_OK && c.version && c.quiet, "-qV");
  CHECK(parse(&c, &e, "--list-options", (char *)NULL) == LSPH_OK && c.list_options,
        "--list-options alone");
}

/* the option lines, and every listed option at the head of one */
static void texts(void) {
  char *help = lsph_ensemble_cli_help(), *list = lsph_ensemble_cli_list();
  CHECK(help && list, "help and list");
  if (!help || !list) return;
  CHECK(!strncmp(help, "Usage: lsph-ensemble sample STUDY.toml", 38), "usage first");
  CHECK(strstr(help, "\nOptions:\n"
                     "  -o DIR              the study folder (sample, calibrate) or products folder\n"
                     "      --overwrite, --force  sample, calibrate: replace another study's members\n"
                     "      --plots         products: draw the probability maps (needs gnuplot)\n"
                     "  -q, --quiet         no informational messages\n"),
        "a letter alone, two names on a line, the text's column");
  CHECK(!strcmp(list, "--overwrite\n--force\n--plots\n--quiet\n--help\n--version\n"
                      "-o\n-q\n-h\n-V\n"),
        "the long names, then the letters: %s", list);
  int n = 0;
  for (char *s = list; *s; n++) {
    char *eol = strchr(s, '\n');
    char name[64], a[80], b[80];
    snprintf(name, sizeof name, "%.*s", (int)(eol - s), s);
    snprintf(a, sizeof a, "\n  %s%s", name[1] == '-' ? "    " : "", name);
    snprintf(b, sizeof b, ", %s", name);
    CHECK(strstr(help, a) || strstr(help, b), "%s at the head of a --help line", name);
    s = eol + 1;
  }
  CHECK(n == 10, "6 long options and 4 letters listed, not %d", n);
  free(help);
  free(list);
}

int main(void) {
  parsed();
  refusals();
  texts();
  return test_summary("ensemble_cli");
}
