/* Dam break (2D): the surge front against Martin & Moyce 1952 (n^2 = 2,
 * tests/data/martin_moyce_1952.txt), T = t sqrt(2g/a), Z = x/a.
 * Front: the leading edge of the surge, the farthest particle centre plus
 * dp/2 (the tip is a coherent layer 3-4 particles thick; the farthest
 * particle with 6 neighbours, or the farthest dp-wide column holding two
 * particles, give the same Z within 1%).
 * Within 10% at every reference point from T = 1.5 to 3 (1.60 <= T <= 2.95).
 * Before T = 1.5 the computation, which removes the gate instantly, runs
 * ahead of the experiment, whose release took a finite time: +8 to +10% at
 * T = 0.83-0.85 and +13 to +15% at T = 1.21-1.22, at this resolution
 * (dp = a/25) and also at dp = a/40 (+10 to +12%, +14 to +16%), with free
 * slip as with no slip; those points are held to being ahead by at most
 * 15% (docs/solver.md). Water: Newtonian with mu = 1e-3 Pa s. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/box.h"
#include "lsph/solver.h"
#include "test_util.h"

int main(void) {
  const char *src = getenv("LSPH_SOURCE");
  char path[4096];
  snprintf(path, sizeof path, "%s/tests/data/martin_moyce_1952.txt", src ? src : ".");
  FILE *fp = fopen(path, "r");
  CHECK(fp != NULL, "cannot open %s", path);
  if (!fp) return test_summary("solver_dambreak");
  double T[64], Z[64];
  int n = 0;
  char line[256];
  while (fgets(line, sizeof line, fp) && n < 64) {
    double t, z;
    int sr;
    if (line[0] == '#') continue;
    if (sscanf(line, "%lf %lf %d", &t, &z, &sr) == 3 && t <= 3.0) T[n] = t, Z[n] = z, n++;
  }
  fclose(fp);
  CHECK(n >= 8, "reference points with T <= 3: %d", n);

  const double a = 0.25, dp = a / 25, g = 9.81;
  lsph_error e = {0};
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material water = {"water", 1000, 1e-3, 0, 0};
  lsph_materials_add(&mat, &water);
  double size[3] = {4 * a, 0, 0}, lo[3] = {0, 0, 0}, fs[3] = {a, 0, 2 * a};
  lsph_box_tank(&b, 2, dp, size, 2.6 * a, 3, LSPH_BND_WALL, 1, &e);
  lsph_box_fluid(&f, 2, dp, lo, fs, 0, 1000, g, 0, &e);
  lsph_solver_controls c;
  lsph_solver_defaults(&c);
  c.rheology = LSPH_RHEO_NEWTONIAN;
  lsph_sim *s = NULL;
  CHECK(lsph_sim_create(2, dp, &b, &f, &mat, &c, &s, &e) == 0, "create: %s", e.msg);
  if (!s) return test_summary("solver_dambreak");
  double tscale = sqrt(2 * g / a);
  /* points sorted by T */
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++)
      if (T[j] < T[i]) {
        double t = T[i]; T[i] = T[j]; T[j] = t;
        t = Z[i]; Z[i] = Z[j]; Z[j] = t;
      }
  double worst = 0;
  for (int i = 0; i < n; i++) {
    int rc = lsph_sim_advance_to(s, T[i] / tscale, &e);
    CHECK(rc == 0, "advance: %s", e.msg);
    if (rc) break;
    lsph_sim_stats st;
    lsph_sim_stats_get(s, &st, &e);
    double z = (st.front + 0.5 * dp) / a;
    double err = fabs(z / Z[i] - 1);
    if (T[i] >= 1.5 && err > worst) worst = err;
    printf("T %.3f  Z sph %.3f  Z exp %.3f  (%+.1f%%)\n", st.time * tscale, z, Z[i],
           100 * (z / Z[i] - 1));
    if (T[i] >= 1.5)
      CHECK(err <= 0.10, "front at T = %.3f: %.3f vs %.3f (within 10%%)", T[i], z, Z[i]);
    else
      CHECK(z >= Z[i] && err <= 0.15, "front at T = %.3f: %.3f vs %.3f (ahead by at most 15%%)",
            T[i], z, Z[i]);
  }
  printf("largest deviation for T >= 1.5: %.1f%%\n", 100 * worst);
  lsph_sim_free(s);
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
  return test_summary("solver_dambreak");
}
