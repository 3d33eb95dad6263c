/* The elasto-plastic model (docs/solver.md, "Elasto-plastic") on the checks
 * of the ladder's rung 8, "yield that holds", that run in seconds:
 *
 *  1. The Coulomb block: a block whose bulk is stronger than its base (c =
 *     5 kPa, phi = 40 degrees) slides on a 30 degree friction plate with the
 *     basal friction angle phi_b = 20 degrees; its centre of mass accelerates
 *     at g (sin(theta) - cos(theta) tan(phi_b)) = 1.813 m/s^2, the rigid
 *     Coulomb block's, within 5% (the tolerance of the issue that asked for
 *     it; the block's own elastic waves and the fit are below 2%), in 2D at
 *     two spacings and in 3D.
 *  2. On a free-slip plate the same block accelerates at g sin(theta)
 *     within the same 5% (no friction: only the artificial viscosity of
 *     the normal approach acts on the wall; measured 0.3-1%).
 *  3. At rest means at rest: a block (c = 1 kPa, phi = 30 degrees: its
 *     vertical faces stand, c > rho g H / (4 tan(45 + phi/2))) on a 15
 *     degree plate, below its friction angle; after 1 s of settling its
 *     centre of mass moves less than 0.01 dp over the next 10 s, and its
 *     fastest particle is slower than 1e-4 sqrt(g H) (the bounds).
 *     The Cross model on the same scene is printed beside it: it creeps,
 *     and a particle of its creeping toe goes through the plate.
 *  4. A sand heap on a flat (c = 0, phi = 30 degrees, a 0.5 m x 0.1 m box
 *     whose ends slump to the angle of repose): the same bounds after 5 s
 *     of settling (its slumped ends are still slower than 1e-4 sqrt(gH)
 *     only from 4.5 s on).
 * The incline of the ladder (c = 0, phi = phi_b = 20 degrees) is in
 * docs/validation.md: a mass whose bulk is no stronger than its base
 * shears in the bulk and mobilises less than Coulomb's friction. */
#include <math.h>
#include <stdlib.h>

#include "lsph/box.h"
#include "lsph/run.h"
#include "test_util.h"

static const double g = 9.81, rho0 = 2000;

typedef struct scene {
  int dim;
  double dp, theta, L, W, H, cohesion, phi, phi_b;
  int free_slip, rheology;
} scene;

static lsph_sim *make(const scene *sc) {
  lsph_error e = {0};
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material m = {"soil", rho0, 0.1, sc->cohesion, sc->phi, 0, 0.05};
  lsph_materials_add(&mat, &m);
  double dp = sc->dp, W = sc->dim == 3 ? sc->W : 0;
  lsph_box_plate(&b, sc->dim, dp, 3.5 * sc->L, sc->dim == 3 ? W + 10 * dp : 0, 3, sc->theta,
                 LSPH_BND_TERRAIN, 1, &e);
  double lo[3] = {0.5 * sc->L, sc->dim == 3 ? 5 * dp : 0, 0}, fs[3] = {sc->L, W, sc->H};
  lsph_box_fluid(&f, sc->dim, dp, lo, fs, sc->theta, rho0, g, 0, &e);
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.rheology = sc->rheology;
  if (sc->rheology == LSPH_RHEO_ELASTOPLASTIC) c.alpha_pi = LSPH_EP_ALPHA;
  c.basal_friction_deg = sc->phi_b;
  c.free_slip = sc->free_slip;
  lsph_sim *s = NULL;
  CHECK(lsph_sim_create(sc->dim, dp, &b, &f, &mat, &c, &s, &e) == 0, "create: %s", e.msg);
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
  return s;
}

/* Down-slope position and velocity of the centre of mass, and the largest
 * particle speed. */
static void com3(lsph_sim *s, double theta, double *x, double *zn, double *v, double *vmax) {
  lsph_fluid o = {0};
  lsph_sim_fluid(s, 0, &o);
  const double ct = cos(theta * M_PI / 180), st = sin(theta * M_PI / 180);
  double sx = 0, sz = 0, sv = 0, m = 0, v2 = 0;
  for (size_t i = 0; i < o.n; i++) {
    sx += o.m[i] * (o.x[i] * ct - o.z[i] * st);
    sz += o.m[i] * (o.x[i] * st + o.z[i] * ct);
    sv += o.m[i] * (o.vx[i] * ct - o.vz[i] * st);
    m += o.m[i];
    double q = o.vx[i] * o.vx[i] + o.vy[i] * o.vy[i] + o.vz[i] * o.vz[i];
    if (q > v2) v2 = q;
  }
  *x = sx / m;
  *zn = sz / m;
  *v = sv / m;
  *vmax = sqrt(v2);
  lsph_fluid_free(&o);
}

static void com(lsph_sim *s, double theta, double *x, double *v, double *vmax) {
  double zn;
  com3(s, theta, x, &zn, v, vmax);
}

/* The centre of mass's acceleration: the least-squares slope of its
 * down-slope velocity sampled every 0.01 s over [t0, t1]. */
static double acceleration(const scene *sc, double t0, double t1) {
  lsph_sim *s = make(sc);
  if (!s) return NAN;
  lsph_error e = {0};
  double st = 0, sv = 0, stt = 0, stv = 0;
  int n = 0;
  for (double t = t0; t <= t1 + 1e-9; t += 0.01) {
    if (lsph_sim_advance_to(s, t, &e)) {
      CHECK(0, "run: %s", e.msg);
      break;
    }
    double x, v, vm;
    com(s, sc->theta, &x, &v, &vm);
    st += t, sv += v, stt += t * t, stv += t * v;
    n++;
  }
  lsph_sim_free(s);
  return (n * stv - st * sv) / (n * stt - st * st);
}

static void coulomb_block(int dim, double dp) {
  scene sc = {dim, dp, 30, 0.5, 0.3, 0.2, 5000, 40, 20, 0, LSPH_RHEO_ELASTOPLASTIC};
  const double ct = cos(sc.theta * M_PI / 180), st = sin(sc.theta * M_PI / 180);
  double ref = g * (st - ct * tan(sc.phi_b * M_PI / 180));
  double a = acceleration(&sc, 0.02, 0.3);
  printf("Coulomb block %dD dp %g: acceleration %.4f m/s^2, Coulomb %.4f (%+.2f%%)\n", dim, dp,
         a, ref, 100 * (a / ref - 1));
  CHECK(fabs(a / ref - 1) <= 0.05, "%dD dp %g: acceleration %.4f vs Coulomb %.4f", dim, dp, a,
        ref);
  sc.free_slip = 1;
  double af = acceleration(&sc, 0.02, 0.2), reff = g * st;
  printf("free slip %dD dp %g: acceleration %.4f m/s^2, g sin(theta) %.4f (%+.2f%%)\n", dim, dp,
         af, reff, 100 * (af / reff - 1));
  CHECK(fabs(af / reff - 1) <= 0.05, "%dD free slip: acceleration %.4f vs %.4f", dim, af, reff);
}

/* Settle for 1 s, then the centre of mass's travel and the largest speed
 * over the next `hold` seconds. */
/* Settle scene sc for `settle` seconds, then the centre of mass's travel
 * (along and normal to the plate) and the largest speed over the next
 * `hold` seconds; a run's error into failed (the elasto-plastic model's is
 * a failed check). */
static void at_rest(const scene *sc, double settle, double hold, double *travel, double *vmax,
                    char *failed, size_t nfailed) {
  lsph_sim *s = make(sc);
  *travel = *vmax = NAN;
  if (!s) return;
  lsph_error e = {0};
  double x0, z0, x = NAN, z = NAN, v, vm, worst = 0;
  const int checked = sc->rheology == LSPH_RHEO_ELASTOPLASTIC;
  int rc = lsph_sim_advance_to(s, settle, &e);
  if (checked) CHECK(rc == 0, "settle: %s", e.msg);
  com3(s, sc->theta, &x0, &z0, &v, &vm);
  for (double t = settle + 0.1; !rc && t <= settle + hold + 1e-9; t += 0.1) {
    rc = lsph_sim_advance_to(s, t, &e);
    if (checked) CHECK(rc == 0, "hold: %s", e.msg);
    com3(s, sc->theta, &x, &z, &v, &vm);
    if (vm > worst) worst = vm;
  }
  snprintf(failed, nfailed, "%s", rc ? e.msg : "");
  *travel = hypot(x - x0, z - z0);
  *vmax = worst;
  lsph_sim_free(s);
}

int main(void) {
  coulomb_block(2, 0.025);
  coulomb_block(2, 0.0125);
  coulomb_block(3, 0.05);
  const double H = 0.2, dp = 0.025, hold = 10.0;
  double travel, vmax, ctravel, cvmax;
  char failed[1100], cfailed[1100];
  scene block = {2, 0.025, 15, 0.5, 0, 0.2, 1000, 30, -1, 0, LSPH_RHEO_ELASTOPLASTIC};
  at_rest(&block, 1.0, hold, &travel, &vmax, failed, sizeof failed);
  block.rheology = LSPH_RHEO_CROSS;
  at_rest(&block, 1.0, hold, &ctravel, &cvmax, cfailed, sizeof cfailed);
  printf("at rest on 15 degrees (phi 30), %g s after 1 s of settling: centre of mass moves "
         "%.3g dp, fastest particle %.3g sqrt(gH)\n", hold, travel / dp, vmax / sqrt(g * H));
  printf("the Cross model: %.3g dp, fastest %.3g sqrt(gH)", ctravel / dp, cvmax / sqrt(g * H));
  if (cfailed[0]) printf(", then it stopped: %s", cfailed);
  printf("\n");
  CHECK(fabs(travel) < 0.01 * dp, "centre of mass moved %.3g dp", travel / dp);
  CHECK(vmax < 1e-4 * sqrt(g * H), "fastest particle %.3g sqrt(gH)", vmax / sqrt(g * H));
  /* a sand heap on a flat: a cohesionless box slumps at its ends, and its
   * slumped ends come below 1e-4 sqrt(gH) only from 4.5 s on (3.6e-4 at
   * 2 s, 9e-5 at 5 s): settled for 5 s, not the block's 1 s */
  const double Hh = 0.1;
  scene heap = {2, 0.025, 0, 0.5, 0, Hh, 0, 30, -1, 0, LSPH_RHEO_ELASTOPLASTIC};
  at_rest(&heap, 5.0, hold, &travel, &vmax, failed, sizeof failed);
  printf("sand heap on a flat (phi 30, c = 0), %g s after 5 s of settling: centre of mass "
         "moves %.3g dp, fastest particle %.3g sqrt(gH)\n", hold, travel / dp,
         vmax / sqrt(g * Hh));
  CHECK(travel < 0.01 * dp, "heap: centre of mass moved %.3g dp", travel / dp);
  CHECK(vmax < 1e-4 * sqrt(g * Hh), "heap: fastest particle %.3g sqrt(gH)", vmax / sqrt(g * Hh));
  return test_summary("solver_plastic");
}
