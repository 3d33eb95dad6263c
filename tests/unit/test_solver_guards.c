/* Every guard of lsph-run provoked on purpose (docs/solver.md, "Guards"):
 * each stops the run with LSPH_EBLOWUP (the code, not the message, tells a
 * blow-up from other errors; lsph-run exits 1 for it) and one message naming the step, the
 * time, the particle (its row) and the cause, and the last good state stays
 * available. A 2D water column in a tank (a = 0.2 m, dp = a/10) is the scene;
 * one particle or one control is spoiled per case (pairing: every other
 * particle moved to 0.1 dp of its neighbour). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/box.h"
#include "lsph/run.h"
#include "test_util.h"

static const double a = 0.2, dp = 0.02, g = 9.81;

typedef void (*spoil_fn)(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c);

/* Build the scene, spoil it, step up to `steps` times; returns the status and
 * leaves the message in e. *good_finite: the last good state is finite. */
static int provoke(spoil_fn spoil, int steps, lsph_error *e, int *good_finite, long *at) {
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material water = {"water", 1000, 1e-3, 0, 0, 0, 0.05};
  double size[3] = {4 * a, 0, 0}, lo[3] = {0, 0, 0}, fs[3] = {a, 0, 2 * a};
  lsph_box_tank(&b, 2, dp, size, 2.6 * a, 3, LSPH_BND_WALL, 1, e);
  lsph_box_fluid(&f, 2, dp, lo, fs, 0, 1000, g, 0, e);
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.rheology = LSPH_RHEO_NEWTONIAN;
  spoil(&f, &mat, &c);
  if (!mat.n) lsph_materials_add(&mat, &water);
  lsph_sim *s = NULL;
  int rc = lsph_sim_create(2, dp, &b, &f, &mat, &c, &s, e);
  *good_finite = 1;
  *at = -1;
  for (int k = 0; !rc && k < steps; k++) rc = lsph_sim_step(s, e);
  if (s) {
    lsph_sim_stats st;
    lsph_error e2 = {0};
    if (lsph_sim_stats_get(s, &st, &e2) == 0) *at = st.steps;
    lsph_fluid good = {0};
    if (lsph_sim_fluid(s, 1, &good) == 0) {
      for (size_t i = 0; i < good.n; i++)
        if (!isfinite(good.x[i]) || !isfinite(good.z[i]) || !isfinite(good.vx[i]))
          *good_finite = 0;
      lsph_fluid_free(&good);
    }
    lsph_sim_free(s);
  }
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
  return rc;
}

static void nothing(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  (void)f, (void)m, (void)c;
}
static void nan_velocity(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  (void)m, (void)c;
  f->vx[7] = NAN;
}
static void tight_band(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  (void)f, (void)m;
  c->density_band = 1e-9; /* the column's own hydrostatic compression exceeds it */
}
static void below_floor(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  (void)m, (void)c;
  f->z[3] = -1.5 * dp; /* the floor surface is at 0, its first layer at -dp/2 */
}
static void outside(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  (void)m, (void)c;
  f->x[5] = 10.0; /* the tank is 0.8 m long */
}
static void stiff(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  (void)f, (void)c;
  lsph_material tar = {"stiff", 1000, 1e9, 0, 0, 0, 0.05};
  lsph_materials_add(m, &tar);
}
static void unstable(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  (void)f, (void)m;
  c->cfl = 5;
  c->force_factor = 5;
}

static void paired_unguarded(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  (void)m, (void)c;
  for (size_t i = 1; i < f->n; i += 2) { /* every other particle onto its neighbour */
    f->x[i] = f->x[i - 1] + 0.1 * dp;
    f->z[i] = f->z[i - 1];
  }
}
static void paired(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  paired_unguarded(f, m, c);
  c->pairing_limit = 0.1;
}
static void few_paired(lsph_fluid *f, lsph_materials *m, lsph_solver_controls *c) {
  (void)m;
  for (size_t i = 1; i < f->n / 10; i += 2) { /* 5% of the fluid: within the limit */
    f->x[i] = f->x[i - 1] + 0.1 * dp;
    f->z[i] = f->z[i - 1];
  }
  c->pairing_limit = 0.1;
}

static void expect(const char *name, spoil_fn spoil, int steps, const char *cause) {
  lsph_error e = {0};
  int good = 0;
  long at = 0;
  int rc = provoke(spoil, steps, &e, &good, &at);
  printf("%-22s rc %d: %s\n", name, rc, rc ? e.msg : "(ran)");
  if (!cause) {
    CHECK(rc == 0, "%s: ran without a guard: %s", name, e.msg);
    return;
  }
  CHECK(rc == LSPH_EBLOWUP, "%s: stopped as a blow-up (rc %d, LSPH_EBLOWUP is %d)", name, rc,
        LSPH_EBLOWUP);
  CHECK(e.code == LSPH_EBLOWUP, "%s: the record's code is the blow-up's (%d)", name, e.code);
  CHECK(lsph_exit_code(rc) == 1, "%s: exit status 1, as lsph-run --help says (%d)", name,
        lsph_exit_code(rc));
  CHECK(strstr(e.msg, cause) != NULL, "%s: the cause '%s' is named: %s", name, cause, e.msg);
  CHECK(strchr(e.msg, '\n') == NULL, "%s: one line", name);
  CHECK(good, "%s: the last good state is finite", name);
  if (strncmp(e.msg, "blow-up at step ", 16) == 0) {
    long step = -1, id = -1;
    double t = -1;
    const char *p = strstr(e.msg, "fluid particle ");
    CHECK(sscanf(e.msg, "blow-up at step %ld, t = %lf", &step, &t) == 2 && step >= 0 && t >= 0,
          "%s: step and time named", name);
    CHECK(p && sscanf(p, "fluid particle %ld", &id) == 1 && id >= 0, "%s: particle named", name);
  }
}

int main(void) {
  expect("intact", nothing, 20, NULL);
  expect("non-finite velocity", nan_velocity, 5, "non-finite position, velocity or density");
  expect("density band", tight_band, 5, "outside 1e-07% of rho0");
  expect("through the floor", below_floor, 5, "went through the boundary");
  expect("out of the domain", outside, 5, "left the domain");
  expect("time-step collapse", stiff, 5, "the time step collapsed");
  expect("unstable time step", unstable, 400, "blow-up at step");
  expect("pairing", paired, 5, "closer than dp/4 to a neighbour, above the pairing limit");
  expect("pairing, no limit (default)", paired_unguarded, 5, NULL);
  expect("pairing, 5% paired", few_paired, 5, NULL);
  return test_summary("solver_guards");
}
