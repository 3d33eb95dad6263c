/* seed on analytic terrains built in memory: every source kind fills its
 * analytic volume within 1% at a spacing of 1/20 of the source's smallest
 * width, and the particles sit on the lattice, above the terrain, inside
 * the footprint, with mass rho dp^dim and a hydrostatic Tait state. */
#include <math.h>
#include <cpl_conv.h>
#include <ogr_srs_api.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/hydrostatic.h"
#include "lsph/pipefile.h"
#include "lsph/seed.h"
#include "test_util.h"

#define X0 500000.0
#define Y0 4000000.0
#define Z0 100.0

static char *utm_wkt(void) {
  OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
  OSRImportFromEPSG(srs, 32633);
  char *w = NULL, *out;
  OSRExportToWkt(srs, &w);
  out = strdup(w);
  CPLFree(w);
  OSRDestroySpatialReference(srs);
  return out;
}

/* ---- analytic terrains (absolute coordinates) --------------------------- */

static double plane_z(double x, double y, void *u) {
  (void)u;
  return Z0 + 0.3 * (x - X0) + 0.1 * (y - Y0);
}

#define CONE_H 30.0
#define CONE_R 60.0
#define CONE_CX (X0 + 80.0)
#define CONE_CY (Y0 + 80.0)
static double cone_z(double x, double y, void *u) {
  (void)u;
  double r = hypot(x - CONE_CX, y - CONE_CY);
  return Z0 + (r < CONE_R ? CONE_H * (1 - r / CONE_R) : 0.0);
}

typedef double (*terrain_fn)(double x, double y, void *u);

/* A boundary file over [X0, X0 + n*cell] x [Y0, Y0 + n*cell] with the
 * terrain f, origin (X0, Y0, Z0), spacing dp. */
static lsph_file *make_boundary(terrain_fn f, int n, double cell, double dp) {
  lsph_error e;
  lsph_meta meta;
  memset(&meta, 0, sizeof meta);
  meta.dim = 3;
  meta.crs_wkt = utm_wkt();
  meta.origin[0] = X0;
  meta.origin[1] = Y0;
  meta.origin[2] = Z0;
  meta.spacing = dp;
  lsph_file *file = NULL;
  if (lsph_file_new(&meta, &file, &e)) {
    fprintf(stderr, "lsph_file_new: %s\n", e.msg);
    exit(1);
  }
  lsph_grid g;
  lsph_grid_alloc(&g, n, n);
  double gt[6] = {X0, cell, 0, Y0 + n * cell, 0, -cell};
  memcpy(g.gt, gt, sizeof gt);
  free(g.crs_wkt);
  g.crs_wkt = strdup(meta.crs_wkt);
  for (int r = 0; r < n; r++)
    for (int c = 0; c < n; c++)
      g.z[(size_t)r * n + c] = f(X0 + (c + 0.5) * cell, gt[3] - (r + 0.5) * cell, NULL);
  lsph_boundary b;
  lsph_boundary_alloc(&b, 1);
  b.nz[0] = 1;
  b.volume[0] = dp * dp * dp;
  int st = lsph_file_write_grid(file, "/terrain/elevation", &g, "m", "elevation", &e);
  if (!st) st = lsph_file_write_boundary(file, &b, &e);
  if (st) {
    fprintf(stderr, "make_boundary: %s\n", e.msg);
    exit(1);
  }
  lsph_boundary_free(&b);
  lsph_grid_free(&g);
  lsph_meta_free(&meta);
  return file;
}

static const lsph_material granular = {"granular", 2000, 50, 1000, 30, 0, 0.05};

static lsph_seed_options options_for(const lsph_source *s) {
  lsph_seed_options o;
  memset(&o, 0, sizeof o);
  o.nsources = 1;
  o.sources = s;
  o.nmaterials = 1;
  o.materials = &granular;
  o.tolerance = 0.05;
  return o;
}

static lsph_source source(enum lsph_source_kind k, const char *path) {
  lsph_source s;
  memset(&s, 0, sizeof s);
  s.kind = k;
  s.path = path;
  s.thickness = NAN;
  s.material = 0;
  return s;
}

/* Checks shared by every case: lattice, terrain clearance, mass, state. */
typedef int (*inside_fn)(double x, double y, void *u);

static void check_fluid(lsph_file *f, const char *what, double dp, inside_fn inside,
                        void *u, double analytic) {
  lsph_error e;
  lsph_fluid fl;
  lsph_grid elev;
  if (lsph_file_read_grid(f, "/terrain/elevation", &elev, &e)) {
    CHECK(0, "%s: reading the terrain: %s", what, e.msg);
    return;
  }
  if (lsph_file_read_fluid(f, "/fluid", &fl, &e)) {
    CHECK(0, "%s: reading /fluid: %s", what, e.msg);
    return;
  }
  double cell = dp * dp * dp, vol = fl.n * cell;
  CHECK(fabs(vol - analytic) <= 0.01 * analytic, "%s: seeded %g vs analytic %g (%.3f%%)",
        what, vol, analytic, 100 * (vol - analytic) / analytic);
  printf("%s: %zu particles, seeded %.6g, analytic %.6g (%+.3f%%)\n", what, fl.n, vol,
         analytic, 100 * (vol - analytic) / analytic);
  double mass = 0, h_max = 0;
  size_t below = 0, outside = 0, off_lattice = 0, bad_state = 0;
  double c0 = 0;
  lsph_file_get_attr_f64(f, "/source", "c0", 1, &c0, &e);
  lsph_file_get_attr_f64(f, "/source", "h_max", 1, &h_max, &e);
  double thick_max = 0;
  lsph_file_get_attr_f64(f, "/source", "thickness_max", 1, &thick_max, &e);
  for (size_t i = 0; i < fl.n; i++) {
    /* the terrain as the boundary file holds it (bilinear between cells) */
    double zt = lsph_grid_sample(&elev, fl.x[i] + X0, fl.y[i] + Y0) - Z0;
    if (fl.z[i] < zt + 0.5 * dp - 1e-9) below++;
    if (inside && !inside(fl.x[i] + X0, fl.y[i] + Y0, u)) outside++;
    double fx = fl.x[i] / dp - 0.5, fy = fl.y[i] / dp - 0.5;
    if (fabs(fx - round(fx)) > 1e-9 || fabs(fy - round(fy)) > 1e-9) off_lattice++;
    mass += fl.m[i];
    if (fl.m[i] != granular.density * cell || fl.material[i] != 0) bad_state++;
    if (fl.vx[i] != 0 || fl.vy[i] != 0 || fl.vz[i] != 0) bad_state++;
    /* hydrostatic pressure (a multiple of rho0 g dp/2) and Tait density */
    double depth = fl.p[i] / (granular.density * LSPH_GRAVITY);
    double half = depth / (0.5 * dp);
    if (!(fl.p[i] > 0) || fabs(half - round(half)) > 1e-6 || depth > h_max) bad_state++;
    if (depth > thick_max) bad_state++;
    double rho = granular.density *
                 pow(1 + 7 * fl.p[i] / (granular.density * c0 * c0), 1.0 / 7);
    if (fabs(fl.rho[i] - rho) > 1e-9 * rho || fl.rho[i] < granular.density) bad_state++;
  }
  CHECK(below == 0, "%s: %zu particles below terrain + dp/2", what, below);
  CHECK(outside == 0, "%s: %zu particles outside the footprint", what, outside);
  CHECK(off_lattice == 0, "%s: %zu particles off the lattice", what, off_lattice);
  CHECK(bad_state == 0, "%s: %zu particles with a wrong state", what, bad_state);
  CHECK_CLOSE(mass, granular.density * vol, 1e-9 * mass, "mass = rho V");
  CHECK_CLOSE(c0, 10 * sqrt(LSPH_GRAVITY * h_max), 1e-9 * c0, "c0 = 10 sqrt(g h_max)");
  double sv = 0, dv = 0;
  lsph_file_get_attr_f64(f, "/source", "seeded_volume", 1, &sv, &e);
  lsph_file_get_attr_f64(f, "/source", "described_volume", 1, &dv, &e);
  CHECK_CLOSE(sv, vol, 1e-9 * vol, "/source seeded_volume");
  CHECK(fabs(dv - analytic) <= 0.01 * analytic, "%s: described %g vs analytic %g", what,
        dv, analytic);
  /* vertical spacing exact within each column: sort-free check on pairs of
   * the same plan point */
  size_t bad_gap = 0;
  for (size_t i = 1; i < fl.n; i++)
    if (fl.x[i] == fl.x[i - 1] && fl.y[i] == fl.y[i - 1] &&
        fabs(fl.z[i] - fl.z[i - 1] - dp) > 1e-9)
      bad_gap++;
  CHECK(bad_gap == 0, "%s: %zu vertical gaps differ from dp", what, bad_gap);
  lsph_fluid_free(&fl);
  lsph_grid_free(&elev);
}

/* ---- polygon + thickness on the tilted plane ---------------------------- */

typedef struct square {
  double cx, cy, half, angle;
} square;

static void square_corner(const square *s, int k, double *x, double *y) {
  static const double u[4] = {-1, 1, 1, -1}, v[4] = {-1, -1, 1, 1};
  double c = cos(s->angle), sn = sin(s->angle);
  *x = s->cx + s->half * (u[k] * c - v[k] * sn);
  *y = s->cy + s->half * (u[k] * sn + v[k] * c);
}

static int in_square(double x, double y, void *u) {
  const square *s = u;
  double c = cos(s->angle), sn = sin(s->angle);
  double a = (x - s->cx) * c + (y - s->cy) * sn, b = -(x - s->cx) * sn + (y - s->cy) * c;
  return fabs(a) <= s->half + 1e-9 && fabs(b) <= s->half + 1e-9;
}

static void write_square_geojson(const char *path, const square *s) {
  FILE *fp = fopen(path, "w");
  fprintf(fp, "{\"type\":\"FeatureCollection\",\"crs\":{\"type\":\"name\",\"properties\":"
              "{\"name\":\"urn:ogc:def:crs:EPSG::32633\"}},\"features\":[{\"type\":"
              "\"Feature\",\"properties\":{},\"geometry\":{\"type\":\"Polygon\","
              "\"coordinates\":[[");
  for (int k = 0; k <= 4; k++) {
    double x, y;
    square_corner(s, k % 4, &x, &y);
    fprintf(fp, "%s[%.9f,%.9f]", k ? "," : "", x, y);
  }
  fprintf(fp, "]]}}]}\n");
  fclose(fp);
}

static void test_polygon(void) {
  /* a 20 m square turned by 27 degrees, 10 m thick: smallest width 10 m */
  const double dp = 0.5, t = 10;
  square sq = {X0 + 50, Y0 + 50, 10, 27 * M_PI / 180};
  char path[512];
  snprintf(path, sizeof path, "%s/square.geojson", test_tmpdir());
  write_square_geojson(path, &sq);
  lsph_file *f = make_boundary(plane_z, 100, 1.0, dp);
  lsph_source s = source(LSPH_SOURCE_POLYGON, path);
  s.thickness = t;
  lsph_seed_options o = options_for(&s);
  lsph_seed_report r;
  lsph_error e;
  int st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == 0, "polygon: %s", e.msg);
  if (!st) check_fluid(f, "polygon on a plane", dp, in_square, &sq, 400 * t);
  CHECK_CLOSE(r.thickness_max, t, 1e-9, "thickest column = thickness");
  CHECK(r.h_max >= t, "h_max %g >= thickness", r.h_max);

  /* seeding again: refused without replace, accepted with it */
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st != 0 && strstr(e.msg, "already seeded"), "second seed refused: %s", e.msg);
  o.replace = 1;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == 0, "replace: %s", e.msg);
  lsph_file_close(f);

  /* thickness along the normal: volume = t x surface area = t x area / cos */
  f = make_boundary(plane_z, 100, 1.0, dp);
  o.replace = 0;
  o.normal_thickness = 1;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == 0, "normal thickness: %s", e.msg);
  double secant = sqrt(1 + 0.3 * 0.3 + 0.1 * 0.1);
  if (!st) check_fluid(f, "normal thickness", dp, in_square, &sq, 400 * t * secant);
  lsph_file_close(f);
}

/* ---- thickness raster on the cone ----------------------------------------- */

#define LOBE_R 20.0
#define LOBE_T 10.0
#define LOBE_CX (X0 + 40.0)
#define LOBE_CY (Y0 + 110.0)
static double lobe_t(double x, double y, void *u) {
  (void)u;
  double r = hypot(x - LOBE_CX, y - LOBE_CY);
  return r < LOBE_R ? LOBE_T * (1 - r / LOBE_R) : 0.0;
}
static int in_lobe(double x, double y, void *u) {
  (void)u;
  return hypot(x - LOBE_CX, y - LOBE_CY) < LOBE_R + 0.5;
}

static void test_raster(void) {
  const double dp = 0.5; /* 1/20 of the 10 m height */
  char path[512];
  snprintf(path, sizeof path, "%s/thickness.tif", test_tmpdir());
  /* on its own grid: 0.25 m cells, offset from the terrain's */
  double gt[6] = {LOBE_CX - 21.1, 0.25, 0, LOBE_CY + 21.3, 0, -0.25};
  CHECK(test_write_dem(path, 170, 172, gt, 32633, lobe_t, NULL) == 0, "write raster");
  lsph_file *f = make_boundary(cone_z, 160, 1.0, dp);
  lsph_source s = source(LSPH_SOURCE_RASTER, path);
  lsph_seed_options o = options_for(&s);
  lsph_seed_report r;
  lsph_error e;
  int st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == 0, "raster: %s", e.msg);
  if (!st)
    check_fluid(f, "thickness raster on a cone", dp, in_lobe, NULL,
                M_PI * LOBE_R * LOBE_R * LOBE_T / 3);
  lsph_file_close(f);
}

/* ---- DEM pair: a plane cutting the cone's top ---------------------------- */

#define CUT 10.0 /* depth of the cap */
static double cut_z(double x, double y, void *u) {
  (void)x, (void)y, (void)u;
  return Z0 + CONE_H - CUT;
}
static double plane_up_z(double x, double y, void *u) { return plane_z(x, y, u) + 5; }
static int in_cap(double x, double y, void *u) {
  (void)u;
  return hypot(x - CONE_CX, y - CONE_CY) < CONE_R * CUT / CONE_H + 0.5;
}

static void test_failure_surface(void) {
  const double dp = 0.5; /* 1/20 of the cap's 10 m height */
  char path[512];
  snprintf(path, sizeof path, "%s/failure.tif", test_tmpdir());
  double gt[6] = {X0, 2.0, 0, Y0 + 160, 0, -2.0};
  CHECK(test_write_dem(path, 80, 80, gt, 32633, cut_z, NULL) == 0, "write failure DEM");
  lsph_file *f = make_boundary(cone_z, 320, 0.5, dp);
  lsph_source s = source(LSPH_SOURCE_FAILURE_SURFACE, path);
  lsph_seed_options o = options_for(&s);
  lsph_seed_report r;
  lsph_error e;
  int st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == 0, "failure surface: %s", e.msg);
  double rc = CONE_R * CUT / CONE_H;
  if (!st)
    check_fluid(f, "failure surface under a cone", dp, in_cap, NULL,
                M_PI * rc * rc * CUT / 3);
  lsph_file_close(f);

  /* the same surface above the terrain everywhere: refused */
  snprintf(path, sizeof path, "%s/above.tif", test_tmpdir());
  CHECK(test_write_dem(path, 80, 80, gt, 32633, plane_up_z, NULL) == 0, "write");
  f = make_boundary(plane_z, 160, 1.0, dp);
  s.path = path;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "nowhere below"), "surface above: %s", e.msg);
  CHECK(!lsph_file_has(f, "/fluid"), "no /fluid after a failure");
  lsph_file_close(f);
}

/* ---- a closed mesh: a turned box floating above the plane --------------- */

typedef struct box {
  double cx, cy, z0, half, height, angle;
} box;

static void write_box_obj(const char *path, const box *b) {
  FILE *fp = fopen(path, "w");
  double c = cos(b->angle), s = sin(b->angle);
  for (int k = 0; k < 8; k++) {
    double u = (k & 1) ? b->half : -b->half, v = (k & 2) ? b->half : -b->half;
    double z = (k & 4) ? b->z0 + b->height : b->z0;
    fprintf(fp, "v %.9f %.9f %.9f\n", b->cx + u * c - v * s, b->cy + u * s + v * c, z);
  }
  /* outward counter-clockwise quads */
  fprintf(fp, "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n");
  fclose(fp);
}

static int in_box(double x, double y, void *u) {
  const box *b = u;
  double c = cos(b->angle), s = sin(b->angle);
  double a = (x - b->cx) * c + (y - b->cy) * s, q = -(x - b->cx) * s + (y - b->cy) * c;
  return fabs(a) <= b->half + 1e-9 && fabs(q) <= b->half + 1e-9;
}

static void test_mesh(void) {
  const double dp = 0.5; /* 1/20 of the 10 m box */
  /* plane under the centre at Z0 + 0.3*50 + 0.1*50 = Z0 + 20; the box's
   * lowest corner is about 4.3 m above the plane there */
  box b = {X0 + 50, Y0 + 50, Z0 + 30, 5, 10, 33 * M_PI / 180};
  char path[512];
  snprintf(path, sizeof path, "%s/box.obj", test_tmpdir());
  write_box_obj(path, &b);
  lsph_file *f = make_boundary(plane_z, 100, 1.0, dp);
  lsph_source s = source(LSPH_SOURCE_MESH, path);
  lsph_seed_options o = options_for(&s);
  lsph_seed_report r;
  lsph_error e;
  int st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == 0, "mesh: %s", e.msg);
  if (!st) check_fluid(f, "mesh box above a plane", dp, in_box, &b, 1000);
  /* the top particle of every column sits dp/2 below the box top */
  lsph_fluid fl;
  if (!st && !lsph_file_read_fluid(f, "/fluid", &fl, &e)) {
    double zmax = -INFINITY, pmin = INFINITY;
    for (size_t i = 0; i < fl.n; i++) {
      if (fl.z[i] > zmax) zmax = fl.z[i];
      if (fl.p[i] < pmin) pmin = fl.p[i];
    }
    CHECK(zmax <= 30 + 10 && zmax > 40 - dp, "top particle z %g", zmax);
    CHECK(pmin > 0 && pmin <= granular.density * LSPH_GRAVITY * dp, "top pressure %g", pmin);
    lsph_fluid_free(&fl);
  }
  lsph_file_close(f);

  /* the box with one face missing: refused as open */
  FILE *fp = fopen(path, "w");
  for (int k = 0; k < 8; k++)
    fprintf(fp, "v %d %d %d\n", k & 1 ? 10 : 0, k & 2 ? 10 : 0, k & 4 ? 60 : 50);
  fprintf(fp, "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\n");
  fclose(fp);
  f = make_boundary(plane_z, 100, 1.0, dp);
  s.mesh_local = 1;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "not closed"), "open mesh: %s", e.msg);
  lsph_file_close(f);
}

/* ---- refusals ------------------------------------------------------------ */

static void test_refusals(void) {
  const double dp = 1.0;
  lsph_seed_report r;
  lsph_error e;
  char path[512];
  /* polygon off the DEM */
  square far = {X0 + 500, Y0 + 500, 10, 0};
  snprintf(path, sizeof path, "%s/far.geojson", test_tmpdir());
  write_square_geojson(path, &far);
  lsph_file *f = make_boundary(plane_z, 100, 1.0, dp);
  lsph_source s = source(LSPH_SOURCE_POLYGON, path);
  s.thickness = 5;
  lsph_seed_options o = options_for(&s);
  int st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "outside the terrain"), "off the DEM: %s", e.msg);
  /* half on it */
  square half = {X0 + 100, Y0 + 50, 10, 0};
  write_square_geojson(path, &half);
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "beyond the terrain"), "half off: %s", e.msg);
  /* a polygon smaller than a few particles: volume check */
  square tiny = {X0 + 50.3, Y0 + 50.3, 0.7, 0.3};
  write_square_geojson(path, &tiny);
  s.thickness = 1.2;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && (strstr(e.msg, "differs") || strstr(e.msg, "no particles")),
        "tiny polygon: %s", e.msg);
  /* negative thickness */
  s.thickness = -1;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st != 0 && strstr(e.msg, "positive"), "negative thickness: %s", e.msg);
  /* bad material */
  lsph_material bad = granular;
  bad.friction_angle_deg = 90;
  o.materials = &bad;
  s.thickness = 5;
  square ok = {X0 + 50, Y0 + 50, 10, 0};
  write_square_geojson(path, &ok);
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "friction angle"), "phi 90: %s", e.msg);
  bad = granular;
  bad.viscosity = -1;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "viscosity"), "negative viscosity: %s", e.msg);
  o.materials = &granular;
  /* two sources on the same ground */
  lsph_source two[2] = {s, s};
  o.sources = two;
  o.nsources = 2;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "overlap"), "overlap: %s", e.msg);
  CHECK(!lsph_file_has(f, "/fluid"), "nothing written after refusals");
  lsph_file_close(f);

  /* not a boundary file */
  lsph_meta meta = {3, "", {0, 0, 0}, 1.0};
  lsph_file_new(&meta, &f, &e);
  o.nsources = 1;
  o.sources = &s;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "/boundary"), "no /boundary: %s", e.msg);
  lsph_file_close(f);
}

/* ---- 2D: a range along a profile ------------------------------------------ */

static lsph_file *make_profile(double dp) {
  lsph_error e;
  lsph_meta meta = {2, "", {X0, Y0, Z0}, dp};
  lsph_file *f;
  lsph_file_new(&meta, &f, &e);
  /* a bent profile: a 30-degree slope for 100 m, then flat for 100 m */
  enum { N = 201 };
  static double s[N], z[N], x[N], y[N];
  for (int k = 0; k < N; k++) {
    s[k] = k;
    z[k] = Z0 + (k < 100 ? (100 - k) * tan(M_PI / 6) : 0);
    x[k] = X0 + s[k] * 0.6;
    y[k] = Y0 + s[k] * 0.8;
  }
  size_t dims[1] = {N};
  lsph_file_write_array(f, "/terrain/profile/s", LSPH_F64, 1, dims, s, "m", "s", &e);
  lsph_file_write_array(f, "/terrain/profile/z", LSPH_F64, 1, dims, z, "m", "z", &e);
  lsph_file_write_array(f, "/terrain/profile/x", LSPH_F64, 1, dims, x, "m", "x", &e);
  lsph_file_write_array(f, "/terrain/profile/y", LSPH_F64, 1, dims, y, "m", "y", &e);
  lsph_boundary b;
  lsph_boundary_alloc(&b, 1);
  lsph_file_write_boundary(f, &b, &e);
  lsph_boundary_free(&b);
  return f;
}

static void test_range(void) {
  const double dp = 0.25; /* 1/20 of the 5 m thickness */
  lsph_file *f = make_profile(dp);
  lsph_source s = source(LSPH_SOURCE_RANGE, NULL);
  s.range[0] = 20.1;
  s.range[1] = 60.3;
  s.thickness = 5;
  lsph_seed_options o = options_for(&s);
  lsph_seed_report r;
  lsph_error e;
  int st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == 0, "range: %s", e.msg);
  lsph_fluid fl;
  if (!st && !lsph_file_read_fluid(f, "/fluid", &fl, &e)) {
    double area = fl.n * dp * dp, want = 40.2 * 5;
    CHECK(fabs(area - want) <= 0.01 * want, "2D area %g vs %g", area, want);
    size_t bad = 0;
    for (size_t i = 0; i < fl.n; i++) {
      double zt = (100 - fl.x[i]) * tan(M_PI / 6);
      if (fl.y[i] != 0 || fl.z[i] < zt + 0.5 * dp - 1e-9 || fl.x[i] < 20.1 ||
          fl.x[i] > 60.3 || fl.m[i] != granular.density * dp * dp)
        bad++;
    }
    CHECK(bad == 0, "2D: %zu particles misplaced", bad);
    lsph_fluid_free(&fl);
  }
  /* along the normal of the 30-degree slope: t x length */
  o.replace = 1;
  o.normal_thickness = 1;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == 0, "range normal: %s", e.msg);
  if (!st && !lsph_file_read_fluid(f, "/fluid", &fl, &e)) {
    double area = fl.n * dp * dp, want = 40.2 / cos(M_PI / 6) * 5;
    CHECK(fabs(area - want) <= 0.01 * want, "2D normal area %g vs %g", area, want);
    lsph_fluid_free(&fl);
  }
  /* off the profile */
  s.range[1] = 260;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "outside the profile"), "range off: %s", e.msg);
  /* a 3D source on a 2D file */
  lsph_source m = source(LSPH_SOURCE_MESH, "x.obj");
  o.sources = &m;
  st = lsph_seed(f, &o, NULL, &r, &e);
  CHECK(st != 0 && strstr(e.msg, "3D"), "mesh on 2D: %s", e.msg);
  lsph_file_close(f);
}

int main(void) {
  test_polygon();
  test_raster();
  test_failure_surface();
  test_mesh();
  test_refusals();
  test_range();
  return test_summary("seed_volume");
}
