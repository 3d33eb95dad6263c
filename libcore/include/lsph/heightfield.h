/* The terrain of a pipeline file as a height function z(x, y), in local
 * coordinates (relative to the file's origin): /terrain/elevation (3D,
 * bilinear between cell centres, the surface lsph-dem2bnd places its
 * particles on) or /terrain/profile (2D, linear between samples). Used by
 * seed to stand its columns on the terrain and by run to keep the flow
 * above it (docs/solver.md, "Terrain that holds"). */
#ifndef LSPH_HEIGHTFIELD_H
#define LSPH_HEIGHTFIELD_H

#include <stddef.h>

#include "lsph/grid.h"
#include "lsph/pipefile.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lsph_heightfield {
  int dim;
  double origin[3];
  double dp;
  char *crs_wkt;
  const char *name; /* the input file, for messages */
  lsph_grid elev;   /* 3D: /terrain/elevation (CRS coordinates, elevations) */
  size_t np;        /* 2D: /terrain/profile samples */
  double *s, *z, *x, *y;
} lsph_heightfield;

int lsph_heightfield_load(lsph_file *f, lsph_heightfield *t, lsph_error *e);
void lsph_heightfield_free(lsph_heightfield *t);
/* Terrain elevation relative to origin[2] at local (x, y) (2D: x = s); NaN
 * off the terrain. */
double lsph_heightfield_z(const lsph_heightfield *t, double x, double y);
/* Vertical component of the terrain's upward unit normal (1 on flat
 * ground); NaN off the terrain. */
double lsph_heightfield_nz(const lsph_heightfield *t, double x, double y);
/* The terrain's upward unit normal at local (x, y) (2D: in the x-z plane);
 * 0 when it has one, -1 off the terrain. */
int lsph_heightfield_normal(const lsph_heightfield *t, double x, double y, double n[3]);
/* CRS coordinates of local plan point (x, y) (2D: along the profile). */
void lsph_heightfield_crs_xy(const lsph_heightfield *t, double x, double y, double *cx,
                             double *cy);
/* Local coordinates of CRS point (cx, cy) (3D only). */
static inline void lsph_heightfield_local_xy(const lsph_heightfield *t, double cx, double cy,
                                             double *x, double *y) {
  *x = cx - t->origin[0];
  *y = cy - t->origin[1];
}

#ifdef __cplusplus
}
#endif
#endif
