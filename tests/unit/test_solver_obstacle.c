/* The force of the flow on an obstacle boundary (kind 1), 2D: a column of
 * viscous water (a wide, 2a high) collapses against a solid block standing
 * 2a from the back wall. The recorded force must be exactly zero while no
 * fluid is within a kernel support of the block, positive (towards +x)
 * once the surge arrives, and after the water has settled into a pool of
 * depth H = a in front of the block, the hydrostatic load rho g H^2 / 2
 * per unit width (within 5%). */
#include <math.h>
#include <stdlib.h>

#include "lsph/box.h"
#include "lsph/run.h"
#include "test_util.h"

int main(void) {
  const double a = 0.1, dp = a / 16, g = 9.81, rho0 = 1000, mu = 5;
  const double wall_x = 2 * a, tend = 1.5, settled = 1.1;
  lsph_error e = {0};
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material water = {"viscous water", rho0, mu, 0, 0, 0, 0.05};
  lsph_materials_add(&mat, &water);
  double size[3] = {4 * a, 0, 0}, lo[3] = {0, 0, 0}, fs[3] = {a, 0, 2 * a};
  CHECK(lsph_box_tank(&b, 2, dp, size, 2.6 * a, 3, LSPH_BND_WALL, 1, &e) == 0, "%s", e.msg);
  double olo[3] = {wall_x, 0, 0}, ohi[3] = {wall_x + 4 * dp, 0, 2.6 * a};
  CHECK(lsph_box_solid(&b, 2, dp, olo, ohi, LSPH_BND_OBSTACLE, 1, &e) == 0, "%s", e.msg);
  CHECK(lsph_box_fluid(&f, 2, dp, lo, fs, 0, rho0, g, 0, &e) == 0, "%s", e.msg);
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.rheology = LSPH_RHEO_NEWTONIAN;
  lsph_sim *s = NULL;
  CHECK(lsph_sim_create(2, dp, &b, &f, &mat, &c, &s, &e) == 0, "create: %s", e.msg);
  if (!s) return test_summary("solver_obstacle");
  lsph_sim_stats st;
  lsph_sim_stats_get(s, &st, &e);
  const double reach = 2 * st.h; /* kernel support */
  long before = 0, nonzero_before = 0, after = 0, positive_after = 0, nsettled = 0;
  double t_first = NAN, peak = 0, fx_sum = 0, fz_sum = 0, ke_peak = 0, ke_end = 0;
  while (st.time < tend) {
    int rc = lsph_sim_step(s, &e);
    CHECK(rc == 0, "step: %s", e.msg);
    if (rc) break;
    lsph_sim_stats_get(s, &st, &e);
    double fx = st.obstacle_force[0];
    if (st.kinetic_energy > ke_peak) ke_peak = st.kinetic_energy;
    /* front: the farthest particle centre; its edge is dp/2 further */
    if (st.front + 0.5 * dp < wall_x - reach) {
      before++;
      if (fx != 0 || st.obstacle_force[2] != 0) nonzero_before++;
    } else {
      if (isnan(t_first) && fx != 0) t_first = st.time;
      if (fx > peak) peak = fx;
      if (st.time > settled) {
        after++;
        if (fx > 0) positive_after++;
        fx_sum += fx;
        fz_sum += st.obstacle_force[2];
        nsettled++;
        ke_end = st.kinetic_energy;
      }
    }
  }
  double H = a, hydro = rho0 * g * H * H / 2;
  double fx_mean = nsettled ? fx_sum / nsettled : NAN, fz_mean = nsettled ? fz_sum / nsettled : NAN;
  printf("%ld steps; force zero in all %ld states before the surge came within a support "
         "(%ld not); first force at t = %.3f s; peak %.1f N/m; settled (t > %.1f s): mean "
         "F_x = %.2f N/m, F_z = %.2f N/m, rho g H^2/2 = %.2f N/m (%+.1f%%); kinetic energy "
         "%.3g of its peak\n",
         st.steps, before, nonzero_before, t_first, peak, settled, fx_mean, fz_mean, hydro,
         100 * (fx_mean / hydro - 1), ke_end / ke_peak);
  CHECK(before > 100, "states before the impact: %ld", before);
  CHECK(nonzero_before == 0, "force before the flow reached the obstacle in %ld states",
        nonzero_before);
  CHECK(!isnan(t_first), "a force was recorded once the surge arrived");
  CHECK(after > 100 && positive_after == after, "force towards +x after the impact: %ld of %ld",
        positive_after, after);
  CHECK(ke_end < 1e-3 * ke_peak, "water settled: kinetic energy %.3g of peak", ke_end / ke_peak);
  CHECK(fabs(fx_mean / hydro - 1) < 0.05, "hydrostatic load %.2f vs %.2f N/m", fx_mean, hydro);
  CHECK(fabs(fz_mean) < 0.1 * hydro, "little vertical load on a vertical face: %.2f N/m", fz_mean);
  lsph_sim_free(s);
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
  return test_summary("solver_obstacle");
}
