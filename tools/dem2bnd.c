/* lsph-dem2bnd: a DEM to boundary particles with normals (the terrain
 * stage). A thin main over lsph_dem2bnd. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/terrain.h"
#include "tool_common.h"

#define MAX_PROFILE_VERTICES 256

static void help(void) {
  printf(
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
      "                     such as GeoTIFF; it is held in memory)\n"
      "  -s, --spacing M    particle spacing dp in metres, measured along the\n"
      "                     surface (required, > 0); volume dp^3 (dp^2 in 2D)\n"
      "  -o, --output OUT   output file, or - for stdout (default when stdout is\n"
      "                     not a terminal)\n"
      "      --layers N     particle layers, the surface one included (default %d:\n"
      "                     fills a support of 2h = 2.6 dp); layer k sits\n"
      "                     (k + 1/2) dp below the surface along the normal\n"
      "      --window XMIN,YMIN,XMAX,YMAX\n"
      "                     keep only this rectangle, in the output CRS (the\n"
      "                     DEM's own if projected, else --t_srs or the UTM zone)\n"
      "      --clip POLYGON keep only the inside of the polygons of any OGR\n"
      "                     vector file (reprojected to the terrain's CRS)\n"
      "      --reach RELEASE  keep only the terrain the release (polygons of an\n"
      "                     OGR file) can reach: below the energy line of\n"
      "                     Scheidegger's H/L for its volume, from its top\n"
      "                     (docs/dem2bnd.md); needs --reach-thickness\n"
      "      --reach-thickness M  the release thickness, for the volume\n"
      "      --reach-margin F the energy line's slope is H/L / F (default 2)\n"
      "      --profile X1,Y1,X2,Y2[,...]\n"
      "                     a 2D boundary along this polyline (output CRS):\n"
      "                     dim 2, x = distance along the line, z = elevation\n"
      "      --s_srs CRS    the DEM's CRS when the file has none (EPSG:n, WKT,\n"
      "                     PROJ); a DEM without a CRS is refused otherwise\n"
      "      --t_srs CRS    reproject to this metric CRS instead\n"
      "      --free-slip    free-slip walls (friction 0) instead of the friction\n"
      "                     boundary\n"
      "      --max-memory GB  refuse when the particles would need more than this\n"
      "                     (default: half the physical memory)\n"
      "  -q, --quiet        no information lines on stderr (warnings stay)\n"
      "  -h, --help         this help\n"
      "  -V, --version      versions of lsph, GDAL, HDF5, Embree, CGAL\n"
      "\n"
      "Exit status: 0 success, 1 bad data or run-time error, 2 usage error.\n"
      "\n"
      "Example:\n"
      "  lsph-dem2bnd dem.tif -s 7.5 | lsph-seed --release src.geojson \\\n"
      "      --thickness 25 --material shuicheng.toml | lsph-run --until-rest \\\n"
      "      -o run.h5 && lsph-post run.h5\n"
      "  lsph-dem2bnd dem.tif -s 5 --profile 1000,2000,1800,2600 -o slope2d.h5\n",
      LSPH_TERRAIN_DEFAULT_LAYERS);
}

int main(int argc, char **argv) {
  tool_init("dem2bnd");
  enum { OPT_LAYERS = 256, OPT_WINDOW, OPT_CLIP, OPT_PROFILE, OPT_SSRS, OPT_TSRS,
         OPT_FREE_SLIP, OPT_MAXMEM, OPT_REACH, OPT_REACH_T, OPT_REACH_M };
  static const struct option longopts[] = {
      {"spacing", required_argument, 0, 's'},
      {"output", required_argument, 0, 'o'},
      {"layers", required_argument, 0, OPT_LAYERS},
      {"window", required_argument, 0, OPT_WINDOW},
      {"clip", required_argument, 0, OPT_CLIP},
      {"reach", required_argument, 0, OPT_REACH},
      {"reach-thickness", required_argument, 0, OPT_REACH_T},
      {"reach-margin", required_argument, 0, OPT_REACH_M},
      {"profile", required_argument, 0, OPT_PROFILE},
      {"s_srs", required_argument, 0, OPT_SSRS},
      {"t_srs", required_argument, 0, OPT_TSRS},
      {"free-slip", no_argument, 0, OPT_FREE_SLIP},
      {"max-memory", required_argument, 0, OPT_MAXMEM},
      {"quiet", no_argument, 0, 'q'},
      {"help", no_argument, 0, 'h'},
      {"version", no_argument, 0, 'V'},
      {0, 0, 0, 0}};
  lsph_dem2bnd_options o;
  memset(&o, 0, sizeof o);
  o.layers = LSPH_TERRAIN_DEFAULT_LAYERS;
  static double profile[2 * MAX_PROFILE_VERTICES];
  const char *out = NULL;
  int have_spacing = 0, quiet = 0, c;
  /* getopt_long permutes argv: keep the command line as typed for the
     file's history */
  char **typed = malloc(((size_t)argc + 1) * sizeof *typed);
  if (!typed) return tool_report(LSPH_ENOMEM, NULL);
  memcpy(typed, argv, ((size_t)argc + 1) * sizeof *typed);
  static const char shorts[] = ":s:o:qhV";
  tool_list_options(argc, argv, longopts, shorts);
  opterr = 0;
  while ((c = getopt_long(argc, argv, shorts, longopts, NULL)) != -1) {
    switch (c) {
      case 's':
        o.spacing = tool_parse_double("--spacing", optarg);
        if (!(o.spacing > 0.0))
          tool_usage_error("--spacing: must be a positive length in metres, not %s",
                           optarg);
        have_spacing = 1;
        break;
      case 'o': out = optarg; break;
      case OPT_LAYERS: {
        long n = tool_parse_long("--layers", optarg);
        if (n < 1 || n > 255) tool_usage_error("--layers: must be 1..255, not %s", optarg);
        o.layers = (int)n;
        break;
      }
      case OPT_WINDOW:
        if (tool_parse_list("--window", optarg, o.window, 4) != 4)
          tool_usage_error("--window: want XMIN,YMIN,XMAX,YMAX, not '%s'", optarg);
        if (!(o.window[2] > o.window[0] && o.window[3] > o.window[1]))
          tool_usage_error("--window: '%s' is empty (want XMIN,YMIN,XMAX,YMAX)",
                           optarg);
        o.has_window = 1;
        break;
      case OPT_CLIP: o.clip = optarg; break;
      case OPT_REACH: o.reach = optarg; break;
      case OPT_REACH_T:
        o.reach_thickness = tool_parse_double("--reach-thickness", optarg);
        if (!(o.reach_thickness > 0.0))
          tool_usage_error("--reach-thickness: must be a positive length, not %s", optarg);
        break;
      case OPT_REACH_M:
        o.reach_margin = tool_parse_double("--reach-margin", optarg);
        if (!(o.reach_margin >= 1.0))
          tool_usage_error("--reach-margin: must be at least 1, not %s", optarg);
        break;
      case OPT_PROFILE: {
        int n = tool_parse_list("--profile", optarg, profile, 2 * MAX_PROFILE_VERTICES);
        if (n < 4 || n % 2)
          tool_usage_error("--profile: want X1,Y1,X2,Y2[,...] (pairs, at least "
                           "two), not '%s'", optarg);
        o.profile = profile;
        o.profile_vertices = (size_t)n / 2;
        break;
      }
      case OPT_SSRS: o.s_srs = optarg; break;
      case OPT_TSRS: o.t_srs = optarg; break;
      case OPT_FREE_SLIP: o.free_slip = 1; break;
      case OPT_MAXMEM: {
        double gb = tool_parse_double("--max-memory", optarg);
        if (!(gb > 0.0)) tool_usage_error("--max-memory: must be positive, not %s", optarg);
        o.max_bytes = gb * 1e9;
        break;
      }
      case 'q': quiet = 1; break;
      case 'h': help(); free(typed); return 0;
      case 'V': tool_print_version(); free(typed); return 0;
      case ':': tool_usage_error("%s: needs a value", argv[optind - 1]);
      default:
        if (optopt && optopt < 256) tool_usage_error("unknown option '-%c'", optopt);
        tool_usage_error("unknown option '%s'", argv[optind - 1]);
    }
  }
  if (optind >= argc) tool_usage_error("no DEM given");
  if (optind + 1 < argc) tool_usage_error("one DEM only, got also '%s'", argv[optind + 1]);
  if (!have_spacing) tool_usage_error("--spacing is required");
  if (o.reach && !(o.reach_thickness > 0))
    tool_usage_error("--reach needs --reach-thickness");
  if (!o.reach && (o.reach_thickness > 0 || o.reach_margin > 0))
    tool_usage_error("--reach-thickness and --reach-margin need --reach");
  if (o.reach && o.profile) tool_usage_error("--reach applies to a 3D terrain, not --profile");
  o.dem = argv[optind];
  o.output = tool_output(out);
  tool_refuse_same_file(o.dem, o.output);
  o.argc = argc;
  o.argv = typed;
  lsph_log lg = tool_log(quiet);
  lsph_error e;
  lsph_error_clear(&e);
  int st = lsph_dem2bnd(&o, &lg, &e);
  tool_progress_done();
  free(typed);
  return tool_report(st, &e);
}
