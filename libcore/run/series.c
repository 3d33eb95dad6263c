/* Time series and maxima of a run (docs/solver.md, docs/file-format.md). */
#include "series.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int sph_series_add(sph_series *s, const lsph_sim_stats *st) {
  if (s->n == s->cap) {
    size_t c = s->cap ? 2 * s->cap : 1024;
    for (int k = 0; k < SER_N; k++) {
      double *q = realloc(s->col[k], c * sizeof *q);
      if (!q) return -1;
      s->col[k] = q;
    }
    s->cap = c;
  }
  double v[SER_N] = {st->time, st->dt, st->dt_limit, st->kinetic_energy, st->max_speed,
                     st->front, st->rear, st->front_speed, st->rear_speed, st->mass,
                     st->paired_share, st->terrain_held, st->obstacle_force[0],
                     st->obstacle_force[1],
                     st->obstacle_force[2]};
  for (int k = 0; k < SER_N; k++) s->col[k][s->n] = v[k];
  s->n++;
  return 0;
}

void sph_series_free(sph_series *s) {
  for (int k = 0; k < SER_N; k++) free(s->col[k]);
  memset(s, 0, sizeof *s);
}

static const struct {
  const char *name, *units, *desc;
} series_cols[SER_FX] = {
  {"time", "s", "simulated time of the recorded state"},
  {"dt", "s", "time step taken from this state (paper eq 28)"},
  {"dt_limit", "1", "limit that bound the step: 0 CFL, 1 viscous, 2 force"},
  {"kinetic_energy", "J (J/m in 2D)", "total kinetic energy of the fluid"},
  {"max_speed", "m/s", "largest particle speed"},
  {"front_position", "m", "largest projection of a particle on the travel direction"},
  {"rear_position", "m", "smallest projection of a particle on the travel direction"},
  {"front_speed", "m/s", "mean velocity along the travel direction of particles within dp of the front"},
  {"rear_speed", "m/s", "mean velocity along the travel direction of particles within dp of the rear"},
  {"mass", "kg (kg/m in 2D)", "total fluid mass"},
  {"paired_share", "1",
   "share of the fluid particles closer than dp/4 to a fluid neighbour (pairing)"},
  {"terrain_held", "1",
   "fluid particles put back on the terrain surface in the step before this state"},
};

int sph_series_write(const sph_series *s, lsph_file *f, lsph_error *e) {
  int rc;
  lsph_file_remove(f, "/run/series", e);
  if ((rc = lsph_file_make_group(f, "/run/series", e))) return rc;
  size_t d1[1] = {s->n};
  double empty = 0;
  for (int k = 0; k < SER_FX; k++) {
    char p[128];
    snprintf(p, sizeof p, "/run/series/%s", series_cols[k].name);
    if ((rc = lsph_file_write_array(f, p, LSPH_F64, 1, d1, s->n ? s->col[k] : &empty,
                                    series_cols[k].units, series_cols[k].desc, e)))
      return rc;
  }
  double *force = malloc((s->n ? s->n : 1) * 3 * sizeof *force);
  if (!force) return lsph_fail(e, LSPH_ENOMEM, "series: out of memory");
  for (size_t i = 0; i < s->n; i++)
    for (int d = 0; d < 3; d++) force[3 * i + d] = s->col[SER_FX + d][i];
  size_t d2[2] = {s->n, 3};
  rc = lsph_file_write_array(f, "/run/series/obstacle_force", LSPH_F64, 2, d2, force,
                             "N (N/m in 2D)", "force of the flow on obstacle boundaries (kind 1)", e);
  free(force);
  return rc;
}

int sph_series_read(sph_series *s, lsph_file *f, lsph_error *e) {
  memset(s, 0, sizeof *s);
  size_t dims[2];
  void *buf = NULL;
  int rc = lsph_file_read_array(f, "/run/series/time", LSPH_F64, 1, dims, &buf, e);
  if (rc) return rc;
  size_t n = dims[0];
  free(buf);
  for (int k = 0; k < SER_N; k++) {
    s->col[k] = calloc(n + 1, sizeof(double));
    if (!s->col[k]) return lsph_fail(e, LSPH_ENOMEM, "series: out of memory");
  }
  s->n = n;
  s->cap = n + 1;
  for (int k = 0; k < SER_FX; k++) {
    char p[128];
    snprintf(p, sizeof p, "/run/series/%s", series_cols[k].name);
    if ((k == SER_PAIRED || k == SER_HELD) && !lsph_file_has(f, p))
      continue; /* files before them: zeros */
    if ((rc = lsph_file_read_array(f, p, LSPH_F64, 1, dims, &buf, e))) return rc;
    if (n) memcpy(s->col[k], buf, n * sizeof(double));
    free(buf);
  }
  if ((rc = lsph_file_read_array(f, "/run/series/obstacle_force", LSPH_F64, 2, dims, &buf, e)))
    return rc;
  for (size_t i = 0; i < n; i++)
    for (int d = 0; d < 3; d++) s->col[SER_FX + d][i] = ((double *)buf)[3 * i + d];
  free(buf);
  return LSPH_OK;
}

int sph_maxima_init(sph_maxima *m, lsph_file *f, const double origin[3], lsph_error *e) {
  memset(m, 0, sizeof *m);
  if (!lsph_file_has(f, "/terrain/elevation")) return LSPH_OK;
  int rc = lsph_file_read_grid(f, "/terrain/elevation", &m->elev, e);
  if (rc) return rc;
  if (m->elev.gt[2] != 0 || m->elev.gt[4] != 0) {
    lsph_grid_free(&m->elev);
    return LSPH_OK; /* rotated grids: no maxima */
  }
  size_t n = (size_t)m->elev.nx * (size_t)m->elev.ny;
  m->depth = malloc(n * sizeof(double));
  m->speed = malloc(n * sizeof(double));
  m->pressure = malloc(n * sizeof(double));
  m->arrival = malloc(n * sizeof(double));
  if (!m->depth || !m->speed || !m->pressure || !m->arrival) {
    sph_maxima_free(m);
    return lsph_fail(e, LSPH_ENOMEM, "maxima: out of memory for %zu cells", n);
  }
  for (size_t i = 0; i < n; i++) m->depth[i] = m->speed[i] = m->pressure[i] = m->arrival[i] = NAN;
  memcpy(m->origin, origin, sizeof m->origin);
  m->on = 1;
  return LSPH_OK;
}

static long cell_of(const sph_maxima *m, double X, double Y) {
  const double *gt = m->elev.gt;
  long col = (long)floor((X - gt[0]) / gt[1]);
  long row = (long)floor((Y - gt[3]) / gt[5]);
  if (col < 0 || row < 0 || col >= m->elev.nx || row >= m->elev.ny) return -1;
  return row * m->elev.nx + col;
}

/* The terrain's elevation (CRS metres) under CRS point (X, Y) and the
 * vertical component of its upward unit normal there, from the bilinear
 * surface between cell centres (the one dem2bnd places the boundary on and
 * seed stands its columns on), its slope by central differences over one
 * cell (one-sided at the grid's edge, as lsph_heightfield_nz). */
static double terrain_at(const lsph_grid *g, double X, double Y, double *nz) {
  double z0 = lsph_grid_sample(g, X, Y);
  *nz = NAN;
  if (isnan(z0)) return NAN;
  double h[2] = {g->gt[1], -g->gt[5]}, s[2];
  for (int d = 0; d < 2; d++) {
    double zp = d ? lsph_grid_sample(g, X, Y + h[1]) : lsph_grid_sample(g, X + h[0], Y);
    double zm = d ? lsph_grid_sample(g, X, Y - h[1]) : lsph_grid_sample(g, X - h[0], Y);
    if (!isnan(zp) && !isnan(zm)) s[d] = (zp - zm) / (2 * h[d]);
    else if (!isnan(zp)) s[d] = (zp - z0) / h[d];
    else if (!isnan(zm)) s[d] = (z0 - zm) / h[d];
    else s[d] = 0;
  }
  *nz = 1.0 / sqrt(1.0 + s[0] * s[0] + s[1] * s[1]);
  return z0;
}

/* Per cell: depth, the largest over the particles in it of the flow depth
 * normal to the terrain at the particle: (its top z + dp/2 above the
 * terrain under it) x n_z, n_z the vertical component of the terrain's
 * unit normal there (the top particle of a column of vertical thickness h
 * on a slope theta gives h cos theta, the layer's normal thickness, however
 * large and steep the cell); pressure, the largest compressive particle
 * pressure max(p, 0) (tension counts as 0: docs/post.md). */
void sph_maxima_update(sph_maxima *m, const lsph_fluid *fl, double dp, double time) {
  if (!m->on) return;
  for (size_t i = 0; i < fl->n; i++) {
    double X = fl->x[i] + m->origin[0], Y = fl->y[i] + m->origin[1];
    long c = cell_of(m, X, Y);
    if (c < 0) continue;
    double nz, zt = terrain_at(&m->elev, X, Y, &nz);
    double d = (fl->z[i] + m->origin[2] + 0.5 * dp - zt) * nz;
    if (d < 0) d = 0;
    if (!isnan(d) && !(m->depth[c] >= d)) m->depth[c] = d;
    double v = sqrt(fl->vx[i] * fl->vx[i] + fl->vy[i] * fl->vy[i] + fl->vz[i] * fl->vz[i]);
    if (!(m->speed[c] >= v)) m->speed[c] = v;
    double p = fl->p[i] > 0 ? fl->p[i] : 0.0;
    if (!(m->pressure[c] >= p)) m->pressure[c] = p;
    if (isnan(m->arrival[c])) m->arrival[c] = time;
  }
}

static int write_one(const sph_maxima *m, lsph_file *f, const char *path, double *v,
                     const char *units, const char *desc, lsph_error *e) {
  lsph_grid g = m->elev;
  g.z = v;
  return lsph_file_write_grid(f, path, &g, units, desc, e);
}

int sph_maxima_write(const sph_maxima *m, lsph_file *f, lsph_error *e) {
  if (!m->on) return LSPH_OK;
  int rc;
  lsph_file_remove(f, "/run/maxima", e);
  if ((rc = lsph_file_make_group(f, "/run/maxima", e))) return rc;
  if ((rc = write_one(m, f, "/run/maxima/max_depth", m->depth, "m",
                      "largest flow depth normal to the terrain (a particle's top above the terrain under it, times the normal's vertical component)", e)) ||
      (rc = write_one(m, f, "/run/maxima/max_speed", m->speed, "m/s", "largest particle speed", e)) ||
      (rc = write_one(m, f, "/run/maxima/max_pressure", m->pressure, "Pa", "largest compressive particle pressure, max(p, 0)", e)) ||
      (rc = write_one(m, f, "/run/maxima/arrival_time", m->arrival, "s",
                      "first time a particle was over the cell", e)))
    return rc;
  return LSPH_OK;
}

int sph_maxima_read(sph_maxima *m, lsph_file *f, lsph_error *e) {
  if (!m->on || !lsph_file_has(f, "/run/maxima/max_depth")) return LSPH_OK;
  const char *names[4] = {"max_depth", "max_speed", "max_pressure", "arrival_time"};
  double *dst[4] = {m->depth, m->speed, m->pressure, m->arrival};
  size_t n = (size_t)m->elev.nx * (size_t)m->elev.ny;
  for (int k = 0; k < 4; k++) {
    char p[128];
    snprintf(p, sizeof p, "/run/maxima/%s", names[k]);
    lsph_grid g = {0};
    int rc = lsph_file_read_grid(f, p, &g, e);
    if (rc) return rc;
    if ((size_t)g.nx * (size_t)g.ny == n) memcpy(dst[k], g.z, n * sizeof(double));
    lsph_grid_free(&g);
  }
  return LSPH_OK;
}

void sph_maxima_free(sph_maxima *m) {
  lsph_grid_free(&m->elev);
  free(m->depth);
  free(m->speed);
  free(m->pressure);
  free(m->arrival);
  memset(m, 0, sizeof *m);
}
