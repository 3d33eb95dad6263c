#include "cells.h"

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

void sph_lattice_init(sph_lattice *l, int dim, double cs, const double lo[3],
                      const double hi[3]) {
  l->dim = dim;
  l->cs = cs;
  l->inv_cs = 1.0 / cs;
  for (int a = 0; a < 3; a++) {
    if (dim == 2 && a == 1) {
      l->o[a] = -0.5 * cs;
      l->n[a] = 1;
      continue;
    }
    l->o[a] = lo[a] - 2.0 * cs;
    l->n[a] = (long)floor((hi[a] - l->o[a]) / cs) + 3;
  }
}

typedef struct key_index {
  int64_t key;
  size_t i;
} key_index;

static int cmp_key_index(const void *a, const void *b) {
  const key_index *p = a, *q = b;
  if (p->key != q->key) return p->key < q->key ? -1 : 1;
  return p->i < q->i ? -1 : (p->i > q->i);
}

int sph_lattice_sort(const sph_lattice *l, size_t n, const double *x, const double *y,
                     const double *z, int64_t *key, size_t *perm) {
  key_index *t = malloc((n ? n : 1) * sizeof *t);
  if (!t) return -1;
  for (size_t i = 0; i < n; i++) {
    long ix = sph_lattice_index(l, 0, x[i]);
    long iy = l->dim == 2 ? 0 : sph_lattice_index(l, 1, y[i]);
    long iz = sph_lattice_index(l, 2, z[i]);
    t[i].key = sph_lattice_key(l, ix, iy, iz);
    t[i].i = i;
  }
  qsort(t, n, sizeof *t, cmp_key_index);
  for (size_t k = 0; k < n; k++) {
    key[k] = t[k].key;
    perm[k] = t[k].i;
  }
  free(t);
  return 0;
}

static int reserve(void **p, size_t *cap, size_t n, size_t size) {
  if (n <= *cap && *p) return 0;
  size_t c = n + n / 4 + 16;
  void *q = realloc(*p, c * size);
  if (!q) return -1;
  *p = q;
  *cap = c;
  return 0;
}

/* First index k with key[k] >= v. */
static size_t lower_bound(const int64_t *key, size_t n, int64_t v) {
  size_t lo = 0, hi = n;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    if (key[mid] < v)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

int sph_cells_build(sph_cells *g, const sph_lattice *l, size_t nf, const double *x,
                    const double *y, const double *z, size_t nb, const int64_t *bkey,
                    const double *bx, const double *by, const double *bz,
                    size_t max_cells, lsph_error *e) {
  long lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  if (nf) {
    double mn[3] = {x[0], y[0], z[0]}, mx[3] = {x[0], y[0], z[0]};
    for (size_t i = 1; i < nf; i++) {
      if (x[i] < mn[0]) mn[0] = x[i];
      if (x[i] > mx[0]) mx[0] = x[i];
      if (y[i] < mn[1]) mn[1] = y[i];
      if (y[i] > mx[1]) mx[1] = y[i];
      if (z[i] < mn[2]) mn[2] = z[i];
      if (z[i] > mx[2]) mx[2] = z[i];
    }
    for (int a = 0; a < 3; a++) {
      lo[a] = sph_lattice_index(l, a, mn[a]) - 1;
      hi[a] = sph_lattice_index(l, a, mx[a]) + 1;
    }
  }
  if (l->dim == 2) lo[1] = hi[1] = 0;
  double total = 1;
  for (int a = 0; a < 3; a++) {
    g->g0[a] = lo[a];
    g->n[a] = hi[a] - lo[a] + 1;
    total *= (double)g->n[a];
  }
  if (total > (double)max_cells)
    return lsph_fail(e, LSPH_EDATA,
                     "fluid: spread over %.3g cells of the neighbour grid (limit %zu)",
                     total, max_cells);
  size_t nc = (size_t)total;
  g->ncell = nc;
  size_t capc = g->cap_cell, capc2 = g->cap_cell, capc3 = g->cap_cell, capc4 = g->cap_cell;
  if (reserve((void **)&g->fstart, &capc, nc + 1, sizeof *g->fstart) ||
      reserve((void **)&g->bstart, &capc2, nc + 1, sizeof *g->bstart) ||
      reserve((void **)&g->bend, &capc3, nc + 1, sizeof *g->bend) ||
      reserve((void **)&g->near, &capc4, nc + 1, sizeof *g->near))
    return lsph_fail(e, LSPH_ENOMEM, "neighbour grid: out of memory");
  g->cap_cell = capc < capc2 ? capc : capc2;
  if (capc3 < g->cap_cell) g->cap_cell = capc3;
  if (capc4 < g->cap_cell) g->cap_cell = capc4;
  size_t capf = g->cap_f, capf2 = g->cap_f;
  if (reserve((void **)&g->fitem, &capf, nf + 1, sizeof *g->fitem) ||
      reserve((void **)&g->fcell, &capf2, nf + 1, sizeof *g->fcell))
    return lsph_fail(e, LSPH_ENOMEM, "neighbour grid: out of memory");
  g->cap_f = capf < capf2 ? capf : capf2;

  /* stable counting sort of the fluid by cell */
  memset(g->fstart, 0, (nc + 1) * sizeof *g->fstart);
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < nf; i++) g->fcell[i] = sph_cells_of(g, l, x[i], y[i], z[i]);
  for (size_t i = 0; i < nf; i++) g->fstart[g->fcell[i] + 1]++;
  for (size_t c = 0; c < nc; c++) g->fstart[c + 1] += g->fstart[c];
  {
    /* bend as a running cursor, then reset */
    memcpy(g->bend, g->fstart, nc * sizeof *g->bend);
    for (size_t i = 0; i < nf; i++) g->fitem[g->bend[g->fcell[i]]++] = i;
  }

  /* cells within one cell of fluid */
  memset(g->near, 0, nc);
#pragma omp parallel for schedule(static)
  for (size_t c = 0; c < nc; c++) {
    if (g->fstart[c + 1] == g->fstart[c]) continue;
    size_t nb_[27];
    int k = sph_cells_around(g, c, nb_);
    for (int q = 0; q < k; q++) g->near[nb_[q]] = 1;
  }

  /* boundary ranges of near cells (the boundary is sorted by lattice key) */
#pragma omp parallel for schedule(static)
  for (size_t c = 0; c < nc; c++) {
    g->bstart[c] = g->bend[c] = 0;
    if (!g->near[c] || !nb) continue;
    long ix = (long)(c % (size_t)g->n[0]) + g->g0[0];
    long iy = (long)((c / (size_t)g->n[0]) % (size_t)g->n[1]) + g->g0[1];
    long iz = (long)(c / ((size_t)g->n[0] * (size_t)g->n[1])) + g->g0[2];
    int64_t key = sph_lattice_key(l, ix, iy, iz);
    if (key < 0) continue;
    size_t a = lower_bound(bkey, nb, key);
    size_t b = a;
    while (b < nb && bkey[b] == key) b++;
    g->bstart[c] = a;
    g->bend[c] = b;
  }
  size_t na = 0;
  for (size_t c = 0; c < nc; c++) na += g->bend[c] - g->bstart[c];
  size_t capb = g->cap_b, capb2 = g->cap_b;
  if (reserve((void **)&g->bactive, &capb, na + 1, sizeof *g->bactive) ||
      reserve((void **)&g->bcell, &capb2, na + 1, sizeof *g->bcell))
    return lsph_fail(e, LSPH_ENOMEM, "neighbour grid: out of memory");
  g->cap_b = capb < capb2 ? capb : capb2;
  na = 0;
  for (size_t c = 0; c < nc; c++)
    for (size_t k = g->bstart[c]; k < g->bend[c]; k++) {
      g->bactive[na] = k;
      g->bcell[na] = c;
      na++;
    }
  g->nbactive = na;
  (void)bx;
  (void)by;
  (void)bz;
  return LSPH_OK;
}

/* Every array of the grid, declared once (freeing and the memory count
 * are generated from it): X(member, rows in use), the rows a build writes
 * (nf: the fluid's particles). */
#define SPH_CELLS_ARRAYS(X)                                                                        \
  X(fstart, g->ncell + 1)                                                                          \
  X(bstart, g->ncell + 1)                                                                          \
  X(bend, g->ncell + 1)                                                                            \
  X(near, g->ncell + 1)                                                                            \
  X(fitem, nf + 1)                                                                                 \
  X(fcell, nf + 1)                                                                                 \
  X(bactive, g->nbactive + 1)                                                                      \
  X(bcell, g->nbactive + 1)
#define SPH_CELLS_COUNT(member, rows) +1
_Static_assert(sizeof(sph_cells) - offsetof(sph_cells, fstart) ==
                   (0 SPH_CELLS_ARRAYS(SPH_CELLS_COUNT)) * sizeof(void *) + 3 * sizeof(size_t),
               "sph_cells: an array not in SPH_CELLS_ARRAYS");
#undef SPH_CELLS_COUNT

size_t sph_cells_bytes(const sph_cells *g, size_t nf) {
  size_t bytes = 0;
#define BYTES(member, rows)                                                                      \
  if (g->member) bytes += (rows) * sizeof *g->member;
  SPH_CELLS_ARRAYS(BYTES)
#undef BYTES
  return bytes;
}

void sph_cells_free(sph_cells *g) {
#define FREE_C(member, rows) free(g->member);
  SPH_CELLS_ARRAYS(FREE_C)
#undef FREE_C
  memset(g, 0, sizeof *g);
}
