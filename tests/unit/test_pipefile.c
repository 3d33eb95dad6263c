/* The pipeline file: round trip of every set, byte-identical images, pipe
 * equals file, and readers refusing other formats, versions and truncation. */
#include <hdf5.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "lsph/pipefile.h"
#include "test_util.h"

static void fill(lsph_boundary *b, lsph_fluid *fl, lsph_materials *mt) {
  lsph_boundary_alloc(b, 5);
  for (size_t i = 0; i < b->n; i++) {
    b->x[i] = 1.5 * i;
    b->y[i] = -2.0 * i;
    b->z[i] = 1e-3 * i;
    b->nz[i] = 1.0;
    b->volume[i] = 0.125;
    b->kind[i] = (uint8_t)(i % 3);
    b->friction[i] = (uint8_t)(i % 2);
    b->layer[i] = (uint8_t)i;
  }
  lsph_fluid_alloc(fl, 3);
  for (size_t i = 0; i < fl->n; i++) {
    fl->x[i] = 10.0 + i;
    fl->vz[i] = -0.5 * i;
    fl->rho[i] = 2150.0 + i;
    fl->p[i] = 1e4 * i;
    fl->m[i] = 268.75;
    fl->material[i] = (int32_t)(i % 2);
  }
  lsph_material a = {"shuicheng", 2150, 255, 30e3, 30, 0, 0.05};
  lsph_material c = {"sand", 1379, 1, 0, 40, 0, 0.05};
  memset(mt, 0, sizeof *mt);
  lsph_materials_add(mt, &a);
  lsph_materials_add(mt, &c);
}

static lsph_file *build(const lsph_boundary *b, const lsph_fluid *fl,
                        const lsph_materials *mt) {
  lsph_error e = {0};
  lsph_meta m = {3, "PROJCS[\"test\"]", {500000.0, 4000000.0, 200.0}, 0.5};
  lsph_file *f = NULL;
  CHECK(lsph_file_new(&m, &f, &e) == 0, "new: %s", e.msg);
  CHECK(lsph_file_write_boundary(f, b, &e) == 0, "boundary: %s", e.msg);
  CHECK(lsph_file_write_fluid(f, "/fluid", fl, &e) == 0, "fluid: %s", e.msg);
  CHECK(lsph_file_write_materials(f, mt, &e) == 0, "materials: %s", e.msg);
  lsph_grid g;
  lsph_grid_alloc(&g, 4, 3);
  for (int i = 0; i < 12; i++) g.z[i] = i == 5 ? NAN : 100.0 + i;
  double gt[6] = {500000, 10, 0, 4000030, 0, -10};
  memcpy(g.gt, gt, sizeof gt);
  CHECK(lsph_file_write_grid(f, "/terrain/elevation", &g, "m", "DEM", &e) == 0, "grid: %s",
        e.msg);
  lsph_grid_free(&g);
  char *argv[] = {"/usr/bin/lsph-dem2bnd", "-s", "0.5", "my dem.tif"};
  CHECK(lsph_file_append_history(f, "dem2bnd", 4, argv, &e) == 0, "history: %s", e.msg);
  CHECK(lsph_file_append_history(f, "seed", 0, argv, &e) == 0, "history: %s", e.msg);
  return f;
}

static int same_bytes(const char *a, const char *b) {
  FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
  int same = fa && fb;
  while (same) {
    int ca = fgetc(fa), cb = fgetc(fb);
    if (ca != cb) same = 0;
    if (ca == EOF || cb == EOF) break;
  }
  if (fa) fclose(fa);
  if (fb) fclose(fb);
  return same;
}

/* Save f to "-" with stdout on a pipe, collected by a child into path. */
static void save_through_pipe(lsph_file *f, const char *path) {
  int fd[2];
  CHECK(pipe(fd) == 0, "pipe");
  pid_t pid = fork();
  if (pid == 0) {
    close(fd[1]);
    FILE *out = fopen(path, "wb");
    char buf[4096];
    ssize_t n;
    while ((n = read(fd[0], buf, sizeof buf)) > 0) fwrite(buf, 1, (size_t)n, out);
    fclose(out);
    _exit(0);
  }
  close(fd[0]);
  int saved = dup(STDOUT_FILENO);
  dup2(fd[1], STDOUT_FILENO);
  close(fd[1]);
  lsph_error e = {0};
  int st = lsph_file_save(f, "-", &e);
  dup2(saved, STDOUT_FILENO);
  close(saved);
  waitpid(pid, NULL, 0);
  CHECK(st == 0, "save to stdout: %s", e.msg);
}

static void expect_refused(const char *path, const char *needle) {
  lsph_file *f = NULL;
  lsph_error e = {0};
  int st = lsph_file_load(path, &f, &e);
  CHECK(st == LSPH_EDATA && f == NULL, "%s should be refused (status %d)", path, st);
  CHECK(strstr(e.msg, needle) != NULL, "message for %s: '%s' lacks '%s'", path, e.msg, needle);
  CHECK(strchr(e.msg, '\n') == NULL, "one line");
}

static void write_raw(const char *path, const void *buf, size_t n) {
  FILE *o = fopen(path, "wb");
  fwrite(buf, 1, n, o);
  fclose(o);
}

int main(void) {
  const char *dir = test_tmpdir();
  char pa[512], pb[512], pc[512];
  snprintf(pa, sizeof pa, "%s/a.h5", dir);
  snprintf(pb, sizeof pb, "%s/b.h5", dir);
  snprintf(pc, sizeof pc, "%s/c.h5", dir);
  lsph_boundary b;
  lsph_fluid fl;
  lsph_materials mt;
  fill(&b, &fl, &mt);
  lsph_error e = {0};

  /* the same content twice gives the same bytes; file equals pipe */
  lsph_file *f1 = build(&b, &fl, &mt);
  sleep(1); /* a recorded timestamp would differ now */
  lsph_file *f2 = build(&b, &fl, &mt);
  CHECK(lsph_file_save(f1, pa, &e) == 0, "save: %s", e.msg);
  save_through_pipe(f2, pb);
  CHECK(same_bytes(pa, pb), "a file sent down a pipe is byte-identical to the file");
  lsph_file_close(f1);
  lsph_file_close(f2);

  /* round trip */
  lsph_file *r = NULL;
  CHECK(lsph_file_load(pa, &r, &e) == 0, "load: %s", e.msg);
  if (r) {
    lsph_meta m;
    CHECK(lsph_file_get_meta(r, &m, &e) == 0, "meta: %s", e.msg);
    CHECK(m.dim == 3 && m.spacing == 0.5 && m.origin[0] == 500000.0 && m.origin[2] == 200.0,
          "meta values");
    CHECK(!strcmp(m.crs_wkt, "PROJCS[\"test\"]"), "crs %s", m.crs_wkt);
    lsph_meta_free(&m);
    lsph_boundary rb;
    CHECK(lsph_file_read_boundary(r, &rb, &e) == 0, "read boundary: %s", e.msg);
    CHECK(rb.n == b.n, "boundary count");
    for (size_t i = 0; i < b.n && rb.n == b.n; i++)
      CHECK(rb.x[i] == b.x[i] && rb.y[i] == b.y[i] && rb.z[i] == b.z[i] &&
                rb.nz[i] == b.nz[i] && rb.volume[i] == b.volume[i] &&
                rb.kind[i] == b.kind[i] && rb.friction[i] == b.friction[i] &&
                rb.layer[i] == b.layer[i],
            "boundary particle %zu", i);
    lsph_boundary_free(&rb);
    lsph_fluid rf;
    CHECK(lsph_file_read_fluid(r, "/fluid", &rf, &e) == 0, "read fluid: %s", e.msg);
    for (size_t i = 0; i < fl.n && rf.n == fl.n; i++)
      CHECK(rf.x[i] == fl.x[i] && rf.vz[i] == fl.vz[i] && rf.rho[i] == fl.rho[i] &&
                rf.p[i] == fl.p[i] && rf.m[i] == fl.m[i] && rf.material[i] == fl.material[i],
            "fluid particle %zu", i);
    lsph_fluid_free(&rf);
    lsph_materials rm;
    CHECK(lsph_file_read_materials(r, &rm, &e) == 0, "read materials: %s", e.msg);
    CHECK(rm.n == 2 && !strcmp(rm.m[0].name, "shuicheng") && rm.m[0].cohesion == 30e3 &&
              rm.m[1].friction_angle_deg == 40,
          "materials");
    lsph_materials_free(&rm);
    lsph_grid g;
    CHECK(lsph_file_read_grid(r, "/terrain/elevation", &g, &e) == 0, "grid: %s", e.msg);
    CHECK(g.nx == 4 && g.ny == 3 && g.gt[1] == 10 && isnan(g.z[5]) && g.z[6] == 106,
          "grid values");
    lsph_grid_free(&g);
    char *units = lsph_file_get_attr_str(r, "/fluid/pressure", "units", &e);
    CHECK(units && !strcmp(units, "Pa"), "units on every dataset");
    free(units);
    char *h = lsph_file_history(r);
    CHECK(!strncmp(h, "dem2bnd ", 8) && strstr(h, " -s 0.5 'my dem.tif'") && !strstr(h, "/usr/bin") &&
              strstr(h, "\nseed "),
          "history: %s", h);
    free(h);
    CHECK(lsph_file_require(r, "/run", "a run file", &e) == LSPH_EDATA &&
              strstr(e.msg, "not a run file"),
          "require: %s", e.msg);
    lsph_file_close(r);
  }

  /* refusals */
  write_raw(pc, "", 0);
  expect_refused(pc, "empty input");
  write_raw(pc, "ncols 3\nnrows 3\n", 16);
  expect_refused(pc, "not an HDF5 file");
  {
    FILE *in = fopen(pa, "rb");
    fseek(in, 0, SEEK_END);
    long n = ftell(in);
    fseek(in, 0, SEEK_SET);
    char *buf = malloc((size_t)n);
    fread(buf, 1, (size_t)n, in);
    fclose(in);
    write_raw(pc, buf, (size_t)n / 2);
    expect_refused(pc, "truncated or corrupt");
    free(buf);
  }
  /* another HDF5 file */
  hid_t fid = H5Fcreate(pc, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(fid);
  expect_refused(pc, "not an lsph pipeline file");
  /* a future version */
  lsph_meta m = {2, "", {0, 0, 0}, 1.0};
  lsph_file *fv = NULL;
  lsph_file_new(&m, &fv, &e);
  lsph_file_set_attr_i64(fv, "/", "format_version", 2, &e);
  lsph_file_save(fv, pc, &e);
  lsph_file_close(fv);
  expect_refused(pc, "format version 2");
  /* missing file */
  lsph_file *fm = NULL;
  CHECK(lsph_file_load("/nonexistent/x.h5", &fm, &e) == LSPH_EIO && strstr(e.msg, "cannot open"),
        "missing: %s", e.msg);

  /* a failed save leaves nothing */
  lsph_file_new(&m, &fv, &e);
  CHECK(lsph_file_save(fv, "/nonexistent-dir/out.h5", &e) == LSPH_EIO, "unwritable");
  lsph_file_close(fv);

  lsph_boundary_free(&b);
  lsph_fluid_free(&fl);
  lsph_materials_free(&mt);
  return test_summary("pipefile");
}
