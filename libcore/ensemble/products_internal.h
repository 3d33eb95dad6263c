/* What the products' files share (ensemble_products.c reads the members
 * and writes the rasters and tables; ensemble_maps.c draws the maps). Not
 * installed. */
#ifndef LSPH_ENSEMBLE_PRODUCTS_INTERNAL_H
#define LSPH_ENSEMBLE_PRODUCTS_INTERNAL_H

#include "lsph/ensemble.h"
#include "lsph/grid.h"
#include "lsph/log.h"
#include "lsph/report.h"

#define NFIG 4 /* a member's figures: runout_m, h_over_l, deposit_area_m2, deposit_volume_m3 */
#define NQ 3   /* its rasters: max_depth, max_speed, max_pressure */

typedef struct member {
  int ok;
  char reason[256];
  double fig[NFIG];
} member;

typedef struct table {
  int ncols;
  char names[LSPH_ENSEMBLE_MAX_INPUTS][32];
  long nrows;
  double *code; /* nrows x ncols: numbers, or a choice's index */
} table;

/* What the products are made from. */
typedef struct ensemble {
  const char *dir;
  lsph_study s;
  table t;
  long n;
  int w;
  member *m;
  lsph_grid *q[NQ]; /* per member: max_depth, max_speed, max_pressure */
  long *off;        /* per member: its column and row offsets in the union */
  lsph_grid u;      /* the union grid */
  lsph_products_result *res;
  int keep_maps;    /* 1: keep a copy of each probability raster for its map */
  int nprob;        /* the probability rasters kept, the reach first */
  lsph_grid prob[1 + 3 * LSPH_ENSEMBLE_MAX_THRESHOLDS];
  char prob_name[1 + 3 * LSPH_ENSEMBLE_MAX_THRESHOLDS][96];
  char prob_what[1 + 3 * LSPH_ENSEMBLE_MAX_THRESHOLDS][160];
} ensemble;

/* A probability map PNG beside each of x's probability rasters in tmpdir
 * (lsph_probability_maps_draw), over the terrain of the first finished
 * member, with the release footprints. */
int products_write_maps(const ensemble *x, const char *tmpdir, lsph_plot_fn plot, void *ctx,
                        const lsph_log *lg, lsph_error *e);

#endif
