/* Neighbour lists (Verlet lists with a skin): for every fluid particle its
 * fluid and boundary neighbours within the kernel support plus a skin, and
 * for every active boundary particle (one within support + skin of fluid)
 * its fluid neighbours. The lists are built from the cell lists (one scan of
 * the 3^dim cells of edge support + skin around each particle) and kept
 * while no fluid particle has moved more than skin/2 since, so that no pair
 * can come within the support unlisted; they are rebuilt after the fluid is
 * reordered. The lists of the fluid hold indices only: every pass computes
 * the kernel factor of a fluid particle's pair from the current positions
 * (chunk_factors, forces.c), which took no more time than keeping them,
 * 8 bytes a pair (docs/performance.md, "Memory"); the boundary's lists keep W (and
 * F on obstacle particles), computed once an evaluation in
 * sph_pairs_update. A listed pair beyond the support gets W = 0 and F = 0
 * and adds exactly nothing to any sum.
 *
 * Each list is sorted by neighbour index, the order the sums are taken in,
 * so a sum depends not on the thread count. It does depend on when the
 * lists were built, in its last bits: the SIMD loops add a list's entries in
 * lanes (entry k in lane k mod 8), and the pairs of the skin, which add
 * exact zeros, shift the entries after them from lane to lane. A checkpoint
 * therefore keeps the positions of the last build, and a resumed run builds
 * its lists from them: the lists the uninterrupted run holds, so that it
 * repeats that run bit for bit.
 *
 * The fluid's lists are stored back to back in one array each (ff_j,
 * fb_j; row i from ff_off[i], fb_off[i]), sized by a first scan that
 * counts each particle's neighbours: a particle takes the entries it has,
 * and one with no wall near takes none of the boundary array. The lists of
 * a fluid particle (ff, fb) are padded to a multiple of SPH_PAIRS_BLOCK
 * entries with copies of their last entry, which the passes give F = 0, so
 * that a SIMD loop over a list runs in whole blocks (forces.c). The active
 * boundary's lists (bf) have a fixed number of slots per particle (grown,
 * and the scan redone, when a particle has more neighbours than slots). */
#ifndef LSPH_SPH_PAIRS_H
#define LSPH_SPH_PAIRS_H

#include <stddef.h>
#include <stdint.h>

#include "lsph/status.h"

typedef struct sph_pairs {
  size_t nf, nq;                /* fluid particles, active boundary particles */
  size_t cap_nf, cap_nq;        /* particles the arrays were sized for */
  size_t cap_ff, cap_fb;        /* entries ff_j and fb_j were sized for */
  size_t len_ff, len_fb;        /* entries of the last build (padded lists) */
  size_t high_ff, high_fb;      /* the most entries a build has written */
  int slots_bf;                 /* slots per active boundary particle */
  /* fluid i: fluid neighbours ff_j[ff_off[i] + k], k < ff_n[i]
   * (sph_pairs_ff) */
  uint32_t *ff_j;
  size_t *ff_off;
  int *ff_n;
  /* fluid i: boundary neighbours (sorted boundary index), fb_j[fb_off[i] +
   * k], k < fb_n[i] (sph_pairs_fb) */
  uint32_t *fb_j;
  size_t *fb_off;
  int *fb_n;
  /* active boundary q: fluid neighbours */
  uint32_t *bf_i;
  double *bf_w, *bf_f;          /* W, and (dW/dr)/r on obstacle particles only */
  int *bf_n;
  /* per fluid particle, 24 doubles on three 64-byte lines, the values a
   * pass takes of a neighbour, packed so that a block of 8 neighbours is
   * loaded as 8 rows (forces.c): x y z vx vy vz m/rho rho, written by the
   * gradient pass and read by both | grho (3) c p/rho^2 m mu 0 | tau/rho^2
   * (6) 0 0, written by the rates pass */
  double *pack_r;
  /* per boundary particle: 1 on a friction wall, else 0 (the friction flag
   * as a double, which a SIMD pair loop can gather; set at each build) */
  double *b_friction;
  /* fluid positions at the last build; valid: the lists may be used */
  double *x_ref, *y_ref, *z_ref;
  int valid;
  long builds;                  /* lists built so far (for the docs' counts) */
} sph_pairs;

struct lsph_sim;
/* The padding block of the fluid's lists: 8 pairs, one AVX-512 vector of
 * doubles. */
#define SPH_PAIRS_BLOCK 8
/* The entries a list of n neighbours takes with its padding. */
static inline int sph_pairs_padded(int n) {
  return (n + SPH_PAIRS_BLOCK - 1) / SPH_PAIRS_BLOCK * SPH_PAIRS_BLOCK;
}
/* The lists of fluid particle i: its fluid neighbours, its boundary
 * neighbours. */
static inline const uint32_t *sph_pairs_ff(const sph_pairs *p, size_t i) {
  return p->ff_j + p->ff_off[i];
}
static inline const uint32_t *sph_pairs_fb(const sph_pairs *p, size_t i) {
  return p->fb_j + p->fb_off[i];
}
/* Fetch the cache lines of a row of the lists ahead of its use, to read
 * (write 0) or to write (write 1, a constant). Always inlined, and so must
 * be any function around it: GCC takes a function of prefetches and loads
 * as pure and drops a call to it whose result goes unused. */
#define SPH_PREFETCH_INLINE static inline __attribute__((always_inline))
SPH_PREFETCH_INLINE void sph_pairs_prefetch(const void *row, size_t bytes, const int write) {
  const uintptr_t a = (uintptr_t)row;
  for (uintptr_t c = a & ~(uintptr_t)63; c < a + bytes; c += 64)
    if (write)
      __builtin_prefetch((const void *)c, 1);
    else
      __builtin_prefetch((const void *)c, 0);
}
/* The skin of the lists: a fraction of the smoothing length h. */
#define SPH_PAIRS_SKIN 0.2
/* Rebuild the lists when needed and compute the kernel values of every
 * listed pair from the current positions. */
int sph_pairs_update(struct lsph_sim *s, lsph_error *e);
void sph_pairs_free(sph_pairs *p);
/* The bytes the lists hold: resident 1, the pages a run writes by its
 * peak (what peak RSS sees); 2, the pages written by the builds so far
 * (exact after the first); 0, the capacity as sized. */
size_t sph_pairs_bytes(const struct lsph_sim *s, int resident);
/* A checkpoint's part (GROUP): the fluid positions at the last build (none
 * while the lists are not valid); read, the lists built from them (a file
 * without GROUP: nothing, the next update builds from the state). */
struct lsph_file;
int sph_pairs_checkpoint_write(const struct lsph_sim *s, struct lsph_file *f, const char *group,
                               lsph_error *e);
int sph_pairs_checkpoint_read(struct lsph_sim *s, struct lsph_file *f, const char *group,
                              lsph_error *e);

#endif
