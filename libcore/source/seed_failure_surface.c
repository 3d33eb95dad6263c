/* DEM pairs: the terrain and a second surface. --failure-surface gives the
 * sliding surface below the terrain (the mass is terrain minus surface where
 * the terrain is above it); --pre-failure gives the surface before the
 * failure above the terrain (the mass is surface minus terrain where it is
 * above). Either way the difference is a vertical thickness, placed in
 * columns on the terrain; with --pre-failure that is exactly where the mass
 * was. The described volume is the difference integrated over the
 * terrain's cells. */
#include <math.h>
#include <stdlib.h>

#include "lsph/grid_io.h"
#include "seed_internal.h"

int seed_failure_surface(const seed_context *c, const lsph_source *s, seed_particles *p,
                         double *described, lsph_error *e) {
  const lsph_heightfield *t = c->terrain;
  const int below = s->kind == LSPH_SOURCE_FAILURE_SURFACE;
  *described = 0;
  int st;
  if (t->dim == 2) {
    lsph_grid target, g2;
    if ((st = seed_profile_target(t, &target, e))) return st;
    st = lsph_grid_read_onto(s->path, &target, &g2, e);
    lsph_grid_free(&target);
    if (st) return st;
    st = seed_profile_grid(c, s, &g2, below ? 1 : 2, p, described, e);
    lsph_grid_free(&g2);
    if (st == LSPH_OK && !(*described > 0))
      st = lsph_fail(e, LSPH_EDATA,
                     below ? "%s: the failure surface is nowhere below the terrain "
                             "along the profile (no mass between them)"
                           : "%s: the pre-failure surface is nowhere above the terrain "
                             "along the profile (no mass between them)",
                     s->path);
    return st;
  }
  lsph_grid other;
  st = lsph_grid_read_onto(s->path, &t->elev, &other, e);
  if (st) return st;
  lsph_grid thick;
  if (lsph_grid_alloc(&thick, t->elev.nx, t->elev.ny)) {
    lsph_grid_free(&other);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", s->path);
  }
  for (int k = 0; k < 6; k++) thick.gt[k] = t->elev.gt[k];
  size_t both = 0, positive = 0;
  for (size_t k = 0; k < (size_t)thick.nx * (size_t)thick.ny; k++) {
    double zt = t->elev.z[k], zo = other.z[k];
    if (isnan(zt)) {
      thick.z[k] = NAN;
      continue;
    }
    if (isnan(zo)) {
      thick.z[k] = 0;
      continue;
    }
    both++;
    double d = below ? zt - zo : zo - zt;
    thick.z[k] = d > 0 ? d : 0;
    positive += d > 0;
  }
  lsph_grid_free(&other);
  if (!both) {
    lsph_grid_free(&thick);
    return lsph_fail(e, LSPH_EDATA, "%s: the DEM does not overlap the terrain", s->path);
  }
  if (!positive) {
    lsph_grid_free(&thick);
    return lsph_fail(e, LSPH_EDATA,
                     below ? "%s: the failure surface is nowhere below the terrain "
                             "(no mass between them)"
                           : "%s: the pre-failure surface is nowhere above the terrain "
                             "(no mass between them)",
                     s->path);
  }
  st = seed_thickness_grid(c, s, &thick, 1, 0, p, described, e);
  lsph_grid_free(&thick);
  return st;
}
