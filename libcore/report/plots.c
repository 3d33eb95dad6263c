/* Pictures of a run through gnuplot: post writes the tables the scripts of
 * scripts/plots/ read (TSV) and runs gnuplot on each. The hillshade under
 * the deposit map comes from GDAL's DEM processing. */
#include <errno.h>
#include <fcntl.h>
#include <gdal.h>
#include <gdal_utils.h>
#include <cpl_conv.h>
#include <cpl_error.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "post_internal.h"
#include "report/plots_config.h"

int post_find_gnuplot(char *buf, size_t len, lsph_error *e) {
  const char *path = getenv("PATH");
  if (!path || !*path) path = "/usr/bin:/bin";
  const char *s = path;
  while (*s) {
    const char *colon = strchr(s, ':');
    size_t n = colon ? (size_t)(colon - s) : strlen(s);
    if (n == 0)
      snprintf(buf, len, "./gnuplot");
    else
      snprintf(buf, len, "%.*s/gnuplot", (int)n, s);
    struct stat sb;
    if (stat(buf, &sb) == 0 && S_ISREG(sb.st_mode) && access(buf, X_OK) == 0) return LSPH_OK;
    if (!colon) break;
    s = colon + 1;
  }
  buf[0] = '\0';
  return lsph_fail(e, LSPH_EDATA,
                   "gnuplot: not found on PATH (install gnuplot-nox, or leave out --plots)");
}

static const char *scripts_dir(const char *given) {
  static char buf[4096];
  if (given && *given) return given;
  const char *env = getenv("LSPH_PLOT_SCRIPTS");
  if (env && *env) return env;
  snprintf(buf, sizeof buf, "%s/deposit.gp", LSPH_PLOTS_INSTALL_DIR);
  if (access(buf, R_OK) == 0) return LSPH_PLOTS_INSTALL_DIR;
  return LSPH_PLOTS_SOURCE_DIR;
}

/* A gnuplot string literal: single quotes, inner quotes doubled. */
static void gp_quote(char *buf, size_t len, const char *s) {
  size_t k = 0;
  if (k < len - 1) buf[k++] = '\'';
  for (; *s && k + 3 < len; s++) {
    if (*s == '\'') buf[k++] = '\'';
    buf[k++] = *s;
  }
  buf[k++] = '\'';
  buf[k] = '\0';
}

/* Run gnuplot -e assignments script, its chatter to a log; failure quotes
 * the log's first line. */
static int run_gnuplot(const char *gnuplot, const char *assignments, const char *script,
                       const char *logpath, lsph_error *e) {
  pid_t pid = fork();
  if (pid < 0) return lsph_fail(e, LSPH_EIO, "gnuplot: cannot start: %s", strerror(errno));
  if (pid == 0) {
    int fd = open(logpath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int null = open("/dev/null", O_RDONLY);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    if (null >= 0) dup2(null, STDIN_FILENO);
    execl(gnuplot, "gnuplot", "-e", assignments, script, (char *)NULL);
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  int st = LSPH_OK;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    char line[512] = "";
    FILE *lg = fopen(logpath, "r");
    if (lg) {
      /* the first line that says something */
      while (fgets(line, sizeof line, lg)) {
        line[strcspn(line, "\n")] = '\0';
        if (line[strspn(line, " \t^")]) break;
      }
      fclose(lg);
    }
    st = lsph_fail(e, LSPH_EIO, "%s: gnuplot failed: %s", script,
                   line[0] ? line : "no message");
  }
  unlink(logpath);
  return st;
}

static int join(char *buf, size_t len, const char *dir, const char *name,
                lsph_error *e) {
  if ((size_t)snprintf(buf, len, "%s/%s", dir, name) >= len)
    return lsph_fail(e, LSPH_EUSAGE, "%s: path too long", dir);
  return LSPH_OK;
}

static int open_table(const char *dir, const char *name, post_products *p,
                      const char **tmp, FILE **out, lsph_error *e) {
  char path[4096];
  int st = join(path, sizeof path, dir, name, e);
  if (!st) st = post_products_add(p, path, tmp, e);
  if (st) return st;
  *out = fopen(*tmp, "w");
  if (!*out) return lsph_fail(e, LSPH_EIO, "%s: cannot write: %s", path, strerror(errno));
  return LSPH_OK;
}

static int close_table(FILE *out, const char *tmp, lsph_error *e) {
  int bad = ferror(out);
  if (fclose(out) || bad) return lsph_fail(e, LSPH_EIO, "%s: write failed", tmp);
  return LSPH_OK;
}

static double col(const double *v, size_t i, double base) {
  return v ? v[i] - base : NAN;
}

int post_write_series_table(const post_run *run, const char *path, post_products *p,
                            const char **tmp, lsph_error *e) {
  int st = post_products_add(p, path, tmp, e);
  if (st) return st;
  FILE *out = fopen(*tmp, "w");
  if (!out) return lsph_fail(e, LSPH_EIO, "%s: cannot write: %s", path, strerror(errno));
  /* mean speed: the speed that carries the kinetic energy, sqrt(2 KE / M) */
  double mass = 0.0;
  for (size_t i = 0; i < run->initial.n; i++) mass += run->initial.m[i];
  fprintf(out, "# time_s\tkinetic_energy_J\tmax_speed_m_s\tfront_travel_m\t"
               "rear_travel_m\tfront_speed_m_s\trear_speed_m_s\tmean_speed_m_s\n");
  double f0 = run->front ? run->front[0] : 0.0, r0 = run->rear ? run->rear[0] : 0.0;
  for (size_t i = 0; i < run->nseries; i++) {
    double ke = col(run->ke, i, 0);
    fprintf(out, "%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\n", run->t[i], ke,
            col(run->max_speed, i, 0), col(run->front, i, f0), col(run->rear, i, r0),
            col(run->front_speed, i, 0), col(run->rear_speed, i, 0),
            mass > 0.0 && ke >= 0.0 ? sqrt(2.0 * ke / mass) : NAN);
  }
  return close_table(out, *tmp, e);
}

/* The hillshade of the terrain grid (GDAL's Horn method, sun from the NW at
 * 45 degrees), 0..255, NaN where there is no terrain. */
static double *hillshade(const lsph_grid *g, lsph_error *e) {
  size_t n = (size_t)g->nx * (size_t)g->ny;
  double *shade = malloc(n * sizeof *shade);
  if (!shade) {
    lsph_fail(e, LSPH_ENOMEM, "out of memory for the hillshade");
    return NULL;
  }
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDriverH mem = GDALGetDriverByName("MEM");
  GDALDatasetH src = mem ? GDALCreate(mem, "", g->nx, g->ny, 1, GDT_Float64, NULL) : NULL;
  GDALDatasetH dst = NULL;
  int ok = src != NULL;
  if (ok) {
    GDALSetGeoTransform(src, (double *)g->gt);
    GDALRasterBandH b = GDALGetRasterBand(src, 1);
    GDALSetRasterNoDataValue(b, NAN);
    ok = GDALRasterIO(b, GF_Write, 0, 0, g->nx, g->ny, g->z, g->nx, g->ny, GDT_Float64, 0,
                      0) == CE_None;
  }
  if (ok) {
    char *argv[] = {"-of", "MEM", "-compute_edges", NULL};
    GDALDEMProcessingOptions *opt = GDALDEMProcessingOptionsNew(argv, NULL);
    dst = opt ? GDALDEMProcessing("", src, "hillshade", NULL, opt, NULL) : NULL;
    if (opt) GDALDEMProcessingOptionsFree(opt);
    ok = dst != NULL;
  }
  if (ok) {
    GDALRasterBandH b = GDALGetRasterBand(dst, 1);
    int has = 0;
    double nd = GDALGetRasterNoDataValue(b, &has);
    ok = GDALRasterIO(b, GF_Read, 0, 0, g->nx, g->ny, shade, g->nx, g->ny, GDT_Float64, 0,
                      0) == CE_None;
    for (size_t k = 0; ok && k < n; k++)
      if ((has && shade[k] == nd) || isnan(g->z[k])) shade[k] = NAN;
  }
  if (!ok) {
    lsph_fail(e, LSPH_EDATA, "hillshade: GDAL failed: %s", CPLGetLastErrorMsg());
    free(shade);
    shade = NULL;
  }
  if (dst) GDALClose(dst);
  if (src) GDALClose(src);
  CPLPopErrorHandler();
  return shade;
}

/* 3D: the map (hillshade and thickness, at most ~500 cells a side) and the
 * outline rings (CRS coordinates, a blank line between rings). */
static int write_map(const post_run *run, const post_deposit *d, const post_outline *o,
                     const char *dir, post_products *p, const char **map_tmp,
                     const char **outline_tmp, lsph_error *e) {
  const lsph_grid *g = &run->grid;
  double *shade = hillshade(g, e);
  if (!shade) return e ? e->code : LSPH_EDATA;
  int big = g->nx > g->ny ? g->nx : g->ny;
  int k = big > 500 ? (big + 499) / 500 : 1;
  FILE *out;
  int st = open_table(dir, "deposit_map.tsv", p, map_tmp, &out, e);
  if (st) {
    free(shade);
    return st;
  }
  fprintf(out, "# x\ty\thillshade\tthickness_m (NaN: none)\n");
  for (int r = 0; r + k <= g->ny || r == 0; r += k) {
    for (int c = 0; c + k <= g->nx || c == 0; c += k) {
      double tmax = 0.0;
      for (int rr = r; rr < r + k && rr < g->ny; rr++)
        for (int cc = c; cc < c + k && cc < g->nx; cc++) {
          double t = d->thickness.z[(size_t)rr * g->nx + cc];
          if (t > tmax) tmax = t;
        }
      double x = g->gt[0] + (c + 0.5 * k) * g->gt[1];
      double y = g->gt[3] + (r + 0.5 * k) * g->gt[5];
      double s = shade[(size_t)(r + k / 2 < g->ny ? r + k / 2 : r) * g->nx +
                       (c + k / 2 < g->nx ? c + k / 2 : c)];
      fprintf(out, "%.10g\t%.10g\t%.4g\t%.6g\n", x, y, s, tmax > 0.0 ? tmax : NAN);
    }
    fputc('\n', out);
  }
  free(shade);
  if ((st = close_table(out, *map_tmp, e))) return st;

  if ((st = open_table(dir, "outline.tsv", p, outline_tmp, &out, e))) return st;
  fprintf(out, "# x\ty (deposit outline rings, closed, blank line between rings)\n");
  const double ox = run->meta.origin[0], oy = run->meta.origin[1];
  for (size_t i = 0; i < o->polygons.n; i++) {
    const lsph_polygon *pg = &o->polygons.p[i];
    for (size_t rg = 0; rg < pg->nrings; rg++) {
      size_t a = pg->ring_start[rg], b = pg->ring_start[rg + 1];
      for (size_t j = a; j <= b && b > a; j++) {
        size_t q = j < b ? j : a;
        fprintf(out, "%.10g\t%.10g\n", pg->x[q] + ox, pg->y[q] + oy);
      }
      fputc('\n', out);
    }
  }
  if (o->polygons.n == 0) fprintf(out, "NaN\tNaN\n");
  return close_table(out, *outline_tmp, e);
}

/* 2D: terrain and deposit surface along the profile. */
static int write_profile(const post_run *run, const post_deposit *d, const char *dir,
                         post_products *p, const char **tmp, lsph_error *e) {
  FILE *out;
  int st = open_table(dir, "deposit_profile.tsv", p, tmp, &out, e);
  if (st) return st;
  fprintf(out, "# s_m\tterrain_z_m\tdeposit_top_z_m (NaN: none)\tthickness_m\n");
  for (size_t i = 0; i < run->nprofile; i++) {
    double t = d->thickness.z[i];
    fprintf(out, "%.9g\t%.9g\t%.9g\t%.9g\n", run->prof_s[i], run->prof_z[i],
            t > 0.0 ? run->prof_z[i] + t : NAN, t);
  }
  return close_table(out, *tmp, e);
}

static int plot(const char *gnuplot, const char *scripts, const char *script,
                const char *assignments, const char *dir, const char *png,
                post_products *p, lsph_error *e) {
  char path[4096], sc[4096], all[16384], q[4200], logpath[4200];
  const char *tmp;
  int st = join(sc, sizeof sc, scripts, script, e);
  if (st) return st;
  if (access(sc, R_OK))
    return lsph_fail(e, LSPH_EIO, "%s: plot script missing (set LSPH_PLOT_SCRIPTS?)", sc);
  if ((st = join(path, sizeof path, dir, png, e))) return st;
  if ((st = post_products_add(p, path, &tmp, e))) return st;
  gp_quote(q, sizeof q, tmp);
  snprintf(all, sizeof all, "%s out=%s;", assignments, q);
  snprintf(logpath, sizeof logpath, "%s/.gnuplot-%ld.log", dir, (long)getpid());
  return run_gnuplot(gnuplot, all, sc, logpath, e);
}

int post_write_plots(const post_run *run, const post_deposit *d, const post_outline *o,
                     const lsph_report *r, const char *dir, const char *scripts,
                     post_products *p, const lsph_log *lg, lsph_error *e) {
  char gnuplot[4096];
  int st = post_find_gnuplot(gnuplot, sizeof gnuplot, e);
  if (st || (st = post_products_dir(p, dir, e))) return st;
  scripts = scripts_dir(scripts);
  char a[8192], q1[4200], q2[4200];
  const char *t1, *t2;
  if (run->meta.dim == 3) {
    if ((st = write_map(run, d, o, dir, p, &t1, &t2, e))) return st;
    gp_quote(q1, sizeof q1, t1);
    gp_quote(q2, sizeof q2, t2);
    snprintf(a, sizeof a,
             "map=%s; outline=%s; title_text='deposit at t = %.4g s: %.4g m^2, %.4g m^3';",
             q1, q2, r->state_time_s, r->deposit_area_m2, r->deposit_volume_m3);
    if ((st = plot(gnuplot, scripts, "deposit.gp", a, dir, "deposit.png", p, e)))
      return st;
  } else {
    if ((st = write_profile(run, d, dir, p, &t1, e))) return st;
    gp_quote(q1, sizeof q1, t1);
    snprintf(a, sizeof a,
             "profile=%s; title_text='deposit at t = %.4g s: %.4g m long, %.4g m^2';", q1,
             r->state_time_s, r->deposit_area_m2, r->deposit_volume_m3);
    if ((st = plot(gnuplot, scripts, "profile.gp", a, dir, "deposit.png", p, e)))
      return st;
  }
  if (run->nseries < 2) {
    lsph_logf(lg, LSPH_LOG_WARN, "%s: no /run/series: no motion or energy plots",
              lsph_file_name(run->file));
    return LSPH_OK;
  }
  char spath[4096];
  if ((st = join(spath, sizeof spath, dir, "series.tsv", e)) ||
      (st = post_write_series_table(run, spath, p, &t1, e)))
    return st;
  gp_quote(q1, sizeof q1, t1);
  if (run->front || run->rear) {
    snprintf(a, sizeof a, "series=%s; has_front=%d; has_rear=%d;", q1, run->front != NULL,
             run->rear != NULL);
    if ((st = plot(gnuplot, scripts, "motion.gp", a, dir, "motion.png", p, e))) return st;
  }
  if (run->ke) {
    snprintf(a, sizeof a, "series=%s; has_speed=%d;", q1, run->max_speed != NULL);
    if ((st = plot(gnuplot, scripts, "energy.gp", a, dir, "energy.png", p, e))) return st;
  }
  return LSPH_OK;
}
