/* Rasters through GDAL: a DEM (any format GDAL reads) into a metric
 * lsph_grid, reprojected when it is geographic, cropped to a window; and any
 * raster resampled onto a grid that already exists (thickness rasters,
 * failure surfaces). Nodata becomes NaN. GDAL's own messages never reach
 * stderr: they come back in the lsph_error. */
#ifndef LSPH_GRID_IO_H
#define LSPH_GRID_IO_H

#include "lsph/grid.h"
#include "lsph/log.h"
#include "lsph/status.h"
#include "lsph/vectors.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lsph_dem_request {
  /* CRS to assume when the raster has none (anything OGR's
     SetFromUserInput takes: "EPSG:32617", WKT, PROJ string); NULL: a raster
     without a CRS is refused. It overrides nothing: a raster with a CRS
     keeps its own. */
  const char *s_srs;
  /* Output CRS (same forms); NULL: the raster's own when it is projected,
     else the UTM zone of the DEM's centre (WGS 84 datum). A geographic
     t_srs is refused: the grid must be metric. */
  const char *t_srs;
  /* Crop window {xmin, ymin, xmax, ymax} in the output CRS (the metric CRS
     of the grid: the raster's own when it is projected and no t_srs is
     given, else t_srs or the UTM zone), used when has_window is set. */
  int has_window;
  double window[4];
} lsph_dem_request;

typedef struct lsph_dem {
  /* Metric grid (square cells when reprojected), NaN for nodata. It may
     reach a cell or two past the footprint, so that the surface can be
     interpolated right up to the footprint's edge. crs_wkt is the output
     CRS. */
  lsph_grid grid;
  /* Where the grid has meaning, in the output CRS: the window (or the
     whole raster) as one polygon, densified along its edges when it was
     reprojected. */
  lsph_polygons footprint;
  int reprojected;        /* 1 when the raster was warped */
  char *source_wkt;       /* CRS of the raster as read (or s_srs), malloc'd */
  double source_cell[2];  /* the raster's cell size (its own units) */
  int source_nx, source_ny;
} lsph_dem;

void lsph_dem_free(lsph_dem *d);

/* Read band 1 of the raster at path as a DEM. Errors, each "PATH: what":
 * the file cannot be opened or is not a raster, reading fails (a truncated
 * file), the raster is rotated, has no CRS (and no s_srs), the window does
 * not overlap it, every cell in the window is nodata. */
int lsph_dem_read(const char *path, const lsph_dem_request *rq, lsph_dem *out,
                  const lsph_log *lg, lsph_error *e);

/* Read band 1 of a raster as it is (no reprojection): NaN for nodata and
 * for non-finite values, crs_wkt "" when it has none. */
int lsph_grid_read(const char *path, lsph_grid *out, lsph_error *e);

/* Resample band 1 of the raster at path onto target's geotransform, size
 * and CRS (bilinear, reprojecting when the CRSs differ). A raster without a
 * CRS is taken to be in target's CRS only when target has none; otherwise
 * it is refused. Cells the raster does not cover are NaN. out gets target's
 * geometry and CRS. */
int lsph_grid_read_onto(const char *path, const lsph_grid *target,
                        lsph_grid *out, lsph_error *e);

/* The WKT of a CRS given as user input (EPSG:n, WKT, PROJ), malloc'd; NULL
 * with e set ("what: not a CRS: ...") when OGR cannot make sense of it. */
char *lsph_crs_wkt_from_user(const char *text, const char *what, lsph_error *e);

/* The CRS wkt with its EPSG authority: a copy of wkt when it has an
 * authority code already or GDAL's matching (OSRFindMatches) finds no
 * single EPSG CRS equivalent to it (confidence 90 or more: same CRS, names
 * may differ); else that EPSG CRS's WKT. *epsg (may be NULL) gets the EPSG
 * code of the result, 0 for none. malloc'd; NULL only when wkt is NULL or
 * memory runs out. Text OGR cannot read is copied as it is. */
char *lsph_crs_with_epsg(const char *wkt, int *epsg);

/* Transform n points in place from one CRS to another (WKT or any user
 * input form; x = easting/longitude, y = northing/latitude). Identical CRSs
 * (or either empty) leave the points as they are. */
int lsph_crs_transform(const char *src, const char *dst, size_t n, double *x,
                       double *y, lsph_error *e);

/* EPSG code of the UTM zone (WGS 84) holding lon/lat (326zz north, 327zz
 * south). */
int lsph_utm_epsg(double lon_deg, double lat_deg);

/* A copy of g cropped to the cells that overlap the rectangle
 * {xmin, ymin, xmax, ymax} (map coordinates, north-up grid). Fails when the
 * rectangle misses the grid. */
int lsph_grid_crop(const lsph_grid *g, const double rect[4], lsph_grid *out,
                   lsph_error *e);

#ifdef __cplusplus
}
#endif
#endif
