/* Polygons from any OGR vector source (GeoJSON, GeoPackage, Shapefile, ...):
 * release areas, clip outlines, observed deposits. Every feature's polygon or
 * multipolygon parts become lsph_polygon entries (a multipolygon with k parts
 * gives k entries sharing the feature's attribute value); holes are rings
 * after the first. Coordinates are reprojected into the target CRS. */
#ifndef LSPH_VECTORS_H
#define LSPH_VECTORS_H

#include <stddef.h>

#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lsph_polygon {
  size_t nrings;      /* ring 0 the outer ring, then the holes */
  size_t *ring_start; /* nrings+1 offsets into x, y */
  double *x, *y;      /* ring vertices, each ring closed implicitly (the
                         repeated closing vertex of OGR is dropped) */
  double value;       /* the feature's value_field attribute, or NAN */
  char name[64];      /* the feature's name field (see lsph_polygons_read_ex),
                         "" when none */
  long feature;       /* OGR feature id (FID) the polygon came from */
} lsph_polygon;

/* Memory: p, and each polygon's ring_start, x and y, are separate malloc'd
 * blocks (lsph_polygons_free frees them all); code that builds polygons
 * itself should calloc p so name and feature start empty. */
typedef struct lsph_polygons {
  size_t n;
  lsph_polygon *p;
} lsph_polygons;

/* Read every polygon of every layer of the OGR source at path, reprojected
 * into target_wkt (NULL or "": keep the source CRS). A source without a CRS
 * is refused when target_wkt names one ("PATH: no CRS; ..."); empty and
 * invalid (self-intersecting) geometries are refused, naming the feature;
 * a source with no polygon at all is refused. value_field (NULL: none)
 * names a numeric attribute read into value (a missing field is an error;
 * a null value gives NAN). On failure out is left empty. */
int lsph_polygons_read(const char *path, const char *target_wkt,
                       const char *value_field, lsph_polygons *out,
                       lsph_error *e);

/* As lsph_polygons_read, also copying the string attribute name_field
 * (NULL: none; e.g. a per-feature material name) into each polygon's name. */
int lsph_polygons_read_ex(const char *path, const char *target_wkt,
                          const char *value_field, const char *name_field,
                          lsph_polygons *out, lsph_error *e);

/* 1 when (x, y) is inside p by the even-odd rule over all its rings (so
 * holes are outside), else 0. */
int lsph_polygon_contains(const lsph_polygon *p, double x, double y);
/* 1 when any polygon of s contains (x, y). */
int lsph_polygons_contain(const lsph_polygons *s, double x, double y);

/* Area of the outer ring less its holes (m^2 in a metric CRS). */
double lsph_polygon_area(const lsph_polygon *p);
/* b = {xmin, ymin, xmax, ymax} of the outer ring. */
void lsph_polygon_bounds(const lsph_polygon *p, double b[4]);
/* Bounds of all polygons of s (NaN when s is empty). */
void lsph_polygons_bounds(const lsph_polygons *s, double b[4]);

void lsph_polygons_free(lsph_polygons *s);

#ifdef __cplusplus
}
#endif
#endif
