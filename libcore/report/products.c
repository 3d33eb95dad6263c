/* The GIS products of post (rasters on the terrain grid, the outline as a
 * vector file), written under temporary names beside their final ones and
 * renamed together once every product is complete. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lsph/gis_write.h"
#include "lsph/grid_io.h"
#include "post_internal.h"

int post_products_dir(post_products *p, const char *dir, lsph_error *e) {
  struct stat sb;
  if (stat(dir, &sb) == 0) {
    if (!S_ISDIR(sb.st_mode))
      return lsph_fail(e, LSPH_EIO, "%s: exists and is not a folder", dir);
    if (access(dir, W_OK | X_OK))
      return lsph_fail(e, LSPH_EIO, "%s: folder is not writable", dir);
    return LSPH_OK;
  }
  if (mkdir(dir, 0777))
    return lsph_fail(e, LSPH_EIO, "%s: cannot create folder: %s", dir, strerror(errno));
  if (p->nmade < (int)(sizeof p->made_dirs / sizeof p->made_dirs[0]))
    p->made_dirs[p->nmade++] = strdup(dir);
  return LSPH_OK;
}

int post_products_add(post_products *p, const char *final, const char **tmp,
                      lsph_error *e) {
  struct stat sb;
  if (stat(final, &sb) == 0 && S_ISDIR(sb.st_mode))
    return lsph_fail(e, LSPH_EIO, "%s: is a folder", final);
  if (p->n == p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 16;
    char **a = realloc(p->tmp, cap * sizeof *a);
    if (!a) return lsph_fail(e, LSPH_ENOMEM, "out of memory");
    p->tmp = a;
    char **b = realloc(p->final, cap * sizeof *b);
    if (!b) return lsph_fail(e, LSPH_ENOMEM, "out of memory");
    p->final = b;
    p->cap = cap;
  }
  size_t len = strlen(final) + 16;
  char *t = malloc(len), *f = strdup(final);
  if (!t || !f) {
    free(t);
    free(f);
    return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  }
  lsph_gis_temp_path(final, t, len);
  p->tmp[p->n] = t;
  p->final[p->n] = f;
  p->n++;
  *tmp = t;
  return LSPH_OK;
}

int post_products_commit(post_products *p, lsph_error *e) {
  for (size_t i = 0; i < p->n; i++) {
    if (rename(p->tmp[i], p->final[i])) {
      int err = errno;
      for (size_t j = i; j < p->n; j++) unlink(p->tmp[j]);
      return lsph_fail(e, LSPH_EIO, "%s: cannot write: %s", p->final[i], strerror(err));
    }
  }
  return LSPH_OK;
}

void post_products_name_finals(const post_products *p, lsph_error *e) {
  if (!e) return;
  for (size_t i = 0; i < p->n; i++) {
    char *at;
    size_t lt = strlen(p->tmp[i]), lf = strlen(p->final[i]);
    while ((at = strstr(e->msg, p->tmp[i]))) {
      size_t tail = strlen(at + lt);
      if ((size_t)(at - e->msg) + lf + tail + 1 > sizeof e->msg) break;
      memmove(at + lf, at + lt, tail + 1);
      memcpy(at, p->final[i], lf);
    }
  }
}

void post_products_abort(post_products *p) {
  for (size_t i = 0; i < p->n; i++) unlink(p->tmp[i]);
  for (int i = p->nmade - 1; i >= 0; i--) rmdir(p->made_dirs[i]);
}

void post_products_free(post_products *p) {
  for (size_t i = 0; i < p->n; i++) {
    free(p->tmp[i]);
    free(p->final[i]);
  }
  free(p->tmp);
  free(p->final);
  for (int i = 0; i < p->nmade; i++) free(p->made_dirs[i]);
  memset(p, 0, sizeof *p);
}

static int join(char *buf, size_t len, const char *dir, const char *name,
                lsph_error *e) {
  if ((size_t)snprintf(buf, len, "%s/%s", dir, name) >= len)
    return lsph_fail(e, LSPH_EUSAGE, "%s: path too long", dir);
  return LSPH_OK;
}

/* g written with crs (the run's CRS with its EPSG code, lsph_crs_with_epsg)
 * in place of its own when it has none or the run's own. */
static int write_raster(const char *dir, const char *name, const lsph_grid *g,
                        const char *run_wkt, const char *crs, const char *description,
                        const char *units, post_products *p, lsph_error *e) {
  char path[4096];
  const char *tmp;
  int st = join(path, sizeof path, dir, name, e);
  if (!st) st = post_products_add(p, path, &tmp, e);
  if (st) return st;
  lsph_grid w = *g;
  char *own = NULL;
  if (!g->crs_wkt || !g->crs_wkt[0] || !strcmp(g->crs_wkt, run_wkt)) {
    w.crs_wkt = (char *)crs;
  } else if (!(own = lsph_crs_with_epsg(g->crs_wkt, NULL))) {
    return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  } else {
    w.crs_wkt = own;
  }
  st = lsph_gis_write_geotiff(tmp, &w, description, units, e);
  free(own);
  return st;
}

/* 2D: the deposit along the profile as a table. */
static int write_profile_table(const post_run *run, const post_deposit *d,
                               const char *dir, post_products *p, lsph_error *e) {
  char path[4096];
  const char *tmp;
  int st = join(path, sizeof path, dir, "deposit_profile.tsv", e);
  if (!st) st = post_products_add(p, path, &tmp, e);
  if (st) return st;
  FILE *out = fopen(tmp, "w");
  if (!out) return lsph_fail(e, LSPH_EIO, "%s: cannot write: %s", tmp, strerror(errno));
  fprintf(out, "# s_m\tx\ty\tz_m\tthickness_m\tdeposit\n");
  for (size_t i = 0; i < run->nprofile; i++)
    fprintf(out, "%.9g\t%.12g\t%.12g\t%.9g\t%.9g\t%d\n", run->prof_s[i], run->prof_x[i],
            run->prof_y[i], run->prof_z[i], d->thickness.z[i], d->cell[i]);
  if (fclose(out)) return lsph_fail(e, LSPH_EIO, "%s: write failed", tmp);
  return LSPH_OK;
}

int post_write_rasters(const post_run *run, const post_deposit *d, const char *dir,
                       post_products *p, lsph_error *e) {
  int st = post_products_dir(p, dir, e);
  if (st) return st;
  if (run->meta.dim == 2) return write_profile_table(run, d, dir, p, e);
  const char *run_wkt = run->meta.crs_wkt ? run->meta.crs_wkt : "";
  char *crs = lsph_crs_with_epsg(run_wkt, NULL);
  lsph_grid t = d->thickness;
  size_t n = (size_t)t.nx * (size_t)t.ny;
  double *z = malloc(n * sizeof *z);
  if (!z || !crs) {
    free(z);
    free(crs);
    return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  }
  for (size_t k = 0; k < n; k++) z[k] = t.z[k] > 0.0 ? t.z[k] : NAN;
  t.z = z;
  st = write_raster(dir, "deposit_thickness.tif", &t, run_wkt, crs,
                    "deposit thickness (particle volumes on dp x dp footprints)", "m", p,
                    e);
  free(z);
  static const char *const maxima[][3] = {
      {"max_depth", "maximum flow depth", "m"},
      {"max_speed", "maximum speed", "m/s"},
      {"max_pressure", "maximum pressure", "Pa"},
      {"arrival_time", "arrival time of the flow", "s"},
  };
  for (size_t i = 0; !st && i < sizeof maxima / sizeof maxima[0]; i++) {
    char src[64], name[64];
    snprintf(src, sizeof src, "/run/maxima/%s", maxima[i][0]);
    if (!lsph_file_has(run->file, src)) continue;
    lsph_grid g;
    if ((st = lsph_file_read_grid(run->file, src, &g, e))) break;
    snprintf(name, sizeof name, "%s.tif", maxima[i][0]);
    st = write_raster(dir, name, &g, run_wkt, crs, maxima[i][1], maxima[i][2], p, e);
    lsph_grid_free(&g);
  }
  free(crs);
  return st;
}

int post_write_outline(const post_run *run, const post_deposit *d,
                       const post_outline *o, const lsph_report *r, const char *path,
                       post_products *p, lsph_error *e) {
  const char *driver = lsph_gis_vector_driver(path);
  if (!driver)
    return lsph_fail(e, LSPH_EUSAGE,
                     "%s: unknown outline format (use .geojson, .json or .gpkg)", path);
  const char *tmp;
  int st = post_products_add(p, path, &tmp, e);
  if (st) return st;
  lsph_gis_field fields[] = {
      {"time_s", r->state_time_s},
      {"min_thickness_m", d->threshold},
      {"alpha_radius_m", r->alpha_radius_m},
  };
  char *crs = lsph_crs_with_epsg(run->meta.crs_wkt ? run->meta.crs_wkt : "", NULL);
  if (!crs) return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  if (run->meta.dim == 3)
    st = lsph_gis_write_polygons(tmp, driver, "deposit_outline", &o->polygons, crs,
                                 run->meta.origin[0], run->meta.origin[1], fields, 3, e);
  else
    st = lsph_gis_write_lines(tmp, driver, "deposit_outline", o->nparts, o->start, o->x,
                              o->y, crs, fields, 2, e);
  free(crs);
  return st;
}
