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
#include "lsph/gis_write.h"
#include "lsph/grid_io.h"

#define NFIG 4
static const char *fig_key[NFIG] = {"runout_m", "h_over_l", "deposit_area_m2", "deposit_volume_m3"};
static const char *fig_unit[NFIG] = {"m", "1", "m2", "m3"};
#define NQ 3
static const char *q_name[NQ] = {"max_depth", "max_speed", "max_pressure"};

typedef struct member {
  int ok;
  char reason[256];
  double fig[NFIG];
} member;

typedef struct table {
  int ncols;
  char names[LSPH_ENSEMBLE_MAX_INPUTS][32];
  long nrows;
  double *code; /* nrows x ncols: numbers, or a choice's index */
} table;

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

int lsph_ensemble_products(const lsph_products_options *o, lsph_products_result *res,
                           const lsph_log *lg, lsph_error *e) {
  memset(res, 0, sizeof *res);
  char p[LSPH_PATH_LEN + 256], out[LSPH_PATH_LEN + 32], tmpdir[LSPH_PATH_LEN + 48];
  snprintf(p, sizeof p, "%s/study.toml", o->dir);
  lsph_study s;
  int st = lsph_study_read_unchecked(p, &s, e);
  if (st) return st;
  table t = {0};
  member *m = NULL;
  lsph_grid *depth = NULL, *speed = NULL, *press = NULL;
  double *cnt = NULL, *xv = NULL;
  size_t *idx = NULL;
  FILE *fp = NULL;
  int made_tmp = 0;
  if ((st = read_samples(o->dir, &s, &t, e))) goto done;
  long n = s.members;
  int w = lsph_member_width(n);
  m = calloc((size_t)n, sizeof *m);
  depth = calloc((size_t)n, sizeof *depth);
  speed = calloc((size_t)n, sizeof *speed);
  press = calloc((size_t)n, sizeof *press);
  xv = malloc(5 * (size_t)n * sizeof *xv);
  idx = malloc((size_t)n * sizeof *idx);
  if (!m || !depth || !speed || !press || !xv || !idx) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->dir);
    goto done;
  }
  res->members = n;
  size_t flen = 0;
  for (long i = 0; i < n; i++) {
    read_member(o->dir, w, i, &m[i]);
    if (m[i].ok) {
      lsph_grid *g[NQ] = {&depth[i], &speed[i], &press[i]};
      for (int q = 0; q < NQ; q++) {
        snprintf(p, sizeof p, "%s/members/%0*ld/rasters/%s.tif", o->dir, w, i, q_name[q]);
        if ((st = lsph_grid_read(p, g[q], e))) goto done;
        if (g[q]->gt[2] != 0 || g[q]->gt[4] != 0 || g[q]->nx != g[0]->nx ||
            g[q]->ny != g[0]->ny || memcmp(g[q]->gt, g[0]->gt, sizeof g[0]->gt)) {
          st = lsph_fail(e, LSPH_EDATA, "%s: not on the grid of max_depth.tif (or rotated)", p);
          goto done;
        }
      }
      res->ok++;
    } else {
      res->failed++;
      char one[320];
      snprintf(one, sizeof one, "%s%0*ld (%s)", flen ? ", " : "", w, i, m[i].reason);
      if (flen + strlen(one) < sizeof res->failed_list - 4) {
        memcpy(res->failed_list + flen, one, strlen(one) + 1);
        flen += strlen(one);
      } else if (!strstr(res->failed_list, "...")) {
        strcat(res->failed_list, ", ...");
      }
    }
  }
  if (!flen) snprintf(res->failed_list, sizeof res->failed_list, "none");
  if (!res->ok) {
    st = lsph_fail(e, LSPH_EDATA, "%s: none of the %ld members finished (%s)", o->dir, n,
                   res->failed_list);
    goto done;
  }
  /* the union of the members' grids: same cells, offsets whole cells */
  const lsph_grid *g0 = NULL;
  for (long i = 0; i < n && !g0; i++)
    if (m[i].ok) g0 = &depth[i];
  double dx = g0->gt[1], dy = g0->gt[5];
  long c0 = 0, r0 = 0, c1 = g0->nx, r1 = g0->ny;
  long *off = malloc(2 * (size_t)n * sizeof *off);
  if (!off) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->dir);
    goto done;
  }
  for (long i = 0; i < n; i++) {
    if (!m[i].ok) continue;
    const lsph_grid *g = &depth[i];
    double fc = (g->gt[0] - g0->gt[0]) / dx, fr = (g->gt[3] - g0->gt[3]) / dy;
    if (g->gt[1] != dx || g->gt[5] != dy || fabs(fc - round(fc)) > 1e-6 ||
        fabs(fr - round(fr)) > 1e-6) {
      free(off);
      st = lsph_fail(e, LSPH_EDATA, "%s/members/%0*ld/rasters/max_depth.tif: its cells are not "
                     "those of the other members (another spacing or alignment)", o->dir, w, i);
      goto done;
    }
    off[2 * i] = lround(fc);
    off[2 * i + 1] = lround(fr);
    if (off[2 * i] < c0) c0 = off[2 * i];
    if (off[2 * i + 1] < r0) r0 = off[2 * i + 1];
    if (off[2 * i] + g->nx > c1) c1 = off[2 * i] + g->nx;
    if (off[2 * i + 1] + g->ny > r1) r1 = off[2 * i + 1] + g->ny;
  }
  lsph_grid u = {0};
  if (lsph_grid_alloc(&u, (int)(c1 - c0), (int)(r1 - r0))) {
    free(off);
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->dir);
    goto done;
  }
  memcpy(u.gt, g0->gt, sizeof u.gt);
  u.gt[0] += (double)c0 * dx;
  u.gt[3] += (double)r0 * dy;
  u.crs_wkt = strdup(g0->crs_wkt ? g0->crs_wkt : "");
  size_t nc = (size_t)u.nx * (size_t)u.ny;
  cnt = malloc(2 * nc * sizeof *cnt); /* counts, and 1 where a member covers */

  /* the products folder: built as a temporary, renamed when complete */
  snprintf(out, sizeof out, "%s", o->out ? o->out : "");
  if (!o->out) snprintf(out, sizeof out, "%s/products", o->dir);
  snprintf(tmpdir, sizeof tmpdir, "%s.tmp", out);
  nftw(tmpdir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
  if (!cnt || !u.crs_wkt) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->dir);
  } else if (mkdir(tmpdir, 0777)) {
    st = lsph_fail(e, LSPH_EIO, "%s: %s", tmpdir, strerror(errno));
  } else {
    made_tmp = 1;
  }
  char sm[32], sok[32], sfail[32];
  snprintf(sm, sizeof sm, "%ld", res->members);
  snprintf(sok, sizeof sok, "%ld", res->ok);
  snprintf(sfail, sizeof sfail, "%ld", res->failed);
  /* one raster per (quantity, threshold); the reach is depth > reach_depth */
  int nr = 1 + s.ndepth + s.nspeed + s.npressure;
  for (int k = 0; !st && k < nr; k++) {
    int q = k == 0 || k <= s.ndepth ? 0 : k <= s.ndepth + s.nspeed ? 1 : 2;
    double thr = k == 0 ? s.reach_depth
                 : q == 0 ? s.depth[k - 1]
                 : q == 1 ? s.speed[k - 1 - s.ndepth]
                          : s.pressure[k - 1 - s.ndepth - s.nspeed];
    memset(cnt, 0, 2 * nc * sizeof *cnt);
    for (long i = 0; i < n; i++) {
      if (!m[i].ok) continue;
      const lsph_grid *g = q == 0 ? &depth[i] : q == 1 ? &speed[i] : &press[i];
      for (int r = 0; r < g->ny; r++)
        for (int c = 0; c < g->nx; c++) {
          size_t at = (size_t)(r + off[2 * i + 1] - r0) * (size_t)u.nx +
                      (size_t)(c + off[2 * i] - c0);
          cnt[nc + at] = 1;
          if (lsph_grid_at(g, c, r) > thr) cnt[at] += 1; /* NaN: not reached */
        }
    }
    for (size_t a = 0; a < nc; a++) u.z[a] = cnt[nc + a] ? cnt[a] / (double)res->ok : NAN;
    char name[96], desc[160], sthr[32];
    snprintf(sthr, sizeof sthr, "%g", thr);
    if (k == 0) snprintf(name, sizeof name, "probability_reach.tif");
    else snprintf(name, sizeof name, "probability_%s_gt_%s.tif", q_name[q] + 4, sthr);
    snprintf(desc, sizeof desc, "probability that %s > %s %s", q_name[q], sthr,
             q == 0 ? "m" : q == 1 ? "m/s" : "Pa");
    snprintf(p, sizeof p, "%s/%s", tmpdir, name);
    st = lsph_gis_write_geotiff(p, &u, desc, "1", e);
    const char *kv[] = {"LSPH_QUANTITY", q_name[q], "LSPH_THRESHOLD", sthr,
                        "LSPH_PROBABILITY", "members above the threshold / members that finished",
                        "LSPH_MEMBERS", sm, "LSPH_MEMBERS_OK", sok, "LSPH_MEMBERS_FAILED", sfail,
                        "LSPH_FAILED", res->failed_list, NULL};
    if (!st) st = set_metadata(p, kv, e);
  }
  free(off);
  lsph_grid_free(&u);

  /* members.csv */
  if (!st) {
    snprintf(p, sizeof p, "%s/members.csv", tmpdir);
    if (!(fp = fopen(p, "w"))) st = lsph_fail(e, LSPH_EIO, "%s: %s", p, strerror(errno));
  }
  if (!st) {
    fprintf(fp, "member,status,reason");
    for (int j = 0; j < t.ncols; j++) fprintf(fp, ",%s", t.names[j]);
    for (int f = 0; f < NFIG; f++) fprintf(fp, ",%s", fig_key[f]);
    fprintf(fp, "\n");
    for (long i = 0; i < n; i++) {
      fprintf(fp, "%0*ld,%s,%s", w, i, m[i].ok ? "ok" : "failed", m[i].ok ? "" : m[i].reason);
      for (int j = 0; j < t.ncols; j++) fprintf(fp, ",%.17g", t.code[i * t.ncols + j]);
      for (int f = 0; f < NFIG; f++) fprintf(fp, ",%.17g", m[i].fig[f]);
      fprintf(fp, "\n");
    }
    if (fclose(fp)) st = lsph_fail(e, LSPH_EIO, "%s: write failed", p);
    fp = NULL;
  }
  /* distributions.csv: over the members that finished, finite values */
  static const double qs[] = {5, 10, 25, 50, 75, 90, 95};
  if (!st) {
    snprintf(p, sizeof p, "%s/distributions.csv", tmpdir);
    if (!(fp = fopen(p, "w"))) st = lsph_fail(e, LSPH_EIO, "%s: %s", p, strerror(errno));
  }
  if (!st) {
    fprintf(fp, "figure,unit,members,members_ok,members_failed,values,mean,min,p05,p10,p25,"
                "p50,p75,p90,p95,max\n");
    for (int f = 0; f < NFIG; f++) {
      size_t k = 0;
      double sum = 0;
      for (long i = 0; i < n; i++)
        if (m[i].ok && isfinite(m[i].fig[f])) sum += xv[k++] = m[i].fig[f];
      qsort(xv, k, sizeof *xv, cmp_double);
      fprintf(fp, "%s,%s,%ld,%ld,%ld,%zu", fig_key[f], fig_unit[f], n, res->ok, res->failed, k);
      if (k) {
        fprintf(fp, ",%.17g,%.17g", sum / (double)k, xv[0]);
        for (int q = 0; q < 7; q++) fprintf(fp, ",%.17g", percentile(xv, k, qs[q]));
        fprintf(fp, ",%.17g\n", xv[k - 1]);
      } else {
        fprintf(fp, ",nan,nan,nan,nan,nan,nan,nan,nan,nan,nan\n");
      }
    }
    if (fclose(fp)) st = lsph_fail(e, LSPH_EIO, "%s: write failed", p);
    fp = NULL;
  }
  /* sensitivity.csv: Spearman's rho of each input against each figure */
  if (!st) {
    snprintf(p, sizeof p, "%s/sensitivity.csv", tmpdir);
    if (!(fp = fopen(p, "w"))) st = lsph_fail(e, LSPH_EIO, "%s: %s", p, strerror(errno));
  }
  if (!st) {
    fprintf(fp, "input,figure,spearman_rho,members\n");
    double *x = xv, *y = xv + n, *rx = xv + 2 * n, *ry = xv + 3 * n;
    for (int j = 0; j < t.ncols; j++)
      for (int f = 0; f < NFIG; f++) {
        size_t k = 0;
        for (long i = 0; i < n; i++)
          if (m[i].ok && isfinite(m[i].fig[f]) && isfinite(t.code[i * t.ncols + j])) {
            x[k] = t.code[i * t.ncols + j];
            y[k++] = m[i].fig[f];
          }
        fprintf(fp, "%s,%s,%.17g,%zu\n", t.names[j], fig_key[f], spearman(x, y, k, rx, ry, idx),
                k);
      }
    if (fclose(fp)) st = lsph_fail(e, LSPH_EIO, "%s: write failed", p);
    fp = NULL;
  }
  if (!st) {
    nftw(out, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
    if (rename(tmpdir, out)) st = lsph_fail(e, LSPH_EIO, "%s: %s", out, strerror(errno));
    else made_tmp = 0;
  }
  if (!st)
    lsph_logf(lg, LSPH_LOG_INFO, "%ld of %ld members finished; products in %s", res->ok, n, out);
done:
  if (fp) fclose(fp);
  if (made_tmp) nftw(tmpdir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
  for (long i = 0; depth && i < n; i++) {
    lsph_grid_free(&depth[i]);
    lsph_grid_free(&speed[i]);
    lsph_grid_free(&press[i]);
  }
  free(depth);
  free(speed);
  free(press);
  free(m);
  free(t.code);
  free(cnt);
  free(xv);
  free(idx);
  return st;
}
