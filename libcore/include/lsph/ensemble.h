/* Ensembles (docs/ensembles.md): a study file (TOML) names a base scene,
 * uncertain inputs with distributions and a member count; `sample` draws a
 * Latin hypercube and writes the table (samples.csv) with a Makefile and a
 * Slurm job-array script that run every member's pipeline through the four
 * programs; `products` reads the members' rasters and figures back into
 * probability rasters, distributions and rank correlations. The library
 * writes files and never runs a program: the Makefile (make, Slurm) does. */
#ifndef LSPH_ENSEMBLE_H
#define LSPH_ENSEMBLE_H

#include <stddef.h>
#include <stdint.h>

#include "lsph/log.h"
#include "lsph/particles.h"
#include "lsph/report.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

enum lsph_dist { LSPH_DIST_UNIFORM, LSPH_DIST_NORMAL, LSPH_DIST_LOGNORMAL, LSPH_DIST_CHOICE };

#define LSPH_ENSEMBLE_MAX_INPUTS 8
#define LSPH_ENSEMBLE_MAX_CHOICES 32
#define LSPH_ENSEMBLE_MAX_THRESHOLDS 8
#define LSPH_ENSEMBLE_MAX_MEMBERS 100000
#define LSPH_PATH_LEN 1024

/* The inputs a study can vary (the names of the [input.NAME] tables). */
enum lsph_param {
  LSPH_PARAM_FRICTION_ANGLE, /* degrees, lsph-seed --friction-angle */
  LSPH_PARAM_COHESION,       /* Pa, --cohesion */
  LSPH_PARAM_VISCOSITY,      /* Pa s, --viscosity */
  LSPH_PARAM_DENSITY,        /* kg/m^3, --density */
  LSPH_PARAM_THICKNESS,      /* m, --thickness (and dem2bnd --reach-thickness) */
  LSPH_PARAM_RELEASE,        /* a release polygon file (choice only) */
  LSPH_NPARAMS
};
const char *lsph_param_name(int param);

typedef struct lsph_ensemble_input {
  int param;  /* enum lsph_param */
  int dist;   /* enum lsph_dist */
  /* uniform: a = min, b = max; normal: a = mean, b = sd; log-normal: a = mu,
     b = sigma of ln X. Normal and log-normal are truncated to [lo, hi]
     (+-inf when not given). */
  double a, b, lo, hi;
  int nchoices; /* choice */
  double choice_value[LSPH_ENSEMBLE_MAX_CHOICES];
  char choice_text[LSPH_ENSEMBLE_MAX_CHOICES][LSPH_PATH_LEN]; /* release: absolute paths */
  double weight[LSPH_ENSEMBLE_MAX_CHOICES];                    /* normalised */
} lsph_ensemble_input;

/* The [calibration] table (docs/ensembles.md, "Calibration"). */
enum lsph_cal_algorithm {
  LSPH_CAL_NELDERMEAD, /* NLOPT_LN_NELDERMEAD (the default) */
  LSPH_CAL_BOBYQA,     /* NLOPT_LN_BOBYQA */
  LSPH_CAL_COBYLA,     /* NLOPT_LN_COBYLA */
  LSPH_CAL_SBPLX       /* NLOPT_LN_SBPLX */
};
#define LSPH_CAL_MAX_EVALUATIONS 10000

typedef struct lsph_calibration {
  int present;                  /* the study file has a [calibration] table */
  long line;                    /* its header's line */
  char observed[LSPH_PATH_LEN]; /* an observed deposit outline (maximise the CSI), or "" */
  double runout_m;              /* an observed run-out (minimise |error|), NAN when not given */
  int ninputs;                  /* the inputs searched: indices into lsph_study.input */
  int input[LSPH_ENSEMBLE_MAX_INPUTS];
  double lo[LSPH_ENSEMBLE_MAX_INPUTS], hi[LSPH_ENSEMBLE_MAX_INPUTS]; /* their bounds */
  double start[LSPH_ENSEMBLE_MAX_INPUTS]; /* the start point (default the middles) */
  long max_evaluations;         /* default 30 */
  double margin;                /* the near-best set: within this of the best score */
  double initial_step;          /* the first step, a fraction of each range (default 0.25) */
  int algorithm;                /* enum lsph_cal_algorithm */
} lsph_calibration;

typedef struct lsph_study {
  char path[LSPH_PATH_LEN];
  /* the runs; with a Saltelli design base (k + 2), base being [study]
     members, else base itself */
  long members, base;
  int saltelli; /* sampling = "saltelli" (Sobol indices), else a Latin hypercube */
  uint64_t seed;
  /* [scene]: paths made absolute against the study file's folder */
  char dem[LSPH_PATH_LEN], release[LSPH_PATH_LEN], material[LSPH_PATH_LEN];
  char crs[256];
  double spacing, thickness;
  int reach; /* dem2bnd --reach RELEASE --reach-thickness THICKNESS */
  char dem2bnd_options[512], seed_options[512], run_options[512];
  int threads;
  /* the base material, [scene] material's preset (the inputs named as its
   * values, friction_angle ... density, override them) */
  lsph_material base_material;
  /* [products] */
  double reach_depth;
  int ndepth, nspeed, npressure;
  double depth[LSPH_ENSEMBLE_MAX_THRESHOLDS], speed[LSPH_ENSEMBLE_MAX_THRESHOLDS],
      pressure[LSPH_ENSEMBLE_MAX_THRESHOLDS];
  /* [slurm] */
  char slurm_time[32], slurm_mem[32], slurm_partition[64], slurm_account[64];
  int slurm_cpus;
  int check_files; /* set by the reader: 1 when files were checked */
  int ninputs;
  lsph_ensemble_input input[LSPH_ENSEMBLE_MAX_INPUTS];
  lsph_calibration cal;
} lsph_study;

/* Read and check a study file. Each mistake is one message naming the file
 * and the key (an unknown table or key, an empty range, members <= 0, a
 * distribution without its parameters, a missing file). */
int lsph_study_read(const char *path, lsph_study *s, lsph_error *e);
/* The same without looking at the files it names (nor reading the
 * material): for a study folder's copy, whose relative paths no longer
 * point anywhere. */
int lsph_study_read_unchecked(const char *path, lsph_study *s, lsph_error *e);

/* A deterministic random stream (xoshiro256**, seeded by splitmix64). */
typedef struct lsph_rng {
  uint64_t s[4];
} lsph_rng;
void lsph_rng_seed(lsph_rng *r, uint64_t seed);
uint64_t lsph_rng_next(lsph_rng *r);
double lsph_rng_uniform(lsph_rng *r); /* [0, 1), 53 bits */

/* A Latin hypercube of n points in k dimensions: u[i*k + j] in (0, 1), and
 * for each j the strata floor(u * n) over i are 0..n-1, each once. The
 * draws follow the seed alone: the same seed gives the same design. */
int lsph_lhs(size_t n, int k, uint64_t seed, double *u, lsph_error *e);

/* Saltelli's design for Sobol indices: two independent n-point Latin
 * hypercubes A and B (one of 2k dimensions, split) and, for each input i,
 * AB_i = A with column i taken from B. u holds n (k + 2) rows of k: the n
 * rows of A, then B, then AB_0 .. AB_{k-1}. */
int lsph_saltelli(size_t n, int k, uint64_t seed, double *u, lsph_error *e);

/* Sobol first-order and total indices of f over Saltelli's design (f in
 * the row order of lsph_saltelli: n (k + 2) values): S_i = mean(f_B
 * (f_ABi - f_A)) / V (Saltelli et al. 2010), ST_i = mean((f_A - f_ABi)^2) /
 * (2 V) (Jansen 1999), V the variance of f over A and B together. A base
 * row with any non-finite value among its k + 2 is left out; *used is the
 * count kept. S and ST are NaN when fewer than 2 rows are kept or V = 0. */
void lsph_sobol_indices(const double *f, size_t n, int k, double *S, double *ST,
                        size_t *used);

/* The standard normal quantile (Acklam's rational approximation refined by
 * one Halley step on erfc: relative error near 1e-15). */
double lsph_normal_quantile(double p);

/* Input j's value at u in (0, 1): the inverse CDF (the choice index for a
 * choice, as a double). */
double lsph_ensemble_value(const lsph_ensemble_input *in, double u);

/* Options of `sample`. */
typedef struct lsph_sample_options {
  const char *study;   /* the study file */
  const char *dir;     /* the study folder */
  const char *programs; /* folder of the lsph-* programs ("" for PATH), ends in '/' */
  int overwrite;       /* replace a folder made from another study file */
} lsph_sample_options;

/* Draw the design and write DIR/study.toml (a copy), DIR/samples.csv,
 * DIR/Makefile and DIR/slurm.sh (all atomically). A folder already holding
 * another study's samples is refused unless overwrite (then its members/
 * is removed); the same study file keeps the members already run. */
int lsph_ensemble_sample(const lsph_sample_options *o, const lsph_log *lg, lsph_error *e);

/* Options of `products`. */
typedef struct lsph_products_options {
  const char *dir;   /* the study folder */
  const char *out;   /* NULL: DIR/products */
  lsph_plot_fn plot; /* non-NULL: a probability map PNG beside each raster
                        (lsph_probability_maps_draw), drawn through plot */
  void *plot_ctx;    /* passed to plot */
} lsph_products_options;

typedef struct lsph_products_result {
  long members, ok, failed;
  char failed_list[4096]; /* "003 (run: exit 1), 007 (not run)" */
} lsph_products_result;

/* Read every member's rasters and figures and write the products (docs/
 * ensembles.md). Failed and missing members are counted, named in the result,
 * in members.csv and in every raster's metadata; probabilities are over the
 * members that finished. Fails when none did. */
int lsph_ensemble_products(const lsph_products_options *o, lsph_products_result *r,
                           const lsph_log *lg, lsph_error *e);

/* Calibration (docs/ensembles.md, "Calibration"): NLopt searches the
 * [calibration] inputs within their ranges for the best score, the CSI
 * against an observed outline (maximised) or |run-out - observed run-out|
 * (minimised). Each evaluation is one member of DIR/members/NNN, whose
 * values the library writes to members/NNN/values.mk (read by DIR/Makefile,
 * the same stages as `sample`'s); the caller runs it (the library runs no
 * program) and the library reads its summary.tsv. */
typedef struct lsph_calibrate_options {
  const char *study;    /* the study file, with a [calibration] table */
  const char *dir;      /* the calibration folder */
  const char *programs; /* folder of the lsph-* programs ("" for PATH), ends in '/' */
  int overwrite;        /* replace a folder made from another study file */
  /* Run member id (e.g. "007") of the folder dir: make -C dir member-007.
     Returns 0 when the member's pipeline ran (a failed member is no error:
     the library finds its `failed` file), or an lsph status to stop. */
  int (*run_member)(void *user, const char *dir, const char *id, lsph_error *e);
  void *user;
} lsph_calibrate_options;

typedef struct lsph_calibrate_result {
  long evaluations, failed, near_best; /* near_best: within the margin, the best included */
  int csi_target;                      /* 1: the score is the CSI; 0: |run-out error| */
  double best_score, best_csi, best_runout_m;
  char best_member[16];
  int ninputs;
  char name[LSPH_ENSEMBLE_MAX_INPUTS][32];
  double best[LSPH_ENSEMBLE_MAX_INPUTS];
  const char *algorithm; /* NLopt's name of it */
} lsph_calibrate_result;

/* Read the study, check its [calibration] (an observed outline outside the
 * DEM is refused), run the search and write DIR/calibration.csv (every
 * evaluation: its inputs, status and score) and DIR/calibration_best.csv
 * (the evaluations within the margin of the best, best first). Fails when
 * no member finished. */
int lsph_ensemble_calibrate(const lsph_calibrate_options *o, lsph_calibrate_result *r,
                            const lsph_log *lg, lsph_error *e);
/* The one summary line of a search (no newline): "best CSI 0.8123 at
 * friction_angle 31.2 (member 014; 40 evaluations, 1 failed, 3 within the
 * margin; neldermead)", or the run-out's error for a run-out target. NULL
 * when out of memory; the caller frees it. */
char *lsph_calibrate_summary(const lsph_calibrate_result *r);

#ifdef __cplusplus
}
#endif
#endif
