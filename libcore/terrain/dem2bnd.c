/* The terrain stage: read the DEM (reprojected to a metric CRS, cropped to
 * the window and the clip polygon), lay the boundary particles over it (3D)
 * or along a profile (2D), and write the pipeline file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/grid_io.h"
#include "lsph/pipefile.h"
#include "lsph/reach.h"
#include "lsph/terrain.h"
#include "lsph/vectors.h"

/* Lowest elevation of the cells in the region (NaN when none). */
static double region_min_z(const lsph_grid *g, const lsph_terrain_options *o,
                           size_t *valid) {
  double zmin = INFINITY;
  size_t nv = 0;
#pragma omp parallel for reduction(min : zmin) reduction(+ : nv) schedule(dynamic, 16)
  for (int r = 0; r < g->ny; r++)
    for (int c = 0; c < g->nx; c++) {
      double z = lsph_grid_at(g, c, r);
      if (isnan(z)) continue;
      double x = g->gt[0] + (c + 0.5) * g->gt[1], y = g->gt[3] + (r + 0.5) * g->gt[5];
      if (!lsph_terrain_in_region(o, x, y)) continue;
      nv++;
      if (z < zmin) zmin = z;
    }
  *valid = nv;
  return nv ? zmin : NAN;
}

static int write_profile(lsph_file *f, const lsph_profile *p, lsph_error *e) {
  size_t n = p->n;
  int rc;
  if ((rc = lsph_file_write_array(f, "/terrain/profile/s", LSPH_F64, 1, &n, p->s,
                                  "m", "distance along the profile in plan (the particles' x)", e)) ||
      (rc = lsph_file_write_array(f, "/terrain/profile/z", LSPH_F64, 1, &n, p->z,
                                  "m", "elevation (NaN: no data)", e)) ||
      (rc = lsph_file_write_array(f, "/terrain/profile/x", LSPH_F64, 1, &n, p->x,
                                  "m", "CRS easting of each sample", e)) ||
      (rc = lsph_file_write_array(f, "/terrain/profile/y", LSPH_F64, 1, &n, p->y,
                                  "m", "CRS northing of each sample", e)))
    return rc;
  return LSPH_OK;
}

/* The DEM's cells against the spacing (docs/dem2bnd.md, "Limits and
 * refusals"): a warning, not a refusal, since both still give a boundary.
 *  - cells coarser than LSPH_CELL_COARSE spacings: the terrain between
 *    cell centres is a bilinear patch, so most particles sample no relief of
 *    their own; the boundary costs (cell/dp)^2 particles a cell for nothing
 *    the DEM holds;
 *  - cells finer than 1/LSPH_CELL_FINE of the spacing: the boundary samples
 *    the surface only every dp, so relief narrower than dp (gully floors,
 *    spikes, pits) lies between its particles; the terrain hold then keeps
 *    the flow out of it (docs/solver.md), often where the DEM is rough. */
#define LSPH_CELL_COARSE 8.0
#define LSPH_CELL_FINE 4.0
static void warn_cell_ratio(const char *dem_name, double cell, double dp, const lsph_log *lg) {
  if (!(cell > 0) || !(dp > 0)) return;
  if (cell > LSPH_CELL_COARSE * dp)
    lsph_logf(lg, LSPH_LOG_WARN,
              "%s: cells of %g m are %.3g times the spacing %g m (more than %g): the "
              "terrain has no relief below %g m, so a spacing near %g m gives the same "
              "terrain with %.3g times fewer particles",
              dem_name, cell, cell / dp, dp, LSPH_CELL_COARSE, cell, 0.5 * cell,
              0.25 * (cell / dp) * (cell / dp));
  else if (cell * LSPH_CELL_FINE < dp)
    lsph_logf(lg, LSPH_LOG_WARN,
              "%s: cells of %g m are 1/%.3g of the spacing %g m (finer than 1/%g): relief "
              "narrower than the spacing lies between the boundary particles (the terrain "
              "hold keeps the flow above it); average the DEM onto cells of about %g m "
              "(gdalwarp -tr %g %g -r average) for a boundary of the same surface, or use "
              "a finer spacing",
              dem_name, cell, dp / cell, dp, LSPH_CELL_FINE, 0.5 * dp, 0.5 * dp, 0.5 * dp);
}

/* Keep only the cells within the release's energy-line reach (and a rim of
 * four spacings), then crop the grid to them. */
static int apply_reach(const lsph_dem2bnd_options *o, lsph_grid *g,
                       const lsph_terrain_options *to, lsph_polygons *release,
                       lsph_reach_info *info, const lsph_log *lg, lsph_error *e) {
  int rc = lsph_polygons_read(o->reach, g->crs_wkt, NULL, release, e);
  if (rc) return rc;
  double margin = o->reach_margin > 0 ? o->reach_margin : LSPH_REACH_DEFAULT_MARGIN;
  double cell = fmin(fabs(g->gt[1]), fabs(g->gt[5]));
  if ((rc = lsph_reach_mask(g, release, o->reach_thickness, margin,
                            fmax(4.0 * to->spacing, 2.0 * cell), info, e))) {
    char why[sizeof e->msg];
    snprintf(why, sizeof why, "%s", e->msg);
    return lsph_fail(e, rc, "%s: %s", o->reach, why);
  }
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (int r = 0; r < g->ny; r++)
    for (int c = 0; c < g->nx; c++) {
      if (isnan(lsph_grid_at(g, c, r))) continue;
      double x = g->gt[0] + (c + 0.5) * g->gt[1], y = g->gt[3] + (r + 0.5) * g->gt[5];
      lo[0] = fmin(lo[0], x), hi[0] = fmax(hi[0], x);
      lo[1] = fmin(lo[1], y), hi[1] = fmax(hi[1], y);
    }
  double rect[4] = {lo[0] - 2 * cell, lo[1] - 2 * cell, hi[0] + 2 * cell, hi[1] + 2 * cell};
  lsph_grid cropped;
  if (lsph_grid_crop(g, rect, &cropped, e) == LSPH_OK) {
    lsph_grid_free(g);
    *g = cropped;
  }
  lsph_logf(lg, LSPH_LOG_INFO,
            "reach: %.0f m^3 released, H/L %.3f (Scheidegger 1973), energy line at "
            "%.3f (margin %g) from z = %.1f m: %zu of %zu cells kept, up to %.0f m "
            "from the release",
            info->volume, info->ratio, info->slope, margin, info->z_top, info->kept,
            info->cells, info->max_distance);
  return LSPH_OK;
}

int lsph_dem2bnd(const lsph_dem2bnd_options *o, const lsph_log *lg,
                 lsph_error *e) {
  if (!(o->spacing > 0.0) || !isfinite(o->spacing))
    return lsph_fail(e, LSPH_EUSAGE, "spacing: must be a positive length, not %g",
                     o->spacing);
  if (o->layers < 1 || o->layers > 255)
    return lsph_fail(e, LSPH_EUSAGE, "layers: must be 1..255, not %d", o->layers);
  if (o->profile && o->profile_vertices < 2)
    return lsph_fail(e, LSPH_EUSAGE, "profile: need at least two vertices");
  if (o->reach && o->profile)
    return lsph_fail(e, LSPH_EUSAGE, "reach: applies to a 3D terrain, not a profile");

  int rc = LSPH_OK;
  lsph_dem dem;
  lsph_polygons clip, release;
  lsph_reach_info reach;
  lsph_boundary b;
  lsph_grid cut; /* the clipped or reach-cut copy of the DEM */
  lsph_profile prof;
  lsph_file *file = NULL;
  double *pv = NULL;
  memset(&dem, 0, sizeof dem);
  memset(&clip, 0, sizeof clip);
  memset(&release, 0, sizeof release);
  memset(&reach, 0, sizeof reach);
  memset(&b, 0, sizeof b);
  memset(&cut, 0, sizeof cut);
  memset(&prof, 0, sizeof prof);
  lsph_meta meta;
  memset(&meta, 0, sizeof meta);

  lsph_dem_request rq = {o->s_srs, o->t_srs, o->has_window,
                         {o->window[0], o->window[1], o->window[2], o->window[3]}};
  if ((rc = lsph_dem_read(o->dem, &rq, &dem, lg, e))) goto done;
  const char *dem_name = strcmp(o->dem, "-") ? o->dem : "stdin";
  /* the DEM as read (after the window) stays whole: the boundary rows are
     laid in its frame, so that the clip and the reach, which cut the grid
     the particles are placed on, leave the particles where they have
     terrain as they were (lsph_terrain_options.frame_grid) */
  const lsph_grid *whole = &dem.grid;
  lsph_grid *g = &dem.grid;
  double cell = fmin(fabs(g->gt[1]), fabs(g->gt[5]));

  /* the clip polygon, in the grid's CRS; the grid cropped to it */
  if (o->clip) {
    if ((rc = lsph_polygons_read(o->clip, g->crs_wkt, NULL, &clip, e))) goto done;
    double cb[4];
    lsph_polygons_bounds(&clip, cb);
    double rect[4] = {cb[0] - 2 * cell, cb[1] - 2 * cell, cb[2] + 2 * cell,
                      cb[3] + 2 * cell};
    lsph_error ce;
    if (lsph_grid_crop(whole, rect, &cut, &ce)) {
      rc = lsph_fail(e, LSPH_EDATA, "%s: the polygon lies outside the DEM",
                     o->clip);
      goto done;
    }
    g = &cut;
  }

  lsph_terrain_options to;
  memset(&to, 0, sizeof to);
  to.spacing = o->spacing;
  to.layers = o->layers;
  to.friction = !o->free_slip;
  to.footprint = &dem.footprint;
  to.clip = o->clip ? &clip : NULL;
  to.max_bytes = o->max_bytes;
  to.frame_grid = whole;

  int dim = o->profile ? 2 : 3;
  size_t nodata = 0;
  if (dim == 3) {
    nodata = lsph_grid_count_nodata(g, &to);
    if (o->reach && g == whole) { /* the reach cuts a copy */
      double all[4] = {whole->gt[0], whole->gt[3] + whole->ny * whole->gt[5],
                       whole->gt[0] + whole->nx * whole->gt[1], whole->gt[3]};
      if ((rc = lsph_grid_crop(whole, all, &cut, e))) goto done;
      g = &cut;
    }
    if (o->reach && (rc = apply_reach(o, g, &to, &release, &reach, lg, e))) goto done;
    size_t valid = 0;
    double zmin = region_min_z(g, &to, &valid);
    if (valid == 0) {
      rc = lsph_fail(e, LSPH_EDATA, "%s: no cell with data inside %s", o->clip ? o->clip : dem_name,
                     o->clip ? "the polygon" : "the window");
      goto done;
    }
    if (nodata)
      lsph_logf(lg, LSPH_LOG_WARN, "%s: %zu cell%s without data in the %s: no "
                "particles there", dem_name, nodata, nodata > 1 ? "s" : "",
                o->clip ? "clip polygon" : o->has_window ? "window" : "DEM");
    double rb[4], cb[4];
    lsph_polygons_bounds(&dem.footprint, rb);
    if (o->clip) {
      lsph_polygons_bounds(&clip, cb);
      rb[0] = fmax(rb[0], cb[0]);
      rb[1] = fmax(rb[1], cb[1]);
      rb[2] = fmin(rb[2], cb[2]);
      rb[3] = fmin(rb[3], cb[3]);
    }
    to.origin[0] = floor(0.5 * (rb[0] + rb[2]));
    to.origin[1] = floor(0.5 * (rb[1] + rb[3]));
    to.origin[2] = floor(zmin);
    if ((rc = lsph_boundary_from_grid(g, &to, &b, lg, e))) {
      /* name the DEM rather than "terrain" */
      if (e && !strncmp(e->msg, "terrain: ", 9)) {
        char why[sizeof e->msg];
        snprintf(why, sizeof why, "%s", e->msg + 9);
        lsph_fail(e, rc, "%s: %s", dem_name, why);
      }
      goto done;
    }
  } else {
    size_t nv = o->profile_vertices;
    pv = malloc(2 * nv * sizeof *pv);
    if (!pv) {
      rc = lsph_fail(e, LSPH_ENOMEM, "profile: out of memory");
      goto done;
    }
    double *vx = pv, *vy = pv + nv;
    for (size_t i = 0; i < nv; i++) {
      vx[i] = o->profile[2 * i];
      vy[i] = o->profile[2 * i + 1];
    }
    if ((rc = lsph_profile_sample(g, vx, vy, nv, 0.5 * cell, &prof, e))) goto done;
    double zmin = INFINITY;
    for (size_t i = 0; i < prof.n; i++) {
      if (isnan(prof.z[i])) nodata++;
      else if (prof.z[i] < zmin) zmin = prof.z[i];
    }
    if (!isfinite(zmin)) {
      rc = lsph_fail(e, LSPH_EDATA, "profile: the line crosses no terrain with "
                     "data in %s", dem_name);
      goto done;
    }
    if (nodata)
      lsph_logf(lg, LSPH_LOG_WARN, "%s: %zu of %zu profile samples without "
                "data: no particles there", dem_name, nodata, prof.n);
    to.origin[0] = vx[0];
    to.origin[1] = vy[0];
    to.origin[2] = floor(zmin);
    if ((rc = lsph_boundary_from_profile(g, vx, vy, nv, &to, &b, lg, e))) goto done;
  }

  /* the file */
  meta.dim = dim;
  meta.crs_wkt = g->crs_wkt;
  memcpy(meta.origin, to.origin, sizeof meta.origin);
  meta.spacing = o->spacing;
  if ((rc = lsph_file_new(&meta, &file, e))) goto done;
  if ((rc = lsph_file_write_boundary(file, &b, e))) goto done;
  if (dim == 3)
    rc = lsph_file_write_grid(file, "/terrain/elevation", g, "m",
                              "the DEM as used: metric CRS, cropped to the "
                              "window and clip (NaN: no data)", e);
  else
    rc = write_profile(file, &prof, e);
  if (rc) goto done;
  if ((rc = lsph_file_set_attr_str(file, "/terrain", "source", dem_name, e)) ||
      (rc = lsph_file_set_attr_f64(file, "/terrain", "cell_size", 1, &cell, e)) ||
      (rc = lsph_file_set_attr_i64(file, "/terrain", "nodata_cells", (int64_t)nodata, e)) ||
      (rc = lsph_file_set_attr_str(file, "/terrain", "source_crs_wkt",
                                   dem.source_wkt ? dem.source_wkt : "", e)) ||
      (rc = lsph_file_set_attr_i64(file, "/terrain", "layers", o->layers, e)) ||
      (rc = lsph_file_set_attr_str(file, "/terrain", "layer_offset",
                                   "layer k at (k + 1/2) spacing below the surface along the normal", e)))
    goto done;
  if (o->clip && (rc = lsph_file_set_attr_str(file, "/terrain", "clip", o->clip, e)))
    goto done;
  if (o->reach) {
    double v[4] = {reach.ratio, reach.slope, reach.z_top, reach.max_distance};
    if ((rc = lsph_file_set_attr_str(file, "/terrain", "reach_release", o->reach, e)) ||
        (rc = lsph_file_set_attr_f64(file, "/terrain", "reach", 4, v, e)) ||
        (rc = lsph_file_set_attr_str(file, "/terrain", "reach_fields",
                                     "Scheidegger H/L, energy-line slope used, its apex z (m), "
                                     "farthest plan distance kept (m)", e)))
      goto done;
  }
  if (o->has_window &&
      (rc = lsph_file_set_attr_f64(file, "/terrain", "window", 4, o->window, e)))
    goto done;
  if (o->argv && (rc = lsph_file_append_history(file, "dem2bnd", o->argc, o->argv, e)))
    goto done;
  rc = lsph_file_save(file, o->output, e);
  /* after every refusal, so that a refused input gets one line */
  if (!rc) warn_cell_ratio(dem_name, fmax(fabs(whole->gt[1]), fabs(whole->gt[5])), o->spacing, lg);

done:
  if (file) lsph_file_close(file);
  free(pv);
  lsph_profile_free(&prof);
  lsph_boundary_free(&b);
  lsph_polygons_free(&clip);
  lsph_polygons_free(&release);
  lsph_grid_free(&cut);
  lsph_dem_free(&dem);
  return rc;
}
