/* The rest economy's part of a checkpoint (sph/rest.c, docs/economies.md
 * "Rest"): written when it is on; read only when the resumed run has it
 * on, else every particle starts free. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"
#include "state.h"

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
