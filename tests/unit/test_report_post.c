/* post on synthetic runs with a known final state (test_report_synthetic.h):
 * run-out, fall height, deposit area and volume exact to the grid and the
 * alpha shape; rasters and outlines read back through GDAL/OGR; the fit to
 * observed polygons (equal, disjoint, in another CRS, with no CRS); bad
 * inputs and unwritable outputs leaving nothing behind.
 *
 * With arguments `--write-run PATH [2d|bare|boundary]` it only writes a
 * synthetic file (for tests/cli/post.sh). */
#include <dirent.h>
#include <gdal.h>
#include <math.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>
#include <cpl_conv.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "lsph/gis_write.h"
#include "lsph/report.h"
#include "test_report_synthetic.h"
#include "test_util.h"

static char path_buf[8][512];
static const char *tmp(int slot, const char *name) {
  snprintf(path_buf[slot], sizeof path_buf[slot], "%s/%s", test_tmpdir(), name);
  return path_buf[slot];
}

static size_t count_entries(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return 0;
  size_t n = 0;
  struct dirent *de;
  while ((de = readdir(d)))
    if (strcmp(de->d_name, ".") && strcmp(de->d_name, "..")) n++;
  closedir(d);
  return n;
}

static int exists(const char *p) {
  struct stat sb;
  return stat(p, &sb) == 0;
}

/* A polygon file: the rectangle [x0,x1] x [y0,y1] (EPSG:32632), written in
 * EPSG epsg (0: no CRS), each edge split in 10. */
static void write_rectangle(const char *path, double x0, double y0, double x1, double y1,
                            int epsg) {
  GDALAllRegister();
  OGRSpatialReferenceH utm = OSRNewSpatialReference(NULL), dst = NULL;
  OSRImportFromEPSG(utm, SYN_EPSG);
  OSRSetAxisMappingStrategy(utm, OAMS_TRADITIONAL_GIS_ORDER);
  OGRCoordinateTransformationH ct = NULL;
  if (epsg) {
    dst = OSRNewSpatialReference(NULL);
    OSRImportFromEPSG(dst, epsg);
    OSRSetAxisMappingStrategy(dst, OAMS_TRADITIONAL_GIS_ORDER);
    if (epsg != SYN_EPSG) ct = OCTNewCoordinateTransformation(utm, dst);
  }
  /* GeoJSON always has a CRS (WGS 84 when unsaid): no CRS needs a shapefile */
  const char *drv = strstr(path, ".shp") ? "ESRI Shapefile" : "GeoJSON";
  GDALDatasetH ds = GDALCreate(GDALGetDriverByName(drv), path, 0, 0, 0, GDT_Unknown, NULL);
  OGRLayerH lyr = GDALDatasetCreateLayer(ds, "observed", dst, wkbPolygon, NULL);
  OGRGeometryH ring = OGR_G_CreateGeometry(wkbLinearRing);
  double cx[5] = {x0, x1, x1, x0, x0}, cy[5] = {y0, y0, y1, y1, y0};
  for (int s = 0; s < 4; s++)
    for (int k = 0; k < 10 || (s == 3 && k == 10); k++) {
      double x = cx[s] + (cx[s + 1] - cx[s]) * k / 10.0;
      double y = cy[s] + (cy[s + 1] - cy[s]) * k / 10.0;
      if (ct) OCTTransform(ct, 1, &x, &y, NULL);
      OGR_G_AddPoint_2D(ring, x, y);
    }
  OGRGeometryH poly = OGR_G_CreateGeometry(wkbPolygon);
  OGR_G_AddGeometryDirectly(poly, ring);
  OGRFeatureH ft = OGR_F_Create(OGR_L_GetLayerDefn(lyr));
  OGR_F_SetGeometryDirectly(ft, poly);
  CHECK(OGR_L_CreateFeature(lyr, ft) == OGRERR_NONE, "observed polygon written");
  OGR_F_Destroy(ft);
  GDALClose(ds);
  if (ct) OCTDestroyCoordinateTransformation(ct);
  if (dst) OSRDestroySpatialReference(dst);
  OSRDestroySpatialReference(utm);
}

static int is_utm(const char *wkt) {
  OGRSpatialReferenceH a = OSRNewSpatialReference(NULL), b = OSRNewSpatialReference(NULL);
  OSRImportFromEPSG(a, SYN_EPSG);
  int same = wkt && wkt[0] && OSRSetFromUserInput(b, wkt) == OGRERR_NONE && OSRIsSame(a, b);
  OSRDestroySpatialReference(a);
  OSRDestroySpatialReference(b);
  return same;
}

static void check_final_report(const lsph_report *r) {
  double L = sqrt(49.0 * 49.0 + 3.5 * 3.5), H = 98.25 - 70.5;
  CHECK(!strcmp(r->state, "final"), "state %s", r->state);
  CHECK_CLOSE(r->state_time_s, 10.0, 1e-12, "state time");
  CHECK(r->particles == 160 && r->deposit_particles == 160, "particles %zu %zu",
        r->particles, r->deposit_particles);
  CHECK_CLOSE(r->runout_m, L, 1e-9, "run-out");
  CHECK_CLOSE(r->fall_height_m, H, 1e-9, "fall height");
  CHECK_CLOSE(r->h_over_l, H / L, 1e-12, "H/L");
  CHECK_CLOSE(r->fahrboeschung_deg, atan(H / L) * 180.0 / M_PI, 1e-9, "angle");
  CHECK_CLOSE(r->crown[0], SYN_ORIGIN_X + 10.5, 1e-6, "crown x");
  CHECK_CLOSE(r->crown[1], SYN_ORIGIN_Y + 24.0, 1e-6, "crown y (centre of the top row)");
  CHECK_CLOSE(r->toe[0], SYN_ORIGIN_X + 59.5, 1e-6, "toe x");
  CHECK_CLOSE(r->toe[2], 70.5, 1e-9, "toe z (lowest of the farthest)");
  CHECK_CLOSE(r->deposit_area_m2, 80.0, 1e-9, "deposit area (20 cells of 4 m^2)");
  CHECK_CLOSE(r->outline_area_m2, 63.0, 1e-9, "alpha-shape area (9 x 7 m)");
  CHECK(r->outline_polygons == 1, "outline polygons %zu", r->outline_polygons);
  CHECK_CLOSE(r->deposit_volume_m3, 160.0, 1e-9, "deposit volume (particles)");
  CHECK_CLOSE(r->deposit_volume_grid_m3, 160.0, 1e-9, "deposit volume (grid)");
  CHECK_CLOSE(r->max_thickness_m, 2.0, 1e-12, "max thickness");
  CHECK_CLOSE(r->thin_volume_m3, 0.0, 1e-12, "thin volume");
  CHECK_CLOSE(r->off_grid_volume_m3, 0.0, 1e-12, "off-grid volume");
  CHECK_CLOSE(r->source_volume_m3, 160.0, 1e-9, "source volume");
  CHECK_CLOSE(r->mass_balance, 0.0, 1e-15, "mass balance");
  CHECK_CLOSE(r->max_speed_m_s, 12.5, 1e-9, "max speed");
  CHECK_CLOSE(r->duration_s, 5.0, 1e-9, "duration (energy below 1% of peak)");
  CHECK(!strcmp(r->duration_basis, "kinetic-energy"), "basis %s", r->duration_basis);
  CHECK_CLOSE(r->front_travel_m, 49.0, 1e-9, "front travel");
  CHECK_CLOSE(r->rear_travel_m, 36.0, 1e-9, "rear travel");
  CHECK_CLOSE(r->max_front_speed_m_s, 15.0, 1e-12, "max front speed");
  CHECK_CLOSE(r->com_travel_m, 42.5, 1e-9, "centre of mass travel (12 -> 54.5)");
}

static void check_raster(const char *path, double value_at_deposit, int deposit_only) {
  GDALDatasetH ds = GDALOpen(path, GA_ReadOnly);
  CHECK(ds != NULL, "%s opens", path);
  if (!ds) return;
  double gt[6];
  GDALGetGeoTransform(ds, gt);
  double want[6] = {SYN_ORIGIN_X, 2.0, 0.0, SYN_ORIGIN_Y + 60.0, 0.0, -2.0};
  for (int i = 0; i < 6; i++) CHECK_CLOSE(gt[i], want[i], 1e-9, "geotransform");
  CHECK(GDALGetRasterXSize(ds) == 40 && GDALGetRasterYSize(ds) == 30, "size");
  CHECK(is_utm(GDALGetProjectionRef(ds)), "%s has the run's CRS", path);
  GDALRasterBandH b = GDALGetRasterBand(ds, 1);
  int has = 0;
  double nd = GDALGetRasterNoDataValue(b, &has);
  CHECK(has && nd == LSPH_GIS_NODATA, "%s nodata %g", path, nd);
  float v[40 * 30];
  CHECK(GDALRasterIO(b, GF_Read, 0, 0, 40, 30, v, 40, 30, GDT_Float32, 0, 0) == CE_None,
        "read %s", path);
  if (deposit_only) {
    /* deposit: columns 25..29, rows 16..19 */
    CHECK_CLOSE(v[17 * 40 + 27], value_at_deposit, 1e-6, "thickness in the deposit");
    CHECK(v[5 * 40 + 5] == (float)nd, "nodata off the deposit: %g", v[5 * 40 + 5]);
    size_t ndep = 0;
    for (int k = 0; k < 40 * 30; k++) ndep += v[k] != (float)nd;
    CHECK(ndep == 20, "deposit cells in the raster: %zu", ndep);
  } else {
    CHECK(v[3] == (float)nd, "NaN written as nodata");
    CHECK_CLOSE(v[10], 0.10, 1e-6, "maxima value");
  }
  GDALClose(ds);
}

/* A geometry of a GeoJSON outline (WGS 84 lon/lat) taken back to the run's
 * CRS, in place. */
static void to_run_crs(OGRGeometryH g) {
  OGRSpatialReferenceH ll = OSRNewSpatialReference(NULL), utm = OSRNewSpatialReference(NULL);
  OSRImportFromEPSG(ll, 4326);
  OSRImportFromEPSG(utm, SYN_EPSG);
  OSRSetAxisMappingStrategy(ll, OAMS_TRADITIONAL_GIS_ORDER);
  OSRSetAxisMappingStrategy(utm, OAMS_TRADITIONAL_GIS_ORDER);
  OGRCoordinateTransformationH ct = OCTNewCoordinateTransformation(ll, utm);
  CHECK(ct && OGR_G_Transform(g, ct) == OGRERR_NONE, "lon/lat back to the run's CRS");
  if (ct) OCTDestroyCoordinateTransformation(ct);
  OSRDestroySpatialReference(ll);
  OSRDestroySpatialReference(utm);
}

/* RFC 7946 GeoJSON keeps 7 decimals of a degree: a vertex moves by at most
 * 0.5e-7 deg in each of lon and lat, 0.56 cm on the meridian (111.3 km a
 * degree) and 0.45 cm along the parallel at 36 N, so under 0.8 cm in the
 * plane (UTM's scale, 0.9996 by the central meridian where the synthetic run
 * lies, changes that by 0.04%): within 0.01 m of the GeoPackage's exact
 * vertex. The area then moves by at most perimeter x 0.008 m: the
 * synthetic outline's 32 m of perimeter give 0.26 m^2, tolerance 0.3 m^2. */
#define RFC7946_VERTEX_TOL_M 0.01
#define RFC7946_AREA_TOL_M2 0.3

static void check_outline(const char *path, double area) {
  int geojson = strstr(path, ".geojson") != NULL;
  GDALDatasetH ds = GDALOpenEx(path, GDAL_OF_VECTOR, NULL, NULL, NULL);
  CHECK(ds != NULL, "%s opens", path);
  if (!ds) return;
  OGRLayerH lyr = GDALDatasetGetLayer(ds, 0);
  CHECK(OGR_L_GetFeatureCount(lyr, 1) == 1, "one outline feature");
  OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(lyr);
  const char *code = srs ? OSRGetAuthorityCode(srs, NULL) : NULL;
  if (geojson) {
    CHECK(code && !strcmp(code, "4326"), "%s is WGS 84 (RFC 7946): EPSG %s", path,
          code ? code : "none");
    FILE *f = fopen(path, "r");
    char text[8192] = "";
    size_t got = f ? fread(text, 1, sizeof text - 1, f) : 0;
    text[got] = 0;
    if (f) fclose(f);
    CHECK(got > 0 && !strstr(text, "\"crs\""), "%s has no \"crs\" member", path);
  } else {
    char *wkt = NULL;
    if (srs) OSRExportToWkt(srs, &wkt);
    CHECK(wkt && is_utm(wkt), "%s has the run's CRS", path);
    CPLFree(wkt);
    CHECK(code && atoi(code) == SYN_EPSG, "%s names EPSG:%d: %s", path, SYN_EPSG,
          code ? code : "none");
  }
  double vtol = geojson ? RFC7946_VERTEX_TOL_M : 1e-6, atol = geojson ? RFC7946_AREA_TOL_M2 : 1e-6;
  OGRFeatureH ft = OGR_L_GetNextFeature(lyr);
  if (ft) {
    OGRGeometryH g = OGR_G_Clone(OGR_F_GetGeometryRef(ft));
    if (geojson) {
      OGREnvelope ll;
      OGR_G_GetEnvelope(g, &ll);
      /* UTM 32N (9 deg E) at (500050, 4000027): 9.0006 E, 36.145 N */
      CHECK(ll.MinX > 9.0 && ll.MaxX < 9.002 && ll.MinY > 36.14 && ll.MaxY < 36.15,
            "lon/lat %g..%g, %g..%g", ll.MinX, ll.MaxX, ll.MinY, ll.MaxY);
      to_run_crs(g);
    }
    CHECK_CLOSE(OGR_G_Area(g), area, atol, "outline polygon area");
    CHECK_CLOSE(OGR_F_GetFieldAsDouble(ft, OGR_F_GetFieldIndex(ft, "area_m2")), area, 1e-6,
                "area_m2 field");
    OGREnvelope env;
    OGR_G_GetEnvelope(g, &env);
    CHECK_CLOSE(env.MinX, SYN_ORIGIN_X + 50.5, vtol, "outline in CRS coordinates (x)");
    CHECK_CLOSE(env.MaxY, SYN_ORIGIN_Y + 27.5, vtol, "outline in CRS coordinates (y)");
    OGR_G_DestroyGeometry(g);
    OGR_F_Destroy(ft);
  }
  GDALClose(ds);
}

static void test_final(const char *run) {
  lsph_post_options o;
  lsph_post_options_init(&o);
  const char *rasters = tmp(1, "rasters");
  o.rasters_dir = rasters;
  o.outline_path = tmp(2, "outline.geojson");
  lsph_report r;
  lsph_error e = {0};
  int st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == 0, "post: %s", e.msg);
  if (st) return;
  check_final_report(&r);
  char p[600];
  snprintf(p, sizeof p, "%s/deposit_thickness.tif", rasters);
  check_raster(p, 2.0, 1);
  snprintf(p, sizeof p, "%s/max_depth.tif", rasters);
  check_raster(p, 0, 0);
  CHECK(count_entries(rasters) == 5, "five rasters, no temporaries: %zu",
        count_entries(rasters));
  check_outline(o.outline_path, r.outline_area_m2);

  /* the same through GeoPackage */
  o.rasters_dir = NULL;
  o.outline_path = tmp(2, "outline.gpkg");
  st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == 0, "post gpkg: %s", e.msg);
  if (!st) check_outline(o.outline_path, r.outline_area_m2);

  char *json = lsph_report_format(&r, 1), *text = lsph_report_format(&r, 0);
  CHECK(json && strstr(json, "\"runout_m\": 49.12484097"), "json: %s", json ? json : "");
  CHECK(json && strstr(json, "\"deposit_area_m2\": 80,"), "json area");
  CHECK(text && strstr(text, "\ndeposit_volume_m3\t160\tm^3\n"), "text: %s", text ? text : "");
  free(json);
  free(text);
}

static void test_snapshot(const char *run) {
  lsph_post_options o;
  lsph_post_options_init(&o);
  o.at_time = 4.8;
  lsph_report r;
  lsph_error e = {0};
  int st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == 0, "post --at: %s", e.msg);
  CHECK(!strcmp(r.state, "snapshot 000001"), "state %s", r.state);
  CHECK_CLOSE(r.state_time_s, 5.0, 1e-12, "snapshot time");
  CHECK_CLOSE(r.deposit_area_m2, 48.0, 1e-9, "area at t = 5 (x 30..35 -> 3 x 4 cells)");
  CHECK_CLOSE(r.runout_m, sqrt(24.0 * 24.0 + 3.5 * 3.5), 1e-9, "run-out at t = 5");
  CHECK_CLOSE(r.fall_height_m, 5.0, 1e-9, "fall height at t = 5");
  CHECK_CLOSE(r.outline_area_m2, 4.0 * 7.0, 1e-9, "alpha area at t = 5");
}

static void test_observed(const char *run) {
  lsph_post_options o;
  lsph_post_options_init(&o);
  lsph_report r;
  lsph_error e = {0};
  const char *same = tmp(3, "same.geojson"), *far = tmp(4, "far.geojson");
  const char *wgs = tmp(5, "wgs84.geojson"), *nocrs = tmp(6, "nocrs.shp");
  double X = SYN_ORIGIN_X, Y = SYN_ORIGIN_Y;
  write_rectangle(same, X + 50, Y + 20, X + 60, Y + 28, SYN_EPSG);
  write_rectangle(far, X + 0, Y + 0, X + 10, Y + 10, SYN_EPSG);
  write_rectangle(wgs, X + 50, Y + 20, X + 60, Y + 28, 4326);
  write_rectangle(nocrs, X + 50, Y + 20, X + 60, Y + 28, 0);
  o.observed_path = same;
  int st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == 0 && r.observed, "observed: %s", e.msg);
  CHECK_CLOSE(r.csi, 1.0, 1e-12, "CSI of the deposit itself");
  CHECK_CLOSE(r.missed_area_m2 + r.false_area_m2, 0.0, 1e-12, "no misses");
  CHECK_CLOSE(r.observed_area_m2, 80.0, 1e-9, "observed area");
  CHECK_CLOSE(r.observed_runout_m, hypot(49.5, 4.0), 1e-6, "observed run-out (corner)");
  o.observed_path = far;
  st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == 0, "disjoint: %s", e.msg);
  CHECK_CLOSE(r.csi, 0.0, 1e-12, "CSI of a disjoint polygon");
  CHECK_CLOSE(r.missed_area_m2, 25 * 4.0, 1e-9, "missed area (5 x 5 cells)");
  CHECK_CLOSE(r.false_area_m2, 80.0, 1e-9, "false area");
  o.observed_path = wgs;
  st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == 0, "reprojected: %s", e.msg);
  CHECK_CLOSE(r.csi, 1.0, 1e-12, "CSI of the deposit given in lon/lat");
  o.observed_path = nocrs;
  st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st != 0 && strstr(e.msg, "CRS"), "no CRS refused: %s", e.msg);
}

static void test_bad_inputs(void) {
  lsph_post_options o;
  lsph_post_options_init(&o);
  lsph_report r;
  lsph_error e = {0};
  const char *bnd = tmp(3, "boundary.h5"), *bare = tmp(4, "bare.h5");
  CHECK(syn_write_boundary_only(bnd) == 0, "write boundary file");
  CHECK(syn_write_run(bare, 0) == 0, "write bare run");
  int st = lsph_post_run(bnd, &o, &r, NULL, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "boundary.h5: not a run file"), "boundary: %s",
        e.msg);
  st = lsph_post_run(bare, &o, &r, NULL, &e);
  CHECK(st == LSPH_EDATA && strstr(e.msg, "no /run/final"), "no state: %s", e.msg);
  st = lsph_post_run(tmp(5, "missing.h5"), &o, &r, NULL, &e);
  CHECK(st != 0 && strstr(e.msg, "missing.h5"), "missing: %s", e.msg);
}

static void test_unwritable(const char *run) {
  lsph_post_options o;
  lsph_post_options_init(&o);
  lsph_report r;
  lsph_error e = {0};
  /* a folder below a plain file can never be made, even by root */
  const char *fresh = tmp(3, "fresh-rasters");
  o.rasters_dir = fresh;
  o.outline_path = tmp(4, "no-such-dir/outline.geojson");
  int st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == LSPH_EIO && strstr(e.msg, "outline.geojson"), "outline unwritable: %s", e.msg);
  CHECK(!exists(fresh), "the rasters folder made for the run is gone again");
  o.outline_path = NULL;
  o.rasters_dir = tmp(6, "outline.gpkg/rasters");
  st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == LSPH_EIO && strstr(e.msg, "cannot create folder"), "rasters unwritable: %s",
        e.msg);
  o.rasters_dir = NULL;
  o.outline_path = tmp(4, "outline.shp");
  st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == LSPH_EUSAGE, "unknown outline extension: %s", e.msg);
}

static void test_2d(void) {
  const char *run = tmp(3, "run2d.h5");
  CHECK(syn_write_run_2d(run) == 0, "write 2D run");
  lsph_post_options o;
  lsph_post_options_init(&o);
  o.outline_path = tmp(4, "outline2d.geojson");
  lsph_report r;
  lsph_error e = {0};
  int st = lsph_post_run(run, &o, &r, NULL, &e);
  CHECK(st == 0, "2D: %s", e.msg);
  if (st) return;
  CHECK(r.dim == 2, "dim");
  CHECK_CLOSE(r.runout_m, 64.0, 1e-9, "2D run-out");
  CHECK_CLOSE(r.fall_height_m, 50.0 - 29.8, 1e-9, "2D fall height");
  CHECK_CLOSE(r.deposit_area_m2, 10.0, 1e-9, "2D deposit length");
  CHECK_CLOSE(r.outline_area_m2, 10.0, 1e-9, "2D outline length");
  CHECK_CLOSE(r.deposit_volume_m3, 10.0, 1e-9, "2D deposit area (per m)");
  CHECK_CLOSE(r.duration_s, 8.0, 1e-12, "2D duration (solver at rest)");
  CHECK(!strcmp(r.duration_basis, "solver-rest"), "basis %s", r.duration_basis);
  CHECK_CLOSE(r.toe[0], 1000.0 + 0.6 * 69, 1e-9, "toe on the profile's trace (x)");
  CHECK_CLOSE(r.toe[1], 2000.0 + 0.8 * 69, 1e-9, "toe on the profile's trace (y)");
  char *text = lsph_report_format(&r, 0);
  CHECK(text && strstr(text, "\ndeposit_length_m\t10\tm\n"), "2D keys: %s", text ? text : "");
  free(text);
  GDALDatasetH ds = GDALOpenEx(o.outline_path, GDAL_OF_VECTOR, NULL, NULL, NULL);
  CHECK(ds != NULL, "2D outline opens");
  if (ds) {
    OGRFeatureH ft = OGR_L_GetNextFeature(GDALDatasetGetLayer(ds, 0));
    OGRGeometryH g = ft ? OGR_G_Clone(OGR_F_GetGeometryRef(ft)) : NULL;
    if (g) to_run_crs(g); /* RFC 7946: lon/lat; two vertices within 0.01 m each */
    CHECK(g && fabs(OGR_G_Length(g) - 10.0) < 2 * RFC7946_VERTEX_TOL_M, "2D outline length");
    CHECK(ft && fabs(OGR_F_GetFieldAsDouble(ft, OGR_F_GetFieldIndex(ft, "length_m")) - 10.0) <
                    1e-9, "2D outline length_m field");
    if (g) OGR_G_DestroyGeometry(g);
    if (ft) OGR_F_Destroy(ft);
    GDALClose(ds);
  }
}

int main(int argc, char **argv) {
  if (argc >= 3 && !strcmp(argv[1], "--write-run")) {
    const char *kind = argc > 3 ? argv[3] : "full";
    if (!strcmp(kind, "2d")) return syn_write_run_2d(argv[2]) ? 1 : 0;
    if (!strcmp(kind, "bare")) return syn_write_run(argv[2], 0) ? 1 : 0;
    if (!strcmp(kind, "boundary")) return syn_write_boundary_only(argv[2]) ? 1 : 0;
    return syn_write_run(argv[2], 15) ? 1 : 0;
  }
  GDALAllRegister();
  const char *run = tmp(0, "run.h5");
  CHECK(syn_write_run(run, 15) == 0, "write the synthetic run");
  test_final(run);
  test_snapshot(run);
  test_observed(run);
  test_bad_inputs();
  test_unwritable(run);
  test_2d();
  return test_summary("report_post");
}
