/* lsph-post: run-out, deposition area and volume of a run, as a report on
 * stdout and as GIS products and pictures. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "lsph/report.h"
#include "plotter.h"
#include "tool_common.h"

static void usage(void) {
  printf(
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
      "Options:\n"
      "  --json              one JSON object on stdout instead of TSV lines\n"
      "  --at S              report the snapshot (or final state) nearest time S (s)\n"
      "  --rasters DIR       GeoTIFFs on the terrain grid and CRS, nodata -9999:\n"
      "                      deposit_thickness.tif and, when the run has them,\n"
      "                      max_depth.tif, max_speed.tif, max_pressure.tif,\n"
      "                      arrival_time.tif (2D: deposit_profile.tsv)\n"
      "  --outline FILE      the deposit outline (.geojson, .json or .gpkg) in the\n"
      "                      run's CRS (2D: the deposit's stretches of the profile)\n"
      "  --plots DIR         PNG pictures through gnuplot (on PATH): deposit.png,\n"
      "                      motion.png, energy.png, with the TSV tables they plot\n"
      "                      and each one's gnuplot variables (NAME_vars.gp); the\n"
      "                      scripts come from LSPH_PLOT_SCRIPTS if set\n"
      "  --series FILE       the time series as a TSV table: time, kinetic energy,\n"
      "                      max speed, front and rear travel and speed, and the\n"
      "                      mean speed sqrt(2 KE / M)\n"
      "  --observed POLYGON  an observed deposit (any OGR vector with a CRS,\n"
      "                      reprojected): CSI (IoU on the grid), missed and false\n"
      "                      area, run-out difference\n"
      "  --min-thickness M   deposit threshold (m; default half the particle spacing)\n"
      "  --alpha M           alpha-shape radius (m; default twice the particle spacing)\n"
      "  --rest-fraction F   at rest once the kinetic energy stays below F times its\n"
      "                      peak (default 0.01); duration_s is that time\n"
      "  -q, --quiet         no warnings or notes on stderr\n"
      "  -h, --help          show this help and exit\n"
      "  -V, --version       show versions and exit\n"
      "\n"
      "Products are written under temporary names and renamed when all are complete;\n"
      "a failure leaves none. Folders are created if missing (not their parents).\n"
      "\n"
      "Exit status: 0 success, 1 a data or run-time error, 2 a usage error.\n"
      "\n"
      "Example:\n"
      "  lsph-dem2bnd dem.tif -s 7.5 | lsph-seed --release src.geojson --thickness 25 \\\n"
      "    --material shuicheng.toml | lsph-run --until-rest -o run.h5\n"
      "  lsph-post run.h5 --json --rasters out/ --outline out/deposit.gpkg --plots out/\n");
}

typedef struct post_args {
  const char *input;
  int json, quiet;
  lsph_post_options opt;
} post_args;

static void parse(int argc, char **argv, post_args *a) {
  enum { OPT_JSON = 256, OPT_AT, OPT_RASTERS, OPT_OUTLINE, OPT_PLOTS, OPT_OBSERVED,
         OPT_MIN_THICKNESS, OPT_ALPHA, OPT_REST, OPT_SERIES };
  static const struct option longopts[] = {
      {"json", no_argument, NULL, OPT_JSON},
      {"at", required_argument, NULL, OPT_AT},
      {"rasters", required_argument, NULL, OPT_RASTERS},
      {"outline", required_argument, NULL, OPT_OUTLINE},
      {"plots", required_argument, NULL, OPT_PLOTS},
      {"series", required_argument, NULL, OPT_SERIES},
      {"observed", required_argument, NULL, OPT_OBSERVED},
      {"min-thickness", required_argument, NULL, OPT_MIN_THICKNESS},
      {"alpha", required_argument, NULL, OPT_ALPHA},
      {"rest-fraction", required_argument, NULL, OPT_REST},
      {"quiet", no_argument, NULL, 'q'},
      {"help", no_argument, NULL, 'h'},
      {"version", no_argument, NULL, 'V'},
      {NULL, 0, NULL, 0}};
  lsph_post_options_init(&a->opt);
  int c;
  static const char shorts[] = ":qhV";
  tool_list_options(argc, argv, longopts, shorts);
  opterr = 0;
  while ((c = getopt_long(argc, argv, shorts, longopts, NULL)) != -1) {
    switch (c) {
      case OPT_JSON: a->json = 1; break;
      case OPT_AT:
        a->opt.at_time = tool_parse_double("--at", optarg);
        if (a->opt.at_time < 0) tool_usage_error("--at: time %s must not be negative", optarg);
        break;
      case OPT_RASTERS: a->opt.rasters_dir = optarg; break;
      case OPT_OUTLINE: a->opt.outline_path = optarg; break;
      case OPT_PLOTS: a->opt.plots_dir = optarg; break;
      case OPT_SERIES: a->opt.series_path = optarg; break;
      case OPT_OBSERVED: a->opt.observed_path = optarg; break;
      case OPT_MIN_THICKNESS:
        a->opt.min_thickness = tool_parse_double("--min-thickness", optarg);
        if (!(a->opt.min_thickness > 0))
          tool_usage_error("--min-thickness: %s must be positive", optarg);
        break;
      case OPT_ALPHA:
        a->opt.alpha_radius = tool_parse_double("--alpha", optarg);
        if (!(a->opt.alpha_radius > 0)) tool_usage_error("--alpha: %s must be positive", optarg);
        break;
      case OPT_REST:
        a->opt.rest_fraction = tool_parse_double("--rest-fraction", optarg);
        if (!(a->opt.rest_fraction > 0 && a->opt.rest_fraction < 1))
          tool_usage_error("--rest-fraction: %s must lie between 0 and 1", optarg);
        break;
      case 'q': a->quiet = 1; break;
      case 'h': usage(); exit(0);
      case 'V': tool_print_version(); exit(0);
      case ':': tool_usage_error("option %s needs a value", argv[optind - 1]);
      default:
        if (optopt)
          tool_usage_error("unknown option -%c", optopt);
        else
          tool_usage_error("unknown option %s", argv[optind - 1]);
    }
  }
  if (optind < argc) a->input = argv[optind++];
  if (optind < argc) tool_usage_error("one run file only (extra argument '%s')", argv[optind]);
}

int main(int argc, char **argv) {
  tool_init("post");
  post_args a = {0};
  parse(argc, argv, &a);
  const char *in = tool_input(a.input);
  lsph_log lg = tool_log(a.quiet);
  lsph_error e = {0};
  lsph_report r;
  tool_plotter plotter;
  if (a.opt.plots_dir) { /* before any work: gnuplot and its scripts */
    int st = tool_plotter_init(&plotter, &e);
    if (st) return tool_report(st, &e);
    a.opt.plot = tool_plotter_draw;
    a.opt.plot_ctx = &plotter;
  }
  int st = lsph_post_run(in, &a.opt, &r, &lg, &e);
  tool_progress_done();
  if (st) return tool_report(st, &e);
  char *text = lsph_report_format(&r, a.json);
  if (!text) {
    lsph_fail(&e, LSPH_ENOMEM, "out of memory");
    return tool_report(LSPH_ENOMEM, &e);
  }
  fputs(text, stdout);
  free(text);
  if (fflush(stdout) || ferror(stdout)) {
    lsph_fail(&e, LSPH_EIO, "stdout: write failed");
    return tool_report(LSPH_EIO, &e);
  }
  return 0;
}
