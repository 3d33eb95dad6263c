/* The fall height the speed of sound is sized on (docs/solver.md, EOS):
 * from the top of the mass to the lowest terrain it can reach. lsph-seed
 * (the hydrostatic density) and lsph-run (the EOS) both size c0 on it,
 * through lsph_sound_speed_sized (lsph/hydrostatic.h).
 *
 * The reach is the energy-line cone of the terrain stage's --reach
 * (lsph/reach.h), drawn from the mass itself: a surface particle of the
 * terrain (kind LSPH_BND_TERRAIN, layer 0) at plan distance d from the
 * mass is reachable when z <= z_top - (H/L) / margin * d, with z_top the
 * highest fluid particle, H/L Scheidegger's ratio for the mass's volume
 * (sum of m / rho0) and the default margin, and d the plan distance to the
 * convex hull of the fluid particles (0 inside). Terrain beyond the cone
 * cannot be fallen to, so building it or not (a window, a clip, the reach)
 * leaves the fall height, and with it c0, as it was. Walls and obstacles
 * (the validation tanks and flumes) count wherever they are, and so does
 * all terrain in 2D: a profile's mass has an area, not the volume the
 * relation needs, and the profile is the path the user chose. */
#include <math.h>
#include <stdlib.h>

#include "lsph/particles.h"
#include "lsph/reach.h"

typedef struct plan_point {
  double x, y;
} plan_point;

static int by_xy(const void *a, const void *b) {
  const plan_point *p = a, *q = b;
  if (p->x != q->x) return p->x < q->x ? -1 : 1;
  return (p->y > q->y) - (p->y < q->y);
}

static double cross(plan_point o, plan_point a, plan_point b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/* Convex hull of p[0..n) (sorted in place), counter-clockwise into h;
 * returns its size (1 or 2 for degenerate sets). */
static size_t convex_hull(plan_point *p, size_t n, plan_point *h) {
  qsort(p, n, sizeof *p, by_xy);
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) k--;
    h[k++] = p[i];
  }
  for (size_t i = n - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) k--;
    h[k++] = p[i];
  }
  return k > 1 ? k - 1 : k;
}

/* Plan distance from q to the hull h[0..m) (0 inside). */
static double hull_distance(const plan_point *h, size_t m, plan_point q) {
  int inside = m >= 3;
  double best = INFINITY;
  for (size_t i = 0; i < m; i++) {
    plan_point a = h[i], b = h[(i + 1) % m];
    if (m >= 3 && cross(a, b, q) < 0) inside = 0;
    double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
    double t = len2 > 0 ? ((q.x - a.x) * ex + (q.y - a.y) * ey) / len2 : 0.0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    double dx = q.x - (a.x + t * ex), dy = q.y - (a.y + t * ey);
    double d2 = dx * dx + dy * dy;
    if (d2 < best) best = d2;
  }
  return inside ? 0.0 : sqrt(best);
}

double lsph_fall_height(int dim, const lsph_boundary *b, const lsph_fluid *f,
                       const lsph_materials *mat) {
  size_t nf = f->n;
  double ztop = -INFINITY, volume = 0.0;
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (size_t i = 0; i < nf; i++) {
    double y = dim == 2 ? 0.0 : f->y[i];
    if (f->z[i] > ztop) ztop = f->z[i];
    volume += f->m[i] / mat->m[f->material[i]].density;
    lo[0] = fmin(lo[0], f->x[i]), hi[0] = fmax(hi[0], f->x[i]);
    lo[1] = fmin(lo[1], y), hi[1] = fmax(hi[1], y);
  }
  if (!b || !b->n || !isfinite(ztop)) return 0.0;
  plan_point *pts = malloc(nf * sizeof *pts), *hull = malloc((nf + 1) * sizeof *hull);
  size_t m = 0;
  if (dim == 3 && pts && hull) {
    for (size_t i = 0; i < nf; i++) {
      pts[i].x = f->x[i];
      pts[i].y = f->y[i];
    }
    m = convex_hull(pts, nf, hull);
  }
  /* in 2D, or out of memory: every terrain particle counts */
  double slope = volume > 0 ? lsph_reach_ratio(volume) / LSPH_REACH_DEFAULT_MARGIN : 0.0;
  double zlow = INFINITY;
  for (size_t j = 0; j < b->n; j++) {
    if (b->layer[j] != 0 || !(b->z[j] < zlow)) continue;
    if (b->kind[j] == LSPH_BND_TERRAIN && m > 0) { /* m = 0 in 2D */
      plan_point q = {b->x[j], b->y[j]};
      /* the distance to the mass's bounding box first: never more */
      double bx = fmax(fmax(lo[0] - q.x, q.x - hi[0]), 0.0);
      double by = fmax(fmax(lo[1] - q.y, q.y - hi[1]), 0.0);
      if (b->z[j] > ztop - slope * sqrt(bx * bx + by * by)) continue;
      if (b->z[j] > ztop - slope * hull_distance(hull, m, q)) continue;
    }
    zlow = b->z[j];
  }
  free(pts);
  free(hull);
  return isfinite(zlow) ? ztop - zlow : 0.0;
}
