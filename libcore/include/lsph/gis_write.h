/* Writers of GIS products through GDAL/OGR: GeoTIFF rasters and vector
 * outlines (GeoJSON or GeoPackage, chosen by the file name's extension).
 * GDAL's messages are captured, never printed. */
#ifndef LSPH_GIS_WRITE_H
#define LSPH_GIS_WRITE_H

#include "lsph/grid.h"
#include "lsph/status.h"
#include "lsph/vectors.h"

#ifdef __cplusplus
extern "C" {
#endif

#define LSPH_GIS_NODATA (-9999.0)

/* Single-band Float32 GeoTIFF (DEFLATE) of g at path with g's geotransform
 * and CRS; NaN cells are written as LSPH_GIS_NODATA, the band's nodata. */
int lsph_gis_write_geotiff(const char *path, const lsph_grid *g,
                           const char *description, const char *units,
                           lsph_error *e);

/* The OGR driver for a vector file name: "GeoJSON" (.geojson, .json) or
 * "GPKG" (.gpkg); NULL for any other extension. */
const char *lsph_gis_vector_driver(const char *name);

/* One numeric attribute written on every feature. */
typedef struct lsph_gis_field {
  const char *name;
  double value;
} lsph_gis_field;

/* Write polygons, one feature each, to path with the driver `driver` (see
 * lsph_gis_vector_driver), in crs_wkt ("" none), shifting every vertex by
 * (dx, dy) (the local origin). Each feature gets `area_m2` (the polygon's
 * value) and the nfields fields given. GeoPackage keeps crs_wkt and the
 * coordinates as they are; GeoJSON is RFC 7946 (OGR's RFC7946=YES): the
 * vertices reprojected from crs_wkt to WGS 84 lon/lat with 7 decimals, no
 * "crs" member, and refused (LSPH_EDATA) when crs_wkt is "". */
int lsph_gis_write_polygons(const char *path, const char *driver,
                            const char *layer, const lsph_polygons *s,
                            const char *crs_wkt, double dx, double dy,
                            const lsph_gis_field *fields, int nfields,
                            lsph_error *e);

/* Write polylines, one feature each (npart parts; part i holds the vertices
 * start[i] .. start[i+1]-1 of x, y), each with its `length_m` (in crs_wkt's
 * units); formats and CRS as for lsph_gis_write_polygons. */
int lsph_gis_write_lines(const char *path, const char *driver, const char *layer,
                         size_t nparts, const size_t *start, const double *x,
                         const double *y, const char *crs_wkt,
                         const lsph_gis_field *fields, int nfields, lsph_error *e);

/* "DIR/.NAME.tmp.EXT" for a final path "DIR/NAME.EXT": a temporary name
 * beside the product that keeps its extension. */
void lsph_gis_temp_path(const char *path, char *buf, size_t len);

#ifdef __cplusplus
}
#endif
#endif
