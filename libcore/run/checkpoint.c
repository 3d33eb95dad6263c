#include "checkpoint.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CK "/run/checkpoint"

/* Write n doubles as the column GROUP/NAME. */
static int write_column(lsph_file *f, const char *group, const char *name, size_t n,
                        const double *src, const char *units, const char *desc, lsph_error *e) {
  char p[128];
  snprintf(p, sizeof p, "%s/%s", group, name);
  size_t d1[1] = {n};
  return lsph_file_write_array(f, p, LSPH_F64, 1, d1, src, units, desc, e);
}

/* Read the column GROUP/NAME of n doubles into dst. */
static int read_column(lsph_file *f, const char *group, const char *name, size_t n, double *dst,
                       lsph_error *e) {
  char p[128];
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

/* what each group's columns are, after the field's own description */
static const char *group_note(int group) {
  return group == SPH_CK_LAGGED ? "the last step's mid-point evaluation (pec), working order"
       : group == SPH_CK_REST   ? "what a particle held at rest keeps, working order"
                                : "working order";
}

/* A vector's component suffix: x, y, z or xx, yy, zz, xy, xz, yz. */
static const char *component(int n, int k) {
  static const char *xyz[3] = {"x", "y", "z"};
  static const char *t[T_N] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  return n == 3 ? xyz[k] : t[k];
}

/* One field's columns: write (dir 0) or read (dir 1). */
static int field_columns(int dir, lsph_file *f, int group, int since, const char *path,
                         const char *col, int n, double **arrays, size_t count,
                         const char *units, const char *desc, lsph_error *e) {
  char name[64], d[256];
  snprintf(d, sizeof d, "%s; %s", desc, group_note(group));
  for (int k = 0; k < n; k++) {
    if (n == 1) snprintf(name, sizeof name, "%s", col);
    else snprintf(name, sizeof name, "%s_%s", col, component(n, k));
    int rc;
    if (dir == 0)
      rc = write_column(f, path, name, count, arrays[k], units, d, e);
    else {
      char full[128];
      snprintf(full, sizeof full, "%s/%s", path, name);
      if (since && !lsph_file_has(f, full)) continue; /* written before the column */
      rc = read_column(f, path, name, count, arrays[k], e);
    }
    if (rc) return rc;
  }
  return LSPH_OK;
}

static int group_columns(int dir, const lsph_sim *s, int group, lsph_file *f, const char *path,
                         lsph_error *e) {
  const sph_fluid_state *fl = &s->f;
  int rc = LSPH_OK;
#define CK_SCALAR(type, name, n_, model, kept, ck, col, units, desc)                            \
  _Static_assert(!(ck) || sizeof(type) == sizeof(double), "a checkpoint column is of doubles"); \
  if (!rc && ((ck) & group) && (model == SPH_ALL || s->plastic)) {                              \
    double *a[1] = {(double *)(void *)fl->name};                                                \
    rc = field_columns(dir, f, group, (ck) & SPH_CK_SINCE, path, col, 1, a, fl->n, units,   \
                       desc, e);                                                              \
  }
#define CK_VECTOR(type, name, n_, model, kept, ck, col, units, desc)                            \
  _Static_assert(!(ck) || sizeof(type) == sizeof(double), "a checkpoint column is of doubles"); \
  if (!rc && ((ck) & group) && (model == SPH_ALL || s->plastic))                                \
    rc = field_columns(dir, f, group, (ck) & SPH_CK_SINCE, path, col, n_,                   \
                       (double **)(void *)fl->name, fl->n, units, desc, e);
  SPH_FLUID_SCALARS(CK_SCALAR)
  SPH_FLUID_VECTORS(CK_VECTOR)
#undef CK_SCALAR
#undef CK_VECTOR
  return rc;
}

int sph_checkpoint_write_columns(const lsph_sim *s, int group, lsph_file *f, const char *path,
                                 lsph_error *e) {
  return group_columns(0, s, group, f, path, e);
}

int sph_checkpoint_read_columns(lsph_sim *s, int group, lsph_file *f, const char *path,
                                lsph_error *e) {
  return group_columns(1, s, group, f, path, e);
}

int sph_checkpoint_write(const lsph_sim *s, const sph_run_counters *r, lsph_file *f,
                         lsph_error *e) {
  int rc;
  lsph_file_remove(f, CK, e);
  if ((rc = lsph_file_make_group(f, CK, e))) return rc;
  size_t d1[1] = {s->f.n};
  if ((rc = sph_checkpoint_write_columns(s, SPH_CK_STATE, f, CK, e)) ||
      (rc = lsph_file_write_array(f, CK "/id", LSPH_I64, 1, d1, s->f.id, "1",
                                  "row in /fluid of each working slot", e)))
    return rc;
  if (s->lagged) {
    /* the rates a pec step begins with (the last step's mid-point's) and
     * what the guards and the series read of that evaluation: kept so that
     * a resumed pec run repeats the uninterrupted one */
    if ((rc = lsph_file_make_group(f, CK "/lagged", e)) ||
        (rc = sph_checkpoint_write_columns(s, SPH_CK_LAGGED, f, CK "/lagged", e)) ||
        (rc = lsph_file_set_attr_f64(f, CK "/lagged", "obstacle_force", 3, s->obstacle_force, e)))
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

int sph_checkpoint_read(lsph_sim *s, sph_run_counters *r, lsph_file *f, lsph_error *e) {
  int rc = lsph_file_require(f, CK, "a run file or checkpoint", e);
  if (rc) return rc;
  size_t dims[2];
  void *buf = NULL;
  if ((rc = sph_checkpoint_read_columns(s, SPH_CK_STATE, f, CK, e))) return rc;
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
    if ((rc = sph_checkpoint_read_columns(s, SPH_CK_LAGGED, f, CK "/lagged", e))) return rc;
    if ((rc = lsph_file_get_attr_f64(f, CK "/lagged", "obstacle_force", 3, s->obstacle_force, e)))
      return rc;
    s->lagged = 1;
  }
  if ((rc = sph_rest_checkpoint_read(s, f, CK "/rest", e))) return rc;
  return sph_pairs_checkpoint_read(s, f, CK "/lists", e);
}
