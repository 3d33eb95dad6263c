/* lsph-run: the SPH solver stage. Reads a seeded file, runs it, writes the
 * same file plus /run (docs/solver.md). */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/accuracy.h"
#include "lsph/run_options.h"
#include "tool_common.h"

static volatile sig_atomic_t stop_flag = 0;
static void on_signal(int sig) {
  (void)sig;
  stop_flag = 1;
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

int main(int argc, char **argv) {
  tool_init("run");
  lsph_run_options o;
  lsph_error e = {0};
  if (lsph_run_options_parse(argc, argv, &o, &e)) tool_usage_error("%s", e.msg);
  if (o.help || o.list_options) {
    char *text = o.help ? lsph_run_options_help() : lsph_run_options_list();
    if (!text) return tool_report(lsph_fail(&e, LSPH_ENOMEM, "out of memory"), &e);
    fputs(text, stdout);
    free(text);
    return 0;
  }
  if (o.version) {
    tool_print_version();
    return 0;
  }
  lsph_run_request *rq = &o.rq;
  if (!rq->resume) rq->input = tool_input(rq->input);
  if (!rq->dry_run) {
    rq->output = tool_output(rq->output);
    if (!rq->resume) tool_refuse_same_file(rq->input, rq->output);
  }
  char ckbuf[4096];
  if (!rq->checkpoint && rq->output && strcmp(rq->output, "-")) {
    snprintf(ckbuf, sizeof ckbuf, "%s.ckpt", rq->output);
    rq->checkpoint = ckbuf;
  }
  if (!rq->output) rq->output = "-";
  rq->stop = &stop_flag;
  rq->argc = argc;
  rq->argv = argv;
  rq->program = "lsph-run";
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  lsph_log lg = tool_log(o.quiet);
  lsph_run_summary sum;
  int rc = lsph_run_file(rq, &o.c, &lg, &sum, &e);
  tool_progress_done();
  if (rc == LSPH_OK && rq->dry_run) {
    printf("fluid particles:    %zu\n", sum.fluid);
    printf("boundary particles: %zu (%zu near the fluid at the start)\n", sum.boundary,
           sum.active_boundary);
    printf("smoothing length:   %.4g m\n", sum.h);
    printf("speed of sound:     %.4g m/s (h_max %.4g m)\n", sum.c0, sum.h_max);
    printf("first time step:    %.4g s\n", sum.dt0);
    printf("memory:             %.1f MiB\n", sum.memory_bytes / 1048576.0);
    printf("estimated steps:    %.0f to t = %g s%s\n", sum.est_steps, sum.end_time,
           o.c.until_rest ? " (the --max-time cap)" : "");
    printf("estimated wall:     %.0f s (at the first step's time step and cost)\n",
           sum.est_seconds);
    if (o.target_error > 0) return target_report(o.target_error, &sum, &o.c);
  }
  return tool_report(rc, &e);
}
