/* Polygons from OGR vector sources, reprojected into a target CRS, and the
 * plane geometry the stages need on them (inside test, area, bounds). */
#include "lsph/vectors.h"

#include <cpl_error.h>
#include <gdal.h>
#include <math.h>
#include <pthread.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <sys/stat.h>

static pthread_once_t gdal_once = PTHREAD_ONCE_INIT;
static void gdal_register(void) { GDALAllRegister(); }
static void gdal_init(void) { pthread_once(&gdal_once, gdal_register); }

static void polygon_free(lsph_polygon *p) {
  free(p->ring_start);
  free(p->x);
  free(p->y);
  memset(p, 0, sizeof *p);
}

void lsph_polygons_free(lsph_polygons *s) {
  if (!s) return;
  for (size_t i = 0; i < s->n; i++) polygon_free(&s->p[i]);
  free(s->p);
  s->p = NULL;
  s->n = 0;
}

/* Append one OGR polygon (already reprojected) as an lsph_polygon. */
static int append_polygon(lsph_polygons *s, OGRGeometryH poly, double value,
                          const char *name, long fid) {
  int nr = OGR_G_GetGeometryCount(poly);
  if (nr <= 0) return 0;
  size_t npts = 0;
  for (int r = 0; r < nr; r++)
    npts += (size_t)OGR_G_GetPointCount(OGR_G_GetGeometryRef(poly, r));
  lsph_polygon q;
  memset(&q, 0, sizeof q);
  q.ring_start = malloc(((size_t)nr + 1) * sizeof *q.ring_start);
  q.x = malloc((npts ? npts : 1) * sizeof *q.x);
  q.y = malloc((npts ? npts : 1) * sizeof *q.y);
  if (!q.ring_start || !q.x || !q.y) {
    polygon_free(&q);
    return -1;
  }
  size_t k = 0, nrings = 0;
  for (int r = 0; r < nr; r++) {
    OGRGeometryH ring = OGR_G_GetGeometryRef(poly, r);
    int n = OGR_G_GetPointCount(ring);
    size_t start = k;
    for (int i = 0; i < n; i++) {
      double x = OGR_G_GetX(ring, i), y = OGR_G_GetY(ring, i);
      /* drop the closing vertex (and any repeated vertex) */
      if (k > start && x == q.x[k - 1] && y == q.y[k - 1]) continue;
      if (i == n - 1 && k > start && x == q.x[start] && y == q.y[start]) continue;
      q.x[k] = x;
      q.y[k] = y;
      k++;
    }
    if (k - start < 3) {
      k = start; /* a degenerate ring adds nothing */
      continue;
    }
    q.ring_start[nrings++] = start;
  }
  if (nrings == 0) {
    polygon_free(&q);
    return 0;
  }
  q.ring_start[nrings] = k;
  q.nrings = nrings;
  q.value = value;
  q.feature = fid;
  if (name) {
    strncpy(q.name, name, sizeof q.name - 1);
    q.name[sizeof q.name - 1] = '\0';
  }
  lsph_polygon *np = realloc(s->p, (s->n + 1) * sizeof *np);
  if (!np) {
    polygon_free(&q);
    return -1;
  }
  np[s->n++] = q;
  s->p = np;
  return 0;
}

/* Walk a geometry; polygons are appended, other types ignored. */
static int append_geometry(lsph_polygons *s, OGRGeometryH g, double value,
                           const char *name, long fid) {
  OGRwkbGeometryType t = wkbFlatten(OGR_G_GetGeometryType(g));
  if (t == wkbPolygon) return append_polygon(s, g, value, name, fid);
  if (t == wkbMultiPolygon || t == wkbGeometryCollection ||
      t == wkbMultiSurface) {
    int n = OGR_G_GetGeometryCount(g);
    for (int i = 0; i < n; i++)
      if (append_geometry(s, OGR_G_GetGeometryRef(g, i), value, name, fid))
        return -1;
    return 0;
  }
  if (t == wkbCurvePolygon) {
    OGRGeometryH lin = OGR_G_GetLinearGeometry(g, 0, NULL);
    if (!lin) return 0;
    int rc = append_geometry(s, lin, value, name, fid);
    OGR_G_DestroyGeometry(lin);
    return rc;
  }
  return 0;
}

static OGRSpatialReferenceH srs_from_wkt(const char *wkt) {
  OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
  if (OSRSetFromUserInput(srs, wkt) != OGRERR_NONE) {
    OSRDestroySpatialReference(srs);
    return NULL;
  }
  OSRSetAxisMappingStrategy(srs, OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

static const char *last_gdal_message(void) {
  const char *m = CPLGetLastErrorMsg();
  return m && m[0] ? m : "no details";
}

int lsph_polygons_read_ex(const char *path, const char *target_wkt,
                          const char *value_field, const char *name_field,
                          lsph_polygons *out, lsph_error *e) {
  memset(out, 0, sizeof *out);
  int rc = LSPH_OK;
  OGRSpatialReferenceH target = NULL;
  GDALDatasetH ds = NULL;
  gdal_init();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  if (target_wkt && target_wkt[0]) {
    target = srs_from_wkt(target_wkt);
    if (!target) {
      rc = lsph_fail(e, LSPH_EDATA, "%s: the target CRS is not valid WKT", path);
      goto done;
    }
  }
  struct stat st;
  if (stat(path, &st) != 0) {
    rc = lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(errno));
    goto done;
  }
  ds = GDALOpenEx(path, GDAL_OF_VECTOR | GDAL_OF_READONLY, NULL, NULL, NULL);
  if (!ds) {
    rc = lsph_fail(e, LSPH_EIO, "%s: cannot open as a vector file (%s)", path,
                   last_gdal_message());
    goto done;
  }
  int nlayers = GDALDatasetGetLayerCount(ds);
  for (int li = 0; li < nlayers && rc == LSPH_OK; li++) {
    OGRLayerH layer = GDALDatasetGetLayer(ds, li);
    OGRFeatureDefnH defn = OGR_L_GetLayerDefn(layer);
    int vfield = -1, nfield = -1;
    if (value_field) {
      vfield = OGR_FD_GetFieldIndex(defn, value_field);
      if (vfield < 0) {
        rc = lsph_fail(e, LSPH_EDATA, "%s: no attribute '%s' in layer '%s'",
                       path, value_field, OGR_L_GetName(layer));
        break;
      }
      OGRFieldType ft = OGR_Fld_GetType(OGR_FD_GetFieldDefn(defn, vfield));
      if (ft != OFTReal && ft != OFTInteger && ft != OFTInteger64) {
        rc = lsph_fail(e, LSPH_EDATA, "%s: attribute '%s' is not numeric", path,
                       value_field);
        break;
      }
    }
    if (name_field) {
      nfield = OGR_FD_GetFieldIndex(defn, name_field);
      if (nfield < 0) {
        rc = lsph_fail(e, LSPH_EDATA, "%s: no attribute '%s' in layer '%s'",
                       path, name_field, OGR_L_GetName(layer));
        break;
      }
    }
    OGRSpatialReferenceH lsrs = OGR_L_GetSpatialRef(layer);
    OGRCoordinateTransformationH ct = NULL;
    if (target) {
      if (!lsrs) {
        rc = lsph_fail(e, LSPH_EDATA,
                       "%s: no CRS; the terrain has one, so assign the "
                       "polygon's CRS first (e.g. ogr2ogr -a_srs EPSG:...)",
                       path);
        break;
      }
      OGRSpatialReferenceH src = OSRClone(lsrs);
      OSRSetAxisMappingStrategy(src, OAMS_TRADITIONAL_GIS_ORDER);
      if (!OSRIsSame(src, target)) {
        ct = OCTNewCoordinateTransformation(src, target);
        if (!ct) {
          OSRDestroySpatialReference(src);
          rc = lsph_fail(e, LSPH_EDATA,
                         "%s: cannot reproject into the terrain CRS (%s)", path,
                         last_gdal_message());
          break;
        }
      }
      OSRDestroySpatialReference(src);
    }
    OGR_L_ResetReading(layer);
    OGRFeatureH f;
    while (rc == LSPH_OK && (f = OGR_L_GetNextFeature(layer)) != NULL) {
      long fid = (long)OGR_F_GetFID(f);
      OGRGeometryH g = OGR_F_GetGeometryRef(f);
      OGRwkbGeometryType t = g ? wkbFlatten(OGR_G_GetGeometryType(g)) : wkbNone;
      int polygonal = t == wkbPolygon || t == wkbMultiPolygon ||
                      t == wkbCurvePolygon || t == wkbMultiSurface ||
                      t == wkbGeometryCollection;
      if (g && polygonal) {
        double value = NAN;
        const char *name = NULL;
        if (OGR_G_IsEmpty(g)) {
          rc = lsph_fail(e, LSPH_EDATA, "%s: feature %ld has an empty geometry",
                         path, fid);
        } else if (!OGR_G_IsValid(g)) {
          rc = lsph_fail(e, LSPH_EDATA,
                         "%s: feature %ld is not a valid polygon "
                         "(self-intersecting or badly nested rings)",
                         path, fid);
        } else {
          if (vfield >= 0 && OGR_F_IsFieldSetAndNotNull(f, vfield))
            value = OGR_F_GetFieldAsDouble(f, vfield);
          if (nfield >= 0 && OGR_F_IsFieldSetAndNotNull(f, nfield))
            name = OGR_F_GetFieldAsString(f, nfield);
          OGRGeometryH gc = OGR_G_Clone(g);
          if (ct && OGR_G_Transform(gc, ct) != OGRERR_NONE)
            rc = lsph_fail(e, LSPH_EDATA,
                           "%s: feature %ld cannot be reprojected (%s)", path,
                           fid, last_gdal_message());
          else if (append_geometry(out, gc, value, name, fid))
            rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
          OGR_G_DestroyGeometry(gc);
        }
      } else if (g && t == wkbNone) {
        /* features without geometry carry no area */
      }
      OGR_F_Destroy(f);
    }
    if (ct) OCTDestroyCoordinateTransformation(ct);
  }
  if (rc == LSPH_OK && out->n == 0)
    rc = lsph_fail(e, LSPH_EDATA, "%s: no polygon in the file", path);
done:
  if (ds) GDALClose(ds);
  if (target) OSRDestroySpatialReference(target);
  CPLPopErrorHandler();
  if (rc != LSPH_OK) lsph_polygons_free(out);
  return rc;
}

int lsph_polygons_read(const char *path, const char *target_wkt,
                       const char *value_field, lsph_polygons *out,
                       lsph_error *e) {
  return lsph_polygons_read_ex(path, target_wkt, value_field, NULL, out, e);
}

int lsph_polygon_contains(const lsph_polygon *p, double x, double y) {
  int inside = 0;
  for (size_t r = 0; r < p->nrings; r++) {
    size_t a = p->ring_start[r], b = p->ring_start[r + 1];
    for (size_t i = a, j = b - 1; i < b; j = i++) {
      double xi = p->x[i], yi = p->y[i], xj = p->x[j], yj = p->y[j];
      if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi)
        inside = !inside;
    }
  }
  return inside;
}

int lsph_polygons_contain(const lsph_polygons *s, double x, double y) {
  for (size_t i = 0; i < s->n; i++) {
    const lsph_polygon *p = &s->p[i];
    if (lsph_polygon_contains(p, x, y)) return 1;
  }
  return 0;
}

static double ring_signed_area(const double *x, const double *y, size_t a,
                               size_t b) {
  double s = 0.0;
  for (size_t i = a, j = b - 1; i < b; j = i++) s += (x[j] - x[i]) * (y[j] + y[i]);
  return 0.5 * s;
}

double lsph_polygon_area(const lsph_polygon *p) {
  double area = 0.0;
  for (size_t r = 0; r < p->nrings; r++) {
    double a = fabs(ring_signed_area(p->x, p->y, p->ring_start[r], p->ring_start[r + 1]));
    area += r == 0 ? a : -a;
  }
  return area;
}

void lsph_polygon_bounds(const lsph_polygon *p, double b[4]) {
  b[0] = b[1] = INFINITY;
  b[2] = b[3] = -INFINITY;
  if (p->nrings == 0) {
    b[0] = b[1] = b[2] = b[3] = NAN;
    return;
  }
  for (size_t i = p->ring_start[0]; i < p->ring_start[1]; i++) {
    if (p->x[i] < b[0]) b[0] = p->x[i];
    if (p->y[i] < b[1]) b[1] = p->y[i];
    if (p->x[i] > b[2]) b[2] = p->x[i];
    if (p->y[i] > b[3]) b[3] = p->y[i];
  }
}

void lsph_polygons_bounds(const lsph_polygons *s, double b[4]) {
  b[0] = b[1] = INFINITY;
  b[2] = b[3] = -INFINITY;
  for (size_t i = 0; i < s->n; i++) {
    double q[4];
    lsph_polygon_bounds(&s->p[i], q);
    if (q[0] < b[0]) b[0] = q[0];
    if (q[1] < b[1]) b[1] = q[1];
    if (q[2] > b[2]) b[2] = q[2];
    if (q[3] > b[3]) b[3] = q[3];
  }
  if (s->n == 0) b[0] = b[1] = b[2] = b[3] = NAN;
}
