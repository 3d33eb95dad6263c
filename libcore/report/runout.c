/* Run-out (crown to toe), fall height and the Fahrboeschung; the travel of
 * the centre of mass; and the figures of the time series: front and rear
 * travel and speed, peak speed, duration to rest. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "post_internal.h"

static const double deg_per_rad = 57.29577951308232;

/* CRS coordinates of a local point: 3D adds the origin; 2D maps the distance
 * along the profile onto the profile's vertices. */
static void to_crs(const post_run *run, const double p[3], double out[3]) {
  if (run->meta.dim == 3) {
    for (int k = 0; k < 3; k++) out[k] = p[k] + run->meta.origin[k];
    return;
  }
  size_t n = run->nprofile, i = 0;
  const double *s = run->prof_s;
  while (i + 2 < n && s[i + 1] < p[0]) i++;
  double f = (p[0] - s[i]) / (s[i + 1] - s[i]);
  out[0] = run->prof_x[i] + f * (run->prof_x[i + 1] - run->prof_x[i]);
  out[1] = run->prof_y[i] + f * (run->prof_y[i + 1] - run->prof_y[i]);
  out[2] = p[2] + run->meta.origin[2];
}

static void centre_of_mass(const lsph_fluid *f, double c[3]) {
  double m = 0.0, x = 0.0, y = 0.0, z = 0.0;
  for (size_t i = 0; i < f->n; i++) {
    m += f->m[i];
    x += f->m[i] * f->x[i];
    y += f->m[i] * f->y[i];
    z += f->m[i] * f->z[i];
  }
  c[0] = m > 0 ? x / m : NAN;
  c[1] = m > 0 ? y / m : NAN;
  c[2] = m > 0 ? z / m : NAN;
}

void post_runout(const post_run *run, const post_deposit *d, lsph_report *r) {
  const lsph_fluid *a = &run->initial, *s = &run->state;
  const double tol = 1e-3 * run->meta.spacing;
  double zmax = -INFINITY;
  for (size_t i = 0; i < a->n; i++)
    if (a->z[i] > zmax) zmax = a->z[i];
  double crown[3] = {0, 0, 0};
  size_t nc = 0;
  for (size_t i = 0; i < a->n; i++)
    if (a->z[i] >= zmax - tol) {
      crown[0] += a->x[i];
      crown[1] += a->y[i];
      crown[2] += a->z[i];
      nc++;
    }
  for (int k = 0; k < 3; k++) crown[k] = nc ? crown[k] / (double)nc : NAN;

  /* the farthest deposit particle; of equally far ones the lowest */
  double best = -1.0;
  size_t toe = 0;
  for (size_t i = 0; i < s->n; i++) {
    if (!d->particle[i]) continue;
    double dx = s->x[i] - crown[0], dy = s->y[i] - crown[1];
    double dist = sqrt(dx * dx + dy * dy);
    if (dist > best + tol || (dist >= best - tol && s->z[i] < s->z[toe])) {
      best = dist;
      toe = i;
    }
  }
  to_crs(run, crown, r->crown);
  if (best >= 0.0) {
    double tp[3] = {s->x[toe], s->y[toe], s->z[toe]};
    to_crs(run, tp, r->toe);
    r->runout_m = best;
    r->fall_height_m = crown[2] - s->z[toe];
    r->h_over_l = best > 0.0 ? r->fall_height_m / best : NAN;
    r->fahrboeschung_deg = atan2(r->fall_height_m, best) * deg_per_rad;
  } else {
    r->toe[0] = r->toe[1] = r->toe[2] = NAN;
    r->runout_m = r->fall_height_m = r->h_over_l = r->fahrboeschung_deg = NAN;
  }

  double c0[3], c1[3];
  centre_of_mass(a, c0);
  centre_of_mass(s, c1);
  r->com_travel_m = hypot(c1[0] - c0[0], c1[1] - c0[1]);
  r->com_drop_m = c0[2] - c1[2];
  r->com_angle_deg = r->com_travel_m > 0.0
                         ? atan2(r->com_drop_m, r->com_travel_m) * deg_per_rad
                         : NAN;
}

static double max_abs(const double *v, size_t n) {
  double m = NAN;
  for (size_t i = 0; v && i < n; i++)
    if (isfinite(v[i]) && !(fabs(v[i]) <= m)) m = fabs(v[i]);
  return m;
}

void post_series(const post_run *run, double rest_fraction, lsph_report *r) {
  size_t n = run->nseries;
  r->front_travel_m = run->front && n ? run->front[n - 1] - run->front[0] : NAN;
  r->rear_travel_m = run->rear && n ? run->rear[n - 1] - run->rear[0] : NAN;
  r->max_front_speed_m_s = max_abs(run->front_speed, n);
  r->max_rear_speed_m_s = max_abs(run->rear_speed, n);
  r->max_speed_m_s = max_abs(run->max_speed, n);
  r->end_time_s = run->end_time;
  snprintf(r->run_status, sizeof r->run_status, "%s", run->run_status);
  r->terrain_held = run->terrain_held[0];
  r->terrain_held_steps = run->terrain_held[1];
  r->duration_s = NAN;
  r->duration_basis[0] = '\0';
  if (run->ke && n) {
    double peak = 0.0;
    for (size_t i = 0; i < n; i++)
      if (run->ke[i] > peak) peak = run->ke[i];
    /* the first time after which the energy stays below the criterion */
    size_t j = n;
    while (j > 0 && run->ke[j - 1] < rest_fraction * peak) j--;
    if (peak <= 0.0) {
      r->duration_s = run->t[0];
      snprintf(r->duration_basis, sizeof r->duration_basis, "kinetic-energy");
    } else if (j < n) {
      r->duration_s = run->t[j];
      snprintf(r->duration_basis, sizeof r->duration_basis, "kinetic-energy");
    }
  }
  if (isnan(r->duration_s) && isfinite(run->end_time)) {
    r->duration_s = run->end_time;
    snprintf(r->duration_basis, sizeof r->duration_basis, "%s",
             !strcmp(run->run_status, "rest") ? "solver-rest" : "end-time");
  }
}
