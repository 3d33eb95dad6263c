/* The seeding lattice: particles accumulated column by column, each keyed
 * by its lattice index so that overlapping sources are caught. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "seed_internal.h"

#define KEY_BITS 21
#define KEY_OFFSET (1L << (KEY_BITS - 1))

static int64_t lattice_key(long i, long j, long k) {
  return (((int64_t)(i + KEY_OFFSET) << KEY_BITS) + (int64_t)(j + KEY_OFFSET))
             << KEY_BITS |
         (int64_t)k;
}

static int grow(void **p, size_t n, size_t size) {
  void *q = realloc(*p, n * size);
  if (!q) return -1;
  *p = q;
  return 0;
}

int seed_particles_add(seed_particles *p, long i, long j, long k, double x, double y,
                       double z, double depth, int32_t material, int32_t source) {
  if (i <= -KEY_OFFSET || i >= KEY_OFFSET || j <= -KEY_OFFSET || j >= KEY_OFFSET ||
      k < 0 || k >= (1L << KEY_BITS))
    return LSPH_EDATA;
  if (p->limit && p->n >= p->limit) return LSPH_ENOMEM;
  if (p->n == p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 4096;
    if (grow((void **)&p->x, cap, sizeof *p->x) || grow((void **)&p->y, cap, sizeof *p->y) ||
        grow((void **)&p->z, cap, sizeof *p->z) ||
        grow((void **)&p->depth, cap, sizeof *p->depth) ||
        grow((void **)&p->material, cap, sizeof *p->material) ||
        grow((void **)&p->source, cap, sizeof *p->source) ||
        grow((void **)&p->key, cap, sizeof *p->key))
      return LSPH_ENOMEM;
    p->cap = cap;
  }
  size_t n = p->n++;
  p->x[n] = x;
  p->y[n] = y;
  p->z[n] = z;
  p->depth[n] = depth;
  p->material[n] = material;
  p->source[n] = source;
  p->key[n] = lattice_key(i, j, k);
  return LSPH_OK;
}

void seed_particles_free(seed_particles *p) {
  free(p->x);
  free(p->y);
  free(p->z);
  free(p->depth);
  free(p->material);
  free(p->source);
  free(p->key);
  memset(p, 0, sizeof *p);
}

int seed_fill_column(seed_particles *p, const lsph_heightfield *t, long i, long j,
                     long layers, int32_t material, int32_t source) {
  double dp = t->dp;
  double x = seed_lattice_coord(i, dp);
  double y = t->dim == 3 ? seed_lattice_coord(j, dp) : 0.0;
  double zb = lsph_heightfield_z(t, x, y);
  for (long k = 0; k < layers; k++) {
    int st = seed_particles_add(p, i, t->dim == 3 ? j : 0, k, x, y,
                                zb + ((double)k + 0.5) * dp,
                                ((double)(layers - k) - 0.5) * dp, material, source);
    if (st) return st;
  }
  return LSPH_OK;
}

int seed_particles_error(const seed_particles *p, const char *what, double dp, int st,
                         lsph_error *e) {
  if (st == LSPH_EDATA)
    return lsph_fail(e, st, "%s: the source lies too far from the file's origin for the "
                     "lattice (more than %ld spacings)", what, KEY_OFFSET);
  return lsph_fail(e, st, "%s: more than %zu particles at spacing %g m do not fit in "
                   "memory; use a coarser spacing", what, p->limit ? p->limit : p->n, dp);
}

int seed_plan_fits(const seed_particles *p, long ni, long nj, const char *what, double dp,
                   lsph_error *e) {
  double n = (double)ni * (double)nj;
  if (p->limit && n > 4.0 * (double)p->limit)
    return lsph_fail(e, LSPH_ENOMEM, "%s: %.3g plan lattice points at spacing %g m do not "
                     "fit in memory; use a coarser spacing", what, n, dp);
  return LSPH_OK;
}
