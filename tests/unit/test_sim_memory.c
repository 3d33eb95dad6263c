/* The sim's memory count (lsph_sim_memory) against what the process
 * holds: a sim is built and stepped twice, and the resident memory that
 * added (/proc/self/statm, before and after; the OpenMP threads started
 * beforehand by a small sim) is compared with the count of the pages the
 * sim has written (under MALLOC_PERTURB_, which meson test sets and with
 * which malloc writes what it hands out, of the pages allocated). The
 * scene is a layer two particles deep over the floor of a square tank,
 * 51 200 fluid particles, so that every row of every neighbour list is
 * written (in a deep mass the fluid's boundary lists are written only near
 * the walls at first, and the count, which takes them whole for a run's
 * peak, is above the growth at the start: on the 3D dam break of 54 000
 * particles a count of 185 MiB, a growth of 173 MiB after 20 steps and of
 * 192 MiB after 600; docs/performance.md, "Memory").
 *
 * Bound: the count within 3% of the measured growth. What the count
 * leaves out is malloc's headers (16 bytes an array, about 80 arrays),
 * the last page of each array and the OpenMP runtime's pools: well under
 * 1% (measured: 0.2%). An array left out of the count is seen when it is
 * 3% of the sim or more: any list of the fluid's pairs (ff_j, 544 bytes a
 * fluid particle of about 4 960; fb_f 576), the packed rows pack_r (192
 * bytes, 3.9%), the boundary's lists together. A single array of doubles
 * per particle (8 bytes) is below what an RSS measurement can tell, and is
 * kept in the count by construction: every array is allocated and counted
 * from one table (fluid_fields.h, SPH_BOUNDARY_ARRAYS in state.h, the
 * tables of pairs.c and cells.c), and a pointer added to those structs
 * without its row fails to compile. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <unistd.h>

#include "lsph/box.h"
#include "lsph/run.h"
#include "test_util.h"

/* Resident bytes now. */
static double resident_now(void) {
  FILE *f = fopen("/proc/self/statm", "r");
  long size = 0, res = 0;
  if (!f) return NAN;
  if (fscanf(f, "%ld %ld", &size, &res) != 2) res = -1;
  fclose(f);
  return res < 0 ? NAN : (double)res * (double)sysconf(_SC_PAGESIZE);
}

/* A layer of fluid `layers` particles deep over the floor of a square
 * tank `side` wide. */
static int layer(double side, double dp, int layers, lsph_boundary *b, lsph_fluid *f,
                 lsph_error *e) {
  double size[3] = {side, side, 0}, lo[3] = {0, 0, 0}, fs[3] = {side, side, layers * dp};
  return lsph_box_tank(b, 3, dp, size, 10 * dp, 3, LSPH_BND_WALL, 1, e) ||
         lsph_box_fluid(f, 3, dp, lo, fs, 0, 1000, 9.81, 0, e);
}

/* The resident growth of the process over the sim's build and `steps`
 * steps, against the sim's count; prints both. */
static void measure(const char *what, double side, double dp, int layers, int steps, double tol,
                    const lsph_materials *mat, const lsph_solver_controls *c) {
  lsph_error e = {0};
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  CHECK(layer(side, dp, layers, &b, &f, &e) == 0, "scene: %s", e.msg);
  lsph_sim *s = NULL;
  double before = resident_now();
  CHECK(lsph_sim_create(3, dp, &b, &f, mat, c, &s, &e) == 0, "create: %s", e.msg);
  for (int k = 0; s && k < steps; k++) CHECK(lsph_sim_step(s, &e) == 0, "step: %s", e.msg);
  if (s) {
    double grown = resident_now() - before;
    double held = (double)lsph_sim_memory(s, 1), cap = (double)lsph_sim_memory(s, 0);
    /* under MALLOC_PERTURB_ (meson test sets it) malloc fills what it
     * hands out, and every page allocated is resident: the capacity */
    const char *mp = getenv("MALLOC_PERTURB_");
    char label[128];
    snprintf(label, sizeof label, "%s%s", what,
             mp && atoi(mp) != 0 ? " (MALLOC_PERTURB_: the allocated count)" : "");
    if (mp && atoi(mp) != 0) held = cap;
    what = label;
    printf("%s: fluid %zu, boundary %zu, %d steps: counted %.2f MiB resident (%.0f bytes a "
           "fluid particle), %.2f MiB allocated; measured growth %.2f MiB (%+.2f%%)\n",
           what, f.n, b.n, steps, held / 1048576, held / (double)f.n, cap / 1048576,
           grown / 1048576, 100 * (grown / held - 1));
    CHECK(held > 0 && held <= cap, "%s: resident count %.0f, allocated %.0f", what, held, cap);
    CHECK(fabs(grown / held - 1) <= tol,
          "%s: the sim's count %.2f MiB against the measured growth %.2f MiB: more than "
          "%.0f%% apart", what, held / 1048576, grown / 1048576, 100 * tol);
  }
  lsph_sim_free(s);
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
}

int main(void) {
#if defined(__SANITIZE_ADDRESS__)
  /* AddressSanitizer's shadow memory, red zones and quarantine are resident
   * too: the process's growth no longer measures the sim's arrays */
  printf("skipped under AddressSanitizer (its own memory is resident too)\n");
  return 77;
#endif
  lsph_materials mat = {0};
  lsph_material water = {"water", 1000, 1e-3, 0, 0, 0, 0.05};
  lsph_materials_add(&mat, &water);
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.rheology = LSPH_RHEO_NEWTONIAN;
  const double dp = 0.01;
  /* a small sim first: the OpenMP threads and their stacks */
  measure("warm-up", 20 * dp, dp, 2, 1, 1e9, &mat, &c);
  /* two layers over the floor: every fluid particle has boundary
   * neighbours, every page of every list is written */
  measure("layer", 160 * dp, dp, 2, 2, 0.03, &mat, &c);
  lsph_materials_free(&mat);
  return test_summary("sim_memory");
}
