/* lsph-dem2bnd's options (lsph/dem2bnd_cli.h): one table, from which the
 * getopt_long table, the option list and --help's option lines are made. */
#include "lsph/dem2bnd_cli.h"

#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/cli.h"

#define STR_(x) #x
#define STR(x) STR_(x)

enum {
  O_LAYERS = 256, O_WINDOW, O_CLIP, O_PROFILE, O_SSRS, O_TSRS, O_FREE_SLIP, O_MAXMEM, O_REACH,
  O_REACH_T, O_REACH_M
};

static const lsph_cli_option opts[] = {
    {"spacing", 's', 1, 's', "M",
     "particle spacing dp in metres, measured along the\n"
     "surface (required, > 0); volume dp^3 (dp^2 in 2D)"},
    {"output", 'o', 1, 'o', "OUT",
     "output file, or - for stdout (default when stdout is\nnot a terminal)"},
    {"layers", 0, 1, O_LAYERS, "N",
     "particle layers, the surface one included (default " STR(LSPH_TERRAIN_DEFAULT_LAYERS) ":\n"
     "fills a support of 2h = 2.6 dp); layer k sits\n"
     "(k + 1/2) dp below the surface along the normal"},
    {"window", 0, 1, O_WINDOW, "XMIN,YMIN,XMAX,YMAX",
     "\nkeep only this rectangle, in the output CRS (the\n"
     "DEM's own if projected, else --t_srs or the UTM zone)"},
    {"clip", 0, 1, O_CLIP, "POLYGON",
     "keep only the inside of the polygons of any OGR\n"
     "vector file (reprojected to the terrain's CRS)"},
    {"reach", 0, 1, O_REACH, "RELEASE",
     "keep only the terrain the release (polygons of an\n"
     "OGR file) can reach: below the energy line of\n"
     "Scheidegger's H/L for its volume, from its top\n"
     "(docs/dem2bnd.md); needs --reach-thickness"},
    {"reach-thickness", 0, 1, O_REACH_T, "M", "the release thickness, for the volume"},
    {"reach-margin", 0, 1, O_REACH_M, "F", "the energy line's slope is H/L / F (default 2)"},
    {"profile", 0, 1, O_PROFILE, "X1,Y1,X2,Y2[,...]",
     "\na 2D boundary along this polyline (output CRS):\n"
     "dim 2, x = distance along the line, z = elevation"},
    {"s_srs", 0, 1, O_SSRS, "CRS",
     "the DEM's CRS when the file has none (EPSG:n, WKT,\n"
     "PROJ); a DEM without a CRS is refused otherwise"},
    {"t_srs", 0, 1, O_TSRS, "CRS", "reproject to this metric CRS instead"},
    {"free-slip", 0, 0, O_FREE_SLIP, "",
     "free-slip walls (friction 0) instead of the friction\nboundary"},
    {"max-memory", 0, 1, O_MAXMEM, "GB",
     "refuse when the particles would need more than this\n"
     "(default: half the physical memory)"},
    {"quiet", 'q', 0, 'q', "", "no information lines on stderr (warnings stay)"},
    {"help", 'h', 0, 'h', "", "this help"},
    {"version", 'V', 0, 'V', "", "versions of lsph, GDAL, HDF5, Embree, CGAL"},
};
#define NOPTS (sizeof opts / sizeof *opts)

static int positive(const char *option, const char *text, double *v, const char *what,
                    lsph_error *e) {
  int rc = lsph_cli_number(option, text, v, e);
  if (!rc && !(*v > 0.0)) rc = lsph_fail(e, LSPH_EUSAGE, "%s: must be %s, not %s", option, what, text);
  return rc;
}

static int option(void *ctx, int id, const char *arg, lsph_error *e) {
  lsph_dem2bnd_cli *c = ctx;
  lsph_dem2bnd_options *o = &c->o;
  int rc = LSPH_OK, n = 0;
  switch (id) {
    case 's': return positive("--spacing", arg, &o->spacing, "a positive length in metres", e);
    case 'o': o->output = arg; return LSPH_OK;
    case O_LAYERS: {
      long k = 0;
      if ((rc = lsph_cli_long("--layers", arg, &k, e))) return rc;
      if (k < 1 || k > 255) return lsph_fail(e, LSPH_EUSAGE, "--layers: must be 1..255, not %s", arg);
      o->layers = (int)k;
      return LSPH_OK;
    }
    case O_WINDOW:
      if ((rc = lsph_cli_numbers("--window", arg, o->window, 4, &n, e))) return rc;
      if (n != 4)
        return lsph_fail(e, LSPH_EUSAGE, "--window: want XMIN,YMIN,XMAX,YMAX, not '%s'", arg);
      if (!(o->window[2] > o->window[0] && o->window[3] > o->window[1]))
        return lsph_fail(e, LSPH_EUSAGE, "--window: '%s' is empty (want XMIN,YMIN,XMAX,YMAX)",
                         arg);
      o->has_window = 1;
      return LSPH_OK;
    case O_CLIP: o->clip = arg; return LSPH_OK;
    case O_REACH: o->reach = arg; return LSPH_OK;
    case O_REACH_T:
      return positive("--reach-thickness", arg, &o->reach_thickness, "a positive length", e);
    case O_REACH_M:
      if ((rc = lsph_cli_number("--reach-margin", arg, &o->reach_margin, e))) return rc;
      if (!(o->reach_margin >= 1.0))
        return lsph_fail(e, LSPH_EUSAGE, "--reach-margin: must be at least 1, not %s", arg);
      return LSPH_OK;
    case O_PROFILE:
      if ((rc = lsph_cli_numbers("--profile", arg, c->profile, 2 * LSPH_DEM2BND_MAX_PROFILE_VERTICES,
                                 &n, e)))
        return rc;
      if (n < 4 || n % 2)
        return lsph_fail(e, LSPH_EUSAGE,
                         "--profile: want X1,Y1,X2,Y2[,...] (pairs, at least two), not '%s'", arg);
      o->profile = c->profile;
      o->profile_vertices = (size_t)n / 2;
      return LSPH_OK;
    case O_SSRS: o->s_srs = arg; return LSPH_OK;
    case O_TSRS: o->t_srs = arg; return LSPH_OK;
    case O_FREE_SLIP: o->free_slip = 1; return LSPH_OK;
    case O_MAXMEM: {
      double gb = 0;
      if ((rc = positive("--max-memory", arg, &gb, "positive", e))) return rc;
      o->max_bytes = gb * 1e9;
      return LSPH_OK;
    }
    case 'q': c->quiet = 1; return LSPH_OK;
    case 'h': c->help = 1; return LSPH_CLI_DONE;
    case 'V': c->version = 1; return LSPH_CLI_DONE;
    default: return lsph_fail(e, LSPH_EUSAGE, "unknown option"); /* not reached */
  }
}

/* the rules between options, after all were read */
static int cross_checks(const lsph_dem2bnd_options *o, lsph_error *e) {
  if (!(o->spacing > 0)) return lsph_fail(e, LSPH_EUSAGE, "--spacing is required");
  if (o->reach && !(o->reach_thickness > 0))
    return lsph_fail(e, LSPH_EUSAGE, "--reach needs --reach-thickness");
  if (!o->reach && (o->reach_thickness > 0 || o->reach_margin > 0))
    return lsph_fail(e, LSPH_EUSAGE, "--reach-thickness and --reach-margin need --reach");
  if (o->reach && o->profile)
    return lsph_fail(e, LSPH_EUSAGE, "--reach applies to a 3D terrain, not --profile");
  return LSPH_OK;
}

static int parse(int argc, char **args, lsph_dem2bnd_cli *c, lsph_error *e) {
  int rc = lsph_cli_options(argc, args, opts, NOPTS, option, c, e);
  if (rc) return rc == LSPH_CLI_DONE ? LSPH_OK : rc;
  if (optind >= argc) return lsph_fail(e, LSPH_EUSAGE, "no DEM given");
  if (optind + 1 < argc)
    return lsph_fail(e, LSPH_EUSAGE, "one DEM only, got also '%s'", args[optind + 1]);
  c->o.dem = args[optind];
  return cross_checks(&c->o, e);
}

int lsph_dem2bnd_cli_parse(int argc, char **argv, lsph_dem2bnd_cli *c, lsph_error *e) {
  memset(c, 0, sizeof *c);
  c->o.layers = LSPH_TERRAIN_DEFAULT_LAYERS;
  c->o.argc = argc;
  c->o.argv = argv;
  if (argc == 2 && !strcmp(argv[1], "--list-options")) { /* hidden */
    c->list_options = 1;
    return LSPH_OK;
  }
  /* getopt_long permutes what it parses: the file's history keeps argv as typed */
  char **args = malloc(((size_t)argc + 1) * sizeof *args);
  if (!args) return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  memcpy(args, argv, (size_t)argc * sizeof *args);
  args[argc] = NULL;
  int rc = parse(argc, args, c, e);
  free(args);
  return rc;
}

static const char intro[] =
    "Usage: lsph-dem2bnd DEM -s|--spacing M [-o OUT] [--layers N]\n"
    "         [--window XMIN,YMIN,XMAX,YMAX] [--clip POLYGON]\n"
    "         [--reach RELEASE --reach-thickness M [--reach-margin F]]\n"
    "         [--profile X1,Y1,X2,Y2[,...]] [--s_srs CRS] [--t_srs CRS]\n"
    "         [--free-slip] [--max-memory GB] [-q]\n"
    "\n"
    "Lay boundary particles over a terrain: evenly spaced along the surface,\n"
    "with outward unit normals and layers below it for Adami walls. Writes an\n"
    "lsph pipeline file (HDF5) with /boundary and /terrain.\n"
    "\n"
    "  DEM                any raster GDAL reads (GeoTIFF, ESRI ASCII grid, ...);\n"
    "                     nodata cells get no particles (reported). A DEM in\n"
    "                     lon/lat is reprojected to the UTM zone of its centre\n"
    "                     (bilinear, square cells keeping the resolution).\n"
    "                     '-' reads it from stdin (a self-contained format\n"
    "                     such as GeoTIFF; it is held in memory)\n";

static const char outro[] =
    "\n"
    "Exit status: 0 success, 1 bad data or run-time error, 2 usage error.\n"
    "\n"
    "Example:\n"
    "  lsph-dem2bnd dem.tif -s 7.5 | lsph-seed --release src.geojson \\\n"
    "      --thickness 25 --material shuicheng.toml | lsph-run --until-rest \\\n"
    "      -o run.h5 && lsph-post run.h5\n"
    "  lsph-dem2bnd dem.tif -s 5 --profile 1000,2000,1800,2600 -o slope2d.h5\n";

#define TEXT_COLUMN 21

char *lsph_dem2bnd_cli_help(void) {
  return lsph_cli_help(intro, opts, NOPTS, TEXT_COLUMN, 1, outro);
}

char *lsph_dem2bnd_cli_list(void) {
  return lsph_cli_list(opts, NOPTS);
}
