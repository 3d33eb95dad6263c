/* Cell-linked neighbour search. Cells of edge `cs` (the kernel support) on a
 * global lattice fixed at the start; the boundary is sorted once by lattice
 * cell; each evaluation builds a dense grid over the fluid's bounding box
 * (one cell of margin), bins the fluid into it by a stable counting sort,
 * and finds the boundary particles of the cells next to fluid (the active
 * boundary). Boundary particles far from the fluid are never visited. */
#ifndef LSPH_SPH_CELLS_H
#define LSPH_SPH_CELLS_H

#include <stddef.h>
#include <math.h>
#include <stdint.h>

#include "lsph/status.h"

typedef struct sph_lattice {
  int dim;
  double cs, inv_cs;
  double o[3];          /* origin */
  long n[3];            /* boundary lattice extent (cells) */
} sph_lattice;

typedef struct sph_cells {
  long g0[3];           /* first lattice cell of the dense grid */
  long n[3];            /* dense grid size */
  size_t ncell, cap_cell;
  size_t *fstart;       /* ncell + 1: fluid items of cell c are fitem[fstart[c] .. fstart[c+1]) */
  size_t *fitem, cap_f;
  size_t *fcell;        /* cell of each fluid particle */
  size_t *bstart, *bend;/* per cell: range of sorted boundary particles (near cells only) */
  uint8_t *near;        /* cell is within one cell of fluid */
  size_t *bactive, nbactive, cap_b;
  size_t *bcell;        /* per active boundary particle (indexed like bactive): its cell */
} sph_cells;

static inline long sph_lattice_index(const sph_lattice *l, int axis, double v) {
  double t = (v - l->o[axis]) * l->inv_cs;
  return (long)floor(t);
}

static inline int64_t sph_lattice_key(const sph_lattice *l, long ix, long iy, long iz) {
  if (ix < 0 || iy < 0 || iz < 0 || ix >= l->n[0] || iy >= l->n[1] || iz >= l->n[2])
    return -1;
  return ((int64_t)iz * l->n[1] + iy) * l->n[0] + ix;
}

/* Neighbouring cells (3^dim at most) of dense cell c, returned in order. */
static inline int sph_cells_around(const sph_cells *g, size_t c, size_t out[27]) {
  long ix = (long)(c % (size_t)g->n[0]);
  long iy = (long)((c / (size_t)g->n[0]) % (size_t)g->n[1]);
  long iz = (long)(c / ((size_t)g->n[0] * (size_t)g->n[1]));
  int k = 0;
  for (long z = iz - 1; z <= iz + 1; z++) {
    if (z < 0 || z >= g->n[2]) continue;
    for (long y = iy - 1; y <= iy + 1; y++) {
      if (y < 0 || y >= g->n[1]) continue;
      for (long x = ix - 1; x <= ix + 1; x++) {
        if (x < 0 || x >= g->n[0]) continue;
        out[k++] = ((size_t)z * (size_t)g->n[1] + (size_t)y) * (size_t)g->n[0] + (size_t)x;
      }
    }
  }
  return k;
}

/* Dense cell of a point, or (size_t)-1 outside the grid. */
static inline size_t sph_cells_of(const sph_cells *g, const sph_lattice *l, double x,
                                  double y, double z) {
  long i[3] = {sph_lattice_index(l, 0, x) - g->g0[0],
               l->dim == 2 ? 0 : sph_lattice_index(l, 1, y) - g->g0[1],
               sph_lattice_index(l, 2, z) - g->g0[2]};
  for (int a = 0; a < 3; a++)
    if (i[a] < 0 || i[a] >= g->n[a]) return (size_t)-1;
  return ((size_t)i[2] * (size_t)g->n[1] + (size_t)i[1]) * (size_t)g->n[0] + (size_t)i[0];
}

/* Set up a lattice of cell size cs whose origin lies below the given box. */
void sph_lattice_init(sph_lattice *l, int dim, double cs, const double lo[3],
                      const double hi[3]);

/* Sort boundary arrays by lattice key: fills key[] and perm[] (perm[k] is the
 * original index of sorted slot k). */
int sph_lattice_sort(const sph_lattice *l, size_t n, const double *x, const double *y,
                     const double *z, int64_t *key, size_t *perm);

/* Bin the fluid and find the active boundary. Fails only on memory or a
 * grid too large (a fluid spread over more than max_cells cells). */
int sph_cells_build(sph_cells *g, const sph_lattice *l, size_t nf, const double *x,
                    const double *y, const double *z, size_t nb, const int64_t *bkey,
                    const double *bx, const double *by, const double *bz,
                    size_t max_cells, lsph_error *e);
void sph_cells_free(sph_cells *g);
/* The bytes of the grid's rows in use (what the last build wrote; nf: the
 * fluid's particles). */
size_t sph_cells_bytes(const sph_cells *g, size_t nf);

#endif
