/* What the report wing's pictures share (picture.h): the variables file
 * and the plotter's job, the tables through the products' temporary names,
 * the hillshade (GDAL's DEM processing) and the map frame's figures. */
#include "picture.h"

#include <errno.h>
#include <gdal.h>
#include <gdal_utils.h>
#include <cpl_conv.h>
#include <cpl_error.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* A gnuplot string literal: single quotes, inner quotes doubled. */
static void tquote(lsph_text *t, const char *s) {
  lsph_text_printf(t, "'");
  for (; *s; s++) lsph_text_printf(t, *s == '\'' ? "''" : "%c", *s);
  lsph_text_printf(t, "'");
}


void plot_vars_free(plot_vars *v) {
  lsph_text_free(&v->file);
  lsph_text_free(&v->job);
  memset(v, 0, sizeof *v);
}

void plot_var_str(plot_vars *v, const char *name, const char *fmt, ...) {
  char buf[2048];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  lsph_text_printf(&v->file, "%s = ", name);
  tquote(&v->file, buf);
  lsph_text_printf(&v->file, "\n");
}

void plot_var_num(plot_vars *v, const char *name, double x) {
  lsph_text_printf(&v->file, "%s = %.10g\n", name, isfinite(x) ? x : 0.0);
}

void plot_var_table(plot_vars *v, const char *name, const char *base, const char *tmp) {
  lsph_text_printf(&v->file, "%s = ", name);
  tquote(&v->file, base);
  lsph_text_printf(&v->file, "\n");
  lsph_text_printf(&v->job, "; %s = ", name);
  tquote(&v->job, tmp);
}

int plot_join(char *buf, size_t len, const char *dir, const char *name,
                lsph_error *e) {
  if ((size_t)snprintf(buf, len, "%s/%s", dir, name) >= len)
    return lsph_fail(e, LSPH_EUSAGE, "%s: path too long", dir);
  return LSPH_OK;
}

int plot_open_table(const char *dir, const char *name, post_products *p,
                      const char **tmp, FILE **out, lsph_error *e) {
  char path[4096];
  int st = plot_join(path, sizeof path, dir, name, e);
  if (!st) st = post_products_add(p, path, tmp, e);
  if (st) return st;
  *out = fopen(*tmp, "w");
  if (!*out) return lsph_fail(e, LSPH_EIO, "%s: cannot write: %s", path, strerror(errno));
  return LSPH_OK;
}

int plot_close_table(FILE *out, const char *tmp, lsph_error *e) {
  int bad = ferror(out);
  if (fclose(out) || bad) return lsph_fail(e, LSPH_EIO, "%s: write failed", tmp);
  return LSPH_OK;
}

/* Write the variables file NAME_vars.gp and hand NAME.png to the plotter. */
int plot_picture(const char *dir, const char *name, const char *script, plot_vars *v,
                   lsph_plot_fn plot, void *ctx, post_products *p, lsph_error *e) {
  char base[256], vars_base[256];
  snprintf(base, sizeof base, "%s.png", name);
  snprintf(vars_base, sizeof vars_base, "%s_vars.gp", name);
  char path[4096];
  const char *png, *tmp;
  int st = plot_join(path, sizeof path, dir, base, e);
  if (!st) st = post_products_add(p, path, &png, e);
  if (st) return st;
  plot_var_table(v, "out", base, png);
  FILE *out;
  if ((st = plot_open_table(dir, vars_base, p, &tmp, &out, e))) return st;
  fprintf(out,
          "# The variables lsph-post set for its plot script %s (scripts/plots/,\n"
          "# installed in share/lsph/plots/). To redraw %s from this folder:\n"
          "#   gnuplot -e \"load '%s'\" /path/to/%s\n",
          script, base, vars_base, script);
  if (v->file.s) fputs(v->file.s, out);
  if ((st = plot_close_table(out, tmp, e))) return st;
  lsph_text a = {0};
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


/* The hillshade of the terrain grid (GDAL's Horn method, sun from the NW at
 * 45 degrees), 0..255, NaN where there is no terrain. */
double *plot_hillshade(const lsph_grid *g, lsph_error *e) {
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


/* Polygon rings as a table (CRS coordinates, closed, a blank line between
 * rings; one NaN row when there is none, so that the plot has a file). */
int plot_write_rings(const lsph_polygons *pl, double ox, double oy, const char *what,
                       const char *dir, const char *name, post_products *p,
                       const char **tmp, lsph_error *e) {
  FILE *out;
  int st = plot_open_table(dir, name, p, tmp, &out, e);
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
  return plot_close_table(out, *tmp, e);
}

plot_window plot_map_window(const lsph_grid *g, const double b[4]) {
  plot_window w = {0, g->nx - 1, 0, g->ny - 1};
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
  if (w.c0 > w.c1 || w.r0 > w.r1) w = (plot_window){0, g->nx - 1, 0, g->ny - 1};
  return w;
}

int plot_write_map(const lsph_grid *g, const double *shade, const plot_window *w,
                   double (*value)(const void *ctx, int col, int row), const void *ctx,
                   const char *what, const char *dir, const char *name, post_products *p,
                   const char **tmp, lsph_error *e) {
  int nx = w->c1 - w->c0 + 1, ny = w->r1 - w->r0 + 1;
  int big = nx > ny ? nx : ny;
  int k = big > 500 ? (big + 499) / 500 : 1;
  FILE *out;
  int st = plot_open_table(dir, name, p, tmp, &out, e);
  if (st) return st;
  fprintf(out, "# x\ty\thillshade\t%s\n", what);
  for (int r = w->r0; r + k <= w->r1 + 1 || r == w->r0; r += k) {
    for (int c = w->c0; c + k <= w->c1 + 1 || c == w->c0; c += k) {
      double vmax = 0.0;
      for (int rr = r; rr < r + k && rr <= w->r1; rr++)
        for (int cc = c; cc < c + k && cc <= w->c1; cc++) {
          double v = value(ctx, cc, rr);
          if (v > vmax) vmax = v;
        }
      double x = g->gt[0] + (c + 0.5 * k) * g->gt[1];
      double y = g->gt[3] + (r + 0.5 * k) * g->gt[5];
      double s = shade[(size_t)(r + k / 2 <= w->r1 ? r + k / 2 : r) * g->nx +
                       (c + k / 2 <= w->c1 ? c + k / 2 : c)];
      fprintf(out, "%.10g\t%.10g\t%.4g\t%.6g\n", x, y, s, vmax > 0.0 ? vmax : NAN);
    }
    fputc('\n', out);
  }
  return plot_close_table(out, *tmp, e);
}

/* A round length for the scale bar, about a fifth of the map's width. */
static double scale_length(double width) {
  double x = width / 5.0;
  if (!(x > 0)) return 1.0;
  double p = pow(10.0, floor(log10(x)));
  return x >= 5 * p ? 5 * p : x >= 2 * p ? 2 * p : p;
}

void plot_map_frame(plot_vars *v, const char *wkt, double xmin, double xmax, double ymin,
                    double ymax) {
  char buf[512];
  post_plot_crs_text(wkt, buf, sizeof buf);
  plot_var_str(v, "crs_text", "%s", buf);
  /* the scale bar sits at the lower left, a twentieth in from the edges */
  double L = scale_length(xmax - xmin);
  /* the picture's height: the map's aspect on about 850 pixels of width,
   * plus the title, axis labels and footnote (about 330 pixels) */
  double hpx = 850.0 * (ymax - ymin) / (xmax - xmin) + 330.0;
  plot_var_num(v, "png_height", round(hpx < 600.0 ? 600.0 : hpx > 1600.0 ? 1600.0 : hpx));
  plot_var_num(v, "scale_m", L);
  plot_var_num(v, "scale_x", xmin + 0.05 * (xmax - xmin));
  plot_var_num(v, "scale_y", ymin + 0.05 * (ymax - ymin));
  if (L >= 1000.0)
    plot_var_str(v, "scale_label", "%g km", L / 1000.0);
  else
    plot_var_str(v, "scale_label", "%g m", L);
  post_plot_north_text(wkt, 0.5 * (xmin + xmax), 0.5 * (ymin + ymax), buf, sizeof buf);
  plot_var_str(v, "north_text", "grid north");
  plot_var_str(v, "north_note", "%s", buf);
}
