/* Every control and option of lsph-run, declared once.
 *
 * Generated from this table: the members of lsph_solver_controls and their
 * defaults (lsph_solver_defaults), lsph-run's getopt_long table, its --help
 * text, the parsing and range checks of lsph_run_options_parse
 * (lsph/run_options.h), the attributes of /run that keep a run's controls
 * (run/controls_io.c) and which controls a resumed run takes from its file
 * (the group column). A row is
 *
 *   X(kind, member, option, letter, meta, dflt, lo, hi, bounds, units, group, file, help)
 *
 *   kind    F64 (double), INT (int), LONG (long), FLAG (int, no argument:
 *           the option sets it to !dflt), ENUM (int, one of the names in
 *           meta), STR (const char *), HELP, VERSION, LIST (actions)
 *   member  C rows: the member of lsph_solver_controls (generated from
 *           these rows) and the name of its /run attribute; O rows: the
 *           member of lsph_run_options it sets (rq.threads: of its
 *           lsph_run_request)
 *   option  the long option, without "--"; NULL: none (a control of the
 *           file only)
 *   letter  the short option, 0 for none
 *   meta    the argument's name in --help; for ENUM the names, '|'
 *           between them, in the order of their values (0, 1, ...)
 *   dflt    the default
 *   lo, hi  the range a given value must lie in, with bounds CC [lo, hi],
 *           CO [lo, hi), OC (lo, hi], OO (lo, hi), or ANY (no check);
 *           hi = INFINITY for "positive" (OO from 0), "at least lo" (CO)
 *   units   SI units of the value ("1" for a number); a range message
 *           names them ("--shear-modulus: 0 Pa is not in (0, 1e12]")
 *   group   RUN: stopping and output, the caller's also when resuming;
 *           PHYSICS: taken from the file when resuming, and refused on
 *           the command line with --resume. Also --help's sections.
 *   file    NONE: not kept; ATTR: an attribute of /run; LATER: too, but
 *           older run files lack it (the default stands when resuming
 *           them); NAMED: ATTR and a string attribute member_name holding
 *           its name (ENUM)
 *   help    --help's text, '\n' between its lines; %D stands for the
 *           default (an ENUM's name), %R for the range, %% for %. NULL:
 *           not shown (only the hidden --list-options)
 *
 * C rows are members of lsph_solver_controls; O rows are the other options
 * of lsph-run (the request, the tool's own). --help lists them in this
 * order, grouped. Adding a control is one C row here plus the code that
 * uses it (docs/architecture.md, "Add a run control"). */
#ifndef LSPH_RUN_CONTROLS_H
#define LSPH_RUN_CONTROLS_H

/* clang-format off */
#define LSPH_RUN_CONTROLS(C, O)                                                                     \
  /* ---- stopping and output ---- */                                                              \
  C(F64, end_time, "time", 0, "S", 0.0, 0, INFINITY, OO, "s", RUN, ATTR,                           \
    "simulate S seconds")                                                                           \
  C(FLAG, until_rest, "until-rest", 0, "", 0, 0, 0, ANY, "1", RUN, ATTR,                           \
    "stop when the kinetic energy has stayed below\n"                                               \
    "--rest-fraction of its peak for --rest-time seconds")                                          \
  C(F64, rest_fraction, "rest-fraction", 0, "F", 0.01, 0, 0, ANY, "1", RUN, ATTR,                  \
    "(default %D)")                                                                                 \
  C(F64, rest_time, "rest-time", 0, "S", 2.0, 0, 0, ANY, "s", RUN, ATTR, "(default %D)")           \
  C(F64, max_time, "max-time", 0, "S", 600.0, 0, INFINITY, OO, "s", RUN, ATTR,                     \
    "hard cap on simulated time with --until-rest (%D)")                                            \
  C(LONG, max_steps, "max-steps", 0, "N", 0, 1, INFINITY, CO, "1", RUN, LATER,                     \
    "stop after N time steps in all (a resumed run counts\n"                                        \
    "the steps before; alone, or with --time or\n"                                                  \
    "--until-rest: whichever comes first)")                                                         \
  C(F64, snapshot_every, "snapshot-every", 0, "S", 0.0, 0, INFINITY, CO, "s", RUN, ATTR,           \
    "write a snapshot every S simulated seconds (none)")                                            \
  C(F64, series_every, "series-every", 0, "S", 0.0, 0, 0, ANY, "s", RUN, ATTR,                     \
    "record the time series every S seconds (every step)")                                          \
  C(F64, freeze_speed, "freeze-speed", 0, "V", 0.0, 0, INFINITY, CO, "m/s", RUN, LATER,            \
    "m/s: hold at rest, and skip the sums of, a particle\n"                                         \
    "whose neighbourhood has stayed slower than V for\n"                                            \
    "--rest-time, until a neighbour moves (the rest\n"                                              \
    "economy; default %D: off; docs/economies.md)")                                                 \
  O(STR, rq.output, "output", 'o', "OUT", 0, 0, 0, ANY, "", RUN, NONE, "the run file")             \
  O(STR, rq.checkpoint, "checkpoint", 0, "FILE", 0, 0, 0, ANY, "", RUN, NONE,                      \
    "where checkpoints go (default OUT.ckpt for a file OUT);\n"                                     \
    "one is also written on SIGINT/SIGTERM")                                                        \
  O(F64, rq.checkpoint_every, "checkpoint-every", 0, "S", 600.0, 0, 0, ANY, "s", RUN, NONE,        \
    "wall-clock seconds between checkpoints (%D; 0 none)")                                          \
  O(STR, rq.resume, "resume", 0, "FILE", 0, 0, 0, ANY, "", RUN, NONE,                              \
    "continue a checkpoint or run file (IN not needed;\n"                                           \
    "physics controls come from FILE)")                                                             \
  O(INT, rq.threads, "threads", 'j', "N", 0, 1, INFINITY, CO, "1", RUN, NONE,                      \
    "OpenMP threads (default: all)")                                                                \
  O(FLAG, rq.dry_run, "dry-run", 0, "", 0, 0, 0, ANY, "1", RUN, NONE,                              \
    "print particle counts, memory and an estimated wall\n"                                         \
    "time, and exit")                                                                               \
  O(F64, target_error, "target-error", 0, "E", 0.0, 0, INFINITY, OO, "1", RUN, NONE,               \
    "with --dry-run: the run-out error (relative, 0.05 for\n"                                       \
    "5%%) that the validation ladder measured at this file's\n"                                     \
    "resolution (particles across the release thickness),\n"                                       \
    "whether that meets E, and the coarsest spacing that\n"                                         \
    "does, with its estimated cost (exit 3 when this file\n"                                        \
    "does not meet E, 4 when no spacing the ladder ran did)")                                       \
  O(FLAG, quiet, "quiet", 'q', "", 0, 0, 0, ANY, "1", RUN, NONE, "no info messages")               \
  /* ---- physics ---- */                                                                          \
  C(ENUM, kernel, "kernel", 0, "cubic|wendland", LSPH_KERNEL_CUBIC, 0, 0, ANY, "1", PHYSICS,       \
    NAMED, "smoothing kernel (%D)")                                                                 \
  C(F64, h_factor, "h-factor", 0, "F", 0.0, 0.8, 3, CC, "1", PHYSICS, ATTR,                        \
    "h = F * dp (1.3 cubic, 1.5 wendland)")                                                         \
  C(ENUM, rheology, "rheology", 0, "cross|bingham|newtonian|elastoplastic", LSPH_RHEO_CROSS, 0, 0, \
    ANY, "1", PHYSICS, NAMED,                                                                       \
    "(%D; newtonian uses mu_B;\n"                                                                   \
    "elastoplastic: solid below the Mohr-Coulomb yield, no\n"                                       \
    "creep, a Coulomb friction boundary; docs/solver.md)")                                          \
  C(F64, poisson_ratio, "poisson-ratio", 0, "NU", 0.3, 0, 0.49, CC, "1", PHYSICS, LATER,           \
    "elastoplastic: Poisson's ratio of the elastic part, in\n"                                      \
    "%R (%D); G = 3 (1 - 2 NU) / (2 (1 + NU)) rho0 c0^2")                                           \
  C(F64, shear_modulus, "shear-modulus", 0, "PA", 0.0, 0, 1e12, OC, "Pa", PHYSICS, LATER,          \
    "elastoplastic: the shear modulus G instead (Pa)")                                              \
  C(F64, basal_friction_deg, "basal-friction-angle", 0, "DEG", -1.0, 0, 90, CO, "degrees",         \
    PHYSICS, LATER,                                                                                 \
    "elastoplastic: friction angle of the Coulomb\n"                                                \
    "friction boundary, in %R (the material's)")                                                    \
  C(F64, ep_damping, "ep-damping", 0, "A", 1.0, 0, 4, CC, "1", PHYSICS, LATER,                     \
    "elastoplastic: the damping viscosity nu = A h c0 / 8, in\n"                                    \
    "%R (%D): a mass at rest settles instead of ringing")                                           \
  C(F64, mu0_ratio, "mu0-ratio", 0, "R", 1000.0, 1, INFINITY, CO, "1", PHYSICS, ATTR,              \
    "Cross model mu0 / mu_B (%D)")                                                                  \
  C(F64, shear_floor, "shear-floor", 0, "G", 1e-9, 0, INFINITY, OO, "1/s", PHYSICS, ATTR,          \
    "1/s, shear-rate floor of plain Bingham (%D)")                                                  \
  C(FLAG, free_slip, "free-slip", 0, "", 0, 0, 0, ANY, "1", PHYSICS, ATTR,                         \
    "every boundary free slip (no wall shear)")                                                     \
  C(FLAG, terrain_hold, "no-terrain-hold", 0, "", 1, 0, 0, ANY, "1", PHYSICS, LATER,               \
    "do not put fluid particles that went below the terrain's\n"                                    \
    "surface (the file's DEM or profile) back on it after each\n"                                   \
    "step (docs/solver.md, \"Terrain that holds\")")                                                \
  C(ENUM, integrator, "integrator", 0, "pc|pec", LSPH_INTEGRATOR_PEC, 0, 0, ANY, "1", PHYSICS,     \
    LATER,                                                                                          \
    "time integrator: the paper's predictor-corrector with\n"                                       \
    "its predictor on the last step's mid-point rates, one\n"                                       \
    "evaluation a step (pec, the default), or on rates\n"                                           \
    "evaluated at the step's start, two a step (pc); see\n"                                         \
    "docs/solver.md, \"Time integration\"")                                                         \
  C(F64, cfl, "cfl", 0, "F", 0.25, 0, INFINITY, OO, "1", PHYSICS, ATTR,                            \
    "CFL factor of eq 28 (%D)")                                                                     \
  C(F64, viscous_factor, "viscous-factor", 0, "F", 0.125, 0, INFINITY, OO, "1", PHYSICS, ATTR,     \
    "viscous factor of eq 28 (%D)")                                                                 \
  C(F64, force_factor, "force-factor", 0, "F", 0.25, 0, INFINITY, OO, "1", PHYSICS, ATTR,          \
    "force factor of eq 28 (%D)")                                                                   \
  C(F64, c0, "c0", 0, "M_S", 0.0, 0, INFINITY, OO, "m/s", PHYSICS, ATTR,                           \
    "speed of sound (default 10 sqrt(g h_max))")                                                    \
  C(F64, c0_beta, "c0-beta", 0, "B", 10.0, 0, INFINITY, OO, "1", PHYSICS, ATTR, "the 10 above")    \
  C(F64, h_max, "h-max", 0, "M", 0.0, 0, INFINITY, OO, "m", PHYSICS, ATTR,                         \
    "height for c0 (default: the larger of the mass's\n"                                            \
    "thickness and its fall height to the lowest terrain)")                                         \
  C(F64, alpha_pi, "alpha", 0, "A", 0.1, 0, 0, ANY, "1", PHYSICS, ATTR,                            \
    "artificial viscosity alpha (%D; 1 with elastoplastic)")                                        \
  C(F64, beta_pi, "beta", 0, "B", 0.01, 0, 0, ANY, "1", PHYSICS, ATTR,                             \
    "artificial viscosity beta (%D)")                                                               \
  C(ENUM, delta_form, "delta", 0, "none|plain|marrone", LSPH_DELTA_MARRONE, 0, 0, ANY, "1",        \
    PHYSICS, ATTR, "delta-SPH density diffusion (%D)")                                              \
  C(F64, delta_xi, "delta-xi", 0, "X", 0.1, 0, 0, ANY, "1", PHYSICS, ATTR,                         \
    "delta-SPH coefficient (%D)")                                                                   \
  C(ENUM, viscous_form, "viscous-form", 0, "stress|morris", LSPH_VISCOUS_STRESS, 0, 0, ANY, "1",   \
    PHYSICS, LATER,                                                                                 \
    "the viscous force: the divergence of the\n"                                                    \
    "stress 2 mu_eff D (the paper's, default) or Morris et\n"                                       \
    "al. 1997's Laplacian with the same mu_eff")                                                    \
  C(F64, gravity, "gravity", 0, "G", LSPH_GRAVITY, 0, 0, ANY, "m/s^2", PHYSICS, ATTR,              \
    "m/s^2 along -z (%D)")                                                                          \
  C(F64, density_band, "density-band", 0, "F", 0.3, 0, INFINITY, OO, "1", PHYSICS, ATTR,           \
    "blow-up when |rho/rho0 - 1| > F (%D)")                                                         \
  C(F64, dt_floor, "dt-floor", 0, "F", 1e-6, 0, 1, CO, "1", PHYSICS, LATER,                        \
    "stop when the viscous or force limit gives a step below\n"                                     \
    "F times the sound-speed step (%D; 0 never)")                                                   \
  C(F64, pairing_limit, "pairing-limit", 0, "F", 0.0, 0, 1, CO, "1", PHYSICS, LATER,               \
    "stop when more than F of the fluid particles sit closer\n"                                     \
    "than dp/4 to a neighbour (default %D: never; above 0.1\n"                                      \
    "a warning is given, and the share is recorded in\n"                                            \
    "/run/series/paired_share)")                                                                    \
  O(HELP, help, "help", 0, "", 0, 0, 0, ANY, "", PHYSICS, NONE, "")                                \
  O(VERSION, version, "version", 0, "", 0, 0, 0, ANY, "", PHYSICS, NONE, "")                       \
  O(LIST, list_options, "list-options", 0, "", 0, 0, 0, ANY, "", PHYSICS, NONE, NULL)              \
  /* ---- controls of the file only (no option) ---- */                                            \
  C(F64, delta_eps, NULL, 0, "", 0.01, 0, 0, ANY, "1", PHYSICS, ATTR,                              \
    "epsilon of delta-SPH (eqs 7-8)")                                                               \
  C(INT, reorder_every, NULL, 0, "", 20, 0, 0, ANY, "1", PHYSICS, ATTR,                            \
    "steps between sorting the particles by cell (0: 20)")
/* clang-format on */

/* The columns' values (the table names them without the prefix). */
enum lsph_rc_kind {
  LSPH_RC_F64, LSPH_RC_INT, LSPH_RC_LONG, LSPH_RC_FLAG, LSPH_RC_ENUM, LSPH_RC_STR,
  LSPH_RC_HELP, LSPH_RC_VERSION, LSPH_RC_LIST
};
enum lsph_rc_bounds { LSPH_RC_ANY, LSPH_RC_CC, LSPH_RC_CO, LSPH_RC_OC, LSPH_RC_OO };
enum lsph_rc_group { LSPH_RC_RUN, LSPH_RC_PHYSICS };
enum lsph_rc_file { LSPH_RC_NONE, LSPH_RC_ATTR, LSPH_RC_LATER, LSPH_RC_NAMED };

/* The C type of a member of each kind. */
#define LSPH_RC_TYPE_F64 double
#define LSPH_RC_TYPE_INT int
#define LSPH_RC_TYPE_LONG long
#define LSPH_RC_TYPE_FLAG int
#define LSPH_RC_TYPE_ENUM int
#define LSPH_RC_TYPE_STR const char *
#define LSPH_RC_TYPE_HELP int
#define LSPH_RC_TYPE_VERSION int
#define LSPH_RC_TYPE_LIST int

#endif
