/* Writers of the synthetic run files of the report tests (see the header). */
#include "test_report_synthetic.h"

#include <math.h>
#include <ogr_srs_api.h>
#include <cpl_conv.h>
#include <stdlib.h>
#include <string.h>

static char *utm_wkt(void) {
  OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
  OSRImportFromEPSG(srs, SYN_EPSG);
  char *wkt = NULL, *out;
  OSRExportToWkt(srs, &wkt);
  out = strdup(wkt);
  CPLFree(wkt);
  OSRDestroySpatialReference(srs);
  return out;
}

static void fill_block(lsph_fluid *f, size_t *k, int nx, int ny, int nz, double x0,
                       double y0, double zbase_x_slope, double z0) {
  for (int iz = 0; iz < nz; iz++)
    for (int iy = 0; iy < ny; iy++)
      for (int ix = 0; ix < nx; ix++) {
        size_t i = (*k)++;
        f->x[i] = x0 + ix;
        f->y[i] = y0 + iy;
        f->z[i] = z0 + zbase_x_slope * f->x[i] + iz;
        f->rho[i] = 2000.0;
        f->m[i] = 2000.0;
        f->p[i] = 0.0;
        f->material[i] = 0;
      }
}

static int write_common(lsph_file *f, lsph_error *e) {
  lsph_materials t = {0, NULL};
  lsph_material m;
  memset(&m, 0, sizeof m);
  snprintf(m.name, sizeof m.name, "synthetic");
  m.density = 2000;
  m.viscosity = 10;
  m.cohesion = 0;
  m.friction_angle_deg = 20;
  lsph_materials_add(&t, &m);
  int st = lsph_file_write_materials(f, &t, e);
  lsph_materials_free(&t);
  return st;
}

int syn_write_run(const char *path, int parts) {
  lsph_error e;
  char *wkt = utm_wkt();
  lsph_meta meta = {3, wkt, {SYN_ORIGIN_X, SYN_ORIGIN_Y, 0.0}, 1.0};
  lsph_file *f = NULL;
  int st = lsph_file_new(&meta, &f, &e);
  lsph_grid g;
  if (!st && lsph_grid_alloc(&g, 40, 30) == 0) {
    double gt[6] = {SYN_ORIGIN_X, 2.0, 0.0, SYN_ORIGIN_Y + 60.0, 0.0, -2.0};
    memcpy(g.gt, gt, sizeof gt);
    free(g.crs_wkt);
    g.crs_wkt = strdup(wkt);
    for (int r = 0; r < 30; r++)
      for (int c = 0; c < 40; c++) g.z[r * 40 + c] = 100.0 - 0.5 * (c * 2.0 + 1.0);
    st = lsph_file_write_grid(f, "/terrain/elevation", &g, "m", "plane", &e);
    if (!st && (parts & 8)) {
      for (int r = 0; r < 30; r++)
        for (int c = 0; c < 40; c++) g.z[r * 40 + c] = c < 5 ? NAN : 0.01 * c;
      st = lsph_file_write_grid(f, "/run/maxima/max_depth", &g, "m", "depth", &e);
      if (!st) st = lsph_file_write_grid(f, "/run/maxima/max_speed", &g, "m/s", "v", &e);
      if (!st) st = lsph_file_write_grid(f, "/run/maxima/max_pressure", &g, "Pa", "p", &e);
      if (!st) st = lsph_file_write_grid(f, "/run/maxima/arrival_time", &g, "s", "t", &e);
    }
    lsph_grid_free(&g);
  }
  lsph_fluid a, b;
  size_t k = 0;
  lsph_fluid_alloc(&a, 160);
  fill_block(&a, &k, 5, 8, 4, 10.5, 20.5, -0.5, 100.5);
  if (!st) st = write_common(f, &e);
  if (!st) st = lsph_file_write_fluid(f, "/fluid", &a, &e);
  if (!st) st = lsph_file_make_group(f, "/run", &e);
  if (!st) st = lsph_file_set_attr_str(f, "/run", "status", "completed", &e);
  double tend = 10.0;
  if (!st) st = lsph_file_set_attr_f64(f, "/run", "end_time", 1, &tend, &e);
  if (!st && (parts & 2)) {
    double t0 = 0.0, t5 = 5.0;
    st = lsph_file_write_fluid(f, "/run/snapshots/000000", &a, &e);
    if (!st) st = lsph_file_set_attr_f64(f, "/run/snapshots/000000", "time", 1, &t0, &e);
    for (size_t i = 0; i < a.n; i++) a.x[i] += 20.0;
    if (!st) st = lsph_file_write_fluid(f, "/run/snapshots/000001", &a, &e);
    if (!st) st = lsph_file_set_attr_f64(f, "/run/snapshots/000001", "time", 1, &t5, &e);
  }
  if (!st && (parts & 1)) {
    lsph_fluid_alloc(&b, 160);
    k = 0;
    fill_block(&b, &k, 10, 8, 2, 50.5, 20.5, 0.0, 70.5);
    st = lsph_file_write_fluid(f, "/run/final", &b, &e);
    if (!st) st = lsph_file_set_attr_f64(f, "/run/final", "time", 1, &tend, &e);
    lsph_fluid_free(&b);
  }
  if (!st && (parts & 4)) {
    enum { N = 101 };
    double t[N], ke[N], vmax[N], front[N], rear[N], fs[N], rs[N];
    for (int i = 0; i < N; i++) {
      t[i] = i * 0.1;
      ke[i] = t[i] <= 4.0 ? 1000.0 : t[i] < 5.0 ? 1000.0 * (5.0 - t[i]) : 0.0;
      vmax[i] = 12.5 * sin(M_PI * t[i] / 10.0);
      front[i] = 10.5 + 49.0 * t[i] / 10.0;
      rear[i] = 14.5 + 36.0 * t[i] / 10.0;
      fs[i] = i == 30 ? 15.0 : 4.9;
      rs[i] = -3.6;
    }
    const char *names[] = {"time", "kinetic_energy", "max_speed", "front_position",
                           "rear_position", "front_speed", "rear_speed"};
    double *cols[] = {t, ke, vmax, front, rear, fs, rs};
    size_t dims[1] = {N};
    for (int c = 0; c < 7 && !st; c++) {
      char p[64];
      snprintf(p, sizeof p, "/run/series/%s", names[c]);
      st = lsph_file_write_array(f, p, LSPH_F64, 1, dims, cols[c], "-", names[c], &e);
    }
  }
  lsph_fluid_free(&a);
  if (!st) st = lsph_file_save(f, path, &e);
  if (st) fprintf(stderr, "syn_write_run: %s\n", e.msg);
  if (f) lsph_file_close(f);
  free(wkt);
  return st;
}

int syn_write_boundary_only(const char *path) {
  lsph_error e;
  char *wkt = utm_wkt();
  lsph_meta meta = {3, wkt, {SYN_ORIGIN_X, SYN_ORIGIN_Y, 0.0}, 1.0};
  lsph_file *f = NULL;
  int st = lsph_file_new(&meta, &f, &e);
  lsph_boundary b;
  lsph_boundary_alloc(&b, 4);
  for (size_t i = 0; i < 4; i++) {
    b.x[i] = (double)i;
    b.nz[i] = 1.0;
    b.volume[i] = 1.0;
  }
  if (!st) st = lsph_file_write_boundary(f, &b, &e);
  if (!st) st = lsph_file_save(f, path, &e);
  if (st) fprintf(stderr, "syn_write_boundary_only: %s\n", e.msg);
  lsph_boundary_free(&b);
  if (f) lsph_file_close(f);
  free(wkt);
  return st;
}

int syn_write_run_2d(const char *path) {
  lsph_error e;
  char *wkt = utm_wkt();
  lsph_meta meta = {2, wkt, {1000.0, 2000.0, 0.0}, 1.0};
  lsph_file *f = NULL;
  int st = lsph_file_new(&meta, &f, &e);
  enum { N = 101 };
  double s[N], z[N], x[N], y[N];
  for (int i = 0; i < N; i++) {
    s[i] = i;
    z[i] = 50.0 - 0.3 * i;
    x[i] = 1000.0 + 0.6 * i;
    y[i] = 2000.0 + 0.8 * i;
  }
  size_t dims[1] = {N};
  const char *names[] = {"s", "z", "x", "y"};
  double *cols[] = {s, z, x, y};
  for (int c = 0; c < 4 && !st; c++) {
    char p[64];
    snprintf(p, sizeof p, "/terrain/profile/%s", names[c]);
    st = lsph_file_write_array(f, p, LSPH_F64, 1, dims, cols[c], "m", names[c], &e);
  }
  lsph_fluid a, b;
  lsph_fluid_alloc(&a, 10);
  lsph_fluid_alloc(&b, 10);
  for (int i = 0; i < 10; i++) {
    a.x[i] = 5 + i % 5;
    a.z[i] = 50.0 - 0.3 * a.x[i] + 0.5 + i / 5;
    b.x[i] = 60 + i;
    b.z[i] = 50.0 - 0.3 * b.x[i] + 0.5;
    a.rho[i] = b.rho[i] = 2000.0;
    a.m[i] = b.m[i] = 2000.0;
  }
  double tend = 8.0;
  if (!st) st = write_common(f, &e);
  if (!st) st = lsph_file_write_fluid(f, "/fluid", &a, &e);
  if (!st) st = lsph_file_write_fluid(f, "/run/final", &b, &e);
  if (!st) st = lsph_file_set_attr_f64(f, "/run/final", "time", 1, &tend, &e);
  if (!st) st = lsph_file_set_attr_str(f, "/run", "status", "rest", &e);
  if (!st) st = lsph_file_set_attr_f64(f, "/run", "end_time", 1, &tend, &e);
  if (!st) st = lsph_file_save(f, path, &e);
  if (st) fprintf(stderr, "syn_write_run_2d: %s\n", e.msg);
  lsph_fluid_free(&a);
  lsph_fluid_free(&b);
  if (f) lsph_file_close(f);
  free(wkt);
  return st;
}
