/* Boundary particles over a heightfield, spaced dp along the surface.
 *
 * The surface z(x, y) is the bilinear interpolant of the grid. Particles are
 * laid out in a plan frame (u, v) turned by an angle phi chosen so that the
 * surface slopes along u and v are as nearly independent as possible (the
 * frame lines up with the dominant slope direction, modulo 90 degrees):
 *
 *  - columns u_k every h (a fraction of the cell and of dp) are marched in v,
 *    integrating the arc length of the profile z(u_k, v); row j is where
 *    that arc length reaches j dp, so consecutive rows are dp apart over the
 *    surface;
 *  - each row, a curve through the columns' crossings, is marched in u,
 *    integrating the 3D arc length, and a particle is placed every dp.
 *
 * On a plane the rows are straight and the particles form a square lattice
 * of side dp over the surface (the frame puts u along the dip or strike).
 * Where there is no data the march counts plan distance, so the rows stay
 * consistent across holes; no particle is placed there.
 *
 * Layers 1.. sit k dp below each surface particle along its normal. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lsph/terrain.h"

/* rows marched together (their columns advance in one parallel loop, then
 * the rows are marched in parallel) */
#define ROW_BATCH 32

int lsph_terrain_in_region(const lsph_terrain_options *o, double x, double y) {
  if (o->footprint && o->footprint->n && !lsph_polygons_contain(o->footprint, x, y))
    return 0;
  if (o->clip && o->clip->n && !lsph_polygons_contain(o->clip, x, y)) return 0;
  return 1;
}

static inline double cell_x(const lsph_grid *g, int c) {
  return g->gt[0] + (c + 0.5) * g->gt[1];
}
static inline double cell_y(const lsph_grid *g, int r) {
  return g->gt[3] + (r + 0.5) * g->gt[5];
}

size_t lsph_grid_count_nodata(const lsph_grid *g, const lsph_terrain_options *o) {
  size_t count = 0;
#pragma omp parallel for reduction(+ : count) schedule(dynamic, 16)
  for (int r = 0; r < g->ny; r++)
    for (int c = 0; c < g->nx; c++)
      if (isnan(lsph_grid_at(g, c, r)) &&
          lsph_terrain_in_region(o, cell_x(g, c), cell_y(g, r)))
        count++;
  return count;
}

double lsph_terrain_estimate(const lsph_grid *g, const lsph_terrain_options *o,
                             double *surface_area) {
  double ca = fabs(g->gt[1] * g->gt[5]);
  /* a sum per row, then the rows in order: the same bits on any number of
   * threads */
  double *row = calloc(g->ny > 0 ? (size_t)g->ny : 1, sizeof *row);
  double area = 0.0;
  if (!row) return NAN;
#pragma omp parallel for schedule(dynamic, 16)
  for (int r = 0; r < g->ny; r++)
    for (int c = 0; c < g->nx; c++) {
      if (isnan(lsph_grid_at(g, c, r))) continue;
      double x = cell_x(g, c), y = cell_y(g, r), gr[2];
      if (!lsph_terrain_in_region(o, x, y)) continue;
      if (lsph_grid_gradient(g, x, y, gr)) continue;
      row[r] += ca * sqrt(1.0 + gr[0] * gr[0] + gr[1] * gr[1]);
    }
  for (int r = 0; r < g->ny; r++) area += row[r];
  free(row);
  if (surface_area) *surface_area = area;
  double dp = o->spacing;
  return area / (dp * dp) * (o->layers > 0 ? o->layers : 1);
}

double lsph_memory_limit(void) {
  long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || size <= 0) return 4.0 * 1024 * 1024 * 1024;
  return 0.5 * (double)pages * (double)size;
}

/* The plan frame: angle phi of the u axis, chosen to minimise the sum over
 * cells of (z_u z_v)^2, i.e. maximise sum |g|^4 cos(4 (psi - phi)) with psi
 * the gradient direction: 4 phi = atan2(S, C). Terrain without a dominant
 * direction (|(C, S)| small against sum |g|^4) keeps the grid's axes. */
static double frame_angle(const lsph_grid *g) {
  double C = 0.0, S = 0.0, W = 0.0;
  double dx = g->gt[1], dy = g->gt[5];
  /* sums per row, then the rows in order: the same angle, to the last bit,
   * on any number of threads */
  double *row = calloc(3 * (g->ny > 0 ? (size_t)g->ny : 1), sizeof *row);
  if (!row) return 0.0;
#pragma omp parallel for schedule(static)
  for (int r = 1; r < g->ny - 1; r++)
    for (int c = 1; c < g->nx - 1; c++) {
      double a = (lsph_grid_at(g, c + 1, r) - lsph_grid_at(g, c - 1, r)) / (2 * dx);
      double b = (lsph_grid_at(g, c, r + 1) - lsph_grid_at(g, c, r - 1)) / (2 * dy);
      if (isnan(a) || isnan(b)) continue;
      double a2 = a * a, b2 = b * b;
      row[3 * r] += (a2 - b2) * (a2 - b2) - 4.0 * a2 * b2;
      row[3 * r + 1] += 4.0 * a * b * (a2 - b2);
      row[3 * r + 2] += (a2 + b2) * (a2 + b2);
    }
  for (int r = 1; r < g->ny - 1; r++) C += row[3 * r], S += row[3 * r + 1], W += row[3 * r + 2];
  free(row);
  if (!(W > 0.0) || hypot(C, S) < 1e-3 * W) return 0.0;
  double phi = 0.25 * atan2(S, C);
  if (fabs(phi) < 1e-12) phi = 0.0;
  return phi;
}

typedef struct frame {
  double xc, yc, cs, sn;
} frame;

static inline void frame_xy(const frame *f, double u, double v, double *x, double *y) {
  *x = f->xc + u * f->cs - v * f->sn;
  *y = f->yc + u * f->sn + v * f->cs;
}

/* The surface the marches measure arc length on: the grid with its holes
 * filled (harmonic fill, so a plane stays a plane) and extended linearly
 * past the hull of cell centres. Rows thus run on unbroken across holes
 * and edges; particles themselves are placed only where the grid has
 * data. */
typedef struct metric_surface {
  lsph_grid g;        /* filled copy (z only; crs not kept) */
  double x0, x1, y0, y1; /* the hull of cell centres, a hair inside */
} metric_surface;

static int surface_make(const lsph_grid *src, metric_surface *m) {
  memset(m, 0, sizeof *m);
  int nx = src->nx, ny = src->ny;
  size_t n = (size_t)nx * (size_t)ny;
  m->g.nx = nx;
  m->g.ny = ny;
  memcpy(m->g.gt, src->gt, sizeof m->g.gt);
  m->g.z = malloc(n * sizeof *m->g.z);
  size_t *order = malloc(n * sizeof *order);
  unsigned char *set = malloc(n);
  if (!m->g.z || !order || !set) {
    free(m->g.z);
    free(order);
    free(set);
    m->g.z = NULL;
    return -1;
  }
  memcpy(m->g.z, src->z, n * sizeof *m->g.z);
  /* breadth-first from the cells with data: each empty cell gets the mean
     of its neighbours already set */
  size_t head = 0, tail = 0;
  for (size_t i = 0; i < n; i++) {
    set[i] = !isnan(src->z[i]);
    if (set[i]) order[tail++] = i;
  }
  size_t first_filled = tail;
  while (head < tail) {
    size_t i = order[head++];
    int r = (int)(i / (size_t)nx), c = (int)(i % (size_t)nx);
    const int dr[4] = {-1, 1, 0, 0}, dc[4] = {0, 0, -1, 1};
    for (int q = 0; q < 4; q++) {
      int rr = r + dr[q], cc = c + dc[q];
      if (rr < 0 || rr >= ny || cc < 0 || cc >= nx) continue;
      size_t j = (size_t)rr * nx + cc;
      if (set[j]) continue;
      double s = 0.0;
      int k = 0;
      for (int t = 0; t < 4; t++) {
        int r2 = rr + dr[t], c2 = cc + dc[t];
        if (r2 < 0 || r2 >= ny || c2 < 0 || c2 >= nx) continue;
        size_t l = (size_t)r2 * nx + c2;
        if (set[l]) {
          s += m->g.z[l];
          k++;
        }
      }
      m->g.z[j] = s / k;
      set[j] = 1;
      order[tail++] = j;
    }
  }
  /* relax the filled cells towards the harmonic fill */
  for (int sweep = 0; sweep < 60 && first_filled < tail; sweep++)
    for (size_t q = first_filled; q < tail; q++) {
      size_t i = order[q];
      int r = (int)(i / (size_t)nx), c = (int)(i % (size_t)nx);
      double s = 0.0, w = 0.0;
      if (c > 0 && c < nx - 1) {
        s += m->g.z[i - 1] + m->g.z[i + 1];
        w += 2;
      }
      if (r > 0 && r < ny - 1) {
        s += m->g.z[i - nx] + m->g.z[i + nx];
        w += 2;
      }
      if (w > 0) m->g.z[i] = s / w;
    }
  free(order);
  free(set);
  double eps_x = 1e-9 * fabs(src->gt[1]), eps_y = 1e-9 * fabs(src->gt[5]);
  double xa = src->gt[0] + 0.5 * src->gt[1], xb = src->gt[0] + (nx - 0.5) * src->gt[1];
  double ya = src->gt[3] + 0.5 * src->gt[5], yb = src->gt[3] + (ny - 0.5) * src->gt[5];
  m->x0 = fmin(xa, xb) + eps_x;
  m->x1 = fmax(xa, xb) - eps_x;
  m->y0 = fmin(ya, yb) + eps_y;
  m->y1 = fmax(ya, yb) - eps_y;
  return 0;
}

static double surface_z(const metric_surface *m, double x, double y) {
  double px = fmin(fmax(x, m->x0), m->x1), py = fmin(fmax(y, m->y0), m->y1);
  double z = lsph_grid_sample(&m->g, px, py);
  if (px != x || py != y) {
    double gr[2];
    if (lsph_grid_gradient(&m->g, px, py, gr) == 0)
      z += gr[0] * (x - px) + gr[1] * (y - py);
  }
  return z;
}

/* A growing list of surface particles: position (map) and normal. */
typedef struct plist {
  size_t n, cap;
  double *p; /* 6 per particle: x y z nx ny nz */
} plist;

static int plist_push(plist *l, const double q[6]) {
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 256;
    double *np = realloc(l->p, cap * 6 * sizeof *np);
    if (!np) return -1;
    l->p = np;
    l->cap = cap;
  }
  memcpy(l->p + 6 * l->n, q, 6 * sizeof *q);
  l->n++;
  return 0;
}

/* Column marching state: from v = 0 towards vend (one direction). */
typedef struct column {
  double v, arc, z; /* plan v, arc length from v = 0, z there */
  int done;
} column;

/* Advance a column (at plan u) to arc length target; the crossing's v goes
 * to *vr (NaN when the column reaches vend first) and its z to *zr. */
static void column_advance(const metric_surface *m, const frame *f, double u,
                           column *col, double h, double vend, double target,
                           double *vr, double *zr) {
  *vr = NAN;
  *zr = NAN;
  if (col->done) return;
  if (col->arc >= target) { /* row 0 is the column's start */
    *vr = col->v;
    *zr = col->z;
    return;
  }
  double dir = vend > 0 ? 1.0 : -1.0;
  while (dir * (vend - col->v) > 0.0) {
    double vn = dir > 0 ? fmin(col->v + h, vend) : fmax(col->v - h, vend), x, y;
    frame_xy(f, u, vn, &x, &y);
    double zn = surface_z(m, x, y);
    double dv = vn - col->v;
    double dzc = zn - col->z;
    double ds = sqrt(dv * dv + dzc * dzc);
    if (col->arc + ds >= target && ds > 0.0) {
      double t = (target - col->arc) / ds;
      *vr = col->v + t * dv;
      frame_xy(f, u, *vr, &x, &y);
      *zr = surface_z(m, x, y);
      return; /* the state stays before the crossing */
    }
    col->v = vn;
    col->z = zn;
    col->arc += ds;
  }
  col->done = 1;
}

/* A particle at (u, v) where g has terrain and the region admits it; its
 * normal from the grid g was cut from (the real terrain past g's edges). */
static int place(const lsph_grid *g, const frame *f,
                 const lsph_terrain_options *o, double u, double v, plist *out) {
  double x, y;
  frame_xy(f, u, v, &x, &y);
  double z = lsph_grid_sample(g, x, y);
  if (isnan(z) || !lsph_terrain_in_region(o, x, y)) return 0;
  double q[6] = {x, y, z, 0, 0, 1};
  lsph_grid_normal(o->frame_grid ? o->frame_grid : g, x, y, q + 3);
  return plist_push(out, q);
}

/* March one row (crossings vr[k], zr[k] at u_k = (k - kc) h) outwards from
 * the centre column kc, a particle every dp of 3D arc length. Starting every
 * row at the same column keeps the rows' particles in step. Columns that
 * ended before this row (NaN, near the far edge) are bridged; a row that
 * misses the centre column starts at the nearest column that has it. */
static int march_row(const lsph_grid *g, const frame *f,
                     const lsph_terrain_options *o, size_t kc, double h,
                     size_t nu, const double *vr, const double *zr, plist *out) {
  double dp = o->spacing;
  size_t k0 = kc;
  if (isnan(vr[kc])) {
    size_t best = nu;
    for (size_t d = 1; d < nu && best == nu; d++) {
      if (kc + d < nu && !isnan(vr[kc + d])) best = kc + d;
      else if (d <= kc && !isnan(vr[kc - d])) best = kc - d;
    }
    if (best == nu) return 0;
    k0 = best;
  }
  double u0 = ((double)k0 - (double)kc) * h;
  if (place(g, f, o, u0, vr[k0], out)) return -1;
  for (int dir = -1; dir <= 1; dir += 2) {
    double arc = 0.0, next = dp;
    size_t k = k0;
    for (;;) {
      /* the next column along that has this row */
      size_t k2 = k;
      do {
        if (dir > 0 ? k2 + 1 >= nu : k2 == 0) {
          k2 = nu;
          break;
        }
        k2 = dir > 0 ? k2 + 1 : k2 - 1;
      } while (isnan(vr[k2]));
      if (k2 == nu) break;
      double du = ((double)k2 - (double)k) * h;
      double dv = vr[k2] - vr[k], dz = zr[k2] - zr[k];
      double seg = sqrt(du * du + dv * dv + dz * dz);
      double uk = ((double)k - (double)kc) * h;
      while (next <= arc + seg) {
        double t = (next - arc) / seg;
        if (place(g, f, o, uk + t * du, vr[k] + t * dv, out)) return -1;
        next += dp;
      }
      arc += seg;
      k = k2;
    }
  }
  return 0;
}

int lsph_terrain_options_check(const lsph_terrain_options *o, lsph_error *e) {
  double dp = o->spacing;
  int layers = o->layers;
  if (!(dp > 0.0) || !isfinite(dp))
    return lsph_fail(e, LSPH_EUSAGE, "spacing: must be a positive length, not %g", dp);
  if (layers < 1 || layers > 255)
    return lsph_fail(e, LSPH_EUSAGE, "layers: must be 1..255, not %d", layers);
  return LSPH_OK;
}

int lsph_boundary_from_grid(const lsph_grid *g, const lsph_terrain_options *o,
                            lsph_boundary *out, const lsph_log *lg,
                            lsph_error *e) {
  memset(out, 0, sizeof *out);
  double dp = o->spacing;
  int layers = o->layers;
  int rc0 = lsph_terrain_options_check(o, e);
  if (rc0) return rc0;
  if (g->nx < 2 || g->ny < 2 || g->gt[2] != 0.0 || g->gt[4] != 0.0)
    return lsph_fail(e, LSPH_EDATA, "terrain: need a north-up grid of at least 2 x 2 cells");

  /* refuse before allocating */
  double area = 0.0;
  double estimate = lsph_terrain_estimate(g, o, &area);
  if (isnan(estimate)) return lsph_fail(e, LSPH_ENOMEM, "terrain: out of memory");
  double bpp = (double)lsph_boundary_bytes_per_particle();
  double limit = o->max_bytes > 0.0 ? o->max_bytes : lsph_memory_limit();
  /* the surface list (6 doubles per surface particle) lives beside it */
  double need = estimate * bpp + estimate / layers * 6.0 * sizeof(double);
  if (need > limit)
    return lsph_fail(e, LSPH_ENOMEM,
                     "spacing: %g m needs about %.3g particles (%.3g GB at %.0f "
                     "bytes each), more than the %.3g GB allowed; use a larger "
                     "spacing or a smaller window", dp, estimate, need / 1e9,
                     bpp, limit / 1e9);
  if (estimate < 0.5)
    return lsph_fail(e, LSPH_EDATA,
                     "terrain: the region (surface area %.3g m^2) holds no particle at "
                     "spacing %g m", area, dp);
  lsph_logf(lg, LSPH_LOG_INFO, "surface area %.6g m^2: about %.0f particles in "
            "%d layer%s", area, estimate, layers, layers > 1 ? "s" : "");

  /* the plan frame (from the grid g was cut from, if any) and its extent
     over g's hull of cell centres and the frame's centre, where the rows
     start */
  const lsph_grid *fg = o->frame_grid ? o->frame_grid : g;
  double phi = frame_angle(fg);
  frame f;
  f.xc = 0.5 * ((fg->gt[0] + 0.5 * fg->gt[1]) + (fg->gt[0] + (fg->nx - 0.5) * fg->gt[1]));
  f.yc = 0.5 * ((fg->gt[3] + 0.5 * fg->gt[5]) + (fg->gt[3] + (fg->ny - 0.5) * fg->gt[5]));
  f.cs = phi == 0.0 ? 1.0 : cos(phi);
  f.sn = phi == 0.0 ? 0.0 : sin(phi);
  double x0 = g->gt[0] + 0.5 * g->gt[1], x1 = g->gt[0] + (g->nx - 0.5) * g->gt[1];
  double y0 = g->gt[3] + 0.5 * g->gt[5], y1 = g->gt[3] + (g->ny - 0.5) * g->gt[5];
  double umin = 0.0, umax = 0.0, vmin = 0.0, vmax = 0.0;
  const double cxs[4] = {x0, x1, x1, x0}, cys[4] = {y0, y0, y1, y1};
  for (int i = 0; i < 4; i++) {
    double dx = cxs[i] - f.xc, dy = cys[i] - f.yc;
    double u = dx * f.cs + dy * f.sn, v = -dx * f.sn + dy * f.cs;
    umin = fmin(umin, u);
    umax = fmax(umax, u);
    vmin = fmin(vmin, v);
    vmax = fmax(vmax, v);
  }
  if (phi != 0.0)
    lsph_logf(lg, LSPH_LOG_INFO, "rows turned %.2f degrees to the dominant "
              "slope direction", phi * 180.0 / M_PI);

  double cell = fmin(fabs(g->gt[1]), fabs(g->gt[5]));
  double h = fmin(cell, dp) / 4.0;
  size_t kc = (size_t)ceil(-umin / h);
  size_t nu = kc + (size_t)ceil(umax / h) + 1;
  metric_surface ms;
  memset(&ms, 0, sizeof ms);
  column *cols = malloc(nu * sizeof *cols);
  double *vr = malloc((size_t)ROW_BATCH * nu * sizeof *vr);
  double *zr = malloc((size_t)ROW_BATCH * nu * sizeof *zr);
  plist rows[ROW_BATCH];
  memset(rows, 0, sizeof rows);
  plist surf;
  memset(&surf, 0, sizeof surf);
  int rc = LSPH_OK, fail = 0;
  if (!cols || !vr || !zr || surface_make(fg, &ms)) {
    rc = lsph_fail(e, LSPH_ENOMEM, "terrain: out of memory");
    goto done;
  }
  /* rows j = 0, 1, ... towards +v, then j = -1, -2, ... towards -v */
  for (int pass = 0; pass < 2 && !fail; pass++) {
    double vend = pass == 0 ? vmax : vmin;
    for (size_t k = 0; k < nu; k++) {
      double x, y;
      frame_xy(&f, ((double)k - (double)kc) * h, 0.0, &x, &y);
      cols[k].v = 0.0;
      cols[k].arc = 0.0;
      cols[k].z = surface_z(&ms, x, y);
      cols[k].done = 0;
    }
    int alive = 1;
    for (long j0 = pass == 0 ? 0 : 1; alive && !fail; j0 += ROW_BATCH) {
      int any = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(| : any)
      for (size_t k = 0; k < nu; k++) {
        double u = ((double)k - (double)kc) * h;
        for (int b = 0; b < ROW_BATCH; b++)
          column_advance(&ms, &f, u, &cols[k], h, vend, (j0 + b) * dp,
                         &vr[(size_t)b * nu + k], &zr[(size_t)b * nu + k]);
        any |= !cols[k].done;
      }
      alive = any;
#pragma omp parallel for schedule(dynamic, 1) reduction(| : fail)
      for (int b = 0; b < ROW_BATCH; b++) {
        rows[b].n = 0;
        if (march_row(g, &f, o, kc, h, nu, vr + (size_t)b * nu,
                      zr + (size_t)b * nu, &rows[b]))
          fail |= 1;
      }
      for (int b = 0; b < ROW_BATCH && !fail; b++)
        for (size_t i = 0; i < rows[b].n; i++)
          if (plist_push(&surf, rows[b].p + 6 * i)) fail = 1;
      double reach = 0.0;
      for (size_t k = 0; k < nu; k++)
        if (!cols[k].done) {
          reach = fabs(cols[k].v);
          break;
        }
      double span = fabs(vend) > 0 ? fabs(vend) : 1.0;
      double frac = 0.5 * pass + 0.5 * (alive ? fmin(1.0, reach / span) : 1.0);
      if (lsph_progress(lg, frac, "boundary particles")) {
        rc = lsph_fail(e, LSPH_EINTR, "terrain: interrupted");
        goto done;
      }
    }
  }
  if (fail) {
    rc = lsph_fail(e, LSPH_ENOMEM, "terrain: out of memory");
    goto done;
  }
  if (surf.n == 0) {
    rc = lsph_fail(e, LSPH_EDATA, "terrain: no particle falls on the terrain "
                   "(the region holds no data, or is smaller than the spacing)");
    goto done;
  }
  size_t n0 = surf.n, n = n0 * (size_t)layers;
  if (lsph_boundary_alloc(out, n)) {
    rc = lsph_fail(e, LSPH_ENOMEM, "terrain: out of memory for %zu particles", n);
    goto done;
  }
  double vol = dp * dp * dp;
  uint8_t fr = o->friction ? 1 : 0;
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n0; i++) {
    const double *q = surf.p + 6 * i;
    for (int l = 0; l < layers; l++) {
      size_t k = (size_t)l * n0 + i;
      /* layer k sits (k + 1/2) dp below the surface, as Adami et al. place
         wall particles: the wall surface lies half a spacing above the first
         layer, the flow's first particles half a spacing above it */
      double d = (l + 0.5) * dp;
      out->x[k] = q[0] - d * q[3] - o->origin[0];
      out->y[k] = q[1] - d * q[4] - o->origin[1];
      out->z[k] = q[2] - d * q[5] - o->origin[2];
      out->nx[k] = q[3];
      out->ny[k] = q[4];
      out->nz[k] = q[5];
      out->volume[k] = vol;
      out->kind[k] = LSPH_BND_TERRAIN;
      out->friction[k] = fr;
      out->layer[k] = (uint8_t)l;
    }
  }
  lsph_logf(lg, LSPH_LOG_INFO, "%zu boundary particles (%zu per layer)", n, n0);
done:
  free(ms.g.z);
  free(cols);
  free(vr);
  free(zr);
  for (int b = 0; b < ROW_BATCH; b++) free(rows[b].p);
  free(surf.p);
  if (rc != LSPH_OK) lsph_boundary_free(out);
  return rc;
}
