#include "pairs.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/pipefile.h"
#include "state.h"

static int grow(void **p, size_t n, size_t size) {
  void *q = realloc(*p, (n ? n : 1) * size);
  if (!q) return -1;
  *p = q;
  return 0;
}

/* Every array of the lists, declared once (sizing, freeing and the memory
 * count of sph_pairs_bytes are generated from it): X(member, rows,
 * written, slots), sized for rows (F: the fluid, Q: the active boundary)
 * times slots elements of its type, of which a build and an evaluation
 * write (what sph_pairs_bytes counts as resident) every row in use (ALL)
 * or in each row its entries: FF the fluid's list padded to whole blocks,
 * BF the active boundary's, BO those of obstacle particles only (the
 * kernel gradients, which only the obstacle force reads), and FB the
 * fluid's boundary lists, whole at a run's peak (resident 1): a build
 * writes only the rows of particles near a wall, but every reorder puts
 * other particles in those rows, and over a run the pages written add up
 * to nearly all of them (a 3D dam break of 54 000 particles: of the
 * kernel factors' list fb_f, since dropped,
 * pages in use 58% resident after the first step, 62% after 200; the
 * process then grows past the whole count by 600 steps); the pages the
 * builds so far wrote with resident 2, the last build's rows of entries
 * (exact after the first build). pack_f and
 * pack_r are aligned (aligned_alloc, not realloc: their contents are an
 * evaluation's, rewritten before use) and b_friction is sized for the
 * whole boundary (build). */
#define SPH_PAIRS_LISTS(X)                                                                         \
  X(ff_j, F, FF, p->slots_ff)                                                                      \
  X(ff_n, F, ALL, 1)                                                                               \
  X(fb_j, F, FB, p->slots_fb)                                                                      \
  X(fb_n, F, ALL, 1)                                                                               \
  X(bf_i, Q, BF, p->slots_bf)                                                                      \
  X(bf_w, Q, BF, p->slots_bf)                                                                      \
  X(bf_f, Q, BO, p->slots_bf)                                                                      \
  X(bf_n, Q, ALL, 1)                                                                               \
  X(x_ref, F, ALL, 1)                                                                              \
  X(y_ref, F, ALL, 1)                                                                              \
  X(z_ref, F, ALL, 1)
#define SPH_PAIRS_PACKED(X)                                                                        \
  X(pack_f, F, ALL, 8)                                                                             \
  X(pack_r, F, ALL, 24)

/* The struct's pointers, from ff_j to z_ref, are these arrays and
 * b_friction: a member added among them without its row here fails to
 * compile. */
#define SPH_PAIRS_COUNT(member, rows, written, slots) +1
_Static_assert(offsetof(sph_pairs, valid) - offsetof(sph_pairs, ff_j) ==
                   (0 SPH_PAIRS_LISTS(SPH_PAIRS_COUNT) SPH_PAIRS_PACKED(SPH_PAIRS_COUNT) + 1) *
                       sizeof(void *),
               "sph_pairs: an array not in SPH_PAIRS_LISTS or SPH_PAIRS_PACKED");
#undef SPH_PAIRS_COUNT

static int size_arrays(sph_pairs *p, size_t nf, size_t nq, int force) {
  if (!force && nf <= p->cap_nf && nq <= p->cap_nq) return 0;
  size_t cf = nf > p->cap_nf || force ? nf + nf / 8 + 16 : p->cap_nf;
  size_t cq = nq > p->cap_nq || force ? nq + nq / 8 + 16 : p->cap_nq;
  if (cf < p->cap_nf) cf = p->cap_nf;
  if (cq < p->cap_nq) cq = p->cap_nq;
  const size_t F = cf, Q = cq;
  (void)Q;
#define GROW(member, rows, written, slots)                                                         \
  if (grow((void **)&p->member, (rows) * (size_t)(slots), sizeof *p->member)) return -1;
  SPH_PAIRS_LISTS(GROW)
#undef GROW
#define PACK(member, rows, written, slots)                                                         \
  free(p->member);                                                                                 \
  p->member = aligned_alloc(64, (rows) * (size_t)(slots) * sizeof *p->member);                     \
  if (!p->member) return -1;
  SPH_PAIRS_PACKED(PACK)
#undef PACK
  p->cap_nf = cf;
  p->cap_nq = cq;
  return 0;
}

/* The bytes of the 4 KiB pages that the written part of the rows of a
 * list touches: row r (slots elements of esize bytes from base) written in
 * its first n[r] entries (padded to whole blocks with pad), rows with none
 * written, or for which skip says so, not at all. A page untouched is not
 * resident (the lists are realloc'd, not cleared). */
static size_t touched(const void *base, size_t esize, int slots, const int *n, size_t rows,
                      int pad, const lsph_sim *s) {
  const uintptr_t page = 4096;
  uintptr_t last = 0; /* one past the last page counted */
  size_t pages = 0;
  for (size_t r = 0; r < rows; r++) {
    int k = pad ? sph_pairs_padded(n[r]) : n[r];
    if (k <= 0) continue;
    if (s && s->b.kind[s->cells.bactive[r]] != LSPH_BND_OBSTACLE) continue;
    uintptr_t lo = (uintptr_t)base + r * (size_t)slots * esize, hi = lo + (size_t)k * esize;
    uintptr_t p0 = lo / page, p1 = (hi - 1) / page + 1;
    if (p0 < last) p0 = last;
    if (p1 > p0) pages += p1 - p0, last = p1;
  }
  return pages * page;
}

#define WRITTEN_ALL(member, rows_in_use, slots) (rows_in_use) * (size_t)(slots) * sizeof *p->member
#define WRITTEN_FF(member, rows_in_use, slots)                                                     \
  touched(p->member, sizeof *p->member, slots, p->ff_n, NF, 1, NULL)
#define WRITTEN_FB(member, rows_in_use, slots)                                                     \
  (resident == 2 ? touched(p->member, sizeof *p->member, slots, p->fb_n, NF, 1, NULL)              \
                 : WRITTEN_ALL(member, rows_in_use, slots))
#define WRITTEN_BF(member, rows_in_use, slots)                                                     \
  touched(p->member, sizeof *p->member, slots, p->bf_n, NQ, 0, NULL)
#define WRITTEN_BO(member, rows_in_use, slots)                                                     \
  touched(p->member, sizeof *p->member, slots, p->bf_n, NQ, 0, s)

size_t sph_pairs_bytes(const lsph_sim *s, int resident) {
  const sph_pairs *p = &s->pairs;
  const size_t F = p->cap_nf, Q = p->cap_nq, NF = p->nf;
  const size_t NQ = p->nq < s->cells.nbactive ? p->nq : s->cells.nbactive;
  const size_t F_in_use = NF, Q_in_use = NQ;
  size_t bytes = p->b_friction ? s->b.n * sizeof *p->b_friction : 0;
#define BYTES(member, rows, written, slots)                                                        \
  if (p->member)                                                                                   \
    bytes += resident ? WRITTEN_##written(member, rows##_in_use, slots)                            \
                      : (rows) * (size_t)(slots) * sizeof *p->member;
  SPH_PAIRS_LISTS(BYTES)
  SPH_PAIRS_PACKED(BYTES)
#undef BYTES
  return bytes;
}

/* Sort a short list of indices (almost sorted already: the fluid is kept in
 * cell order) by insertion. */
static inline void sort_indices(uint32_t *a, int n) {
  for (int i = 1; i < n; i++) {
    uint32_t v = a[i];
    int j = i - 1;
    while (j >= 0 && a[j] > v) {
      a[j + 1] = a[j];
      j--;
    }
    a[j + 1] = v;
  }
}

/* Pad a sorted list of n entries to sph_pairs_padded(n) with copies of its
 * last entry (of none for n = 0). */
static inline void pad_list(uint32_t *a, int n) {
  for (int k = n, end = sph_pairs_padded(n); k < end; k++) a[k] = a[n - 1];
}

/* One scan for the pairs within support + skin; returns the largest
 * neighbour counts seen (which may exceed the slots, in which case the lists
 * are incomplete). */
static void scan(lsph_sim *s, double reach2, int *mff, int *mfb, int *mbf) {
  sph_pairs *p = &s->pairs;
  const sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  const sph_cells *g = &s->cells;
  const int sff = p->slots_ff, sfb = p->slots_fb, sbf = p->slots_bf;
  int a = 0, c_ = 0, d = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(max : a, c_)
  for (size_t i = 0; i < f->n; i++) {
    const double xi = f->x[i], yi = f->y[i], zi = f->z[i];
    uint32_t *fj = p->ff_j + i * (size_t)sff, *bj = p->fb_j + i * (size_t)sfb;
    int nff = 0, nfb = 0;
    size_t around[27];
    int na = sph_cells_around(g, g->fcell[i], around);
    for (int q = 0; q < na; q++) {
      size_t c = around[q];
      for (size_t t = g->fstart[c]; t < g->fstart[c + 1]; t++) {
        size_t j = g->fitem[t];
        if (j == i) continue;
        double dx = xi - f->x[j], dy = yi - f->y[j], dz = zi - f->z[j];
        if (dx * dx + dy * dy + dz * dz >= reach2) continue;
        if (nff < sff) fj[nff] = (uint32_t)j;
        nff++;
      }
      for (size_t j = g->bstart[c]; j < g->bend[c]; j++) {
        double dx = xi - b->x[j], dy = yi - b->y[j], dz = zi - b->z[j];
        if (dx * dx + dy * dy + dz * dz >= reach2) continue;
        if (nfb < sfb) bj[nfb] = (uint32_t)j;
        nfb++;
      }
    }
    p->ff_n[i] = nff;
    p->fb_n[i] = nfb;
    if (nff <= sff) {
      sort_indices(fj, nff);
      pad_list(fj, nff);
    }
    if (nfb <= sfb) {
      sort_indices(bj, nfb);
      pad_list(bj, nfb);
    }
    if (nff > a) a = nff;
    if (nfb > c_) c_ = nfb;
  }
#pragma omp parallel for schedule(dynamic, 64) reduction(max : d)
  for (size_t q = 0; q < g->nbactive; q++) {
    size_t j = g->bactive[q];
    uint32_t *fi = p->bf_i + q * (size_t)sbf;
    int n = 0;
    size_t around[27];
    int na = sph_cells_around(g, g->bcell[q], around);
    for (int a2 = 0; a2 < na; a2++) {
      size_t c = around[a2];
      for (size_t t = g->fstart[c]; t < g->fstart[c + 1]; t++) {
        size_t i = g->fitem[t];
        double dx = b->x[j] - f->x[i], dy = b->y[j] - f->y[i], dz = b->z[j] - f->z[i];
        if (dx * dx + dy * dy + dz * dz >= reach2) continue;
        if (n < sbf) fi[n] = (uint32_t)i;
        n++;
      }
    }
    p->bf_n[q] = n;
    if (n <= sbf) sort_indices(fi, n);
    if (n > d) d = n;
  }
  *mff = a;
  *mfb = c_;
  *mbf = d;
}

static int build(lsph_sim *s, lsph_error *e) {
  sph_pairs *p = &s->pairs;
  int rc = sph_cells_bin(s, e);
  if (rc) return rc;
  const size_t nf = s->f.n, nq = s->cells.nbactive;
  if (nf >= UINT32_MAX || s->b.n >= UINT32_MAX)
    return lsph_fail(e, LSPH_EDATA, "scene: more than 2^32 particles");
  const double reach = s->k.support + SPH_PAIRS_SKIN * s->k.h;
  if (!p->slots_ff) {
    /* from the points of a lattice of pitch dp within the reach: 1.3 times
     * them for the fluid (compressed flow packs closer), 0.6 times for the
     * fluid-boundary lists (a wall fills a half space at most, a corner a
     * little more); more are made when a build finds more */
    double R = reach / s->dp;
    double lattice = s->dim == 2 ? M_PI * R * R : 4.0 / 3.0 * M_PI * R * R * R;
    p->slots_ff = sph_pairs_padded((int)(1.3 * lattice) + 8); /* whole padding blocks */
    p->slots_fb = sph_pairs_padded((int)(0.6 * lattice) + 8);
    p->slots_bf = (int)(0.6 * lattice) + 8;
  }
  int force = 0;
  for (;;) {
    if (size_arrays(p, nf, nq, force))
      return lsph_fail(e, LSPH_ENOMEM, "neighbour lists: out of memory");
    p->nf = nf;
    p->nq = nq;
    int mff, mfb, mbf;
    scan(s, reach * reach, &mff, &mfb, &mbf);
    if (mff <= p->slots_ff && mfb <= p->slots_fb && mbf <= p->slots_bf) break;
    /* more neighbours than slots somewhere: widen and scan again */
    if (mff > p->slots_ff) p->slots_ff = sph_pairs_padded(mff + mff / 4 + 4);
    if (mfb > p->slots_fb) p->slots_fb = sph_pairs_padded(mfb + mfb / 4 + 4);
    if (mbf > p->slots_bf) p->slots_bf = mbf + mbf / 4 + 4;
    force = 1;
  }
  const sph_boundary_state *b = &s->b;
  if (grow((void **)&p->b_friction, b->n, sizeof *p->b_friction))
    return lsph_fail(e, LSPH_ENOMEM, "neighbour lists: out of memory");
  for (size_t j = 0; j < b->n; j++) p->b_friction[j] = b->friction[j] ? 1.0 : 0.0;
  const sph_fluid_state *f = &s->f;
  memcpy(p->x_ref, f->x, nf * sizeof *f->x);
  memcpy(p->y_ref, f->y, nf * sizeof *f->y);
  memcpy(p->z_ref, f->z, nf * sizeof *f->z);
  p->valid = 1;
  p->builds++;
  return LSPH_OK;
}

/* 1 when a fluid particle has moved more than skin/2 since the build. */
static int moved_too_far(const lsph_sim *s) {
  const sph_pairs *p = &s->pairs;
  const sph_fluid_state *f = &s->f;
  const double lim = 0.5 * SPH_PAIRS_SKIN * s->k.h, lim2 = lim * lim;
  int far = 0;
#pragma omp parallel for schedule(static) reduction(max : far)
  for (size_t i = 0; i < f->n; i++) {
    double dx = f->x[i] - p->x_ref[i], dy = f->y[i] - p->y_ref[i], dz = f->z[i] - p->z_ref[i];
    if (dx * dx + dy * dy + dz * dz > lim2) far = 1;
  }
  return far;
}

/* Kernel values of the boundary's pairs at the current positions (the
 * fluid's pairs get theirs in the gradient pass, forces.c): W for the wall
 * passes, and F only on obstacle particles, for the obstacle force (the
 * rates take a wall pair's F from the fluid's list). */
static void boundary_kernel_values(lsph_sim *s) {
  sph_pairs *p = &s->pairs;
  const sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  const sph_cells *g = &s->cells;
  const sph_kernel *k = &s->k;
  const double sup2 = k->support2;
  const int sbf = p->slots_bf;
#pragma omp parallel for schedule(static)
  for (size_t q = 0; q < g->nbactive; q++) {
    size_t j = g->bactive[q];
    const uint32_t *fi = p->bf_i + q * (size_t)sbf;
    double *wv = p->bf_w + q * (size_t)sbf, *fv = p->bf_f + q * (size_t)sbf;
    const int obstacle = b->kind[j] == LSPH_BND_OBSTACLE;
    for (int n = 0, nn = p->bf_n[q]; n < nn; n++) {
      size_t i = fi[n];
      double dx = b->x[j] - f->x[i], dy = b->y[j] - f->y[i], dz = b->z[j] - f->z[i];
      double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < sup2) {
        double r = sqrt(r2);
        wv[n] = sph_kernel_w(k, r);
        if (obstacle) fv[n] = sph_kernel_f(k, r);
      } else {
        wv[n] = 0.0;
        if (obstacle) fv[n] = 0.0;
      }
    }
  }
}

int sph_pairs_update(lsph_sim *s, lsph_error *e) {
  sph_pairs *p = &s->pairs;
  if (!p->valid || p->nf != s->f.n || moved_too_far(s)) {
    int rc = build(s, e);
    if (rc) return rc;
  }
  boundary_kernel_values(s);
  return LSPH_OK;
}

int sph_pairs_checkpoint_write(const lsph_sim *s, lsph_file *f, const char *group,
                               lsph_error *e) {
  const sph_pairs *p = &s->pairs;
  if (!p->valid || p->nf != s->f.n) return LSPH_OK;
  int rc = lsph_file_make_group(f, group, e);
  if (rc) return rc;
  const double *c[3] = {p->x_ref, p->y_ref, p->z_ref};
  const char *names[3] = {"x", "y", "z"};
  size_t d1[1] = {p->nf};
  for (int k = 0; k < 3; k++) {
    char path[128];
    snprintf(path, sizeof path, "%s/%s", group, names[k]);
    if ((rc = lsph_file_write_array(f, path, LSPH_F64, 1, d1, c[k], "m",
                                    "fluid positions (working order) at the last build of "
                                    "the neighbour lists", e)))
      return rc;
  }
  return LSPH_OK;
}

int sph_pairs_checkpoint_read(lsph_sim *s, lsph_file *f, const char *group, lsph_error *e) {
  if (!lsph_file_has(f, group)) return LSPH_OK; /* an older file: built from the state */
  const char *names[3] = {"x", "y", "z"};
  double *c[3] = {NULL, NULL, NULL};
  int rc = LSPH_OK;
  for (int k = 0; k < 3 && !rc; k++) {
    char path[128];
    snprintf(path, sizeof path, "%s/%s", group, names[k]);
    size_t dims[2];
    void *buf = NULL;
    rc = lsph_file_read_array(f, path, LSPH_F64, 1, dims, &buf, e);
    if (rc) break;
    c[k] = buf;
    if (dims[0] != s->f.n) {
      rc = lsph_fail(e, LSPH_EDATA, "%s: %s has %zu particles, /fluid %zu", lsph_file_name(f),
                     path, dims[0], s->f.n);
      break;
    }
    for (size_t i = 0; i < s->f.n && !rc; i++)
      if (!isfinite(c[k][i]))
        rc = lsph_fail(e, LSPH_EDATA, "%s: %s has a non-finite value", lsph_file_name(f), path);
  }
  if (!rc) {
    /* build from those positions, as the uninterrupted run did */
    sph_fluid_state *fl = &s->f;
    double *x = fl->x, *y = fl->y, *z = fl->z;
    fl->x = c[0], fl->y = c[1], fl->z = c[2];
    rc = build(s, e);
    fl->x = x, fl->y = y, fl->z = z;
  }
  for (int k = 0; k < 3; k++) free(c[k]);
  return rc;
}

void sph_pairs_free(sph_pairs *p) {
#define FREE_L(member, rows, written, slots) free(p->member);
  SPH_PAIRS_LISTS(FREE_L)
  SPH_PAIRS_PACKED(FREE_L)
#undef FREE_L
  free(p->b_friction);
  memset(p, 0, sizeof *p);
}
