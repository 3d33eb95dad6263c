/* lsph-ensemble's options (lsph/ensemble_cli.h): one table, from which the
 * getopt_long tables, the option list and --help's option lines are made. */
#include "lsph/ensemble_cli.h"

#include <getopt.h>
#include <string.h>

#include "lsph/cli.h"

enum { O_OVERWRITE = 256, O_PLOTS };

static const lsph_cli_option opts[] = {
    {NULL, 'o', 1, 'o', "DIR", "the study folder (sample, calibrate) or products folder"},
    {"overwrite", 0, 0, O_OVERWRITE, "", NULL},
    {"force", 0, 0, O_OVERWRITE, "", "sample, calibrate: replace another study's members"},
    {"plots", 0, 0, O_PLOTS, "", "products: draw the probability maps (needs gnuplot)"},
    {"quiet", 'q', 0, 'q', "", "no informational messages"},
    {"help", 'h', 0, 'h', "", "show this help and exit"},
    {"version", 'V', 0, 'V', "", "show versions and exit"},
};
#define NOPTS (sizeof opts / sizeof *opts)

/* getopt_long's next option, with this tool's messages (the option as
 * typed, unquoted): LSPH_OK with *id (0 at the end), or LSPH_EUSAGE. */
static int next(int argc, char **argv, const struct option *lopts, const char *shorts, int *id,
                const char **arg, lsph_error *e) {
  int ch = getopt_long(argc, argv, shorts, lopts, NULL);
  *id = ch == -1 ? 0 : ch;
  *arg = optarg;
  if (ch == ':') return lsph_fail(e, LSPH_EUSAGE, "option %s needs a value", argv[optind - 1]);
  if (ch != '?') return LSPH_OK;
  /* optopt: an unknown letter; a long option given a value it does not
     take sets its id there (0 for an unknown long option) */
  if (optopt && optopt < 256) return lsph_fail(e, LSPH_EUSAGE, "unknown option -%c", optopt);
  return lsph_fail(e, LSPH_EUSAGE, "unknown option %s", argv[optind - 1]);
}

static int option(lsph_ensemble_cli *c, int id, const char *arg) {
  switch (id) {
    case 'o': c->out = arg; break;
    case O_OVERWRITE: c->overwrite = 1; break;
    case O_PLOTS: c->plots = 1; break;
    case 'q': c->quiet = 1; break;
    case 'h': c->help = 1; break;
    case 'V': c->version = 1; break;
    default: break; /* not reached: getopt gives only the table's ids */
  }
  return c->help || c->version;
}

/* The subcommand and its operand, and the rules between them and the
 * options, in the order the tool has always checked them. */
static int command(lsph_ensemble_cli *c, int argc, char **argv, lsph_error *e) {
  if (optind >= argc)
    return lsph_fail(e, LSPH_EUSAGE, "no command (sample, products or calibrate)");
  const char *cmd = argv[optind++];
  if (optind != argc - 1)
    return lsph_fail(e, LSPH_EUSAGE, "%s takes one %s", cmd,
                     strcmp(cmd, "products") ? "STUDY.toml" : "DIR");
  c->arg = argv[optind];
  if (c->plots && strcmp(cmd, "products"))
    return lsph_fail(e, LSPH_EUSAGE, "--plots belongs to products");
  if (!strcmp(cmd, "sample") || !strcmp(cmd, "calibrate")) {
    if (!c->out) return lsph_fail(e, LSPH_EUSAGE, "%s: -o DIR is required", cmd);
    c->command = cmd[0] == 's' ? LSPH_ENSEMBLE_SAMPLE : LSPH_ENSEMBLE_CALIBRATE;
    return LSPH_OK;
  }
  if (!strcmp(cmd, "products")) {
    if (c->overwrite) return lsph_fail(e, LSPH_EUSAGE, "products: --overwrite belongs to sample");
    c->command = LSPH_ENSEMBLE_PRODUCTS;
    return LSPH_OK;
  }
  return lsph_fail(e, LSPH_EUSAGE, "unknown command '%s' (sample, products or calibrate)", cmd);
}

int lsph_ensemble_cli_parse(int argc, char **argv, lsph_ensemble_cli *c, lsph_error *e) {
  memset(c, 0, sizeof *c);
  if (argc == 2 && !strcmp(argv[1], "--list-options")) { /* hidden */
    c->list_options = 1;
    return LSPH_OK;
  }
  struct option lopts[NOPTS + 1];
  char shorts[2 * NOPTS + 2];
  lsph_cli_start(opts, NOPTS, lopts, shorts);
  int id, rc;
  const char *arg;
  while (!(rc = next(argc, argv, lopts, shorts, &id, &arg, e)) && id)
    if (option(c, id, arg)) return LSPH_OK;
  return rc ? rc : command(c, argc, argv, e);
}

static const char intro[] =
    "Usage: lsph-ensemble sample STUDY.toml -o DIR [--overwrite] [-q]\n"
    "       lsph-ensemble products DIR [-o OUTDIR] [--plots] [-q]\n"
    "       lsph-ensemble calibrate STUDY.toml -o DIR [--overwrite] [-q]\n"
    "Run a landslide study as an ensemble of members (docs/ensembles.md).\n"
    "\n"
    "sample    read the study file, draw its Latin hypercube and write\n"
    "          DIR/samples.csv (member id and each input's value), a copy of\n"
    "          the study (DIR/study.toml), DIR/Makefile (make -C DIR -j N runs\n"
    "          the members not yet done: dem2bnd, seed, run, post into\n"
    "          DIR/members/NNN/) and DIR/slurm.sh (sbatch DIR/slurm.sh: a job\n"
    "          array, one task per member, through the same Makefile).\n"
    "          A DIR holding another study's members is refused unless\n"
    "          --overwrite (which removes DIR/members and DIR/products).\n"
    "products  read the members' rasters and figures and write, in\n"
    "          DIR/products (or OUTDIR): probability_*.tif (GeoTIFF, the\n"
    "          DEM's CRS), members.csv, distributions.csv and sensitivity.csv.\n"
    "          Members that failed or did not run are counted and named\n"
    "          (stderr, members.csv, the rasters' metadata); probabilities are\n"
    "          over the members that finished. With --plots, a map of each\n"
    "          probability over a hillshade of the terrain, with the release\n"
    "          areas: probability_*.png (gnuplot), with its tables and\n"
    "          variables file beside it.\n"
    "calibrate search the study's [calibration] inputs within their ranges\n"
    "          (NLopt, Nelder-Mead by default) for the best match of the\n"
    "          observed outline (the CSI, maximised) or run-out (|error|,\n"
    "          minimised); each evaluation is member DIR/members/NNN, run by\n"
    "          make -C DIR member-NNN. Writes DIR/calibration.csv (every\n"
    "          evaluation) and DIR/calibration_best.csv (those within the\n"
    "          margin of the best, best first); one summary line on stderr.\n"
    "\n"
    "Options:\n";

static const char outro[] =
    "\n"
    "The Makefile calls the programs beside this one (override: make LSPH=DIR/).\n"
    "Exit status: 0 success, 1 a data or run-time error, 2 a usage error.\n";

#define TEXT_COLUMN 22

char *lsph_ensemble_cli_help(void) {
  return lsph_cli_help(intro, opts, NOPTS, TEXT_COLUMN, 1, outro);
}

/* getopt's two tables in turn, as this tool has always listed them */
char *lsph_ensemble_cli_list(void) {
  lsph_text t = {0};
  for (size_t i = 0; i < NOPTS; i++)
    if (opts[i].name) lsph_text_printf(&t, "--%s\n", opts[i].name);
  for (size_t i = 0; i < NOPTS; i++)
    if (opts[i].letter) lsph_text_printf(&t, "-%c\n", opts[i].letter);
  return lsph_text_take(&t);
}
