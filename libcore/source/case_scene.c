/* lsph-case's scenes (lsph/case_cli.h): built from the box builders
 * (lsph/box.h) and written as a seeded pipeline file, so that they run
 * through the real file contract and the real lsph-run. */
#include <math.h>
#include <string.h>

#include "lsph/box.h"
#include "lsph/case_cli.h"
#include "lsph/hydrostatic.h"
#include "lsph/pipefile.h"

/* Moves the boundary particles [from, b->n) by (dx, 0, dz): the box
 * builders put each piece at the origin. */
static void shift(lsph_boundary *b, size_t from, double dx, double dz) {
  for (size_t i = from; i < b->n; i++) {
    b->x[i] += dx;
    b->z[i] += dz;
  }
}

int lsph_case_write(const lsph_case_cli *c, const char *output, int argc, char **argv,
                    lsph_error *e) {
  const int dim = c->dim, layers = c->layers, no_fluid = c->no_fluid;
  const double dp = c->dp, width = c->width, height = c->height, length = c->length;
  const double column = c->column, angle = c->angle, aspect = c->aspect;
  const double wall_height = c->wall_height;
  const char *scene = c->scene;
  lsph_material m = c->material;
  lsph_boundary b = {0};
  lsph_fluid f = {0};
    int rc = 0;
  const double g = LSPH_GRAVITY;
  if (!strcmp(scene, "tank")) {
    double W = width > 0 ? width : 1.0, H = height > 0 ? height : 1.0;
    double size[3] = {W, W, 0}, lo[3] = {0, 0, 0}, fs[3] = {W, W, H};
    rc = lsph_box_tank(&b, dim, dp, size, 1.3 * H, layers, LSPH_BND_WALL, 1, e);
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, 0, m.density, g, 0, e);
  } else if (!strcmp(scene, "dam-break")) {
    double a = column, W = width > 0 ? width : a;
    double H = height > 0 ? height : 2 * a, L = length > 0 ? length : 4 * a;
        double size[3] = {L, W, 0}, lo[3] = {0, 0, 0}, fs[3] = {a, W, H};
    rc = lsph_box_tank(&b, dim, dp, size, fmax(2.6 * a, 1.3 * H), layers, LSPH_BND_WALL, 1, e);
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, 0, m.density, g, 0, e);
  } else if (!strcmp(scene, "incline")) {
    double L = length > 0 ? length : 0.5, W = width > 0 ? width : 0.3, H = height > 0 ? height : 0.2;
    rc = lsph_box_plate(&b, dim, dp, 6 * L, W + 10 * dp, layers, angle, LSPH_BND_TERRAIN, 1, e);
    double lo[3] = {L, 5 * dp, 0}, fs[3] = {L, W, H};
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, angle, m.density, g, 0, e);
  } else if (!strcmp(scene, "column")) {
    double L0 = column, H0 = aspect * column, W = width > 0 ? width : L0;
    double size[3] = {L0 * (1 + 3 * aspect), W, 0}, lo[3] = {0, 0, 0}, fs[3] = {L0, W, H0};
    rc = lsph_box_tank(&b, dim, dp, size, 1.3 * H0, layers, LSPH_BND_WALL, 1, e);
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, 0, m.density, g, 0, e);
  } else if (!strcmp(scene, "channel") || !strcmp(scene, "film")) {
    int film = !strcmp(scene, "film");
    double H = height > 0 ? height : 0.1, L = length > 0 ? length : (film ? 12 : 6) * H;
    double over = film ? (2 + tan(angle * M_PI / 180)) * H : H;
    double lo[3] = {over, 0, 0}, fs[3] = {L, 0, H};
    rc = lsph_box_plate(&b, dim, dp, L + 2 * over, 0, layers, angle, LSPH_BND_WALL, 1, e);
    if (!rc && !film) rc = lsph_box_cover(&b, dim, dp, L + 2 * over, 0, H, layers, angle, LSPH_BND_WALL, 1, e);
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, angle, m.density, g, 0, e);
  } else if (!strcmp(scene, "flume")) {
    double L = length > 0 ? length : 0.6, H = height > 0 ? height : 0.25;
    double a = angle * M_PI / 180, slope = 2.5 * L, floor_len = 2.4 * L + 6 * dp;
    double kx = slope * cos(a), kz = -slope * sin(a), wx = kx + 0.4 * L; /* foot, wall face */
    size_t n0 = b.n;
    /* the plate starts 3 dp behind the top wall and the floor 3 dp under
     * the foot of the plate and ends 3 dp behind the end wall: no gaps at
     * the corners */
    rc = lsph_box_plate(&b, dim, dp, slope + 3 * dp, 0, layers, angle, LSPH_BND_WALL, 1, e);
    if (!rc) shift(&b, n0, -3 * dp * cos(a), 3 * dp * sin(a));
    /* the top wall: a plate turned to face down the slope, standing 1.5 H on it */
    n0 = b.n;
    if (!rc) rc = lsph_box_plate(&b, dim, dp, 1.5 * H, 0, layers, 90 + angle, LSPH_BND_WALL, 0, e);
    if (!rc) shift(&b, n0, 1.5 * H * sin(a), 1.5 * H * cos(a));
    n0 = b.n;
    if (!rc) rc = lsph_box_plate(&b, dim, dp, floor_len + 6 * dp, 0, layers, 0, LSPH_BND_WALL, 1, e);
    if (!rc) shift(&b, n0, kx - 3 * dp, kz);
    double wlo[3] = {wx, 0, kz}, whi[3] = {wx + 6 * dp, 0, kz + wall_height};
    if (!rc) rc = lsph_box_solid(&b, dim, dp, wlo, whi, LSPH_BND_OBSTACLE, 0, e);
    /* the end wall: a plate standing up, facing -x */
    n0 = b.n;
    if (!rc) rc = lsph_box_plate(&b, dim, dp, 2 * H, 0, layers, -90, LSPH_BND_WALL, 0, e);
    if (!rc) shift(&b, n0, kx + floor_len, kz);
    double lo[3] = {0, 0, 0}, fs[3] = {L, 0, H};
    if (!rc && !no_fluid) rc = lsph_box_fluid(&f, dim, dp, lo, fs, angle, m.density, g, 0, e);
  } else
    rc = lsph_fail(e, LSPH_EUSAGE, "unknown scene '%s'", scene); /* lsph_case_cli_parse's check */
  if (!rc) rc = lsph_material_validate(&m, "the material given", e);
  lsph_materials mat = {0};
  lsph_file *file = NULL;
  lsph_meta meta = {dim, "", {0, 0, 0}, dp};
  if (!rc && lsph_materials_add(&mat, &m)) rc = lsph_fail(e, LSPH_ENOMEM, "out of memory");
  if (!rc) rc = lsph_file_new(&meta, &file, e);
  if (!rc) rc = lsph_file_write_boundary(file, &b, e);
  if (!rc && !no_fluid) rc = lsph_file_write_fluid(file, "/fluid", &f, e);
  if (!rc && !no_fluid) rc = lsph_file_write_materials(file, &mat, e);
  if (!rc) rc = lsph_file_append_history(file, "lsph-case", argc, argv, e);
  if (!rc) rc = lsph_file_save(file, output, e);
  if (file) lsph_file_close(file);
  lsph_boundary_free(&b);
  lsph_fluid_free(&f);
  lsph_materials_free(&mat);
  return rc;
}
