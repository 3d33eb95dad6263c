/* lsph-ensemble: a study of many members (docs/ensembles.md): `sample`
 * draws the design and writes the table, a Makefile and a Slurm job
 * array; `products` turns the members' results into probabilities,
 * distributions and rank correlations; `calibrate` searches the inputs
 * for the best match of an observed deposit (the library's NLopt loop
 * calls run_member below for each evaluation). */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <limits.h>
#include <signal.h>
#include <sys/wait.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lsph/ensemble.h"
#include "plotter.h"
#include "tool_common.h"

static void usage(void) {
  printf(
      "Usage: lsph-ensemble sample STUDY.toml -o DIR [--overwrite] [-q]\n"
      "       lsph-ensemble products DIR [-o OUTDIR] [--plots] [-q]\n"
      "       lsph-ensemble calibrate STUDY.toml -o DIR [--overwrite] [-q]\n"
      "Run a landslide study as an ensemble of members (docs/ensembles.md).\n"
      "\n"
      "sample    read the study file, draw its Latin hypercube and write\n"
      "          DIR/samples.csv (member id and each input's value), a copy of\n"
      "          the study (DIR/study.toml), DIR/Makefile (make -C DIR -j N runs\n"
      "          the members not yet done: dem2bnd, seed, run, post into\n"
      "          DIR/members/NNN/) and DIR/slurm.sh (sbatch DIR/slurm.sh: a job\n"
      "          array, one task per member, through the same Makefile).\n"
      "          A DIR holding another study's members is refused unless\n"
      "          --overwrite (which removes DIR/members and DIR/products).\n"
      "products  read the members' rasters and figures and write, in\n"
      "          DIR/products (or OUTDIR): probability_*.tif (GeoTIFF, the\n"
      "          DEM's CRS), members.csv, distributions.csv and sensitivity.csv.\n"
      "          Members that failed or did not run are counted and named\n"
      "          (stderr, members.csv, the rasters' metadata); probabilities are\n"
      "          over the members that finished. With --plots, a map of each\n"
      "          probability over a hillshade of the terrain, with the release\n"
      "          areas: probability_*.png (gnuplot), with its tables and\n"
      "          variables file beside it.\n"
      "calibrate search the study's [calibration] inputs within their ranges\n"
      "          (NLopt, Nelder-Mead by default) for the best match of the\n"
      "          observed outline (the CSI, maximised) or run-out (|error|,\n"
      "          minimised); each evaluation is member DIR/members/NNN, run by\n"
      "          make -C DIR member-NNN. Writes DIR/calibration.csv (every\n"
      "          evaluation) and DIR/calibration_best.csv (those within the\n"
      "          margin of the best, best first); one summary line on stderr.\n"
      "\n"
      "Options:\n"
      "  -o DIR              the study folder (sample, calibrate) or products folder\n"
      "      --overwrite, --force  sample, calibrate: replace another study's members\n"
      "      --plots         products: draw the probability maps (needs gnuplot)\n"
      "  -q, --quiet         no informational messages\n"
      "  -h, --help          show this help and exit\n"
      "  -V, --version       show versions and exit\n"
      "\n"
      "The Makefile calls the programs beside this one (override: make LSPH=DIR/).\n"
      "Exit status: 0 success, 1 a data or run-time error, 2 a usage error.\n");
}

/* The folder of this program, with a trailing '/'. */
static void programs_dir(const char *argv0, char *out, size_t len) {
  char exe[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
  } else if (!realpath(argv0, exe)) {
    out[0] = '\0';
    return;
  }
  char *slash = strrchr(exe, '/');
  if (slash) slash[1] = '\0';
  snprintf(out, len, "%s", slash ? exe : "");
}

/* The library's callback: one member through the folder's Makefile, as
 * make -C DIR member-NNN (the target a Slurm task runs). Its "member NNN:
 * done" goes to stderr (nowhere with -q); a member that fails is no error
 * (its failed file says why), make that cannot be run is. */
static int run_member(void *user, const char *dir, const char *id, lsph_error *e) {
  int quiet = *(const int *)user;
  char target[64];
  snprintf(target, sizeof target, "member-%s", id);
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) return lsph_fail(e, LSPH_EIO, "make: cannot fork: %s", strerror(errno));
  if (pid == 0) {
    int fd = quiet ? open("/dev/null", O_WRONLY) : dup(2);
    if (fd >= 0) {
      dup2(fd, 1);
      if (quiet) dup2(fd, 2);
      close(fd);
    }
    execlp("make", "make", "--no-print-directory", "-s", "-C", dir, target, (char *)NULL);
    _exit(127);
  }
  int status;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return lsph_fail(e, LSPH_EIO, "make: %s", strerror(errno));
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM))
    return lsph_fail(e, LSPH_EINTR, "make -C %s %s: interrupted", dir, target);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    return lsph_fail(e, LSPH_EIO, "make -C %s %s: make could not be run (is it installed?)",
                     dir, target);
  return LSPH_OK;
}

int main(int argc, char **argv) {
  tool_init("ensemble");
  enum { OPT_OVERWRITE = 256, OPT_PLOTS };
  static const struct option longopts[] = {
      {"overwrite", no_argument, NULL, OPT_OVERWRITE},
      {"force", no_argument, NULL, OPT_OVERWRITE},
      {"plots", no_argument, NULL, OPT_PLOTS},
      {"quiet", no_argument, NULL, 'q'},
      {"help", no_argument, NULL, 'h'},
      {"version", no_argument, NULL, 'V'},
      {NULL, 0, NULL, 0}};
  const char *out = NULL;
  int overwrite = 0, plots = 0, quiet = 0, c;
  static const char shorts[] = ":o:qhV";
  tool_list_options(argc, argv, longopts, shorts);
  while ((c = getopt_long(argc, argv, shorts, longopts, NULL)) != -1) {
    switch (c) {
      case 'o': out = optarg; break;
      case OPT_OVERWRITE: overwrite = 1; break;
      case OPT_PLOTS: plots = 1; break;
      case 'q': quiet = 1; break;
      case 'h': usage(); exit(0);
      case 'V': tool_print_version(); exit(0);
      case ':': tool_usage_error("option %s needs a value", argv[optind - 1]);
      default:
        if (optopt) tool_usage_error("unknown option -%c", optopt);
        tool_usage_error("unknown option %s", argv[optind - 1]);
    }
  }
  if (optind >= argc) tool_usage_error("no command (sample, products or calibrate)");
  const char *cmd = argv[optind++];
  if (optind != argc - 1)
    tool_usage_error("%s takes one %s", cmd, strcmp(cmd, "products") ? "STUDY.toml" : "DIR");
  const char *arg = argv[optind];
  lsph_log lg = tool_log(quiet);
  lsph_error e = {0};
  if (plots && strcmp(cmd, "products")) tool_usage_error("--plots belongs to products");
  if (!strcmp(cmd, "sample")) {
    if (!out) tool_usage_error("sample: -o DIR is required");
    char programs[PATH_MAX];
    programs_dir(argv[0], programs, sizeof programs);
    lsph_sample_options o = {.study = arg, .dir = out, .programs = programs,
                             .overwrite = overwrite};
    return tool_report(lsph_ensemble_sample(&o, &lg, &e), &e);
  }
  if (!strcmp(cmd, "products")) {
    if (overwrite) tool_usage_error("products: --overwrite belongs to sample");
    lsph_products_options o = {.dir = arg, .out = out};
    tool_plotter plotter;
    if (plots) { /* gnuplot and the scripts found before any work */
      if (tool_plotter_init(&plotter, &e)) return tool_report(e.code, &e);
      o.plot = tool_plotter_draw;
      o.plot_ctx = &plotter;
    }
    lsph_products_result r;
    int st = lsph_ensemble_products(&o, &r, &lg, &e);
    if (!st && r.failed)
      fprintf(stderr, "ensemble: %ld of %ld members did not finish: %s\n", r.failed, r.members,
              r.failed_list);
    return tool_report(st, &e);
  }
  if (!strcmp(cmd, "calibrate")) {
    if (!out) tool_usage_error("calibrate: -o DIR is required");
    char programs[PATH_MAX];
    programs_dir(argv[0], programs, sizeof programs);
    lsph_calibrate_options o = {.study = arg, .dir = out, .programs = programs,
                                .overwrite = overwrite, .run_member = run_member,
                                .user = &quiet};
    lsph_calibrate_result r;
    int st = lsph_ensemble_calibrate(&o, &r, &lg, &e);
    if (!st) {
      char best[512];
      int m = 0;
      for (int i = 0; i < r.ninputs && m < (int)sizeof best; i++)
        m += snprintf(best + m, sizeof best - (size_t)m, "%s%s %.6g", i ? ", " : "", r.name[i],
                      r.best[i]);
      if (r.csi_target)
        fprintf(stderr, "calibrate: best CSI %.4f at %s (member %s; %ld evaluations, %ld "
                "failed, %ld within the margin; %s)\n", r.best_score, best, r.best_member,
                r.evaluations, r.failed, r.near_best, r.algorithm);
      else
        fprintf(stderr, "calibrate: best |run-out error| %.3g m (run-out %.6g m) at %s (member "
                "%s; %ld evaluations, %ld failed, %ld within the margin; %s)\n", r.best_score,
                r.best_runout_m, best, r.best_member, r.evaluations, r.failed, r.near_best,
                r.algorithm);
    }
    return tool_report(st, &e);
  }
  tool_usage_error("unknown command '%s' (sample, products or calibrate)", cmd);
}
