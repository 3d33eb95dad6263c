/* lsph-ensemble: a study of many members (docs/ensembles.md): `sample`
 * draws the design and writes the table, a Makefile and a Slurm job
 * array; `products` turns the members' results into probabilities,
 * distributions and rank correlations. */
#include <getopt.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lsph/ensemble.h"
#include "tool_common.h"

static void usage(void) {
  printf(
      "Usage: lsph-ensemble sample STUDY.toml -o DIR [--overwrite] [-q]\n"
      "       lsph-ensemble products DIR [-o OUTDIR] [-q]\n"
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
      "          over the members that finished.\n"
      "\n"
      "Options:\n"
      "  -o DIR              the study folder (sample) or products folder\n"
      "      --overwrite, --force  sample: replace another study's members\n"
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

int main(int argc, char **argv) {
  tool_init("ensemble");
  enum { OPT_OVERWRITE = 256 };
  static const struct option longopts[] = {
      {"overwrite", no_argument, NULL, OPT_OVERWRITE},
      {"force", no_argument, NULL, OPT_OVERWRITE},
      {"quiet", no_argument, NULL, 'q'},
      {"help", no_argument, NULL, 'h'},
      {"version", no_argument, NULL, 'V'},
      {NULL, 0, NULL, 0}};
  const char *out = NULL;
  int overwrite = 0, quiet = 0, c;
  static const char shorts[] = ":o:qhV";
  tool_list_options(argc, argv, longopts, shorts);
  while ((c = getopt_long(argc, argv, shorts, longopts, NULL)) != -1) {
    switch (c) {
      case 'o': out = optarg; break;
      case OPT_OVERWRITE: overwrite = 1; break;
      case 'q': quiet = 1; break;
      case 'h': usage(); exit(0);
      case 'V': tool_print_version(); exit(0);
      case ':': tool_usage_error("option %s needs a value", argv[optind - 1]);
      default:
        if (optopt) tool_usage_error("unknown option -%c", optopt);
        tool_usage_error("unknown option %s", argv[optind - 1]);
    }
  }
  if (optind >= argc) tool_usage_error("no command (sample or products)");
  const char *cmd = argv[optind++];
  if (optind != argc - 1)
    tool_usage_error("%s takes one %s", cmd, !strcmp(cmd, "sample") ? "STUDY.toml" : "DIR");
  const char *arg = argv[optind];
  lsph_log lg = tool_log(quiet);
  lsph_error e = {0};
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
    lsph_products_result r;
    int st = lsph_ensemble_products(&o, &r, &lg, &e);
    if (!st && r.failed)
      fprintf(stderr, "ensemble: %ld of %ld members did not finish: %s\n", r.failed, r.members,
              r.failed_list);
    return tool_report(st, &e);
  }
  tool_usage_error("unknown command '%s' (sample or products)", cmd);
}
