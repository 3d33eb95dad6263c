/* The rest economy (docs/economies.md, "Rest"): a deposit at rest costs
 * little. With freeze_speed V > 0 and T the rest time (rest_time, the
 * window of --until-rest), after every step
 *
 *  - a fluid particle is "moving" when its speed is V or more (a mass
 *    under a net force does not stay below V for long: the window T keeps
 *    a mass at rest at the start, or turning round, from being held);
 *  - a particle that is not moving and has no moving fluid neighbour in its
 *    list (support + skin) adds the step to its still time, any other
 *    starts again from 0;
 *  - a particle still for T is frozen: its velocity is
 *    set to 0, and the fluid passes (forces.c) skip its sums, keeping its
 *    stress, viscosity and density gradient of the last evaluation for its
 *    neighbours and giving it no acceleration and no density rate, so it
 *    holds its place;
 *  - a frozen particle with a moving neighbour is released at once (its
 *    count starts again), so a front that arrives, or a deposit that starts
 *    to slide, is computed in full.
 *
 * What is left out is the creep below V of a still neighbourhood: at most
 * V times the time held. The counters and marks are part of a checkpoint,
 * with the values a held particle keeps for its neighbours, so that a run
 * resumed with the same V repeats the uninterrupted one bit for bit; one
 * resumed without V (or from a file without them) starts with every
 * particle free (the checkpoint's part: run/rest_checkpoint.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "state.h"

void sph_rest_update(lsph_sim *s) {
  const double V = s->c.freeze_speed;
  if (!(V > 0)) return;
  sph_fluid_state *f = &s->f;
  const sph_pairs *P = &s->pairs;
  const size_t n = f->n;
  const double T = s->c.rest_time > 0 ? s->c.rest_time : 0.0, dt = s->dt;
  const double v2 = V * V;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; i++)
    f->moving[i] = f->vx[i] * f->vx[i] + f->vy[i] * f->vy[i] + f->vz[i] * f->vz[i] >= v2;
  size_t frozen = 0;
#pragma omp parallel for schedule(static) reduction(+ : frozen)
  for (size_t i = 0; i < n; i++) {
    int still = !f->moving[i];
    const uint32_t *fj = sph_pairs_ff(P, i);
    for (int k = 0, nn = P->ff_n[i]; k < nn && still; k++)
      if (f->moving[fj[k]]) still = 0;
    if (!still) {
      f->still[i] = 0;
      f->frozen[i] = 0;
      continue;
    }
    if (f->still[i] < T) f->still[i] += dt;
    if (f->still[i] >= T && !f->frozen[i]) {
      f->frozen[i] = 1;
      f->vx[i] = f->vy[i] = f->vz[i] = 0.0;
    }
    frozen += f->frozen[i];
  }
  s->frozen = frozen;
}
