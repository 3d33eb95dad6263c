/* A Mohr-Coulomb mass on a 3D plane tilted by 30 degrees, the scene this
 * test was first written with: a block 0.4 m long, 0.3 m wide, 0.2 m thick
 * (dp = 0.05: 192 particles), rho = 2000 kg/m^3, mu_B = 10 Pa s, c = 1 kPa
 * (enough for the free faces to stand at phi = 60: a cut of height H stands
 * when c > rho g H / (4 tan(45 + phi/2)) = 0.26 kPa; too little to hold the
 * mass at phi = 0, where it would need c >= rho g H sin(theta) = 2 kPa).
 * The material is not tuned to make any model pass.
 *
 * The stop/go check: with phi = 60 (well above the slope) the mass moves at
 * least 20x less in 0.6 s than with phi = 0 (well below it), and on a
 * free-slip plane the weak mass moves further than on the friction boundary
 * (the paper's Fig. 6 difference).
 *
 * One argument picks the model and the checks:
 *   elastoplastic  the stop/go check with the elasto-plastic model (below
 *                  yield a solid: the strong mass must stand), and the
 *                  free-slip check at phi = 20 (at phi = 0 the basal
 *                  friction angle, which defaults to phi, is 0 too);
 *   cross          the free-slip check with the Cross model at phi = 0;
 *   cross-stop     the stop/go check with the Cross model;
 *   cross-creep    the Cross model's creep at phi = 60: the centre of mass's
 *                  steady speed within a factor of 2 of that of an infinite
 *                  film of the same material and thickness on a no-slip
 *                  base (cross_film_speed below: the Cross viscosity with
 *                  tau_y = c + p tan(phi) at the film's hydrostatic p).
 * cross-stop and cross-creep fail: the Cross model creeps at phi = 60 (ratio
 * 7 instead of 20; 2.4x the film's speed). tests/meson.build runs them as
 * expected failures, so that they are seen to pass if the model changes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/box.h"
#include "lsph/run.h"
#include "test_util.h"

static const double dp = 0.05, theta = 30, rho0 = 2000, mu_b = 10, g = 9.81;
static const double L = 0.4, W = 0.3, H = 0.2, tend = 0.6;
static const double cohesion = 1000;

/* centre of mass of the fluid */
static void com(lsph_sim *s, double *x, double *z) {
  lsph_fluid o = {0};
  lsph_sim_fluid(s, 0, &o);
  *x = *z = 0;
  for (size_t i = 0; i < o.n; i++) *x += o.x[i], *z += o.z[i];
  *x /= (double)o.n;
  *z /= (double)o.n;
  lsph_fluid_free(&o);
}

/* Down-slope displacement of the centre of mass at tend, and its mean
 * down-slope speed over the last quarter of tend. */
static void run(int rheology, double phi, int free_slip, double *disp, double *speed) {
  lsph_error e = {0};
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material m = {"soil", rho0, mu_b, cohesion, phi, 0, 0.05};
  lsph_materials_add(&mat, &m);
  lsph_box_plate(&b, 3, dp, 5 * L, W + 10 * dp, 3, theta, LSPH_BND_TERRAIN, 1, &e);
  double lo[3] = {L, 5 * dp, 0}, fs[3] = {L, W, H};
  lsph_box_fluid(&f, 3, dp, lo, fs, theta, rho0, g, 0, &e);
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.free_slip = free_slip;
  c.rheology = rheology;
  if (rheology == LSPH_RHEO_ELASTOPLASTIC) c.alpha_pi = LSPH_EP_ALPHA;
  lsph_sim *s = NULL;
  *disp = *speed = NAN;
  CHECK(lsph_sim_create(3, dp, &b, &f, &mat, &c, &s, &e) == 0, "create: %s", e.msg);
  if (s) {
    /* down-slope unit vector (cos t, 0, -sin t) */
    const double ct = cos(theta * M_PI / 180), st_ = sin(theta * M_PI / 180);
    double x0, z0, xq, zq, x1, z1;
    com(s, &x0, &z0);
    int rc = lsph_sim_advance_to(s, 0.75 * tend, &e);
    CHECK(rc == 0, "phi %g: %s", phi, e.msg);
    lsph_sim_stats q, z;
    lsph_sim_stats_get(s, &q, &e);
    com(s, &xq, &zq);
    if (!rc) rc = lsph_sim_advance_to(s, tend, &e);
    CHECK(rc == 0, "phi %g: %s", phi, e.msg);
    lsph_sim_stats_get(s, &z, &e);
    com(s, &x1, &z1);
    *disp = (x1 - x0) * ct - (z1 - z0) * st_;
    *speed = ((x1 - xq) * ct - (z1 - zq) * st_) / (z.time - q.time);
    printf("phi %4.0f %-9s: %ld steps to %.3f s, displacement %.5f m, late speed %.5f m/s\n",
           phi, free_slip ? "free-slip" : "friction", z.steps, z.time, *disp, *speed);
    lsph_sim_free(s);
  }
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
}

/* the stop/go check */
static void stop_go(int rheology) {
  double d_hi, v_hi, d_lo, v_lo;
  run(rheology, 60, 0, &d_hi, &v_hi);
  run(rheology, 0, 0, &d_lo, &v_lo);
  printf("in %.2f s: phi 60 moves %.5f m, phi 0 %.5f m: ratio %.1f\n", tend, d_hi, d_lo,
         d_lo / fabs(d_hi));
  if (rheology == LSPH_RHEO_ELASTOPLASTIC) {
    /* at phi = 0 the basal friction angle (default phi) is 0 and the base
     * has no cohesion: the block slides as a free body, 1/2 g sin(theta)
     * t^2, within the 5% asked of the free-slip block */
    double free_body = 0.5 * g * sin(theta * M_PI / 180) * tend * tend;
    CHECK(fabs(d_lo / free_body - 1) <= 0.05, "phi 0 slides %.4f m, 1/2 g sin(theta) t^2 = %.4f m",
          d_lo, free_body);
  } else {
    CHECK(d_lo > 0.1, "weak mass slides (%.4f m)", d_lo);
  }
  CHECK(fabs(d_hi) * 20 <= d_lo, "strong mass moves 20x less: %.5f vs %.5f m (ratio %.1f)",
        d_hi, d_lo, d_lo / fabs(d_hi));
}

/* friction plate against free slip at friction angle phi */
static void free_slip_further(int rheology, double phi) {
  double d, v, d_fs, v_fs;
  run(rheology, phi, 0, &d, &v);
  run(rheology, phi, 1, &d_fs, &v_fs);
  CHECK(d_fs > 1.1 * d, "phi %g: free slip moves further: %.4f vs %.4f m", phi, d_fs, d);
}

/* The Cross model's shear rate at shear stress tau and yield stress ty: mu
 * gdot = tau with mu = (mu0 + mu_B K gdot) / (1 + K gdot), K = mu0 / ty
 * (mu gdot grows with gdot: bisection). */
static double cross_rate(double tau, double ty, double mu0) {
  double k = mu0 / ty, lo = 0, hi = tau / mu_b;
  for (int i = 0; i < 200; i++) {
    double m = 0.5 * (lo + hi);
    if ((mu0 + mu_b * k * m) / (1 + k * m) * m > tau) hi = m;
    else lo = m;
  }
  return 0.5 * (lo + hi);
}

/* Mean speed of an infinite Cross film of thickness H on a no-slip base at
 * slope theta: tau = rho g sin(theta) (H - z), tau_y = c + rho g cos(theta)
 * (H - z) tan(phi), u(z) the integral of the shear rate (trapezoids). */
static double cross_film_speed(double phi) {
  const double th = theta * M_PI / 180, tp = tan(phi * M_PI / 180), mu0 = 1000 * mu_b;
  const int n = 2000;
  double u = 0, sum = 0, gprev = 0;
  for (int k = 0; k <= n; k++) {
    double z = H * k / n, d = H - z;
    double gd = cross_rate(rho0 * g * sin(th) * d, cohesion + rho0 * g * cos(th) * d * tp, mu0);
    if (k) {
      double u1 = u + 0.5 * (gd + gprev) * H / n;
      sum += 0.5 * (u + u1) * H / n;
      u = u1;
    }
    gprev = gd;
  }
  return sum / H;
}

int main(int argc, char **argv) {
  const char *mode = argc > 1 ? argv[1] : "";
  if (!strcmp(mode, "elastoplastic")) {
    stop_go(LSPH_RHEO_ELASTOPLASTIC);
    free_slip_further(LSPH_RHEO_ELASTOPLASTIC, 20);
  } else if (!strcmp(mode, "cross")) {
    free_slip_further(LSPH_RHEO_CROSS, 0);
  } else if (!strcmp(mode, "cross-stop")) {
    stop_go(LSPH_RHEO_CROSS);
  } else if (!strcmp(mode, "cross-creep")) {
    double d, v;
    run(LSPH_RHEO_CROSS, 60, 0, &d, &v);
    double film = cross_film_speed(60);
    printf("Cross film of mu0 = 1e3 mu_B, mean speed %.5f m/s; measured %.5f m/s (ratio %.2f)\n",
           film, v, v / film);
    CHECK(v > 0.5 * film && v < 2 * film,
          "creep speed %.5f m/s within a factor of 2 of the film's %.5f m/s", v, film);
  } else {
    fprintf(stderr, "usage: test_solver_incline elastoplastic|cross|cross-stop|cross-creep\n");
    return 2;
  }
  return test_summary("solver_incline");
}
