/* What lsph-run prints after a dry run: the estimate, and with a target
 * error what the validation ladder backs (docs/solver.md, "Dry run"). */
#define _GNU_SOURCE /* open_memstream */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "lsph/accuracy.h"
#include "lsph/run_options.h"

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
static int target_report(FILE *f, double target, const lsph_run_summary *sum,
                         const lsph_solver_controls *c) {
  double n = sum->release_particles, dp = sum->dp, thick = n * dp;
  double lo = lsph_accuracy_coarsest_measured(), hi = lsph_accuracy_finest_measured();
  fprintf(f,
          "release thickness:  %.3g particle%s across: %.4g m, the mean thickness normal to\n"
          "                    the terrain under the fluid, over dp = %.4g m\n",
          n, n == 1 ? "" : "s", thick, dp);
  fprintf(f,
          "accuracy basis:     %s\n"
          "                    (docs/validation.md, case 4), measured at %.0f to %.0f particles\n"
          "                    across the column height\n",
          lsph_accuracy_basis(), lo, hi);
  lsph_accuracy_bound b = lsph_accuracy_bound_at(n);
  if (b.range < 0)
    fprintf(f,
            "expected error:     unknown: %.3g particle%s across is coarser than the ladder\n"
            "                    ran (%.0f)\n",
            n, n == 1 ? "" : "s", lo);
  else
    fprintf(f,
            "expected error:     %.2f%%, the worst the ladder measured at this or a finer\n"
            "                    resolution (%s at %.3g particles across%s)\n",
            100 * b.error, b.series, b.at_particles,
            b.range > 0 ? "; this file is finer than the ladder ran" : "");
  int met = b.range >= 0 && b.error <= target;
  double need = lsph_accuracy_particles_for(target);
  fprintf(f, "target error:       %.3g%%: %s\n", 100 * target,
          met        ? "met"
          : need > 0 ? "not met"
                     : "not met, and below what the ladder reached");
  if (need > 0) {
    double n_new = round3(need, 1);
    double dp_new = round3(thick / n_new, 0), ratio = dp / dp_new;
    int limit = sum->dt0_limit;
    double q = limit == LSPH_DT_VISCOUS ? 2 : limit == LSPH_DT_FORCE ? 0.5 : 1;
    const char *lname = limit == LSPH_DT_VISCOUS ? "viscous"
                        : limit == LSPH_DT_FORCE ? "force"
                                                 : "CFL";
    fprintf(f, "coarsest meeting:   %.3g particles across, dp = %.4g m (%s)\n", n_new, dp_new,
            ratio < 1   ? "coarser than this file's"
            : ratio > 1 ? "finer than this file's"
                        : "this file's");
    if (need <= lo * (1 + 1e-9))
      fprintf(f, "                    (the ladder ran nothing coarser: fewer may do, unknown)\n");
    double wall = sum->est_seconds * pow(ratio, sum->dim + q);
    char days[64] = "";
    if (wall >= 86400)
      snprintf(days, sizeof days, " (%.3g days)", wall / 86400);
    else if (wall >= 3600)
      snprintf(days, sizeof days, " (%.3g h)", wall / 3600);
    fprintf(f,
            "                    %.3g fluid particles, %.3g s estimated wall%s\n"
            "                    (this file's x (dp/dp_new)^%g: particles ^%d, steps ^%g by\n"
            "                    the first step's %s limit)\n",
            sum->fluid * pow(ratio, sum->dim), wall, days, sum->dim + q, sum->dim, q, lname);
  } else {
    lsph_accuracy_bound fb = lsph_accuracy_bound_at(hi);
    fprintf(f,
            "coarsest meeting:   none: the ladder's run-out errors came no lower than %.2f%%\n"
            "                    (%s at %.3g particles across, the finest it ran);\n"
            "                    a finer spacing is not promised to do better\n",
            100 * fb.error, fb.series, fb.at_particles);
  }
  if (c->kernel != LSPH_KERNEL_CUBIC || c->free_slip || c->rheology != LSPH_RHEO_CROSS)
    fprintf(f,
            "note:               the ladder's columns ran the cubic kernel, friction walls\n"
            "                    and the Cross model; this run's options differ\n");
  fprintf(f,
          "caveat:             the ladder's columns are 2D, on a flat floor, of one sand:\n"
          "                    on this terrain and material the error may differ\n");
  return met ? 0 : need > 0 ? 3 : 4;
}

char *lsph_run_dry_run_report(const lsph_run_summary *sum, const lsph_solver_controls *c,
                              double target, int *status) {
  char *text = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&text, &len);
  if (!f) return NULL;
  fprintf(f, "fluid particles:    %zu\n", sum->fluid);
  fprintf(f, "boundary particles: %zu (%zu near the fluid at the start)\n", sum->boundary,
          sum->active_boundary);
  fprintf(f, "smoothing length:   %.4g m\n", sum->h);
  fprintf(f, "speed of sound:     %.4g m/s (h_max %.4g m)\n", sum->c0, sum->h_max);
  fprintf(f, "first time step:    %.4g s\n", sum->dt0);
  fprintf(f,
          "memory:             %.1f MiB peak resident: the sim %.1f, the file %.1f (%s),\n"
          "                    the process before it %.1f; %.1f MiB for a short run\n"
          "                    (the fluid's boundary lists as the first build wrote them)\n",
          sum->memory_bytes / 1048576.0, sum->memory_sim / 1048576.0,
          sum->memory_file / 1048576.0, sum->memory_when == 2   ? "at the save, the sim freed"
          : sum->memory_when == 1 ? "in the step loop"
                                  : "at the load",
          sum->memory_base / 1048576.0, sum->memory_short / 1048576.0);
  fprintf(f, "estimated steps:    %.0f to t = %g s%s\n", sum->est_steps, sum->end_time,
          c->until_rest ? " (the --max-time cap)" : "");
  fprintf(f,
          "estimated wall:     %.*f s (at the first step's time step; a step %.3g s, the\n"
          "                    first, with its reorder and list build, %.3g s)\n",
          sum->est_seconds >= 10 ? 0 : 2, sum->est_seconds, sum->est_steps > 0 ? sum->est_seconds / sum->est_steps : 0.0,
          sum->est_step_first);
  *status = target > 0 ? target_report(f, target, sum, c) : 0;
  if (fclose(f)) {
    free(text);
    return NULL;
  }
  return text;
}
