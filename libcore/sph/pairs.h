/* Neighbour lists of one evaluation: for every fluid particle its fluid and
 * boundary neighbours within the kernel support, and for every active
 * boundary particle its fluid neighbours, each with the kernel values the
 * passes need. Built once per evaluation from the cell lists (one scan of
 * the 3^dim cells around each particle) and then read by every pass of that
 * evaluation, so that the cell scan and the square roots are done once
 * instead of once a pass. Pairs are stored in cell-scan order, the order the
 * sums are taken in, so the sums do not depend on the thread count.
 *
 * Storage is a fixed number of slots per particle (grown, and the build
 * redone, when a particle has more neighbours than slots). */
#ifndef LSPH_SPH_PAIRS_H
#define LSPH_SPH_PAIRS_H

#include <stddef.h>
#include <stdint.h>

#include "lsph/status.h"

typedef struct sph_pairs {
  size_t nf, nq;                /* fluid particles, active boundary particles */
  size_t cap_nf, cap_nq;        /* particles the arrays were sized for */
  int slots_ff, slots_fb, slots_bf; /* slots per particle */
  /* fluid i: fluid neighbours ff_j[i*slots_ff + k], k < ff_n[i] */
  uint32_t *ff_j;
  double *ff_f;                 /* (dW/dr)/r */
  int *ff_n;
  /* fluid i: boundary neighbours (sorted boundary index) */
  uint32_t *fb_j;
  double *fb_f;
  int *fb_n;
  /* active boundary q: fluid neighbours */
  uint32_t *bf_i;
  double *bf_w, *bf_f;          /* W and (dW/dr)/r */
  int *bf_n;
} sph_pairs;

struct lsph_sim;
int sph_pairs_build(struct lsph_sim *s, lsph_error *e);
void sph_pairs_free(sph_pairs *p);

#endif
