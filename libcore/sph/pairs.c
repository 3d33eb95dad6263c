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
 * written, slots), sized for rows (F: the fluid, Q: the active boundary;
 * PF, PB: the entries of the fluid's fluid and boundary lists) times slots
 * elements of its type, of which a build and an evaluation write (what
 * sph_pairs_bytes counts as resident) every row in use (ALL), in each row
 * its entries (BF the active boundary's, BO those of obstacle particles
 * only: the kernel gradients, which only the obstacle force reads), or the
 * most entries a build has written (FF, FB: the lists are stored back to
 * back from the start of their array; FB at a run's peak, resident 1, is
 * every fluid particle with a boundary list as long as the mean of those
 * that have one, for a mass that spreads over its walls). pack_r is aligned
 * (aligned_alloc, not realloc: its contents are an evaluation's, rewritten
 * before use) and b_friction is sized for the whole boundary (build). */
#define SPH_PAIRS_LISTS(X)                                                                         \
  X(ff_j, PF, FF, 1)                                                                               \
  X(ff_off, F, ALL, 1)                                                                             \
  X(ff_n, F, ALL, 1)                                                                               \
  X(fb_j, PB, FB, 1)                                                                               \
  X(fb_off, F, ALL, 1)                                                                             \
  X(fb_n, F, ALL, 1)                                                                               \
  X(bf_i, Q, BF, p->slots_bf)                                                                      \
  X(bf_w, Q, BF, p->slots_bf)                                                                      \
  X(bf_f, Q, BO, p->slots_bf)                                                                      \
  X(bf_n, Q, ALL, 1)                                                                               \
  X(x_ref, F, ALL, 1)                                                                              \
  X(y_ref, F, ALL, 1)                                                                              \
  X(z_ref, F, ALL, 1)
#define SPH_PAIRS_PACKED(X)                                                                        \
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

/* The per-particle arrays, for nf fluid and nq active boundary particles
 * (with an eighth to spare when they grow). */
static int size_arrays(sph_pairs *p, size_t nf, size_t nq, int force) {
  if (!force && nf <= p->cap_nf && nq <= p->cap_nq) return 0;
  size_t cf = nf > p->cap_nf || force ? nf + nf / 8 + 16 : p->cap_nf;
  size_t cq = nq > p->cap_nq || force ? nq + nq / 8 + 16 : p->cap_nq;
  if (cf < p->cap_nf) cf = p->cap_nf;
  if (cq < p->cap_nq) cq = p->cap_nq;
  const size_t F = cf, Q = cq;
  (void)Q;
#define GROW_ROWS(member, rows, slots)                                                             \
  if (grow((void **)&p->member, (rows) * (size_t)(slots), sizeof *p->member)) return -1;
#define GROW_F(member, slots) GROW_ROWS(member, F, slots)
#define GROW_Q(member, slots) GROW_ROWS(member, Q, slots)
#define GROW_PF(member, slots) /* sized by the build (size_list) */
#define GROW_PB(member, slots)
#define GROW(member, rows, written, slots) GROW_##rows(member, slots)
  SPH_PAIRS_LISTS(GROW)
#undef GROW
#undef GROW_PB
#undef GROW_PF
#undef GROW_Q
#undef GROW_F
#undef GROW_ROWS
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

/* A list array for n entries (with an eighth to spare when it grows; its
 * contents are the build's, written after). */
static int size_list(uint32_t **a, size_t *cap, size_t n) {
  if (n <= *cap && *a) return 0;
  size_t c = n + n / 8 + 64;
  free(*a);
  *a = malloc(c * sizeof **a);
  if (!*a) {
    *cap = 0;
    return -1;
  }
  *cap = c;
  return 0;
}

/* The bytes of the 4 KiB pages that the written part of the rows of a
 * list touches: row r (slots elements of esize bytes from base) written in
 * its first n[r] entries, rows with none written, or for which skip says
 * so, not at all. A page untouched is not resident (the lists are
 * realloc'd, not cleared). */
static size_t touched(const void *base, size_t esize, int slots, const int *n, size_t rows,
                      const lsph_sim *s) {
  const uintptr_t page = 4096;
  uintptr_t last = 0; /* one past the last page counted */
  size_t pages = 0;
  for (size_t r = 0; r < rows; r++) {
    int k = n[r];
    if (k <= 0) continue;
    if (s && s->b.kind[s->cells.bactive[r]] != LSPH_BND_OBSTACLE) continue;
    uintptr_t lo = (uintptr_t)base + r * (size_t)slots * esize, hi = lo + (size_t)k * esize;
    uintptr_t p0 = lo / page, p1 = (hi - 1) / page + 1;
    if (p0 < last) p0 = last;
    if (p1 > p0) pages += p1 - p0, last = p1;
  }
  return pages * page;
}

/* The entries of the fluid's boundary lists at a run's peak: every fluid
 * particle with a list as long as the mean of those that have one (the
 * entries written so far, if more). */
static size_t fb_peak(const sph_pairs *p) {
  size_t with = 0;
  for (size_t i = 0; i < p->nf; i++) with += p->fb_n[i] > 0;
  size_t peak = with ? (size_t)((double)p->len_fb / (double)with * (double)p->nf) : 0;
  return peak > p->high_fb ? peak : p->high_fb;
}

#define WRITTEN_ALL(member, rows_in_use, slots) (rows_in_use) * (size_t)(slots) * sizeof *p->member
#define WRITTEN_FF(member, rows_in_use, slots) p->high_ff * sizeof *p->member
#define WRITTEN_FB(member, rows_in_use, slots)                                                     \
  (resident == 2 ? p->high_fb : fb_peak(p)) * sizeof *p->member
#define WRITTEN_BF(member, rows_in_use, slots)                                                     \
  touched(p->member, sizeof *p->member, slots, p->bf_n, NQ, NULL)
#define WRITTEN_BO(member, rows_in_use, slots)                                                     \
  touched(p->member, sizeof *p->member, slots, p->bf_n, NQ, s)

size_t sph_pairs_bytes(const lsph_sim *s, int resident) {
  const sph_pairs *p = &s->pairs;
  const size_t F = p->cap_nf, Q = p->cap_nq, PF = p->cap_ff, PB = p->cap_fb, NF = p->nf;
  const size_t NQ = p->nq < s->cells.nbactive ? p->nq : s->cells.nbactive;
  const size_t F_in_use = NF, Q_in_use = NQ, PF_in_use = p->len_ff, PB_in_use = p->len_fb;
  (void)PF_in_use, (void)PB_in_use;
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

/* The neighbours of fluid particle i within the reach (squared: reach2),
 * fluid and boundary, in the 3^dim cells around it: counted (ff, fb NULL)
 * or written to ff and fb, at most nff and nfb of them (the counts). */
static inline void fluid_neighbours(const lsph_sim *s, size_t i, double reach2, uint32_t *ff,
                                    uint32_t *fb, int *nff, int *nfb) {
  const sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  const sph_cells *g = &s->cells;
  const double xi = f->x[i], yi = f->y[i], zi = f->z[i];
  const int cff = *nff, cfb = *nfb;
  int a = 0, c = 0;
  size_t around[27];
  int na = sph_cells_around(g, g->fcell[i], around);
  for (int q = 0; q < na; q++) {
    size_t cell = around[q];
    for (size_t t = g->fstart[cell]; t < g->fstart[cell + 1]; t++) {
      size_t j = g->fitem[t];
      if (j == i) continue;
      double dx = xi - f->x[j], dy = yi - f->y[j], dz = zi - f->z[j];
      if (dx * dx + dy * dy + dz * dz >= reach2) continue;
      if (ff && a < cff) ff[a] = (uint32_t)j;
      a++;
    }
    for (size_t j = g->bstart[cell]; j < g->bend[cell]; j++) {
      double dx = xi - b->x[j], dy = yi - b->y[j], dz = zi - b->z[j];
      if (dx * dx + dy * dy + dz * dz >= reach2) continue;
      if (fb && c < cfb) fb[c] = (uint32_t)j;
      c++;
    }
  }
  *nff = a;
  *nfb = c;
}

/* The fluid's lists: the neighbours counted, the lists placed back to back
 * (each padded to whole blocks), then found again and written, sorted and
 * padded. */
static int scan_fluid(lsph_sim *s, double reach2) {
  sph_pairs *p = &s->pairs;
  const size_t nf = s->f.n;
#pragma omp parallel for schedule(dynamic, 64)
  for (size_t i = 0; i < nf; i++) {
    int a = 0, c = 0;
    fluid_neighbours(s, i, reach2, NULL, NULL, &a, &c);
    p->ff_n[i] = a;
    p->fb_n[i] = c;
  }
  size_t lf = 0, lb = 0;
  for (size_t i = 0; i < nf; i++) {
    p->ff_off[i] = lf;
    p->fb_off[i] = lb;
    lf += (size_t)sph_pairs_padded(p->ff_n[i]);
    lb += (size_t)sph_pairs_padded(p->fb_n[i]);
  }
  if (size_list(&p->ff_j, &p->cap_ff, lf) || size_list(&p->fb_j, &p->cap_fb, lb)) return -1;
  p->len_ff = lf;
  p->len_fb = lb;
  if (lf > p->high_ff) p->high_ff = lf;
  if (lb > p->high_fb) p->high_fb = lb;
#pragma omp parallel for schedule(dynamic, 64)
  for (size_t i = 0; i < nf; i++) {
    uint32_t *fj = p->ff_j + p->ff_off[i], *bj = p->fb_j + p->fb_off[i];
    int a = p->ff_n[i], c = p->fb_n[i];
    fluid_neighbours(s, i, reach2, fj, bj, &a, &c);
    /* the same tests as the count's: the same neighbours */
    sort_indices(fj, p->ff_n[i]);
    pad_list(fj, p->ff_n[i]);
    sort_indices(bj, p->fb_n[i]);
    pad_list(bj, p->fb_n[i]);
  }
  return 0;
}

/* The active boundary's lists; returns the largest neighbour count seen
 * (which may exceed the slots, in which case the lists are incomplete). */
static int scan_boundary(lsph_sim *s, double reach2) {
  sph_pairs *p = &s->pairs;
  const sph_fluid_state *f = &s->f;
  const sph_boundary_state *b = &s->b;
  const sph_cells *g = &s->cells;
  const int sbf = p->slots_bf;
  int d = 0;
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
  return d;
}

static int build(lsph_sim *s, lsph_error *e) {
  sph_pairs *p = &s->pairs;
  int rc = sph_cells_bin(s, e);
  if (rc) return rc;
  const size_t nf = s->f.n, nq = s->cells.nbactive;
  if (nf >= UINT32_MAX || s->b.n >= UINT32_MAX)
    return lsph_fail(e, LSPH_EDATA, "scene: more than 2^32 particles");
  const double reach = s->k.support + SPH_PAIRS_SKIN * s->k.h;
  if (!p->slots_bf) {
    /* from the points of a lattice of pitch dp within the reach, 0.6 times
     * them (a wall fills a half space at most, a corner a little more);
     * more are made when a build finds more */
    double R = reach / s->dp;
    double lattice = s->dim == 2 ? M_PI * R * R : 4.0 / 3.0 * M_PI * R * R * R;
    p->slots_bf = (int)(0.6 * lattice) + 8;
  }
  int force = 0;
  for (;;) {
    if (size_arrays(p, nf, nq, force))
      return lsph_fail(e, LSPH_ENOMEM, "neighbour lists: out of memory");
    p->nf = nf;
    p->nq = nq;
    int mbf = scan_boundary(s, reach * reach);
    if (mbf <= p->slots_bf) break;
    /* more neighbours than slots somewhere: widen and scan again */
    p->slots_bf = mbf + mbf / 4 + 4;
    force = 1;
  }
  if (scan_fluid(s, reach * reach))
    return lsph_fail(e, LSPH_ENOMEM, "neighbour lists: out of memory");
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
