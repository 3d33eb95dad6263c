/* Rasters through GDAL into lsph_grid: DEMs (with reprojection of
 * geographic ones to a metric CRS and a crop window) and rasters resampled
 * onto an existing grid. GDAL's messages are kept off stderr (a quiet
 * handler is pushed for every call) and come back in the lsph_error. */
#include "lsph/grid_io.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <errno.h>
#include <gdal.h>
#include <gdal_alg.h>
#include <gdalwarper.h>
#include <math.h>
#include <pthread.h>
#include <ogr_srs_api.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static pthread_once_t gdal_once = PTHREAD_ONCE_INIT;
static void gdal_register(void) { GDALAllRegister(); }
static void gdal_init(void) { pthread_once(&gdal_once, gdal_register); }

/* Points per footprint edge when a window is reprojected. */
#define FOOTPRINT_EDGE_POINTS 64

static const char *gdal_message(void) {
  const char *m = CPLGetLastErrorMsg();
  return m && m[0] ? m : "no details";
}

static char *dup_str(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

static OGRSpatialReferenceH srs_new(const char *text) {
  if (!text || !text[0]) return NULL;
  OGRSpatialReferenceH s = OSRNewSpatialReference(NULL);
  if (OSRSetFromUserInput(s, text) != OGRERR_NONE) {
    OSRDestroySpatialReference(s);
    return NULL;
  }
  OSRSetAxisMappingStrategy(s, OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

static char *srs_wkt(OGRSpatialReferenceH s) {
  char *w = NULL;
  if (OSRExportToWkt(s, &w) != OGRERR_NONE || !w) {
    CPLFree(w);
    return NULL;
  }
  char *d = dup_str(w);
  CPLFree(w);
  return d;
}

/* The minimum OSRFindMatches confidence taken as "the same CRS": PROJ
 * gives 100 to an equivalent CRS of the same name, 90 to an equivalent one
 * whose name differs, and less to CRSs that are merely alike (a projected
 * CRS whose axes come in the other order scores 50, a similar name 25). */
#define CRS_MATCH_CONFIDENCE 90

/* The one EPSG code GDAL's matching finds for s at CRS_MATCH_CONFIDENCE or
 * above; 0 for none, -1 for several. */
static int epsg_match(OGRSpatialReferenceH s) {
  int n = 0, *conf = NULL, code = 0;
  OGRSpatialReferenceH *m = OSRFindMatches(s, NULL, &n, &conf);
  for (int i = 0; m && i < n && code >= 0; i++) {
    const char *a = OSRGetAuthorityName(m[i], NULL);
    const char *c = OSRGetAuthorityCode(m[i], NULL);
    if (conf[i] < CRS_MATCH_CONFIDENCE || !a || !c || strcmp(a, "EPSG") || atoi(c) <= 0)
      continue;
    code = code && atoi(c) != code ? -1 : atoi(c);
  }
  if (m) OSRFreeSRSArray(m);
  CPLFree(conf);
  return code;
}

/* s itself when it has an authority code or no unambiguous EPSG match;
 * else a new CRS: the EPSG entry equivalent to s, *epsg its code. A
 * projected CRS is matched as it is first, then with its two axes swapped:
 * GDAL writes GeoTIFFs easting first, and EPSG defines some CRSs (MGI /
 * Austria Lambert, EPSG:31287) northing first; the data's axis order stays
 * easting first (every lsph CRS uses the GIS order). The caller destroys a
 * returned CRS that is not s. */
static OGRSpatialReferenceH srs_identified(OGRSpatialReferenceH s, int *epsg) {
  *epsg = 0;
  const char *auth = OSRGetAuthorityName(s, NULL);
  if (auth) {
    const char *code = OSRGetAuthorityCode(s, NULL);
    if (!strcmp(auth, "EPSG") && code) *epsg = atoi(code);
    return s;
  }
  int code = epsg_match(s);
  if (code == 0 && OSRIsProjected(s) && OSRGetAxesCount(s) == 2) {
    OGRAxisOrientation o0, o1;
    const char *a0 = OSRGetAxis(s, "PROJCS", 0, &o0), *a1 = OSRGetAxis(s, "PROJCS", 1, &o1);
    OGRSpatialReferenceH w = a0 && a1 ? OSRClone(s) : NULL;
    if (w) {
      char n0[64], n1[64];
      snprintf(n0, sizeof n0, "%s", a0);
      snprintf(n1, sizeof n1, "%s", a1);
      if (OSRSetAxes(w, "PROJCS", n1, o1, n0, o0) == OGRERR_NONE) code = epsg_match(w);
      OSRDestroySpatialReference(w);
    }
  }
  if (code <= 0) return s;
  OGRSpatialReferenceH id = OSRNewSpatialReference(NULL);
  if (OSRImportFromEPSG(id, code) != OGRERR_NONE) {
    OSRDestroySpatialReference(id);
    return s;
  }
  OSRSetAxisMappingStrategy(id, OAMS_TRADITIONAL_GIS_ORDER);
  *epsg = code;
  return id;
}

/* Replace *s by its identified EPSG CRS (srs_identified); the code when
 * it was replaced, else 0. */
static int srs_identify(OGRSpatialReferenceH *s) {
  int code = 0;
  OGRSpatialReferenceH id = *s ? srs_identified(*s, &code) : NULL;
  if (!id || id == *s) return 0;
  OSRDestroySpatialReference(*s);
  *s = id;
  return code;
}

char *lsph_crs_with_epsg(const char *wkt, int *epsg) {
  if (epsg) *epsg = 0;
  if (!wkt) return NULL;
  gdal_init();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  OGRSpatialReferenceH s = srs_new(wkt);
  char *w = NULL;
  if (s) {
    int code = 0;
    OGRSpatialReferenceH id = srs_identified(s, &code);
    if (id != s) {
      w = srs_wkt(id);
      OSRDestroySpatialReference(id);
      if (w && epsg) *epsg = code;
    } else if (epsg) {
      *epsg = code;
    }
    OSRDestroySpatialReference(s);
  }
  CPLPopErrorHandler();
  return w ? w : dup_str(wkt);
}

char *lsph_crs_wkt_from_user(const char *text, const char *what, lsph_error *e) {
  gdal_init();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  OGRSpatialReferenceH s = srs_new(text);
  char *w = s ? srs_wkt(s) : NULL;
  if (!w)
    lsph_fail(e, LSPH_EUSAGE, "%s: not a CRS GDAL knows: '%s'", what, text);
  if (s) OSRDestroySpatialReference(s);
  CPLPopErrorHandler();
  return w;
}

int lsph_crs_transform(const char *src, const char *dst, size_t n, double *x,
                       double *y, lsph_error *e) {
  if (!src || !dst || !src[0] || !dst[0] || n == 0) return LSPH_OK;
  gdal_init();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  int rc = LSPH_OK;
  OGRSpatialReferenceH a = srs_new(src), b = srs_new(dst);
  OGRCoordinateTransformationH ct = NULL;
  if (!a || !b) {
    rc = lsph_fail(e, LSPH_EDATA, "transform: not a CRS GDAL knows");
  } else if (!OSRIsSame(a, b)) {
    ct = OCTNewCoordinateTransformation(a, b);
    int *ok = malloc(n * sizeof *ok);
    if (!ct || !ok || !OCTTransformEx(ct, (int)n, x, y, NULL, ok))
      rc = lsph_fail(e, LSPH_EDATA, "transform: cannot reproject (%s)",
                     gdal_message());
    else
      for (size_t i = 0; i < n && rc == LSPH_OK; i++)
        if (!ok[i])
          rc = lsph_fail(e, LSPH_EDATA, "transform: point %zu (%g, %g) cannot be "
                         "reprojected", i + 1, x[i], y[i]);
    free(ok);
  }
  if (ct) OCTDestroyCoordinateTransformation(ct);
  if (a) OSRDestroySpatialReference(a);
  if (b) OSRDestroySpatialReference(b);
  CPLPopErrorHandler();
  return rc;
}

int lsph_utm_epsg(double lon, double lat) {
  double l = fmod(lon + 180.0, 360.0);
  if (l < 0) l += 360.0;
  int zone = (int)floor(l / 6.0) + 1;
  if (zone > 60) zone = 60;
  /* the exceptions around Norway and Svalbard */
  if (lat >= 56.0 && lat < 64.0 && lon >= 3.0 && lon < 12.0) zone = 32;
  if (lat >= 72.0 && lat < 84.0) {
    if (lon >= 0.0 && lon < 9.0) zone = 31;
    else if (lon >= 9.0 && lon < 21.0) zone = 33;
    else if (lon >= 21.0 && lon < 33.0) zone = 35;
    else if (lon >= 33.0 && lon < 42.0) zone = 37;
  }
  return (lat >= 0.0 ? 32600 : 32700) + zone;
}

void lsph_dem_free(lsph_dem *d) {
  if (!d) return;
  lsph_grid_free(&d->grid);
  lsph_polygons_free(&d->footprint);
  free(d->source_wkt);
  memset(d, 0, sizeof *d);
}

#define STDIN_RASTER "/vsimem/lsph-stdin-raster"

/* Read all of stdin into GDAL's memory file system as STDIN_RASTER (GDAL
 * needs to seek in a GeoTIFF, which a pipe does not allow). */
static int slurp_stdin(lsph_error *e) {
  size_t cap = 1 << 20, n = 0;
  unsigned char *buf = malloc(cap);
  if (!buf) return lsph_fail(e, LSPH_ENOMEM, "stdin: out of memory");
  for (;;) {
    if (n == cap) {
      unsigned char *b2 = realloc(buf, cap *= 2);
      if (!b2) {
        free(buf);
        return lsph_fail(e, LSPH_ENOMEM, "stdin: out of memory");
      }
      buf = b2;
    }
    size_t got = fread(buf + n, 1, cap - n, stdin);
    n += got;
    if (got == 0) break;
  }
  if (ferror(stdin)) {
    free(buf);
    return lsph_fail(e, LSPH_EIO, "stdin: read failed: %s", strerror(errno));
  }
  if (n == 0) {
    free(buf);
    return lsph_fail(e, LSPH_EDATA, "stdin: empty input, not a raster");
  }
  VSILFILE *f = VSIFileFromMemBuffer(STDIN_RASTER, buf, (vsi_l_offset)n, TRUE);
  if (!f) {
    free(buf);
    return lsph_fail(e, LSPH_ENOMEM, "stdin: cannot hold the raster in memory");
  }
  VSIFCloseL(f);
  return LSPH_OK;
}

/* Open a raster, telling a missing file from one GDAL cannot read. */
static GDALDatasetH open_raster(const char *path, lsph_error *e) {
  struct stat st;
  if (!strcmp(path, STDIN_RASTER)) {
    /* held in memory by slurp_stdin */
  } else if (stat(path, &st) != 0) {
    lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(errno));
    return NULL;
  } else if (S_ISDIR(st.st_mode)) {
    lsph_fail(e, LSPH_EDATA, "%s: is a directory, not a raster", path);
    return NULL;
  }
  CPLErrorReset();
  GDALDatasetH ds = GDALOpenEx(path, GDAL_OF_RASTER | GDAL_OF_READONLY, NULL,
                               NULL, NULL);
  if (!strcmp(path, STDIN_RASTER)) path = "stdin";
  if (!ds) {
    const char *m = CPLGetLastErrorMsg();
    if (m && m[0])
      lsph_fail(e, LSPH_EDATA, "%s: not a raster GDAL can read (%s)", path, m);
    else
      lsph_fail(e, LSPH_EDATA, "%s: not a raster GDAL can read", path);
    return NULL;
  }
  if (GDALGetRasterCount(ds) < 1) {
    GDALClose(ds);
    lsph_fail(e, LSPH_EDATA, "%s: has no raster band", path);
    return NULL;
  }
  return ds;
}

/* Read a block of band 1 into g (allocated here): NaN for nodata and
 * non-finite values; scale and offset applied. */
static int read_block(GDALDatasetH ds, const char *path, int xoff, int yoff,
                      int nx, int ny, lsph_grid *g, lsph_error *e) {
  if (lsph_grid_alloc(g, nx, ny))
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory for %d x %d cells",
                     path, nx, ny);
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  CPLErrorReset();
  if (GDALRasterIO(band, GF_Read, xoff, yoff, nx, ny, g->z, nx, ny,
                   GDT_Float64, 0, 0) != CE_None) {
    int rc = lsph_fail(e, LSPH_EDATA, "%s: cannot read the raster, truncated "
                       "or corrupt (%s)", path, gdal_message());
    lsph_grid_free(g);
    return rc;
  }
  int has_nd = 0, has_scale = 0, has_offset = 0;
  double nd = GDALGetRasterNoDataValue(band, &has_nd);
  double scale = GDALGetRasterScale(band, &has_scale);
  double offset = GDALGetRasterOffset(band, &has_offset);
  if (!has_scale) scale = 1.0;
  if (!has_offset) offset = 0.0;
  size_t n = (size_t)nx * (size_t)ny;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; i++) {
    double v = g->z[i];
    if (!isfinite(v) || (has_nd && v == nd)) g->z[i] = NAN;
    else g->z[i] = v * scale + offset;
  }
  double gt[6];
  GDALGetGeoTransform(ds, gt);
  g->gt[0] = gt[0] + xoff * gt[1] + yoff * gt[2];
  g->gt[1] = gt[1];
  g->gt[2] = gt[2];
  g->gt[3] = gt[3] + xoff * gt[4] + yoff * gt[5];
  g->gt[4] = gt[4];
  g->gt[5] = gt[5];
  return LSPH_OK;
}

/* Flip a south-up grid (gt[5] > 0) into the north-up convention. */
static void make_north_up(lsph_grid *g) {
  if (g->gt[5] <= 0) return;
  size_t nx = (size_t)g->nx;
  for (int r = 0; r < g->ny / 2; r++) {
    double *a = g->z + (size_t)r * nx, *b = g->z + (size_t)(g->ny - 1 - r) * nx;
    for (size_t c = 0; c < nx; c++) {
      double t = a[c];
      a[c] = b[c];
      b[c] = t;
    }
  }
  g->gt[3] += g->ny * g->gt[5];
  g->gt[5] = -g->gt[5];
}

static int check_georef(GDALDatasetH ds, const char *path, double gt[6],
                        lsph_error *e) {
  CPLErrorReset();
  if (GDALGetGeoTransform(ds, gt) != CE_None)
    return lsph_fail(e, LSPH_EDATA, "%s: has no georeferencing (geotransform)",
                     path);
  if (gt[2] != 0.0 || gt[4] != 0.0)
    return lsph_fail(e, LSPH_EDATA,
                     "%s: rotated rasters are not supported (warp it north-up "
                     "first, e.g. gdalwarp)", path);
  if (!(gt[1] > 0.0) || gt[5] == 0.0)
    return lsph_fail(e, LSPH_EDATA, "%s: bad geotransform (cell size %g x %g)",
                     path, gt[1], gt[5]);
  return LSPH_OK;
}

int lsph_grid_read(const char *path, lsph_grid *out, lsph_error *e) {
  memset(out, 0, sizeof *out);
  gdal_init();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  int rc = LSPH_OK;
  double gt[6];
  GDALDatasetH ds = open_raster(path, e);
  if (!ds) {
    rc = e ? e->code : LSPH_EDATA;
    goto done;
  }
  if ((rc = check_georef(ds, path, gt, e))) goto done;
  if ((rc = read_block(ds, path, 0, 0, GDALGetRasterXSize(ds),
                       GDALGetRasterYSize(ds), out, e)))
    goto done;
  make_north_up(out);
  free(out->crs_wkt);
  out->crs_wkt = dup_str(GDALGetProjectionRef(ds));
  if (!out->crs_wkt) {
    lsph_grid_free(out);
    rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
  }
done:
  if (ds) GDALClose(ds);
  CPLPopErrorHandler();
  return rc;
}

/* An in-memory GDAL dataset with g's geometry (and data when fill). */
static GDALDatasetH mem_dataset(const lsph_grid *g, const char *wkt, int fill) {
  GDALDriverH drv = GDALGetDriverByName("MEM");
  if (!drv) return NULL;
  GDALDatasetH ds = GDALCreate(drv, "", g->nx, g->ny, 1, GDT_Float64, NULL);
  if (!ds) return NULL;
  GDALSetGeoTransform(ds, (double *)g->gt);
  if (wkt && wkt[0]) GDALSetProjection(ds, wkt);
  GDALRasterBandH b = GDALGetRasterBand(ds, 1);
  GDALSetRasterNoDataValue(b, NAN);
  if (fill) {
    if (GDALRasterIO(b, GF_Write, 0, 0, g->nx, g->ny, g->z, g->nx, g->ny,
                     GDT_Float64, 0, 0) != CE_None) {
      GDALClose(ds);
      return NULL;
    }
  } else {
    GDALFillRaster(b, NAN, 0);
  }
  return ds;
}

/* Bilinear warp of band 1 of src into band 1 of dst (both georeferenced,
 * with their CRS set, or neither). src_nodata: the value to skip. */
static int warp(GDALDatasetH src, GDALDatasetH dst, int has_nodata,
                double src_nodata, const char *what, lsph_error *e) {
  CPLErrorReset();
  void *tr = GDALCreateGenImgProjTransformer2(src, dst, NULL);
  if (!tr)
    return lsph_fail(e, LSPH_EDATA, "%s: cannot reproject (%s)", what,
                     gdal_message());
  GDALWarpOptions *wo = GDALCreateWarpOptions();
  wo->hSrcDS = src;
  wo->hDstDS = dst;
  wo->nBandCount = 1;
  wo->panSrcBands = CPLMalloc(sizeof(int));
  wo->panSrcBands[0] = 1;
  wo->panDstBands = CPLMalloc(sizeof(int));
  wo->panDstBands[0] = 1;
  wo->eResampleAlg = GRA_Bilinear;
  wo->eWorkingDataType = GDT_Float64;
  wo->pfnTransformer = GDALGenImgProjTransform;
  wo->pTransformerArg = tr;
  if (has_nodata) {
    wo->padfSrcNoDataReal = CPLMalloc(sizeof(double));
    wo->padfSrcNoDataReal[0] = src_nodata;
  }
  wo->padfDstNoDataReal = CPLMalloc(sizeof(double));
  wo->padfDstNoDataReal[0] = NAN;
  wo->papszWarpOptions = CSLSetNameValue(wo->papszWarpOptions, "INIT_DEST", "NO_DATA");
  wo->papszWarpOptions = CSLSetNameValue(wo->papszWarpOptions, "NUM_THREADS", "ALL_CPUS");
  int rc = LSPH_OK;
  GDALWarpOperationH op = GDALCreateWarpOperation(wo);
  if (!op || GDALChunkAndWarpImage(op, 0, 0, GDALGetRasterXSize(dst),
                                   GDALGetRasterYSize(dst)) != CE_None)
    rc = lsph_fail(e, LSPH_EDATA, "%s: reprojection failed (%s)", what,
                   gdal_message());
  if (op) GDALDestroyWarpOperation(op);
  GDALDestroyGenImgProjTransformer(tr);
  wo->pTransformerArg = NULL;
  GDALDestroyWarpOptions(wo);
  return rc;
}

static int read_dataset_into(GDALDatasetH ds, lsph_grid *g, const char *what,
                             lsph_error *e) {
  if (GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Read, 0, 0, g->nx, g->ny, g->z,
                   g->nx, g->ny, GDT_Float64, 0, 0) != CE_None)
    return lsph_fail(e, LSPH_EDATA, "%s: reading the warped grid failed (%s)",
                     what, gdal_message());
  return LSPH_OK;
}

/* A rectangle as a one-ring polygon, each edge split into npe pieces and
 * transformed by ct (NULL: kept). */
static int rect_polygon(const double r[4], int npe,
                        OGRCoordinateTransformationH ct, lsph_polygons *out) {
  size_t n = 4 * (size_t)npe;
  memset(out, 0, sizeof *out);
  out->p = calloc(1, sizeof *out->p);
  if (!out->p) return -1;
  out->n = 1;
  lsph_polygon *p = out->p;
  p->ring_start = malloc(2 * sizeof *p->ring_start);
  p->x = malloc(n * sizeof *p->x);
  p->y = malloc(n * sizeof *p->y);
  if (!p->ring_start || !p->x || !p->y) {
    lsph_polygons_free(out);
    return -1;
  }
  p->nrings = 1;
  p->ring_start[0] = 0;
  p->ring_start[1] = n;
  p->value = NAN;
  p->feature = -1;
  const double cx[5] = {r[0], r[2], r[2], r[0], r[0]};
  const double cy[5] = {r[1], r[1], r[3], r[3], r[1]};
  size_t k = 0;
  for (int s = 0; s < 4; s++)
    for (int i = 0; i < npe; i++) {
      double t = (double)i / npe;
      p->x[k] = cx[s] + t * (cx[s + 1] - cx[s]);
      p->y[k] = cy[s] + t * (cy[s + 1] - cy[s]);
      k++;
    }
  if (ct) {
    int *ok = malloc(n * sizeof *ok);
    if (!ok || !OCTTransformEx(ct, (int)n, p->x, p->y, NULL, ok)) {
      free(ok);
      lsph_polygons_free(out);
      return -1;
    }
    for (size_t i = 0; i < n; i++)
      if (!ok[i]) {
        free(ok);
        lsph_polygons_free(out);
        return -1;
      }
    free(ok);
  }
  return 0;
}

int lsph_grid_crop(const lsph_grid *g, const double rect[4], lsph_grid *out,
                   lsph_error *e) {
  memset(out, 0, sizeof *out);
  double x0 = g->gt[0], y0 = g->gt[3], dx = g->gt[1], dy = -g->gt[5];
  int c0 = (int)floor((rect[0] - x0) / dx), c1 = (int)ceil((rect[2] - x0) / dx);
  int r0 = (int)floor((y0 - rect[3]) / dy), r1 = (int)ceil((y0 - rect[1]) / dy);
  if (c0 < 0) c0 = 0;
  if (r0 < 0) r0 = 0;
  if (c1 > g->nx) c1 = g->nx;
  if (r1 > g->ny) r1 = g->ny;
  if (c1 <= c0 || r1 <= r0 || !(rect[2] > rect[0]) || !(rect[3] > rect[1]))
    return lsph_fail(e, LSPH_EDATA, "crop: the rectangle %g,%g,%g,%g misses the "
                     "grid", rect[0], rect[1], rect[2], rect[3]);
  if (lsph_grid_alloc(out, c1 - c0, r1 - r0))
    return lsph_fail(e, LSPH_ENOMEM, "crop: out of memory");
  for (int r = r0; r < r1; r++)
    memcpy(out->z + (size_t)(r - r0) * out->nx,
           g->z + (size_t)r * g->nx + c0, (size_t)out->nx * sizeof *out->z);
  memcpy(out->gt, g->gt, sizeof out->gt);
  out->gt[0] = x0 + c0 * dx;
  out->gt[3] = y0 - r0 * dy;
  free(out->crs_wkt);
  out->crs_wkt = dup_str(g->crs_wkt ? g->crs_wkt : "");
  if (!out->crs_wkt) {
    lsph_grid_free(out);
    return lsph_fail(e, LSPH_ENOMEM, "crop: out of memory");
  }
  return LSPH_OK;
}

/* Clip a one-ring polygon to a rectangle (Sutherland-Hodgman, exact for
 * the convex window); fails when nothing is left. */
static int clip_to_rect(lsph_polygon *p, const double r[4]) {
  size_t n = p->ring_start[1];
  size_t cap = 2 * n + 8;
  double *x = malloc(cap * sizeof *x), *y = malloc(cap * sizeof *y);
  double *tx = malloc(cap * sizeof *tx), *ty = malloc(cap * sizeof *ty);
  if (!x || !y || !tx || !ty) {
    free(x), free(y), free(tx), free(ty);
    return -1;
  }
  memcpy(x, p->x, n * sizeof *x);
  memcpy(y, p->y, n * sizeof *y);
  for (int side = 0; side < 4 && n > 0; side++) {
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
      size_t j = (i + 1) % n;
      double vi, vj; /* signed distance inside the edge */
      switch (side) {
        case 0: vi = x[i] - r[0]; vj = x[j] - r[0]; break;
        case 1: vi = r[2] - x[i]; vj = r[2] - x[j]; break;
        case 2: vi = y[i] - r[1]; vj = y[j] - r[1]; break;
        default: vi = r[3] - y[i]; vj = r[3] - y[j]; break;
      }
      if (vi >= 0) {
        tx[m] = x[i];
        ty[m++] = y[i];
      }
      if ((vi >= 0) != (vj >= 0)) {
        double t = vi / (vi - vj);
        tx[m] = x[i] + t * (x[j] - x[i]);
        ty[m++] = y[i] + t * (y[j] - y[i]);
      }
    }
    n = m;
    memcpy(x, tx, n * sizeof *x);
    memcpy(y, ty, n * sizeof *y);
  }
  free(tx);
  free(ty);
  double area = 0.0;
  for (size_t i = 0, j = n ? n - 1 : 0; i < n; j = i++)
    area += (x[j] - x[i]) * (y[j] + y[i]);
  if (n < 3 || !(fabs(area) > 0.0)) {
    free(x);
    free(y);
    return -1;
  }
  free(p->x);
  free(p->y);
  p->x = x;
  p->y = y;
  p->ring_start[1] = n;
  return 0;
}

static int window_outside(const char *path, const lsph_dem_request *rq,
                          const double ext[4], lsph_error *e) {
  const double *w = rq->window;
  return lsph_fail(e, LSPH_EDATA,
                   "%s: the window %.10g,%.10g,%.10g,%.10g lies outside the "
                   "DEM, which covers %.10g,%.10g,%.10g,%.10g", path, w[0], w[1],
                   w[2], w[3], ext[0], ext[1], ext[2], ext[3]);
}

int lsph_dem_read(const char *path, const lsph_dem_request *rq, lsph_dem *out,
                  const lsph_log *lg, lsph_error *e) {
  static const lsph_dem_request none;
  if (!rq) rq = &none;
  memset(out, 0, sizeof *out);
  gdal_init();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  int rc = LSPH_OK;
  GDALDatasetH ds = NULL, src_mem = NULL, dst_mem = NULL;
  OGRSpatialReferenceH ssrs = NULL, tsrs = NULL;
  OGRCoordinateTransformationH ct = NULL;
  lsph_grid src;
  memset(&src, 0, sizeof src);
  double gt[6];
  int from_stdin = !strcmp(path, "-");
  if (from_stdin) {
    if ((rc = slurp_stdin(e))) goto done;
    path = "stdin";
  }

  if (!(ds = open_raster(from_stdin ? STDIN_RASTER : path, e))) {
    rc = e ? e->code : LSPH_EDATA;
    goto done;
  }
  if ((rc = check_georef(ds, path, gt, e))) goto done;
  int rnx = GDALGetRasterXSize(ds), rny = GDALGetRasterYSize(ds);
  out->source_nx = rnx;
  out->source_ny = rny;
  out->source_cell[0] = gt[1];
  out->source_cell[1] = fabs(gt[5]);

  /* source CRS */
  const char *own = GDALGetProjectionRef(ds);
  if (own && own[0]) {
    ssrs = srs_new(own);
  } else if (rq->s_srs && rq->s_srs[0]) {
    ssrs = srs_new(rq->s_srs);
    if (!ssrs) {
      rc = lsph_fail(e, LSPH_EUSAGE, "%s: not a CRS GDAL knows: '%s'", path,
                     rq->s_srs);
      goto done;
    }
  } else {
    rc = lsph_fail(e, LSPH_EDATA,
                   "%s: the raster has no CRS; state it (e.g. --s_srs "
                   "EPSG:32633)", path);
    goto done;
  }
  /* a CRS without its authority code (a WKT stripped by a tool on the
     way) gets its EPSG code back when GDAL finds exactly one match, so
     that every product names it */
  int found = ssrs ? srs_identify(&ssrs) : 0;
  if (found)
    lsph_logf(lg, LSPH_LOG_INFO, "%s: its CRS has no authority code; GDAL matches it to "
              "EPSG:%d, kept as that", path, found);
  if (!ssrs || !(out->source_wkt = srs_wkt(ssrs))) {
    rc = lsph_fail(e, LSPH_EDATA, "%s: its CRS cannot be understood (%s)", path,
                   gdal_message());
    goto done;
  }

  /* raster extent in its own CRS */
  double ext[4] = {gt[0], gt[5] < 0 ? gt[3] + rny * gt[5] : gt[3],
                   gt[0] + rnx * gt[1], gt[5] < 0 ? gt[3] : gt[3] + rny * gt[5]};
  double ady = fabs(gt[5]);
  /* the hull of cell centres, where bilinear interpolation is defined */
  double hull[4] = {ext[0] + 0.5 * gt[1], ext[1] + 0.5 * ady, ext[2] - 0.5 * gt[1],
                    ext[3] - 0.5 * ady};
  if (rq->has_window && !(rq->window[2] > rq->window[0] && rq->window[3] > rq->window[1])) {
    const double *w = rq->window;
    rc = lsph_fail(e, LSPH_EUSAGE, "window: %g,%g,%g,%g is empty (want "
                   "xmin,ymin,xmax,ymax)", w[0], w[1], w[2], w[3]);
    goto done;
  }

  /* target CRS */
  if (rq->t_srs && rq->t_srs[0]) {
    tsrs = srs_new(rq->t_srs);
    if (!tsrs) {
      rc = lsph_fail(e, LSPH_EUSAGE, "t_srs: not a CRS GDAL knows: '%s'",
                     rq->t_srs);
      goto done;
    }
    srs_identify(&tsrs);
    if (OSRIsGeographic(tsrs)) {
      rc = lsph_fail(e, LSPH_EUSAGE, "t_srs: '%s' is geographic; the terrain "
                     "needs a metric (projected) CRS", rq->t_srs);
      goto done;
    }
  } else if (OSRIsGeographic(ssrs)) {
    /* UTM zone of the DEM's centre, through lon/lat */
    double cx = 0.5 * (ext[0] + ext[2]), cy = 0.5 * (ext[1] + ext[3]);
    OGRSpatialReferenceH ll = OSRNewSpatialReference(NULL);
    OSRImportFromEPSG(ll, 4326);
    OSRSetAxisMappingStrategy(ll, OAMS_TRADITIONAL_GIS_ORDER);
    OGRCoordinateTransformationH toll = OCTNewCoordinateTransformation(ssrs, ll);
    if (toll) {
      OCTTransform(toll, 1, &cx, &cy, NULL);
      OCTDestroyCoordinateTransformation(toll);
    }
    OSRDestroySpatialReference(ll);
    int epsg = lsph_utm_epsg(cx, cy);
    tsrs = OSRNewSpatialReference(NULL);
    OSRImportFromEPSG(tsrs, epsg);
    OSRSetAxisMappingStrategy(tsrs, OAMS_TRADITIONAL_GIS_ORDER);
    lsph_logf(lg, LSPH_LOG_INFO,
              "%s: geographic DEM, reprojected to UTM (EPSG:%d)", path, epsg);
  }
  int reproject = tsrs && !OSRIsSame(ssrs, tsrs);
  out->reprojected = reproject;

  /* the footprint (in the output CRS) and the window of the raster to read
     (in its own CRS) */
  double win[4] = {ext[0], ext[1], ext[2], ext[3]};
  if (!reproject) {
    double fp[4] = {hull[0], hull[1], hull[2], hull[3]};
    if (rq->has_window) {
      const double *w = rq->window;
      for (int i = 0; i < 2; i++) {
        win[i] = fmax(w[i], ext[i]);
        win[i + 2] = fmin(w[i + 2], ext[i + 2]);
        fp[i] = fmax(w[i], hull[i]);
        fp[i + 2] = fmin(w[i + 2], hull[i + 2]);
      }
    }
    if (!(fp[2] > fp[0] && fp[3] > fp[1])) {
      rc = window_outside(path, rq, ext, e);
      goto done;
    }
    if (rect_polygon(fp, 1, NULL, &out->footprint)) {
      rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
      goto done;
    }
  } else {
    ct = OCTNewCoordinateTransformation(ssrs, tsrs);
    OGRCoordinateTransformationH back = OCTNewCoordinateTransformation(tsrs, ssrs);
    int ok = ct && back && !rect_polygon(hull, FOOTPRINT_EDGE_POINTS, ct, &out->footprint);
    if (ok && rq->has_window) {
      double fb[4];
      lsph_polygons_bounds(&out->footprint, fb);
      if (clip_to_rect(&out->footprint.p[0], rq->window)) {
        if (back) OCTDestroyCoordinateTransformation(back);
        rc = window_outside(path, rq, fb, e);
        goto done;
      }
    }
    if (ok) {
      /* the footprint taken back to the raster's CRS bounds what to read */
      const lsph_polygon *q = &out->footprint.p[0];
      size_t n = q->ring_start[1];
      double *bx = malloc(n * sizeof *bx), *by = malloc(n * sizeof *by);
      int *good = malloc(n * sizeof *good);
      ok = bx && by && good;
      if (ok) {
        memcpy(bx, q->x, n * sizeof *bx);
        memcpy(by, q->y, n * sizeof *by);
        ok = OCTTransformEx(back, (int)n, bx, by, NULL, good);
        double wb[4] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
        for (size_t i = 0; ok && i < n; i++) {
          if (!good[i]) continue;
          wb[0] = fmin(wb[0], bx[i]);
          wb[1] = fmin(wb[1], by[i]);
          wb[2] = fmax(wb[2], bx[i]);
          wb[3] = fmax(wb[3], by[i]);
        }
        for (int i = 0; i < 2; i++) {
          win[i] = fmax(wb[i], ext[i]);
          win[i + 2] = fmin(wb[i + 2], ext[i + 2]);
        }
      }
      free(bx);
      free(by);
      free(good);
    }
    if (back) OCTDestroyCoordinateTransformation(back);
    if (!ok) {
      rc = lsph_fail(e, LSPH_EDATA, "%s: cannot transform to the target CRS (%s)",
                     path, gdal_message());
      goto done;
    }
    if (!(win[2] > win[0] && win[3] > win[1])) {
      rc = window_outside(path, rq, ext, e);
      goto done;
    }
  }

  /* the source block: the window's cells, plus a margin when warping */
  int margin = reproject ? 2 : 0;
  double top = gt[5] < 0 ? gt[3] : gt[3] + rny * gt[5];
  int c0 = (int)floor((win[0] - gt[0]) / gt[1]) - margin;
  int c1 = (int)ceil((win[2] - gt[0]) / gt[1]) + margin;
  int r0 = (int)floor((top - win[3]) / ady) - margin;
  int r1 = (int)ceil((top - win[1]) / ady) + margin;
  if (c0 < 0) c0 = 0;
  if (r0 < 0) r0 = 0;
  if (c1 > rnx) c1 = rnx;
  if (r1 > rny) r1 = rny;
  if (c1 - c0 < 2 || r1 - r0 < 2) {
    rc = lsph_fail(e, LSPH_EDATA, "%s: the window holds fewer than 2 x 2 cells "
                   "of the DEM", path);
    goto done;
  }
  int yoff = gt[5] < 0 ? r0 : rny - r1; /* file rows of a south-up raster */
  if ((rc = read_block(ds, path, c0, yoff, c1 - c0, r1 - r0, &src, e))) goto done;
  make_north_up(&src);

  /* every cell without data? */
  size_t valid = 0;
  {
    size_t n = (size_t)src.nx * (size_t)src.ny;
#pragma omp parallel for reduction(+ : valid)
    for (size_t i = 0; i < n; i++) valid += !isnan(src.z[i]);
  }
  if (valid == 0) {
    rc = lsph_fail(e, LSPH_EDATA, "%s: every cell %sis nodata", path,
                   rq->has_window ? "in the window " : "");
    goto done;
  }

  if (!reproject) {
    out->grid = src;
    memset(&src, 0, sizeof src);
    free(out->grid.crs_wkt);
    out->grid.crs_wkt = dup_str(out->source_wkt);
    if (!out->grid.crs_wkt) {
      rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
      goto done;
    }
    goto done;
  }

  /* reprojection: cell size and extent in the target CRS */
  double cx = 0.5 * (win[0] + win[2]), cy = 0.5 * (win[1] + win[3]);
  double px[3] = {cx, cx + gt[1], cx}, py[3] = {cy, cy, cy + ady};
  if (!OCTTransform(ct, 3, px, py, NULL)) {
    rc = lsph_fail(e, LSPH_EDATA, "%s: cannot transform to the target CRS", path);
    goto done;
  }
  double cw = hypot(px[1] - px[0], py[1] - py[0]);
  double chh = hypot(px[2] - px[0], py[2] - py[0]);
  double cell = fmin(cw, chh);
  /* keep three significant digits: a cell of 74.6 m, not 74.61833 m */
  double mag = pow(10.0, floor(log10(cell)) - 2.0);
  cell = floor(cell / mag) * mag;
  if (!(cell > 0.0) || !isfinite(cell)) {
    rc = lsph_fail(e, LSPH_EDATA, "%s: cannot find a metric cell size", path);
    goto done;
  }
  double b[4];
  lsph_polygons_bounds(&out->footprint, b);
  b[0] = floor(b[0] / cell) * cell - cell;
  b[1] = floor(b[1] / cell) * cell - cell;
  b[2] = ceil(b[2] / cell) * cell + cell;
  b[3] = ceil(b[3] / cell) * cell + cell;
  int nx = (int)lround((b[2] - b[0]) / cell), ny = (int)lround((b[3] - b[1]) / cell);
  lsph_grid *g = &out->grid;
  if (lsph_grid_alloc(g, nx, ny)) {
    rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory for the %d x %d "
                   "reprojected grid", path, nx, ny);
    goto done;
  }
  double ogt[6] = {b[0], cell, 0.0, b[3], 0.0, -cell};
  memcpy(g->gt, ogt, sizeof ogt);
  free(g->crs_wkt);
  g->crs_wkt = srs_wkt(tsrs);
  if (!g->crs_wkt) {
    rc = lsph_fail(e, LSPH_EDATA, "%s: cannot write the target CRS", path);
    goto done;
  }
  src_mem = mem_dataset(&src, out->source_wkt, 1);
  dst_mem = mem_dataset(g, g->crs_wkt, 0);
  if (!src_mem || !dst_mem) {
    rc = lsph_fail(e, LSPH_ENOMEM, "%s: cannot make in-memory rasters (%s)",
                   path, gdal_message());
    goto done;
  }
  if ((rc = warp(src_mem, dst_mem, 1, NAN, path, e))) goto done;
  if ((rc = read_dataset_into(dst_mem, g, path, e))) goto done;
  lsph_logf(lg, LSPH_LOG_INFO, "%s: %d x %d cells of %g x %g -> %d x %d cells "
            "of %g m", path, src.nx, src.ny, gt[1], ady, nx, ny, cell);

done:
  if (src_mem) GDALClose(src_mem);
  if (dst_mem) GDALClose(dst_mem);
  if (ct) OCTDestroyCoordinateTransformation(ct);
  if (ssrs) OSRDestroySpatialReference(ssrs);
  if (tsrs) OSRDestroySpatialReference(tsrs);
  if (ds) GDALClose(ds);
  if (from_stdin) VSIUnlink(STDIN_RASTER);
  lsph_grid_free(&src);
  CPLPopErrorHandler();
  if (rc != LSPH_OK) lsph_dem_free(out);
  return rc;
}

int lsph_grid_read_onto(const char *path, const lsph_grid *target,
                        lsph_grid *out, lsph_error *e) {
  memset(out, 0, sizeof *out);
  gdal_init();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  int rc = LSPH_OK;
  double gt[6];
  GDALDatasetH ds = NULL, src = NULL, dst = NULL;
  const char *twkt = target->crs_wkt ? target->crs_wkt : "";
  if (!(ds = open_raster(path, e))) {
    rc = e ? e->code : LSPH_EDATA;
    goto done;
  }
  if ((rc = check_georef(ds, path, gt, e))) goto done;
  const char *own = GDALGetProjectionRef(ds);
  int has_own = own && own[0];
  if (!has_own && twkt[0]) {
    rc = lsph_fail(e, LSPH_EDATA, "%s: the raster has no CRS; the terrain has "
                   "one, so assign it first (e.g. gdal_edit.py -a_srs)", path);
    goto done;
  }
  if (lsph_grid_alloc(out, target->nx, target->ny)) {
    rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
    goto done;
  }
  memcpy(out->gt, target->gt, sizeof out->gt);
  free(out->crs_wkt);
  out->crs_wkt = dup_str(twkt);
  dst = mem_dataset(out, has_own ? twkt : "", 0);
  if (!out->crs_wkt || !dst) {
    rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
    goto done;
  }
  /* read the source whole into memory so read errors are caught here and
     nodata, scale and offset are handled in one place */
  lsph_grid sg;
  if ((rc = read_block(ds, path, 0, 0, GDALGetRasterXSize(ds),
                       GDALGetRasterYSize(ds), &sg, e)))
    goto done;
  make_north_up(&sg);
  src = mem_dataset(&sg, has_own ? own : "", 1);
  lsph_grid_free(&sg);
  if (!src) {
    rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
    goto done;
  }
  if ((rc = warp(src, dst, 1, NAN, path, e))) goto done;
  rc = read_dataset_into(dst, out, path, e);
done:
  if (src) GDALClose(src);
  if (dst) GDALClose(dst);
  if (ds) GDALClose(ds);
  CPLPopErrorHandler();
  if (rc != LSPH_OK) lsph_grid_free(out);
  return rc;
}
