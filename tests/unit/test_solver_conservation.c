/* Conservation: a free cloud without walls, given a random velocity field,
 * in 2D and 3D with each rheology and both forms of the viscous force: the
 * total mass is that of the lattice the test counts itself (rho0 dp^d per
 * particle, 12 x 10 or 12 x 8 x 10 of them), and the change of the linear
 * momentum equals the impulse of the only external force, gravity (M g t,
 * zero without gravity), to round-off: the pair forces cancel. */
#include <math.h>
#include <stdlib.h>

#include "lsph/box.h"
#include "lsph/run.h"
#include "test_util.h"

static double rnd(unsigned *s) {
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffffff) / (double)0x1000000 - 0.5;
}

static void run(int dim, int rheology, int kernel, int viscous_form, double gravity) {
  const double dp = 0.05, rho0 = 1000;
  lsph_error e = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material m = {"mud", rho0, 2.0, 50.0, 25.0, 0, 0.05};
  lsph_materials_add(&mat, &m);
  double lo[3] = {0, 0, 0}, size[3] = {0.6, 0.4, 0.5};
  lsph_box_fluid(&f, dim, dp, lo, size, 0, rho0, 0.0, 0, &e);
  unsigned seed = 7;
  for (size_t i = 0; i < f.n; i++) {
    f.vx[i] = rnd(&seed);
    f.vy[i] = dim == 3 ? rnd(&seed) : 0;
    f.vz[i] = rnd(&seed);
    f.x[i] += 0.2 * dp * rnd(&seed);
    f.z[i] += 0.2 * dp * rnd(&seed);
    f.p[i] = 100.0 * (1 + rnd(&seed));
  }
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.gravity = gravity;
  c.c0 = 20;
  c.rheology = rheology;
  c.kernel = kernel;
  c.viscous_form = viscous_form;
  lsph_sim *s = NULL;
  CHECK(lsph_sim_create(dim, dp, NULL, &f, &mat, &c, &s, &e) == 0, "create: %s", e.msg);
  if (!s) return;
  lsph_sim_stats a, b;
  lsph_sim_stats_get(s, &a, &e);
  for (int k = 0; k < 60; k++) CHECK(lsph_sim_step(s, &e) == 0, "step: %s", e.msg);
  lsph_sim_stats_get(s, &b, &e);
  double pscale = a.mass * 0.5; /* the momentum scale: mass times a typical speed */
  printf("dim %d rheology %d kernel %d viscous form %d: %ld steps to t = %g, momentum (%g %g %g) "
         "-> (%g %g %g)\n",
         dim, rheology, kernel, viscous_form, b.steps, b.time, a.momentum[0], a.momentum[1], a.momentum[2],
         b.momentum[0], b.momentum[1], b.momentum[2]);
  /* the lattice: 0.6 / dp x 0.4 / dp (3D) x 0.5 / dp particles */
  double count = 12.0 * 10.0 * (dim == 3 ? 8.0 : 1.0);
  double mass = count * rho0 * (dim == 3 ? dp * dp * dp : dp * dp);
  CHECK(fabs(b.mass - mass) <= 1e-13 * mass, "mass %.17g vs %g x rho0 dp^%d = %.17g", b.mass,
        count, dim, mass);
  /* gravity acts along -z: impulse -M g t */
  double impulse[3] = {0, 0, -mass * gravity * b.time};
  for (int d = 0; d < 3; d++)
    CHECK(fabs(b.momentum[d] - a.momentum[d] - impulse[d]) < 1e-12 * pscale * b.steps,
          "momentum %d: %.17g -> %.17g, change %.17g, gravity's impulse %.17g", d, a.momentum[d],
          b.momentum[d], b.momentum[d] - a.momentum[d], impulse[d]);
  if (gravity == 0) CHECK(b.kinetic_energy < a.kinetic_energy, "viscous cloud loses energy");
  lsph_sim_free(s);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
}

int main(void) {
  run(2, LSPH_RHEO_CROSS, LSPH_KERNEL_CUBIC, LSPH_VISCOUS_STRESS, 0);
  run(2, LSPH_RHEO_NEWTONIAN, LSPH_KERNEL_WENDLAND, LSPH_VISCOUS_STRESS, 0);
  run(3, LSPH_RHEO_CROSS, LSPH_KERNEL_CUBIC, LSPH_VISCOUS_STRESS, 0);
  run(3, LSPH_RHEO_BINGHAM, LSPH_KERNEL_WENDLAND, LSPH_VISCOUS_STRESS, 0);
  run(2, LSPH_RHEO_CROSS, LSPH_KERNEL_CUBIC, LSPH_VISCOUS_MORRIS, 0);
  run(3, LSPH_RHEO_NEWTONIAN, LSPH_KERNEL_WENDLAND, LSPH_VISCOUS_MORRIS, 0);
  run(2, LSPH_RHEO_CROSS, LSPH_KERNEL_CUBIC, LSPH_VISCOUS_STRESS, 9.81);
  run(3, LSPH_RHEO_CROSS, LSPH_KERNEL_WENDLAND, LSPH_VISCOUS_STRESS, 9.81);
  return test_summary("solver_conservation");
}
