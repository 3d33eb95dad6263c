/* What every picture of the report wing shares (picture.c): a picture's
 * variables (plot_vars: the NAME_vars.gp file and the plotter's job), its
 * tables written through the products' temporary names, the hand-off to
 * the caller's plotter, and the map pieces (a hillshade, a map window's
 * scale bar, north arrow and CRS). Not installed. */
#ifndef LSPH_REPORT_PICTURE_H
#define LSPH_REPORT_PICTURE_H

#include <stdio.h>

#include "lsph/grid.h"
#include "lsph/text.h"
#include "post_internal.h"

/* A picture's variables: the file's statements (tables by their names in
 * DIR) and the job's (the same tables by their temporary names). */
typedef struct plot_vars {
  lsph_text file, job;
} plot_vars;

void plot_vars_free(plot_vars *v);
/* NAME = 'formatted text' (a gnuplot string). */
void plot_var_str(plot_vars *v, const char *name, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* NAME = x (0 when not finite). */
void plot_var_num(plot_vars *v, const char *name, double x);
/* NAME = 'base' in the file, 'tmp' in the job. */
void plot_var_table(plot_vars *v, const char *name, const char *base, const char *tmp);

/* dir/name into buf. */
int plot_join(char *buf, size_t len, const char *dir, const char *name, lsph_error *e);
/* Open table dir/name for writing, through p's temporary name *tmp. */
int plot_open_table(const char *dir, const char *name, post_products *p, const char **tmp,
                    FILE **out, lsph_error *e);
int plot_close_table(FILE *out, const char *tmp, lsph_error *e);

/* Write the variables file NAME_vars.gp into dir and hand NAME.png to the
 * plotter (script: the file of scripts/plots/ that draws it). */
int plot_picture(const char *dir, const char *name, const char *script, plot_vars *v,
                 lsph_plot_fn plot, void *ctx, post_products *p, lsph_error *e);

/* Polygon rings as a table dir/name: x + ox, y + oy (CRS coordinates),
 * closed, a blank line between rings; one NaN row when there is none, so
 * that the plot has a file. what: the table's header words. */
int plot_write_rings(const lsph_polygons *pl, double ox, double oy, const char *what,
                     const char *dir, const char *name, post_products *p, const char **tmp,
                     lsph_error *e);

/* A map's window in a grid's cells (inclusive). */
typedef struct plot_window {
  int c0, c1, r0, r1;
} plot_window;

/* The window of grid g around the box b = {xmin, xmax, ymin, ymax} (CRS
 * coordinates), with a margin of a sixth of its larger side (at least 3
 * cells), clipped to the grid; an empty box, or one off the grid: the whole
 * grid. */
plot_window plot_map_window(const lsph_grid *g, const double b[4]);

/* A map's table dir/name: x, y, hillshade, value over the window's cells,
 * k x k of them a row when a side passes 500 cells (the largest value of
 * the block, the hillshade of its middle cell; a value of 0 or less is
 * written NaN, drawn empty), a blank line after each grid row. value(ctx,
 * col, row) is a grid cell's value; what names the value's column. */
int plot_write_map(const lsph_grid *g, const double *shade, const plot_window *w,
                   double (*value)(const void *ctx, int col, int row), const void *ctx,
                   const char *what, const char *dir, const char *name, post_products *p,
                   const char **tmp, lsph_error *e);

/* The hillshade of a grid (GDAL's Horn method, sun from the NW at 45
 * degrees), 0..255, NaN where there is no terrain; malloc'd, NULL with e set
 * on failure. */
double *plot_hillshade(const lsph_grid *g, lsph_error *e);

/* A north-up map's frame over [xmin, xmax] x [ymin, ymax] (CRS units) in
 * the CRS wkt: the variables of scripts/plots/map_frame.gp (crs_text; the
 * scale bar's scale_m, scale_x, scale_y, scale_label; north_text and
 * north_note) and png_height, the picture's height for its 1100 pixels of
 * width. */
void plot_map_frame(plot_vars *v, const char *wkt, double xmin, double xmax, double ymin,
                    double ymax);

#endif
