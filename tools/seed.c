/* lsph-seed: fill the landslide volume of a boundary file with fluid
 * particles and their material (docs/seed.md). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/material.h"
#include "lsph/seed.h"
#include "tool_common.h"

static void usage(void) {
  printf(
      "Usage: lsph-seed [IN] [-o OUT] SOURCE... MATERIAL [options]\n"
      "Fill the landslide volume above the terrain of a boundary file (from\n"
      "lsph-dem2bnd) with fluid particles on a regular lattice at the file's\n"
      "spacing, and add /fluid, /materials and /source for lsph-run.\n"
      "\n"
      "IN is a boundary file or '-' (stdin, the default when stdin is not a\n"
      "terminal); OUT is a file or '-' (stdout, the default when stdout is not a\n"
      "terminal).\n"
      "\n"
      "Sources (repeatable; the options after a source apply to it):\n"
      "  --release POLYGON        polygons of any OGR vector format, reprojected to\n"
      "                           the terrain's CRS; needs --thickness or\n"
      "                           --thickness-field\n"
      "  --thickness M            thickness of the preceding --release or\n"
      "                           --release-range (before any source: the default)\n"
      "  --thickness-field NAME   numeric attribute of each feature giving its\n"
      "                           thickness (m)\n"
      "  --material-field NAME    string attribute of each feature naming its\n"
      "                           material (the name of a --material preset given\n"
      "                           anywhere in the command)\n"
      "  --thickness-raster R     raster of vertical thickness (m), any GDAL format\n"
      "                           and CRS\n"
      "  --failure-surface DEM    the sliding surface below the terrain: the mass is\n"
      "                           terrain minus DEM where the terrain is above it,\n"
      "                           placed in columns on the terrain\n"
      "  --pre-failure DEM        the surface before failure, above the terrain (a\n"
      "                           boundary made from the post-failure DEM): the mass\n"
      "                           is DEM minus terrain where it is above\n"
      "  --mesh FILE              closed surface of the mass (.obj ASCII, .stl ASCII\n"
      "                           or binary, .ply ASCII), in CRS coordinates\n"
      "  --mesh-local             the preceding mesh is in coordinates relative to\n"
      "                           the file's origin\n"
      "  --release-range S1,S2    2D boundary files: the interval of the profile\n"
      "                           (m along it) to fill; needs --thickness\n"
      "\n"
      "Material (after a source: that source's; before any source: the default for\n"
      "all; single options change one value of the preset they follow):\n"
      "  --material FILE          preset of 'key = value' lines (name, density,\n"
      "                           viscosity, cohesion, friction_angle), e.g.\n"
      "                           data/materials/shuicheng.toml\n"
      "  --density KG_M3          density rho (> 0)\n"
      "  --viscosity PA_S         Bingham viscosity mu_B (>= 0)\n"
      "  --cohesion PA            cohesion c (>= 0)\n"
      "  --friction-angle DEG     friction angle phi, in [0, 90)\n"
      "  --material-name NAME     name of the material (default: the preset's, or\n"
      "                           'custom')\n"
      "\n"
      "Options:\n"
      "  -o, --output OUT         output file, or '-' for stdout\n"
      "      --normal-thickness   thicknesses (--thickness, rasters) are measured\n"
      "                           along the terrain normal, not vertically\n"
      "      --tolerance PCT      largest difference between each source's seeded\n"
      "                           and described volume, percent (default 5)\n"
      "      --replace            seed again a file that already has /fluid\n"
      "      --gravity G          m/s^2 of the hydrostatic state and of c0 (9.81):\n"
      "                           give lsph-run's --gravity here too\n"
      "      --c0-beta B          c0 = B sqrt(g h_max) of the seeded density (10):\n"
      "                           give lsph-run's --c0-beta here too\n"
      "  -q, --quiet              no report on stderr (errors still show)\n"
      "  -h, --help               show this help and exit\n"
      "      --version            show versions and exit\n"
      "\n"
      "The report on stderr gives, for each source, the particle count, the seeded\n"
      "volume (particles x dp^3) and the volume as described (polygon area x\n"
      "thickness, raster integral, DEM difference integral, mesh volume); a\n"
      "difference above the tolerance is an error and nothing is written.\n"
      "\n"
      "Example:\n"
      "  lsph-dem2bnd dem.tif -s 7.5 | lsph-seed --release src.geojson \\\n"
      "      --thickness 25 --material data/materials/shuicheng.toml | \\\n"
      "      lsph-run --until-rest -o run.h5\n"
      "\n"
      "Exit status: 0 success, 1 data error, 2 usage error.\n");
}

enum {
  OPT_RELEASE = 1000, OPT_THICKNESS, OPT_THICKNESS_FIELD, OPT_MATERIAL_FIELD,
  OPT_RASTER, OPT_FAILURE, OPT_PRE_FAILURE, OPT_MESH, OPT_MESH_LOCAL, OPT_RANGE,
  OPT_MATERIAL, OPT_DENSITY, OPT_VISCOSITY, OPT_COHESION, OPT_FRICTION,
  OPT_MATERIAL_NAME, OPT_NORMAL, OPT_TOLERANCE, OPT_REPLACE, OPT_VERSION,
  OPT_GRAVITY, OPT_C0_BETA
};

enum { SET_DENSITY = 1, SET_VISCOSITY = 2, SET_COHESION = 4, SET_FRICTION = 8,
       SET_ALL = 15 };

/* The material options given in one scope (before any source, or after one). */
typedef struct material_scope {
  int has_preset;
  lsph_material preset;
  lsph_material over; /* single options */
  unsigned set;
  char name[64];
} material_scope;

typedef struct seed_cli {
  const char *in, *out;
  lsph_source *sources;
  material_scope *scopes; /* scopes[0] default, scopes[k + 1] source k */
  size_t n, cap;
  double default_thickness;
  int normal, replace, quiet;
  double tolerance, gravity, c0_beta;
} seed_cli;

static lsph_source *add_source(seed_cli *c, enum lsph_source_kind kind, const char *path) {
  if (c->n == c->cap) {
    c->cap = c->cap ? 2 * c->cap : 4;
    c->sources = realloc(c->sources, c->cap * sizeof *c->sources);
    c->scopes = realloc(c->scopes, (c->cap + 1) * sizeof *c->scopes);
    if (!c->sources || !c->scopes) {
      fprintf(stderr, "%s: out of memory\n", tool_program());
      exit(1);
    }
  }
  lsph_source *s = &c->sources[c->n];
  memset(s, 0, sizeof *s);
  s->kind = kind;
  s->path = path;
  s->thickness = NAN;
  s->material = -1;
  memset(&c->scopes[c->n + 1], 0, sizeof c->scopes[0]);
  c->n++;
  return s;
}

static lsph_source *current(seed_cli *c) { return c->n ? &c->sources[c->n - 1] : NULL; }
static material_scope *scope(seed_cli *c) { return &c->scopes[c->n]; }

static void need_kind(seed_cli *c, const char *option, int k1, int k2, const char *after) {
  lsph_source *s = current(c);
  if (!s || ((int)s->kind != k1 && (int)s->kind != k2))
    tool_usage_error("%s must follow %s", option, after);
}

static double positive(const char *option, const char *text) {
  double v = tool_parse_double(option, text);
  if (!(v > 0)) tool_usage_error("%s: %s must be positive", option, text);
  return v;
}

/* The material of a scope over the default: the scope's preset (else the
 * default's), then the scope's single options. */
static int resolve(const material_scope *def, const material_scope *sc, lsph_material *m) {
  unsigned set = 0;
  memset(m, 0, sizeof *m);
  snprintf(m->name, sizeof m->name, "custom");
  const material_scope *layers[2] = {def, sc};
  for (int l = 0; l < 2; l++) {
    const material_scope *s = layers[l];
    if (!s) continue;
    if (s->has_preset) {
      *m = s->preset;
      set = SET_ALL;
    }
    if (s->set & SET_DENSITY) m->density = s->over.density;
    if (s->set & SET_VISCOSITY) m->viscosity = s->over.viscosity;
    if (s->set & SET_COHESION) m->cohesion = s->over.cohesion;
    if (s->set & SET_FRICTION) m->friction_angle_deg = s->over.friction_angle_deg;
    if (s->name[0]) snprintf(m->name, sizeof m->name, "%s", s->name);
    set |= s->set;
  }
  return set == SET_ALL;
}

static const char *missing_fields(unsigned set) {
  static char buf[128];
  buf[0] = '\0';
  const char *names[4] = {"--density", "--viscosity", "--cohesion", "--friction-angle"};
  for (int k = 0; k < 4; k++)
    if (!(set & (1u << k))) {
      if (buf[0]) strcat(buf, ", ");
      strcat(buf, names[k]);
    }
  return buf;
}

int main(int argc, char **argv) {
  tool_init("seed");
  static const struct option longopts[] = {
      {"output", required_argument, NULL, 'o'},
      {"release", required_argument, NULL, OPT_RELEASE},
      {"thickness", required_argument, NULL, OPT_THICKNESS},
      {"thickness-field", required_argument, NULL, OPT_THICKNESS_FIELD},
      {"material-field", required_argument, NULL, OPT_MATERIAL_FIELD},
      {"thickness-raster", required_argument, NULL, OPT_RASTER},
      {"failure-surface", required_argument, NULL, OPT_FAILURE},
      {"pre-failure", required_argument, NULL, OPT_PRE_FAILURE},
      {"mesh", required_argument, NULL, OPT_MESH},
      {"mesh-local", no_argument, NULL, OPT_MESH_LOCAL},
      {"release-range", required_argument, NULL, OPT_RANGE},
      {"material", required_argument, NULL, OPT_MATERIAL},
      {"density", required_argument, NULL, OPT_DENSITY},
      {"viscosity", required_argument, NULL, OPT_VISCOSITY},
      {"cohesion", required_argument, NULL, OPT_COHESION},
      {"friction-angle", required_argument, NULL, OPT_FRICTION},
      {"material-name", required_argument, NULL, OPT_MATERIAL_NAME},
      {"normal-thickness", no_argument, NULL, OPT_NORMAL},
      {"tolerance", required_argument, NULL, OPT_TOLERANCE},
      {"replace", no_argument, NULL, OPT_REPLACE},
      {"gravity", required_argument, NULL, OPT_GRAVITY},
      {"c0-beta", required_argument, NULL, OPT_C0_BETA},
      {"quiet", no_argument, NULL, 'q'},
      {"help", no_argument, NULL, 'h'},
      {"version", no_argument, NULL, OPT_VERSION},
      {NULL, 0, NULL, 0}};
  seed_cli c;
  memset(&c, 0, sizeof c);
  c.default_thickness = NAN;
  c.tolerance = 0.05;
  c.scopes = calloc(1, sizeof *c.scopes);
  lsph_error e;
  lsph_error_clear(&e);
  int opt;
  static const char shorts[] = ":o:qh";
  tool_list_options(argc, argv, longopts, shorts);
  opterr = 0;
  while ((opt = getopt_long(argc, argv, shorts, longopts, NULL)) != -1) {
    lsph_source *s;
    switch (opt) {
      case 'o': c.out = optarg; break;
      case 'q': c.quiet = 1; break;
      case 'h': usage(); return 0;
      case OPT_VERSION: tool_print_version(); return 0;
      case OPT_RELEASE: add_source(&c, LSPH_SOURCE_POLYGON, optarg); break;
      case OPT_RASTER: add_source(&c, LSPH_SOURCE_RASTER, optarg); break;
      case OPT_FAILURE: add_source(&c, LSPH_SOURCE_FAILURE_SURFACE, optarg); break;
      case OPT_PRE_FAILURE: add_source(&c, LSPH_SOURCE_PRE_FAILURE, optarg); break;
      case OPT_MESH: add_source(&c, LSPH_SOURCE_MESH, optarg); break;
      case OPT_RANGE: {
        double v[2];
        if (tool_parse_list("--release-range", optarg, v, 2) != 2)
          tool_usage_error("--release-range: '%s' is not S1,S2", optarg);
        if (!(v[1] > v[0]))
          tool_usage_error("--release-range: S1 %g must be less than S2 %g", v[0], v[1]);
        s = add_source(&c, LSPH_SOURCE_RANGE, NULL);
        s->range[0] = v[0];
        s->range[1] = v[1];
        break;
      }
      case OPT_THICKNESS: {
        double t = positive("--thickness", optarg);
        if (!c.n) {
          c.default_thickness = t;
          break;
        }
        need_kind(&c, "--thickness", LSPH_SOURCE_POLYGON, LSPH_SOURCE_RANGE,
                  "--release or --release-range");
        current(&c)->thickness = t;
        break;
      }
      case OPT_THICKNESS_FIELD:
        need_kind(&c, "--thickness-field", LSPH_SOURCE_POLYGON, -1, "--release");
        current(&c)->thickness_field = optarg;
        break;
      case OPT_MATERIAL_FIELD:
        need_kind(&c, "--material-field", LSPH_SOURCE_POLYGON, -1, "--release");
        current(&c)->material_field = optarg;
        break;
      case OPT_MESH_LOCAL:
        need_kind(&c, "--mesh-local", LSPH_SOURCE_MESH, -1, "--mesh");
        current(&c)->mesh_local = 1;
        break;
      case OPT_MATERIAL: {
        material_scope *sc = scope(&c);
        int st = lsph_material_read(optarg, &sc->preset, &e);
        if (st) return tool_report(st, &e);
        sc->has_preset = 1;
        sc->set = 0; /* the preset replaces single options given before it */
        break;
      }
      case OPT_DENSITY:
        scope(&c)->over.density = tool_parse_double("--density", optarg);
        scope(&c)->set |= SET_DENSITY;
        break;
      case OPT_VISCOSITY:
        scope(&c)->over.viscosity = tool_parse_double("--viscosity", optarg);
        scope(&c)->set |= SET_VISCOSITY;
        break;
      case OPT_COHESION:
        scope(&c)->over.cohesion = tool_parse_double("--cohesion", optarg);
        scope(&c)->set |= SET_COHESION;
        break;
      case OPT_FRICTION:
        scope(&c)->over.friction_angle_deg = tool_parse_double("--friction-angle", optarg);
        scope(&c)->set |= SET_FRICTION;
        break;
      case OPT_MATERIAL_NAME:
        if (!optarg[0] || strlen(optarg) >= sizeof scope(&c)->name)
          tool_usage_error("--material-name: '%s' must have 1 to 63 characters", optarg);
        snprintf(scope(&c)->name, sizeof scope(&c)->name, "%s", optarg);
        break;
      case OPT_NORMAL: c.normal = 1; break;
      case OPT_TOLERANCE: c.tolerance = positive("--tolerance", optarg) / 100.0; break;
      case OPT_REPLACE: c.replace = 1; break;
      case OPT_GRAVITY: c.gravity = positive("--gravity", optarg); break;
      case OPT_C0_BETA: c.c0_beta = positive("--c0-beta", optarg); break;
      case ':': tool_usage_error("option '%s' needs a value", argv[optind - 1]);
      default:
        if (optopt) tool_usage_error("unknown option '-%c'", optopt);
        tool_usage_error("unknown option '%s'", argv[optind - 1]);
    }
  }
  if (optind < argc) c.in = argv[optind++];
  if (optind < argc) tool_usage_error("unexpected argument '%s'", argv[optind]);
  if (!c.n)
    tool_usage_error("no source: give --release, --thickness-raster, --failure-surface, "
                     "--pre-failure, --mesh or --release-range");

  /* thickness: each polygon or range needs one way to get it */
  for (size_t k = 0; k < c.n; k++) {
    lsph_source *s = &c.sources[k];
    if (s->kind != LSPH_SOURCE_POLYGON && s->kind != LSPH_SOURCE_RANGE) continue;
    if (s->thickness_field && !isnan(s->thickness))
      tool_usage_error("--release %s: give --thickness or --thickness-field, not both",
                       s->path);
    if (!s->thickness_field && isnan(s->thickness)) s->thickness = c.default_thickness;
    if (!s->thickness_field && isnan(s->thickness))
      tool_usage_error("%s%s: no thickness (give --thickness M%s)",
                       s->kind == LSPH_SOURCE_POLYGON ? "--release " : "--release-range",
                       s->kind == LSPH_SOURCE_POLYGON ? s->path : "",
                       s->kind == LSPH_SOURCE_POLYGON ? " or --thickness-field NAME" : "");
  }

  /* materials: the default scope, then one per source */
  lsph_material *mats = calloc(c.n + 1, sizeof *mats);
  size_t nm = 0;
  long def = -1;
  if (resolve(NULL, &c.scopes[0], &mats[nm])) def = (long)nm++;
  for (size_t k = 0; k < c.n; k++) {
    const material_scope *sc = &c.scopes[k + 1];
    int own = sc->has_preset || sc->set || sc->name[0];
    if (!own) {
      c.sources[k].material = def;
      continue;
    }
    if (!resolve(&c.scopes[0], sc, &mats[nm]))
      tool_usage_error("source %zu: incomplete material (missing %s; or give --material "
                       "FILE)", k + 1, missing_fields(c.scopes[0].set | sc->set));
    c.sources[k].material = (long)nm++;
  }
  for (size_t k = 0; k < c.n; k++)
    if (c.sources[k].material < 0 && !c.sources[k].material_field) {
      if (c.scopes[0].set)
        tool_usage_error("incomplete material (missing %s; or give --material FILE)",
                         missing_fields(c.scopes[0].set));
      tool_usage_error("no material: give --material FILE, or --density, --viscosity, "
                       "--cohesion and --friction-angle");
    }

  c.in = tool_input(c.in);
  c.out = tool_output(c.out);
  tool_refuse_same_file(c.in, c.out);

  lsph_seed_options o = {c.n,      c.sources, nm,        mats,     c.normal,
                         c.tolerance, c.replace, c.gravity, c.c0_beta};
  lsph_log lg = tool_log(c.quiet);
  lsph_seed_report rep;
  int st = lsph_seed_file(c.in, c.out, &o, "seed", argc, argv, &lg, &rep,
                          &e);
  tool_progress_done();
  free(mats);
  free(c.sources);
  free(c.scopes);
  return tool_report(st, &e);
}
