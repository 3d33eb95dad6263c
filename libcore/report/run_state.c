/* Reading a run file for post: the terrain (grid or profile), the initial
 * mass, the chosen state (final or the snapshot nearest a time) and the
 * series. */
#include <hdf5.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "post_internal.h"

void post_run_free(post_run *run) {
  if (run->file) lsph_file_close(run->file);
  lsph_meta_free(&run->meta);
  lsph_grid_free(&run->grid);
  free(run->prof_s);
  free(run->prof_z);
  free(run->prof_x);
  free(run->prof_y);
  lsph_fluid_free(&run->initial);
  lsph_fluid_free(&run->state);
  free(run->t);
  free(run->ke);
  free(run->max_speed);
  free(run->front);
  free(run->rear);
  free(run->front_speed);
  free(run->rear_speed);
  memset(run, 0, sizeof *run);
}

typedef struct snapshot_list {
  size_t n, cap;
  char (*name)[64];
} snapshot_list;

static herr_t list_snapshot(hid_t group, const char *name, const H5L_info_t *info,
                            void *user) {
  (void)group;
  (void)info;
  snapshot_list *l = user;
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 64;
    void *p = realloc(l->name, cap * sizeof *l->name);
    if (!p) return -1;
    l->name = p;
    l->cap = cap;
  }
  snprintf(l->name[l->n++], 64, "%s", name);
  return 0;
}

/* Pick the state group: /run/final, or for a time the nearest of the
 * snapshots and the final state. */
static int choose_state(post_run *run, double at_time, char *group, size_t len,
                        const lsph_log *lg, lsph_error *e) {
  lsph_file *f = run->file;
  const char *name = lsph_file_name(f);
  int has_final = lsph_file_has(f, "/run/final");
  snapshot_list l = {0, 0, NULL};
  if (lsph_file_has(f, "/run/snapshots")) {
    hid_t g = H5Gopen2((hid_t)lsph_file_hid(f), "/run/snapshots", H5P_DEFAULT);
    hsize_t idx = 0;
    herr_t ok = g >= 0 ? H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, &idx, list_snapshot, &l)
                       : -1;
    if (g >= 0) H5Gclose(g);
    if (ok < 0) {
      free(l.name);
      return lsph_fail(e, LSPH_EDATA, "%s: cannot list /run/snapshots", name);
    }
  }
  if (!has_final && l.n == 0) {
    free(l.name);
    return lsph_fail(e, LSPH_EDATA,
                     "%s: the run holds no state (no /run/final and no /run/snapshots)",
                     name);
  }
  int st = LSPH_OK;
  double best_dt = INFINITY, best_time = NAN;
  char best[128] = "";
  if (has_final) {
    double t = NAN;
    if ((st = lsph_file_get_attr_f64(f, "/run/final", "time", 1, &t, e))) goto done;
    snprintf(best, sizeof best, "/run/final");
    best_time = t;
    best_dt = isnan(at_time) ? -1.0 : fabs(t - at_time);
    snprintf(run->state_name, sizeof run->state_name, "final");
  }
  if (isnan(at_time) && has_final) goto done;
  for (size_t i = 0; i < l.n; i++) {
    char path[128];
    double t = NAN;
    snprintf(path, sizeof path, "/run/snapshots/%s", l.name[i]);
    if ((st = lsph_file_get_attr_f64(f, path, "time", 1, &t, e))) goto done;
    /* without a time (and no final state): the latest snapshot */
    double d = isnan(at_time) ? -t : fabs(t - at_time);
    if (d < best_dt) {
      best_dt = d;
      best_time = t;
      snprintf(best, sizeof best, "%s", path);
      snprintf(run->state_name, sizeof run->state_name, "snapshot %.20s", l.name[i]);
    }
  }
  if (isnan(at_time))
    lsph_logf(lg, LSPH_LOG_WARN, "%s: no /run/final (an interrupted run?): using %s", name,
              best);
  else if (fabs(best_time - at_time) > 1e-9 * fmax(1.0, fabs(at_time)))
    lsph_logf(lg, LSPH_LOG_INFO, "--at %g: the nearest state is %s at t = %g s", at_time,
              run->state_name, best_time);
done:
  free(l.name);
  if (!st) {
    snprintf(group, len, "%s", best);
    run->state_time = best_time;
  }
  return st;
}

static int read_optional_series(post_run *run, const char *what, double **out,
                                lsph_error *e) {
  char path[128];
  snprintf(path, sizeof path, "/run/series/%s", what);
  *out = NULL;
  if (!lsph_file_has(run->file, path)) return LSPH_OK;
  size_t n = 0;
  int st = lsph_file_read_array(run->file, path, LSPH_F64, 1, &n, (void **)out, e);
  if (st) return st;
  if (n != run->nseries) {
    free(*out);
    *out = NULL;
    return lsph_fail(e, LSPH_EDATA, "%s: %s has %zu entries but time has %zu",
                     lsph_file_name(run->file), path, n, run->nseries);
  }
  return LSPH_OK;
}

static int read_series(post_run *run, lsph_error *e) {
  if (!lsph_file_has(run->file, "/run/series/time")) return LSPH_OK;
  int st = lsph_file_read_array(run->file, "/run/series/time", LSPH_F64, 1, &run->nseries,
                                (void **)&run->t, e);
  /* times are finite and never decrease (the run appends in order) */
  for (size_t i = 0; !st && i < run->nseries; i++)
    if (!isfinite(run->t[i]) || (i && run->t[i] < run->t[i - 1]))
      st = lsph_fail(e, LSPH_EDATA, "%s: /run/series/time record %zu is %g, %s",
                     lsph_file_name(run->file), i, run->t[i],
                     isfinite(run->t[i]) ? "before the record above it" : "not finite");
  if (!st) st = read_optional_series(run, "kinetic_energy", &run->ke, e);
  if (!st) st = read_optional_series(run, "max_speed", &run->max_speed, e);
  if (!st) st = read_optional_series(run, "front_position", &run->front, e);
  if (!st) st = read_optional_series(run, "rear_position", &run->rear, e);
  if (!st) st = read_optional_series(run, "front_speed", &run->front_speed, e);
  if (!st) st = read_optional_series(run, "rear_speed", &run->rear_speed, e);
  return st;
}

static int read_profile(post_run *run, lsph_error *e) {
  const char *name = lsph_file_name(run->file);
  if (!lsph_file_has(run->file, "/terrain/profile/s"))
    return lsph_fail(e, LSPH_EDATA, "%s: a 2D file without /terrain/profile", name);
  double **dst[4] = {&run->prof_s, &run->prof_z, &run->prof_x, &run->prof_y};
  const char *col[4] = {"s", "z", "x", "y"};
  for (int i = 0; i < 4; i++) {
    char path[64];
    size_t n = 0;
    snprintf(path, sizeof path, "/terrain/profile/%s", col[i]);
    int st = lsph_file_read_array(run->file, path, LSPH_F64, 1, &n, (void **)dst[i], e);
    if (st) return st;
    if (i == 0) run->nprofile = n;
    if (n != run->nprofile || n < 2)
      return lsph_fail(e, LSPH_EDATA, "%s: /terrain/profile has %zu samples in %s", name,
                       n, col[i]);
  }
  size_t n = run->nprofile;
  double ds = (run->prof_s[n - 1] - run->prof_s[0]) / (double)(n - 1);
  if (!(ds > 0.0))
    return lsph_fail(e, LSPH_EDATA, "%s: /terrain/profile/s does not increase", name);
  if (lsph_grid_alloc(&run->grid, (int)n, 1))
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", name);
  double gt[6] = {run->prof_s[0] - 0.5 * ds, ds, 0.0, 0.5, 0.0, -1.0};
  memcpy(run->grid.gt, gt, sizeof gt);
  memcpy(run->grid.z, run->prof_z, n * sizeof *run->grid.z);
  return LSPH_OK;
}

int post_run_read(const char *input, double at_time, post_run *run,
                  const lsph_log *lg, lsph_error *e) {
  memset(run, 0, sizeof *run);
  run->described_volume = NAN;
  run->end_time = NAN;
  run->max_time = run->rest_fraction = NAN;
  run->travel_dir[0] = run->travel_dir[1] = run->travel_dir[2] = NAN;
  int st = lsph_file_load(input, &run->file, e);
  if (st) return st;
  const char *name = lsph_file_name(run->file);
  if ((st = lsph_file_get_meta(run->file, &run->meta, e))) goto fail;
  if ((st = lsph_file_require(run->file, "/run", "a run file", e))) goto fail;
  if ((st = lsph_file_require(run->file, "/fluid", "a run file", e))) goto fail;
  run->has_terrain = lsph_file_has(run->file, "/terrain");
  if (!run->has_terrain) {
    /* a scene built without terrain (lsph-case): the series and the
     * masses only; lsph_post_run refuses the products that need a grid */
  } else if (run->meta.dim == 3) {
    if ((st = lsph_file_require(run->file, "/terrain/elevation", "a 3D run file", e)))
      goto fail;
    if ((st = lsph_file_read_grid(run->file, "/terrain/elevation", &run->grid, e)))
      goto fail;
    if (run->grid.gt[2] != 0.0 || run->grid.gt[4] != 0.0 || !(run->grid.gt[1] > 0.0) ||
        !(run->grid.gt[5] < 0.0)) {
      st = lsph_fail(e, LSPH_EDATA, "%s: /terrain/elevation is not a north-up grid", name);
      goto fail;
    }
  } else if ((st = read_profile(run, e))) {
    goto fail;
  }
  char group[128];
  if ((st = choose_state(run, at_time, group, sizeof group, lg, e))) goto fail;
  if ((st = lsph_file_read_fluid(run->file, "/fluid", &run->initial, e))) goto fail;
  if ((st = lsph_file_read_fluid(run->file, group, &run->state, e))) goto fail;
  if ((st = read_series(run, e))) goto fail;
  lsph_error quiet;
  char *status = lsph_file_get_attr_str(run->file, "/run", "status", &quiet);
  if (status) {
    snprintf(run->run_status, sizeof run->run_status, "%s", status);
    free(status);
  }
  if (lsph_file_get_attr_f64(run->file, "/run", "end_time", 1, &run->end_time, &quiet))
    run->end_time = run->nseries ? run->t[run->nseries - 1] : NAN;
  if (!lsph_file_has_attr(run->file, "/run", "max_time") ||
      lsph_file_get_attr_f64(run->file, "/run", "max_time", 1, &run->max_time, &quiet))
    run->max_time = NAN;
  if (!lsph_file_has_attr(run->file, "/run", "rest_fraction") ||
      lsph_file_get_attr_f64(run->file, "/run", "rest_fraction", 1, &run->rest_fraction,
                             &quiet))
    run->rest_fraction = NAN;
  if (!lsph_file_has_attr(run->file, "/run", "travel_direction") ||
      lsph_file_get_attr_f64(run->file, "/run", "travel_direction", 3, run->travel_dir,
                             &quiet))
    run->travel_dir[0] = run->travel_dir[1] = run->travel_dir[2] = NAN;
  if (!lsph_file_has_attr(run->file, "/run", "terrain_held") ||
      lsph_file_get_attr_f64(run->file, "/run", "terrain_held", 2, run->terrain_held, &quiet))
    run->terrain_held[0] = run->terrain_held[1] = NAN;
  if (lsph_file_has(run->file, "/source") &&
      lsph_file_get_attr_f64(run->file, "/source", "described_volume", 1,
                             &run->described_volume, &quiet))
    run->described_volume = NAN;
  return LSPH_OK;
fail:
  post_run_free(run);
  return st;
}
