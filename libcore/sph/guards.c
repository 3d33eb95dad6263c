/* Blow-up detection. A state is refused when a value is not finite, a
 * density leaves the band |rho/rho0 - 1| <= density_band, a particle is more
 * than dp/2 behind the first layer of the boundary next to it (more than one
 * spacing below the wall surface, which lies half a spacing above that
 * layer: it went through; next to the terrain of a scene whose terrain is a
 * height function, more than dp/2 below that surface, which the terrain
 * hold keeps it above: an actual failure, not a rough cell's nearest
 * particle), or a particle leaves the domain (the boundary's box widened by
 * two kernel supports sideways and one below; no limit above). The message
 * names the step, the time, the particle (its row in /fluid) and the cause;
 * the lowest row is named when several fail. Every guard fails with
 * LSPH_EBLOWUP (lsph/status.h), which the driver tells from other errors.
 *
 * A run is also stopped when its time step collapses: when the viscous or
 * the force limit of eq (28) gives a step below dt_floor (1e-6) of the
 * sound-speed step cfl h / (c + |v|), the run would need a million times the
 * steps of the weakly compressible scheme it is (a viscosity far above the
 * material's, or an acceleration that is already a blow-up). The particle
 * named is the one with the largest kinematic viscosity or acceleration.
 *
 * Pairing (the tensile or pairing instability) is measured on every state:
 * the share of the fluid particles closer than dp/4 to a fluid neighbour
 * (sph_pairing; recorded in the series, warned of by lsph_run_file above
 * 10%). At the default h = 1.3 dp the cubic spline draws a resting tank's
 * particles to about 0.45 dp of a partner and no closer; beyond h = 1.5 dp it
 * collapses them onto each other (docs/stability.md), and deposits on
 * terrain pair in places even at 1.3 dp. The run is stopped for it only when
 * asked (pairing_limit > 0: more than that share paired); the particle named
 * is the one with the closest neighbour. */
#include <math.h>
#include <stdio.h>

#include "state.h"
#include "plasticity.h"

static int blow_up(lsph_sim *s, size_t i, const char *cause, lsph_error *e) {
  const sph_fluid_state *f = &s->f;
  return lsph_fail(e, LSPH_EBLOWUP,
                   "blow-up at step %ld, t = %.6g s: fluid particle %lld %s "
                   "(at %.4g, %.4g, %.4g)",
                   s->steps, s->time, (long long)f->id[i], cause, f->x[i], f->y[i],
                   f->z[i]);
}

int sph_guard_finite(lsph_sim *s, const char *stage, lsph_error *e) {
  const sph_fluid_state *f = &s->f;
  size_t bad = (size_t)-1;
  int why = 0;
  for (size_t i = 0; i < f->n; i++) {
    int w = 0;
    if (!isfinite(f->x[i]) || !isfinite(f->y[i]) || !isfinite(f->z[i]) ||
        !isfinite(f->vx[i]) || !isfinite(f->vy[i]) || !isfinite(f->vz[i]) ||
        !isfinite(f->rho[i]))
      w = 1;
    else if (s->has_domain &&
             (f->x[i] < s->dom_lo[0] || f->x[i] > s->dom_hi[0] ||
              f->y[i] < s->dom_lo[1] || f->y[i] > s->dom_hi[1] || f->z[i] < s->dom_lo[2]))
      w = 2;
    if (w && (bad == (size_t)-1 || f->id[i] < f->id[bad])) {
      bad = i;
      why = w;
    }
  }
  if (bad == (size_t)-1) return LSPH_OK;
  char cause[192];
  snprintf(cause, sizeof cause, "%s%s%s",
           why == 1 ? "has a non-finite position, velocity or density"
                    : "left the domain (past the edge of the boundary as built: a wider "
                      "window or reach keeps the flow on the terrain)",
           stage ? " in the " : "", stage ? stage : "");
  return blow_up(s, bad, cause, e);
}

/* Whether fluid particle i went through the boundary: more than dp/2
 * behind the first layer of the nearest surface particle (gap = -dp/2:
 * more than dp below the wall's surface); next to the terrain of a scene
 * whose terrain is a height function (terrain_hold.c), more than dp/2 below
 * that surface instead, measured along the vertical, which a rough DEM's
 * nearest particle does not misjudge. */
static int through_ground(const lsph_sim *s, size_t i, double gap) {
  const sph_fluid_state *f = &s->f;
  if (s->terrain && f->wall_kind[i] == LSPH_BND_TERRAIN) {
    double zs = lsph_heightfield_z(s->terrain, f->x[i], f->y[i]);
    if (!isnan(zs)) return f->z[i] < zs - 0.5 * s->dp;
  }
  return f->wall_gap[i] < gap;
}

int sph_guard_state(lsph_sim *s, lsph_error *e) {
  const sph_fluid_state *f = &s->f;
  const double band = s->c.density_band, gap = -0.5 * s->dp;
  size_t bad = (size_t)-1;
  int why = 0;
  for (size_t i = 0; i < f->n; i++) {
    int w = 0;
    double r = f->rho[i] / sph_rho_ref(s, i) - 1.0;
    if (!isfinite(f->ax[i]) || !isfinite(f->ay[i]) || !isfinite(f->az[i]) ||
        !isfinite(f->drho[i]) || !isfinite(f->p[i]))
      w = 1;
    else if (fabs(r) > band)
      w = 2;
    else if (through_ground(s, i, gap))
      w = 3;
    if (w && (bad == (size_t)-1 || f->id[i] < f->id[bad])) {
      bad = i;
      why = w;
    }
  }
  if (bad == (size_t)-1) return LSPH_OK;
  char cause[128];
  if (why == 1)
    snprintf(cause, sizeof cause, "has a non-finite acceleration or pressure");
  else if (why == 2)
    snprintf(cause, sizeof cause, "has density %.4g kg/m^3, outside %.3g%% of rho0",
             f->rho[bad], 100.0 * band);
  else if (s->terrain && f->wall_kind[bad] == LSPH_BND_TERRAIN &&
           !isnan(lsph_heightfield_z(s->terrain, f->x[bad], f->y[bad])))
    snprintf(cause, sizeof cause, "went through the terrain (%.3g m below its surface)",
             lsph_heightfield_z(s->terrain, f->x[bad], f->y[bad]) - f->z[bad]);
  else
    snprintf(cause, sizeof cause, "went through the boundary (%.3g m behind its surface)",
             -f->wall_gap[bad]);
  return blow_up(s, bad, cause, e);
}

int sph_guard_time_step(lsph_sim *s, lsph_error *e) {
  if (s->dt_limit == LSPH_DT_CFL || !(s->c.dt_floor > 0)) return LSPH_OK;
  const double sound = s->c.cfl * s->k.h / (s->max_c + s->max_v);
  if (s->dt >= s->c.dt_floor * sound) return LSPH_OK;
  const sph_fluid_state *f = &s->f;
  const int visc = s->dt_limit == LSPH_DT_VISCOUS;
  size_t worst = 0;
  double top = -1;
  for (size_t i = 0; i < f->n; i++) {
    double v = visc ? f->mu[i] / f->rho[i]
                    : f->ax[i] * f->ax[i] + f->ay[i] * f->ay[i] + f->az[i] * f->az[i];
    if (v > top) top = v, worst = i;
  }
  char cause[192];
  if (visc)
    snprintf(cause, sizeof cause,
             "has kinematic viscosity %.3g m^2/s: the time step collapsed to %.3g s, "
             "below %g of the sound-speed step %.3g s",
             top, s->dt, s->c.dt_floor, sound);
  else
    snprintf(cause, sizeof cause,
             "has acceleration %.3g m/s^2: the time step collapsed to %.3g s, "
             "below %g of the sound-speed step %.3g s",
             sqrt(top), s->dt, s->c.dt_floor, sound);
  return blow_up(s, worst, cause, e);
}

void sph_pairing(const lsph_sim *s, size_t *paired, size_t *closest) {
  const sph_fluid_state *f = &s->f;
  const double close2 = 0.0625 * s->dp * s->dp; /* (dp/4)^2 */
  size_t n = 0, worst = 0;
  for (size_t i = 0; i < f->n; i++) {
    if (f->near2[i] < close2) n++;
    if (f->near2[i] < f->near2[worst] ||
        (f->near2[i] == f->near2[worst] && f->id[i] < f->id[worst]))
      worst = i;
  }
  *paired = n;
  *closest = worst;
}

int sph_guard_pairing(lsph_sim *s, lsph_error *e) {
  if (!(s->c.pairing_limit > 0)) return LSPH_OK;
  const sph_fluid_state *f = &s->f;
  size_t paired, worst;
  sph_pairing(s, &paired, &worst);
  if ((double)paired <= s->c.pairing_limit * (double)f->n) return LSPH_OK;
  char cause[256];
  snprintf(cause, sizeof cause,
           "is %.3g dp from its nearest neighbour: %zu of %zu fluid particles (%.3g%%) sit "
           "closer than dp/4 to a neighbour, above the pairing limit of %.3g%% (pairing "
           "instability: --kernel wendland or a smaller --h-factor)",
           sqrt(f->near2[worst]) / s->dp, paired, f->n, 100.0 * (double)paired / (double)f->n,
           100.0 * s->c.pairing_limit);
  return blow_up(s, worst, cause, e);
}
