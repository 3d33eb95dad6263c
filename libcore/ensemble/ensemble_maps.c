/* `products --plots`: the probability maps of a study folder, each over the
 * terrain of its members with the release footprints (products_internal.h;
 * the picture itself: libcore/report/probability_map.c). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ensemble_internal.h"
#include "lsph/cgal_shim.h"
#include "lsph/pipefile.h"
#include "lsph/vectors.h"
#include "products_internal.h"

/* The terrain under the maps: /terrain/elevation of the first finished
 * member's terrain.h5 (its run.h5 when that is gone). */
static int read_terrain(const ensemble *x, lsph_grid *g, lsph_error *e) {
  long i = 0;
  while (!x->m[i].ok) i++;
  char p[LSPH_PATH_LEN + 64];
  const char *names[] = {"terrain.h5", "run.h5"};
  for (int k = 0; k < 2; k++) {
    snprintf(p, sizeof p, "%s/members/%0*ld/%s", x->dir, x->w, i, names[k]);
    if (access(p, R_OK) && k == 0) continue;
    lsph_file *f;
    int st = lsph_file_load(p, &f, e);
    if (st) return st;
    st = lsph_file_read_grid(f, "/terrain/elevation", g, e);
    lsph_file_close(f);
    return st;
  }
  return LSPH_OK;
}

/* The release areas as the members seeded them: the alpha shape (radius
 * 2 dp, as lsph-post draws a run's release) of the initial mass in the
 * seeded.h5 of the first finished member of each release (the run file
 * keeps no release polygon; the study's own paths may not have travelled
 * with the folder). One that cannot be read is left out with a warning. */
static void add_release(const ensemble *x, long i, lsph_polygons *out, const lsph_log *lg) {
  char p[LSPH_PATH_LEN + 64];
  snprintf(p, sizeof p, "%s/members/%0*ld/seeded.h5", x->dir, x->w, i);
  lsph_file *f = NULL;
  lsph_meta meta = {0};
  lsph_fluid fl = {0};
  lsph_polygons one = {0};
  lsph_error pe = {0};
  double area;
  int st = lsph_file_load(p, &f, &pe);
  if (!st) st = lsph_file_get_meta(f, &meta, &pe);
  if (!st) st = lsph_file_read_fluid(f, "/fluid", &fl, &pe);
  if (!st)
    st = lsph_cgal_alpha_outline(fl.x, fl.y, fl.n, 2.0 * meta.spacing, &one, &area, &pe);
  lsph_polygon *grown = st ? NULL : realloc(out->p, (out->n + one.n) * sizeof *grown);
  if (st || (one.n && !grown)) {
    lsph_logf(lg, LSPH_LOG_WARN, "the maps leave out a release area: %s",
              st ? pe.msg : "out of memory");
    lsph_polygons_free(&one);
  } else {
    for (size_t k = 0; k < one.n; k++) /* local to CRS coordinates */
      for (size_t v = 0; v < one.p[k].ring_start[one.p[k].nrings]; v++) {
        one.p[k].x[v] += meta.origin[0];
        one.p[k].y[v] += meta.origin[1];
      }
    if (one.n) {
      out->p = grown;
      memcpy(out->p + out->n, one.p, one.n * sizeof *one.p);
      out->n += one.n;
    }
    free(one.p); /* its polygons' arrays now belong to out */
  }
  lsph_fluid_free(&fl);
  lsph_meta_free(&meta);
  if (f) lsph_file_close(f);
}

static void read_releases(const ensemble *x, lsph_polygons *out, const lsph_log *lg) {
  int col = -1, nrel = 1;
  for (int j = 0; j < x->s.ninputs; j++)
    if (x->s.input[j].param == LSPH_PARAM_RELEASE) col = j, nrel = x->s.input[j].nchoices;
  for (int c = 0; c < nrel; c++)
    for (long i = 0; i < x->n; i++)
      if (x->m[i].ok && (col < 0 || x->t.code[i * x->t.ncols + col] == c)) {
        add_release(x, i, out, lg);
        break;
      }
}

int products_write_maps(const ensemble *x, const char *tmpdir, lsph_plot_fn plot, void *ctx,
                        const lsph_log *lg, lsph_error *e) {
  lsph_grid terrain = {0};
  int st = read_terrain(x, &terrain, e);
  if (st) return st;
  lsph_polygons rel = {0};
  read_releases(x, &rel, lg);
  char figures[256], note[512];
  const lsph_products_result *r = x->res;
  snprintf(figures, sizeof figures, "%ld members: %ld finished, %ld did not (%s sampling, seed %llu)",
           r->members, r->ok, r->failed, x->s.saltelli ? "Saltelli" : "Latin hypercube",
           (unsigned long long)x->s.seed);
  snprintf(note, sizeof note,
           "A cell's probability: the members whose maximum there exceeds the threshold / the "
           "%ld members that finished. Did not finish: %.200s.", r->ok, r->failed_list);
  lsph_probability_map maps[1 + 3 * LSPH_ENSEMBLE_MAX_THRESHOLDS];
  for (int k = 0; k < x->nprob; k++)
    maps[k] = (lsph_probability_map){&x->prob[k], x->prob_name[k], x->prob_what[k], figures, note};
  st = lsph_probability_maps_draw(maps, (size_t)x->nprob, &terrain, &rel, tmpdir, plot, ctx,
                                  e);
  lsph_polygons_free(&rel);
  lsph_grid_free(&terrain);
  return st;
}
