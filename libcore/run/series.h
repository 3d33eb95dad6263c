/* The run's time series (one row per recorded state) and the per-cell
 * maxima on the terrain grid, kept in memory and written to /run. */
#ifndef LSPH_SPH_SERIES_H
#define LSPH_SPH_SERIES_H

#include <stddef.h>

#include "lsph/grid.h"
#include "lsph/pipefile.h"
#include "lsph/solver.h"

enum {
  SER_TIME, SER_DT, SER_DT_LIMIT, SER_KE, SER_MAX_SPEED, SER_FRONT, SER_REAR,
  SER_FRONT_SPEED, SER_REAR_SPEED, SER_MASS, SER_PAIRED, SER_HELD, SER_FX, SER_FY, SER_FZ, SER_N
};

typedef struct sph_series {
  size_t n, cap;
  double *col[SER_N];
} sph_series;

int sph_series_add(sph_series *s, const lsph_sim_stats *st);
void sph_series_free(sph_series *s);
int sph_series_write(const sph_series *s, lsph_file *f, lsph_error *e);
int sph_series_read(sph_series *s, lsph_file *f, lsph_error *e);

typedef struct sph_maxima {
  int on;
  lsph_grid elev;          /* /terrain/elevation */
  double origin[3];
  double *depth, *speed, *pressure, *arrival; /* NaN where never reached */
} sph_maxima;

int sph_maxima_init(sph_maxima *m, lsph_file *f, const double origin[3], lsph_error *e);
void sph_maxima_update(sph_maxima *m, const lsph_fluid *fl, double dp, double time);
int sph_maxima_write(const sph_maxima *m, lsph_file *f, lsph_error *e);
int sph_maxima_read(sph_maxima *m, lsph_file *f, lsph_error *e);
void sph_maxima_free(sph_maxima *m);

#endif
