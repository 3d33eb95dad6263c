/* lsph-post's options (lsph/post_cli.h): one table, from which the
 * getopt_long table, the option list and --help's option lines are made. */
#include "lsph/post_cli.h"

#include <getopt.h>
#include <string.h>

#include "lsph/cli.h"

enum {
  O_JSON = 256, O_AT, O_RASTERS, O_OUTLINE, O_PLOTS, O_OBSERVED, O_MIN_THICKNESS, O_ALPHA,
  O_REST, O_SERIES
};

static const lsph_cli_option opts[] = {
    {"json", 0, 0, O_JSON, "", "one JSON object on stdout instead of TSV lines"},
    {"at", 0, 1, O_AT, "S", "report the snapshot (or final state) nearest time S (s)"},
    {"rasters", 0, 1, O_RASTERS, "DIR",
     "GeoTIFFs on the terrain grid and CRS, nodata -9999:\n"
     "deposit_thickness.tif and, when the run has them,\n"
     "max_depth.tif, max_speed.tif, max_pressure.tif,\n"
     "arrival_time.tif (2D: deposit_profile.tsv)"},
    {"outline", 0, 1, O_OUTLINE, "FILE",
     "the deposit outline (.geojson, .json or .gpkg) in the\n"
     "run's CRS (2D: the deposit's stretches of the profile)"},
    {"plots", 0, 1, O_PLOTS, "DIR",
     "PNG pictures through gnuplot (on PATH): deposit.png,\n"
     "motion.png, energy.png, with the TSV tables they plot\n"
     "and each one's gnuplot variables (NAME_vars.gp); the\n"
     "scripts come from LSPH_PLOT_SCRIPTS if set"},
    {"series", 0, 1, O_SERIES, "FILE",
     "the time series as a TSV table: time, kinetic energy,\n"
     "max speed, front and rear travel and speed, and the\n"
     "mean speed sqrt(2 KE / M)"},
    {"observed", 0, 1, O_OBSERVED, "POLYGON",
     "an observed deposit (any OGR vector with a CRS,\n"
     "reprojected): CSI (IoU on the grid), missed and false\n"
     "area, run-out difference"},
    {"min-thickness", 0, 1, O_MIN_THICKNESS, "M",
     "deposit threshold (m; default half the particle spacing)"},
    {"alpha", 0, 1, O_ALPHA, "M", "alpha-shape radius (m; default twice the particle spacing)"},
    {"rest-fraction", 0, 1, O_REST, "F",
     "at rest once the kinetic energy stays below F times its\n"
     "peak (default 0.01); duration_s is that time"},
    {"quiet", 'q', 0, 'q', "", "no warnings or notes on stderr"},
    {"help", 'h', 0, 'h', "", "show this help and exit"},
    {"version", 'V', 0, 'V', "", "show versions and exit"},
};
#define NOPTS (sizeof opts / sizeof *opts)

static int positive(const char *option, const char *text, double *v, lsph_error *e) {
  int rc = lsph_cli_number(option, text, v, e);
  if (!rc && !(*v > 0)) rc = lsph_fail(e, LSPH_EUSAGE, "%s: %s must be positive", option, text);
  return rc;
}

static int option(void *ctx, int id, const char *arg, lsph_error *e) {
  lsph_post_cli *c = ctx;
  lsph_post_options *o = &c->opt;
  int rc;
  switch (id) {
    case O_JSON: c->json = 1; return LSPH_OK;
    case O_AT:
      if ((rc = lsph_cli_number("--at", arg, &o->at_time, e))) return rc;
      if (o->at_time < 0)
        return lsph_fail(e, LSPH_EUSAGE, "--at: time %s must not be negative", arg);
      return LSPH_OK;
    case O_RASTERS: o->rasters_dir = arg; return LSPH_OK;
    case O_OUTLINE: o->outline_path = arg; return LSPH_OK;
    case O_PLOTS: o->plots_dir = arg; return LSPH_OK;
    case O_SERIES: o->series_path = arg; return LSPH_OK;
    case O_OBSERVED: o->observed_path = arg; return LSPH_OK;
    case O_MIN_THICKNESS: return positive("--min-thickness", arg, &o->min_thickness, e);
    case O_ALPHA: return positive("--alpha", arg, &o->alpha_radius, e);
    case O_REST:
      if ((rc = lsph_cli_number("--rest-fraction", arg, &o->rest_fraction, e))) return rc;
      if (!(o->rest_fraction > 0 && o->rest_fraction < 1))
        return lsph_fail(e, LSPH_EUSAGE, "--rest-fraction: %s must lie between 0 and 1", arg);
      return LSPH_OK;
    case 'q': c->quiet = 1; return LSPH_OK;
    case 'h': c->help = 1; return LSPH_CLI_DONE;
    case 'V': c->version = 1; return LSPH_CLI_DONE;
    default: return lsph_fail(e, LSPH_EUSAGE, "unknown option"); /* not reached */
  }
}

int lsph_post_cli_parse(int argc, char **argv, lsph_post_cli *c, lsph_error *e) {
  memset(c, 0, sizeof *c);
  lsph_post_options_init(&c->opt);
  if (argc == 2 && !strcmp(argv[1], "--list-options")) { /* hidden */
    c->list_options = 1;
    return LSPH_OK;
  }
  int rc = lsph_cli_options(argc, argv, opts, NOPTS, option, c, e);
  if (rc) return rc == LSPH_CLI_DONE ? LSPH_OK : rc;
  if (optind < argc) c->input = argv[optind++];
  if (optind < argc)
    return lsph_fail(e, LSPH_EUSAGE, "one run file only (extra argument '%s')", argv[optind]);
  return LSPH_OK;
}

static const char intro[] =
    "Usage: lsph-post [RUN] [--json] [--at S] [--rasters DIR] [--outline FILE]\n"
    "                 [--plots DIR] [--series FILE] [--observed POLYGON]\n"
    "                 [--min-thickness M] [--alpha M] [--rest-fraction F] [-q]\n"
    "\n"
    "Report the run-out, fall height, deposition area and volume, speed and\n"
    "duration of a run file (lsph-run's output) on stdout, as\n"
    "key<TAB>value<TAB>unit lines or one JSON object, and write GIS products and\n"
    "pictures. RUN is a file or '-' (stdin, also the default when stdin is not a\n"
    "terminal). The final state is reported unless --at picks a snapshot.\n"
    "\n"
    "Definitions (docs/post.md): the crown is the centre of the highest particles\n"
    "of the initial mass; each particle spreads its volume m/rho over a dp x dp\n"
    "footprint binned onto the terrain grid to give the deposit thickness; deposit\n"
    "cells hold at least --min-thickness; the toe is the deposit particle farthest\n"
    "(horizontally) from the crown: run-out L, fall height H = z(crown) - z(toe),\n"
    "H/L and the Fahrboeschung atan(H/L). The outline is the alpha shape of the\n"
    "deposit particles (through particle centres, so its area is smaller than the\n"
    "grid's deposit_area_m2 by about half a particle all round). In 2D runs areas\n"
    "become lengths along the profile (keys *_length_m) and volumes areas per metre\n"
    "of width (keys *_volume_m2).\n"
    "\n"
    "Options:\n";

static const char outro[] =
    "\n"
    "Products are written under temporary names and renamed when all are complete;\n"
    "a failure leaves none. Folders are created if missing (not their parents).\n"
    "\n"
    "Exit status: 0 success, 1 a data or run-time error, 2 a usage error.\n"
    "\n"
    "Example:\n"
    "  lsph-dem2bnd dem.tif -s 7.5 | lsph-seed --release src.geojson --thickness 25 \\\n"
    "    --material shuicheng.toml | lsph-run --until-rest -o run.h5\n"
    "  lsph-post run.h5 --json --rasters out/ --outline out/deposit.gpkg --plots out/\n";

#define TEXT_COLUMN 22

char *lsph_post_cli_help(void) {
  return lsph_cli_help(intro, opts, NOPTS, TEXT_COLUMN, 0, outro);
}

char *lsph_post_cli_list(void) {
  return lsph_cli_list(opts, NOPTS);
}
