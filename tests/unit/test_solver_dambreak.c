/* Dam break (2D): the surge front against two experiments with a column
 * twice as high as wide (n^2 = 2), T = t sqrt(2g/a), Z = x/a:
 *   Martin & Moyce 1952 (tests/data/martin_moyce_1952.txt) and
 *   Koshizuka & Oka 1996 (tests/data/koshizuka_oka_1996.txt).
 * Front: the leading edge of the surge, the farthest particle centre plus
 * dp/2 (the tip is a coherent layer 3-4 particles thick; the farthest
 * particle with 6 neighbours, or the farthest dp-wide column holding two
 * particles, give the same Z within 1%).
 * The two experiments disagree with each other by up to 9% for T <= 3
 * (Martin & Moyce's surge starts later, then overtakes; their release took a
 * finite time, the computation removes the gate at once). Tolerances: at
 * every reference time with T <= 3 of either experiment, the front within
 * 10% of the band between the two (the other one interpolated linearly in
 * T; only Koshizuka & Oka before T = 0.83, where Martin & Moyce have no
 * point); and within 10% of every Martin & Moyce point from T = 1.5 to 3
 * (docs/solver.md). Water: Newtonian with mu = 1e-3 Pa s, dp = a/25. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/box.h"
#include "lsph/run.h"
#include "test_util.h"

#define NREF 64

/* Z of series tag at T, interpolated linearly; NAN outside its points. */
static double interp(const double *T, const double *Z, const int *src, int n, int tag,
                     double t) {
  int lo = -1, hi = -1;
  for (int i = 0; i < n; i++) {
    if (src[i] != tag) continue;
    if (T[i] <= t && (lo < 0 || T[i] > T[lo])) lo = i;
    if (T[i] >= t && (hi < 0 || T[i] < T[hi])) hi = i;
  }
  if (lo < 0 || hi < 0) return NAN;
  if (T[hi] == T[lo]) return Z[lo];
  return Z[lo] + (Z[hi] - Z[lo]) * (t - T[lo]) / (T[hi] - T[lo]);
}

/* Reference points "T Z ...", appended to T, Z, src. */
static int load(const char *name, int tag, double *T, double *Z, int *src, int n) {
  const char *dir = getenv("LSPH_SOURCE");
  char path[4096];
  snprintf(path, sizeof path, "%s/tests/data/%s", dir ? dir : ".", name);
  FILE *fp = fopen(path, "r");
  CHECK(fp != NULL, "cannot open %s", path);
  if (!fp) return n;
  char line[256];
  while (fgets(line, sizeof line, fp) && n < NREF) {
    double t, z;
    if (line[0] == '#') continue;
    if (sscanf(line, "%lf %lf", &t, &z) == 2)
      T[n] = t, Z[n] = z, src[n] = tag, n++;
  }
  fclose(fp);
  return n;
}

int main(void) {
  double T[NREF], Z[NREF];
  int src[NREF], n = 0;
  n = load("martin_moyce_1952.txt", 0, T, Z, src, n);
  int nmm = n;
  n = load("koshizuka_oka_1996.txt", 1, T, Z, src, n);
  CHECK(nmm >= 8 && n - nmm >= 7, "reference points: %d and %d", nmm, n - nmm);

  const double a = 0.25, dp = a / 25, g = 9.81;
  lsph_error e = {0};
  lsph_boundary b = {0};
  lsph_fluid f = {0};
  lsph_materials mat = {0};
  lsph_material water = {"water", 1000, 1e-3, 0, 0, 0, 0.05};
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
        int k = src[i]; src[i] = src[j]; src[j] = k;
      }
  double worst_band = 0, worst_mm = 0;
  static const char *name[2] = {"Martin & Moyce", "Koshizuka & Oka"};
  for (int i = 0; i < n; i++) {
    if (!(T[i] > 0 && T[i] <= 3.0)) continue;
    int rc = lsph_sim_advance_to(s, T[i] / tscale, &e);
    CHECK(rc == 0, "advance: %s", e.msg);
    if (rc) break;
    lsph_sim_stats st;
    lsph_sim_stats_get(s, &st, &e);
    double z = (st.front + 0.5 * dp) / a;
    double other = interp(T, Z, src, n, 1 - src[i], T[i]);
    double lo = Z[i], hi = Z[i];
    if (isfinite(other)) lo = fmin(lo, other), hi = fmax(hi, other);
    double band = z > hi ? z / hi - 1 : z < lo ? 1 - z / lo : 0;
    printf("T %.3f  Z sph %.3f  %s %.3f (%+.1f%%), band %.3f-%.3f (%.1f%% outside)\n",
           st.time * tscale, z, name[src[i]], Z[i], 100 * (z / Z[i] - 1), lo, hi, 100 * band);
    if (band > worst_band) worst_band = band;
    CHECK(band <= 0.10, "front at T = %.3f: %.3f, %.1f%% outside the experiments' %.3f-%.3f",
          T[i], z, 100 * band, lo, hi);
    if (src[i] == 0 && T[i] >= 1.5) {
      double err = fabs(z / Z[i] - 1);
      if (err > worst_mm) worst_mm = err;
      CHECK(err <= 0.10, "front at T = %.3f: %.3f vs %.3f of Martin & Moyce (within 10%%)",
            T[i], z, Z[i]);
    }
  }
  printf("largest deviation: %.1f%% outside the two experiments (T <= 3), %.1f%% from Martin "
         "& Moyce (1.5 <= T <= 3)\n", 100 * worst_band, 100 * worst_mm);
  lsph_sim_free(s);
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
  return test_summary("solver_dambreak");
}
