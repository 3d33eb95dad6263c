/* Boundary particles from a terrain grid (docs/dem2bnd.md): evenly spaced
 * along the surface, with outward normals from the interpolated surface,
 * and layers below it to fill the kernel support of the Adami wall. In 3D
 * from the whole grid; in 2D along a profile polyline. */
#ifndef LSPH_TERRAIN_H
#define LSPH_TERRAIN_H

#include <stddef.h>

#include "lsph/grid.h"
#include "lsph/log.h"
#include "lsph/particles.h"
#include "lsph/status.h"
#include "lsph/vectors.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Default layer count: with h = 1.2 dp and a support of 2h = 2.4 dp, a fluid
 * particle dp/2 above the surface layer reaches 1.9 dp below it; layers at
 * 0, dp and 2 dp (three) fill that. */
#define LSPH_TERRAIN_DEFAULT_LAYERS 3

/* Gradient (dz/dx, dz/dy) of the bilinear surface at map (x, y), by central
 * differences one cell wide (one-sided at the edge of the data); exact on a
 * plane and on a quadratic surface. Returns 0, or -1 where z(x, y) is NaN. */
int lsph_grid_gradient(const lsph_grid *g, double x, double y, double grad[2]);
/* Outward (upward) unit normal (-zx, -zy, 1)/|.| at (x, y); -1 where no data. */
int lsph_grid_normal(const lsph_grid *g, double x, double y, double n[3]);

typedef struct lsph_terrain_options {
  double spacing;      /* dp, m, measured along the surface */
  int layers;          /* particle layers, the surface one included (>= 1) */
  int friction;        /* 1: friction boundary, 0: free slip */
  double origin[3];    /* CRS coordinates subtracted from every position */
  /* particles only inside both (each NULL: no limit), map coordinates */
  const lsph_polygons *footprint;
  const lsph_polygons *clip;
  /* refuse when the estimated particle memory exceeds this many bytes;
     0: half the physical memory */
  double max_bytes;
  /* the grid the terrain was cut from (NULL: the terrain's own grid): the
     rows' plan frame (its angle and centre) and the arc lengths that space
     them are taken over it, so that a cut of a grid (the clip, the reach)
     gets the same particles as the whole grid wherever it has terrain */
  const lsph_grid *frame_grid;
} lsph_terrain_options;

/* 1 when map (x, y) is inside the footprint and the clip of o. */
int lsph_terrain_in_region(const lsph_terrain_options *o, double x, double y);

/* Cells without data whose centre lies in the region. */
size_t lsph_grid_count_nodata(const lsph_grid *g, const lsph_terrain_options *o);

/* The particle count the surface (area of the bilinear surface over the
 * region's valid cells) will need: area / dp^2 per layer. */
double lsph_terrain_estimate(const lsph_grid *g, const lsph_terrain_options *o,
                             double *surface_area);

/* Half the physical memory, bytes. */
double lsph_memory_limit(void);

/* 3D boundary from the grid. Rows of particles are laid out in a plan frame
 * turned to the terrain's dominant slope direction; along each row and
 * between rows the distance over the surface is dp. Layer k sits (k + 1/2) dp below
 * the surface along the normal. Refuses (LSPH_ENOMEM, with the estimate)
 * before allocating when the estimate exceeds the memory limit. out is
 * allocated here. */
/* Usage check shared by the grid and profile builders: spacing > 0, layers
 * 1..255. */
int lsph_terrain_options_check(const lsph_terrain_options *o, lsph_error *e);

int lsph_boundary_from_grid(const lsph_grid *g, const lsph_terrain_options *o,
                            lsph_boundary *out, const lsph_log *lg,
                            lsph_error *e);

/* A profile: the terrain sampled along a polyline. */
typedef struct lsph_profile {
  size_t n;
  double *s;    /* distance along the polyline in plan, m */
  double *z;    /* elevation, m (NaN where no data) */
  double *x, *y;/* CRS coordinates */
  double length;/* plan length of the polyline, m */
} lsph_profile;

void lsph_profile_free(lsph_profile *p);

/* Sample the grid along the polyline (vx, vy, nv >= 2 vertices, map
 * coordinates) every `step` metres in plan and at every vertex. */
int lsph_profile_sample(const lsph_grid *g, const double *vx, const double *vy,
                        size_t nv, double step, lsph_profile *out,
                        lsph_error *e);

/* 2D boundary in the profile's (s, z) plane: x = s, the distance along the
 * polyline from its first vertex (the file's origin x/y), z = elevation -
 * origin[2] (origin[0..1] are not used), y = 0; particles dp apart along
 * the curve (s, z(s)), normals (-dz/ds, 0, 1)/|.|, layer k at (k + 1/2) dp below
 * along the normal, volume dp^2. The region of o applies to the plan point
 * of each particle. */
int lsph_boundary_from_profile(const lsph_grid *g, const double *vx,
                               const double *vy, size_t nv,
                               const lsph_terrain_options *o,
                               lsph_boundary *out, const lsph_log *lg,
                               lsph_error *e);

/* The whole terrain stage (the lsph-dem2bnd program): DEM -> pipeline
 * file with /boundary and /terrain (docs/dem2bnd.md). */
typedef struct lsph_dem2bnd_options {
  const char *dem;        /* GDAL raster path */
  const char *output;     /* file or "-" (stdout) */
  double spacing;         /* dp, m */
  int layers;             /* >= 1 */
  int free_slip;          /* friction 0 for every particle */
  int has_window;
  double window[4];       /* xmin,ymin,xmax,ymax in the output CRS */
  const char *clip;       /* OGR polygon file or NULL */
  const char *reach;      /* release polygon file: build only within its
                             energy-line reach (lsph/reach.h), or NULL */
  double reach_thickness; /* m, the release thickness (required with reach) */
  double reach_margin;    /* the energy line's slope divisor (0: default 2) */
  const char *s_srs;      /* CRS for a DEM without one, or NULL */
  const char *t_srs;      /* output CRS, or NULL */
  const double *profile;  /* x1,y1,x2,y2,... in the output CRS, or NULL */
  size_t profile_vertices;
  double max_bytes;       /* particle memory cap, 0: half the physical RAM */
  int argc;               /* the command line, for the file's history */
  char *const *argv;
} lsph_dem2bnd_options;

int lsph_dem2bnd(const lsph_dem2bnd_options *o, const lsph_log *lg,
                 lsph_error *e);

#ifdef __cplusplus
}
#endif
#endif
