/* A run through the file contract (lsph_run_file): the time series and the
 * --until-rest stop.
 *  - A column of viscous water collapsing in a small 2D tank, run with
 *    until_rest (kinetic energy below 1% of its peak for 0.3 s): the run
 *    stops with status "rest", and the series shows the criterion: the last
 *    record above 1% of the peak lies between 0.3 s and 0.3 s plus two steps
 *    before the end.
 *  - dt_limit: every record names one of the three limits of eq (28); in
 *    this run the CFL limit binds, each such dt equals 0.25 h/(c + |v|) at
 *    most 0.25 h / c0; a very viscous column records the viscous limit with
 *    dt = 0.125 h^2 / nu_max.
 *  - front and rear along the travel direction (+x on flat ground): the
 *    rear stays at the back wall, the front runs out to the far wall and
 *    its speed is positive during the surge.
 *  - a blow-up: the driver returns LSPH_EBLOWUP and keeps the last good
 *    state; a data error stays LSPH_EDATA. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lsph/box.h"
#include "lsph/pipefile.h"
#include "lsph/run.h"
#include "test_util.h"

static const double a = 0.1, dp = 0.1 / 16, g = 9.81;

static int write_scene(const char *path, double mu) {
  lsph_error e = {0};
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material w = {"viscous water", 1000, mu, 0, 0, 0, 0.05};
  lsph_materials_add(&mat, &w);
  double size[3] = {3 * a, 0, 0}, lo[3] = {0, 0, 0}, fs[3] = {a, 0, 2 * a};
  int rc = lsph_box_tank(&b, 2, dp, size, 2.6 * a, 3, LSPH_BND_WALL, 1, &e);
  if (!rc) rc = lsph_box_fluid(&f, 2, dp, lo, fs, 0, 1000, g, 0, &e);
  lsph_meta meta = {2, "", {0, 0, 0}, dp};
  lsph_file *file = NULL;
  if (!rc) rc = lsph_file_new(&meta, &file, &e);
  if (!rc) rc = lsph_file_write_boundary(file, &b, &e);
  if (!rc) rc = lsph_file_write_fluid(file, "/fluid", &f, &e);
  if (!rc) rc = lsph_file_write_materials(file, &mat, &e);
  if (!rc) rc = lsph_file_save(file, path, &e);
  CHECK(rc == 0, "scene %s: %s", path, e.msg);
  if (file) lsph_file_close(file);
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
  return rc;
}

typedef struct series {
  size_t n;
  double *t, *dt, *lim, *ke, *front, *rear, *fspeed;
} series;

static double *column(lsph_file *f, const char *name, size_t *n) {
  char p[128];
  snprintf(p, sizeof p, "/run/series/%s", name);
  size_t dims[2];
  void *buf = NULL;
  lsph_error e = {0};
  int rc = lsph_file_read_array(f, p, LSPH_F64, 1, dims, &buf, &e);
  CHECK(rc == 0, "%s: %s", p, e.msg);
  *n = rc ? 0 : dims[0];
  return buf;
}

static void series_read(lsph_file *f, series *s) {
  size_t n[7];
  s->t = column(f, "time", &n[0]);
  s->dt = column(f, "dt", &n[1]);
  s->lim = column(f, "dt_limit", &n[2]);
  s->ke = column(f, "kinetic_energy", &n[3]);
  s->front = column(f, "front_position", &n[4]);
  s->rear = column(f, "rear_position", &n[5]);
  s->fspeed = column(f, "front_speed", &n[6]);
  s->n = n[0];
  for (int k = 1; k < 7; k++) CHECK(n[k] == n[0], "series columns share one length");
}

static void series_free(series *s) {
  free(s->t), free(s->dt), free(s->lim), free(s->ke), free(s->front), free(s->rear);
  free(s->fspeed);
}

static void remove_run(const char *in, const char *out) {
  char x[1100];
  snprintf(x, sizeof x, "%s.xmf", out);
  remove(in);
  remove(out);
  remove(x);
}

static int run(const char *in, const char *out, lsph_solver_controls *c, lsph_run_summary *sum) {
  lsph_run_request rq;
  memset(&rq, 0, sizeof rq);
  rq.input = in;
  rq.output = out;
  rq.program = "test_solver_series";
  lsph_error e = {0};
  int rc = lsph_run_file(&rq, c, NULL, sum, &e);
  CHECK(rc == 0, "run %s: %s", in, e.msg);
  return rc;
}

static void until_rest(const char *dir) {
  char in[1024], out[1024];
  snprintf(in, sizeof in, "%s/settle.h5", dir);
  snprintf(out, sizeof out, "%s/settle_run.h5", dir);
  if (write_scene(in, 5.0)) return;
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.until_rest = 1;
  c.rest_fraction = 0.01;
  c.rest_time = 0.3;
  c.max_time = 5;
  lsph_run_summary sum;
  if (run(in, out, &c, &sum)) return;
  printf("until-rest: %s after %ld steps at t = %.3f s (h %.4g m, c0 %.4g m/s)\n", sum.status,
         sum.steps, sum.end_time, sum.h, sum.c0);
  CHECK(!strcmp(sum.status, "rest"), "status %s", sum.status);
  CHECK(sum.end_time < c.max_time, "stopped before the cap (%.3f s)", sum.end_time);
  lsph_file *f = NULL;
  lsph_error e = {0};
  CHECK(lsph_file_load(out, &f, &e) == 0, "%s: %s", out, e.msg);
  if (!f) return;
  char *st = lsph_file_get_attr_str(f, "/run", "status", &e);
  CHECK(st && !strcmp(st, "rest"), "/run status %s", st ? st : "(none)");
  free(st);
  series s;
  series_read(f, &s);
  CHECK(s.n == (size_t)sum.steps + 1, "a record every step: %zu records, %ld steps", s.n,
        sum.steps);
  double peak = 0, dtmax = 0, h = sum.h, c0 = sum.c0;
  for (size_t i = 0; i < s.n; i++) {
    if (s.ke[i] > peak) peak = s.ke[i];
    if (s.dt[i] > dtmax) dtmax = s.dt[i];
  }
  size_t last_above = 0;
  for (size_t i = 0; i < s.n; i++)
    if (s.ke[i] > c.rest_fraction * peak) last_above = i;
  double t_end = s.t[s.n - 1], t_below = s.t[last_above + 1 < s.n ? last_above + 1 : last_above];
  printf("kinetic energy: peak %.4g J/m, last above 1%% at t = %.3f s, below from "
         "%.3f s, end %.3f s\n", peak, s.t[last_above], t_below, t_end);
  CHECK(last_above + 1 < s.n, "the energy fell below the fraction");
  CHECK(t_end - t_below >= c.rest_time - 1e-12, "below for the rest time: %.4f s",
        t_end - t_below);
  CHECK(t_end - t_below <= c.rest_time + 2 * dtmax, "stopped once the rest time was reached: "
        "%.4f s", t_end - t_below);
  CHECK(fabs(t_end - sum.end_time) < 1e-12, "series ends at the end time");
  /* dt_limit and dt */
  size_t nl[3] = {0, 0, 0}, bad = 0, cfl_bad = 0;
  for (size_t i = 0; i < s.n; i++) {
    int l = (int)s.lim[i];
    if (s.lim[i] != l || l < 0 || l > 2) {
      bad++;
      continue;
    }
    nl[l]++;
    if (l == 0 && s.dt[i] > 0.25 * h / c0 * (1 + 1e-9)) cfl_bad++;
  }
  printf("dt_limit: %zu CFL, %zu viscous, %zu force\n", nl[0], nl[1], nl[2]);
  CHECK(bad == 0, "%zu records with a dt_limit other than 0, 1, 2", bad);
  CHECK(nl[0] > s.n / 2, "water: the CFL limit binds most steps (%zu of %zu)", nl[0], s.n);
  CHECK(cfl_bad == 0, "%zu CFL-bound steps longer than 0.25 h / c0", cfl_bad);
  /* front and rear along +x */
  double fmax = -INFINITY, rmax = -INFINITY, rmin = INFINITY, vmax = 0;
  for (size_t i = 0; i < s.n; i++) {
    if (s.front[i] > fmax) fmax = s.front[i];
    if (s.rear[i] > rmax) rmax = s.rear[i];
    if (s.rear[i] < rmin) rmin = s.rear[i];
    if (s.fspeed[i] > vmax) vmax = s.fspeed[i];
    CHECK(s.front[i] >= s.rear[i], "front ahead of rear");
  }
  printf("front: %.4f m at the start, at most %.4f m; rear between %.4f and %.4f m; front "
         "speed up to %.3f m/s (sqrt(2 g a) = %.3f)\n", s.front[0], fmax, rmin, rmax, vmax,
         sqrt(2 * g * a));
  CHECK(fabs(s.front[0] - (a - dp / 2)) < 1e-9, "initial front at the column face: %.6f",
        s.front[0]);
  CHECK(fmax > 3 * a - 2 * dp, "front reaches the far wall: %.4f", fmax);
  CHECK(rmin > 0 && rmax < 1.5 * dp, "rear stays at the back wall: %.4f-%.4f", rmin, rmax);
  CHECK(vmax > 0.5 * sqrt(2 * g * a), "front speed during the surge: %.3f", vmax);
  series_free(&s);
  lsph_file_close(f);
  remove_run(in, out);
}

static void viscous_limit(const char *dir) {
  char in[1024], out[1024];
  snprintf(in, sizeof in, "%s/honey.h5", dir);
  snprintf(out, sizeof out, "%s/honey_run.h5", dir);
  const double mu = 200;
  if (write_scene(in, mu)) return;
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.end_time = 0.005;
  lsph_run_summary sum;
  if (run(in, out, &c, &sum)) return;
  lsph_file *f = NULL;
  lsph_error e = {0};
  CHECK(lsph_file_load(out, &f, &e) == 0, "%s: %s", out, e.msg);
  if (!f) return;
  series s;
  series_read(f, &s);
  size_t visc = 0, off = 0;
  double h = sum.h;
  for (size_t i = 0; i < s.n; i++) {
    if (s.lim[i] != 1) continue;
    visc++;
    /* nu_max = mu / rho_min; rho stays within 1% of rho0 here */
    double dt_nu = 0.125 * h * h * 1000 / mu;
    if (fabs(s.dt[i] / dt_nu - 1) > 0.01) off++;
  }
  printf("mu = %g Pa s: %zu of %zu steps bound by the viscous limit, dt %.4g s (0.125 h^2 "
         "rho0/mu = %.4g s)\n", mu, visc, s.n, s.dt[0], 0.125 * h * h * 1000 / mu);
  CHECK(visc == s.n, "viscous limit binds every step (%zu of %zu)", visc, s.n);
  CHECK(off == 0, "%zu viscous steps off 0.125 h^2 / nu by more than 1%%", off);
  series_free(&s);
  lsph_file_close(f);
  remove_run(in, out);
}

/* A blow-up through the driver, told by its code: the time-step factors of
 * eq (28) at 5 (tests/cli/run.sh's unstable run) stop the run with
 * LSPH_EBLOWUP, a line naming the file and the guard, and the last good
 * state kept in the output as the last snapshot; a data error (resuming a
 * file that is no run file) stays LSPH_EDATA. lsph-run exits 1 for both
 * (its --help, "Exit status"). */
static void blow_up(const char *dir) {
  char in[1024], out[1024];
  snprintf(in, sizeof in, "%s/unstable.h5", dir);
  snprintf(out, sizeof out, "%s/unstable_run.h5", dir);
  if (write_scene(in, 1e-3)) return;
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.end_time = 0.5;
  c.cfl = 5;
  c.force_factor = 5;
  lsph_run_request rq;
  memset(&rq, 0, sizeof rq);
  rq.input = in;
  rq.output = out;
  rq.program = "test_solver_series";
  lsph_run_summary sum;
  lsph_error e = {0};
  int rc = lsph_run_file(&rq, &c, NULL, &sum, &e);
  printf("unstable: rc %d after %ld steps: %s\n", rc, sum.steps, e.msg);
  CHECK(rc == LSPH_EBLOWUP && e.code == LSPH_EBLOWUP, "stopped as a blow-up: rc %d, code %d "
        "(LSPH_EBLOWUP %d)", rc, e.code, LSPH_EBLOWUP);
  CHECK(lsph_exit_code(rc) == 1, "a blow-up exits 1 (%d)", lsph_exit_code(rc));
  CHECK(!strncmp(e.msg, in, strlen(in)) && strstr(e.msg, ": blow-up at step ") &&
        strstr(e.msg, "; last good state (t = ") && strstr(e.msg, out),
        "the line names the file, the guard and the output: %s", e.msg);
  CHECK(!strncmp(sum.status, "blow-up at step ", 16), "summary status: %s", sum.status);
  lsph_file *f = NULL;
  CHECK(lsph_file_load(out, &f, &e) == 0, "%s: %s", out, e.msg);
  if (f) {
    char g[64], last[64] = "";
    for (int k = 0;; k++) {
      snprintf(g, sizeof g, "/run/snapshots/%06d", k);
      if (!lsph_file_has(f, g)) break;
      snprintf(last, sizeof last, "%s", g);
    }
    int64_t good = 0;
    CHECK(last[0] && lsph_file_get_attr_i64(f, last, "last_good", &good, &e) == 0 && good == 1,
          "the last snapshot (%s) is the last good state", last[0] ? last : "none");
    char *st = lsph_file_get_attr_str(f, "/run", "status", &e);
    CHECK(st && !strncmp(st, "blow-up at step ", 16), "/run status %s", st ? st : "(none)");
    free(st);
    CHECK(!lsph_file_has(f, "/run/final"), "no final state after a blow-up");
    lsph_file_close(f);
  }
  memset(&rq, 0, sizeof rq);
  rq.resume = in;
  rq.output = out;
  rc = lsph_run_file(&rq, &c, NULL, &sum, &e);
  CHECK(rc == LSPH_EDATA && e.code == LSPH_EDATA && strstr(e.msg, "no /run/checkpoint"),
        "a data error is no blow-up: rc %d: %s", rc, e.msg);
  CHECK(lsph_exit_code(rc) == 1, "a data error exits 1 (%d)", lsph_exit_code(rc));
  remove_run(in, out);
}

int main(void) {
  const char *dir = test_tmpdir();
  until_rest(dir);
  viscous_limit(dir);
  blow_up(dir);
  rmdir(dir);
  return test_summary("solver_series");
}
