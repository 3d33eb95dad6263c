/* A georeferenced elevation (or any scalar) grid. Row 0 is the top edge, as
 * in GDAL; gt is GDAL's geotransform (pixel corners). Missing cells are NaN. */
#ifndef LSPH_GRID_H
#define LSPH_GRID_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lsph_grid {
  int nx, ny;     /* columns, rows */
  double gt[6];   /* x = gt[0] + col*gt[1] + row*gt[2]; y = gt[3] + col*gt[4] + row*gt[5] */
  double *z;      /* ny*nx values, row-major; NaN where there is no data */
  char *crs_wkt;  /* malloc'd WKT, "" when unknown */
} lsph_grid;

int lsph_grid_alloc(lsph_grid *g, int nx, int ny);
void lsph_grid_free(lsph_grid *g);

/* Value at cell centre (col,row). */
static inline double lsph_grid_at(const lsph_grid *g, int col, int row) {
  return g->z[(size_t)row * (size_t)g->nx + (size_t)col];
}

/* Bilinear interpolation between cell centres at map coordinates (x, y) for a
 * north-up grid (gt[2] == gt[4] == 0). Returns NaN outside the grid's centre
 * hull or where a contributing node is NaN. */
double lsph_grid_sample(const lsph_grid *g, double x, double y);

#ifdef __cplusplus
}
#endif
#endif
