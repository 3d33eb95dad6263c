/* What the seed sources share inside libcore/source: the terrain of the
 * boundary file as a height function, the particle lattice, and the
 * accumulator the sources append their particles to. Not installed. */
#ifndef LSPH_SEED_INTERNAL_H
#define LSPH_SEED_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "lsph/grid.h"
#include "lsph/heightfield.h"
#include "lsph/log.h"
#include "lsph/particles.h"
#include "lsph/pipefile.h"
#include "lsph/seed.h"
#include "lsph/status.h"

/* Lattice: plan points at ((i + 1/2) dp, (j + 1/2) dp) relative to the
 * origin; layer k of a column at terrain + (k + 1/2) dp. */
static inline double seed_lattice_coord(long i, double dp) { return ((double)i + 0.5) * dp; }
/* Index range [lo, hi] of the lattice points within [a, b]. */
static inline void seed_lattice_range(double a, double b, double dp, long *lo, long *hi) {
  *lo = (long)ceil(a / dp - 0.5);
  *hi = (long)floor(b / dp - 0.5);
}
/* Layers of a column of vertical thickness h: those with centre at or
 * below terrain + h, i.e. round(h / dp). */
static inline long seed_column_layers(double h, double dp) {
  return h > 0 ? (long)floor(h / dp + 0.5) : 0;
}

/* Particles as the sources make them, before the hydrostatic state. */
typedef struct seed_particles {
  size_t n, cap;
  double *x, *y, *z;
  double *depth;     /* below the local free surface, m */
  int32_t *material; /* row of the material table */
  int32_t *source;   /* index of the source */
  int64_t *key;      /* packed lattice index (i, j, k), for overlap checks */
  size_t limit;      /* most particles memory allows (0: no limit) */
} seed_particles;

int seed_particles_add(seed_particles *p, long i, long j, long k, double x, double y,
                       double z, double depth, int32_t material, int32_t source);
void seed_particles_free(seed_particles *p);
/* The message for a failed seed_particles_add (st LSPH_ENOMEM: memory or
 * the limit; LSPH_EDATA: lattice index out of range). */
int seed_particles_error(const seed_particles *p, const char *what, double dp, int st,
                         lsph_error *e);
/* LSPH_ENOMEM when a plan lattice of ni x nj points is out of proportion
 * to the particle limit. */
int seed_plan_fits(const seed_particles *p, long ni, long nj, const char *what, double dp,
                   lsph_error *e);

/* Append one column of `layers` particles above plan point (i, j). */
int seed_fill_column(seed_particles *p, const lsph_heightfield *t, long i, long j,
                     long layers, int32_t material, int32_t source);

/* What every source gets. */
typedef struct seed_context {
  const lsph_heightfield *terrain;
  const lsph_seed_options *options;
  lsph_materials *table;  /* /materials being built */
  const lsph_log *log;
  int index;              /* this source's index */
} seed_context;

/* The row of the source's material in the table (interned). */
int seed_source_material(const seed_context *c, const lsph_source *s, int32_t *row,
                         lsph_error *e);
/* The row of the option material called name (for material fields). */
int seed_named_material(const seed_context *c, const lsph_source *s, const char *name,
                        int32_t *row, lsph_error *e);

/* Each source appends its particles and returns the volume it describes
 * (m^3, m^2 in 2D). */
int seed_polygon(const seed_context *c, const lsph_source *s, seed_particles *p,
                 double *described, lsph_error *e);
int seed_raster(const seed_context *c, const lsph_source *s, seed_particles *p,
                double *described, lsph_error *e);
int seed_failure_surface(const seed_context *c, const lsph_source *s, seed_particles *p,
                         double *described, lsph_error *e);
int seed_mesh(const seed_context *c, const lsph_source *s, seed_particles *p,
              double *described, lsph_error *e);
int seed_range(const seed_context *c, const lsph_source *s, seed_particles *p,
               double *described, lsph_error *e);

/* A thickness field on a grid in the terrain's CRS, filled onto the
 * lattice: shared by rasters and DEM pairs. bilinear: sample the grid
 * bilinearly (elevation differences) or by cell (a thickness map). The
 * described volume is the grid's integral over its positive cells. */
int seed_thickness_grid(const seed_context *c, const lsph_source *s,
                        const lsph_grid *thick, int bilinear, int normal,
                        seed_particles *p, double *described, lsph_error *e);

/* 2D: an empty grid in the terrain's CRS covering the profile (cells of
 * dp/2), to resample rasters onto; and a grid sampled along the profile:
 * mode 0 a thickness (by cell), 1 the terrain minus the grid (a failure
 * surface), 2 the grid minus the terrain (a pre-failure surface). */
int seed_profile_target(const lsph_heightfield *t, lsph_grid *g, lsph_error *e);
int seed_profile_grid(const seed_context *c, const lsph_source *s, const lsph_grid *g,
                      int mode, seed_particles *p, double *described, lsph_error *e);

#endif
