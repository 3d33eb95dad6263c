/* What `post` reports about a run (docs/post.md): run-out and fall height,
 * deposition area and volume, front/rear motion, speed and duration, and the
 * fit to an observed deposit; and the GIS products and plots it writes.
 *
 * Definitions (all horizontal distances in the CRS plane; in 2D along the
 * profile):
 * - crown: the centre of the highest particles of the initial mass (/fluid),
 *   those within 1e-3 dp of the top elevation;
 * - deposit thickness: every particle of the state spreads its volume m/rho
 *   uniformly over a dp x dp footprint (dp in 2D) centred on it, binned onto
 *   the /terrain/elevation grid (the profile samples in 2D);
 * - deposit cells: thickness >= min_thickness (default dp/2, half a layer of
 *   particles); deposit particles: those whose centre lies in a deposit cell;
 * - toe: the deposit particle farthest from the crown; run-out L is that
 *   distance, fall height H = z(crown) - z(toe), Fahrboeschung atan(H/L);
 * - outline: the CGAL alpha shape of the deposit particles' centres with
 *   alpha_radius (default 2 dp); its area runs through particle centres, so
 *   it is smaller than the grid area by about half a particle all round. */
#ifndef LSPH_REPORT_H
#define LSPH_REPORT_H

#include <stddef.h>

#include "lsph/grid.h"
#include "lsph/log.h"
#include "lsph/status.h"
#include "lsph/vectors.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A picture post asks its caller to draw (lsph_post_options.plot): libcore
 * writes the tables and a gnuplot variables file (NAME_vars.gp, beside the
 * PNG: the labels, with the tables' final names, so that a user can redraw
 * from DIR) and runs no program itself; the caller runs `gnuplot -e
 * assignments SCRIPTS/script` (tools/post.c). */
typedef struct lsph_plot_job {
  const char *script;      /* "deposit.gp", "profile.gp", "motion.gp" or "energy.gp" */
  const char *assignments; /* gnuplot statements (';'-separated, one line) that set
                              every variable the script reads, out included */
  const char *output;      /* the PNG to write (a temporary name) */
} lsph_plot_job;

/* Draws one picture; LSPH_OK or a failure set in e. */
typedef int (*lsph_plot_fn)(void *ctx, const lsph_plot_job *job, lsph_error *e);

typedef struct lsph_post_options {
  double at_time;        /* NAN: the final state; else the snapshot (or final
                            state) whose time is nearest */
  double min_thickness;  /* m; <= 0: half the particle spacing */
  double alpha_radius;   /* m; <= 0: twice the particle spacing */
  double rest_fraction;  /* rest when kinetic energy < this x its peak; <= 0: 0.01 */
  const char *rasters_dir;   /* NULL: no rasters */
  const char *outline_path;  /* NULL: no outline; .geojson/.json or .gpkg */
  const char *plots_dir;     /* NULL: no plots; else plot must be set */
  const char *series_path;   /* NULL: none; the time series as a TSV table */
  const char *observed_path; /* NULL: no comparison */
  lsph_plot_fn plot;         /* draws the pictures of plots_dir */
  void *plot_ctx;            /* passed to plot */
} lsph_post_options;

/* Defaults for every option (NaN at_time, no products). */
void lsph_post_options_init(lsph_post_options *o);

/* NaN marks a figure that could not be computed (e.g. no series). */
typedef struct lsph_report {
  int dim;
  char state[32];          /* "final" or "snapshot NNNNNN" */
  double state_time_s;
  size_t particles;
  size_t deposit_particles;
  double spacing_m, min_thickness_m, alpha_radius_m;
  /* run-out */
  double crown[3], toe[3];   /* CRS coordinates */
  double runout_m, fall_height_m, h_over_l, fahrboeschung_deg;
  double com_travel_m, com_drop_m, com_angle_deg; /* centre of mass */
  /* series */
  double front_travel_m, rear_travel_m, max_front_speed_m_s, max_rear_speed_m_s;
  double max_speed_m_s, duration_s, end_time_s;
  char duration_basis[32];  /* "solver-rest", "kinetic-energy", "end-time", "" */
  char run_status[128];
  /* the terrain that holds (NaN: not held): particles put back on the
   * terrain surface, counted once per step, and the steps that needed it */
  double terrain_held, terrain_held_steps;
  /* deposit (2D: area fields hold lengths, volume fields areas) */
  double deposit_area_m2;        /* grid cells >= min_thickness */
  double outline_area_m2;        /* alpha shape */
  size_t outline_polygons;
  double deposit_volume_m3;      /* sum m/rho of deposit particles */
  double deposit_volume_grid_m3; /* thickness x cell area over deposit cells */
  double state_volume_m3;        /* sum m/rho of all particles of the state */
  double thin_volume_m3;         /* grid volume in cells below min_thickness */
  double off_grid_volume_m3;     /* footprint volume that fell off the grid */
  double max_thickness_m;
  double source_volume_m3;       /* sum m/rho of /fluid */
  double described_volume_m3;    /* /source described_volume */
  double mass_initial_kg, mass_final_kg, mass_balance; /* (final-initial)/initial */
  /* observed deposit */
  int observed;
  double csi, hit_area_m2, missed_area_m2, false_area_m2, observed_area_m2;
  double observed_runout_m, runout_difference_m;
  /* products written */
  int rasters_written, outline_written, plots_written;
} lsph_report;

/* Read the run file at input ("-": stdin), compute the report for the chosen
 * state and write the requested products. Products go to temporary names
 * and are renamed only when all of them are complete; a failure leaves none. */
int lsph_post_run(const char *input, const lsph_post_options *o, lsph_report *r,
                  const lsph_log *lg, lsph_error *e);

/* The report as text: one JSON object (json != 0) or `key<TAB>value<TAB>unit`
 * lines. malloc'd; NULL when out of memory. */
char *lsph_report_format(const lsph_report *r, int json);

/* One probability map of an ensemble (lsph-ensemble products --plots,
 * docs/ensembles.md): a probability raster drawn over a hillshade. */
typedef struct lsph_probability_map {
  const lsph_grid *probability; /* 0..1; NaN where no member's grid covers a cell */
  const char *name;             /* NAME.png, NAME_vars.gp, NAME_map.tsv */
  const char *title;            /* the title's first line: what the probability is of */
  const char *figures;          /* its second line: the members counted */
  const char *note;             /* the footnote's first line */
} lsph_probability_map;

/* Draw maps[0..n-1] into dir (which must exist) through plot, each over the
 * hillshade of terrain (an elevation grid in the maps' CRS) with the
 * release polygons (in that CRS; NULL or empty: none drawn), on one window
 * for all: every cell of maps[0] above 0 and the releases, with a margin of
 * a sixth (at least 3 cells), within the terrain. The tables (NAME_map.tsv:
 * x, y, hillshade, probability, NaN where no member reached; release.tsv)
 * and variables files are written beside the PNGs, through temporary names
 * renamed when all are drawn; a failure leaves none of them. */
int lsph_probability_maps_draw(const lsph_probability_map *maps, size_t n,
                               const lsph_grid *terrain, const lsph_polygons *release,
                               const char *dir, lsph_plot_fn plot, void *plot_ctx,
                               lsph_error *e);

#ifdef __cplusplus
}
#endif
#endif
