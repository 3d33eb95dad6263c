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
 * particle free. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"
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

/* A checkpoint keeps for the rest economy the held marks, and the columns
 * of fluid_fields.h marked SPH_CK_REST: the still time, and what a held
 * particle's neighbours read of it from its last evaluation. */
int sph_rest_checkpoint_write(const lsph_sim *s, lsph_file *f, const char *group,
                              lsph_error *e) {
  if (!(s->c.freeze_speed > 0)) return LSPH_OK;
  int rc = lsph_file_make_group(f, group, e);
  if (rc) return rc;
  size_t d1[1] = {s->f.n};
  char path[128];
  snprintf(path, sizeof path, "%s/frozen", group);
  if ((rc = lsph_file_write_array(f, path, LSPH_U8, 1, d1, s->f.frozen, "1",
                                  "held at rest (working order)", e)))
    return rc;
  if ((rc = sph_checkpoint_write_columns(s, SPH_CK_REST, f, group, e))) return rc;
  /* the counts of the rest_skipped_share, less an evaluation of the
   * current state (pc, for the series) that a resumed run does again */
  const int again = s->evaluated && !s->lagged;
  double ev[2] = {s->evals_total - (again ? (double)s->f.n : 0.0),
                  s->evals_skipped - (again ? (double)s->frozen : 0.0)};
  return lsph_file_set_attr_f64(f, group, "evaluations", 2, ev, e);
}

int sph_rest_checkpoint_read(lsph_sim *s, lsph_file *f, const char *group, lsph_error *e) {
  sph_fluid_state *fl = &s->f;
  const size_t n = fl->n;
  memset(fl->frozen, 0, n);
  memset(fl->still, 0, n * sizeof *fl->still);
  s->frozen = 0;
  if (!(s->c.freeze_speed > 0) || !lsph_file_has(f, group)) return LSPH_OK;
  char path[128];
  size_t dims[2];
  void *buf = NULL;
  snprintf(path, sizeof path, "%s/frozen", group);
  int rc = lsph_file_read_array(f, path, LSPH_U8, 1, dims, &buf, e);
  if (rc) return rc;
  if (dims[0] != n) {
    free(buf);
    return lsph_fail(e, LSPH_EDATA, "%s: %s has %zu particles, /fluid %zu", lsph_file_name(f),
                     path, dims[0], n);
  }
  const uint8_t *fz = buf;
  size_t frozen = 0;
  for (size_t i = 0; i < n; i++) frozen += (fl->frozen[i] = fz[i] != 0);
  free(buf);
  if ((rc = sph_checkpoint_read_columns(s, SPH_CK_REST, f, group, e))) return rc;
  s->frozen = frozen;
  double ev[2];
  if ((rc = lsph_file_get_attr_f64(f, group, "evaluations", 2, ev, e))) return rc;
  s->evals_total = ev[0];
  s->evals_skipped = ev[1];
  return LSPH_OK;
}
