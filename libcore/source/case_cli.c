/* lsph-case's options (lsph/case_cli.h): one table, from which the
 * getopt_long table, the option list and --help's option lines are made;
 * the material's options are the rows of lsph/material_values.h. */
#include "lsph/case_cli.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/cli.h"
#include "lsph/text.h"

enum {
  O_DIM = 256, O_DP, O_W, O_H, O_L, O_COL, O_ANG, O_ASP, O_WH, O_LAY, O_NOF, O_HELP, O_VER,
  O_VALUE = 512 /* + k: row k of the material table */
};

/* The options before the material's (NBEFORE of them), then after. A row
 * without text (NULL) shares the next row's line. */
#define NBEFORE 10
static const lsph_cli_option fixed[] = {
    {"output", 'o', 1, 'o', "OUT", "file or '-' (stdout, the default when not a terminal)"},
    {"dim", 0, 1, O_DIM, "2|3", "(2)"},
    {"dp", 0, 1, O_DP, "M", "particle spacing (0.05)"},
    {"width", 0, 1, O_W, "M", NULL},
    {"height", 0, 1, O_H, "M", NULL},
    {"length", 0, 1, O_L, "M", NULL},
    {"column", 0, 1, O_COL, "M", NULL},
    {"angle", 0, 1, O_ANG, "DEG", ""},
    {"aspect", 0, 1, O_ASP, "A", "column height over width, H0/L0 > 0 (2; column)"},
    {"wall-height", 0, 1, O_WH, "M", "height of the measuring wall, > 0 (0.15; flume)"},
    {"layers", 0, 1, O_LAY, "N", "boundary layers of every wall and plate (3)"},
    {"no-fluid", 0, 0, O_NOF, "", "write the boundary only (an unseeded file)"},
    {"help", 0, 0, O_HELP, "", NULL},
    {"version", 0, 0, O_VER, "", ""},
};
#define NFIXED (sizeof fixed / sizeof *fixed)
#define NOPTS (NFIXED + LSPH_MATERIAL_NVALUES)

/* every option: the fixed rows, then a row per material value */
static void all_options(lsph_cli_option *o) {
  memcpy(o, fixed, sizeof fixed);
  const lsph_material_value *v = lsph_material_values();
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
    o[NFIXED + k] = (lsph_cli_option){v[k].option, 0, 1, O_VALUE + (int)k, v[k].meta, NULL};
}

static int option(void *ctx, int id, const char *arg, lsph_error *e) {
  lsph_case_cli *c = ctx;
  int rc;
  long n = 0;
  if (id >= O_VALUE && id < O_VALUE + (int)LSPH_MATERIAL_NVALUES) { /* --density, ... */
    size_t k = (size_t)(id - O_VALUE);
    char name[80];
    snprintf(name, sizeof name, "--%s", lsph_material_values()[k].option);
    return lsph_cli_number(name, arg, lsph_material_at(&c->material, k), e);
  }
  switch (id) {
    case 'o': c->output = arg; return LSPH_OK;
    case O_DIM:
      if ((rc = lsph_cli_long("--dim", arg, &n, e))) return rc;
      c->dim = (int)n;
      if (c->dim != 2 && c->dim != 3) return lsph_fail(e, LSPH_EUSAGE, "--dim: must be 2 or 3");
      return LSPH_OK;
    case O_DP: return lsph_cli_number("--dp", arg, &c->dp, e);
    case O_W: return lsph_cli_number("--width", arg, &c->width, e);
    case O_H: return lsph_cli_number("--height", arg, &c->height, e);
    case O_L: return lsph_cli_number("--length", arg, &c->length, e);
    case O_COL: return lsph_cli_number("--column", arg, &c->column, e);
    case O_ANG: return lsph_cli_number("--angle", arg, &c->angle, e);
    case O_ASP:
      if ((rc = lsph_cli_number("--aspect", arg, &c->aspect, e))) return rc;
      if (!(c->aspect > 0)) return lsph_fail(e, LSPH_EUSAGE, "--aspect: must be positive (H0/L0)");
      return LSPH_OK;
    case O_WH:
      if ((rc = lsph_cli_number("--wall-height", arg, &c->wall_height, e))) return rc;
      if (!(c->wall_height > 0)) return lsph_fail(e, LSPH_EUSAGE, "--wall-height: must be positive");
      return LSPH_OK;
    case O_LAY:
      if ((rc = lsph_cli_long("--layers", arg, &n, e))) return rc;
      c->layers = (int)n;
      if (c->layers < 1 || c->layers > 20)
        return lsph_fail(e, LSPH_EUSAGE, "--layers: must be 1 to 20");
      return LSPH_OK;
    case O_NOF: c->no_fluid = 1; return LSPH_OK;
    case O_HELP: c->help = 1; return LSPH_CLI_DONE;
    case O_VER: c->version = 1; return LSPH_CLI_DONE;
    default: return lsph_fail(e, LSPH_EUSAGE, "unknown option"); /* not reached */
  }
}

/* each scene's own rules */
static int scene_checks(const lsph_case_cli *c, lsph_error *e) {
  const char *s = c->scene;
  if (!strcmp(s, "tank") || !strcmp(s, "incline") || !strcmp(s, "column")) return LSPH_OK;
  if (!strcmp(s, "dam-break")) {
    double a = c->column, L = c->length > 0 ? c->length : 4 * a;
    if (!(L > a))
      return lsph_fail(e, LSPH_EUSAGE,
                       "--length: the tank (%g m) must be longer than the column (%g m)", L, a);
    return LSPH_OK;
  }
  if (strcmp(s, "channel") && strcmp(s, "film") && strcmp(s, "flume"))
    return lsph_fail(e, LSPH_EUSAGE,
                     "unknown scene '%s' (tank, dam-break, incline, column, channel, film, flume)",
                     s);
  if (c->dim != 2) return lsph_fail(e, LSPH_EUSAGE, "%s: a 2D scene (--dim 2)", s);
  if (!(c->angle > 0 && c->angle < 90))
    return lsph_fail(e, LSPH_EUSAGE, "--angle: must be between 0 and 90 degrees");
  if ((c->height != -1 && !(c->height > 0)) || (c->length != -1 && !(c->length > 0)))
    return lsph_fail(e, LSPH_EUSAGE, "--height and --length must be positive");
  return LSPH_OK;
}

int lsph_case_cli_parse(int argc, char **argv, lsph_case_cli *c, lsph_error *e) {
  memset(c, 0, sizeof *c);
  c->dim = 2;
  c->layers = 3;
  c->dp = 0.05;
  c->width = c->height = c->length = -1;
  c->column = 0.5;
  c->angle = 30;
  c->aspect = 2;
  c->wall_height = 0.15;
  lsph_material_defaults(&c->material); /* water: the table's defaults */
  snprintf(c->material.name, sizeof c->material.name, "water");
  if (argc == 2 && !strcmp(argv[1], "--list-options")) { /* hidden */
    c->list_options = 1;
    return LSPH_OK;
  }
  lsph_cli_option opts[NOPTS];
  all_options(opts);
  int rc = lsph_cli_options(argc, argv, opts, NOPTS, option, c, e);
  if (rc) return rc == LSPH_CLI_DONE ? LSPH_OK : rc;
  if (optind >= argc)
    return lsph_fail(e, LSPH_EUSAGE,
                     "give a scene: tank, dam-break, incline, column, channel, film or flume");
  c->scene = argv[optind++];
  if (optind < argc) return lsph_fail(e, LSPH_EUSAGE, "unexpected argument '%s'", argv[optind]);
  if (!(c->dp > 0) || !(c->column > 0) || !(c->material.density > 0))
    return lsph_fail(e, LSPH_EUSAGE, "--dp, --column and --density must be positive");
  return scene_checks(c, e);
}

static const char intro[] =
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
    "Options:\n";

static const char outro[] =
    "Example:\n"
    "  lsph-case dam-break --column 0.5 --dp 0.02 | lsph-run --time 1 -o db.h5\n";

#define TEXT_COLUMN 23

char *lsph_case_cli_help(void) {
  lsph_text t = {0};
  const lsph_material_value *v = lsph_material_values();
  lsph_text_printf(&t, "%s", intro);
  lsph_cli_help_lines(&t, fixed, NBEFORE, TEXT_COLUMN, 0);
  /* the material's options, a row each of lsph/material_values.h */
  lsph_text_printf(&t, " ");
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
    lsph_text_printf(&t, " --%s %s", v[k].option, v[k].meta);
  lsph_text_printf(&t, "\n%*sthe material (water:", TEXT_COLUMN, "");
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
    lsph_text_printf(&t, "%s %g", k ? "," : "", v[k].dflt);
  lsph_text_printf(&t, ")\n");
  lsph_cli_help_lines(&t, fixed + NBEFORE, NFIXED - NBEFORE, TEXT_COLUMN, 0);
  lsph_text_printf(&t, "%s", outro);
  return lsph_text_take(&t);
}

char *lsph_case_cli_list(void) {
  lsph_cli_option opts[NOPTS];
  all_options(opts);
  return lsph_cli_list(opts, NOPTS);
}
