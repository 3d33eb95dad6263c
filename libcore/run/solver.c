/* A run on a pipeline file: read the seeded file (or resume a run file),
 * step the solver, record series, snapshots, maxima and checkpoints, and
 * write /run (docs/file-format.md, docs/solver.md). */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "checkpoint.h"
#include "controls_io.h"
#include "lsph/accuracy.h"
#include "lsph/pipefile.h"
#include "lsph/run.h"
#include "run_ctx.h"
#include "series.h"
#include "lsph/heightfield.h"
#include "state.h"
#include "xdmf.h"

static int note_group(run_ctx *r, const char *g, double t) {
  if (r->ngroups == r->capgroups) {
    size_t c = r->capgroups ? 2 * r->capgroups : 64;
    char **q = realloc(r->groups, c * sizeof *q);
    if (!q) return -1;
    r->groups = q;
    double *u = realloc(r->times, c * sizeof *u);
    if (!u) return -1;
    r->times = u;
    r->capgroups = c;
  }
  r->groups[r->ngroups] = strdup(g);
  r->times[r->ngroups] = t;
  if (!r->groups[r->ngroups]) return -1;
  r->ngroups++;
  return 0;
}

/* The elasto-plastic model's stress beside a state (docs/file-format.md):
 * GROUP/deviatoric_stress (n x 6, Tensor6 order), GROUP/yield_ratio, and the
 * plastic strains GROUP/plastic_shear_strain and plastic_volume_strain. */
static int write_stress(run_ctx *r, const char *group, int which, size_t n, lsph_error *e) {
  double *st = malloc((n ? n : 1) * T_N * sizeof *st), *y = malloc((n ? n : 1) * sizeof *y);
  int rc = !st || !y ? lsph_fail(e, LSPH_ENOMEM, "run: out of memory")
                     : lsph_sim_plastic_state(r->s, which, st, y, e);
  char p[96];
  size_t d2[2] = {n, T_N}, d1[1] = {n};
  snprintf(p, sizeof p, "%s/deviatoric_stress", group);
  if (!rc)
    rc = lsph_file_write_array(r->f, p, LSPH_F64, 2, d2, st, "Pa",
                               "deviatoric stress of the elasto-plastic model, components xx, "
                               "xy, xz, yy, yz, zz (XDMF Tensor6)", e);
  snprintf(p, sizeof p, "%s/yield_ratio", group);
  if (!rc)
    rc = lsph_file_write_array(r->f, p, LSPH_F64, 1, d1, y, "1",
                               "sqrt(J2) / (c + p tan(phi)): 1 on the yield surface, below it "
                               "elastic", e);
  /* the plastic strains (st reused: n x 2 fits in n x 6) */
  if (!rc) rc = lsph_sim_plastic_strain(r->s, st, st + n, e);
  snprintf(p, sizeof p, "%s/plastic_shear_strain", group);
  if (!rc)
    rc = lsph_file_write_array(r->f, p, LSPH_F64, 1, d1, st, "1",
                               "accumulated plastic shear strain (as of the last step's end)", e);
  snprintf(p, sizeof p, "%s/plastic_volume_strain", group);
  if (!rc)
    rc = lsph_file_write_array(r->f, p, LSPH_F64, 1, d1, st + n, "1",
                               "plastic volumetric strain, dilation positive (as of the last "
                               "step's end)", e);
  free(st), free(y);
  return rc;
}

static int write_state(run_ctx *r, const char *group, int which, double t, lsph_error *e) {
  lsph_fluid fl = {0};
  if (lsph_sim_fluid(r->s, which, &fl)) return lsph_fail(e, LSPH_ENOMEM, "run: out of memory");
  lsph_file_remove(r->f, group, e);
  int rc = lsph_file_write_fluid(r->f, group, &fl, e);
  if (!rc) rc = lsph_file_set_attr_f64(r->f, group, "time", 1, &t, e);
  if (!rc && lsph_sim_is_plastic(r->s)) rc = write_stress(r, group, which, fl.n, e);
  lsph_fluid_free(&fl);
  return rc;
}

static int write_snapshot(run_ctx *r, int which, double t, int last_good, lsph_error *e) {
  char g[64];
  snprintf(g, sizeof g, "/run/snapshots/%06ld", r->k.snapshots);
  int rc = write_state(r, g, which, t, e);
  if (!rc && last_good) rc = lsph_file_set_attr_i64(r->f, g, "last_good", 1, e);
  if (rc) return rc;
  r->k.snapshots++;
  if (note_group(r, g, t)) return lsph_fail(e, LSPH_ENOMEM, "run: out of memory");
  return LSPH_OK;
}

/* Everything of /run but the snapshots, which are written as they come. */
static int write_run(run_ctx *r, const char *status, int final, lsph_error *e) {
  int rc;
  if ((rc = sph_series_write(&r->ser, r->f, e)) || (rc = sph_maxima_write(&r->max, r->f, e)) ||
      (rc = sph_checkpoint_write(r->s, &r->k, r->f, e)))
    return rc;
  double t = r->s->time;
  if ((rc = lsph_file_set_attr_str(r->f, "/run", "status", status, e)) ||
      (rc = lsph_file_set_attr_f64(r->f, "/run", "end_time", 1, &t, e)) ||
      (rc = lsph_file_set_attr_i64(r->f, "/run", "steps", r->s->steps, e)) ||
      (rc = lsph_file_set_attr_f64(r->f, "/run", "sound_speed", 1, &r->s->c0, e)) ||
      (rc = lsph_file_set_attr_f64(r->f, "/run", "smoothing_length", 1, &r->s->k.h, e)) ||
      (rc = lsph_file_set_attr_f64(r->f, "/run", "h_max_used", 1, &r->s->h_max, e)) ||
      (rc = lsph_file_set_attr_f64(r->f, "/run", "travel_direction", 3, r->s->direction, e)))
    return rc;
  if (r->s->terrain) { /* the terrain that holds: particle-steps, steps */
    double held[2] = {r->s->terrain_held_total, (double)r->s->terrain_held_steps};
    if ((rc = lsph_file_set_attr_f64(r->f, "/run", "terrain_held", 2, held, e))) return rc;
  }
  double skipped = r->s->evals_total > 0 ? r->s->evals_skipped / r->s->evals_total : 0.0;
  if (r->c.freeze_speed > 0 &&
      (rc = lsph_file_set_attr_f64(r->f, "/run", "rest_skipped_share", 1, &skipped, e)))
    return rc;
  if (final) {
    lsph_file_remove(r->f, "/run/final", e);
    if ((rc = write_state(r, "/run/final", 0, t, e))) return rc;
  }
  return LSPH_OK;
}

/* The run file, with what its XDMF sidecar reads, and beside a file on disk
 * the sidecar itself (libcore/run/xdmf.c). */
static int save(run_ctx *r, const char *path, double t_final, lsph_error *e) {
  const char **g = malloc((r->ngroups + 1) * sizeof *g);
  double *t = malloc((r->ngroups + 1) * sizeof *t);
  if (!g || !t) {
    free(g), free(t);
    return lsph_fail(e, LSPH_ENOMEM, "run: out of memory");
  }
  size_t k = 0;
  for (; k < r->ngroups; k++) g[k] = r->groups[k], t[k] = r->times[k];
  if (lsph_file_has(r->f, "/run/final")) g[k] = "/run/final", t[k] = t_final, k++;
  sph_xdmf_layout lay;
  int rc = sph_xdmf_datasets(r->f, k, g, &lay, e);
  if (!rc) rc = lsph_file_save(r->f, path, e);
  if (!rc && strcmp(path, "-")) {
    char xmf[4096];
    snprintf(xmf, sizeof xmf, "%s.xmf", path);
    rc = sph_xdmf_write(r->f, xmf, path, &lay, k, g, t, e);
  }
  free(g), free(t);
  return rc;
}

/* Once /run holds the run's last state the sim is done with: freed before
 * the output is serialised, so that the save's copies of the file image do
 * not sit beside the particle arrays (the peak resident memory). */
static void release_sim(run_ctx *r) {
  lsph_sim_free(r->s);
  r->s = NULL;
}

static void free_ctx(run_ctx *r) {
  if (r->s) lsph_sim_free(r->s);
  if (r->f) lsph_file_close(r->f);
  sph_series_free(&r->ser);
  sph_maxima_free(&r->max);
  for (size_t k = 0; k < r->ngroups; k++) free(r->groups[k]);
  free(r->groups);
  free(r->times);
}

static void format_eta(double s, char *buf, size_t len) {
  if (!isfinite(s) || s < 0) snprintf(buf, len, "?");
  else if (s < 120) snprintf(buf, len, "%.0fs", s);
  else if (s < 7200) snprintf(buf, len, "%.0fm%02.0fs", floor(s / 60), fmod(s, 60));
  else snprintf(buf, len, "%.0fh%02.0fm", floor(s / 3600), fmod(s / 60, 60));
}

/* Snapshots already in a resumed file, in order. */
static int list_snapshots(run_ctx *r, lsph_error *e) {
  for (long k = 0; k < r->k.snapshots; k++) {
    char g[64];
    snprintf(g, sizeof g, "/run/snapshots/%06ld", k);
    double t = 0;
    if (lsph_file_has(r->f, g)) lsph_file_get_attr_f64(r->f, g, "time", 1, &t, e);
    if (note_group(r, g, t)) return lsph_fail(e, LSPH_ENOMEM, "run: out of memory");
  }
  return LSPH_OK;
}

/* Open the file (the seeded input, or the run file to resume) and take the
 * controls: a resumed run's physics from the file, its stopping and output
 * controls from cin (sph_controls_resume). */
static int open_input(run_ctx *r, const lsph_solver_controls *cin, lsph_error *e) {
  const lsph_run_request *rq = r->rq;
  int rc = lsph_file_load(rq->resume ? rq->resume : rq->input, &r->f, e);
  if (rc) return rc;
  r->name = lsph_file_name(r->f);
  if ((rc = lsph_file_require(r->f, "/boundary", "seeded", e)) ||
      (rc = lsph_file_require(r->f, "/fluid", "seeded", e)) ||
      (rc = lsph_file_require(r->f, "/materials", "seeded", e)))
    return rc;
  r->c = *cin;
  if (!rq->resume) return LSPH_OK;
  if (!lsph_file_has(r->f, "/run/checkpoint"))
    return lsph_fail(e, LSPH_EDATA, "%s: not a run file or checkpoint (no /run/checkpoint)",
                     r->name);
  if ((rc = sph_controls_read(r->f, &r->c, e))) return rc;
  sph_controls_resume(&r->c, cin); /* the stopping and output controls are the caller's */
  return LSPH_OK;
}

/* The sim of the scene read, and the summary's counts; a data error (or a
 * guard at the first state) whose line does not name the file gets its name
 * in front. */
static int build_sim(run_ctx *r, const lsph_meta *meta, const lsph_boundary *b,
                     const lsph_fluid *fl, const lsph_materials *mat, lsph_error *e) {
  lsph_run_summary *sum = r->sum;
  int rc = LSPH_OK;
  if (!fl->n) rc = lsph_fail(e, LSPH_EDATA, "%s: /fluid has no particles", r->name);
  if (!rc) rc = lsph_sim_create(meta->dim, meta->spacing, b, fl, mat, &r->c, &r->s, e);
  r->dp = meta->spacing;
  r->dim = meta->dim;
  for (int a = 0; a < 3; a++) r->origin[a] = meta->origin[a];
  sum->fluid = fl->n;
  sum->boundary = b->n;
  sum->dim = r->dim;
  sum->dp = r->dp;
  if (!rc && r->rq->dry_run)
    sum->release_particles =
        lsph_release_particles_across(fl, b, r->dim, r->dp, sum->release_normal);
  if ((rc == LSPH_EDATA || rc == LSPH_EBLOWUP) && strncmp(e->msg, r->name, strlen(r->name))) {
    char msg[sizeof e->msg];
    snprintf(msg, sizeof msg, "%s", e->msg); /* lsph_fail writes into e->msg */
    lsph_fail(e, rc, "%s: %s", r->name, msg);
  }
  return rc;
}

/* Load: the file, the controls and the scene into a sim. */
static int load(run_ctx *r, const lsph_solver_controls *cin, lsph_error *e) {
  int rc = open_input(r, cin, e);
  if (rc) return rc;
  lsph_meta meta = {0};
  lsph_boundary b = {0};
  lsph_fluid fl = {0};
  lsph_materials mat = {0};
  if (!(rc = lsph_file_get_meta(r->f, &meta, e)) && !(rc = lsph_file_read_boundary(r->f, &b, e)) &&
      !(rc = lsph_file_read_fluid(r->f, "/fluid", &fl, e)) &&
      !(rc = lsph_file_read_materials(r->f, &mat, e)))
    rc = build_sim(r, &meta, &b, &fl, &mat, e);
  lsph_meta_free(&meta);
  lsph_boundary_free(&b);
  lsph_fluid_free(&fl);
  lsph_materials_free(&mat);
  return rc;
}

/* What follows the sim's set-up: the warning of a c0 other than the seed's,
 * the terrain as a height function, the maxima's grids, the first state's
 * statistics and the end the run aims at. */
static int setup(run_ctx *r, lsph_error *e) {
  lsph_sim *s = r->s;
  lsph_run_summary *sum = r->sum;
  r->c = s->c; /* with the derived h_factor */
  /* the seeded density is the hydrostatic state in the EOS of lsph-seed's
   * c0: with another c0 the run's pressure is (c0 / c0_seed)^2 of it */
  double c0_seed = 0;
  if (!r->rq->resume && lsph_file_has_attr(r->f, "/source", "c0") &&
      lsph_file_get_attr_f64(r->f, "/source", "c0", 1, &c0_seed, &(lsph_error){0}) == LSPH_OK &&
      c0_seed > 0 && fabs(s->c0 / c0_seed - 1) > 1e-9)
    lsph_logf(r->lg, LSPH_LOG_WARN,
              "the mass was seeded at rest for c0 = %.6g m/s (/source), this run takes "
              "%.6g m/s: it starts with %.3g times the hydrostatic pressure (give lsph-seed "
              "the run's --gravity and --c0-beta, or lsph-run --c0 %.6g)",
              c0_seed, s->c0, (s->c0 / c0_seed) * (s->c0 / c0_seed), c0_seed);
  if (r->c.terrain_hold &&
      lsph_file_has(r->f, r->dim == 3 ? "/terrain/elevation" : "/terrain/profile")) {
    lsph_heightfield hf;
    lsph_error he = {0};
    if (lsph_heightfield_load(r->f, &hf, &he) == LSPH_OK) {
      if (lsph_sim_set_terrain(s, &hf)) {
        lsph_heightfield_free(&hf);
        return lsph_fail(e, LSPH_ENOMEM, "run: out of memory for the terrain");
      }
    } else
      lsph_logf(r->lg, LSPH_LOG_WARN, "the terrain is not held as a height function: %s", he.msg);
  }
  sum->h = s->k.h;
  sum->c0 = s->c0;
  sum->h_max = s->h_max;
  int rc;
  if (r->dim == 3 && (rc = sph_maxima_init(&r->max, r->f, r->origin, e))) return rc;
  if ((rc = lsph_sim_stats_get(s, &r->st, e))) return rc;
  sum->dt0 = r->st.dt;
  sum->dt0_limit = r->st.dt_limit;
  sum->active_boundary = r->st.active_boundary;
  r->end = r->c.until_rest ? r->c.max_time : r->c.end_time;
  return LSPH_OK;
}

/* The run's start: a resumed run's counters, snapshots, series and maxima
 * from the file, a new run's empty /run; then the controls, the history and
 * the loop's clocks. */
static int start(run_ctx *r, lsph_error *e) {
  const lsph_run_request *rq = r->rq;
  int rc;
  if (rq->resume) {
    if ((rc = sph_checkpoint_read(r->s, &r->k, r->f, e)) || (rc = list_snapshots(r, e)))
      return rc;
    if (lsph_file_has(r->f, "/run/series/time") && (rc = sph_series_read(&r->ser, r->f, e)))
      return rc;
    if ((rc = sph_maxima_read(&r->max, r->f, e))) return rc;
    lsph_file_remove(r->f, "/run/final", e);
  } else {
    lsph_file_remove(r->f, "/run", e);
    if ((rc = lsph_file_make_group(r->f, "/run/snapshots", e))) return rc;
    r->k.next_snapshot = 0.0;
    r->k.next_series = 0.0;
    r->k.below_since = -1.0;
    r->k.last_series_step = -1;
  }
  if ((rc = sph_controls_write(r->f, &r->c, e)) ||
      (rc = lsph_file_append_history(r->f, rq->program ? rq->program : "run", rq->argc,
                                     rq->argv, e)))
    return rc;
  r->wall0 = r->last_progress = r->last_ck = wall_now();
  r->t_start = r->s->time;
  r->steps_start = r->s->steps;
  return LSPH_OK;
}

/* The run's warnings, each once: pairing, and the terrain holding many. */
static void warn_once(run_ctx *r) {
  const lsph_sim *s = r->s;
  const lsph_sim_stats *st = &r->st;
  if (!r->pairing_told && st->paired_share > 0.1) {
    r->pairing_told = 1;
    lsph_logf(r->lg, LSPH_LOG_WARN,
              "pairing at step %ld, t = %.6g s: %.3g%% of the fluid sit closer than dp/4 to "
              "a neighbour (particle %ld is %.3g dp from its nearest); the resolution is "
              "halved there (--kernel wendland does not pair; --pairing-limit F stops the "
              "run)",
              s->steps, s->time, 100.0 * st->paired_share, st->closest_particle,
              st->closest_pair_m / r->dp);
  }
  if (!r->held_told && st->terrain_held > LSPH_TERRAIN_HELD_WARN * (double)s->f.n) {
    r->held_told = 1;
    lsph_logf(r->lg, LSPH_LOG_WARN,
              "the terrain held %.0f particles (%.2g%% of the fluid) in the step to t = %.6g s: "
              "they had gone below the DEM's surface (terrain rougher than dp = %g m "
              "resolves, or a heavy mass pressing its first row into the ground; a finer "
              "spacing says whether it matters: docs/solver.md \"Terrain that holds\")",
              st->terrain_held, 100.0 * st->terrain_held / (double)s->f.n, s->time, r->dp);
  }
}

/* The state into the series, the maxima and a snapshot, when due. */
static int record(run_ctx *r, lsph_error *e) {
  lsph_sim *s = r->s;
  int due = r->c.series_every > 0 ? s->time >= r->k.next_series : 1;
  if (!(s->steps > r->k.last_series_step && due)) return LSPH_OK;
  if (sph_series_add(&r->ser, &r->st))
    return lsph_fail(e, LSPH_ENOMEM, "run: out of memory for the series");
  r->k.last_series_step = s->steps;
  if (r->c.series_every > 0)
    while (r->k.next_series <= s->time) r->k.next_series += r->c.series_every;
  if (r->max.on) {
    lsph_fluid cur = {0};
    if (lsph_sim_fluid(s, 0, &cur) == 0) sph_maxima_update(&r->max, &cur, r->dp, s->time);
    lsph_fluid_free(&cur);
  }
  if (r->c.snapshot_every > 0 && s->time >= r->k.next_snapshot) {
    int rc = write_snapshot(r, 0, s->time, 0, e);
    if (rc) return rc;
    while (r->k.next_snapshot <= s->time) r->k.next_snapshot += r->c.snapshot_every;
  }
  return LSPH_OK;
}

/* Whether the run has reached its end: the time, rest, max-time or
 * max-steps (*status, left as it is for the time). */
static int at_end(run_ctx *r, const char **status) {
  const lsph_sim *s = r->s;
  if (r->c.until_rest) {
    if (r->st.kinetic_energy <= r->c.rest_fraction * r->k.peak_ke) {
      if (r->k.below_since < 0) r->k.below_since = s->time;
      if (s->time - r->k.below_since >= r->c.rest_time) {
        *status = "rest";
        return 1;
      }
    } else
      r->k.below_since = -1.0;
    if (s->time >= r->c.max_time) {
      *status = "max-time";
      return 1;
    }
  } else if ((r->c.end_time > 0 || !r->c.max_steps) && s->time >= r->c.end_time)
    return 1;
  if (r->c.max_steps > 0 && s->steps >= r->c.max_steps) {
    *status = "max-steps";
    return 1;
  }
  return 0;
}

/* A checkpoint every checkpoint_every s of wall time, and one when a stop
 * is asked for (a signal), which then ends the run with LSPH_EINTR
 * (*stopped set). */
static int checkpoint(run_ctx *r, double now, int *stopped, lsph_error *e) {
  const lsph_run_request *rq = r->rq;
  int stop = rq->stop && *rq->stop;
  if (!stop &&
      !(rq->checkpoint && rq->checkpoint_every > 0 && now - r->last_ck >= rq->checkpoint_every))
    return LSPH_OK;
  const char *out = rq->output;
  const char *ck = rq->checkpoint ? rq->checkpoint : (strcmp(out, "-") ? out : NULL);
  int rc;
  if (ck && ((rc = write_run(r, "checkpoint", 0, e)) || (rc = lsph_file_save(r->f, ck, e))))
    return rc;
  r->last_ck = now;
  if (!stop) return LSPH_OK;
  *stopped = 1;
  return lsph_fail(e, LSPH_EINTR, "interrupted at step %ld, t = %.6g s%s%s%s", r->s->steps,
                   r->s->time, ck ? "; continue with --resume " : "", ck ? ck : "",
                   ck ? "" : " (no checkpoint: output is stdout)");
}

/* The progress callback, every half second of wall time: the fraction done
 * and a line of time, rate and ETA; a callback that returns non-zero stops
 * the run (LSPH_EINTR). */
static int progress(run_ctx *r, double now, lsph_error *e) {
  if (!(now - r->last_progress > 0.5)) return LSPH_OK;
  const lsph_sim *s = r->s;
  const double end = r->end;
  r->last_progress = now;
  double rate = (s->steps - r->steps_start) / (now - r->wall0);
  double frac = end > 0 ? s->time / end : 0;
  double eta = (now - r->wall0) * (end - s->time) /
               (s->time - r->t_start > 0 ? s->time - r->t_start : 1e-300);
  if (r->c.max_steps > 0 && (double)s->steps / (double)r->c.max_steps > frac) {
    /* the step count ends the run first */
    frac = (double)s->steps / (double)r->c.max_steps;
    eta = (r->c.max_steps - s->steps) / (rate > 0 ? rate : 1e-300);
  }
  char eb[32], text[160];
  format_eta(eta, eb, sizeof eb);
  snprintf(text, sizeof text, "t = %.4g s, %.0f steps/s, ETA %s", s->time, rate, eb);
  if (lsph_progress(r->lg, frac > 1 ? 1 : frac, text))
    return lsph_fail(e, LSPH_EINTR, "interrupted at step %ld, t = %.6g s", s->steps, s->time);
  return LSPH_OK;
}

/* The step loop: statistics, warnings, records, the end, checkpoints and
 * progress, then the step. The summary gets the steps and the time reached,
 * except when a stop request ends the run. */
static int step_loop(run_ctx *r, const char **status, lsph_error *e) {
  lsph_sim *s = r->s;
  int rc;
  for (;;) {
    if ((rc = lsph_sim_stats_get(s, &r->st, e))) break;
    warn_once(r);
    if (r->st.kinetic_energy > r->k.peak_ke) r->k.peak_ke = r->st.kinetic_energy;
    if ((rc = record(r, e)) || at_end(r, status)) break;
    double now = wall_now();
    int stopped = 0;
    if ((rc = checkpoint(r, now, &stopped, e))) {
      if (stopped) return rc;
      break;
    }
    if ((rc = progress(r, now, e)) || (rc = lsph_sim_step(s, e))) break;
  }
  r->sum->steps = s->steps;
  r->sum->end_time = s->time;
  return rc;
}

/* After a blow-up (LSPH_EBLOWUP): the last good state as the last snapshot,
 * the series, and the guard's line as the status, in the output. */
static int finish_blowup(run_ctx *r, lsph_error *e) {
  lsph_sim *s = r->s;
  const char *out = r->rq->output;
  lsph_error e2 = {0};
  char msg[sizeof e->msg];
  snprintf(msg, sizeof msg, "%s", e->msg);
  snprintf(r->sum->status, sizeof r->sum->status, "%.*s", (int)sizeof r->sum->status - 1, msg);
  double tg = s->have_good ? s->good_time : s->time;
  int wrc = write_snapshot(r, 1, tg, 1, &e2);
  if (!wrc) wrc = write_run(r, msg, 0, &e2);
  const double t_end = s->time;
  release_sim(r);
  if (!wrc) wrc = save(r, out, t_end, &e2);
  if (wrc)
    return lsph_fail(e, LSPH_EBLOWUP, "%s: %s (and the output could not be written: %s)",
                     r->name, msg, e2.msg);
  return lsph_fail(e, LSPH_EBLOWUP, "%s: %s; last good state (t = %.6g s) kept in %s", r->name,
                   msg, tg, strcmp(out, "-") ? out : "stdout");
}

/* The end of a run that reached its end: the log's lines, /run with the
 * final state, and the output. */
static int finish(run_ctx *r, const char *status, lsph_error *e) {
  const lsph_sim *s = r->s;
  const lsph_log *lg = r->lg;
  snprintf(r->sum->status, sizeof r->sum->status, "%s", status);
  lsph_logf(lg, LSPH_LOG_INFO,
            "%s after %ld steps at t = %.6g s (%.3f s wall; neighbour lists built %ld times)",
            status, s->steps, s->time, wall_now() - r->wall0, s->pairs.builds);
  if (s->terrain)
    lsph_logf(lg, LSPH_LOG_INFO, "terrain: %.0f particle-steps put back on the surface, in %ld "
              "of %ld steps", s->terrain_held_total, s->terrain_held_steps, s->steps);
  if (r->c.freeze_speed > 0)
    lsph_logf(lg, LSPH_LOG_INFO, "rest economy: %.1f%% of the particle-evaluations skipped, "
              "%zu particles held at rest at the end", 100.0 * s->evals_skipped /
              (s->evals_total > 0 ? s->evals_total : 1.0), s->frozen);
  int rc = write_run(r, status, 1, e);
  const double t_end = s->time;
  release_sim(r);
  if (!rc) rc = save(r, r->rq->output, t_end, e);
  return rc;
}

/* The driver: load, then the dry run or the run (start, step loop, finish);
 * one cleanup for every way out. */
int lsph_run_file(const lsph_run_request *rq, const lsph_solver_controls *cin,
                  const lsph_log *lg, lsph_run_summary *sum, lsph_error *e) {
  run_ctx r;
  memset(&r, 0, sizeof r);
  memset(sum, 0, sizeof *sum);
  r.rq = rq;
  r.lg = lg;
  r.sum = sum;
  struct rusage ru;
  if (rq->dry_run && !getrusage(RUSAGE_SELF, &ru)) r.base_rss = 1024.0 * (double)ru.ru_maxrss;
  if (rq->threads > 0) omp_set_num_threads(rq->threads);
  const char *status = "completed";
  int rc = load(&r, cin, e);
  if (!rc) rc = setup(&r, e);
  if (!rc && rq->dry_run)
    sph_run_dry_run(&r, e);
  else if (!rc && !(rc = start(&r, e))) {
    rc = step_loop(&r, &status, e);
    if (rc == LSPH_EBLOWUP) rc = finish_blowup(&r, e);
    else if (!rc) rc = finish(&r, status, e);
  }
  free_ctx(&r);
  return rc;
}
