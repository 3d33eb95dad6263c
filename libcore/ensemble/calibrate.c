/* `calibrate`: NLopt searches a study's [calibration] inputs for the
 * member whose deposit best matches an observation (lsph/ensemble.h,
 * docs/ensembles.md "Calibration"). The library owns the loop and the
 * records; the caller runs each member (make -C DIR member-NNN). */
#define _XOPEN_SOURCE 700
#include <cpl_conv.h>
#include <cpl_error.h>
#include <errno.h>
#include <gdal.h>
#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ensemble_internal.h"
#include "lsph/text.h"
#include "lsph/vectors.h"

static const char *algorithm_name[] = {"neldermead", "bobyqa", "cobyla", "sbplx"};
static const nlopt_algorithm algorithm_code[] = {NLOPT_LN_NELDERMEAD, NLOPT_LN_BOBYQA,
                                                 NLOPT_LN_COBYLA, NLOPT_LN_SBPLX};

/* One evaluation. */
typedef struct evaluation {
  char id[16];
  double x[LSPH_ENSEMBLE_MAX_INPUTS]; /* the searched inputs' values */
  int ok;
  char reason[256];
  double csi, runout, score; /* score: the CSI, or |run-out error| (NAN when failed) */
} evaluation;

typedef struct calib {
  const lsph_study *s;
  const lsph_calibrate_options *o;
  const lsph_log *lg;
  lsph_error *e;
  const char *dir;
  int csi_target, width;
  char release[LSPH_PATH_LEN]; /* the release when it is not searched */
  evaluation *ev;
  long n, cap;
  int st; /* a status that stopped the search */
  nlopt_opt opt;
} calib;

/* The study's DEM extent {xmin, ymin, xmax, ymax} and its CRS (WKT, "" when none). */
static int dem_extent(const char *path, double b[4], char *wkt, size_t len, lsph_error *e) {
  GDALAllRegister();
  CPLErrorReset();
  GDALDatasetH ds = GDALOpenEx(path, GDAL_OF_RASTER | GDAL_OF_READONLY, NULL, NULL, NULL);
  if (!ds) return lsph_fail(e, LSPH_EDATA, "%s: not a raster GDAL can read", path);
  double gt[6];
  if (GDALGetGeoTransform(ds, gt) != CE_None) {
    GDALClose(ds);
    return lsph_fail(e, LSPH_EDATA, "%s: no geotransform", path);
  }
  int nx = GDALGetRasterXSize(ds), ny = GDALGetRasterYSize(ds);
  double xs[4] = {gt[0], gt[0] + nx * gt[1], gt[0] + ny * gt[2], gt[0] + nx * gt[1] + ny * gt[2]};
  double ys[4] = {gt[3], gt[3] + nx * gt[4], gt[3] + ny * gt[5], gt[3] + nx * gt[4] + ny * gt[5]};
  b[0] = b[2] = xs[0];
  b[1] = b[3] = ys[0];
  for (int i = 1; i < 4; i++) {
    b[0] = fmin(b[0], xs[i]);
    b[2] = fmax(b[2], xs[i]);
    b[1] = fmin(b[1], ys[i]);
    b[3] = fmax(b[3], ys[i]);
  }
  const char *w = GDALGetProjectionRef(ds);
  snprintf(wkt, len, "%s", w ? w : "");
  GDALClose(ds);
  return LSPH_OK;
}

/* An observed outline must overlap the DEM (in the DEM's CRS). */
static int check_observed(const lsph_study *s, lsph_error *e) {
  double d[4] = {0, 0, 0, 0};
  char wkt[16384];
  int st = dem_extent(s->dem, d, wkt, sizeof wkt, e);
  if (st) return st;
  lsph_polygons obs = {0};
  lsph_error pe = {0};
  if (lsph_polygons_read(s->cal.observed, wkt, NULL, &obs, &pe))
    return lsph_fail(e, LSPH_EDATA, "%s: [calibration] observed: %s", s->path, pe.msg);
  double b[4];
  lsph_polygons_bounds(&obs, b);
  lsph_polygons_free(&obs);
  if (!(b[2] > d[0] && b[0] < d[2] && b[3] > d[1] && b[1] < d[3]))
    return lsph_fail(e, LSPH_EDATA,
                     "%s: [calibration] observed: the outline lies outside the DEM %s "
                     "(outline x %.1f to %.1f, y %.1f to %.1f; DEM x %.1f to %.1f, y %.1f to %.1f)",
                     s->cal.observed, s->dem, b[0], b[2], b[1], b[3], d[0], d[2], d[1], d[3]);
  return LSPH_OK;
}

/* The member's figures from its summary.tsv (NAN when absent). */
static void read_figures(const char *dir, evaluation *v) {
  char p[LSPH_PATH_LEN + 64];
  v->csi = v->runout = NAN;
  snprintf(p, sizeof p, "%s/members/%s/done", dir, v->id);
  if (access(p, F_OK)) {
    v->ok = 0;
    snprintf(p, sizeof p, "%s/members/%s/failed", dir, v->id);
    char *why = lsph_slurp(p, NULL);
    if (why) {
      why[strcspn(why, "\n")] = '\0';
      snprintf(v->reason, sizeof v->reason, "%s", why);
      free(why);
    } else {
      snprintf(v->reason, sizeof v->reason, "not run");
    }
    return;
  }
  snprintf(p, sizeof p, "%s/members/%s/summary.tsv", dir, v->id);
  char *txt = lsph_slurp(p, NULL);
  if (!txt) {
    v->ok = 0;
    snprintf(v->reason, sizeof v->reason, "summary.tsv: %s", strerror(errno));
    return;
  }
  v->ok = 1;
  char *save = NULL;
  for (char *l = strtok_r(txt, "\n", &save); l; l = strtok_r(NULL, "\n", &save)) {
    char *tab = strchr(l, '\t');
    if (!tab) continue;
    *tab = '\0';
    if (!strcmp(l, "csi")) v->csi = strtod(tab + 1, NULL);
    else if (!strcmp(l, "runout_m")) v->runout = strtod(tab + 1, NULL);
  }
  free(txt);
}

/* One evaluation at x in [0, 1]^k, the searched inputs scaled to their ranges. */
static double evaluate(unsigned k, const double *x, calib *c);

/* NLopt's objective: a failure to run a member stops the search. */
static double objective(unsigned k, const double *x, double *grad, void *data) {
  (void)grad; /* derivative-free algorithms only */
  calib *c = data;
  double f = evaluate(k, x, c);
  if (c->st) nlopt_force_stop(c->opt);
  return f;
}

static double evaluate(unsigned k, const double *x, calib *c) {
  const lsph_study *s = c->s;
  const lsph_calibration *cal = &s->cal;
  if (c->st) return NAN; /* stopped: NLopt returns at once */
  if (c->n == c->cap) {
    long cap = c->cap ? 2 * c->cap : 64;
    evaluation *ev = realloc(c->ev, (size_t)cap * sizeof *ev);
    if (!ev) {
      c->st = lsph_fail(c->e, LSPH_ENOMEM, "%s: out of memory", s->path);
      return NAN;
    }
    c->ev = ev;
    c->cap = cap;
  }
  evaluation *v = &c->ev[c->n];
  memset(v, 0, sizeof *v);
  snprintf(v->id, sizeof v->id, "%0*ld", c->width, c->n);
  double val[LSPH_NPARAMS];
  lsph_study_values(s, val);
  for (unsigned i = 0; i < k; i++) {
    double u = fmin(1, fmax(0, x[i]));
    v->x[i] = cal->lo[i] + u * (cal->hi[i] - cal->lo[i]);
    val[s->input[cal->input[i]].param] = v->x[i];
  }
  /* members/NNN/values.mk: a member run before with other values is removed */
  char p[LSPH_PATH_LEN + 64];
  size_t len;
  char *mk = lsph_member_values_text(v->id, val, &s->base_material, c->release, &len);
  if (!mk) {
    c->st = lsph_fail(c->e, LSPH_ENOMEM, "%s: out of memory", s->path);
    return NAN;
  }
  snprintf(p, sizeof p, "%s/members/%s/values.mk", c->dir, v->id);
  char *old = lsph_slurp(p, NULL);
  int same = old && !strcmp(old, mk);
  free(old);
  if (!same) {
    snprintf(p, sizeof p, "%s/members/%s", c->dir, v->id);
    if ((c->st = lsph_remove_tree(p, c->e)) || (mkdir(p, 0777) &&
        (c->st = lsph_fail(c->e, LSPH_EIO, "%s: %s", p, strerror(errno))))) {
      free(mk);
      return NAN;
    }
    snprintf(p, sizeof p, "%s/members/%s/values.mk", c->dir, v->id);
    c->st = lsph_write_atomic(p, mk, len, 0, c->e);
  }
  free(mk);
  if (c->st) return NAN;
  if ((c->st = c->o->run_member(c->o->user, c->dir, v->id, c->e))) return NAN;
  read_figures(c->dir, v);
  double f;
  if (c->csi_target) {
    if (v->ok && isnan(v->csi)) {
      v->ok = 0;
      snprintf(v->reason, sizeof v->reason, "summary.tsv: no csi");
    }
    v->score = v->ok ? v->csi : NAN;
    f = v->ok ? v->csi : 0; /* a failed member matches nothing */
  } else {
    if (v->ok && isnan(v->runout)) {
      v->ok = 0;
      snprintf(v->reason, sizeof v->reason, "summary.tsv: no runout_m");
    }
    v->score = v->ok ? fabs(v->runout - cal->runout_m) : NAN;
    f = v->ok ? v->score : 10 * cal->runout_m; /* worse than any run-out within 11 x */
  }
  char line[512];
  int m = 0;
  for (unsigned i = 0; i < k && m < (int)sizeof line; i++)
    m += snprintf(line + m, sizeof line - (size_t)m, "%s%s %.6g", i ? ", " : "",
                  lsph_param_name(s->input[cal->input[i]].param), v->x[i]);
  if (v->ok)
    lsph_logf(c->lg, LSPH_LOG_INFO, "evaluation %s: %s: %s %.6g", v->id, line,
              c->csi_target ? "CSI" : "|run-out error| m", v->score);
  else
    lsph_logf(c->lg, LSPH_LOG_INFO, "evaluation %s: %s: failed (%s)", v->id, line, v->reason);
  c->n++;
  return f;
}

static void csv_header(FILE *fp, const calib *c) {
  fprintf(fp, "evaluation");
  for (int i = 0; i < c->s->cal.ninputs; i++)
    fprintf(fp, ",%s", lsph_param_name(c->s->input[c->s->cal.input[i]].param));
  fprintf(fp, ",status,score,csi,runout_m,runout_error_m\n");
}

static void csv_row(FILE *fp, const calib *c, const evaluation *v) {
  fprintf(fp, "%s", v->id);
  for (int i = 0; i < c->s->cal.ninputs; i++) fprintf(fp, ",%.17g", v->x[i]);
  fprintf(fp, ",%s", v->ok ? "ok" : "failed");
  if (!v->ok) fprintf(fp, " (%s)", v->reason);
  double err = isnan(c->s->cal.runout_m) ? NAN : v->runout - c->s->cal.runout_m;
  fprintf(fp, ",%.17g,%.17g,%.17g,%.17g\n", v->score, v->csi, v->runout, err);
}

/* Better score first (the higher CSI, the smaller error); ties by evaluation. */
static int by_score(const evaluation *x, const evaluation *y, int higher) {
  if (x->score != y->score)
    return higher ? (x->score < y->score ? 1 : -1) : (x->score > y->score ? 1 : -1);
  return strcmp(x->id, y->id);
}
static int by_csi(const void *a, const void *b) {
  return by_score(*(evaluation *const *)a, *(evaluation *const *)b, 1);
}
static int by_error(const void *a, const void *b) {
  return by_score(*(evaluation *const *)a, *(evaluation *const *)b, 0);
}

static int write_csv(const char *path, const calib *c, evaluation **rows, long n,
                     lsph_error *e) {
  char tmp[LSPH_PATH_LEN + 80];
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE *fp = fopen(tmp, "w");
  if (!fp) return lsph_fail(e, LSPH_EIO, "%s: %s", tmp, strerror(errno));
  csv_header(fp, c);
  for (long i = 0; i < n; i++) csv_row(fp, c, rows ? rows[i] : &c->ev[i]);
  int bad = ferror(fp);
  if (fclose(fp) || bad || rename(tmp, path)) {
    int err = errno;
    unlink(tmp);
    return lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(err));
  }
  return LSPH_OK;
}

/* The folder: new, this study's, or (with overwrite) another's; never a
 * sampled ensemble's. */
static int prepare_dir(const lsph_calibrate_options *o, const char *study_text, char *dir,
                       const lsph_log *lg, lsph_error *e) {
  static const char *const calibrate_remove[] = {"calibration.csv", "calibration_best.csv", NULL};
  char p[LSPH_PATH_LEN + 64];
  snprintf(p, sizeof p, "%s/samples.csv", o->dir);
  if (!access(p, F_OK))
    return lsph_fail(e, LSPH_EUSAGE, "%s: holds a sampled ensemble (samples.csv); calibrate "
                     "into another folder", o->dir);
  int st = lsph_claim_study_dir(o->dir, o->study, study_text, o->overwrite, "calibration.csv",
                                calibrate_remove, dir, lg, e);
  if (st) return st;
  snprintf(p, sizeof p, "%s/members", dir);
  if (mkdir(p, 0777) && errno != EEXIST)
    return lsph_fail(e, LSPH_EIO, "%s: %s", p, strerror(errno));
  return LSPH_OK;
}

int lsph_ensemble_calibrate(const lsph_calibrate_options *o, lsph_calibrate_result *r,
                            const lsph_log *lg, lsph_error *e) {
  memset(r, 0, sizeof *r);
  lsph_study *s = calloc(1, sizeof *s);
  if (!s) return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->study);
  char *study_text = NULL, *mk = NULL;
  evaluation **order = NULL;
  nlopt_opt opt = NULL;
  calib c = {0};
  int st = lsph_study_read(o->study, s, e);
  if (st) goto done;
  const lsph_calibration *cal = &s->cal;
  if (!cal->present) {
    st = lsph_fail(e, LSPH_EDATA, "%s: no [calibration] table (docs/ensembles.md)", o->study);
    goto done;
  }
  if (cal->observed[0] && (st = check_observed(s, e))) goto done;
  size_t slen;
  study_text = lsph_slurp(o->study, &slen);
  if (!study_text) {
    st = lsph_fail(e, LSPH_EIO, "%s: %s", o->study, strerror(errno));
    goto done;
  }
  char dir[LSPH_PATH_LEN], p[LSPH_PATH_LEN + 64];
  if ((st = prepare_dir(o, study_text, dir, lg, e))) goto done;
  char post[LSPH_PATH_LEN + 16];
  snprintf(post, sizeof post, "--observed %s", cal->observed);
  size_t mlen;
  mk = lsph_calibration_makefile(s, o->programs, dir, cal->observed[0] ? post : NULL, &mlen);
  if (!mk) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->study);
    goto done;
  }
  snprintf(p, sizeof p, "%s/study.toml", dir);
  if ((st = lsph_write_atomic(p, study_text, slen, 0, e))) goto done;
  snprintf(p, sizeof p, "%s/Makefile", dir);
  if ((st = lsph_write_atomic(p, mk, mlen, 0, e))) goto done;

  c.s = s;
  c.o = o;
  c.lg = lg;
  c.e = e;
  c.dir = dir;
  c.csi_target = cal->observed[0] != '\0';
  c.width = lsph_member_width(cal->max_evaluations);
  snprintf(c.release, sizeof c.release, "%s", s->release);
  for (int j = 0; j < s->ninputs && !s->release[0]; j++) /* only [input.release]: its first */
    if (s->input[j].param == LSPH_PARAM_RELEASE)
      snprintf(c.release, sizeof c.release, "%s", s->input[j].choice_text[0]);

  unsigned k = (unsigned)cal->ninputs;
  double x[LSPH_ENSEMBLE_MAX_INPUTS], lo[LSPH_ENSEMBLE_MAX_INPUTS], hi[LSPH_ENSEMBLE_MAX_INPUTS];
  for (unsigned i = 0; i < k; i++) {
    x[i] = (cal->start[i] - cal->lo[i]) / (cal->hi[i] - cal->lo[i]);
    lo[i] = 0;
    hi[i] = 1;
  }
  opt = nlopt_create(algorithm_code[cal->algorithm], k);
  if (!opt) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: nlopt_create failed", o->study);
    goto done;
  }
  nlopt_set_lower_bounds(opt, lo);
  nlopt_set_upper_bounds(opt, hi);
  c.opt = opt;
  if (c.csi_target) nlopt_set_max_objective(opt, objective, &c);
  else nlopt_set_min_objective(opt, objective, &c);
  nlopt_set_maxeval(opt, (int)cal->max_evaluations);
  nlopt_set_xtol_abs1(opt, 1e-3); /* 0.1 % of each range */
  nlopt_set_initial_step1(opt, cal->initial_step);
  double fbest;
  nlopt_result nr = nlopt_optimize(opt, x, &fbest);
  if (c.st) {
    st = c.st;
    goto done;
  }
  if (nr < 0) {
    const char *why = nlopt_get_errmsg(opt);
    st = lsph_fail(e, LSPH_EDATA, "%s: nlopt (%s): %s (code %d)", o->study,
                   algorithm_name[cal->algorithm], why ? why : "failed", (int)nr);
    goto done;
  }

  /* the records */
  snprintf(p, sizeof p, "%s/calibration.csv", dir);
  if ((st = write_csv(p, &c, NULL, c.n, e))) goto done;
  order = malloc((size_t)(c.n ? c.n : 1) * sizeof *order);
  if (!order) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->study);
    goto done;
  }
  long nok = 0;
  for (long i = 0; i < c.n; i++)
    if (c.ev[i].ok) order[nok++] = &c.ev[i];
  r->evaluations = c.n;
  r->failed = c.n - nok;
  r->csi_target = c.csi_target;
  r->algorithm = algorithm_name[cal->algorithm];
  r->ninputs = (int)k;
  for (unsigned i = 0; i < k; i++)
    snprintf(r->name[i], sizeof r->name[i], "%s", lsph_param_name(s->input[cal->input[i]].param));
  if (!nok) {
    st = lsph_fail(e, LSPH_EDATA, "%s: none of the %ld evaluations finished (%s: %s)", o->study,
                   c.n, c.n ? c.ev[0].id : "-", c.n ? c.ev[0].reason : "none run");
    goto done;
  }
  qsort(order, (size_t)nok, sizeof *order, c.csi_target ? by_csi : by_error);
  const evaluation *b = order[0];
  long near = 0;
  while (near < nok && (c.csi_target ? order[near]->score >= b->score - cal->margin
                                     : order[near]->score <= b->score + cal->margin))
    near++;
  snprintf(p, sizeof p, "%s/calibration_best.csv", dir);
  if ((st = write_csv(p, &c, order, near, e))) goto done;
  r->near_best = near;
  r->best_score = b->score;
  r->best_csi = b->csi;
  r->best_runout_m = b->runout;
  snprintf(r->best_member, sizeof r->best_member, "%s", b->id);
  for (unsigned i = 0; i < k; i++) r->best[i] = b->x[i];
done:
  if (opt) nlopt_destroy(opt);
  free(order);
  free(c.ev);
  free(mk);
  free(study_text);
  free(s);
  return st;
}

char *lsph_calibrate_summary(const lsph_calibrate_result *r) {
  char best[512];
  int m = 0;
  for (int i = 0; i < r->ninputs && m < (int)sizeof best; i++)
    m += snprintf(best + m, sizeof best - (size_t)m, "%s%s %.6g", i ? ", " : "", r->name[i],
                  r->best[i]);
  lsph_text t = {0};
  if (r->csi_target)
    lsph_text_printf(&t, "best CSI %.4f at %s (member %s; %ld evaluations, %ld failed, %ld "
                     "within the margin; %s)", r->best_score, best, r->best_member,
                     r->evaluations, r->failed, r->near_best, r->algorithm);
  else
    lsph_text_printf(&t, "best |run-out error| %.3g m (run-out %.6g m) at %s (member %s; %ld "
                     "evaluations, %ld failed, %ld within the margin; %s)", r->best_score,
                     r->best_runout_m, best, r->best_member, r->evaluations, r->failed,
                     r->near_best, r->algorithm);
  return lsph_text_take(&t);
}
