/* The pictures of a run. post writes the tables the gnuplot scripts of
 * scripts/plots/ read (TSV) and, beside each picture, its variables file
 * (NAME_vars.gp: title, labels and figures, and the tables by their final
 * names), then hands each picture to the caller's plotter (lsph_plot_job;
 * tools/plotter.c runs gnuplot): libcore itself runs no program. What the
 * pictures share (the variables, the hillshade, the map frame) is in
 * picture.c. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/cgal_shim.h"
#include "picture.h"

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
  return plot_close_table(out, *tmp, e);
}

/* The map's window: every particle of the initial mass and of the state
 * (plot_map_window's margin). */
static void bbox_add(const lsph_fluid *f, double ox, double oy, double *b) {
  for (size_t i = 0; i < f->n; i++) {
    double x = f->x[i] + ox, y = f->y[i] + oy;
    if (x < b[0]) b[0] = x;
    if (x > b[1]) b[1] = x;
    if (y < b[2]) b[2] = y;
    if (y > b[3]) b[3] = y;
  }
}

static plot_window map_window(const post_run *run) {
  double b[4] = {INFINITY, -INFINITY, INFINITY, -INFINITY};
  bbox_add(&run->initial, run->meta.origin[0], run->meta.origin[1], b);
  bbox_add(&run->state, run->meta.origin[0], run->meta.origin[1], b);
  return plot_map_window(&run->grid, b);
}

/* The deposit's thickness at a grid cell (plot_write_map's value). */
static double thickness_at(const void *ctx, int col, int row) {
  const lsph_grid *t = ctx;
  return t->z[(size_t)row * t->nx + col];
}

/* 3D: the deposit over a hillshade, the deposit outline and the release's
 * footprint (the initial mass: the run file keeps no release polygon),
 * with the figures, the CRS, a scale bar and a north arrow. */
static int deposit_map(const post_run *run, const post_deposit *d, const post_outline *o,
                       const lsph_report *r, const char *dir, lsph_plot_fn plot,
                       void *ctx, post_products *p, lsph_error *e) {
  const lsph_grid *g = &run->grid;
  const double ox = run->meta.origin[0], oy = run->meta.origin[1];
  plot_window w = map_window(run);
  double *shade = plot_hillshade(g, e);
  if (!shade) return e ? e->code : LSPH_EDATA;
  const char *t_map, *t_outline, *t_release;
  int st = plot_write_map(g, shade, &w, thickness_at, &d->thickness, "thickness_m (NaN: none)",
                          dir, "deposit_map.tsv", p, &t_map, e);
  free(shade);
  if (st) return st;
  if ((st = plot_write_rings(&o->polygons, ox, oy, "deposit outline", dir, "outline.tsv", p,
                        &t_outline, e)))
    return st;
  /* the release: the alpha shape of the initial mass's particles */
  const lsph_fluid *f0 = &run->initial;
  lsph_polygons rel = {0};
  double rel_area = 0.0;
  st = lsph_cgal_alpha_outline(f0->x, f0->y, f0->n, r->alpha_radius_m, &rel, &rel_area, e);
  if (!st)
    st = plot_write_rings(&rel, ox, oy, "release footprint: the initial mass", dir,
                     "release.tsv", p, &t_release, e);
  lsph_polygons_free(&rel);
  if (st) return st;

  char a1[64], a2[64], a3[64], a4[64], a5[64], buf[512];
  plot_vars v = {0};
  plot_var_table(&v, "map", "deposit_map.tsv", t_map);
  plot_var_table(&v, "outline", "outline.tsv", t_outline);
  plot_var_table(&v, "release", "release.tsv", t_release);
  post_plot_title_text(run, "Deposit", buf, sizeof buf);
  plot_var_str(&v, "title_text", "%s", buf);
  plot_var_str(&v, "figures_text",
          "deposit area %s m² (grid cells ≥ %.3g m thick) · outline area %s m² (alpha "
          "shape) · volume %s m³ (of %s m³ released)",
          post_plot_human(a1, sizeof a1, r->deposit_area_m2), r->min_thickness_m,
          post_plot_human(a2, sizeof a2, r->outline_area_m2), post_plot_human(a3, sizeof a3, r->deposit_volume_m3),
          post_plot_human(a4, sizeof a4, r->source_volume_m3));
  plot_var_str(&v, "outline_key", "deposit outline (alpha shape): %s m², the particles on cells ≥ %.3g m",
          post_plot_human(a5, sizeof a5, r->outline_area_m2), r->min_thickness_m);
  plot_var_str(&v, "release_key", "release: footprint of the initial mass (t = 0), %s m²",
          post_plot_human(a1, sizeof a1, rel_area));
  plot_var_str(&v, "shade_key", "terrain: hillshade of the DEM (white: none in the run file)");
  plot_var_str(&v, "note1_text",
          "Thickness: each particle's volume spread over a %.3g m square, binned on the "
          "DEM's %.3g m cells. Volume: the particles on the cells ≥ %.3g m; %s m³ more "
          "lie on thinner cells.",
          r->spacing_m, g->gt[1], r->min_thickness_m,
          post_plot_human(a5, sizeof a5, r->state_volume_m3 - r->deposit_volume_m3));
  plot_var_str(&v, "note2_text",
          "Outline: alpha shape (radius %.3g m) of the particles on cells ≥ %.3g m thick "
          "(--min-thickness); it runs through particle centres.",
          r->alpha_radius_m, r->min_thickness_m);
  plot_var_str(&v, "note3_text",
          "Release: alpha shape of the particles at t = 0 (the run file keeps no release "
          "polygon). Hillshade of the DEM: GDAL, sun from the NW at 45°.");
  double xmin = g->gt[0] + w.c0 * g->gt[1], xmax = g->gt[0] + (w.c1 + 1) * g->gt[1];
  double ymax = g->gt[3] + w.r0 * g->gt[5], ymin = g->gt[3] + (w.r1 + 1) * g->gt[5];
  plot_map_frame(&v, run->meta.crs_wkt, xmin, xmax, ymin, ymax);
  st = plot_picture(dir, "deposit", "deposit.gp", &v, plot, ctx, p, e);
  plot_vars_free(&v);
  return st;
}

/* 2D: terrain and deposit surface along the profile. */
static int deposit_profile(const post_run *run, const post_deposit *d, const lsph_report *r,
                           const char *dir, lsph_plot_fn plot, void *ctx, post_products *p,
                           lsph_error *e) {
  FILE *out;
  const char *tmp;
  int st = plot_open_table(dir, "deposit_profile.tsv", p, &tmp, &out, e);
  if (st) return st;
  fprintf(out, "# s_m\tterrain_z_m\tdeposit_top_z_m (NaN: none)\tthickness_m\n");
  for (size_t i = 0; i < run->nprofile; i++) {
    double t = d->thickness.z[i];
    fprintf(out, "%.9g\t%.9g\t%.9g\t%.9g\n", run->prof_s[i], run->prof_z[i],
            t > 0.0 ? run->prof_z[i] + t : NAN, t);
  }
  if ((st = plot_close_table(out, tmp, e))) return st;
  char a1[64], a2[64], a3[64], buf[512];
  plot_vars v = {0};
  plot_var_table(&v, "profile", "deposit_profile.tsv", tmp);
  post_plot_title_text(run, "Deposit", buf, sizeof buf);
  plot_var_str(&v, "title_text", "%s", buf);
  plot_var_str(&v, "figures_text",
          "deposit length %s m (profile bins ≥ %.3g m thick) · volume %s m² per metre of "
          "width (of %s m² released)",
          post_plot_human(a1, sizeof a1, r->deposit_area_m2), r->min_thickness_m,
          post_plot_human(a2, sizeof a2, r->deposit_volume_m3), post_plot_human(a3, sizeof a3, r->source_volume_m3));
  st = plot_picture(dir, "deposit", "profile.gp", &v, plot, ctx, p, e);
  plot_vars_free(&v);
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
  if ((st = plot_join(spath, sizeof spath, dir, "series.tsv", e)) ||
      (st = post_write_series_table(run, spath, p, &t_series, e)))
    return st;
  post_plot_stop_text(run, buf, sizeof buf);
  if (run->front || run->rear) {
    plot_vars v = {0};
    plot_var_table(&v, "series", "series.tsv", t_series);
    plot_var_num(&v, "has_front", run->front != NULL);
    plot_var_num(&v, "has_rear", run->rear != NULL);
    snprintf(title, sizeof title, "Front and rear of the mass; the run: %s", buf);
    plot_var_str(&v, "title_text", "%s", title);
    char dirtext[256];
    post_plot_travel_text(run, dirtext, sizeof dirtext);
    plot_var_str(&v, "travel_text", "Travel and speed are measured %s:", dirtext);
    plot_var_str(&v, "travel_note",
            "the downhill direction under the mass at the start, kept fixed (docs/solver.md)");
    plot_var_str(&v, "travel_label", "travel since t = 0 (m)");
    plot_var_str(&v, "front_key", "front: the particle farthest along the direction");
    plot_var_str(&v, "rear_key",
            "rear: the particle least far along it (below 0: behind, i.e. upslope "
            "of, where the rear began)");
    plot_var_str(&v, "speed_label", "speed along the direction (m/s)");
    plot_var_str(&v, "front_speed_key", "front: mean of the particles within dp of it");
    plot_var_str(&v, "rear_speed_key", "rear: mean of the particles within dp of it (below 0: moving back)");
    st = plot_picture(dir, "motion", "motion.gp", &v, plot, ctx, p, e);
    plot_vars_free(&v);
    if (st) return st;
  }
  if (run->ke) {
    plot_vars v = {0};
    plot_var_table(&v, "series", "series.tsv", t_series);
    plot_var_num(&v, "has_speed", run->max_speed != NULL);
    snprintf(title, sizeof title, "Kinetic energy of the mass; the run: %s", buf);
    plot_var_str(&v, "title_text", "%s", title);
    st = plot_picture(dir, "energy", "energy.gp", &v, plot, ctx, p, e);
    plot_vars_free(&v);
    if (st) return st;
  }
  return LSPH_OK;
}
