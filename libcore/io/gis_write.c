/* GeoTIFF rasters and GeoJSON/GeoPackage vectors through GDAL/OGR. */
#include "lsph/gis_write.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <math.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

static const char *gdal_message(void) {
  const char *m = CPLGetLastErrorMsg();
  return m && m[0] ? m : "GDAL gave no reason";
}

void lsph_gis_temp_path(const char *path, char *buf, size_t len) {
  const char *slash = strrchr(path, '/');
  const char *base = slash ? slash + 1 : path;
  size_t dirlen = (size_t)(base - path);
  const char *dot = strrchr(base, '.');
  if (!dot || dot == base) dot = base + strlen(base);
  snprintf(buf, len, "%.*s.%.*s.tmp%s", (int)dirlen, path, (int)(dot - base), base, dot);
}

const char *lsph_gis_vector_driver(const char *name) {
  const char *dot = strrchr(name, '.');
  if (!dot) return NULL;
  if (!strcasecmp(dot, ".geojson") || !strcasecmp(dot, ".json")) return "GeoJSON";
  if (!strcasecmp(dot, ".gpkg")) return "GPKG";
  return NULL;
}

int lsph_gis_write_geotiff(const char *path, const lsph_grid *g,
                           const char *description, const char *units,
                           lsph_error *e) {
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  int st = LSPH_OK;
  GDALDriverH drv = GDALGetDriverByName("GTiff");
  char *opts[] = {"COMPRESS=DEFLATE", "TILED=YES", NULL};
  GDALDatasetH ds = drv ? GDALCreate(drv, path, g->nx, g->ny, 1, GDT_Float32, opts) : NULL;
  float *row = malloc((size_t)g->nx * sizeof *row);
  if (!ds) {
    st = lsph_fail(e, LSPH_EIO, "%s: cannot create GeoTIFF: %s", path, gdal_message());
    goto done;
  }
  if (!row) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
    goto done;
  }
  GDALSetGeoTransform(ds, (double *)g->gt);
  if (g->crs_wkt && g->crs_wkt[0]) GDALSetProjection(ds, g->crs_wkt);
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  GDALSetRasterNoDataValue(band, LSPH_GIS_NODATA);
  if (description) GDALSetDescription(band, description);
  if (units) GDALSetRasterUnitType(band, units);
  for (int r = 0; r < g->ny && !st; r++) {
    for (int c = 0; c < g->nx; c++) {
      double v = lsph_grid_at(g, c, r);
      row[c] = isfinite(v) ? (float)v : (float)LSPH_GIS_NODATA;
    }
    if (GDALRasterIO(band, GF_Write, 0, r, g->nx, 1, row, g->nx, 1, GDT_Float32, 0, 0) !=
        CE_None)
      st = lsph_fail(e, LSPH_EIO, "%s: write failed: %s", path, gdal_message());
  }
done:
  free(row);
  if (ds) {
    GDALClose(ds);
    if (!st && CPLGetLastErrorType() >= CE_Failure)
      st = lsph_fail(e, LSPH_EIO, "%s: write failed: %s", path, gdal_message());
    if (st) unlink(path);
  }
  CPLPopErrorHandler();
  return st;
}

/* Open a fresh vector dataset with one layer of the given geometry type and
 * fields (area/length first, then the extra ones). */
static int open_layer(const char *path, const char *driver, const char *layer,
                      OGRwkbGeometryType type, const char *crs_wkt,
                      const char *first_field, const lsph_gis_field *fields,
                      int nfields, GDALDatasetH *out_ds, OGRLayerH *out_layer,
                      lsph_error *e) {
  *out_ds = NULL;
  GDALDriverH drv = GDALGetDriverByName(driver);
  if (!drv) return lsph_fail(e, LSPH_EIO, "%s: GDAL has no %s driver", path, driver);
  unlink(path);
  GDALDatasetH ds = GDALCreate(drv, path, 0, 0, 0, GDT_Unknown, NULL);
  if (!ds) return lsph_fail(e, LSPH_EIO, "%s: cannot create: %s", path, gdal_message());
  OGRSpatialReferenceH srs = NULL;
  if (crs_wkt && crs_wkt[0]) {
    srs = OSRNewSpatialReference(NULL);
    if (OSRSetFromUserInput(srs, crs_wkt) != OGRERR_NONE) {
      OSRDestroySpatialReference(srs);
      GDALClose(ds);
      unlink(path);
      return lsph_fail(e, LSPH_EDATA, "%s: the run's CRS is not valid WKT", path);
    }
    OSRSetAxisMappingStrategy(srs, OAMS_TRADITIONAL_GIS_ORDER);
  }
  /* GeoJSON is RFC 7946's: WGS 84 lon/lat, no "crs" member; the driver
     reprojects from srs (7 decimals, ~1 cm) */
  int geojson = !strcmp(driver, "GeoJSON");
  if (geojson && !srs) {
    GDALClose(ds);
    unlink(path);
    return lsph_fail(e, LSPH_EDATA, "%s: the run has no CRS, and GeoJSON (RFC 7946) is "
                     "lon/lat: write a .gpkg", path);
  }
  char *rfc7946[] = {"RFC7946=YES", NULL};
  OGRLayerH lyr = GDALDatasetCreateLayer(ds, layer, srs, type, geojson ? rfc7946 : NULL);
  if (srs) OSRDestroySpatialReference(srs);
  int ok = lyr != NULL;
  for (int i = -1; ok && i < nfields; i++) {
    OGRFieldDefnH fd = OGR_Fld_Create(i < 0 ? first_field : fields[i].name, OFTReal);
    ok = OGR_L_CreateField(lyr, fd, TRUE) == OGRERR_NONE;
    OGR_Fld_Destroy(fd);
  }
  if (!ok) {
    GDALClose(ds);
    unlink(path);
    return lsph_fail(e, LSPH_EIO, "%s: cannot create layer: %s", path, gdal_message());
  }
  *out_ds = ds;
  *out_layer = lyr;
  return LSPH_OK;
}

static int add_feature(OGRLayerH lyr, OGRGeometryH geom, double first,
                       const lsph_gis_field *fields, int nfields) {
  OGRFeatureH ft = OGR_F_Create(OGR_L_GetLayerDefn(lyr));
  OGR_F_SetFieldDouble(ft, 0, first);
  for (int i = 0; i < nfields; i++) OGR_F_SetFieldDouble(ft, i + 1, fields[i].value);
  OGR_F_SetGeometryDirectly(ft, geom);
  int ok = OGR_L_CreateFeature(lyr, ft) == OGRERR_NONE;
  OGR_F_Destroy(ft);
  return ok;
}

static int close_vector(GDALDatasetH ds, const char *path, int st, lsph_error *e) {
  if (!st && CPLGetLastErrorType() >= CE_Failure)
    st = lsph_fail(e, LSPH_EIO, "%s: write failed: %s", path, gdal_message());
  GDALClose(ds);
  if (!st && CPLGetLastErrorType() >= CE_Failure)
    st = lsph_fail(e, LSPH_EIO, "%s: write failed: %s", path, gdal_message());
  if (st) unlink(path);
  return st;
}

int lsph_gis_write_polygons(const char *path, const char *driver,
                            const char *layer, const lsph_polygons *s,
                            const char *crs_wkt, double dx, double dy,
                            const lsph_gis_field *fields, int nfields,
                            lsph_error *e) {
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  GDALDatasetH ds;
  OGRLayerH lyr;
  int st = open_layer(path, driver, layer, wkbPolygon, crs_wkt, "area_m2", fields,
                      nfields, &ds, &lyr, e);
  if (st) {
    CPLPopErrorHandler();
    return st;
  }
  for (size_t i = 0; i < s->n && !st; i++) {
    const lsph_polygon *p = &s->p[i];
    OGRGeometryH poly = OGR_G_CreateGeometry(wkbPolygon);
    for (size_t r = 0; r < p->nrings; r++) {
      OGRGeometryH ring = OGR_G_CreateGeometry(wkbLinearRing);
      size_t a = p->ring_start[r], b = p->ring_start[r + 1];
      for (size_t k = a; k < b; k++) OGR_G_AddPoint_2D(ring, p->x[k] + dx, p->y[k] + dy);
      if (b > a) OGR_G_AddPoint_2D(ring, p->x[a] + dx, p->y[a] + dy);
      OGR_G_AddGeometryDirectly(poly, ring);
    }
    if (!add_feature(lyr, poly, p->value, fields, nfields))
      st = lsph_fail(e, LSPH_EIO, "%s: cannot write feature %zu: %s", path, i,
                     gdal_message());
  }
  st = close_vector(ds, path, st, e);
  CPLPopErrorHandler();
  return st;
}

int lsph_gis_write_lines(const char *path, const char *driver, const char *layer,
                         size_t nparts, const size_t *start, const double *x,
                         const double *y, const char *crs_wkt,
                         const lsph_gis_field *fields, int nfields, lsph_error *e) {
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  GDALDatasetH ds;
  OGRLayerH lyr;
  int st = open_layer(path, driver, layer, wkbLineString, crs_wkt, "length_m", fields,
                      nfields, &ds, &lyr, e);
  if (st) {
    CPLPopErrorHandler();
    return st;
  }
  for (size_t i = 0; i < nparts && !st; i++) {
    OGRGeometryH line = OGR_G_CreateGeometry(wkbLineString);
    for (size_t k = start[i]; k < start[i + 1]; k++) OGR_G_AddPoint_2D(line, x[k], y[k]);
    if (!add_feature(lyr, line, OGR_G_Length(line), fields, nfields))
      st = lsph_fail(e, LSPH_EIO, "%s: cannot write feature %zu: %s", path, i,
                     gdal_message());
  }
  st = close_vector(ds, path, st, e);
  CPLPopErrorHandler();
  return st;
}
