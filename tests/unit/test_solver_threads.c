/* Results do not depend on the thread count beyond round-off: the same small
 * scenes (a 2D dam break in water, a 3D Cross-model block on a friction
 * plate) stepped with 1 and with 2 OpenMP threads end in the same state.
 * Every sum of the solver is a gather in a fixed neighbour order, so the
 * states are expected to agree to the last bit; the check allows round-off
 * (1e-12 relative to the scene size). Both integrators (pc, pec). */
#include <math.h>
#include <omp.h>
#include <stdlib.h>

#include "lsph/box.h"
#include "lsph/run.h"
#include "test_util.h"

typedef struct scene {
  int dim;
  double dp;
  lsph_boundary b;
  lsph_fluid f;
  lsph_materials mat;
  lsph_solver_controls c;
} scene;

static void dam_break(scene *sc) {
  lsph_error e = {0};
  const double a = 0.2, dp = a / 20;
  sc->dim = 2;
  sc->dp = dp;
  lsph_material water = {"water", 1000, 1e-3, 0, 0, 0, 0.05};
  lsph_materials_add(&sc->mat, &water);
  double size[3] = {4 * a, 0, 0}, lo[3] = {0, 0, 0}, fs[3] = {a, 0, 2 * a};
  CHECK(lsph_box_tank(&sc->b, 2, dp, size, 2.6 * a, 3, LSPH_BND_WALL, 1, &e) == 0, "%s", e.msg);
  CHECK(lsph_box_fluid(&sc->f, 2, dp, lo, fs, 0, 1000, 9.81, 0, &e) == 0, "%s", e.msg);
  lsph_solver_defaults(&sc->c);
  sc->c.rheology = LSPH_RHEO_NEWTONIAN;
  sc->c.reorder_every = 7; /* reorder a few times within the run */
}

static void block(scene *sc) {
  lsph_error e = {0};
  const double dp = 0.05;
  sc->dim = 3;
  sc->dp = dp;
  lsph_material soil = {"soil", 2000, 5, 500, 20, 0, 0.05};
  lsph_materials_add(&sc->mat, &soil);
  CHECK(lsph_box_plate(&sc->b, 3, dp, 1.0, 0.5, 3, 30, LSPH_BND_TERRAIN, 1, &e) == 0, "%s",
        e.msg);
  double lo[3] = {0.3, 5 * dp, 0}, fs[3] = {0.3, 0.25, 0.15};
  CHECK(lsph_box_fluid(&sc->f, 3, dp, lo, fs, 30, 2000, 9.81, 0, &e) == 0, "%s", e.msg);
  lsph_solver_defaults(&sc->c);
  sc->c.reorder_every = 7;
}

/* Run `steps` steps with n threads; returns the final state (original order). */
static int run(const scene *sc, int threads, long steps, lsph_fluid *out, double *t) {
  omp_set_num_threads(threads);
  lsph_error e = {0};
  lsph_sim *s = NULL;
  int rc = lsph_sim_create(sc->dim, sc->dp, &sc->b, &sc->f, &sc->mat, &sc->c, &s, &e);
  CHECK(rc == 0, "create: %s", e.msg);
  if (rc) return rc;
  for (long k = 0; k < steps && !rc; k++) rc = lsph_sim_step(s, &e);
  CHECK(rc == 0, "step: %s", e.msg);
  lsph_sim_stats st;
  lsph_sim_stats_get(s, &st, &e);
  *t = st.time;
  lsph_sim_fluid(s, 0, out);
  lsph_sim_free(s);
  return rc;
}

static void compare(const char *name, scene *sc, long steps) {
  lsph_fluid a = {0}, b = {0};
  double ta = 0, tb = 0;
  if (run(sc, 1, steps, &a, &ta) || run(sc, 2, steps, &b, &tb)) {
    lsph_fluid_free(&a);
    lsph_fluid_free(&b);
    return;
  }
  double dx = 0, dv = 0, dr = 0, vmax = 0;
  size_t same = 0;
  for (size_t i = 0; i < a.n; i++) {
    double ex = fabs(a.x[i] - b.x[i]) + fabs(a.y[i] - b.y[i]) + fabs(a.z[i] - b.z[i]);
    double ev = fabs(a.vx[i] - b.vx[i]) + fabs(a.vy[i] - b.vy[i]) + fabs(a.vz[i] - b.vz[i]);
    double er = fabs(a.rho[i] - b.rho[i]);
    if (ex > dx) dx = ex;
    if (ev > dv) dv = ev;
    if (er > dr) dr = er;
    double v = fabs(a.vx[i]) + fabs(a.vy[i]) + fabs(a.vz[i]);
    if (v > vmax) vmax = v;
    if (ex == 0 && ev == 0 && er == 0) same++;
  }
  printf("%s: %ld steps to t = %.4g s; 1 vs 2 threads: max |dx| %.3g m, |dv| %.3g m/s, "
         "|drho| %.3g kg/m^3; %zu of %zu particles bit-identical\n",
         name, steps, ta, dx, dv, dr, same, a.n);
  CHECK(ta == tb, "%s: same time %.17g vs %.17g", name, ta, tb);
  CHECK(vmax > 1e-3, "%s: the scene moved (max speed %g)", name, vmax);
  CHECK(dx <= 1e-12, "%s: positions differ by %g m", name, dx);
  CHECK(dv <= 1e-12 * (vmax > 1 ? vmax : 1), "%s: velocities differ by %g m/s", name, dv);
  CHECK(dr <= 1e-9, "%s: densities differ by %g kg/m^3", name, dr);
  lsph_fluid_free(&a);
  lsph_fluid_free(&b);
}

static void scene_free(scene *sc) {
  lsph_boundary_free(&sc->b);
  lsph_fluid_free(&sc->f);
  lsph_materials_free(&sc->mat);
}

int main(void) {
  scene a = {0}, b = {0};
  dam_break(&a);
  compare("2D dam break", &a, 300);
  block(&b);
  compare("3D Cross block on a plate", &b, 150);
  /* the two-evaluation integrator (the default, pec, keeps the last step's
   * rates through the reordering) */
  a.c.integrator = b.c.integrator = LSPH_INTEGRATOR_PC;
  compare("2D dam break, pc", &a, 300);
  compare("3D Cross block on a plate, pc", &b, 150);
  scene_free(&a);
  scene_free(&b);
  return test_summary("solver_threads");
}
