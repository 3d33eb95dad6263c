/* lsph-seed's options (lsph/seed_cli.h): one table of them, from which the
 * getopt_long table, the option list and --help are made; the material
 * values' options are the rows of lsph/material_values.h. */
#include "lsph/seed_cli.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/cli.h"
#include "lsph/material.h"
#include "lsph/text.h"

enum section { SOURCES, MATERIAL, OPTIONS, NSECTIONS };
enum {
  O_RELEASE = 1000, O_THICKNESS, O_THICKNESS_FIELD, O_MATERIAL_FIELD, O_RASTER, O_FAILURE,
  O_PRE_FAILURE, O_MESH, O_MESH_LOCAL, O_RANGE, O_MATERIAL, O_MATERIAL_NAME, O_NORMAL,
  O_TOLERANCE, O_REPLACE, O_VERSION, O_GRAVITY, O_C0_BETA,
  O_VALUE = 2000 /* + k: row k of the material table */
};

/* An option: long name, short letter (0: none), whether it takes a value,
 * its id, section, the value's name and --help text ('\n' between lines;
 * %K stands for the preset keys). The row with id O_VALUE stands for the
 * material values, one option each. */
typedef struct seed_opt {
  const char *name;
  int letter, arg, id, section;
  const char *meta, *help;
} seed_opt;

static const seed_opt fixed[] = {
    {"release", 0, 1, O_RELEASE, SOURCES, "POLYGON",
     "polygons of any OGR vector format, reprojected to\n"
     "the terrain's CRS; needs --thickness or\n--thickness-field"},
    {"thickness", 0, 1, O_THICKNESS, SOURCES, "M",
     "thickness of the preceding --release or\n"
     "--release-range (before any source: the default)"},
    {"thickness-field", 0, 1, O_THICKNESS_FIELD, SOURCES, "NAME",
     "numeric attribute of each feature giving its\nthickness (m)"},
    {"material-field", 0, 1, O_MATERIAL_FIELD, SOURCES, "NAME",
     "string attribute of each feature naming its\n"
     "material (the name of a --material preset given\nanywhere in the command)"},
    {"thickness-raster", 0, 1, O_RASTER, SOURCES, "R",
     "raster of vertical thickness (m), any GDAL format\nand CRS"},
    {"failure-surface", 0, 1, O_FAILURE, SOURCES, "DEM",
     "the sliding surface below the terrain: the mass is\n"
     "terrain minus DEM where the terrain is above it,\nplaced in columns on the terrain"},
    {"pre-failure", 0, 1, O_PRE_FAILURE, SOURCES, "DEM",
     "the surface before failure, above the terrain (a\n"
     "boundary made from the post-failure DEM): the mass\nis DEM minus terrain where it is above"},
    {"mesh", 0, 1, O_MESH, SOURCES, "FILE",
     "closed surface of the mass (.obj ASCII, .stl ASCII\n"
     "or binary, .ply ASCII), in CRS coordinates"},
    {"mesh-local", 0, 0, O_MESH_LOCAL, SOURCES, "",
     "the preceding mesh is in coordinates relative to\nthe file's origin"},
    {"release-range", 0, 1, O_RANGE, SOURCES, "S1,S2",
     "2D boundary files: the interval of the profile\n(m along it) to fill; needs --thickness"},
    {"material", 0, 1, O_MATERIAL, MATERIAL, "FILE",
     "preset of 'key = value' lines (%K), e.g.\ndata/materials/shuicheng.toml"},
    {NULL, 0, 1, O_VALUE, MATERIAL, NULL, NULL},
    {"material-name", 0, 1, O_MATERIAL_NAME, MATERIAL, "NAME",
     "name of the material (default: the preset's, or\n'custom')"},
    {"output", 'o', 1, 'o', OPTIONS, "OUT", "output file, or '-' for stdout"},
    {"normal-thickness", 0, 0, O_NORMAL, OPTIONS, "",
     "thicknesses (--thickness, rasters) are measured\nalong the terrain normal, not vertically"},
    {"tolerance", 0, 1, O_TOLERANCE, OPTIONS, "PCT",
     "largest difference between each source's seeded\n"
     "and described volume, percent (default 5)"},
    {"replace", 0, 0, O_REPLACE, OPTIONS, "", "seed again a file that already has /fluid"},
    {"gravity", 0, 1, O_GRAVITY, OPTIONS, "G",
     "m/s^2 of the hydrostatic state and of c0 (9.81):\ngive lsph-run's --gravity here too"},
    {"c0-beta", 0, 1, O_C0_BETA, OPTIONS, "B",
     "c0 = B sqrt(g h_max) of the seeded density (10):\ngive lsph-run's --c0-beta here too"},
    {"quiet", 'q', 0, 'q', OPTIONS, "", "no report on stderr (errors still show)"},
    {"help", 'h', 0, 'h', OPTIONS, "", "show this help and exit"},
    {"version", 0, 0, O_VERSION, OPTIONS, "", "show versions and exit"},
};
#define NFIXED (sizeof fixed / sizeof *fixed)
#define NOPTS (NFIXED - 1 + LSPH_MATERIAL_NVALUES)

/* Every option in order, the material values in the place of O_VALUE. */
static size_t all_options(seed_opt *out) {
  const lsph_material_value *v = lsph_material_values();
  size_t n = 0;
  for (size_t i = 0; i < NFIXED; i++) {
    if (fixed[i].id != O_VALUE) {
      out[n++] = fixed[i];
      continue;
    }
    for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
      out[n++] = (seed_opt){v[k].option, 0, 1, O_VALUE + (int)k, MATERIAL, v[k].meta, v[k].help};
  }
  return n;
}

/* The getopt_long tables of all the options. */
static void getopt_tables(const seed_opt *o, struct option *lopts, char *shorts) {
  size_t ns = 0;
  shorts[ns++] = ':'; /* a missing value: ':' */
  for (size_t i = 0; i < NOPTS; i++) {
    lopts[i] = (struct option){o[i].name, o[i].arg ? required_argument : no_argument, NULL,
                               o[i].letter ? o[i].letter : o[i].id};
    if (o[i].letter) {
      shorts[ns++] = (char)o[i].letter;
      if (o[i].arg) shorts[ns++] = ':';
    }
  }
  lopts[NOPTS] = (struct option){0, 0, 0, 0};
  shorts[ns] = 0;
}

/* ---- parsing ---- */

_Static_assert(LSPH_MATERIAL_NVALUES <= 32, "a scope's set holds a bit per material value");

/* The material options given in one scope (before any source, or after one). */
typedef struct material_scope {
  int has_preset;
  lsph_material preset;
  lsph_material over; /* single options */
  unsigned set;       /* bit k: value k given */
  char name[64];
} material_scope;

typedef struct parser {
  lsph_seed_cli *c;
  material_scope *scopes; /* scopes[0] default, scopes[k + 1] source k */
  size_t n, cap;
  double default_thickness;
} parser;

static lsph_source *add_source(parser *p, enum lsph_source_kind kind, const char *path) {
  if (p->n == p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 4;
    lsph_source *s = realloc(p->c->sources, cap * sizeof *s);
    if (s) p->c->sources = s;
    material_scope *sc = realloc(p->scopes, (cap + 1) * sizeof *sc);
    if (sc) p->scopes = sc;
    if (!s || !sc) return NULL;
    p->cap = cap;
  }
  lsph_source *s = &p->c->sources[p->n];
  memset(s, 0, sizeof *s);
  s->kind = kind;
  s->path = path;
  s->thickness = NAN;
  s->material = -1;
  memset(&p->scopes[p->n + 1], 0, sizeof p->scopes[0]);
  p->n++;
  return s;
}

static lsph_source *current(parser *p) { return p->n ? &p->c->sources[p->n - 1] : NULL; }
static material_scope *scope(parser *p) { return &p->scopes[p->n]; }

static int need_kind(parser *p, const char *option, int k1, int k2, const char *after,
                     lsph_error *e) {
  lsph_source *s = current(p);
  if (!s || ((int)s->kind != k1 && (int)s->kind != k2))
    return lsph_fail(e, LSPH_EUSAGE, "%s must follow %s", option, after);
  return LSPH_OK;
}

static int positive(const char *option, const char *text, double *v, lsph_error *e) {
  int rc = lsph_cli_number(option, text, v, e);
  if (!rc && !(*v > 0)) rc = lsph_fail(e, LSPH_EUSAGE, "%s: %s must be positive", option, text);
  return rc;
}

/* the REQUIRED values: a material of options alone gives all of them */
static unsigned required_set(void) {
  unsigned set = 0;
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
    if (lsph_material_values()[k].need == LSPH_MV_REQUIRED) set |= 1u << k;
  return set;
}

/* The material of a scope over the default: the scope's preset (else the
 * default's), then the scope's single options; 1 when it is complete. */
static int resolve(const material_scope *def, const material_scope *sc, lsph_material *m) {
  unsigned set = 0;
  lsph_material_defaults(m);
  snprintf(m->name, sizeof m->name, "custom");
  const material_scope *layers[2] = {def, sc};
  for (int l = 0; l < 2; l++) {
    const material_scope *s = layers[l];
    if (!s) continue;
    if (s->has_preset) {
      *m = s->preset;
      set = ~0u;
    }
    for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
      if (s->set & (1u << k)) *lsph_material_at(m, k) = lsph_material_get(&s->over, k);
    if (s->name[0]) snprintf(m->name, sizeof m->name, "%s", s->name);
    set |= s->set;
  }
  return (set & required_set()) == required_set();
}

/* "--a, --b" of the REQUIRED values not in set; "and" before the last
 * with and_last */
static const char *options_of(unsigned set, int and_last, char *buf, size_t size) {
  const lsph_material_value *v = lsph_material_values();
  size_t k_last = 0;
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
    if (!(set & (1u << k)) && v[k].need == LSPH_MV_REQUIRED) k_last = k;
  buf[0] = '\0';
  for (size_t k = 0, i = 0; k < LSPH_MATERIAL_NVALUES; k++) {
    if ((set & (1u << k)) || v[k].need != LSPH_MV_REQUIRED) continue;
    size_t len = strlen(buf);
    const char *sep = i == 0 ? "" : and_last && k == k_last ? " and " : ", ";
    snprintf(buf + len, size - len, "%s--%s", sep, v[k].option);
    i++;
  }
  return buf;
}

static int source_option(parser *p, int id, const char *arg, lsph_error *e) {
  lsph_source *s = NULL;
  int rc = LSPH_OK;
  switch (id) {
    case O_RELEASE: s = add_source(p, LSPH_SOURCE_POLYGON, arg); break;
    case O_RASTER: s = add_source(p, LSPH_SOURCE_RASTER, arg); break;
    case O_FAILURE: s = add_source(p, LSPH_SOURCE_FAILURE_SURFACE, arg); break;
    case O_PRE_FAILURE: s = add_source(p, LSPH_SOURCE_PRE_FAILURE, arg); break;
    case O_MESH: s = add_source(p, LSPH_SOURCE_MESH, arg); break;
    case O_RANGE: {
      double v[3];
      int n = 0;
      if ((rc = lsph_cli_numbers("--release-range", arg, v, 2, &n, e))) return rc;
      if (n != 2) return lsph_fail(e, LSPH_EUSAGE, "--release-range: '%s' is not S1,S2", arg);
      if (!(v[1] > v[0]))
        return lsph_fail(e, LSPH_EUSAGE, "--release-range: S1 %g must be less than S2 %g", v[0],
                         v[1]);
      s = add_source(p, LSPH_SOURCE_RANGE, NULL);
      if (s) {
        s->range[0] = v[0];
        s->range[1] = v[1];
      }
      break;
    }
    case O_THICKNESS: {
      double t;
      if ((rc = positive("--thickness", arg, &t, e))) return rc;
      if (!p->n) {
        p->default_thickness = t;
        return LSPH_OK;
      }
      rc = need_kind(p, "--thickness", LSPH_SOURCE_POLYGON, LSPH_SOURCE_RANGE,
                     "--release or --release-range", e);
      if (!rc) current(p)->thickness = t;
      return rc;
    }
    case O_THICKNESS_FIELD:
      rc = need_kind(p, "--thickness-field", LSPH_SOURCE_POLYGON, -1, "--release", e);
      if (!rc) current(p)->thickness_field = arg;
      return rc;
    case O_MATERIAL_FIELD:
      rc = need_kind(p, "--material-field", LSPH_SOURCE_POLYGON, -1, "--release", e);
      if (!rc) current(p)->material_field = arg;
      return rc;
    case O_MESH_LOCAL:
      rc = need_kind(p, "--mesh-local", LSPH_SOURCE_MESH, -1, "--mesh", e);
      if (!rc) current(p)->mesh_local = 1;
      return rc;
    default: return -1; /* not a source option */
  }
  return s ? LSPH_OK : lsph_fail(e, LSPH_ENOMEM, "out of memory");
}

static int option(parser *p, int id, const char *arg, lsph_error *e) {
  lsph_seed_cli *c = p->c;
  lsph_seed_options *o = &c->o;
  int rc = source_option(p, id, arg, e);
  if (rc >= 0) return rc;
  if (id >= O_VALUE && id < O_VALUE + LSPH_MATERIAL_NVALUES) { /* --density, ... */
    size_t k = (size_t)(id - O_VALUE);
    char name[80];
    snprintf(name, sizeof name, "--%s", lsph_material_values()[k].option);
    if ((rc = lsph_cli_number(name, arg, lsph_material_at(&scope(p)->over, k), e))) return rc;
    scope(p)->set |= 1u << k;
    return LSPH_OK;
  }
  switch (id) {
    case 'o': c->output = arg; return LSPH_OK;
    case 'q': c->quiet = 1; return LSPH_OK;
    case 'h': c->help = 1; return LSPH_OK;
    case O_VERSION: c->version = 1; return LSPH_OK;
    case O_MATERIAL: {
      material_scope *sc = scope(p);
      if ((rc = lsph_material_read(arg, &sc->preset, e))) return rc;
      sc->has_preset = 1;
      sc->set = 0; /* the preset replaces single options given before it */
      return LSPH_OK;
    }
    case O_MATERIAL_NAME:
      if (!arg[0] || strlen(arg) >= sizeof scope(p)->name)
        return lsph_fail(e, LSPH_EUSAGE, "--material-name: '%s' must have 1 to %zu characters",
                         arg, sizeof scope(p)->name - 1);
      snprintf(scope(p)->name, sizeof scope(p)->name, "%s", arg);
      return LSPH_OK;
    case O_NORMAL: o->normal_thickness = 1; return LSPH_OK;
    case O_TOLERANCE:
      rc = positive("--tolerance", arg, &o->tolerance, e);
      o->tolerance /= 100.0;
      return rc;
    case O_REPLACE: o->replace = 1; return LSPH_OK;
    case O_GRAVITY: return positive("--gravity", arg, &o->gravity, e);
    case O_C0_BETA: return positive("--c0-beta", arg, &o->c0_beta, e);
    default: return lsph_fail(e, LSPH_EUSAGE, "unknown option"); /* not reached */
  }
}

/* each polygon or range needs one way to get its thickness */
static int check_thickness(parser *p, lsph_error *e) {
  for (size_t k = 0; k < p->n; k++) {
    lsph_source *s = &p->c->sources[k];
    if (s->kind != LSPH_SOURCE_POLYGON && s->kind != LSPH_SOURCE_RANGE) continue;
    if (s->thickness_field && !isnan(s->thickness))
      return lsph_fail(e, LSPH_EUSAGE,
                       "--release %s: give --thickness or --thickness-field, not both", s->path);
    if (!s->thickness_field && isnan(s->thickness)) s->thickness = p->default_thickness;
    if (!s->thickness_field && isnan(s->thickness))
      return lsph_fail(e, LSPH_EUSAGE, "%s%s: no thickness (give --thickness M%s)",
                       s->kind == LSPH_SOURCE_POLYGON ? "--release " : "--release-range",
                       s->kind == LSPH_SOURCE_POLYGON ? s->path : "",
                       s->kind == LSPH_SOURCE_POLYGON ? " or --thickness-field NAME" : "");
  }
  return LSPH_OK;
}

/* the materials: the default scope's, then one per source with its own */
static int materials(parser *p, lsph_error *e) {
  lsph_seed_cli *c = p->c;
  char missing[256];
  c->materials = calloc(p->n + 1, sizeof *c->materials);
  if (!c->materials) return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  size_t nm = 0;
  long def = -1;
  if (resolve(NULL, &p->scopes[0], &c->materials[nm])) def = (long)nm++;
  for (size_t k = 0; k < p->n; k++) {
    const material_scope *sc = &p->scopes[k + 1];
    if (!sc->has_preset && !sc->set && !sc->name[0]) {
      c->sources[k].material = def;
      continue;
    }
    if (!resolve(&p->scopes[0], sc, &c->materials[nm]))
      return lsph_fail(e, LSPH_EUSAGE,
                       "source %zu: incomplete material (missing %s; or give --material FILE)",
                       k + 1, options_of(p->scopes[0].set | sc->set, 0, missing, sizeof missing));
    c->sources[k].material = (long)nm++;
  }
  for (size_t k = 0; k < p->n; k++)
    if (c->sources[k].material < 0 && !c->sources[k].material_field) {
      if (p->scopes[0].set)
        return lsph_fail(e, LSPH_EUSAGE,
                         "incomplete material (missing %s; or give --material FILE)",
                         options_of(p->scopes[0].set, 0, missing, sizeof missing));
      return lsph_fail(e, LSPH_EUSAGE, "no material: give --material FILE, or %s",
                       options_of(0, 1, missing, sizeof missing));
    }
  c->o.nmaterials = nm;
  c->o.materials = c->materials;
  return LSPH_OK;
}

static int parse(int argc, char **argv, parser *p, lsph_error *e) {
  lsph_seed_cli *c = p->c;
  seed_opt opts[NOPTS];
  struct option lopts[NOPTS + 1];
  char shorts[2 * NOPTS + 2];
  all_options(opts);
  getopt_tables(opts, lopts, shorts);
  int ch, rc;
  const char *arg;
  opterr = 0;
  optind = 0; /* glibc: start afresh (a second parse in one process) */
  while (!(rc = lsph_cli_next(argc, argv, lopts, shorts, &ch, &arg, e)) && ch) {
    if ((rc = option(p, ch, arg, e))) return rc;
    if (c->help || c->version) return LSPH_OK;
  }
  if (rc) return rc;
  if (optind < argc) c->input = argv[optind++];
  if (optind < argc) return lsph_fail(e, LSPH_EUSAGE, "unexpected argument '%s'", argv[optind]);
  if (!p->n)
    return lsph_fail(e, LSPH_EUSAGE,
                     "no source: give --release, --thickness-raster, --failure-surface, "
                     "--pre-failure, --mesh or --release-range");
  if ((rc = check_thickness(p, e)) || (rc = materials(p, e))) return rc;
  c->o.nsources = p->n;
  c->o.sources = c->sources;
  return LSPH_OK;
}

int lsph_seed_cli_parse(int argc, char **argv, lsph_seed_cli *c, lsph_error *e) {
  memset(c, 0, sizeof *c);
  c->o.tolerance = 0.05;
  if (argc == 2 && !strcmp(argv[1], "--list-options")) { /* hidden */
    c->list_options = 1;
    return LSPH_OK;
  }
  parser p = {c, calloc(1, sizeof(material_scope)), 0, 0, NAN};
  if (!p.scopes) return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  int rc = parse(argc, argv, &p, e);
  free(p.scopes);
  return rc;
}

void lsph_seed_cli_free(lsph_seed_cli *c) {
  free(c->sources);
  free(c->materials);
  c->sources = NULL;
  c->materials = NULL;
  c->o.sources = NULL;
  c->o.materials = NULL;
}

/* ---- --help and the option list ---- */

static const char intro[] =
    "Usage: lsph-seed [IN] [-o OUT] SOURCE... MATERIAL [options]\n"
    "Fill the landslide volume above the terrain of a boundary file (from\n"
    "lsph-dem2bnd) with fluid particles on a regular lattice at the file's\n"
    "spacing, and add /fluid, /materials and /source for lsph-run.\n"
    "\n"
    "IN is a boundary file or '-' (stdin, the default when stdin is not a\n"
    "terminal); OUT is a file or '-' (stdout, the default when stdout is not a\n"
    "terminal).\n";

static const char *const titles[NSECTIONS] = {
    "Sources (repeatable; the options after a source apply to it):",
    "Material (after a source: that source's; before any source: the default for\n"
    "all; single options change one value of the preset they follow):",
    "Options:"};

static const char outro[] =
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
    "Exit status: 0 success, 1 data error, 2 usage error.\n";

#define TEXT_COLUMN 27
#define TEXT_WIDTH 50 /* a line of --help is at most 77 characters */

/* an option's text with %K (the preset keys) and %R (a material value's
 * range) replaced */
static void expand(const seed_opt *o, char *out, size_t size) {
  lsph_text t = {0};
  const lsph_material_value *v = lsph_material_values();
  for (const char *s = o->help; *s; s++) {
    if (*s == '%' && s[1] == 'K') {
      lsph_text_printf(&t, "name");
      for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++) lsph_text_printf(&t, ", %s", v[k].key);
      s++;
    } else if (*s == '%' && s[1] == 'R' && o->id >= O_VALUE) {
      char range[80];
      lsph_material_range((size_t)(o->id - O_VALUE), range, sizeof range);
      lsph_text_printf(&t, "%s", range);
      s++;
    } else {
      lsph_text_printf(&t, "%c", *s);
    }
  }
  snprintf(out, size, "%s", t.s ? t.s : "");
  lsph_text_free(&t);
}

/* text at the text column, its lines broken at '\n' and, greedily, before
 * a word that would pass TEXT_WIDTH */
static void put_wrapped(lsph_text *t, const char *text) {
  size_t col = 0;
  for (const char *s = text; *s;) {
    if (*s == '\n') {
      lsph_text_printf(t, "\n%*s", TEXT_COLUMN, "");
      col = 0;
      s++;
      continue;
    }
    size_t word = strcspn(s, " \n");
    size_t lead = col ? 1 : 0;
    if (col && col + lead + word > TEXT_WIDTH) {
      lsph_text_printf(t, "\n%*s", TEXT_COLUMN, "");
      col = lead = 0;
    }
    lsph_text_printf(t, "%s%.*s", lead ? " " : "", (int)word, s);
    col += lead + word;
    s += word;
    while (*s == ' ') s++;
  }
}

char *lsph_seed_cli_help(void) {
  seed_opt opts[NOPTS];
  all_options(opts);
  lsph_text t = {0};
  lsph_text_printf(&t, "%s", intro);
  for (int g = 0; g < NSECTIONS; g++) {
    int letters = 0;
    for (size_t i = 0; i < NOPTS; i++) letters |= opts[i].section == g && opts[i].letter;
    lsph_text_printf(&t, "\n%s\n", titles[g]);
    for (size_t i = 0; i < NOPTS; i++) {
      const seed_opt *o = &opts[i];
      if (o->section != g) continue;
      char head[128], text[1024];
      if (o->letter) snprintf(head, sizeof head, "-%c, --%s%s%s", o->letter, o->name,
                              o->meta[0] ? " " : "", o->meta);
      else snprintf(head, sizeof head, "%s--%s%s%s", letters ? "    " : "", o->name,
                    o->meta[0] ? " " : "", o->meta);
      lsph_text_printf(&t, "  %-*s", TEXT_COLUMN - 2, head);
      expand(o, text, sizeof text);
      put_wrapped(&t, text);
      lsph_text_printf(&t, "\n");
    }
  }
  lsph_text_printf(&t, "%s", outro);
  return lsph_text_take(&t);
}

char *lsph_seed_cli_list(void) {
  seed_opt opts[NOPTS];
  all_options(opts);
  lsph_text t = {0};
  for (size_t i = 0; i < NOPTS; i++) {
    lsph_text_printf(&t, "--%s\n", opts[i].name);
    if (opts[i].letter) lsph_text_printf(&t, "-%c\n", opts[i].letter);
  }
  return lsph_text_take(&t);
}
