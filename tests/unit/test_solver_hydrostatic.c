/* Hydrostatic tank (2D) at rest for 50 sqrt(H/g): bottom pressure within 2%
 * of rho g H, max speed below 1% of sqrt(g H), no particle through a wall
 * (the guards would stop the run), mass exact. */
#include <math.h>
#include <stdlib.h>

#include "lsph/box.h"
#include "lsph/run.h"
#include "test_util.h"

int main(void) {
  const double H = 1.0, W = 0.5, dp = H / 20, g = 9.81, rho0 = 1000;
  lsph_error e = {0};
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material water = {"water", rho0, 0.0, 0.0, 0.0, 0, 0.05};
  lsph_materials_add(&mat, &water);
  double size[3] = {W, 0, 0}, lo[3] = {0, 0, 0}, fsize[3] = {W, 0, H};
  CHECK(lsph_box_tank(&b, 2, dp, size, 1.3 * H, 3, LSPH_BND_WALL, 1, &e) == 0, "%s", e.msg);
  CHECK(lsph_box_fluid(&f, 2, dp, lo, fsize, 0, rho0, g, 0, &e) == 0, "%s", e.msg);
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.rheology = LSPH_RHEO_NEWTONIAN;
  lsph_sim *s = NULL;
  CHECK(lsph_sim_create(2, dp, &b, &f, &mat, &c, &s, &e) == 0, "create: %s", e.msg);
  if (!s) return test_summary("solver_hydrostatic");
  lsph_sim_stats st;
  lsph_sim_stats_get(s, &st, &e);
  double m0 = st.mass, tend = 50 * sqrt(H / g), vmax = 0;
  /* bottom pressure: mean over the particles of the lowest row in the middle
   * half of the tank, extrapolated to z = 0 with the hydrostatic gradient,
   * averaged over the last fifth of the run (the acoustic noise of a weakly
   * compressible fluid averages out) */
  double pb = 0;
  long np = 0;
  while (st.time < tend) {
    int rc = lsph_sim_step(s, &e);
    CHECK(rc == 0, "step: %s", e.msg);
    if (rc) break;
    lsph_sim_stats_get(s, &st, &e);
    if (st.time > 5 * sqrt(H / g) && st.max_speed > vmax) vmax = st.max_speed;
    if (st.time > 0.8 * tend && st.steps % 10 == 0)
      for (double x = 0.25 * W; x <= 0.75 * W; x += dp) {
        double v = lsph_sim_probe_pressure(s, x, 0, dp / 2, 0.7 * dp);
        if (!isnan(v)) pb += v, np++;
      }
  }
  CHECK(np > 100, "probes found bottom particles (%ld)", np);
  double pbot = pb / (np ? np : 1) + rho0 * g * dp / 2;
  printf("t = %g s, %ld steps, bottom p = %g (rho g H = %g), max speed after settling %g "
         "(sqrt(gH) %g), final max speed %g\n",
         st.time, st.steps, pbot, rho0 * g * H, vmax, sqrt(g * H), st.max_speed);
  CHECK(fabs(pbot / (rho0 * g * H) - 1) < 0.02, "bottom pressure %g vs %g", pbot, rho0 * g * H);
  CHECK(vmax < 0.01 * sqrt(g * H), "max speed %g", vmax);
  CHECK(st.mass == m0, "mass %.17g vs %.17g", st.mass, m0);
  /* nothing left the tank: every particle inside [0, W] x [0, H] */
  lsph_fluid out = {0};
  lsph_sim_fluid(s, 0, &out);
  size_t outside = 0;
  for (size_t i = 0; i < out.n; i++)
    if (out.x[i] < 0 || out.x[i] > W || out.z[i] < 0 || out.z[i] > 1.05 * H) outside++;
  CHECK(outside == 0, "%zu particles outside the tank", outside);
  lsph_fluid_free(&out);
  lsph_sim_free(s);
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
  return test_summary("solver_hydrostatic");
}
