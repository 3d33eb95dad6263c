/* 2D releases: an interval [s1, s2] along the profile with a thickness,
 * columns in the (x, z) plane. The described area is (s2 - s1) x thickness
 * for a vertical thickness, or thickness x the profile's length between s1
 * and s2 when it is measured along the normal. */
#include <math.h>

#include "seed_internal.h"

/* Length of the piecewise-linear profile between s1 and s2. */
static double profile_length(const lsph_heightfield *t, double s1, double s2) {
  double len = 0;
  for (size_t k = 0; k + 1 < t->np; k++) {
    double a = t->s[k] > s1 ? t->s[k] : s1, b = t->s[k + 1] < s2 ? t->s[k + 1] : s2;
    if (b <= a) continue;
    double g = (t->z[k + 1] - t->z[k]) / (t->s[k + 1] - t->s[k]);
    len += (b - a) * sqrt(1 + g * g);
  }
  return len;
}

int seed_range(const seed_context *c, const lsph_source *s, seed_particles *p,
               double *described, lsph_error *e) {
  const lsph_heightfield *t = c->terrain;
  const double dp = t->dp;
  *described = 0;
  if (t->dim != 2)
    return lsph_fail(e, LSPH_EUSAGE, "--release-range: needs a 2D (profile) boundary "
                     "file; %s is 3D", t->name);
  double s1 = s->range[0], s2 = s->range[1];
  if (!(s2 > s1))
    return lsph_fail(e, LSPH_EUSAGE, "--release-range: S1 %g must be less than S2 %g", s1,
                     s2);
  if (!(s->thickness > 0))
    return lsph_fail(e, LSPH_EUSAGE, "--release-range %g,%g: thickness %g m must be "
                     "positive", s1, s2, s->thickness);
  double lo = t->s[0], hi = t->s[t->np - 1];
  if (s1 < lo || s2 > hi)
    return lsph_fail(e, LSPH_EDATA, "--release-range %g,%g: outside the profile of %s "
                     "(%g to %g m)", s1, s2, t->name, lo, hi);
  int32_t mat;
  int st = seed_source_material(c, s, &mat, e);
  if (st) return st;
  long i0, i1;
  seed_lattice_range(s1, s2, dp, &i0, &i1);
  for (long i = i0; i <= i1 && st == LSPH_OK; i++) {
    double x = seed_lattice_coord(i, dp);
    double h = s->thickness;
    if (c->options->normal_thickness) h /= lsph_heightfield_nz(t, x, 0);
    if (isnan(lsph_heightfield_z(t, x, 0))) continue;
    st = seed_fill_column(p, t, i, 0, seed_column_layers(h, dp), mat, c->index);
    if (st) st = seed_particles_error(p, "--release-range", dp, st, e);
  }
  *described = s->thickness *
               (c->options->normal_thickness ? profile_length(t, s1, s2) : s2 - s1);
  return st;
}
