/* The study file (docs/ensembles.md): the TOML subset of lsph/keyvalue.h,
 * tables [study], [scene], [products], [slurm] and one [input.NAME] per
 * uncertain input. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ensemble_internal.h"
#include "lsph/keyvalue.h"
#include "lsph/material.h"

static const char *param_names[LSPH_NPARAMS] = {"friction_angle", "cohesion", "viscosity",
                                                "density", "thickness", "release"};

const char *lsph_param_name(int p) {
  return p >= 0 && p < LSPH_NPARAMS ? param_names[p] : "?";
}

/* What one [input.NAME] table said, checked once the file is read. */
typedef struct raw_input {
  long line; /* its header */
  char dist[32];
  int has_min, has_max, has_mean, has_sd, has_mu, has_sigma, nvalues, nweights;
  int quoted;
  double min, max, mean, sd, mu, sigma;
  double weight[LSPH_ENSEMBLE_MAX_CHOICES];
  char values[LSPH_ENSEMBLE_MAX_CHOICES][LSPH_PATH_LEN];
} raw_input;

/* What the [calibration] table said, checked once the inputs are known. */
typedef struct raw_cal {
  int ninputs, nstart, has_margin;
  long inputs_line, start_line;
  char inputs[LSPH_ENSEMBLE_MAX_INPUTS][32];
  double start[LSPH_ENSEMBLE_MAX_INPUTS];
} raw_cal;

/* Characters a path or option may not hold: the Makefile and the shell
 * carry them as they are. */
static int unsafe(const char *s, int spaces_ok) {
  for (const char *c = s; *c; c++)
    if (strchr("$#'\"\\`;|&<>(){}*?", *c) || (!spaces_ok && (*c == ' ' || *c == '\t')))
      return 1;
  return 0;
}

/* path relative to the study file's folder, made absolute; checked to be a
 * readable file. */
static int resolve(int check, const char *study, const char *base, long line, const char *table,
                   const char *key, const char *in, char *out, lsph_error *e) {
  if (!*in) return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [%s] %s: empty", study, line, table, key);
  int n = in[0] == '/' ? snprintf(out, LSPH_PATH_LEN, "%s", in)
                       : snprintf(out, LSPH_PATH_LEN, "%s/%s", base, in);
  if (n >= LSPH_PATH_LEN)
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [%s] %s: path too long", study, line, table, key);
  if (unsafe(out, 0))
    return lsph_fail(e, LSPH_EDATA,
                     "%s: line %ld: [%s] %s: '%.200s' holds a space or a shell/make character",
                     study, line, table, key, out);
  if (check && access(out, R_OK))
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [%s] %s: %.300s: %s", study, line, table, key,
                     out, strerror(errno));
  return LSPH_OK;
}

static int as_count(const lsph_kv_line *ln, const char *path, double lo, double hi, long *v,
                    lsph_error *e) {
  double x;
  int st = lsph_kv_number(ln, path, &x, e);
  if (st) return st;
  if (x != floor(x) || x < lo || x > hi)
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [%s] %s: %g is not a whole number in %g to %g",
                     path, ln->line, ln->table, ln->key, x, lo, hi);
  *v = (long)x;
  return LSPH_OK;
}

/* A number or an array of numbers into v (at most max). */
static int numbers(lsph_kv_line *ln, const char *path, double *v, int max, int *n,
                   lsph_error *e) {
  if (ln->value[0] != '[') {
    *n = 1;
    return lsph_kv_number(ln, path, v, e);
  }
  char *items[LSPH_ENSEMBLE_MAX_CHOICES];
  int q, st = lsph_kv_array(ln, path, items, max, n, &q, e);
  if (st) return st;
  if (q)
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [%s] %s: expected numbers", path, ln->line,
                     ln->table, ln->key);
  for (int i = 0; i < *n; i++) {
    lsph_kv_line one = *ln;
    one.value = items[i];
    if ((st = lsph_kv_number(&one, path, &v[i], e))) return st;
  }
  return LSPH_OK;
}

static int unknown(const lsph_kv_line *ln, const char *path, const char *known,
                   lsph_error *e) {
  return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [%s]: unknown key '%.60s' (known: %s)", path,
                   ln->line, ln->table, ln->key, known);
}

static int check_input(const lsph_study *s, const raw_input *r, lsph_ensemble_input *in,
                       const char *base, lsph_error *e) {
  const char *p = s->path;
  const char *name = lsph_param_name(in->param);
  long l = r->line;
#define NEED(flag, key)                                                                     \
  if (!(flag))                                                                              \
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [input.%s]: a %s distribution needs '%s'", \
                     p, l, name, r->dist, key)
#define NOT(flag, key)                                                                         \
  if (flag)                                                                                    \
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [input.%s]: '%s' is no parameter of a %s " \
                     "distribution", p, l, name, key, r->dist)
  if (!r->dist[0])
    return lsph_fail(e, LSPH_EDATA,
                     "%s: line %ld: [input.%s]: no 'distribution' (uniform, normal, lognormal, "
                     "choice)", p, l, name);
  in->lo = -INFINITY;
  in->hi = INFINITY;
  if (in->param == LSPH_PARAM_RELEASE && strcmp(r->dist, "choice"))
    return lsph_fail(e, LSPH_EDATA,
                     "%s: line %ld: [input.release]: distribution must be \"choice\" (of files)",
                     p, l);
  if (!strcmp(r->dist, "uniform")) {
    in->dist = LSPH_DIST_UNIFORM;
    NEED(r->has_min, "min");
    NEED(r->has_max, "max");
    NOT(r->has_mean, "mean"); NOT(r->has_sd, "sd"); NOT(r->has_mu, "mu");
    NOT(r->has_sigma, "sigma"); NOT(r->nvalues, "values"); NOT(r->nweights, "weights");
    if (!(r->min < r->max))
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [input.%s]: empty range: min %g >= max %g",
                       p, l, name, r->min, r->max);
    in->a = r->min;
    in->b = r->max;
  } else if (!strcmp(r->dist, "normal") || !strcmp(r->dist, "lognormal")) {
    int normal = r->dist[0] == 'n';
    in->dist = normal ? LSPH_DIST_NORMAL : LSPH_DIST_LOGNORMAL;
    NEED(normal ? r->has_mean : r->has_mu, normal ? "mean" : "mu");
    NEED(normal ? r->has_sd : r->has_sigma, normal ? "sd" : "sigma");
    NOT(normal ? r->has_mu : r->has_mean, normal ? "mu" : "mean");
    NOT(normal ? r->has_sigma : r->has_sd, normal ? "sigma" : "sd");
    NOT(r->nvalues, "values"); NOT(r->nweights, "weights");
    in->a = normal ? r->mean : r->mu;
    in->b = normal ? r->sd : r->sigma;
    if (!(in->b > 0))
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [input.%s]: %s %g must be > 0", p, l, name,
                       normal ? "sd" : "sigma", in->b);
    if (r->has_min) in->lo = r->min;
    if (r->has_max) in->hi = r->max;
    if (!normal && r->has_min && !(r->min > 0))
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [input.%s]: a lognormal's min must be > 0",
                       p, l, name);
    if (!(in->lo < in->hi))
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [input.%s]: empty range: min %g >= max %g",
                       p, l, name, in->lo, in->hi);
  } else if (!strcmp(r->dist, "choice")) {
    in->dist = LSPH_DIST_CHOICE;
    NEED(r->nvalues, "values");
    NOT(r->has_min, "min"); NOT(r->has_max, "max"); NOT(r->has_mean, "mean");
    NOT(r->has_sd, "sd"); NOT(r->has_mu, "mu"); NOT(r->has_sigma, "sigma");
    int files = in->param == LSPH_PARAM_RELEASE;
    if (files != r->quoted)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [input.%s]: values must be %s", p, l, name,
                       files ? "\"file names\"" : "numbers");
    if (r->nweights && r->nweights != r->nvalues)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [input.%s]: %d weights for %d values", p, l,
                       name, r->nweights, r->nvalues);
    in->nchoices = r->nvalues;
    double sum = 0;
    for (int i = 0; i < r->nvalues; i++) {
      double w = r->nweights ? r->weight[i] : 1;
      if (!(w > 0))
        return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [input.%s]: weight %g must be > 0", p, l,
                         name, w);
      in->weight[i] = w;
      sum += w;
      if (files) {
        int st = resolve(s->check_files, p, base, l, "input.release", "values", r->values[i],
                         in->choice_text[i], e);
        if (st) return st;
      } else {
        lsph_kv_line one = {.line = l};
        one.key = "values";
        one.value = (char *)r->values[i];
        int st = lsph_kv_number(&one, p, &in->choice_value[i], e);
        if (st) return st;
        snprintf(in->choice_text[i], LSPH_PATH_LEN, "%.17g", in->choice_value[i]);
      }
    }
    for (int i = 0; i < r->nvalues; i++) in->weight[i] /= sum;
  } else {
    return lsph_fail(e, LSPH_EDATA,
                     "%s: line %ld: [input.%s] distribution: unknown '%.40s' (uniform, normal, "
                     "lognormal, choice)", p, l, name, r->dist);
  }
#undef NEED
#undef NOT
  return LSPH_OK;
}

static int study_key(lsph_kv_line *ln, const char *path, const char *base, lsph_study *s,
                        raw_input *r, long *members, int *have_members, lsph_error *e) {
  const char *k = ln->key;
  char tmp[LSPH_PATH_LEN];
  int st = LSPH_OK;

  if (!strcmp(k, "members")) {
    double x;
    if ((st = lsph_kv_number(ln, path, &x, e))) return st;
    if (!(x >= 1) || x != floor(x) || x > LSPH_ENSEMBLE_MAX_MEMBERS) {
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [study] members: %g must be a whole "
                     "number from 1 to %d", path, ln->line, x, LSPH_ENSEMBLE_MAX_MEMBERS);
    }
    *members = (long)x;
    *have_members = 1;
  } else if (!strcmp(k, "seed")) {
    long v = 0;
    if ((st = as_count(ln, path, 0, 9007199254740992.0, &v, e))) return st;
    s->seed = (uint64_t)v;
  } else if (!strcmp(k, "sampling")) {
    if ((st = lsph_kv_string(ln, path, 0, tmp, sizeof tmp, e))) return st;
    if (strcmp(tmp, "lhs") && strcmp(tmp, "saltelli")) {
      return lsph_fail(e, LSPH_EDATA,
                       "%s: line %ld: [study] sampling: unknown '%.40s' (lhs, saltelli)", path,
                       ln->line, tmp);
    }
    s->saltelli = !strcmp(tmp, "saltelli");
  } else {
    return unknown(ln, path, "members, seed, sampling", e);
  }
  return st;
}

static int scene_key(lsph_kv_line *ln, const char *path, const char *base, lsph_study *s,
                        raw_input *r, long *members, int *have_members, lsph_error *e) {
  const char *k = ln->key;
  char tmp[LSPH_PATH_LEN];
  int st = LSPH_OK;

  char *dst = NULL;
  size_t len = 0;
  int file = 0;
  if (!strcmp(k, "dem")) dst = s->dem, file = 1;
  else if (!strcmp(k, "release")) dst = s->release, file = 1;
  else if (!strcmp(k, "material")) dst = s->material, file = 1;
  else if (!strcmp(k, "crs")) dst = s->crs, len = sizeof s->crs;
  else if (!strcmp(k, "dem2bnd_options")) dst = s->dem2bnd_options, len = sizeof s->dem2bnd_options;
  else if (!strcmp(k, "seed_options")) dst = s->seed_options, len = sizeof s->seed_options;
  else if (!strcmp(k, "run_options")) dst = s->run_options, len = sizeof s->run_options;
  if (file) {
    if ((st = lsph_kv_string(ln, path, 0, tmp, sizeof tmp, e))) return st;
    if ((st = resolve(s->check_files, path, base, ln->line, "scene", k, tmp, dst, e))) return st;
  } else if (dst) {
    if ((st = lsph_kv_string(ln, path, 0, dst, len, e))) return st;
    if (unsafe(dst, 1)) {
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [scene] %s: holds a shell/make character "
                       "($#'\"\\`;|&<>(){}*?)", path, ln->line, k);
    }
  } else if (!strcmp(k, "spacing") || !strcmp(k, "thickness")) {
    double *v = k[0] == 's' ? &s->spacing : &s->thickness;
    if ((st = lsph_kv_number(ln, path, v, e))) return st;
    if (!(*v > 0)) {
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [scene] %s: %g must be > 0", path,
                     ln->line, k, *v);
    }
  } else if (!strcmp(k, "reach")) {
    if (strcmp(ln->value, "true") && strcmp(ln->value, "false")) {
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [scene] reach: expected true or false",
                     path, ln->line);
    }
    s->reach = ln->value[0] == 't';
  } else if (!strcmp(k, "threads")) {
    long v = 0;
    if ((st = as_count(ln, path, 1, 1024, &v, e))) return st;
    s->threads = (int)v;
  } else {
    return unknown(ln, path, "dem, spacing, crs, release, thickness, material, reach, "
                 "threads, dem2bnd_options, seed_options, run_options", e);
  }
  return st;
}

static int products_key(lsph_kv_line *ln, const char *path, const char *base, lsph_study *s,
                        raw_input *r, long *members, int *have_members, lsph_error *e) {
  const char *k = ln->key;
  int st = LSPH_OK;

  if (!strcmp(k, "reach_depth")) {
    if ((st = lsph_kv_number(ln, path, &s->reach_depth, e))) return st;
    if (!(s->reach_depth >= 0)) {
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [products] reach_depth must be >= 0",
                     path, ln->line);
    }
  } else if (!strcmp(k, "depth") || !strcmp(k, "speed") || !strcmp(k, "pressure")) {
    double *v = k[0] == 'd' ? s->depth : k[0] == 's' ? s->speed : s->pressure;
    int *n = k[0] == 'd' ? &s->ndepth : k[0] == 's' ? &s->nspeed : &s->npressure;
    if ((st = numbers(ln, path, v, LSPH_ENSEMBLE_MAX_THRESHOLDS, n, e))) return st;
    for (int i = 0; i < *n; i++)
      if (!(v[i] >= 0)) {
        return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [products] %s: threshold %g < 0", path,
                       ln->line, k, v[i]);
      }
  } else {
    return unknown(ln, path, "reach_depth, depth, speed, pressure", e);
  }
  return st;
}

static int slurm_key(lsph_kv_line *ln, const char *path, const char *base, lsph_study *s,
                        raw_input *r, long *members, int *have_members, lsph_error *e) {
  const char *k = ln->key;
  int st = LSPH_OK;

  char *dst = !strcmp(k, "time") ? s->slurm_time : !strcmp(k, "mem") ? s->slurm_mem
            : !strcmp(k, "partition") ? s->slurm_partition
            : !strcmp(k, "account") ? s->slurm_account : NULL;
  size_t len = !strcmp(k, "time") ? sizeof s->slurm_time : !strcmp(k, "mem") ? sizeof s->slurm_mem
             : !strcmp(k, "partition") ? sizeof s->slurm_partition : sizeof s->slurm_account;
  if (dst) {
    if ((st = lsph_kv_string(ln, path, 0, dst, len, e))) return st;
    if (unsafe(dst, 0)) {
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [slurm] %s: holds a space or a shell "
                     "character", path, ln->line, k);
    }
  } else if (!strcmp(k, "cpus_per_task")) {
    long v = 0;
    if ((st = as_count(ln, path, 1, 1024, &v, e))) return st;
    s->slurm_cpus = (int)v;
  } else {
    return unknown(ln, path, "time, mem, cpus_per_task, partition, account", e);
  }
  return st;
}

static int input_key(lsph_kv_line *ln, const char *path, const char *base, lsph_study *s,
                        raw_input *r, long *members, int *have_members, lsph_error *e) {
  const char *t = ln->table, *k = ln->key;
  int st = LSPH_OK;

  struct { const char *key; int *has; double *v; } num[] = {
      {"min", &r->has_min, &r->min}, {"max", &r->has_max, &r->max},
      {"mean", &r->has_mean, &r->mean}, {"sd", &r->has_sd, &r->sd},
      {"mu", &r->has_mu, &r->mu}, {"sigma", &r->has_sigma, &r->sigma}};
  int i = 0;
  while (i < 6 && strcmp(k, num[i].key)) i++;
  if (i < 6) {
    if ((st = lsph_kv_number(ln, path, num[i].v, e))) return st;
    *num[i].has = 1;
  } else if (!strcmp(k, "distribution")) {
    if ((st = lsph_kv_string(ln, path, 0, r->dist, sizeof r->dist, e))) return st;
  } else if (!strcmp(k, "values")) {
    char *items[LSPH_ENSEMBLE_MAX_CHOICES];
    if ((st = lsph_kv_array(ln, path, items, LSPH_ENSEMBLE_MAX_CHOICES, &r->nvalues,
                            &r->quoted, e)))
      return st;
    if (!r->nvalues) {
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [%s] values: empty", path, ln->line, t);
    }
    for (int v = 0; v < r->nvalues; v++)
      snprintf(r->values[v], LSPH_PATH_LEN, "%s", items[v]);
  } else if (!strcmp(k, "weights")) {
    if ((st = numbers(ln, path, r->weight, LSPH_ENSEMBLE_MAX_CHOICES, &r->nweights, e)))
      return st;
  } else {
    return unknown(ln, path, "distribution, min, max, mean, sd, mu, sigma, values, weights",
                 e);
  }
  return st;
}

static int calibration_key(lsph_kv_line *ln, const char *path, const char *base,
                           lsph_study *s, raw_cal *rc, lsph_error *e) {
  const char *k = ln->key;
  lsph_calibration *c = &s->cal;
  char tmp[LSPH_PATH_LEN];
  int st = LSPH_OK;
  if (!strcmp(k, "observed")) {
    if ((st = lsph_kv_string(ln, path, 0, tmp, sizeof tmp, e))) return st;
    return resolve(s->check_files, path, base, ln->line, "calibration", k, tmp, c->observed, e);
  } else if (!strcmp(k, "runout_m")) {
    if ((st = lsph_kv_number(ln, path, &c->runout_m, e))) return st;
    if (!(c->runout_m > 0))
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] runout_m: %g must be > 0",
                       path, ln->line, c->runout_m);
  } else if (!strcmp(k, "inputs")) {
    char *items[LSPH_ENSEMBLE_MAX_INPUTS];
    int q;
    if ((st = lsph_kv_array(ln, path, items, LSPH_ENSEMBLE_MAX_INPUTS, &rc->ninputs, &q, e)))
      return st;
    if (!rc->ninputs || !q)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] inputs: expected an array "
                       "of input names (\"friction_angle\", ...)", path, ln->line);
    for (int i = 0; i < rc->ninputs; i++) snprintf(rc->inputs[i], sizeof rc->inputs[i], "%s", items[i]);
    rc->inputs_line = ln->line;
  } else if (!strcmp(k, "start")) {
    if ((st = numbers(ln, path, rc->start, LSPH_ENSEMBLE_MAX_INPUTS, &rc->nstart, e))) return st;
    rc->start_line = ln->line;
  } else if (!strcmp(k, "max_evaluations")) {
    if ((st = as_count(ln, path, 1, LSPH_CAL_MAX_EVALUATIONS, &c->max_evaluations, e))) return st;
  } else if (!strcmp(k, "margin")) {
    if ((st = lsph_kv_number(ln, path, &c->margin, e))) return st;
    if (!(c->margin >= 0))
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] margin: %g must be >= 0",
                       path, ln->line, c->margin);
    rc->has_margin = 1;
  } else if (!strcmp(k, "initial_step")) {
    if ((st = lsph_kv_number(ln, path, &c->initial_step, e))) return st;
    if (!(c->initial_step > 0 && c->initial_step <= 1))
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] initial_step: %g must be in "
                       "(0, 1] (a fraction of each range)", path, ln->line, c->initial_step);
  } else if (!strcmp(k, "algorithm")) {
    static const char *names[] = {"neldermead", "bobyqa", "cobyla", "sbplx"};
    if ((st = lsph_kv_string(ln, path, 0, tmp, sizeof tmp, e))) return st;
    int a = 0;
    while (a < 4 && strcmp(tmp, names[a])) a++;
    if (a == 4)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] algorithm: unknown '%.40s' "
                       "(neldermead, bobyqa, cobyla, sbplx)", path, ln->line, tmp);
    c->algorithm = a;
  } else {
    return unknown(ln, path, "observed, runout_m, inputs, start, max_evaluations, margin, "
                   "initial_step, algorithm", e);
  }
  return st;
}

/* The [calibration] table against the inputs: each searched input is an
 * [input.NAME] with a finite range, the start lies in it. */
static int check_calibration(lsph_study *s, const raw_cal *rc, lsph_error *e) {
  lsph_calibration *c = &s->cal;
  const char *p = s->path;
  int has_obs = c->observed[0] != '\0', has_run = !isnan(c->runout_m);
  if (has_obs == has_run)
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration]: %s", p, c->line,
                     has_obs ? "give 'observed' or 'runout_m', not both"
                             : "no target: 'observed' (an outline file) or 'runout_m' (m)");
  if (rc->ninputs) {
    for (int i = 0; i < rc->ninputs; i++) {
      int j = 0;
      while (j < s->ninputs && strcmp(lsph_param_name(s->input[j].param), rc->inputs[i])) j++;
      if (j == s->ninputs)
        return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] inputs: '%.40s' is no "
                         "[input.NAME] of the study", p, rc->inputs_line, rc->inputs[i]);
      for (int m = 0; m < i; m++)
        if (c->input[m] == j)
          return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] inputs: '%s' given twice",
                           p, rc->inputs_line, rc->inputs[i]);
      c->input[c->ninputs++] = j;
    }
  } else {
    for (int j = 0; j < s->ninputs; j++)
      if (s->input[j].dist != LSPH_DIST_CHOICE) c->input[c->ninputs++] = j;
    if (!c->ninputs)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration]: no [input.NAME] with a "
                       "range to search", p, c->line);
  }
  for (int i = 0; i < c->ninputs; i++) {
    const lsph_ensemble_input *in = &s->input[c->input[i]];
    const char *name = lsph_param_name(in->param);
    if (in->dist == LSPH_DIST_CHOICE)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] inputs: [input.%s] is a "
                       "choice; only a range can be searched", p, c->line, name);
    c->lo[i] = in->dist == LSPH_DIST_UNIFORM ? in->a : in->lo;
    c->hi[i] = in->dist == LSPH_DIST_UNIFORM ? in->b : in->hi;
    if (!isfinite(c->lo[i]) || !isfinite(c->hi[i]))
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] inputs: [input.%s] has no "
                       "range to search (a %s needs 'min' and 'max')", p, c->line, name,
                       in->dist == LSPH_DIST_NORMAL ? "normal" : "lognormal");
    c->start[i] = 0.5 * (c->lo[i] + c->hi[i]);
  }
  if (rc->nstart) {
    if (rc->nstart != c->ninputs)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] start: %d values for %d "
                       "inputs", p, rc->start_line, rc->nstart, c->ninputs);
    for (int i = 0; i < c->ninputs; i++) {
      if (!(rc->start[i] >= c->lo[i] && rc->start[i] <= c->hi[i]))
        return lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] start: %s %g is outside "
                         "[%g, %g]", p, rc->start_line, lsph_param_name(s->input[c->input[i]].param),
                         rc->start[i], c->lo[i], c->hi[i]);
      c->start[i] = rc->start[i];
    }
  }
  if (!rc->has_margin) c->margin = has_obs ? 0.05 : s->spacing;
  return LSPH_OK;
}

static int read_file(const char *path, lsph_study *s, raw_input *raw, raw_cal *rc, char *base,
                     lsph_error *e) {
  FILE *fp = fopen(path, "r");
  if (!fp) return lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(errno));
  lsph_kv_line ln = {0};
  int st, cur = -1; /* the input of the current [input.NAME], -1 for another table */
  long members = 0;
  int have_members = 0;
  while (!(st = lsph_kv_next(fp, path, &ln, e)) && !ln.eof) {
    const char *t = ln.table, *k = ln.key;
    if (ln.header) {
      cur = -1;
      if (!strncmp(t, "input.", 6)) {
        int p = 0;
        while (p < LSPH_NPARAMS && strcmp(t + 6, param_names[p])) p++;
        if (p == LSPH_NPARAMS) {
          st = lsph_fail(e, LSPH_EDATA,
                         "%s: line %ld: [%.60s]: unknown parameter '%.40s' (known: "
                         "friction_angle, cohesion, viscosity, density, thickness, release)",
                         path, ln.line, t, t + 6);
          break;
        }
        for (int j = 0; j < s->ninputs; j++)
          if (s->input[j].param == p) {
            st = lsph_fail(e, LSPH_EDATA, "%s: line %ld: [%s] given twice", path, ln.line, t);
            goto out;
          }
        if (s->ninputs == LSPH_ENSEMBLE_MAX_INPUTS) {
          st = lsph_fail(e, LSPH_EDATA, "%s: line %ld: more than %d inputs", path, ln.line,
                         LSPH_ENSEMBLE_MAX_INPUTS);
          break;
        }
        cur = s->ninputs++;
        s->input[cur].param = p;
        raw[cur].line = ln.line;
      } else if (!strcmp(t, "calibration")) {
        if (s->cal.present) {
          st = lsph_fail(e, LSPH_EDATA, "%s: line %ld: [calibration] given twice", path, ln.line);
          break;
        }
        s->cal.present = 1;
        s->cal.line = ln.line;
      } else if (strcmp(t, "study") && strcmp(t, "scene") && strcmp(t, "products") &&
                 strcmp(t, "slurm")) {
        st = lsph_fail(e, LSPH_EDATA,
                       "%s: line %ld: unknown table [%.60s] (known: study, scene, products, "
                       "slurm, calibration, input.NAME)", path, ln.line, t);
        break;
      }
      continue;
    }
    if (!t[0]) {
      st = lsph_fail(e, LSPH_EDATA, "%s: line %ld: key '%.60s' before any [table]", path,
                     ln.line, k);
      break;
    }
    if (!strcmp(t, "study")) st = study_key(&ln, path, base, s, NULL, &members, &have_members, e);
    else if (!strcmp(t, "scene")) st = scene_key(&ln, path, base, s, NULL, &members, &have_members, e);
    else if (!strcmp(t, "products")) st = products_key(&ln, path, base, s, NULL, &members, &have_members, e);
    else if (!strcmp(t, "slurm")) st = slurm_key(&ln, path, base, s, NULL, &members, &have_members, e);
    else if (!strcmp(t, "calibration")) st = calibration_key(&ln, path, base, s, rc, e);
    else st = input_key(&ln, path, base, s, &raw[cur], &members, &have_members, e);
    if (st) break;
  }
out:
  fclose(fp);
  if (st) return st;
  if (!have_members && !s->cal.present) /* a calibration's members are its evaluations */
    return lsph_fail(e, LSPH_EDATA, "%s: [study] members: not given", path);
  s->members = members;
  s->base = members;
  return LSPH_OK;
}

static int study_read(const char *path, lsph_study *s, int check, lsph_error *e) {
  memset(s, 0, sizeof *s);
  s->check_files = check;
  s->seed = 1;
  s->threads = 1;
  s->slurm_cpus = 1;
  snprintf(s->slurm_time, sizeof s->slurm_time, "01:00:00");
  snprintf(s->slurm_mem, sizeof s->slurm_mem, "2G");
  snprintf(s->run_options, sizeof s->run_options, "--until-rest --max-time 150");
  if (strlen(path) >= sizeof s->path)
    return lsph_fail(e, LSPH_EDATA, "%.100s...: path too long", path);
  snprintf(s->path, sizeof s->path, "%s", path);
  char base[LSPH_PATH_LEN], real[PATH_MAX];
  if (!realpath(path, real)) return lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(errno));
  char *slash = strrchr(real, '/');
  snprintf(base, sizeof base, "%.*s", slash == real ? 1 : (int)(slash - real), real);
  s->cal.runout_m = NAN;
  s->cal.max_evaluations = 30;
  s->cal.initial_step = 0.25;
  raw_input *raw = calloc(LSPH_ENSEMBLE_MAX_INPUTS, sizeof *raw);
  raw_cal *rc = calloc(1, sizeof *rc);
  if (!raw || !rc) {
    free(raw);
    free(rc);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
  }
  int st = read_file(path, s, raw, rc, base, e);
  for (int j = 0; !st && j < s->ninputs; j++) st = check_input(s, &raw[j], &s->input[j], base, e);
  if (!st && s->cal.present) st = check_calibration(s, rc, e);
  free(raw);
  free(rc);
  if (st) return st;
  int varies[LSPH_NPARAMS] = {0};
  for (int j = 0; j < s->ninputs; j++) varies[s->input[j].param] = 1;
  if (s->saltelli) { /* the base sample's n rows become n (k + 2) members */
    if (!s->ninputs)
      return lsph_fail(e, LSPH_EDATA, "%s: [study] sampling: saltelli needs an [input.NAME]",
                       path);
    if (s->base > LSPH_ENSEMBLE_MAX_MEMBERS / (s->ninputs + 2))
      return lsph_fail(e, LSPH_EDATA, "%s: [study] members: %ld x (%d inputs + 2) is more than "
                       "%d members", path, s->base, s->ninputs, LSPH_ENSEMBLE_MAX_MEMBERS);
    s->members = s->base * (s->ninputs + 2);
  }
  if (!s->dem[0]) return lsph_fail(e, LSPH_EDATA, "%s: [scene] dem: not given", path);
  if (!(s->spacing > 0)) return lsph_fail(e, LSPH_EDATA, "%s: [scene] spacing: not given", path);
  if (!s->material[0]) return lsph_fail(e, LSPH_EDATA, "%s: [scene] material: not given", path);
  if (!s->release[0] && !varies[LSPH_PARAM_RELEASE])
    return lsph_fail(e, LSPH_EDATA, "%s: [scene] release: not given (nor an [input.release])",
                     path);
  if (!(s->thickness > 0) && !varies[LSPH_PARAM_THICKNESS])
    return lsph_fail(e, LSPH_EDATA,
                     "%s: [scene] thickness: not given (nor an [input.thickness])", path);
  if (!check) return LSPH_OK;
  return lsph_material_read(s->material, &s->base_material, e);
}

/* the row of the material table an input names, or -1 (thickness, release) */
static int material_row(int p) {
  const lsph_material_value *v = lsph_material_values();
  for (int k = 0; k < LSPH_MATERIAL_NVALUES; k++)
    if (!strcmp(v[k].key, lsph_param_name(p))) return k;
  return -1;
}

void lsph_study_values(const lsph_study *s, double *v) {
  for (int p = 0; p < LSPH_NPARAMS; p++) {
    int k = material_row(p);
    v[p] = k >= 0 ? lsph_material_get(&s->base_material, (size_t)k) : 0;
  }
  v[LSPH_PARAM_THICKNESS] = s->thickness;
}

int lsph_study_material_param(size_t k) {
  for (int p = 0; p < LSPH_NPARAMS; p++)
    if (material_row(p) == (int)k) return p;
  return -1;
}

int lsph_study_read(const char *path, lsph_study *s, lsph_error *e) {
  return study_read(path, s, 1, e);
}

int lsph_study_read_unchecked(const char *path, lsph_study *s, lsph_error *e) {
  return study_read(path, s, 0, e);
}
