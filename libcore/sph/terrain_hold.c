/* The terrain holds (docs/solver.md, "Terrain that holds"). A scene on a
 * DEM carries its terrain as a height function z(x, y) (lsph/heightfield.h:
 * the bilinear surface lsph-dem2bnd placed its particles on, or the 2D
 * profile). The wall's pressure alone lets particles through where the DEM
 * is rougher than the spacing resolves (gullies, cliffs, single-cell spikes:
 * docs/stability.md), so after every step a fluid particle whose centre
 * lies below the surface is put back on it, along the vertical, and loses
 * the part of its velocity that points into the terrain (along the
 * surface's upward normal n: v -= min(v.n, 0) n); that normal impulse
 * comes with Coulomb's friction, the tangential speed reduced by at most
 * tan(phi_b) times the normal speed taken away (phi_b the basal friction
 * angle, the material's phi unless given; none with --free-slip, or when
 * no terrain particle carries friction: lsph-dem2bnd --free-slip), so that
 * the support the hold gives the mass has the friction the wall's would
 * have. The particles so held are counted
 * (the series' terrain_held, the run's totals), so that a user sees when the
 * terrain was too rough for the spacing. Obstacles and walls are not height
 * functions and keep the wall condition alone; particles off the terrain's
 * extent are left to the domain guard. */
#include <math.h>
#include <stdlib.h>

#include "state.h"

void sph_terrain_hold(lsph_sim *s) {
  s->terrain_held = 0;
  const lsph_heightfield *t = s->terrain;
  if (!t) return;
  sph_fluid_state *f = &s->f;
  const int slip = s->c.free_slip || s->terrain_slip;
  size_t held = 0;
#pragma omp parallel for schedule(static) reduction(+ : held)
  for (size_t i = 0; i < f->n; i++) {
    if (f->frozen[i]) continue;
    double zs = lsph_heightfield_z(t, f->x[i], f->y[i]);
    if (!(f->z[i] < zs)) continue; /* above, or off the terrain (NaN) */
    double n[3];
    if (lsph_heightfield_normal(t, f->x[i], f->y[i], n)) continue;
    f->z[i] = zs;
    double vn = f->vx[i] * n[0] + f->vy[i] * n[1] + f->vz[i] * n[2];
    if (vn < 0.0) {
      f->vx[i] -= vn * n[0];
      f->vy[i] -= vn * n[1];
      f->vz[i] -= vn * n[2];
      /* Coulomb friction on the impulse: the tangential speed drops by at
       * most tan(phi_b) times the normal speed taken away */
      double vt = sqrt(f->vx[i] * f->vx[i] + f->vy[i] * f->vy[i] + f->vz[i] * f->vz[i]);
      double dv = -vn * (slip ? 0.0 : s->mat[f->mat[i]].tan_phi_basal);
      double r = vt > dv ? 1.0 - dv / vt : 0.0;
      f->vx[i] *= r;
      f->vy[i] *= r;
      f->vz[i] *= r;
    }
    held++;
  }
  s->terrain_held = held;
  if (held) {
    s->terrain_held_total += (double)held;
    s->terrain_held_steps++;
  }
}

int lsph_sim_set_terrain(lsph_sim *s, lsph_heightfield *t) {
  if (s->terrain) {
    lsph_heightfield_free(s->terrain);
    free(s->terrain);
  }
  s->terrain = NULL;
  if (!t) return LSPH_OK;
  s->terrain = malloc(sizeof *s->terrain);
  if (!s->terrain) return LSPH_ENOMEM;
  *s->terrain = *t; /* the sim owns it from now on */
  /* a free-slip terrain (lsph-dem2bnd --free-slip): no friction on the hold */
  s->terrain_slip = 1;
  for (size_t j = 0; j < s->b.n; j++)
    if (s->b.kind[j] == LSPH_BND_TERRAIN && s->b.friction[j]) {
      s->terrain_slip = 0;
      break;
    }
  return LSPH_OK;
}
