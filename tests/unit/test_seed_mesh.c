/* Mesh readers (OBJ, ASCII and binary STL, PLY), the closedness check,
 * divergence-theorem volumes and the Embree queries behind seed --mesh. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/mesh_io.h"
#include "lsph/raycast.h"
#include "test_util.h"

/* A unit cube [0,1]^3 as 8 corners and 12 outward triangles. */
static const double cube_v[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
static const int cube_t[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                  {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                  {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};

static const char *tmp(const char *name) {
  static char buf[4][512];
  static int k = 0;
  k = (k + 1) % 4;
  snprintf(buf[k], sizeof buf[k], "%s/%s", test_tmpdir(), name);
  return buf[k];
}

static void write_obj(const char *path, int drop) {
  FILE *f = fopen(path, "w");
  fprintf(f, "# cube\no cube\n");
  for (int i = 0; i < 8; i++) fprintf(f, "v %g %g %g\n", cube_v[i][0], cube_v[i][1], cube_v[i][2]);
  fprintf(f, "vn 0 0 1\n");
  for (int t = 0; t < 12; t++) {
    if (t == drop) continue;
    /* mixed index forms: plain, v//vn and negative (relative) */
    if (t % 3 == 0)
      fprintf(f, "f %d %d %d\n", cube_t[t][0] + 1, cube_t[t][1] + 1, cube_t[t][2] + 1);
    else if (t % 3 == 1)
      fprintf(f, "f %d//1 %d//1 %d//1\n", cube_t[t][0] + 1, cube_t[t][1] + 1,
              cube_t[t][2] + 1);
    else
      fprintf(f, "f %d %d %d\n", cube_t[t][0] - 8, cube_t[t][1] - 8, cube_t[t][2] - 8);
  }
  fclose(f);
}

static void write_stl_ascii(const char *path) {
  FILE *f = fopen(path, "w");
  fprintf(f, "solid cube\n");
  for (int t = 0; t < 12; t++) {
    fprintf(f, " facet normal 0 0 0\n  outer loop\n");
    for (int k = 0; k < 3; k++)
      fprintf(f, "   vertex %g %g %g\n", cube_v[cube_t[t][k]][0], cube_v[cube_t[t][k]][1],
              cube_v[cube_t[t][k]][2]);
    fprintf(f, "  endloop\n endfacet\n");
  }
  fprintf(f, "endsolid cube\n");
  fclose(f);
}

static void put_u32(FILE *f, uint32_t v) {
  unsigned char b[4] = {v & 255, (v >> 8) & 255, (v >> 16) & 255, v >> 24};
  fwrite(b, 1, 4, f);
}
static void put_f32(FILE *f, float x) {
  uint32_t u;
  memcpy(&u, &x, 4);
  put_u32(f, u);
}

static void write_stl_binary(const char *path) {
  FILE *f = fopen(path, "wb");
  char header[80];
  memset(header, 0, sizeof header);
  strcpy(header, "solid binary file whose header starts like ASCII");
  fwrite(header, 1, 80, f);
  put_u32(f, 12);
  for (int t = 0; t < 12; t++) {
    for (int k = 0; k < 3; k++) put_f32(f, 0);
    for (int k = 0; k < 3; k++)
      for (int d = 0; d < 3; d++) put_f32(f, (float)cube_v[cube_t[t][k]][d]);
    fputc(0, f);
    fputc(0, f);
  }
  fclose(f);
}

static void write_ply(const char *path) {
  FILE *f = fopen(path, "w");
  fprintf(f, "ply\nformat ascii 1.0\ncomment cube\nelement vertex 8\nproperty float x\n"
             "property float y\nproperty float z\nproperty uchar red\n"
             "element face 6\nproperty list uchar int vertex_indices\nend_header\n");
  for (int i = 0; i < 8; i++)
    fprintf(f, "%g %g %g 255\n", cube_v[i][0], cube_v[i][1], cube_v[i][2]);
  /* quads, split into fans by the reader */
  for (int t = 0; t < 12; t += 2)
    fprintf(f, "4 %d %d %d %d\n", cube_t[t][0], cube_t[t][1], cube_t[t][2], cube_t[t + 1][2]);
  fclose(f);
}

static void check_cube(const char *path) {
  lsph_mesh m;
  lsph_error e;
  int st = lsph_mesh_read(path, &m, &e);
  CHECK(st == 0, "%s: %s", path, e.msg);
  if (st) return;
  CHECK(m.nv == 8 && m.nt == 12, "%s: %zu vertices, %zu triangles", path, m.nv, m.nt);
  CHECK(lsph_mesh_check_closed(&m, path, &e) == 0, "%s closed: %s", path, e.msg);
  CHECK_CLOSE(lsph_mesh_signed_volume(&m), 1.0, 1e-12, path);
  lsph_mesh_free(&m);
}

static void test_readers(void) {
  const char *obj = tmp("cube.obj"), *sa = tmp("cube.stl"), *ply = tmp("cube.ply");
  write_obj(obj, -1);
  write_stl_ascii(sa);
  write_ply(ply);
  check_cube(obj);
  check_cube(sa);
  check_cube(ply);
  const char *sb = tmp("cube-binary.STL");
  write_stl_binary(sb);
  check_cube(sb);

  lsph_mesh m;
  lsph_error e;
  /* refusals */
  CHECK(lsph_mesh_read(tmp("cube.dxf"), &m, &e) != 0 && strstr(e.msg, "unknown mesh format"),
        "dxf: %s", e.msg);
  CHECK(lsph_mesh_read(tmp("missing.obj"), &m, &e) == LSPH_EIO, "missing: %s", e.msg);
  const char *bad = tmp("bad.obj");
  FILE *f = fopen(bad, "w");
  fprintf(f, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  fclose(f);
  CHECK(lsph_mesh_read(bad, &m, &e) == LSPH_EDATA && strstr(e.msg, "line 4"), "index: %s",
        e.msg);
  const char *bply = tmp("bin.ply");
  f = fopen(bply, "w");
  fprintf(f, "ply\nformat binary_little_endian 1.0\nend_header\n");
  fclose(f);
  CHECK(lsph_mesh_read(bply, &m, &e) == LSPH_EDATA && strstr(e.msg, "binary PLY"),
        "binary ply: %s", e.msg);
}

static void test_closed(void) {
  lsph_mesh m;
  lsph_error e;
  /* a missing face */
  const char *open = tmp("open.obj");
  write_obj(open, 5);
  CHECK(lsph_mesh_read(open, &m, &e) == 0, "read open: %s", e.msg);
  CHECK(lsph_mesh_check_closed(&m, "open.obj", &e) == LSPH_EDATA &&
            strstr(e.msg, "not closed") && strstr(e.msg, "open.obj"),
        "open: %s", e.msg);
  lsph_mesh_free(&m);

  /* one triangle flipped */
  m.nv = 8;
  m.nt = 12;
  m.v = malloc(sizeof cube_v);
  m.t = malloc(12 * 3 * sizeof *m.t);
  memcpy(m.v, cube_v, sizeof cube_v);
  for (int t = 0; t < 12; t++)
    for (int k = 0; k < 3; k++) m.t[3 * t + k] = (uint32_t)cube_t[t][k];
  uint32_t s = m.t[3 * 4 + 1];
  m.t[3 * 4 + 1] = m.t[3 * 4 + 2];
  m.t[3 * 4 + 2] = s;
  CHECK(lsph_mesh_check_closed(&m, "flip", &e) == LSPH_EDATA &&
            strstr(e.msg, "not consistently oriented"),
        "flipped: %s", e.msg);
  lsph_mesh_free(&m);

  /* a fin: a third triangle on a cube edge */
  m.nv = 9;
  m.nt = 13;
  m.v = malloc(9 * 3 * sizeof *m.v);
  m.t = malloc(13 * 3 * sizeof *m.t);
  memcpy(m.v, cube_v, sizeof cube_v);
  m.v[24] = 0.5, m.v[25] = -1, m.v[26] = -1;
  for (int t = 0; t < 12; t++)
    for (int k = 0; k < 3; k++) m.t[3 * t + k] = (uint32_t)cube_t[t][k];
  m.t[36] = 0, m.t[37] = 1, m.t[38] = 8;
  CHECK(lsph_mesh_check_closed(&m, "fin", &e) == LSPH_EDATA &&
            (strstr(e.msg, "not manifold") || strstr(e.msg, "not closed")),
        "fin: %s", e.msg);
  lsph_mesh_free(&m);
}

/* A UV sphere of radius r about c, closed and outward. */
static void make_sphere(lsph_mesh *m, const double c[3], double r, int nlat, int nlon) {
  m->nv = (size_t)(nlat - 1) * nlon + 2;
  m->nt = (size_t)2 * nlon * (nlat - 1);
  m->v = malloc(3 * m->nv * sizeof *m->v);
  m->t = malloc(3 * m->nt * sizeof *m->t);
  size_t v = 0, t = 0;
  m->v[0] = c[0], m->v[1] = c[1], m->v[2] = c[2] + r;
  v = 1;
  for (int i = 1; i < nlat; i++)
    for (int j = 0; j < nlon; j++, v++) {
      double th = M_PI * i / nlat, ph = 2 * M_PI * j / nlon;
      m->v[3 * v] = c[0] + r * sin(th) * cos(ph);
      m->v[3 * v + 1] = c[1] + r * sin(th) * sin(ph);
      m->v[3 * v + 2] = c[2] + r * cos(th);
    }
  size_t south = v;
  m->v[3 * v] = c[0], m->v[3 * v + 1] = c[1], m->v[3 * v + 2] = c[2] - r;
#define RING(i, j) (1 + (size_t)((i) - 1) * nlon + (size_t)(((j) % nlon + nlon) % nlon))
  for (int j = 0; j < nlon; j++) {
    uint32_t *p = m->t + 3 * t++;
    p[0] = 0, p[1] = (uint32_t)RING(1, j), p[2] = (uint32_t)RING(1, j + 1);
  }
  for (int i = 1; i < nlat - 1; i++)
    for (int j = 0; j < nlon; j++) {
      uint32_t a = (uint32_t)RING(i, j), b = (uint32_t)RING(i, j + 1),
               cc = (uint32_t)RING(i + 1, j), d = (uint32_t)RING(i + 1, j + 1);
      uint32_t *p = m->t + 3 * t++;
      p[0] = a, p[1] = cc, p[2] = d;
      p = m->t + 3 * t++;
      p[0] = a, p[1] = d, p[2] = b;
    }
  for (int j = 0; j < nlon; j++) {
    uint32_t *p = m->t + 3 * t++;
    p[0] = (uint32_t)south, p[1] = (uint32_t)RING(nlat - 1, j + 1),
    p[2] = (uint32_t)RING(nlat - 1, j);
  }
#undef RING
}

static void test_raycast(void) {
  lsph_mesh m;
  lsph_error e;
  const double c[3] = {3, -2, 5};
  make_sphere(&m, c, 2.0, 24, 48);
  CHECK(lsph_mesh_check_closed(&m, "sphere", &e) == 0, "sphere closed: %s", e.msg);
  double vol = lsph_mesh_signed_volume(&m);
  CHECK(vol > 0 && fabs(vol - 4.0 / 3 * M_PI * 8) < 0.02 * 4.0 / 3 * M_PI * 8,
        "sphere volume %g", vol);
  lsph_raycast *rc;
  CHECK(lsph_raycast_new(&m, &rc, &e) == 0, "scene: %s", e.msg);
  /* inside test agrees with |p - c| < r away from the facets */
  size_t wrong = 0, tested = 0;
  for (double x = 0.55; x < 6; x += 0.25)
    for (double y = -4.95; y < 1; y += 0.25)
      for (double z = 2.05; z < 8; z += 0.25) {
        double p[3] = {x, y, z};
        double d = sqrt((x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) +
                        (z - c[2]) * (z - c[2]));
        if (fabs(d - 2.0) < 0.02) continue; /* facets lie within 1% of r */
        tested++;
        wrong += lsph_raycast_inside(rc, p) != (d < 2.0);
      }
  CHECK(wrong == 0, "inside test wrong for %zu of %zu points", wrong, tested);
  /* winding numbers: 1 inside along any direction, 0 outside */
  double in[3] = {3.1, -1.9, 5.2}, out[3] = {6, 0, 5}, dir[3] = {0, 0, 1};
  CHECK(lsph_raycast_winding(rc, in, dir) == 1, "winding inside");
  CHECK(lsph_raycast_winding(rc, out, dir) == 0, "winding outside");
  /* first hit straight up from the centre: the north pole */
  double t;
  CHECK(lsph_raycast_first_hit(rc, c, dir, 100, &t, NULL) == 1 && fabs(t - 2) < 1e-5,
        "first hit %g", t);
  CHECK(lsph_raycast_first_hit(rc, out, dir, 100, &t, NULL) == 0, "miss");
  /* closest point from outside lies on the sphere, along the radius */
  double q[3];
  double dist = lsph_raycast_closest(rc, out, q, NULL);
  CHECK(fabs(dist - (sqrt(9 + 4) - 2)) < 0.02, "closest distance %g", dist);
  double rq = sqrt((q[0] - c[0]) * (q[0] - c[0]) + (q[1] - c[1]) * (q[1] - c[1]) +
                   (q[2] - c[2]) * (q[2] - c[2]));
  CHECK(fabs(rq - 2) < 0.02, "closest point radius %g", rq);
  lsph_raycast_free(rc);
  lsph_mesh_free(&m);

  /* a lattice-aligned cube: rays from lattice points meet edges and
   * vertices only in degenerate directions, which the vote outweighs */
  m.nv = 8;
  m.nt = 12;
  m.v = malloc(sizeof cube_v);
  m.t = malloc(12 * 3 * sizeof *m.t);
  for (int i = 0; i < 8; i++)
    for (int k = 0; k < 3; k++) m.v[3 * i + k] = 4 * cube_v[i][k];
  for (int t2 = 0; t2 < 12; t2++)
    for (int k = 0; k < 3; k++) m.t[3 * t2 + k] = (uint32_t)cube_t[t2][k];
  CHECK(lsph_raycast_new(&m, &rc, &e) == 0, "cube scene: %s", e.msg);
  size_t n_in = 0;
  for (int i = -2; i < 6; i++)
    for (int j = -2; j < 6; j++)
      for (int k = -2; k < 6; k++) {
        double p[3] = {i + 0.5, j + 0.5, k + 0.5};
        n_in += (size_t)lsph_raycast_inside(rc, p);
      }
  CHECK(n_in == 64, "lattice points inside a 4-cube: %zu", n_in);
  lsph_raycast_free(rc);
  lsph_mesh_free(&m);
}

int main(void) {
  test_readers();
  test_closed();
  test_raycast();
  return test_summary("seed_mesh");
}
