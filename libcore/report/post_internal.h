/* What the files of the report wing share: the run as read, the deposit
 * binned on the grid, and the products being written. Not installed. */
#ifndef LSPH_POST_INTERNAL_H
#define LSPH_POST_INTERNAL_H

#include <stddef.h>

#include "lsph/grid.h"
#include "lsph/log.h"
#include "lsph/particles.h"
#include "lsph/pipefile.h"
#include "lsph/report.h"
#include "lsph/status.h"
#include "lsph/vectors.h"

/* A run file as post reads it. */
typedef struct post_run {
  lsph_file *file;
  lsph_meta meta;
  int has_terrain;                 /* 0: a scene without /terrain (lsph-case) */
  /* 3D: the terrain grid; 2D: a one-row grid whose columns are bins centred
   * on the profile samples (x = distance along the profile). */
  lsph_grid grid;
  size_t nprofile;                 /* 2D: profile samples */
  double *prof_s, *prof_z, *prof_x, *prof_y;
  lsph_fluid initial;              /* /fluid */
  lsph_fluid state;                /* the chosen state */
  double state_time;
  char state_name[32];
  /* /run/series (NULL where a dataset is absent) */
  size_t nseries;
  double *t, *ke, *max_speed, *front, *rear, *front_speed, *rear_speed;
  char run_status[128];
  double end_time;
  double max_time;        /* /run@max_time: the cap of --until-rest (NaN: none) */
  double rest_fraction;   /* /run@rest_fraction: its rest criterion (NaN: none) */
  double travel_dir[3];   /* /run@travel_direction (NaN: none) */
  double terrain_held[2]; /* /run@terrain_held: particle-steps, steps (NaN: none) */
  double described_volume;
} post_run;

int post_run_read(const char *input, double at_time, post_run *run,
                  const lsph_log *lg, lsph_error *e);
void post_run_free(post_run *run);

/* The deposit of a state on the grid. */
typedef struct post_deposit {
  lsph_grid thickness;      /* m; 0 where nothing lies */
  unsigned char *cell;      /* 1 where thickness >= threshold */
  unsigned char *particle;  /* 1 for particles whose centre is in a deposit cell */
  double threshold;
  double cell_area;         /* m^2 (2D: bin length, m) */
  size_t ncells, nparticles;
  double area, volume_particles, volume_grid, volume_state, volume_thin,
      volume_off_grid, max_thickness;
} post_deposit;

int post_deposit_compute(const post_run *run, double threshold, post_deposit *d,
                         lsph_error *e);
void post_deposit_free(post_deposit *d);
/* Grid cell of CRS point (X, Y) (2D: X = distance along the profile, Y
 * ignored); -1 when off the grid. */
long post_grid_cell(const lsph_grid *g, int dim, double X, double Y);

/* Run-out, centre of mass and series figures into r. */
void post_runout(const post_run *run, const post_deposit *d, lsph_report *r);
void post_series(const post_run *run, double rest_fraction, lsph_report *r);

/* The deposit outline: polygons (3D, local coordinates) or intervals along
 * the profile (2D, as polylines in CRS coordinates). */
typedef struct post_outline {
  lsph_polygons polygons;
  double area;
  size_t nparts;           /* 2D */
  size_t *start;
  double *x, *y;
} post_outline;

int post_outline_compute(const post_run *run, const post_deposit *d,
                         double alpha_radius, post_outline *o, lsph_error *e);
void post_outline_free(post_outline *o);

/* Comparison with an observed deposit polygon (any OGR source). */
int post_score(const post_run *run, const post_deposit *d, const char *path,
               lsph_report *r, lsph_error *e);

/* Products written to temporary names and renamed together at the end. */
typedef struct post_products {
  size_t n, cap;
  char **tmp, **final;
  char *made_dirs[4];
  int nmade;
} post_products;

/* Make sure dir exists (created if missing, remembered for clean-up). */
int post_products_dir(post_products *p, const char *dir, lsph_error *e);
/* Register final path; *tmp gets the temporary name to write to. */
int post_products_add(post_products *p, const char *final, const char **tmp,
                      lsph_error *e);
/* Rename every temporary into place. */
int post_products_commit(post_products *p, lsph_error *e);
/* Name the final paths instead of the temporaries in a message. */
void post_products_name_finals(const post_products *p, lsph_error *e);
/* Remove temporaries (and folders made) after a failure; free. */
void post_products_abort(post_products *p);
void post_products_free(post_products *p);

int post_write_rasters(const post_run *run, const post_deposit *d, const char *dir,
                       post_products *p, lsph_error *e);
int post_write_outline(const post_run *run, const post_deposit *d,
                       const post_outline *o, const lsph_report *r,
                       const char *path, post_products *p, lsph_error *e);
/* The time series as a TSV table (time, kinetic energy, max speed, front and
 * rear travel and speed) at path, through the products' temporary names. */
int post_write_series_table(const post_run *run, const char *path, post_products *p,
                            const char **tmp, lsph_error *e);

/* The words on the pictures (plot_text.c). human: v for a reader (whole
 * numbers with spaced thousands below 1e7, else four significant digits);
 * stop_text: why the run stopped ("at rest at 56 s (...)", "stopped at the
 * 150 s cap, still moving at up to 2.5 m/s", ...); title_text: "WHAT at t =
 * T s, the run's end: <stop_text>" (a snapshot says so); crs_text: "CRS:
 * NAME (EPSG:CODE)"; travel_text: the travel direction as an azimuth. */
const char *post_plot_human(char *buf, size_t len, double v);
void post_plot_stop_text(const post_run *run, char *buf, size_t len);
void post_plot_title_text(const post_run *run, const char *what, char *buf, size_t len);
void post_plot_crs_text(const char *wkt, char *buf, size_t len);
void post_plot_travel_text(const post_run *run, char *buf, size_t len);
/* "grid north (true north 1.7° W of it)" at CRS point (x, y). */
void post_plot_north_text(const char *wkt, double x, double y, char *buf, size_t len);

/* The pictures' tables and variables files under dir, each picture drawn
 * through plot (lsph_plot_job). */
int post_write_plots(const post_run *run, const post_deposit *d,
                     const post_outline *o, const lsph_report *r, const char *dir,
                     lsph_plot_fn plot, void *plot_ctx, post_products *p,
                     const lsph_log *lg, lsph_error *e);

#endif
