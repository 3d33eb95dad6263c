/* Neighbour search: every fluid-fluid and fluid-boundary pair within the
 * support found through the cells equals the brute-force set, on random
 * particles and on particles placed exactly on cell edges, 2D and 3D. */
#include <stdlib.h>
#include <string.h>

#include "../../libcore/sph/cells.h"
#include "test_util.h"

static double rnd(unsigned *s) {
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffffff) / (double)0x1000000;
}

static void run(int dim, int on_edges, unsigned seed) {
  size_t nf = 700, nb = 500;
  double cs = 0.1, r2max = cs * cs;
  double *x = calloc(nf + nb, sizeof *x), *y = calloc(nf + nb, sizeof *y),
         *z = calloc(nf + nb, sizeof *z);
  for (size_t i = 0; i < nf + nb; i++) {
    if (on_edges) {
      x[i] = 0.1 * (int)(rnd(&seed) * 12) - 0.3;
      y[i] = dim == 3 ? 0.1 * (int)(rnd(&seed) * 8) : 0.0;
      z[i] = 0.1 * (int)(rnd(&seed) * 10) + (rnd(&seed) < 0.5 ? 0.0 : 1e-12);
    } else {
      x[i] = rnd(&seed) * 1.3 - 0.3;
      y[i] = dim == 3 ? rnd(&seed) * 0.8 : 0.0;
      z[i] = rnd(&seed) * 1.0;
    }
  }
  double *bx = x + nf, *by = y + nf, *bz = z + nf;
  double lo[3] = {-0.3, 0, 0}, hi[3] = {1.0, 0.8, 1.0};
  sph_lattice l;
  sph_lattice_init(&l, dim, cs, lo, hi);
  int64_t *key = calloc(nb, sizeof *key);
  size_t *perm = calloc(nb, sizeof *perm);
  CHECK(sph_lattice_sort(&l, nb, bx, by, bz, key, perm) == 0, "sort");
  double *sbx = calloc(nb, sizeof *sbx), *sby = calloc(nb, sizeof *sby),
         *sbz = calloc(nb, sizeof *sbz);
  for (size_t k = 0; k < nb; k++) {
    sbx[k] = bx[perm[k]];
    sby[k] = by[perm[k]];
    sbz[k] = bz[perm[k]];
  }
  sph_cells g;
  memset(&g, 0, sizeof g);
  lsph_error e;
  CHECK(sph_cells_build(&g, &l, nf, x, y, z, nb, key, sbx, sby, sbz, 1u << 24, &e) == 0,
        "build: %s", e.msg);
  long missed = 0, extra = 0, pairs = 0;
  for (size_t i = 0; i < nf; i++) {
    size_t around[27];
    int na = sph_cells_around(&g, g.fcell[i], around);
    int nfound = 0, nbfound = 0;
    for (int q = 0; q < na; q++) {
      size_t c = around[q];
      for (size_t t = g.fstart[c]; t < g.fstart[c + 1]; t++) {
        size_t j = g.fitem[t];
        double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
        if (j != i && dx * dx + dy * dy + dz * dz < r2max) nfound++;
      }
      for (size_t j = g.bstart[c]; j < g.bend[c]; j++) {
        double dx = x[i] - sbx[j], dy = y[i] - sby[j], dz = z[i] - sbz[j];
        if (dx * dx + dy * dy + dz * dz < r2max) nbfound++;
      }
    }
    int nbrute = 0, nbbrute = 0;
    for (size_t j = 0; j < nf; j++) {
      double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
      if (j != i && dx * dx + dy * dy + dz * dz < r2max) nbrute++;
    }
    for (size_t j = 0; j < nb; j++) {
      double dx = x[i] - bx[j], dy = y[i] - by[j], dz = z[i] - bz[j];
      if (dx * dx + dy * dy + dz * dz < r2max) nbbrute++;
    }
    pairs += nbrute + nbbrute;
    if (nfound + nbfound < nbrute + nbbrute) missed += nbrute + nbbrute - nfound - nbfound;
    if (nfound + nbfound > nbrute + nbbrute) extra += nfound + nbfound - nbrute - nbbrute;
    CHECK(nfound == nbrute && nbfound == nbbrute,
          "dim %d edges %d particle %zu: fluid %d vs %d, boundary %d vs %d", dim, on_edges, i,
          nfound, nbrute, nbfound, nbbrute);
    if (test_failures > 5) break;
  }
  CHECK(pairs > 1000, "dim %d: enough pairs tested (%ld)", dim, pairs);
  /* every boundary particle within reach of fluid is active */
  size_t need = 0;
  for (size_t j = 0; j < nb; j++) {
    for (size_t i = 0; i < nf; i++) {
      double dx = x[i] - sbx[j], dy = y[i] - sby[j], dz = z[i] - sbz[j];
      if (dx * dx + dy * dy + dz * dz < r2max) {
        need++;
        int found = 0;
        for (size_t q = 0; q < g.nbactive; q++)
          if (g.bactive[q] == j) found = 1;
        CHECK(found, "boundary %zu near fluid but not active", j);
        break;
      }
    }
  }
  CHECK(g.nbactive >= need, "active %zu >= %zu", g.nbactive, need);
  sph_cells_free(&g);
  free(x), free(y), free(z), free(key), free(perm), free(sbx), free(sby), free(sbz);
  (void)missed, (void)extra;
}

int main(void) {
  run(2, 0, 1);
  run(3, 0, 2);
  run(2, 1, 3);
  run(3, 1, 4);
  return test_summary("cells");
}
