#include "checkpoint.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CK "/run/checkpoint"

static const char *cols[7] = {"x", "y", "z", "vx", "vy", "vz", "rho"};

static double *col_of(const lsph_sim *s, int k) {
  const sph_fluid_state *f = &s->f;
  double *c[7] = {f->x, f->y, f->z, f->vx, f->vy, f->vz, f->rho};
  return c[k];
}

/* The rates a pec step begins with (the last step's mid-point's) and what
 * the guards and the series read of that evaluation: kept so that a resumed
 * pec run repeats the uninterrupted one. */
#define NLAG 8
static const char *lag_cols[NLAG] = {"ax", "ay", "az", "drho", "p", "mu", "wall_gap", "near2"};
static const char *lag_units[NLAG] = {"m/s^2", "m/s^2", "m/s^2", "kg/(m^3 s)",
                                      "Pa",    "Pa s",  "m",     "m^2"};

static double *lag_of(const lsph_sim *s, int k) {
  const sph_fluid_state *f = &s->f;
  double *c[NLAG] = {f->ax, f->ay, f->az, f->drho, f->p, f->mu, f->wall_gap, f->near2};
  return c[k];
}

/* The elasto-plastic model's stress (state) and its rate (lagged). */
static const char *stress_cols[T_N] = {"stress_xx", "stress_yy", "stress_zz",
                                       "stress_xy", "stress_xz", "stress_yz"};
static const char *stress_rate_cols[T_N] = {"stress_rate_xx", "stress_rate_yy",
                                            "stress_rate_zz", "stress_rate_xy",
                                            "stress_rate_xz", "stress_rate_yz"};

/* Write n doubles as the column GROUP/NAME. */
static int write_column(lsph_file *f, const char *group, const char *name, size_t n,
                        const double *src, const char *units, const char *desc, lsph_error *e) {
  char p[64];
  snprintf(p, sizeof p, "%s/%s", group, name);
  size_t d1[1] = {n};
  return lsph_file_write_array(f, p, LSPH_F64, 1, d1, src, units, desc, e);
}

int sph_checkpoint_write(const lsph_sim *s, const sph_run_counters *r, lsph_file *f,
                         lsph_error *e) {
  int rc;
  lsph_file_remove(f, CK, e);
  if ((rc = lsph_file_make_group(f, CK, e))) return rc;
  size_t d1[1] = {s->f.n};
  for (int k = 0; k < 7; k++)
    if ((rc = write_column(f, CK, cols[k], s->f.n, col_of(s, k),
                           k < 3 ? "m" : k < 6 ? "m/s" : "kg/m^3",
                           "solver state in its working order", e)))
      return rc;
  if ((rc = lsph_file_write_array(f, CK "/id", LSPH_I64, 1, d1, s->f.id, "1",
                                  "row in /fluid of each working slot", e)))
    return rc;
  for (int t = 0; s->plastic && t < T_N; t++)
    if ((rc = write_column(f, CK, stress_cols[t], s->f.n, s->f.sig[t], "Pa",
                           "deviatoric stress of the elasto-plastic model", e)))
      return rc;
  if (s->lagged) {
    if ((rc = lsph_file_make_group(f, CK "/lagged", e))) return rc;
    for (int k = 0; k < NLAG; k++)
      if ((rc = write_column(f, CK "/lagged", lag_cols[k], s->f.n, lag_of(s, k), lag_units[k],
                             "the last step's mid-point evaluation (pec)", e)))
        return rc;
    for (int t = 0; s->plastic && t < T_N; t++)
      if ((rc = write_column(f, CK "/lagged", stress_rate_cols[t], s->f.n, s->f.dsig[t], "Pa/s",
                             "the last step's mid-point evaluation (pec)", e)))
        return rc;
    if ((rc = write_column(f, CK "/lagged", "wall_kind", s->f.n, s->f.wall_kind, "1",
                           "kind of the nearest surface boundary particle (pec)", e)))
      return rc;
    if ((rc = lsph_file_set_attr_f64(f, CK "/lagged", "obstacle_force", 3, s->obstacle_force, e)))
      return rc;
  }
  /* the lists' and the rest economy's state (pairs.c, rest.c) */
  if ((rc = sph_pairs_checkpoint_write(s, f, CK "/lists", e)) ||
      (rc = sph_rest_checkpoint_write(s, f, CK "/rest", e)))
    return rc;
  double held[2] = {s->terrain_held_total, (double)s->terrain_held_steps};
  if ((rc = lsph_file_set_attr_f64(f, CK, "terrain_held", 2, held, e))) return rc;
  double t = s->time;
  double v[4] = {r->next_snapshot, r->next_series, r->peak_ke, r->below_since};
  if ((rc = lsph_file_set_attr_f64(f, CK, "time", 1, &t, e)) ||
      (rc = lsph_file_set_attr_i64(f, CK, "steps", s->steps, e)) ||
      (rc = lsph_file_set_attr_f64(f, CK, "counters", 4, v, e)) ||
      (rc = lsph_file_set_attr_i64(f, CK, "last_series_step", r->last_series_step, e)) ||
      (rc = lsph_file_set_attr_i64(f, CK, "snapshots", r->snapshots, e)))
    return rc;
  return LSPH_OK;
}

/* Read the column GROUP/NAME of n doubles into dst. */
static int read_column(lsph_file *f, const char *group, const char *name, size_t n, double *dst,
                       lsph_error *e) {
  char p[64];
  snprintf(p, sizeof p, "%s/%s", group, name);
  size_t dims[2];
  void *buf = NULL;
  int rc = lsph_file_read_array(f, p, LSPH_F64, 1, dims, &buf, e);
  if (rc) return rc;
  if (dims[0] != n) {
    free(buf);
    return lsph_fail(e, LSPH_EDATA, "%s: %s has %zu particles, /fluid %zu", lsph_file_name(f), p,
                     dims[0], n);
  }
  memcpy(dst, buf, n * sizeof(double));
  free(buf);
  return LSPH_OK;
}

int sph_checkpoint_read(lsph_sim *s, sph_run_counters *r, lsph_file *f, lsph_error *e) {
  int rc = lsph_file_require(f, CK, "a run file or checkpoint", e);
  if (rc) return rc;
  size_t dims[2];
  void *buf = NULL;
  for (int k = 0; k < 7; k++)
    if ((rc = read_column(f, CK, cols[k], s->f.n, col_of(s, k), e))) return rc;
  for (int t = 0; s->plastic && t < T_N; t++)
    if ((rc = read_column(f, CK, stress_cols[t], s->f.n, s->f.sig[t], e))) return rc;
  if ((rc = lsph_file_read_array(f, CK "/id", LSPH_I64, 1, dims, &buf, e))) return rc;
  int64_t *id = buf;
  /* materials and masses follow the particles' rows */
  double *m = malloc((s->f.n + 1) * sizeof *m);
  int32_t *mat = malloc((s->f.n + 1) * sizeof *mat);
  if (!m || !mat) {
    free(buf), free(m), free(mat);
    return lsph_fail(e, LSPH_ENOMEM, "checkpoint: out of memory");
  }
  for (size_t i = 0; i < s->f.n; i++) {
    size_t o = (size_t)s->f.id[i];
    m[o] = s->f.m[i];
    mat[o] = s->f.mat[i];
  }
  int bad = 0;
  for (size_t i = 0; i < s->f.n; i++) {
    if (id[i] < 0 || (size_t)id[i] >= s->f.n) {
      bad = 1;
      break;
    }
    s->f.id[i] = id[i];
    s->f.m[i] = m[id[i]];
    s->f.mat[i] = mat[id[i]];
  }
  free(buf), free(m), free(mat);
  if (bad) return lsph_fail(e, LSPH_EDATA, "%s: checkpoint ids out of range", lsph_file_name(f));
  double v[4];
  int64_t steps, ls, ns;
  if ((rc = lsph_file_get_attr_f64(f, CK, "time", 1, &s->time, e)) ||
      (rc = lsph_file_get_attr_i64(f, CK, "steps", &steps, e)) ||
      (rc = lsph_file_get_attr_f64(f, CK, "counters", 4, v, e)) ||
      (rc = lsph_file_get_attr_i64(f, CK, "last_series_step", &ls, e)) ||
      (rc = lsph_file_get_attr_i64(f, CK, "snapshots", &ns, e)))
    return rc;
  s->steps = (long)steps;
  if (lsph_file_has_attr(f, CK, "terrain_held")) {
    double held[2];
    if ((rc = lsph_file_get_attr_f64(f, CK, "terrain_held", 2, held, e))) return rc;
    s->terrain_held_total = held[0];
    s->terrain_held_steps = (long)held[1];
  }
  r->next_snapshot = v[0];
  r->next_series = v[1];
  r->peak_ke = v[2];
  r->below_since = v[3];
  r->last_series_step = (long)ls;
  r->snapshots = (long)ns;
  s->evaluated = 0;
  s->lagged = 0;
  s->pairs.valid = 0;
  s->have_good = 0;
  if (s->c.integrator == LSPH_INTEGRATOR_PEC && lsph_file_has(f, CK "/lagged")) {
    for (int k = 0; k < NLAG; k++)
      if ((rc = read_column(f, CK "/lagged", lag_cols[k], s->f.n, lag_of(s, k), e))) return rc;
    for (int t = 0; s->plastic && t < T_N; t++)
      if ((rc = read_column(f, CK "/lagged", stress_rate_cols[t], s->f.n, s->f.dsig[t], e)))
        return rc;
    if (lsph_file_has(f, CK "/lagged/wall_kind") && /* files before it: terrain */
        (rc = read_column(f, CK "/lagged", "wall_kind", s->f.n, s->f.wall_kind, e)))
      return rc;
    if ((rc = lsph_file_get_attr_f64(f, CK "/lagged", "obstacle_force", 3, s->obstacle_force, e)))
      return rc;
    s->lagged = 1;
  }
  if ((rc = sph_rest_checkpoint_read(s, f, CK "/rest", e))) return rc;
  return sph_pairs_checkpoint_read(s, f, CK "/lists", e);
}
