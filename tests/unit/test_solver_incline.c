/* A Mohr-Coulomb mass (Cross model) on a 3D plane tilted by 30 degrees:
 *  - with phi = 60 (well above the slope) it moves at least 20x less in the
 *    same time (0.375 s) than with phi = 0 (well below it);
 *  - below yield it creeps at a steady speed of the order of the Cross
 *    estimate rho g sin(theta) H^2 / (2 mu0) (between 0.5 and 4 times it;
 *    the measured ratio is printed and recorded in docs/solver.md);
 *  - on a free-slip plane the weak mass moves further than on the friction
 *    boundary (the paper's Fig. 6 difference: friction slows it).
 * The block is 0.8 m long, 0.3 m wide, 0.2 m thick (dp = 0.05: 384
 * particles). mu_B = 40 Pa s (mu0 = 4e4 Pa s) keeps the creep small; the
 * cohesion of 1 kPa lets the free faces stand at phi = 60 (a cut of height
 * H stands when c > rho g H / (4 tan(45 + phi/2)) = 0.26 kPa) and makes the
 * phi = 0 mass stop once it has thinned to c / (rho g sin(theta)) = 0.1 m,
 * which the long block reaches late. */
#include <math.h>
#include <stdlib.h>

#include "lsph/box.h"
#include "lsph/solver.h"
#include "test_util.h"

static const double dp = 0.05, theta = 30, rho0 = 2000, mu_b = 40, g = 9.81;
static const double L = 0.8, W = 0.3, H = 0.2;
static const double cohesion = 1000;

/* Down-slope displacement of the centre of mass: *early at t_early (0 for
 * none) and *disp at tend, and the mean down-slope speed over the last
 * quarter of tend. */
static double com_along(lsph_sim *s, double *x, double *z) {
  lsph_fluid o = {0};
  lsph_sim_fluid(s, 0, &o);
  *x = *z = 0;
  for (size_t i = 0; i < o.n; i++) *x += o.x[i], *z += o.z[i];
  double n = (double)o.n;
  *x /= n;
  *z /= n;
  lsph_fluid_free(&o);
  return n;
}

static void run(double phi, int free_slip, double t_early, double tend, double *early,
                double *disp, double *speed) {
  lsph_error e = {0};
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material m = {"soil", rho0, mu_b, cohesion, phi};
  lsph_materials_add(&mat, &m);
  lsph_box_plate(&b, 3, dp, 3.5 * L, W + 10 * dp, 3, theta, LSPH_BND_TERRAIN, 1, &e);
  double lo[3] = {0.5 * L, 5 * dp, 0}, fs[3] = {L, W, H};
  lsph_box_fluid(&f, 3, dp, lo, fs, theta, rho0, g, 0, &e);
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.free_slip = free_slip;
  lsph_sim *s = NULL;
  *early = *disp = *speed = NAN;
  CHECK(lsph_sim_create(3, dp, &b, &f, &mat, &c, &s, &e) == 0, "create: %s", e.msg);
  if (s) {
    /* down-slope unit vector (cos t, 0, -sin t) */
    const double ct = cos(theta * M_PI / 180), st_ = sin(theta * M_PI / 180);
    double x0, z0, xq, zq, x1, z1, tq = 0;
    com_along(s, &x0, &z0);
    double marks[3] = {t_early, 0.75 * tend, tend};
    int rc = 0;
    for (int k = 0; k < 3 && !rc; k++) {
      if (!(marks[k] > 0)) continue;
      rc = lsph_sim_advance_to(s, marks[k], &e);
      CHECK(rc == 0, "phi %g: %s", phi, e.msg);
      double x, z;
      com_along(s, &x, &z);
      lsph_sim_stats st;
      lsph_sim_stats_get(s, &st, &e);
      if (k == 0) *early = (x - x0) * ct - (z - z0) * st_;
      if (k == 1) xq = x, zq = z, tq = st.time;
      if (k == 2) {
        x1 = x, z1 = z;
        *disp = (x1 - x0) * ct - (z1 - z0) * st_;
        *speed = ((x1 - xq) * ct - (z1 - zq) * st_) / (st.time - tq);
        printf("phi %4.0f %-9s: %ld steps to %.3f s, displacement %.5f m, late speed "
               "%.5f m/s\n", phi, free_slip ? "free-slip" : "friction", st.steps, st.time,
               *disp, *speed);
      }
    }
    lsph_sim_free(s);
  }
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
}

int main(void) {
  const double t_cmp = 0.375, t_slip = 0.1;
  double d_hi, v_hi, d_lo, v_lo, d_lo_s, d_fs, v_fs, unused;
  run(60, 0, 0, t_cmp, &unused, &d_hi, &v_hi);
  run(0, 0, t_slip, t_cmp, &d_lo_s, &d_lo, &v_lo);
  run(0, 1, 0, t_slip, &unused, &d_fs, &v_fs);
  double creep = rho0 * g * sin(theta * M_PI / 180) * H * H / (2 * 1000 * mu_b);
  printf("in %.2f s: phi 60 moves %.5f m, phi 0 %.5f m: ratio %.1f\n", t_cmp, d_hi, d_lo,
         d_lo / d_hi);
  printf("creep estimate rho g sin(theta) H^2 / (2 mu0) = %.5f m/s; measured %.5f m/s "
         "(ratio %.2f)\n", creep, v_hi, v_hi / creep);
  printf("in %.2f s at phi 0: friction %.4f m, free slip %.4f m\n", t_slip, d_lo_s, d_fs);
  CHECK(d_lo > 0.1, "weak mass slides (%.4f m)", d_lo);
  CHECK(d_hi > 0, "strong mass creeps downhill (%.5f m)", d_hi);
  CHECK(fabs(d_hi) * 20 <= d_lo, "strong mass moves 20x less: %.5f vs %.5f (ratio %.1f)", d_hi,
        d_lo, d_lo / fabs(d_hi));
  CHECK(v_hi > 0.5 * creep && v_hi < 4 * creep, "creep speed %.5f within 0.5-4x the estimate %.5f",
        v_hi, creep);
  CHECK(d_fs > 1.1 * d_lo_s, "free slip moves further: %.4f vs %.4f", d_fs, d_lo_s);
  return test_summary("solver_incline");
}
