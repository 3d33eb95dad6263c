/* post: read a run, measure its deposit and motion, write the products. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lsph/gis_write.h"
#include "post_internal.h"

void lsph_post_options_init(lsph_post_options *o) {
  memset(o, 0, sizeof *o);
  o->at_time = NAN;
}

static double total_mass(const lsph_fluid *f) {
  double m = 0.0;
  for (size_t i = 0; i < f->n; i++) m += f->m[i];
  return m;
}

static double total_volume(const lsph_fluid *f) {
  double v = 0.0;
  for (size_t i = 0; i < f->n; i++) v += f->m[i] / f->rho[i];
  return v;
}

static int check_state(const post_run *run, lsph_error *e) {
  const lsph_fluid *s = &run->state;
  if (s->n == 0)
    return lsph_fail(e, LSPH_EDATA, "%s: %s holds no particles", lsph_file_name(run->file),
                     run->state_name);
  for (size_t i = 0; i < s->n; i++)
    if (!isfinite(s->x[i]) || !isfinite(s->y[i]) || !isfinite(s->z[i]) ||
        !(s->rho[i] > 0.0) || !(s->m[i] >= 0.0))
      return lsph_fail(e, LSPH_EDATA,
                       "%s: %s: particle %zu has a non-finite position or a bad "
                       "density or mass",
                       lsph_file_name(run->file), run->state_name, i);
  return LSPH_OK;
}

/* A scene without /terrain (lsph-case's validation scenes): what needs no
 * grid, i.e. the series figures, volumes and masses, and the series table;
 * the run-out, deposit and outline figures are NaN, and the products that
 * need a grid are refused. */
static int post_run_without_terrain(post_run *run, const lsph_post_options *o,
                                    lsph_report *r, const lsph_log *lg, lsph_error *e) {
  const char *name = lsph_file_name(run->file);
  if (o->rasters_dir || o->outline_path || o->observed_path || o->plots_dir)
    return lsph_fail(e, LSPH_EDATA,
                     "%s: has no /terrain (a scene of lsph-case?): --rasters, --outline, "
                     "--observed and --plots need one; --series works", name);
  lsph_logf(lg, LSPH_LOG_INFO,
            "%s: no /terrain: series figures, volumes and masses only (run-out, deposit "
            "and outline need a terrain)", name);
  const double nan = NAN;
  r->dim = run->meta.dim;
  snprintf(r->state, sizeof r->state, "%s", run->state_name);
  r->state_time_s = run->state_time;
  r->particles = run->state.n;
  r->spacing_m = run->meta.spacing;
  r->min_thickness_m = r->alpha_radius_m = nan;
  for (int k = 0; k < 3; k++) r->crown[k] = r->toe[k] = nan;
  r->runout_m = r->fall_height_m = r->h_over_l = r->fahrboeschung_deg = nan;
  r->com_travel_m = r->com_drop_m = r->com_angle_deg = nan;
  r->deposit_area_m2 = r->outline_area_m2 = nan;
  r->deposit_volume_m3 = r->deposit_volume_grid_m3 = r->thin_volume_m3 = nan;
  r->off_grid_volume_m3 = r->max_thickness_m = nan;
  r->state_volume_m3 = total_volume(&run->state);
  r->source_volume_m3 = total_volume(&run->initial);
  r->described_volume_m3 = run->described_volume;
  r->mass_initial_kg = total_mass(&run->initial);
  r->mass_final_kg = total_mass(&run->state);
  r->mass_balance = r->mass_initial_kg > 0.0
                        ? (r->mass_final_kg - r->mass_initial_kg) / r->mass_initial_kg
                        : nan;
  post_series(run, o->rest_fraction > 0.0 ? o->rest_fraction : 0.01, r);
  if (!o->series_path) return LSPH_OK;
  if (run->nseries < 1)
    return lsph_fail(e, LSPH_EDATA, "%s: has no /run/series for --series", name);
  post_products products;
  memset(&products, 0, sizeof products);
  const char *tmp;
  int st = post_write_series_table(run, o->series_path, &products, &tmp, e);
  if (!st) st = post_products_commit(&products, e);
  if (st) {
    post_products_name_finals(&products, e);
    post_products_abort(&products);
  }
  post_products_free(&products);
  return st;
}

int lsph_post_run(const char *input, const lsph_post_options *o, lsph_report *r,
                  const lsph_log *lg, lsph_error *e) {
  memset(r, 0, sizeof *r);
  if (o->outline_path && !lsph_gis_vector_driver(o->outline_path))
    return lsph_fail(e, LSPH_EUSAGE,
                     "%s: unknown outline format (use .geojson, .json or .gpkg)",
                     o->outline_path);
  if (o->plots_dir && !o->plot)
    return lsph_fail(e, LSPH_EUSAGE, "%s: --plots needs a plotter (lsph_post_options.plot)",
                     o->plots_dir);
  post_run run;
  int st = post_run_read(input, o->at_time, &run, lg, e);
  if (st) return st;
  if ((st = check_state(&run, e))) {
    post_run_free(&run);
    return st;
  }
  if (!run.has_terrain) {
    st = post_run_without_terrain(&run, o, r, lg, e);
    post_run_free(&run);
    return st;
  }
  const double dp = run.meta.spacing;
  r->dim = run.meta.dim;
  snprintf(r->state, sizeof r->state, "%s", run.state_name);
  r->state_time_s = run.state_time;
  r->particles = run.state.n;
  r->spacing_m = dp;
  r->min_thickness_m = o->min_thickness > 0.0 ? o->min_thickness : 0.5 * dp;
  r->alpha_radius_m = o->alpha_radius > 0.0 ? o->alpha_radius : 2.0 * dp;
  double rest = o->rest_fraction > 0.0 ? o->rest_fraction : 0.01;

  post_deposit dep;
  post_outline outline;
  post_products products;
  memset(&outline, 0, sizeof outline);
  memset(&products, 0, sizeof products);
  if ((st = post_deposit_compute(&run, r->min_thickness_m, &dep, e))) {
    post_run_free(&run);
    return st;
  }
  lsph_progress(lg, 0.2, "deposit");
  r->deposit_particles = dep.nparticles;
  r->deposit_area_m2 = dep.area;
  r->deposit_volume_m3 = dep.volume_particles;
  r->deposit_volume_grid_m3 = dep.volume_grid;
  r->state_volume_m3 = dep.volume_state;
  r->thin_volume_m3 = dep.volume_thin;
  r->off_grid_volume_m3 = dep.volume_off_grid;
  r->max_thickness_m = dep.max_thickness;
  r->source_volume_m3 = total_volume(&run.initial);
  r->described_volume_m3 = run.described_volume;
  r->mass_initial_kg = total_mass(&run.initial);
  r->mass_final_kg = total_mass(&run.state);
  r->mass_balance = r->mass_initial_kg > 0.0
                        ? (r->mass_final_kg - r->mass_initial_kg) / r->mass_initial_kg
                        : NAN;
  if (dep.volume_off_grid > 1e-9 * dep.volume_state)
    lsph_logf(lg, LSPH_LOG_WARN,
              "%s: %.6g %s (%.3g%%) of the deposit volume lies off the terrain grid",
              lsph_file_name(run.file), dep.volume_off_grid,
              run.meta.dim == 3 ? "m^3" : "m^2", 100.0 * dep.volume_off_grid / dep.volume_state);
  if (dep.ncells == 0)
    lsph_logf(lg, LSPH_LOG_WARN,
              "%s: no cell holds %g m of deposit or more: no run-out (lower "
              "--min-thickness?)",
              lsph_file_name(run.file), r->min_thickness_m);

  post_runout(&run, &dep, r);
  post_series(&run, rest, r);
  lsph_progress(lg, 0.4, "outline");
  if ((st = post_outline_compute(&run, &dep, r->alpha_radius_m, &outline, e))) goto done;
  r->outline_area_m2 = outline.area;
  r->outline_polygons = run.meta.dim == 3 ? outline.polygons.n : outline.nparts;
  if (o->observed_path && (st = post_score(&run, &dep, o->observed_path, r, e))) goto done;

  lsph_progress(lg, 0.6, "products");
  if (o->rasters_dir && (st = post_write_rasters(&run, &dep, o->rasters_dir, &products, e)))
    goto done;
  r->rasters_written = o->rasters_dir != NULL;
  if (o->outline_path &&
      (st = post_write_outline(&run, &dep, &outline, r, o->outline_path, &products, e)))
    goto done;
  r->outline_written = o->outline_path != NULL;
  if (o->series_path) {
    const char *tmp;
    if (run.nseries < 1)
      st = lsph_fail(e, LSPH_EDATA, "%s: has no /run/series for --series",
                     lsph_file_name(run.file));
    else
      st = post_write_series_table(&run, o->series_path, &products, &tmp, e);
    if (st) goto done;
  }
  lsph_progress(lg, 0.7, "plots");
  if (o->plots_dir && (st = post_write_plots(&run, &dep, &outline, r, o->plots_dir,
                                             o->plot, o->plot_ctx, &products, lg, e)))
    goto done;
  r->plots_written = o->plots_dir != NULL;
  st = post_products_commit(&products, e);
  lsph_progress(lg, 1.0, "done");
done:
  if (st) {
    post_products_name_finals(&products, e);
    post_products_abort(&products);
    r->rasters_written = r->outline_written = r->plots_written = 0;
  }
  post_products_free(&products);
  post_outline_free(&outline);
  post_deposit_free(&dep);
  post_run_free(&run);
  return st;
}
