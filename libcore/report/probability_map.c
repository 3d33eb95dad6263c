/* An ensemble's probability maps over a hillshade (lsph/report.h,
 * scripts/plots/probability.gp): the tables and variables each map's
 * picture reads, handed to the caller's plotter. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "picture.h"

/* The window in terrain cells: every cell of p above 0 and the releases'
 * bounds (plot_map_window's margin); no such cell and no release: the
 * whole of p. */
static plot_window map_window(const lsph_grid *t, const lsph_grid *p, const lsph_polygons *rel) {
  double b[4] = {INFINITY, -INFINITY, INFINITY, -INFINITY}; /* xmin xmax ymin ymax */
  for (int r = 0; r < p->ny; r++)
    for (int c = 0; c < p->nx; c++) {
      if (!(lsph_grid_at(p, c, r) > 0)) continue;
      double x0 = p->gt[0] + c * p->gt[1], x1 = x0 + p->gt[1];
      double y1 = p->gt[3] + r * p->gt[5], y0 = y1 + p->gt[5];
      if (x0 < b[0]) b[0] = x0;
      if (x1 > b[1]) b[1] = x1;
      if (y0 < b[2]) b[2] = y0;
      if (y1 > b[3]) b[3] = y1;
    }
  for (size_t i = 0; rel && i < rel->n; i++) {
    double q[4];
    lsph_polygon_bounds(&rel->p[i], q);
    if (q[0] < b[0]) b[0] = q[0];
    if (q[2] > b[1]) b[1] = q[2];
    if (q[1] < b[2]) b[2] = q[1];
    if (q[3] > b[3]) b[3] = q[3];
  }
  if (!(b[0] <= b[1] && b[2] <= b[3])) { /* nothing: the probability grid */
    b[0] = p->gt[0];
    b[1] = p->gt[0] + p->nx * p->gt[1];
    b[2] = p->gt[3] + p->ny * p->gt[5];
    b[3] = p->gt[3];
  }
  return plot_map_window(t, b);
}

/* The probability at terrain cell (col, row): p's cell under its centre,
 * NaN off p (plot_write_map's value). */
typedef struct on_terrain {
  const lsph_grid *t, *p;
} on_terrain;

static double probability_at(const void *ctx, int col, int row) {
  const on_terrain *o = ctx;
  const lsph_grid *p = o->p;
  double x = o->t->gt[0] + (col + 0.5) * o->t->gt[1];
  double y = o->t->gt[3] + (row + 0.5) * o->t->gt[5];
  double c = floor((x - p->gt[0]) / p->gt[1]), r = floor((y - p->gt[3]) / p->gt[5]);
  if (!(c >= 0 && c < p->nx && r >= 0 && r < p->ny)) return NAN;
  return lsph_grid_at(p, (int)c, (int)r);
}

static int draw_one(const lsph_probability_map *m, const lsph_grid *t, const double *shade,
                    const plot_window *w, const char *t_release, int has_release, const char *dir,
                    lsph_plot_fn plot, void *ctx, post_products *pp, lsph_error *e) {
  char table[160];
  snprintf(table, sizeof table, "%s_map.tsv", m->name);
  const char *t_map;
  on_terrain o = {t, m->probability};
  int st = plot_write_map(t, shade, w, probability_at, &o, "probability (NaN: no member reached)",
                          dir, table, pp, &t_map, e);
  if (st) return st;
  plot_vars v = {0};
  plot_var_table(&v, "map", table, t_map);
  plot_var_table(&v, "release", "release.tsv", t_release);
  plot_var_num(&v, "has_release", has_release);
  plot_var_str(&v, "title_text", "%s", m->title);
  plot_var_str(&v, "figures_text", "%s", m->figures);
  plot_var_str(&v, "cb_text", "probability (members above the threshold / members that finished)");
  plot_var_str(&v, "release_key", "%s", has_release > 1 ? "release areas" : "release area");
  plot_var_str(&v, "shade_key", "terrain: hillshade of the DEM (white: none in the members' terrain)");
  plot_var_str(&v, "note1_text", "%s", m->note);
  plot_var_str(&v, "note2_text",
               "Colours in classes of 0.1; cells no member reached are left uncoloured. "
               "Hillshade of the DEM: GDAL, sun from the NW at 45°.");
  double xmin = t->gt[0] + w->c0 * t->gt[1], xmax = t->gt[0] + (w->c1 + 1) * t->gt[1];
  double ymax = t->gt[3] + w->r0 * t->gt[5], ymin = t->gt[3] + (w->r1 + 1) * t->gt[5];
  plot_map_frame(&v, m->probability->crs_wkt ? m->probability->crs_wkt : t->crs_wkt, xmin,
                 xmax, ymin, ymax);
  st = plot_picture(dir, m->name, "probability.gp", &v, plot, ctx, pp, e);
  plot_vars_free(&v);
  return st;
}

int lsph_probability_maps_draw(const lsph_probability_map *maps, size_t n,
                               const lsph_grid *terrain, const lsph_polygons *release,
                               const char *dir, lsph_plot_fn plot, void *plot_ctx,
                               lsph_error *e) {
  if (!n) return LSPH_OK;
  if (terrain->gt[2] != 0.0 || terrain->gt[4] != 0.0 || !(terrain->gt[1] > 0.0) ||
      !(terrain->gt[5] < 0.0))
    return lsph_fail(e, LSPH_EDATA, "%s: the terrain is not a north-up grid", dir);
  post_products pp = {0};
  double *shade = plot_hillshade(terrain, e);
  if (!shade) return e ? e->code : LSPH_EDATA;
  plot_window w = map_window(terrain, maps[0].probability, release);
  const char *t_release;
  lsph_polygons none = {0};
  int st = plot_write_rings(release ? release : &none, 0.0, 0.0, "release area", dir,
                            "release.tsv", &pp, &t_release, e);
  int has_release = release && release->n ? (release->n > 1 ? 2 : 1) : 0;
  for (size_t i = 0; !st && i < n; i++)
    st = draw_one(&maps[i], terrain, shade, &w, t_release, has_release, dir, plot, plot_ctx,
                  &pp, e);
  free(shade);
  if (!st) st = post_products_commit(&pp, e);
  if (st) {
    post_products_name_finals(&pp, e);
    post_products_abort(&pp);
  }
  post_products_free(&pp);
  return st;
}
