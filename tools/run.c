/* lsph-run: the SPH solver stage. Reads a seeded file, runs it, writes the
 * same file plus /run (docs/solver.md). */
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/accuracy.h"
#include "lsph/solver.h"
#include "tool_common.h"

static volatile sig_atomic_t stop_flag = 0;
static void on_signal(int sig) {
  (void)sig;
  stop_flag = 1;
}

static void help(void) {
  printf(
      "Usage: lsph-run [IN] [-o OUT] (--time S | --until-rest | --max-steps N) [options]\n"
      "Run the SPH landslide solver on a seeded file (from lsph-seed) and write the\n"
      "same file with /run added: controls, time series, snapshots, final state and,\n"
      "on a DEM, per-cell maxima. IN and OUT are files or '-' (stdin/stdout, the\n"
      "defaults when not a terminal). A file OUT gets an XDMF sidecar OUT.xmf.\n"
      "\n"
      "Stopping and output:\n"
      "  --time S             simulate S seconds\n"
      "  --until-rest         stop when the kinetic energy has stayed below\n"
      "                       --rest-fraction of its peak for --rest-time seconds\n"
      "  --rest-fraction F    (default 0.01)\n"
      "  --rest-time S        (default 2)\n"
      "  --max-time S         hard cap on simulated time with --until-rest (600)\n"
      "  --max-steps N        stop after N time steps in all (a resumed run counts\n"
      "                       the steps before; alone, or with --time or\n"
      "                       --until-rest: whichever comes first)\n"
      "  --snapshot-every S   write a snapshot every S simulated seconds (none)\n"
      "  --series-every S     record the time series every S seconds (every step)\n"
      "  --freeze-speed V     m/s: hold at rest, and skip the sums of, a particle\n"
      "                       whose neighbourhood has stayed slower than V for\n"
      "                       --rest-time, until a neighbour moves (the rest\n"
      "                       economy; default 0: off; docs/economies.md)\n"
      "  -o, --output OUT     the run file\n"
      "  --checkpoint FILE    where checkpoints go (default OUT.ckpt for a file OUT);\n"
      "                       one is also written on SIGINT/SIGTERM\n"
      "  --checkpoint-every S wall-clock seconds between checkpoints (600; 0 none)\n"
      "  --resume FILE        continue a checkpoint or run file (IN not needed;\n"
      "                       physics controls come from FILE)\n"
      "  -j, --threads N      OpenMP threads (default: all)\n"
      "  --dry-run            print particle counts, memory and an estimated wall\n"
      "                       time, and exit\n"
      "  --target-error E     with --dry-run: the run-out error (relative, 0.05 for\n"
      "                       5%%) that the validation ladder measured at this file's\n"
      "                       resolution (particles across the release thickness),\n"
      "                       whether that meets E, and the coarsest spacing that\n"
      "                       does, with its estimated cost (exit 3 when this file\n"
      "                       does not meet E, 4 when no spacing the ladder ran did)\n"
      "  -q, --quiet          no info messages\n"
      "\n"
      "Physics (defaults are the paper's):\n"
      "  --kernel cubic|wendland  smoothing kernel (cubic)\n"
      "  --h-factor F         h = F * dp (1.3 cubic, 1.5 wendland)\n"
      "  --rheology cross|bingham|newtonian|elastoplastic  (cross; newtonian uses mu_B;\n"
      "                       elastoplastic: solid below the Mohr-Coulomb yield, no\n"
      "                       creep, a Coulomb friction boundary; docs/solver.md)\n"
      "  --poisson-ratio NU   elastoplastic: Poisson's ratio of the elastic part, in\n"
      "                       [0, 0.49] (0.3); G = 3 (1 - 2 NU) / (2 (1 + NU)) rho0 c0^2\n"
      "  --shear-modulus PA   elastoplastic: the shear modulus G instead (Pa)\n"
      "  --basal-friction-angle DEG  elastoplastic: friction angle of the Coulomb\n"
      "                       friction boundary, in [0, 90) (the material's)\n"
      "  --ep-damping A       elastoplastic: the damping viscosity nu = A h c0 / 8, in\n"
      "                       [0, 4] (1): a mass at rest settles instead of ringing\n"
      "  --mu0-ratio R        Cross model mu0 / mu_B (1000)\n"
      "  --shear-floor G      1/s, shear-rate floor of plain Bingham (1e-9)\n"
      "  --free-slip          every boundary free slip (no wall shear)\n"
      "  --no-terrain-hold    do not put fluid particles that went below the terrain's\n"
      "                       surface (the file's DEM or profile) back on it after each\n"
      "                       step (docs/solver.md, \"Terrain that holds\")\n"
      "  --integrator pec|pc  time integrator: the paper's predictor-corrector with\n"
      "                       its predictor on the last step's mid-point rates, one\n"
      "                       evaluation a step (pec, the default), or on rates\n"
      "                       evaluated at the step's start, two a step (pc); see\n"
      "                       docs/solver.md, \"Time integration\"\n"
      "  --cfl F              CFL factor of eq 28 (0.25)\n"
      "  --viscous-factor F   viscous factor of eq 28 (0.125)\n"
      "  --force-factor F     force factor of eq 28 (0.25)\n"
      "  --c0 M_S             speed of sound (default 10 sqrt(g h_max))\n"
      "  --c0-beta B          the 10 above\n"
      "  --h-max M            height for c0 (default: the larger of the mass's\n"
      "                       thickness and its fall height to the lowest terrain)\n"
      "  --alpha A            artificial viscosity alpha (0.1; 1 with elastoplastic)\n"
      "  --beta B             artificial viscosity beta (0.01)\n"
      "  --delta none|plain|marrone  delta-SPH density diffusion (marrone)\n"
      "  --delta-xi X         delta-SPH coefficient (0.1)\n"
      "  --viscous-form stress|morris  the viscous force: the divergence of the\n"
      "                       stress 2 mu_eff D (the paper's, default) or Morris et\n"
      "                       al. 1997's Laplacian with the same mu_eff\n"
      "  --gravity G          m/s^2 along -z (9.81)\n"
      "  --density-band F     blow-up when |rho/rho0 - 1| > F (0.3)\n"
      "  --dt-floor F         stop when the viscous or force limit gives a step below\n"
      "                       F times the sound-speed step (1e-6; 0 never)\n"
      "  --pairing-limit F    stop when more than F of the fluid particles sit closer\n"
      "                       than dp/4 to a neighbour (default 0: never; above 0.1\n"
      "                       a warning is given, and the share is recorded in\n"
      "                       /run/series/paired_share)\n"
      "  --help, --version\n"
      "\n"
      "Exit status: 0 done, 1 data or run-time error (blow-up: the last good state\n"
      "is kept in OUT), 2 usage error; with --target-error, 3 the file's spacing\n"
      "does not meet E, 4 E is below what the validation ladder reached.\n"
      "\n"
      "Example:\n"
      "  lsph-dem2bnd dem.tif -s 7.5 | lsph-seed --release src.geojson --thickness 25 \\\n"
      "    --material shuicheng.toml | lsph-run --until-rest -o run.h5 && lsph-post run.h5\n");
}

/* 3 significant digits, rounded up or down */
static double round3(double x, int up) {
  if (!(x > 0)) return x;
  double p = pow(10.0, floor(log10(x)) - 2);
  return (up ? ceil(x / p - 1e-9) : floor(x / p + 1e-9)) * p;
}

/* --target-error: what the validation ladder backs at this file's
 * resolution, and the coarsest resolution that meets the target
 * (lsph/accuracy.h, docs/solver.md "Dry run"). Returns the exit status: 0
 * met, 3 not met, 4 the target is below what the ladder reached. */
static int target_report(double target, const lsph_run_summary *sum,
                         const lsph_solver_controls *c) {
  double n = sum->release_particles, dp = sum->dp, thick = n * dp;
  double lo = lsph_accuracy_coarsest_measured(), hi = lsph_accuracy_finest_measured();
  printf("release thickness:  %.3g particle%s across: %.4g m, the mean thickness normal to\n"
         "                    the terrain under the fluid, over dp = %.4g m\n", n,
         n == 1 ? "" : "s", thick, dp);
  printf("accuracy basis:     %s\n"
         "                    (docs/validation.md, case 4), measured at %.0f to %.0f particles\n"
         "                    across the column height\n", lsph_accuracy_basis(), lo, hi);
  lsph_accuracy_bound b = lsph_accuracy_bound_at(n);
  if (b.range < 0)
    printf("expected error:     unknown: %.3g particle%s across is coarser than the ladder\n"
           "                    ran (%.0f)\n", n, n == 1 ? "" : "s", lo);
  else
    printf("expected error:     %.2f%%, the worst the ladder measured at this or a finer\n"
           "                    resolution (%s at %.3g particles across%s)\n",
           100 * b.error, b.series, b.at_particles,
           b.range > 0 ? "; this file is finer than the ladder ran" : "");
  int met = b.range >= 0 && b.error <= target;
  double need = lsph_accuracy_particles_for(target);
  printf("target error:       %.3g%%: %s\n", 100 * target,
         met ? "met" : need > 0 ? "not met" : "not met, and below what the ladder reached");
  if (need > 0) {
    double n_new = round3(need, 1);
    double dp_new = round3(thick / n_new, 0), ratio = dp / dp_new;
    int limit = sum->dt0_limit;
    double q = limit == LSPH_DT_VISCOUS ? 2 : limit == LSPH_DT_FORCE ? 0.5 : 1;
    const char *lname = limit == LSPH_DT_VISCOUS ? "viscous" : limit == LSPH_DT_FORCE ? "force" : "CFL";
    printf("coarsest meeting:   %.3g particles across, dp = %.4g m (%s)\n", n_new, dp_new,
           ratio < 1 ? "coarser than this file's" : ratio > 1 ? "finer than this file's"
                                                       : "this file's");
    if (need <= lo * (1 + 1e-9))
      printf("                    (the ladder ran nothing coarser: fewer may do, unknown)\n");
    double wall = sum->est_seconds * pow(ratio, sum->dim + q);
    char days[64] = "";
    if (wall >= 86400) snprintf(days, sizeof days, " (%.3g days)", wall / 86400);
    else if (wall >= 3600) snprintf(days, sizeof days, " (%.3g h)", wall / 3600);
    printf("                    %.3g fluid particles, %.3g s estimated wall%s\n"
           "                    (this file's x (dp/dp_new)^%g: particles ^%d, steps ^%g by\n"
           "                    the first step's %s limit)\n",
           sum->fluid * pow(ratio, sum->dim), wall, days, sum->dim + q, sum->dim, q, lname);
  } else {
    lsph_accuracy_bound f = lsph_accuracy_bound_at(hi);
    printf("coarsest meeting:   none: the ladder's run-out errors came no lower than %.2f%%\n"
           "                    (%s at %.3g particles across, the finest it ran);\n"
           "                    a finer spacing is not promised to do better\n",
           100 * f.error, f.series, f.at_particles);
  }
  if (c->kernel != LSPH_KERNEL_CUBIC || c->free_slip || c->rheology != LSPH_RHEO_CROSS)
    printf("note:               the ladder's columns ran the cubic kernel, friction walls\n"
           "                    and the Cross model; this run's options differ\n");
  printf("caveat:             the ladder's columns are 2D, on a flat floor, of one sand:\n"
         "                    on this terrain and material the error may differ\n");
  return met ? 0 : need > 0 ? 3 : 4;
}

enum {
  O_TIME = 256, O_REST, O_REST_FRAC, O_REST_TIME, O_MAX_TIME, O_SNAP, O_SERIES, O_CKPT,
  O_CKPT_EVERY, O_RESUME, O_DRY, O_KERNEL, O_INTEG, O_HF, O_RHEO, O_MU0, O_FLOOR, O_FREE, O_CFL,
  O_VISC, O_FORCE, O_C0, O_C0B, O_HMAX, O_ALPHA, O_BETA, O_DELTA, O_XI, O_GRAV, O_BAND, O_DTFLOOR,
  O_PAIRING, O_POISSON, O_SHEAR_MOD, O_BASAL, O_EP_DAMP, O_NO_HOLD, O_VFORM, O_MAX_STEPS, O_TARGET, O_FREEZE, O_HELP, O_VERSION
};

int main(int argc, char **argv) {
  tool_init("run");
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  lsph_run_request rq;
  memset(&rq, 0, sizeof rq);
  rq.checkpoint_every = 600;
  const char *out = NULL;
  int have_time = 0, quiet = 0, physics = 0, ck_given = 0, alpha_given = 0;
  double target = 0; /* --target-error; 0: not asked */
  static const struct option opts[] = {
      {"output", required_argument, 0, 'o'}, {"threads", required_argument, 0, 'j'},
      {"quiet", no_argument, 0, 'q'}, {"time", required_argument, 0, O_TIME},
      {"until-rest", no_argument, 0, O_REST}, {"rest-fraction", required_argument, 0, O_REST_FRAC},
      {"rest-time", required_argument, 0, O_REST_TIME}, {"max-time", required_argument, 0, O_MAX_TIME},
      {"snapshot-every", required_argument, 0, O_SNAP}, {"series-every", required_argument, 0, O_SERIES},
      {"checkpoint", required_argument, 0, O_CKPT}, {"checkpoint-every", required_argument, 0, O_CKPT_EVERY},
      {"resume", required_argument, 0, O_RESUME}, {"dry-run", no_argument, 0, O_DRY},
      {"kernel", required_argument, 0, O_KERNEL}, {"h-factor", required_argument, 0, O_HF},
      {"integrator", required_argument, 0, O_INTEG},
      {"rheology", required_argument, 0, O_RHEO}, {"mu0-ratio", required_argument, 0, O_MU0},
      {"shear-floor", required_argument, 0, O_FLOOR}, {"free-slip", no_argument, 0, O_FREE},
      {"cfl", required_argument, 0, O_CFL}, {"viscous-factor", required_argument, 0, O_VISC},
      {"force-factor", required_argument, 0, O_FORCE}, {"c0", required_argument, 0, O_C0},
      {"c0-beta", required_argument, 0, O_C0B}, {"h-max", required_argument, 0, O_HMAX},
      {"alpha", required_argument, 0, O_ALPHA}, {"beta", required_argument, 0, O_BETA},
      {"delta", required_argument, 0, O_DELTA}, {"delta-xi", required_argument, 0, O_XI},
      {"gravity", required_argument, 0, O_GRAV}, {"density-band", required_argument, 0, O_BAND},
      {"dt-floor", required_argument, 0, O_DTFLOOR},
      {"pairing-limit", required_argument, 0, O_PAIRING},
      {"freeze-speed", required_argument, 0, O_FREEZE},
      {"max-steps", required_argument, 0, O_MAX_STEPS},
      {"viscous-form", required_argument, 0, O_VFORM},
      {"poisson-ratio", required_argument, 0, O_POISSON},
      {"shear-modulus", required_argument, 0, O_SHEAR_MOD},
      {"basal-friction-angle", required_argument, 0, O_BASAL},
      {"ep-damping", required_argument, 0, O_EP_DAMP},
      {"no-terrain-hold", no_argument, 0, O_NO_HOLD},
      {"target-error", required_argument, 0, O_TARGET},
      {"help", no_argument, 0, O_HELP}, {"version", no_argument, 0, O_VERSION}, {0, 0, 0, 0}};
  int ch;
  opterr = 0;
  while ((ch = getopt_long(argc, argv, "o:j:q", opts, NULL)) != -1) {
    const char *on = optind > 1 ? argv[optind - 1] : "option";
    if (ch >= O_KERNEL && ch <= O_VFORM) physics = 1;
    switch (ch) {
      case 'o': out = optarg; break;
      case 'j': rq.threads = (int)tool_parse_long("--threads", optarg);
        if (rq.threads < 1) tool_usage_error("--threads: must be at least 1");
        break;
      case 'q': quiet = 1; break;
      case O_TIME: c.end_time = tool_parse_double("--time", optarg); have_time = 1;
        if (!(c.end_time > 0)) tool_usage_error("--time: must be positive");
        break;
      case O_REST: c.until_rest = 1; break;
      case O_REST_FRAC: c.rest_fraction = tool_parse_double("--rest-fraction", optarg); break;
      case O_REST_TIME: c.rest_time = tool_parse_double("--rest-time", optarg); break;
      case O_MAX_TIME: c.max_time = tool_parse_double("--max-time", optarg);
        if (!(c.max_time > 0)) tool_usage_error("--max-time: must be positive");
        break;
      case O_SNAP: c.snapshot_every = tool_parse_double("--snapshot-every", optarg);
        if (c.snapshot_every < 0) tool_usage_error("--snapshot-every: must not be negative");
        break;
      case O_SERIES: c.series_every = tool_parse_double("--series-every", optarg); break;
      case O_CKPT: rq.checkpoint = optarg; ck_given = 1; break;
      case O_CKPT_EVERY: rq.checkpoint_every = tool_parse_double("--checkpoint-every", optarg); break;
      case O_RESUME: rq.resume = optarg; break;
      case O_DRY: rq.dry_run = 1; break;
      case O_KERNEL:
        if (!strcmp(optarg, "cubic")) c.kernel = LSPH_KERNEL_CUBIC;
        else if (!strcmp(optarg, "wendland")) c.kernel = LSPH_KERNEL_WENDLAND;
        else tool_usage_error("--kernel: '%s' is not cubic or wendland", optarg);
        break;
      case O_HF: c.h_factor = tool_parse_double("--h-factor", optarg);
        if (!(c.h_factor >= 0.8 && c.h_factor <= 3)) tool_usage_error("--h-factor: must be in [0.8, 3]");
        break;
      case O_RHEO:
        if (!strcmp(optarg, "cross")) c.rheology = LSPH_RHEO_CROSS;
        else if (!strcmp(optarg, "bingham")) c.rheology = LSPH_RHEO_BINGHAM;
        else if (!strcmp(optarg, "newtonian")) c.rheology = LSPH_RHEO_NEWTONIAN;
        else if (!strcmp(optarg, "elastoplastic")) c.rheology = LSPH_RHEO_ELASTOPLASTIC;
        else tool_usage_error("--rheology: '%s' is not cross, bingham, newtonian or elastoplastic",
                              optarg);
        break;
      case O_POISSON: c.poisson_ratio = tool_parse_double("--poisson-ratio", optarg);
        if (!(c.poisson_ratio >= 0 && c.poisson_ratio <= 0.49))
          tool_usage_error("--poisson-ratio: %s is not in [0, 0.49]", optarg);
        break;
      case O_SHEAR_MOD: c.shear_modulus = tool_parse_double("--shear-modulus", optarg);
        if (!(c.shear_modulus > 0 && c.shear_modulus <= 1e12))
          tool_usage_error("--shear-modulus: %s Pa is not in (0, 1e12]", optarg);
        break;
      case O_EP_DAMP: c.ep_damping = tool_parse_double("--ep-damping", optarg);
        if (!(c.ep_damping >= 0 && c.ep_damping <= 4))
          tool_usage_error("--ep-damping: %s is not in [0, 4]", optarg);
        break;
      case O_BASAL: c.basal_friction_deg = tool_parse_double("--basal-friction-angle", optarg);
        if (!(c.basal_friction_deg >= 0 && c.basal_friction_deg < 90))
          tool_usage_error("--basal-friction-angle: %s degrees is not in [0, 90)", optarg);
        break;
      case O_MU0: c.mu0_ratio = tool_parse_double("--mu0-ratio", optarg);
        if (!(c.mu0_ratio >= 1)) tool_usage_error("--mu0-ratio: must be at least 1");
        break;
      case O_FLOOR: c.shear_floor = tool_parse_double("--shear-floor", optarg);
        if (!(c.shear_floor > 0)) tool_usage_error("--shear-floor: must be positive");
        break;
      case O_FREE: c.free_slip = 1; break;
      case O_NO_HOLD: c.terrain_hold = 0; break;
      case O_INTEG:
        if (!strcmp(optarg, "pc")) c.integrator = LSPH_INTEGRATOR_PC;
        else if (!strcmp(optarg, "pec")) c.integrator = LSPH_INTEGRATOR_PEC;
        else tool_usage_error("--integrator: '%s' is not pc or pec", optarg);
        break;
      case O_CFL: c.cfl = tool_parse_double("--cfl", optarg);
        if (!(c.cfl > 0)) tool_usage_error("--cfl: must be positive");
        break;
      case O_VISC: c.viscous_factor = tool_parse_double("--viscous-factor", optarg);
        if (!(c.viscous_factor > 0)) tool_usage_error("--viscous-factor: must be positive");
        break;
      case O_FORCE: c.force_factor = tool_parse_double("--force-factor", optarg);
        if (!(c.force_factor > 0)) tool_usage_error("--force-factor: must be positive");
        break;
      case O_C0: c.c0 = tool_parse_double("--c0", optarg);
        if (!(c.c0 > 0)) tool_usage_error("--c0: must be positive");
        break;
      case O_C0B: c.c0_beta = tool_parse_double("--c0-beta", optarg);
        if (!(c.c0_beta > 0)) tool_usage_error("--c0-beta: must be positive");
        break;
      case O_HMAX: c.h_max = tool_parse_double("--h-max", optarg);
        if (!(c.h_max > 0)) tool_usage_error("--h-max: must be positive");
        break;
      case O_ALPHA: c.alpha_pi = tool_parse_double("--alpha", optarg); alpha_given = 1; break;
      case O_BETA: c.beta_pi = tool_parse_double("--beta", optarg); break;
      case O_DELTA:
        if (!strcmp(optarg, "none")) c.delta_form = LSPH_DELTA_NONE;
        else if (!strcmp(optarg, "plain")) c.delta_form = LSPH_DELTA_PLAIN;
        else if (!strcmp(optarg, "marrone")) c.delta_form = LSPH_DELTA_MARRONE;
        else tool_usage_error("--delta: '%s' is not none, plain or marrone", optarg);
        break;
      case O_XI: c.delta_xi = tool_parse_double("--delta-xi", optarg); break;
      case O_GRAV: c.gravity = tool_parse_double("--gravity", optarg); break;
      case O_BAND: c.density_band = tool_parse_double("--density-band", optarg);
        if (!(c.density_band > 0)) tool_usage_error("--density-band: must be positive");
        break;
      case O_DTFLOOR: c.dt_floor = tool_parse_double("--dt-floor", optarg);
        if (!(c.dt_floor >= 0 && c.dt_floor < 1)) tool_usage_error("--dt-floor: must be in [0, 1)");
        break;
      case O_PAIRING: c.pairing_limit = tool_parse_double("--pairing-limit", optarg);
        if (!(c.pairing_limit >= 0 && c.pairing_limit < 1))
          tool_usage_error("--pairing-limit: must be in [0, 1)");
        break;
      case O_VFORM:
        if (!strcmp(optarg, "stress")) c.viscous_form = LSPH_VISCOUS_STRESS;
        else if (!strcmp(optarg, "morris")) c.viscous_form = LSPH_VISCOUS_MORRIS;
        else tool_usage_error("--viscous-form: '%s' is not stress or morris", optarg);
        break;
      case O_FREEZE: c.freeze_speed = tool_parse_double("--freeze-speed", optarg);
        if (!(c.freeze_speed >= 0 && isfinite(c.freeze_speed)))
          tool_usage_error("--freeze-speed: must be a speed >= 0");
        break;
      case O_MAX_STEPS: c.max_steps = tool_parse_long("--max-steps", optarg);
        if (c.max_steps < 1) tool_usage_error("--max-steps: must be at least 1");
        break;
      case O_TARGET: target = tool_parse_double("--target-error", optarg);
        if (!(target > 0))
          tool_usage_error("--target-error: '%s' must be a positive relative error (0.05 for 5%%)",
                           optarg);
        break;
      case O_HELP: help(); return 0;
      case O_VERSION: tool_print_version(); return 0;
      default:
        if (optopt && optopt < 256) tool_usage_error("unknown option '-%c'", optopt);
        tool_usage_error("unknown or incomplete option '%s'", on);
    }
  }
  /* the elasto-plastic model's artificial viscosity damps its elastic
   * waves (docs/solver.md, "Elasto-plastic") */
  if (c.rheology == LSPH_RHEO_ELASTOPLASTIC && !alpha_given) c.alpha_pi = LSPH_EP_ALPHA;
  if (have_time && c.until_rest) tool_usage_error("give --time or --until-rest, not both");
  if (!have_time && !c.until_rest && !c.max_steps)
    tool_usage_error("give --time S, --until-rest or --max-steps N");
  if (target > 0 && !rq.dry_run) tool_usage_error("--target-error: only with --dry-run");
  if (rq.resume && physics)
    tool_usage_error("--resume: the physics controls come from %s; drop the physics options", rq.resume);
  const char *in = NULL;
  if (optind < argc) in = argv[optind++];
  if (optind < argc) tool_usage_error("unexpected argument '%s'", argv[optind]);
  if (rq.resume && in) tool_usage_error("give IN or --resume FILE, not both");
  if (!rq.resume) in = tool_input(in);
  if (!rq.dry_run) {
    out = tool_output(out);
    if (!rq.resume) tool_refuse_same_file(in, out);
  }
  char ckbuf[4096];
  if (!ck_given && out && strcmp(out, "-")) {
    snprintf(ckbuf, sizeof ckbuf, "%s.ckpt", out);
    rq.checkpoint = ckbuf;
  }
  rq.input = in;
  rq.output = out ? out : "-";
  rq.stop = &stop_flag;
  rq.argc = argc;
  rq.argv = argv;
  rq.program = "lsph-run";
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  lsph_log lg = tool_log(quiet);
  lsph_run_summary sum;
  lsph_error e = {0};
  int rc = lsph_run_file(&rq, &c, &lg, &sum, &e);
  tool_progress_done();
  if (rc == LSPH_OK && rq.dry_run) {
    printf("fluid particles:    %zu\n", sum.fluid);
    printf("boundary particles: %zu (%zu near the fluid at the start)\n", sum.boundary,
           sum.active_boundary);
    printf("smoothing length:   %.4g m\n", sum.h);
    printf("speed of sound:     %.4g m/s (h_max %.4g m)\n", sum.c0, sum.h_max);
    printf("first time step:    %.4g s\n", sum.dt0);
    printf("memory:             %.1f MiB\n", sum.memory_bytes / 1048576.0);
    printf("estimated steps:    %.0f to t = %g s%s\n", sum.est_steps, sum.end_time,
           c.until_rest ? " (the --max-time cap)" : "");
    printf("estimated wall:     %.0f s (at the first step's time step and cost)\n",
           sum.est_seconds);
    if (target > 0) return target_report(target, &sum, &c);
  }
  return tool_report(rc, &e);
}
