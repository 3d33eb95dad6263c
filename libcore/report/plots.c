/* The pictures of a run. post writes the tables the gnuplot scripts of
 * scripts/plots/ read (TSV) and, beside each picture, its variables file
 * (NAME_vars.gp: title, labels and figures, and the tables by their final
 * names), then hands each picture to the caller's plotter (lsph_plot_job;
 * tools/post_plots.c runs gnuplot): libcore itself runs no program. The
 * hillshade under the deposit map comes from GDAL's DEM processing. */
#include <errno.h>
#include <gdal.h>
#include <gdal_utils.h>
#include <cpl_conv.h>
#include <cpl_error.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/cgal_shim.h"
#include "lsph/text.h"
#include "post_internal.h"

typedef lsph_text text; /* lsph/text.h */

/* A gnuplot string literal: single quotes, inner quotes doubled. */
static void tquote(text *t, const char *s) {
  lsph_text_printf(t, "'");
  for (; *s; s++) lsph_text_printf(t, *s == '\'' ? "''" : "%c", *s);
  lsph_text_printf(t, "'");
}

/* A picture's variables: the file's statements (tables by their names in
 * DIR) and the job's (the same tables by their temporary names). */
typedef struct plot_vars {
  text file, job;
} plot_vars;

static void vars_free(plot_vars *v) {
  lsph_text_free(&v->file);
  lsph_text_free(&v->job);
  memset(v, 0, sizeof *v);
}

static void var_str(plot_vars *v, const char *name, const char *fmt, ...) {
  char buf[2048];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  lsph_text_printf(&v->file, "%s = ", name);
  tquote(&v->file, buf);
  lsph_text_printf(&v->file, "\n");
}

static void var_num(plot_vars *v, const char *name, double x) {
  lsph_text_printf(&v->file, "%s = %.10g\n", name, isfinite(x) ? x : 0.0);
}

static void var_table(plot_vars *v, const char *name, const char *base, const char *tmp) {
  lsph_text_printf(&v->file, "%s = ", name);
  tquote(&v->file, base);
  lsph_text_printf(&v->file, "\n");
  lsph_text_printf(&v->job, "; %s = ", name);
  tquote(&v->job, tmp);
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

/* Write the variables file NAME_vars.gp and hand NAME.png to the plotter. */
static int picture(const char *dir, const char *name, const char *script, plot_vars *v,
                   lsph_plot_fn plot, void *ctx, post_products *p, lsph_error *e) {
  char base[256], vars_base[256];
  snprintf(base, sizeof base, "%s.png", name);
  snprintf(vars_base, sizeof vars_base, "%s_vars.gp", name);
  char path[4096];
  const char *png, *tmp;
  int st = join(path, sizeof path, dir, base, e);
  if (!st) st = post_products_add(p, path, &png, e);
  if (st) return st;
  var_table(v, "out", base, png);
  FILE *out;
  if ((st = open_table(dir, vars_base, p, &tmp, &out, e))) return st;
  fprintf(out,
          "# The variables lsph-post set for its plot script %s (scripts/plots/,\n"
          "# installed in share/lsph/plots/). To redraw %s from this folder:\n"
          "#   gnuplot -e \"load '%s'\" /path/to/%s\n",
          script, base, vars_base, script);
  if (v->file.s) fputs(v->file.s, out);
  if ((st = close_table(out, tmp, e))) return st;
  text a = {0};
  lsph_text_printf(&a, "load ");
  tquote(&a, tmp);
  if (v->job.s) lsph_text_printf(&a, "%s", v->job.s);
  if (a.failed || v->file.failed || v->job.failed) {
    lsph_text_free(&a);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory for the plot's variables", path);
  }
  lsph_plot_job job = {script, a.s, png};
  st = plot(ctx, &job, e);
  lsph_text_free(&a);
  return st;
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

/* The map's window in cells: every particle of the initial mass and of the
 * state, with a margin of a sixth of its size (at least 3 cells), clipped to
 * the grid. */
typedef struct window {
  int c0, c1, r0, r1; /* inclusive */
} window;

static void bbox_add(const lsph_fluid *f, double ox, double oy, double *b) {
  for (size_t i = 0; i < f->n; i++) {
    double x = f->x[i] + ox, y = f->y[i] + oy;
    if (x < b[0]) b[0] = x;
    if (x > b[1]) b[1] = x;
    if (y < b[2]) b[2] = y;
    if (y > b[3]) b[3] = y;
  }
}

static window map_window(const post_run *run) {
  const lsph_grid *g = &run->grid;
  window w = {0, g->nx - 1, 0, g->ny - 1};
  double b[4] = {INFINITY, -INFINITY, INFINITY, -INFINITY};
  bbox_add(&run->initial, run->meta.origin[0], run->meta.origin[1], b);
  bbox_add(&run->state, run->meta.origin[0], run->meta.origin[1], b);
  if (!(b[0] <= b[1] && b[2] <= b[3])) return w;
  double mx = (b[1] - b[0]) / 6.0, my = (b[3] - b[2]) / 6.0;
  double m = mx > my ? mx : my;
  if (m < 3.0 * g->gt[1]) m = 3.0 * g->gt[1];
  double c0 = floor((b[0] - m - g->gt[0]) / g->gt[1]);
  double c1 = floor((b[1] + m - g->gt[0]) / g->gt[1]);
  double r0 = floor((b[3] + m - g->gt[3]) / g->gt[5]);
  double r1 = floor((b[2] - m - g->gt[3]) / g->gt[5]);
  w.c0 = c0 > 0 ? (int)c0 : 0;
  w.c1 = c1 < g->nx - 1 ? (int)c1 : g->nx - 1;
  w.r0 = r0 > 0 ? (int)r0 : 0;
  w.r1 = r1 < g->ny - 1 ? (int)r1 : g->ny - 1;
  if (w.c0 > w.c1 || w.r0 > w.r1) w = (window){0, g->nx - 1, 0, g->ny - 1};
  return w;
}

/* The map (hillshade and thickness) over the window, at most ~500 cells a
 * side, a blank line after each row. */
static int write_map(const post_run *run, const post_deposit *d, const window *w,
                     const double *shade, const char *dir, post_products *p,
                     const char **tmp, lsph_error *e) {
  const lsph_grid *g = &run->grid;
  int nx = w->c1 - w->c0 + 1, ny = w->r1 - w->r0 + 1;
  int big = nx > ny ? nx : ny;
  int k = big > 500 ? (big + 499) / 500 : 1;
  FILE *out;
  int st = open_table(dir, "deposit_map.tsv", p, tmp, &out, e);
  if (st) return st;
  fprintf(out, "# x\ty\thillshade\tthickness_m (NaN: none)\n");
  for (int r = w->r0; r + k <= w->r1 + 1 || r == w->r0; r += k) {
    for (int c = w->c0; c + k <= w->c1 + 1 || c == w->c0; c += k) {
      double tmax = 0.0;
      for (int rr = r; rr < r + k && rr <= w->r1; rr++)
        for (int cc = c; cc < c + k && cc <= w->c1; cc++) {
          double t = d->thickness.z[(size_t)rr * g->nx + cc];
          if (t > tmax) tmax = t;
        }
      double x = g->gt[0] + (c + 0.5 * k) * g->gt[1];
      double y = g->gt[3] + (r + 0.5 * k) * g->gt[5];
      double s = shade[(size_t)(r + k / 2 <= w->r1 ? r + k / 2 : r) * g->nx +
                       (c + k / 2 <= w->c1 ? c + k / 2 : c)];
      fprintf(out, "%.10g\t%.10g\t%.4g\t%.6g\n", x, y, s, tmax > 0.0 ? tmax : NAN);
    }
    fputc('\n', out);
  }
  return close_table(out, *tmp, e);
}

/* Polygon rings as a table (CRS coordinates, closed, a blank line between
 * rings; one NaN row when there is none, so that the plot has a file). */
static int write_rings(const lsph_polygons *pl, double ox, double oy, const char *what,
                       const char *dir, const char *name, post_products *p,
                       const char **tmp, lsph_error *e) {
  FILE *out;
  int st = open_table(dir, name, p, tmp, &out, e);
  if (st) return st;
  fprintf(out, "# x\ty (%s rings, closed, blank line between rings)\n", what);
  for (size_t i = 0; i < pl->n; i++) {
    const lsph_polygon *pg = &pl->p[i];
    for (size_t rg = 0; rg < pg->nrings; rg++) {
      size_t a = pg->ring_start[rg], b = pg->ring_start[rg + 1];
      for (size_t j = a; j <= b && b > a; j++) {
        size_t q = j < b ? j : a;
        fprintf(out, "%.10g\t%.10g\n", pg->x[q] + ox, pg->y[q] + oy);
      }
      fputc('\n', out);
    }
  }
  if (pl->n == 0) fprintf(out, "NaN\tNaN\n");
  return close_table(out, *tmp, e);
}

/* A round length for the scale bar, about a fifth of the map's width. */
static double scale_length(double width) {
  double x = width / 5.0;
  if (!(x > 0)) return 1.0;
  double p = pow(10.0, floor(log10(x)));
  return x >= 5 * p ? 5 * p : x >= 2 * p ? 2 * p : p;
}

/* 3D: the deposit over a hillshade, the deposit outline and the release's
 * footprint (the initial mass: the run file keeps no release polygon),
 * with the figures, the CRS, a scale bar and a north arrow. */
static int deposit_map(const post_run *run, const post_deposit *d, const post_outline *o,
                       const lsph_report *r, const char *dir, lsph_plot_fn plot,
                       void *ctx, post_products *p, lsph_error *e) {
  const lsph_grid *g = &run->grid;
  const double ox = run->meta.origin[0], oy = run->meta.origin[1];
  window w = map_window(run);
  double *shade = hillshade(g, e);
  if (!shade) return e ? e->code : LSPH_EDATA;
  const char *t_map, *t_outline, *t_release;
  int st = write_map(run, d, &w, shade, dir, p, &t_map, e);
  free(shade);
  if (st) return st;
  if ((st = write_rings(&o->polygons, ox, oy, "deposit outline", dir, "outline.tsv", p,
                        &t_outline, e)))
    return st;
  /* the release: the alpha shape of the initial mass's particles */
  const lsph_fluid *f0 = &run->initial;
  lsph_polygons rel = {0};
  double rel_area = 0.0;
  st = lsph_cgal_alpha_outline(f0->x, f0->y, f0->n, r->alpha_radius_m, &rel, &rel_area, e);
  if (!st)
    st = write_rings(&rel, ox, oy, "release footprint: the initial mass", dir,
                     "release.tsv", p, &t_release, e);
  lsph_polygons_free(&rel);
  if (st) return st;

  char a1[64], a2[64], a3[64], a4[64], a5[64], buf[512];
  plot_vars v = {0};
  var_table(&v, "map", "deposit_map.tsv", t_map);
  var_table(&v, "outline", "outline.tsv", t_outline);
  var_table(&v, "release", "release.tsv", t_release);
  post_plot_title_text(run, "Deposit", buf, sizeof buf);
  var_str(&v, "title_text", "%s", buf);
  var_str(&v, "figures_text",
          "deposit area %s m² (grid cells ≥ %.3g m thick) · outline area %s m² (alpha "
          "shape) · volume %s m³ (of %s m³ released)",
          post_plot_human(a1, sizeof a1, r->deposit_area_m2), r->min_thickness_m,
          post_plot_human(a2, sizeof a2, r->outline_area_m2), post_plot_human(a3, sizeof a3, r->deposit_volume_m3),
          post_plot_human(a4, sizeof a4, r->source_volume_m3));
  var_str(&v, "outline_key", "deposit outline (alpha shape): %s m², the particles on cells ≥ %.3g m",
          post_plot_human(a5, sizeof a5, r->outline_area_m2), r->min_thickness_m);
  var_str(&v, "release_key", "release: footprint of the initial mass (t = 0), %s m²",
          post_plot_human(a1, sizeof a1, rel_area));
  var_str(&v, "shade_key", "terrain: hillshade of the DEM (white: none in the run file)");
  var_str(&v, "note1_text",
          "Thickness: each particle's volume spread over a %.3g m square, binned on the "
          "DEM's %.3g m cells. Volume: the particles on the cells ≥ %.3g m; %s m³ more "
          "lie on thinner cells.",
          r->spacing_m, g->gt[1], r->min_thickness_m,
          post_plot_human(a5, sizeof a5, r->state_volume_m3 - r->deposit_volume_m3));
  var_str(&v, "note2_text",
          "Outline: alpha shape (radius %.3g m) of the particles on cells ≥ %.3g m thick "
          "(--min-thickness); it runs through particle centres.",
          r->alpha_radius_m, r->min_thickness_m);
  var_str(&v, "note3_text",
          "Release: alpha shape of the particles at t = 0 (the run file keeps no release "
          "polygon). Hillshade of the DEM: GDAL, sun from the NW at 45°.");
  post_plot_crs_text(run->meta.crs_wkt, buf, sizeof buf);
  var_str(&v, "crs_text", "%s", buf);
  /* the scale bar sits at the lower left, a twentieth in from the edges */
  double xmin = g->gt[0] + w.c0 * g->gt[1], xmax = g->gt[0] + (w.c1 + 1) * g->gt[1];
  double ymax = g->gt[3] + w.r0 * g->gt[5], ymin = g->gt[3] + (w.r1 + 1) * g->gt[5];
  double L = scale_length(xmax - xmin);
  /* the picture's height: the map's aspect on about 850 pixels of width,
   * plus the title, axis labels and footnote (about 330 pixels) */
  double hpx = 850.0 * (ymax - ymin) / (xmax - xmin) + 330.0;
  var_num(&v, "png_height", round(hpx < 600.0 ? 600.0 : hpx > 1600.0 ? 1600.0 : hpx));
  var_num(&v, "scale_m", L);
  var_num(&v, "scale_x", xmin + 0.05 * (xmax - xmin));
  var_num(&v, "scale_y", ymin + 0.05 * (ymax - ymin));
  if (L >= 1000.0)
    var_str(&v, "scale_label", "%g km", L / 1000.0);
  else
    var_str(&v, "scale_label", "%g m", L);
  post_plot_north_text(run->meta.crs_wkt, 0.5 * (xmin + xmax), 0.5 * (ymin + ymax), buf,
                       sizeof buf);
  var_str(&v, "north_text", "grid north");
  var_str(&v, "north_note", "%s", buf);
  st = picture(dir, "deposit", "deposit.gp", &v, plot, ctx, p, e);
  vars_free(&v);
  return st;
}

/* 2D: terrain and deposit surface along the profile. */
static int deposit_profile(const post_run *run, const post_deposit *d, const lsph_report *r,
                           const char *dir, lsph_plot_fn plot, void *ctx, post_products *p,
                           lsph_error *e) {
  FILE *out;
  const char *tmp;
  int st = open_table(dir, "deposit_profile.tsv", p, &tmp, &out, e);
  if (st) return st;
  fprintf(out, "# s_m\tterrain_z_m\tdeposit_top_z_m (NaN: none)\tthickness_m\n");
  for (size_t i = 0; i < run->nprofile; i++) {
    double t = d->thickness.z[i];
    fprintf(out, "%.9g\t%.9g\t%.9g\t%.9g\n", run->prof_s[i], run->prof_z[i],
            t > 0.0 ? run->prof_z[i] + t : NAN, t);
  }
  if ((st = close_table(out, tmp, e))) return st;
  char a1[64], a2[64], a3[64], buf[512];
  plot_vars v = {0};
  var_table(&v, "profile", "deposit_profile.tsv", tmp);
  post_plot_title_text(run, "Deposit", buf, sizeof buf);
  var_str(&v, "title_text", "%s", buf);
  var_str(&v, "figures_text",
          "deposit length %s m (profile bins ≥ %.3g m thick) · volume %s m² per metre of "
          "width (of %s m² released)",
          post_plot_human(a1, sizeof a1, r->deposit_area_m2), r->min_thickness_m,
          post_plot_human(a2, sizeof a2, r->deposit_volume_m3), post_plot_human(a3, sizeof a3, r->source_volume_m3));
  st = picture(dir, "deposit", "profile.gp", &v, plot, ctx, p, e);
  vars_free(&v);
  return st;
}

int post_write_plots(const post_run *run, const post_deposit *d, const post_outline *o,
                     const lsph_report *r, const char *dir, lsph_plot_fn plot,
                     void *ctx, post_products *p, const lsph_log *lg, lsph_error *e) {
  int st = post_products_dir(p, dir, e);
  if (st) return st;
  st = run->meta.dim == 3 ? deposit_map(run, d, o, r, dir, plot, ctx, p, e)
                          : deposit_profile(run, d, r, dir, plot, ctx, p, e);
  if (st) return st;
  if (run->nseries < 2) {
    lsph_logf(lg, LSPH_LOG_WARN, "%s: no /run/series: no motion or energy plots",
              lsph_file_name(run->file));
    return LSPH_OK;
  }
  char spath[4096], title[768], buf[512];
  const char *t_series;
  if ((st = join(spath, sizeof spath, dir, "series.tsv", e)) ||
      (st = post_write_series_table(run, spath, p, &t_series, e)))
    return st;
  post_plot_stop_text(run, buf, sizeof buf);
  if (run->front || run->rear) {
    plot_vars v = {0};
    var_table(&v, "series", "series.tsv", t_series);
    var_num(&v, "has_front", run->front != NULL);
    var_num(&v, "has_rear", run->rear != NULL);
    snprintf(title, sizeof title, "Front and rear of the mass; the run: %s", buf);
    var_str(&v, "title_text", "%s", title);
    char dirtext[256];
    post_plot_travel_text(run, dirtext, sizeof dirtext);
    var_str(&v, "travel_text", "Travel and speed are measured %s:", dirtext);
    var_str(&v, "travel_note",
            "the downhill direction under the mass at the start, kept fixed (docs/solver.md)");
    var_str(&v, "travel_label", "travel since t = 0 (m)");
    var_str(&v, "front_key", "front: the particle farthest along the direction");
    var_str(&v, "rear_key",
            "rear: the particle least far along it (below 0: behind, i.e. upslope "
            "of, where the rear began)");
    var_str(&v, "speed_label", "speed along the direction (m/s)");
    var_str(&v, "front_speed_key", "front: mean of the particles within dp of it");
    var_str(&v, "rear_speed_key", "rear: mean of the particles within dp of it (below 0: moving back)");
    st = picture(dir, "motion", "motion.gp", &v, plot, ctx, p, e);
    vars_free(&v);
    if (st) return st;
  }
  if (run->ke) {
    plot_vars v = {0};
    var_table(&v, "series", "series.tsv", t_series);
    var_num(&v, "has_speed", run->max_speed != NULL);
    snprintf(title, sizeof title, "Kinetic energy of the mass; the run: %s", buf);
    var_str(&v, "title_text", "%s", title);
    st = picture(dir, "energy", "energy.gp", &v, plot, ctx, p, e);
    vars_free(&v);
    if (st) return st;
  }
  return LSPH_OK;
}
