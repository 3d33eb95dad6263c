/* `products`: the members' rasters and figures read back into probability
 * rasters, distributions and rank correlations (lsph/ensemble.h,
 * docs/ensembles.md). */
#define _XOPEN_SOURCE 700
#include <cpl_conv.h>
#include <cpl_error.h>
#include <errno.h>
#include <ftw.h>
#include <gdal.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ensemble_internal.h"
#include "products_internal.h"
#include "lsph/gis_write.h"
#include "lsph/grid_io.h"

static const char *fig_key[NFIG] = {"runout_m", "h_over_l", "deposit_area_m2", "deposit_volume_m3"};
static const char *fig_unit[NFIG] = {"m", "1", "m2", "m3"};
static const char *q_name[NQ] = {"max_depth", "max_speed", "max_pressure"};

/* The samples.csv of the folder; a choice's cell is coded by its place in
 * the study's values (files by their base name). */
static int read_samples(const char *dir, const lsph_study *s, table *t, lsph_error *e) {
  char p[LSPH_PATH_LEN + 32];
  snprintf(p, sizeof p, "%s/samples.csv", dir);
  char *txt = lsph_slurp(p, NULL);
  if (!txt) return lsph_fail(e, LSPH_EIO, "%s: %s", p, strerror(errno));
  int st = LSPH_OK;
  char *save = NULL, *line = strtok_r(txt, "\n", &save);
  if (!line || strncmp(line, "member", 6)) {
    st = lsph_fail(e, LSPH_EDATA, "%s: no 'member,...' header", p);
    goto out;
  }
  t->ncols = 0;
  for (char *c = strchr(line, ','); c; c = strchr(c + 1, ',')) {
    if (t->ncols == LSPH_ENSEMBLE_MAX_INPUTS) {
      st = lsph_fail(e, LSPH_EDATA, "%s: too many columns", p);
      goto out;
    }
    char *end = strchr(c + 1, ',');
    snprintf(t->names[t->ncols++], 32, "%.*s", end ? (int)(end - c - 1) : (int)strlen(c + 1), c + 1);
  }
  if (t->ncols != s->ninputs) {
    st = lsph_fail(e, LSPH_EDATA, "%s: %d inputs, the study file has %d", p, t->ncols, s->ninputs);
    goto out;
  }
  t->code = malloc((size_t)s->members * (size_t)(t->ncols ? t->ncols : 1) * sizeof *t->code);
  if (!t->code) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", p);
    goto out;
  }
  t->nrows = 0;
  while ((line = strtok_r(NULL, "\n", &save))) {
    if (t->nrows == s->members) {
      st = lsph_fail(e, LSPH_EDATA, "%s: more rows than the study's %ld members", p, s->members);
      goto out;
    }
    char *f = strchr(line, ',');
    for (int j = 0; j < t->ncols; j++) {
      if (!f) {
        st = lsph_fail(e, LSPH_EDATA, "%s: row %ld: too few cells", p, t->nrows + 1);
        goto out;
      }
      char *cellv = f + 1;
      f = strchr(cellv, ',');
      if (f) *f = '\0';
      const lsph_ensemble_input *in = &s->input[j];
      double v = NAN;
      if (in->dist == LSPH_DIST_CHOICE) {
        const char *b = strrchr(cellv, '/');
        b = b ? b + 1 : cellv;
        for (int c = 0; c < in->nchoices && isnan(v); c++) {
          const char *cb = strrchr(in->choice_text[c], '/');
          cb = cb ? cb + 1 : in->choice_text[c];
          if (in->param == LSPH_PARAM_RELEASE ? !strcmp(b, cb)
                                              : strtod(cellv, NULL) == in->choice_value[c])
            v = c;
        }
      } else {
        v = strtod(cellv, NULL);
      }
      t->code[t->nrows * t->ncols + j] = v;
      if (f) *f = ',';
    }
    t->nrows++;
  }
  if (t->nrows != s->members)
    st = lsph_fail(e, LSPH_EDATA, "%s: %ld rows, the study has %ld members", p, t->nrows, s->members);
out:
  free(txt);
  return st;
}

static void read_member(const char *dir, int w, long i, member *m) {
  char p[LSPH_PATH_LEN + 64];
  for (int f = 0; f < NFIG; f++) m->fig[f] = NAN;
  snprintf(p, sizeof p, "%s/members/%0*ld/done", dir, w, i);
  if (access(p, F_OK)) {
    m->ok = 0;
    snprintf(p, sizeof p, "%s/members/%0*ld/failed", dir, w, i);
    char *why = lsph_slurp(p, NULL);
    if (why) {
      why[strcspn(why, "\n")] = '\0';
      snprintf(m->reason, sizeof m->reason, "%s", why);
      free(why);
    } else {
      snprintf(m->reason, sizeof m->reason, "not run");
    }
    return;
  }
  m->ok = 1;
  snprintf(p, sizeof p, "%s/members/%0*ld/summary.tsv", dir, w, i);
  char *txt = lsph_slurp(p, NULL);
  if (!txt) {
    m->ok = 0;
    snprintf(m->reason, sizeof m->reason, "summary.tsv: %s", strerror(errno));
    return;
  }
  char *save = NULL;
  for (char *l = strtok_r(txt, "\n", &save); l; l = strtok_r(NULL, "\n", &save)) {
    char *tab = strchr(l, '\t');
    if (!tab) continue;
    *tab = '\0';
    for (int f = 0; f < NFIG; f++)
      if (!strcmp(l, fig_key[f])) m->fig[f] = strtod(tab + 1, NULL);
  }
  free(txt);
}

/* numpy's default ("linear") percentile of sorted x[0..n-1]. */
static double percentile(const double *x, size_t n, double q) {
  double pos = q / 100 * (double)(n - 1);
  size_t lo = (size_t)floor(pos);
  if (lo + 1 >= n) return x[n - 1];
  return x[lo] + (pos - (double)lo) * (x[lo + 1] - x[lo]);
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Ranks 1..n, ties averaged. */
static void ranks(const double *x, size_t n, double *r, size_t *idx) {
  for (size_t i = 0; i < n; i++) idx[i] = i;
  for (size_t i = 1; i < n; i++) /* insertion sort: members are few */
    for (size_t j = i; j > 0 && x[idx[j - 1]] > x[idx[j]]; j--) {
      size_t t = idx[j];
      idx[j] = idx[j - 1];
      idx[j - 1] = t;
    }
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j + 1 < n && x[idx[j + 1]] == x[idx[i]]) j++;
    for (size_t k = i; k <= j; k++) r[idx[k]] = (double)(i + j) / 2 + 1;
    i = j + 1;
  }
}

/* Spearman's rho: Pearson's correlation of the ranks. */
static double spearman(const double *x, const double *y, size_t n, double *rx, double *ry,
                       size_t *idx) {
  if (n < 3) return NAN;
  ranks(x, n, rx, idx);
  ranks(y, n, ry, idx);
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; i++) mx += rx[i], my += ry[i];
  mx /= (double)n;
  my /= (double)n;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < n; i++) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / sqrt(sxx * syy) : NAN;
}

static int rm_entry(const char *p, const struct stat *sb, int flag, struct FTW *f) {
  (void)sb;
  (void)f;
  return flag == FTW_DP ? rmdir(p) : unlink(p);
}

static int set_metadata(const char *path, const char *const *kv, lsph_error *e) {
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDatasetH ds = GDALOpen(path, GA_Update);
  int st = LSPH_OK;
  if (!ds) st = lsph_fail(e, LSPH_EIO, "%s: cannot reopen: %s", path, CPLGetLastErrorMsg());
  for (int i = 0; ds && kv[i]; i += 2) GDALSetMetadataItem(ds, kv[i], kv[i + 1], NULL);
  if (ds) GDALClose(ds);
  CPLPopErrorHandler();
  return st;
}


/* Every member's status, figures and (when it finished) rasters. */
static int read_members(ensemble *x, lsph_error *e) {
  char p[LSPH_PATH_LEN + 256];
  size_t flen = 0;
  lsph_products_result *res = x->res;
  for (long i = 0; i < x->n; i++) {
    member *m = &x->m[i];
    read_member(x->dir, x->w, i, m);
    if (m->ok) {
      for (int q = 0; q < NQ; q++) {
        lsph_grid *g = &x->q[q][i], *g0 = &x->q[0][i];
        snprintf(p, sizeof p, "%s/members/%0*ld/rasters/%s.tif", x->dir, x->w, i, q_name[q]);
        int st = lsph_grid_read(p, g, e);
        if (st) return st;
        if (g->gt[2] != 0 || g->gt[4] != 0 || g->nx != g0->nx || g->ny != g0->ny ||
            memcmp(g->gt, g0->gt, sizeof g0->gt))
          return lsph_fail(e, LSPH_EDATA, "%s: not on the grid of max_depth.tif (or rotated)", p);
      }
      res->ok++;
      continue;
    }
    res->failed++;
    char one[320];
    snprintf(one, sizeof one, "%s%0*ld (%s)", flen ? ", " : "", x->w, i, m->reason);
    if (flen + strlen(one) < sizeof res->failed_list - 8) {
      memcpy(res->failed_list + flen, one, strlen(one) + 1);
      flen += strlen(one);
    } else if (!strstr(res->failed_list, "...")) {
      strcat(res->failed_list, ", ...");
    }
  }
  if (!flen) snprintf(res->failed_list, sizeof res->failed_list, "none");
  if (!res->ok)
    return lsph_fail(e, LSPH_EDATA, "%s: none of the %ld members finished (%s)", x->dir, x->n,
                     res->failed_list);
  return LSPH_OK;
}

/* The union of the finished members' grids: the same cells, offsets in
 * whole cells. */
static int union_grid(ensemble *x, lsph_error *e) {
  const lsph_grid *g0 = NULL;
  for (long i = 0; i < x->n && !g0; i++)
    if (x->m[i].ok) g0 = &x->q[0][i];
  double dx = g0->gt[1], dy = g0->gt[5];
  long c0 = 0, r0 = 0, c1 = g0->nx, r1 = g0->ny;
  for (long i = 0; i < x->n; i++) {
    if (!x->m[i].ok) continue;
    const lsph_grid *g = &x->q[0][i];
    double fc = (g->gt[0] - g0->gt[0]) / dx, fr = (g->gt[3] - g0->gt[3]) / dy;
    if (g->gt[1] != dx || g->gt[5] != dy || fabs(fc - round(fc)) > 1e-6 ||
        fabs(fr - round(fr)) > 1e-6)
      return lsph_fail(e, LSPH_EDATA, "%s/members/%0*ld/rasters/max_depth.tif: its cells are not "
                       "those of the other members (another spacing or alignment)", x->dir, x->w, i);
    long *o = &x->off[2 * i];
    o[0] = lround(fc);
    o[1] = lround(fr);
    if (o[0] < c0) c0 = o[0];
    if (o[1] < r0) r0 = o[1];
    if (o[0] + g->nx > c1) c1 = o[0] + g->nx;
    if (o[1] + g->ny > r1) r1 = o[1] + g->ny;
  }
  for (long i = 0; i < x->n; i++) x->off[2 * i] -= c0, x->off[2 * i + 1] -= r0;
  if (lsph_grid_alloc(&x->u, (int)(c1 - c0), (int)(r1 - r0)))
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", x->dir);
  memcpy(x->u.gt, g0->gt, sizeof x->u.gt);
  x->u.gt[0] += (double)c0 * dx;
  x->u.gt[3] += (double)r0 * dy;
  x->u.crs_wkt = strdup(g0->crs_wkt ? g0->crs_wkt : "");
  return x->u.crs_wkt ? LSPH_OK : lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", x->dir);
}

/* A copy of the union grid's probabilities as raster k, for its map. */
static int keep_map(ensemble *x, int k, lsph_error *e) {
  const lsph_grid *u = &x->u;
  lsph_grid *keep = &x->prob[k];
  x->nprob = k + 1;
  int bad = lsph_grid_alloc(keep, u->nx, u->ny);
  if (!bad) {
    free(keep->crs_wkt);
    bad = !(keep->crs_wkt = strdup(u->crs_wkt));
  }
  if (bad) return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", x->dir);
  memcpy(keep->gt, u->gt, sizeof u->gt);
  memcpy(keep->z, u->z, (size_t)u->nx * (size_t)u->ny * sizeof *u->z);
  return LSPH_OK;
}

/* One probability raster per (quantity, threshold), the reach first. */
static int write_rasters(ensemble *x, const char *tmpdir, lsph_error *e) {
  const lsph_study *s = &x->s;
  lsph_grid *u = &x->u;
  size_t nc = (size_t)u->nx * (size_t)u->ny;
  double *cnt = malloc(2 * nc * sizeof *cnt); /* counts, and 1 where a member covers */
  if (!cnt) return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", x->dir);
  char sm[32], sok[32], sfail[32], p[LSPH_PATH_LEN + 256];
  snprintf(sm, sizeof sm, "%ld", x->res->members);
  snprintf(sok, sizeof sok, "%ld", x->res->ok);
  snprintf(sfail, sizeof sfail, "%ld", x->res->failed);
  int st = LSPH_OK, nr = 1 + s->ndepth + s->nspeed + s->npressure;
  for (int k = 0; !st && k < nr; k++) {
    int q = k == 0 || k <= s->ndepth ? 0 : k <= s->ndepth + s->nspeed ? 1 : 2;
    double thr = k == 0 ? s->reach_depth
                 : q == 0 ? s->depth[k - 1]
                 : q == 1 ? s->speed[k - 1 - s->ndepth]
                          : s->pressure[k - 1 - s->ndepth - s->nspeed];
    memset(cnt, 0, 2 * nc * sizeof *cnt);
    for (long i = 0; i < x->n; i++) {
      if (!x->m[i].ok) continue;
      const lsph_grid *g = &x->q[q][i];
      for (int r = 0; r < g->ny; r++)
        for (int c = 0; c < g->nx; c++) {
          size_t at = (size_t)(r + x->off[2 * i + 1]) * (size_t)u->nx + (size_t)(c + x->off[2 * i]);
          cnt[nc + at] = 1;
          if (lsph_grid_at(g, c, r) > thr) cnt[at] += 1; /* NaN: not reached */
        }
    }
    for (size_t a = 0; a < nc; a++) u->z[a] = cnt[nc + a] ? cnt[a] / (double)x->res->ok : NAN;
    char name[96], desc[160], sthr[32];
    const char *unit = q == 0 ? "m" : q == 1 ? "m/s" : "Pa";
    snprintf(sthr, sizeof sthr, "%g", thr);
    if (k == 0) snprintf(name, sizeof name, "probability_reach");
    else snprintf(name, sizeof name, "probability_%s_gt_%s", q_name[q] + 4, sthr);
    snprintf(desc, sizeof desc, "probability that %s > %s %s", q_name[q], sthr, unit);
    if (k == 0)
      snprintf(x->prob_what[k], sizeof x->prob_what[k],
               "Probability that the flow reaches a cell (max depth > %s m)", sthr);
    else
      snprintf(x->prob_what[k], sizeof x->prob_what[k], "Probability that the %s %s exceeds %s %s",
               q == 0 ? "maximum flow depth" : q == 1 ? "maximum speed" : "maximum pressure",
               "at a cell", sthr, unit);
    snprintf(x->prob_name[k], sizeof x->prob_name[k], "%s", name);
    if (x->keep_maps && (st = keep_map(x, k, e))) break;
    snprintf(p, sizeof p, "%s/%s.tif", tmpdir, name);
    st = lsph_gis_write_geotiff(p, u, desc, "1", e);
    const char *kv[] = {"LSPH_QUANTITY", q_name[q], "LSPH_THRESHOLD", sthr,
                        "LSPH_PROBABILITY", "members above the threshold / members that finished",
                        "LSPH_MEMBERS", sm, "LSPH_MEMBERS_OK", sok, "LSPH_MEMBERS_FAILED", sfail,
                        "LSPH_FAILED", x->res->failed_list, NULL};
    if (!st) st = set_metadata(p, kv, e);
  }
  free(cnt);
  return st;
}

static FILE *open_table(const char *tmpdir, const char *name, char *p, size_t len,
                        lsph_error *e) {
  snprintf(p, len, "%s/%s", tmpdir, name);
  FILE *fp = fopen(p, "w");
  if (!fp) lsph_fail(e, LSPH_EIO, "%s: %s", p, strerror(errno));
  return fp;
}

static int close_table(FILE *fp, const char *p, lsph_error *e) {
  return fclose(fp) ? lsph_fail(e, LSPH_EIO, "%s: write failed", p) : LSPH_OK;
}

/* members.csv, distributions.csv, sensitivity.csv */
static int write_tables(const ensemble *x, const char *tmpdir, lsph_error *e) {
  char p[LSPH_PATH_LEN + 256];
  const table *t = &x->t;
  long n = x->n;
  const member *m = x->m;
  double *xv = malloc(4 * (size_t)n * sizeof *xv);
  size_t *idx = malloc((size_t)n * sizeof *idx);
  if (!xv || !idx) {
    free(xv);
    free(idx);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", x->dir);
  }
  int st = LSPH_EIO;
  FILE *fp = open_table(tmpdir, "members.csv", p, sizeof p, e);
  if (!fp) goto done;
  fprintf(fp, "member,status,reason");
  for (int j = 0; j < t->ncols; j++) fprintf(fp, ",%s", t->names[j]);
  for (int f = 0; f < NFIG; f++) fprintf(fp, ",%s", fig_key[f]);
  fprintf(fp, "\n");
  for (long i = 0; i < n; i++) {
    fprintf(fp, "%0*ld,%s,%s", x->w, i, m[i].ok ? "ok" : "failed", m[i].ok ? "" : m[i].reason);
    for (int j = 0; j < t->ncols; j++) fprintf(fp, ",%.17g", t->code[i * t->ncols + j]);
    for (int f = 0; f < NFIG; f++) fprintf(fp, ",%.17g", m[i].fig[f]);
    fprintf(fp, "\n");
  }
  if ((st = close_table(fp, p, e))) goto done;

  /* over the members that finished, their finite values */
  static const double qs[] = {5, 10, 25, 50, 75, 90, 95};
  st = LSPH_EIO;
  if (!(fp = open_table(tmpdir, "distributions.csv", p, sizeof p, e))) goto done;
  fprintf(fp, "figure,unit,members,members_ok,members_failed,values,mean,min,p05,p10,p25,"
              "p50,p75,p90,p95,max\n");
  for (int f = 0; f < NFIG; f++) {
    size_t k = 0;
    double sum = 0;
    for (long i = 0; i < n; i++)
      if (m[i].ok && isfinite(m[i].fig[f])) sum += xv[k++] = m[i].fig[f];
    qsort(xv, k, sizeof *xv, cmp_double);
    fprintf(fp, "%s,%s,%ld,%ld,%ld,%zu", fig_key[f], fig_unit[f], n, x->res->ok,
            x->res->failed, k);
    if (k) {
      fprintf(fp, ",%.17g,%.17g", sum / (double)k, xv[0]);
      for (int q = 0; q < 7; q++) fprintf(fp, ",%.17g", percentile(xv, k, qs[q]));
      fprintf(fp, ",%.17g\n", xv[k - 1]);
    } else {
      fprintf(fp, ",nan,nan,nan,nan,nan,nan,nan,nan,nan,nan\n");
    }
  }
  if ((st = close_table(fp, p, e))) goto done;

  /* Spearman's rho of each input against each figure */
  st = LSPH_EIO;
  if (!(fp = open_table(tmpdir, "sensitivity.csv", p, sizeof p, e))) goto done;
  fprintf(fp, "input,figure,spearman_rho,members\n");
  double *a = xv, *b = xv + n, *ra = xv + 2 * n, *rb = xv + 3 * n;
  for (int j = 0; j < t->ncols; j++)
    for (int f = 0; f < NFIG; f++) {
      size_t k = 0;
      for (long i = 0; i < n; i++)
        if (m[i].ok && isfinite(m[i].fig[f]) && isfinite(t->code[i * t->ncols + j])) {
          a[k] = t->code[i * t->ncols + j];
          b[k++] = m[i].fig[f];
        }
      fprintf(fp, "%s,%s,%.17g,%zu\n", t->names[j], fig_key[f], spearman(a, b, k, ra, rb, idx),
              k);
    }
  if ((st = close_table(fp, p, e)) || !x->s.saltelli) goto done;

  /* sobol.csv: with Saltelli's design, first-order and total indices */
  st = LSPH_EIO;
  if (!(fp = open_table(tmpdir, "sobol.csv", p, sizeof p, e))) goto done;
  fprintf(fp, "input,figure,first_order,total,base_rows_used,base_rows\n");
  double S[LSPH_ENSEMBLE_MAX_INPUTS], ST[LSPH_ENSEMBLE_MAX_INPUTS];
  for (int f = 0; f < NFIG; f++) {
    for (long i = 0; i < n; i++) xv[i] = m[i].ok ? m[i].fig[f] : NAN;
    size_t used;
    lsph_sobol_indices(xv, (size_t)x->s.base, t->ncols, S, ST, &used);
    for (int j = 0; j < t->ncols; j++)
      fprintf(fp, "%s,%s,%.17g,%.17g,%zu,%ld\n", t->names[j], fig_key[f], S[j], ST[j], used,
              x->s.base);
  }
  st = close_table(fp, p, e);
done:
  free(xv);
  free(idx);
  return st;
}

int lsph_ensemble_products(const lsph_products_options *o, lsph_products_result *res,
                           const lsph_log *lg, lsph_error *e) {
  memset(res, 0, sizeof *res);
  ensemble x = {.dir = o->dir, .res = res, .keep_maps = o->plot != NULL};
  char p[LSPH_PATH_LEN + 32], out[LSPH_PATH_LEN + 32], tmpdir[LSPH_PATH_LEN + 48];
  snprintf(p, sizeof p, "%s/study.toml", o->dir);
  if (access(p, F_OK))
    return lsph_fail(e, LSPH_EDATA, "%s: not a study folder (no study.toml: lsph-ensemble "
                     "sample makes one)", o->dir);
  int st = lsph_study_read_unchecked(p, &x.s, e);
  if (st) return st;
  int made_tmp = 0;
  if ((st = read_samples(o->dir, &x.s, &x.t, e))) goto done;
  x.n = res->members = x.s.members;
  x.w = lsph_member_width(x.n);
  x.m = calloc((size_t)x.n, sizeof *x.m);
  x.off = calloc(2 * (size_t)x.n, sizeof *x.off);
  for (int q = 0; q < NQ; q++) x.q[q] = calloc((size_t)x.n, sizeof *x.q[q]);
  if (!x.m || !x.off || !x.q[0] || !x.q[1] || !x.q[2]) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->dir);
    goto done;
  }
  if ((st = read_members(&x, e)) || (st = union_grid(&x, e))) goto done;

  /* the products folder: built as a temporary, renamed when complete */
  if (o->out) snprintf(out, sizeof out, "%s", o->out);
  else snprintf(out, sizeof out, "%s/products", o->dir);
  snprintf(tmpdir, sizeof tmpdir, "%s.tmp", out);
  nftw(tmpdir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
  if (mkdir(tmpdir, 0777)) {
    st = lsph_fail(e, LSPH_EIO, "%s: %s", tmpdir, strerror(errno));
    goto done;
  }
  made_tmp = 1;
  if ((st = write_rasters(&x, tmpdir, e)) || (st = write_tables(&x, tmpdir, e))) goto done;
  if (o->plot && (st = products_write_maps(&x, tmpdir, o->plot, o->plot_ctx, lg, e)))
    goto done;
  nftw(out, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
  if (rename(tmpdir, out)) {
    st = lsph_fail(e, LSPH_EIO, "%s: %s", out, strerror(errno));
    goto done;
  }
  made_tmp = 0;
  lsph_logf(lg, LSPH_LOG_INFO, "%ld of %ld members finished; products in %s", res->ok, x.n, out);
done:
  if (made_tmp) nftw(tmpdir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
  for (int q = 0; q < NQ; q++) {
    for (long i = 0; x.q[q] && i < x.n; i++) lsph_grid_free(&x.q[q][i]);
    free(x.q[q]);
  }
  lsph_grid_free(&x.u);
  for (int k = 0; k < x.nprob; k++) lsph_grid_free(&x.prob[k]);
  free(x.m);
  free(x.off);
  free(x.t.code);
  return st;
}
