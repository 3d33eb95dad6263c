/* Closed meshes: the lattice points of each column (from terrain + dp/2
 * upwards) that lie inside the surface, found by Embree ray queries with
 * three voting rays. The described volume is the mesh's own, by the
 * divergence theorem. Points inside the mesh but below terrain + dp/2 are
 * not seeded (counted and reported). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/mesh_io.h"
#include "lsph/raycast.h"
#include "seed_internal.h"

int seed_mesh(const seed_context *c, const lsph_source *s, seed_particles *p,
              double *described, lsph_error *e) {
  const lsph_heightfield *t = c->terrain;
  const double dp = t->dp;
  *described = 0;
  if (t->dim != 3)
    return lsph_fail(e, LSPH_EUSAGE, "%s: a mesh needs a 3D boundary file; in 2D give "
                     "--release-range", s->path);
  int32_t mat;
  int st = seed_source_material(c, s, &mat, e);
  if (st) return st;
  lsph_mesh m;
  if ((st = lsph_mesh_read(s->path, &m, e))) return st;
  if ((st = lsph_mesh_check_closed(&m, s->path, e))) {
    lsph_mesh_free(&m);
    return st;
  }
  if (!s->mesh_local) lsph_mesh_translate(&m, t->origin);
  double vol = fabs(lsph_mesh_signed_volume(&m));
  double b[6];
  lsph_mesh_bounds(&m, b);
  lsph_raycast *rc;
  st = lsph_raycast_new(&m, &rc, e);
  lsph_mesh_free(&m);
  if (st) {
    char why[sizeof e->msg];
    snprintf(why, sizeof why, "%s", e->msg);
    return lsph_fail(e, st, "%s: %s", s->path, why);
  }
  *described = vol;

  long i0, i1, j0, j1;
  seed_lattice_range(b[0], b[3], dp, &i0, &i1);
  seed_lattice_range(b[1], b[4], dp, &j0, &j1);
  long ni = i1 - i0 + 1, nj = j1 - j0 + 1;
  if (ni <= 0 || nj <= 0) {
    lsph_raycast_free(rc);
    return LSPH_OK;
  }
  if ((st = seed_plan_fits(p, ni, nj, s->path, dp, e))) {
    lsph_raycast_free(rc);
    return st;
  }
  size_t ncol = (size_t)ni * (size_t)nj;
  /* per column: terrain, first layer and layer count to test */
  double *zb = malloc(ncol * sizeof *zb);
  long *nk = malloc(ncol * sizeof *nk);
  size_t *start = malloc((ncol + 1) * sizeof *start);
  if (!zb || !nk || !start) {
    free(zb);
    free(nk);
    free(start);
    lsph_raycast_free(rc);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", s->path);
  }
  size_t total = 0;
  for (size_t q = 0; q < ncol; q++) {
    double x = seed_lattice_coord(i0 + (long)(q % (size_t)ni), dp);
    double y = seed_lattice_coord(j0 + (long)(q / (size_t)ni), dp);
    zb[q] = lsph_heightfield_z(t, x, y);
    /* off the terrain: test the column through the whole mesh, to tell
     * whether the mesh reaches there */
    double base = isnan(zb[q]) ? b[2] - 0.5 * dp : zb[q];
    double top = floor((b[5] - base) / dp - 0.5);
    nk[q] = top >= 0 ? (long)top + 1 : 0;
    start[q] = total;
    total += (size_t)nk[q];
  }
  start[ncol] = total;
  if (p->limit && total > 4 * p->limit) {
    free(zb);
    free(nk);
    free(start);
    lsph_raycast_free(rc);
    return lsph_fail(e, LSPH_ENOMEM, "%s: %zu lattice points to test at spacing %g m do "
                     "not fit in memory; use a coarser spacing", s->path, total, dp);
  }
  unsigned char *in = malloc(total ? total : 1);
  size_t *below = calloc((size_t)nj, sizeof *below);
  if (!in || !below) {
    free(in);
    free(below);
    free(zb);
    free(nk);
    free(start);
    lsph_raycast_free(rc);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory (%zu lattice points)", s->path,
                     total);
  }
#pragma omp parallel for schedule(dynamic, 1)
  for (long jj = 0; jj < nj; jj++) {
    double y = seed_lattice_coord(j0 + jj, dp);
    for (long ii = 0; ii < ni; ii++) {
      size_t q = (size_t)jj * (size_t)ni + (size_t)ii;
      double pt[3] = {seed_lattice_coord(i0 + ii, dp), y, 0};
      double base = isnan(zb[q]) ? b[2] - 0.5 * dp : zb[q];
      for (long k = 0; k < nk[q]; k++) {
        pt[2] = base + ((double)k + 0.5) * dp;
        in[start[q] + (size_t)k] = (unsigned char)lsph_raycast_inside(rc, pt);
      }
      /* lattice points inside the mesh below terrain + dp/2, not seeded */
      if (!isnan(zb[q]))
        for (double z = zb[q] - 0.5 * dp; z >= b[2]; z -= dp) {
          pt[2] = z;
          below[jj] += (size_t)lsph_raycast_inside(rc, pt);
        }
    }
  }
  lsph_raycast_free(rc);
  size_t off = 0, nbelow = 0, seeded = 0;
  for (long jj = 0; jj < nj; jj++) nbelow += below[jj];
  for (size_t q = 0; q < ncol && st == LSPH_OK; q++) {
    const unsigned char *f = in + start[q];
    if (isnan(zb[q])) {
      for (long k = 0; k < nk[q]; k++) off += f[k];
      continue;
    }
    long i = i0 + (long)(q % (size_t)ni), j = j0 + (long)(q / (size_t)ni);
    double x = seed_lattice_coord(i, dp), y = seed_lattice_coord(j, dp);
    /* runs of inside points: the free surface is above the top of each run */
    for (long k = 0; k < nk[q] && st == LSPH_OK;) {
      if (!f[k]) {
        k++;
        continue;
      }
      long top = k;
      while (top + 1 < nk[q] && f[top + 1]) top++;
      for (long r = k; r <= top && st == LSPH_OK; r++) {
        st = seed_particles_add(p, i, j, r, x, y, zb[q] + ((double)r + 0.5) * dp,
                                ((double)(top - r) + 0.5) * dp, mat, c->index);
        seeded++;
      }
      if (st) st = seed_particles_error(p, s->path, dp, st, e);
      k = top + 1;
    }
  }
  free(in);
  free(below);
  free(zb);
  free(nk);
  free(start);
  if (st) return st;
  if (off)
    return lsph_fail(e, LSPH_EDATA,
                     seeded ? "%s: the mesh extends beyond the terrain (%zu lattice "
                              "points inside it have no terrain below them)"
                            : "%s: the mesh lies outside the terrain (%zu lattice points "
                              "inside it, none above the terrain)",
                     s->path, off);
  if (nbelow)
    lsph_logf(c->log, LSPH_LOG_WARN,
              "%s: %zu lattice points inside the mesh lie below terrain + dp/2 and are "
              "not seeded", s->path, nbelow);
  return LSPH_OK;
}
