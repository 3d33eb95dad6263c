/* lsph-case: validation scenes (tank, dam break, incline, granular column
 * collapse, tilted channel, film on a plate, sand flume) written as a seeded pipeline file through the box builder, so
 * that they run through the real file contract and the real lsph-run. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/box.h"
#include "lsph/hydrostatic.h"
#include "lsph/material.h"
#include "lsph/pipefile.h"
#include "tool_common.h"

static void help(void) {
  printf(
      "Usage: lsph-case SCENE [-o OUT] [options]\n"
      "Write a validation scene as a seeded file for lsph-run. SCENE is one of\n"
      "  tank       a column of height --height at rest in a tank --width wide\n"
      "  dam-break  a column --column wide and --height high (2x --column) at the\n"
      "             left wall of a tank --length long (4x --column): Martin & Moyce\n"
      "             1952 (n^2 = 2) by default, Lobovsky et al. 2014 with --column 0.6\n"
      "             --height 0.3 --length 1.61\n"
      "  incline    a block --length x --width x --height on a plate tilted by\n"
      "             --angle degrees (friction boundary)\n"
      "  column     a column L0 = --column wide and --aspect x L0 high at the left\n"
      "             wall of a tank L0 (1 + 3 x aspect) long, 1.5x or more the\n"
      "             run-out of Lube et al. 2005 for aspect >= 0.5 (friction walls;\n"
      "             give the granular material with the options below)\n"
      "  channel    (2D) fluid filling the gap --height between two parallel\n"
      "             friction plates tilted by --angle degrees (0 < angle < 90),\n"
      "             --length long (default 6 x --height), open at both ends; the\n"
      "             plates overhang the fluid by --height at each end; gravity\n"
      "             along the channel g sin(angle) drives a Poiseuille flow\n"
      "  film       (2D) a film of depth --height and length --length (default\n"
      "             12 x --height) on one friction plate tilted by --angle degrees\n"
      "             (0 < angle < 90), free surface above, open at both ends; the\n"
      "             plate overhangs the film by (2 + tan(angle)) x --height at\n"
      "             each end, so that the film lies within the plate's extent\n"
      "             (lsph-run's domain) on steep plates too\n"
      "  flume      (2D) a sand flume after Moriguchi et al. 2009 (the seed paper's\n"
      "             section 3): a block --length x --height (0.6 x 0.25) at rest\n"
      "             against the top wall of a friction plate 2.5 x --length long\n"
      "             tilted by --angle degrees (0 < angle < 90), the door that held\n"
      "             it removed at t = 0; a horizontal friction floor from the foot\n"
      "             of the plate; 0.4 x --length along it a vertical measuring\n"
      "             wall --wall-height high and 6 dp thick, an obstacle boundary\n"
      "             whose force lsph-run records; the floor runs 2 x --length past\n"
      "             it to an end wall 2 x --height high; the top wall (1.5 x\n"
      "             --height high), the measuring and the end walls free slip\n"
      "Options:\n"
      "  -o, --output OUT     file or '-' (stdout, the default when not a terminal)\n"
      "  --dim 2|3            (2)\n"
      "  --dp M               particle spacing (0.05)\n"
      "  --width M, --height M, --length M, --column M, --angle DEG\n"
      "  --aspect A           column height over width, H0/L0 > 0 (2; column)\n"
      "  --wall-height M      height of the measuring wall, > 0 (0.15; flume)\n");
  /* the material's options, a row each of lsph/material_values.h */
  const lsph_material_value *v = lsph_material_values();
  printf(" ");
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++) printf(" --%s %s", v[k].option, v[k].meta);
  printf("\n                       the material (water:");
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++) printf("%s %g", k ? "," : "", v[k].dflt);
  printf(")\n");
  printf(
      "  --layers N           boundary layers of every wall and plate (3)\n"
      "  --no-fluid           write the boundary only (an unseeded file)\n"
      "  --help, --version\n"
      "Example:\n"
      "  lsph-case dam-break --column 0.5 --dp 0.02 | lsph-run --time 1 -o db.h5\n");
}

/* The material's options, a row each of lsph/material_values.h: ids
 * O_VALUE + k, after the n options of fixed. */
enum { O_VALUE = 512 };
static void material_options(struct option *opts, const struct option *fixed, size_t n) {
  memcpy(opts, fixed, n * sizeof *fixed);
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
    opts[n + k] = (struct option){lsph_material_values()[k].option, required_argument, 0,
                                  O_VALUE + (int)k};
  opts[n + LSPH_MATERIAL_NVALUES] = (struct option){0, 0, 0, 0};
}

/* Option ch, when it is a material value's (--density ...), sets it in m. */
static int material_value(int ch, const char *arg, lsph_material *m) {
  if (ch < O_VALUE || ch >= O_VALUE + LSPH_MATERIAL_NVALUES) return 0;
  char name[80];
  snprintf(name, sizeof name, "--%s", lsph_material_values()[ch - O_VALUE].option);
  *lsph_material_at(m, (size_t)(ch - O_VALUE)) = tool_parse_double(name, arg);
  return 1;
}

/* water: the table's defaults */
static lsph_material water(void) {
  lsph_material m;
  lsph_material_defaults(&m);
  snprintf(m.name, sizeof m.name, "water");
  return m;
}

/* Moves the boundary particles [from, b->n) by (dx, 0, dz): the box
 * builders put each piece at the origin. */
static void shift(lsph_boundary *b, size_t from, double dx, double dz) {
  for (size_t i = from; i < b->n; i++) {
    b->x[i] += dx;
    b->z[i] += dz;
  }
}

int main(int argc, char **argv) {
  tool_init("case");
  int dim = 2, no_fluid = 0, layers = 3;
  double dp = 0.05, width = -1, height = -1, length = -1, column = 0.5, angle = 30, aspect = 2;
  double wall_height = 0.15;
  lsph_material m = water();
  const char *out = NULL;
  enum { O_DIM = 256, O_DP, O_W, O_H, O_L, O_COL, O_ANG, O_ASP, O_WH, O_LAY, O_NOF, O_HELP, O_VER };
  static const struct option fixed[] = {
      {"output", required_argument, 0, 'o'}, {"dim", required_argument, 0, O_DIM},
      {"dp", required_argument, 0, O_DP}, {"width", required_argument, 0, O_W},
      {"height", required_argument, 0, O_H}, {"length", required_argument, 0, O_L},
      {"column", required_argument, 0, O_COL}, {"angle", required_argument, 0, O_ANG},
      {"aspect", required_argument, 0, O_ASP}, {"wall-height", required_argument, 0, O_WH},
      {"layers", required_argument, 0, O_LAY}, {"no-fluid", no_argument, 0, O_NOF}, {"help", no_argument, 0, O_HELP},
      {"version", no_argument, 0, O_VER}};
  struct option opts[sizeof fixed / sizeof *fixed + LSPH_MATERIAL_NVALUES + 1];
  material_options(opts, fixed, sizeof fixed / sizeof *fixed);
  int ch;
  static const char shorts[] = "o:";
  tool_list_options(argc, argv, opts, shorts);
  opterr = 0;
  while ((ch = getopt_long(argc, argv, shorts, opts, NULL)) != -1) {
    switch (ch) {
      case 'o': out = optarg; break;
      case O_DIM: dim = (int)tool_parse_long("--dim", optarg);
        if (dim != 2 && dim != 3) tool_usage_error("--dim: must be 2 or 3");
        break;
      case O_DP: dp = tool_parse_double("--dp", optarg); break;
      case O_W: width = tool_parse_double("--width", optarg); break;
      case O_H: height = tool_parse_double("--height", optarg); break;
      case O_L: length = tool_parse_double("--length", optarg); break;
      case O_COL: column = tool_parse_double("--column", optarg); break;
      case O_ANG: angle = tool_parse_double("--angle", optarg); break;
      case O_ASP: aspect = tool_parse_double("--aspect", optarg);
        if (!(aspect > 0)) tool_usage_error("--aspect: must be positive (H0/L0)");
        break;
      case O_WH: wall_height = tool_parse_double("--wall-height", optarg);
        if (!(wall_height > 0)) tool_usage_error("--wall-height: must be positive");
        break;
      case O_LAY: layers = (int)tool_parse_long("--layers", optarg);
        if (layers < 1 || layers > 20) tool_usage_error("--layers: must be 1 to 20");
        break;
      case O_NOF: no_fluid = 1; break;
      case O_HELP: help(); return 0;
      case O_VER: tool_print_version(); return 0;
      default:
        if (material_value(ch, optarg, &m)) break;
        tool_usage_error("unknown or incomplete option '%s'", argv[optind - 1]);
    }
  }
  if (optind >= argc) tool_usage_error("give a scene: tank, dam-break, incline, column, channel, film or flume");
  const char *scene = argv[optind++];
  if (optind < argc) tool_usage_error("unexpected argument '%s'", argv[optind]);
  if (!(dp > 0) || !(column > 0) || !(m.density > 0))
    tool_usage_error("--dp, --column and --density must be positive");
  out = tool_output(out);
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_error e = {0};
  int rc = 0;
  const double g = LSPH_GRAVITY;
  if (!strcmp(scene, "tank")) {
    double W = width > 0 ? width : 1.0, H = height > 0 ? height : 1.0;
    double size[3] = {W, W, 0}, lo[3] = {0, 0, 0}, fs[3] = {W, W, H};
    rc = lsph_box_tank(&b, dim, dp, size, 1.3 * H, layers, LSPH_BND_WALL, 1, &e);
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, 0, m.density, g, 0, &e);
  } else if (!strcmp(scene, "dam-break")) {
    double a = column, W = width > 0 ? width : a;
    double H = height > 0 ? height : 2 * a, L = length > 0 ? length : 4 * a;
    if (!(L > a)) tool_usage_error("--length: the tank (%g m) must be longer than the column (%g m)", L, a);
    double size[3] = {L, W, 0}, lo[3] = {0, 0, 0}, fs[3] = {a, W, H};
    rc = lsph_box_tank(&b, dim, dp, size, fmax(2.6 * a, 1.3 * H), layers, LSPH_BND_WALL, 1, &e);
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, 0, m.density, g, 0, &e);
  } else if (!strcmp(scene, "incline")) {
    double L = length > 0 ? length : 0.5, W = width > 0 ? width : 0.3, H = height > 0 ? height : 0.2;
    rc = lsph_box_plate(&b, dim, dp, 6 * L, W + 10 * dp, layers, angle, LSPH_BND_TERRAIN, 1, &e);
    double lo[3] = {L, 5 * dp, 0}, fs[3] = {L, W, H};
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, angle, m.density, g, 0, &e);
  } else if (!strcmp(scene, "column")) {
    double L0 = column, H0 = aspect * column, W = width > 0 ? width : L0;
    double size[3] = {L0 * (1 + 3 * aspect), W, 0}, lo[3] = {0, 0, 0}, fs[3] = {L0, W, H0};
    rc = lsph_box_tank(&b, dim, dp, size, 1.3 * H0, layers, LSPH_BND_WALL, 1, &e);
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, 0, m.density, g, 0, &e);
  } else if (!strcmp(scene, "channel") || !strcmp(scene, "film")) {
    int film = !strcmp(scene, "film");
    if (dim != 2) tool_usage_error("%s: a 2D scene (--dim 2)", scene);
    if (!(angle > 0 && angle < 90)) tool_usage_error("--angle: must be between 0 and 90 degrees");
    if ((height != -1 && !(height > 0)) || (length != -1 && !(length > 0)))
      tool_usage_error("--height and --length must be positive");
    double H = height > 0 ? height : 0.1, L = length > 0 ? length : (film ? 12 : 6) * H;
    double over = film ? (2 + tan(angle * M_PI / 180)) * H : H;
    double lo[3] = {over, 0, 0}, fs[3] = {L, 0, H};
    rc = lsph_box_plate(&b, dim, dp, L + 2 * over, 0, layers, angle, LSPH_BND_WALL, 1, &e);
    if (!rc && !film) rc = lsph_box_cover(&b, dim, dp, L + 2 * over, 0, H, layers, angle, LSPH_BND_WALL, 1, &e);
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, angle, m.density, g, 0, &e);
  } else if (!strcmp(scene, "flume")) {
    if (dim != 2) tool_usage_error("flume: a 2D scene (--dim 2)");
    if (!(angle > 0 && angle < 90)) tool_usage_error("--angle: must be between 0 and 90 degrees");
    if ((height != -1 && !(height > 0)) || (length != -1 && !(length > 0)))
      tool_usage_error("--height and --length must be positive");
    double L = length > 0 ? length : 0.6, H = height > 0 ? height : 0.25;
    double a = angle * M_PI / 180, slope = 2.5 * L, floor_len = 2.4 * L + 6 * dp;
    double kx = slope * cos(a), kz = -slope * sin(a), wx = kx + 0.4 * L; /* foot, wall face */
    size_t n0 = b.n;
    /* the plate starts 3 dp behind the top wall and the floor 3 dp under
     * the foot of the plate and ends 3 dp behind the end wall: no gaps at
     * the corners */
    rc = lsph_box_plate(&b, dim, dp, slope + 3 * dp, 0, layers, angle, LSPH_BND_WALL, 1, &e);
    if (!rc) shift(&b, n0, -3 * dp * cos(a), 3 * dp * sin(a));
    /* the top wall: a plate turned to face down the slope, standing 1.5 H on it */
    n0 = b.n;
    if (!rc) rc = lsph_box_plate(&b, dim, dp, 1.5 * H, 0, layers, 90 + angle, LSPH_BND_WALL, 0, &e);
    if (!rc) shift(&b, n0, 1.5 * H * sin(a), 1.5 * H * cos(a));
    n0 = b.n;
    if (!rc) rc = lsph_box_plate(&b, dim, dp, floor_len + 6 * dp, 0, layers, 0, LSPH_BND_WALL, 1, &e);
    if (!rc) shift(&b, n0, kx - 3 * dp, kz);
    double wlo[3] = {wx, 0, kz}, whi[3] = {wx + 6 * dp, 0, kz + wall_height};
    if (!rc) rc = lsph_box_solid(&b, dim, dp, wlo, whi, LSPH_BND_OBSTACLE, 0, &e);
    /* the end wall: a plate standing up, facing -x */
    n0 = b.n;
    if (!rc) rc = lsph_box_plate(&b, dim, dp, 2 * H, 0, layers, -90, LSPH_BND_WALL, 0, &e);
    if (!rc) shift(&b, n0, kx + floor_len, kz);
    double lo[3] = {0, 0, 0}, fs[3] = {L, 0, H};
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, angle, m.density, g, 0, &e);
  } else
    tool_usage_error("unknown scene '%s' (tank, dam-break, incline, column, channel, film, flume)",
                     scene);
  if (!rc) rc = lsph_material_validate(&m, "the material given", &e);
  lsph_materials mat = {0};
  lsph_file *file = NULL;
  lsph_meta meta = {dim, "", {0, 0, 0}, dp};
  if (!rc && lsph_materials_add(&mat, &m)) rc = lsph_fail(&e, LSPH_ENOMEM, "out of memory");
  if (!rc) rc = lsph_file_new(&meta, &file, &e);
  if (!rc) rc = lsph_file_write_boundary(file, &b, &e);
  if (!rc && !no_fluid) rc = lsph_file_write_fluid(file, "/fluid", &f, &e);
  if (!rc && !no_fluid) rc = lsph_file_write_materials(file, &mat, &e);
  if (!rc) rc = lsph_file_append_history(file, "lsph-case", argc, argv, &e);
  if (!rc) rc = lsph_file_save(file, out, &e);
  if (file) lsph_file_close(file);
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
  return tool_report(rc, &e);
}
