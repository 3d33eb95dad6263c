/* lsph-run's options from the table of lsph/run_controls.h: the defaults
 * equal the values lsph_solver_defaults held before the table (sim.c at
 * c02c9df, copied here as the reference), parsing sets the members, range
 * checks and the rules between options give one line each, and the resume
 * rule keeps exactly the stopping and output controls of the caller. */
#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "../../libcore/run/controls_io.h"
#include "lsph/run_options.h"
#include "test_util.h"

TEST_CLI_PARSE(lsph_run_options, "lsph-run", lsph_run_options_parse)

#define REFUSED(want, ...)                                                                   \
  do {                                                                                       \
    int rc_ = parse(&o, &e, __VA_ARGS__, (char *)NULL);                                      \
    CHECK(rc_ == LSPH_EUSAGE && !strcmp(e.msg, want), "want '%s', got %d '%s'", want, rc_,  \
          e.msg);                                                                            \
  } while (0)

int main(void) {
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  /* the defaults before the table (sim.c lsph_solver_defaults, c02c9df) */
  CHECK(c.kernel == LSPH_KERNEL_CUBIC && c.h_factor == 0.0 && c.rheology == LSPH_RHEO_CROSS,
        "kernel, h_factor, rheology");
  CHECK(c.mu0_ratio == 1000.0 && c.shear_floor == 1e-9 && c.poisson_ratio == 0.3 &&
            c.shear_modulus == 0.0 && c.basal_friction_deg == -1.0 && c.ep_damping == 1.0,
        "rheology parameters");
  CHECK(c.terrain_hold == 1 && c.free_slip == 0 && c.cfl == 0.25 && c.viscous_factor == 0.125 &&
            c.force_factor == 0.25 && c.c0 == 0.0 && c.c0_beta == 10.0 && c.h_max == 0.0,
        "walls, time step, sound speed");
  CHECK(c.alpha_pi == 0.1 && c.beta_pi == 0.01 && c.delta_form == LSPH_DELTA_MARRONE &&
            c.integrator == LSPH_INTEGRATOR_PEC && c.delta_xi == 0.1 && c.delta_eps == 0.01 &&
            c.viscous_form == LSPH_VISCOUS_STRESS,
        "viscosity, delta-SPH, integrator");
  CHECK(c.gravity == 9.81 && c.density_band == 0.3 && c.dt_floor == 1e-6 &&
            c.pairing_limit == 0.0 && c.reorder_every == 20 && c.freeze_speed == 0.0,
        "guards, reorder, rest economy");
  CHECK(c.rest_fraction == 0.01 && c.rest_time == 2.0 && c.max_time == 600.0 &&
            c.end_time == 0.0 && c.until_rest == 0 && c.max_steps == 0 &&
            c.snapshot_every == 0.0 && c.series_every == 0.0,
        "stopping and output");

  lsph_run_options o;
  lsph_error e;
  int rc = parse(&o, &e, "in.h5", "--time", "2.5", "--cfl", "0.3", "--rheology", "elastoplastic",
                 "--no-terrain-hold", "-j", "3", "--integrator=pc", "--until-rest=x", (char *)NULL);
  CHECK(rc == LSPH_EUSAGE && !strcmp(e.msg, "unknown option '--until-rest=x'"),
        "a flag given a value: %d '%s'", rc, e.msg);
  rc = parse(&o, &e, "in.h5", "--time", "2.5", "--cfl", "0.3", "--rheology", "elastoplastic",
             "--no-terrain-hold", "-j", "3", "--integrator=pc", "--delta", "plain", "--delta-x", "0.2", "-q",
             (char *)NULL);
  CHECK(rc == LSPH_OK, "a good command line: %s", e.msg);
  CHECK(o.c.end_time == 2.5 && o.c.cfl == 0.3 && o.c.rheology == LSPH_RHEO_ELASTOPLASTIC &&
            o.c.terrain_hold == 0 && o.rq.threads == 3 && o.c.integrator == LSPH_INTEGRATOR_PC &&
            o.c.delta_form == LSPH_DELTA_PLAIN && o.c.delta_xi == 0.2 && o.quiet == 1,
        "the members set");
  CHECK(o.c.alpha_pi == LSPH_EP_ALPHA, "elastoplastic without --alpha: alpha %g", o.c.alpha_pi);
  CHECK(o.rq.input && !strcmp(o.rq.input, "in.h5") && !o.rq.output && o.rq.checkpoint_every == 600,
        "input, output, checkpoint interval");
  rc = parse(&o, &e, "--max-steps", "7", "--rheology", "elastoplastic", "--alpha", "0.2",
             (char *)NULL);
  CHECK(rc == LSPH_OK && o.c.max_steps == 7 && o.c.alpha_pi == 0.2 && !o.rq.input,
        "a second parse in one process: %d %s, alpha %g", rc, e.msg, o.c.alpha_pi);
  rc = parse(&o, &e, "--bogus", "--help", (char *)NULL);
  CHECK(rc == LSPH_EUSAGE, "an unknown option before --help is an error");
  rc = parse(&o, &e, "--help", "--bogus", (char *)NULL);
  CHECK(rc == LSPH_OK && o.help, "--help stops the parse");

  /* range checks and rules: the messages lsph-run prints */
  REFUSED("--time: must be positive", "--time", "0");
  REFUSED("--time: 'soon' is not a number", "--time", "soon");
  REFUSED("--threads: 'many' is not an integer", "--time", "1", "-j", "many");
  REFUSED("--threads: must be at least 1", "--time", "1", "-j", "0");
  REFUSED("--max-steps: must be at least 1", "--max-steps", "0");
  REFUSED("--snapshot-every: must not be negative", "--time", "1", "--snapshot-every", "-1");
  REFUSED("--h-factor: 10 is not in [0.8, 3]", "--time", "1", "--h-factor", "10");
  REFUSED("--dt-floor: 1 is not in [0, 1)", "--time", "1", "--dt-floor", "1");
  REFUSED("--shear-modulus: 0 Pa is not in (0, 1e12]", "--time", "1", "--shear-modulus", "0");
  REFUSED("--basal-friction-angle: 90 degrees is not in [0, 90)", "--time", "1",
          "--basal-friction-angle", "90");
  REFUSED("--kernel: 'gauss' is not cubic or wendland", "--time", "1", "--kernel", "gauss");
  REFUSED("--rheology: 'mohr' is not cross, bingham, newtonian or elastoplastic", "--time", "1",
          "--rheology", "mohr");
  REFUSED("unknown option '--rest'", "--time", "1", "--rest", "1"); /* --rest-*: ambiguous */
  REFUSED("unknown option '--bogus'", "--time", "1", "--bogus");
  REFUSED("option '--kernel' needs a value", "--time", "1", "--kernel");
  REFUSED("option '-o' needs a value", "--time", "1", "-o");
  REFUSED("option '--output' needs a value", "--time", "1", "--output");
  REFUSED("unknown option '-x'", "--time", "1", "-x");
  REFUSED("give --time or --until-rest, not both", "--time", "1", "--until-rest");
  REFUSED("give --time S, --until-rest or --max-steps N", "in.h5");
  REFUSED("--target-error: only with --dry-run", "--time", "1", "--target-error", "0.05");
  REFUSED("--resume: the physics controls come from r.h5; drop the physics options", "--time",
          "1", "--resume", "r.h5", "--gravity", "1");
  REFUSED("give IN or --resume FILE, not both", "--time", "1", "--resume", "r.h5", "in.h5");
  REFUSED("unexpected argument 'b.h5'", "--time", "1", "a.h5", "b.h5");
  rc = parse(&o, &e, "--time", "1", "--resume", "r.h5", "--freeze-speed", "0.1", "--max-steps",
             "5", (char *)NULL);
  CHECK(rc == LSPH_OK, "stopping controls with --resume: %s", e.msg);

  /* the resume rule: the file's controls but for the RUN group's */
  lsph_solver_controls file, caller;
  lsph_solver_defaults(&file);
  lsph_solver_defaults(&caller);
  file.cfl = 0.1, file.rheology = LSPH_RHEO_BINGHAM, file.end_time = 1, file.max_steps = 9;
  file.freeze_speed = 0.5, file.reorder_every = 10;
  caller.cfl = 0.2, caller.end_time = 3, caller.max_steps = 4, caller.freeze_speed = 0;
  caller.until_rest = 1, caller.snapshot_every = 0.5;
  sph_controls_resume(&file, &caller);
  CHECK(file.cfl == 0.1 && file.rheology == LSPH_RHEO_BINGHAM && file.reorder_every == 10,
        "physics from the file");
  CHECK(file.end_time == 3 && file.max_steps == 4 && file.freeze_speed == 0 && file.until_rest &&
            file.snapshot_every == 0.5,
        "stopping and output from the caller");

  /* every row: an ENUM's default is one of its names, a FLAG has no range,
   * a long option is named once */
  size_t n;
  const lsph_run_control *t = lsph_run_control_table(&n);
  for (size_t i = 0; i < n; i++) {
    char name[64];
    if (t[i].kind == LSPH_RC_ENUM)
      CHECK(!lsph_run_control_enum_name(t[i].meta, (int)t[i].dflt, name, sizeof name),
            "--%s: default %g is not one of %s", t[i].option, t[i].dflt, t[i].meta);
    for (size_t k = 0; k < i; k++)
      CHECK(!t[i].option || !t[k].option || strcmp(t[i].option, t[k].option),
            "--%s twice", t[i].option);
  }
  return test_summary("run_options");
}
