/* Material presets: the shipped ones carry the paper's tables; bad
 * presets and out-of-range values are refused with one line. */
#include <stdlib.h>
#include <string.h>

#include "lsph/material.h"
#include "test_util.h"

static const char *preset(const char *name) {
  static char buf[1024];
  const char *src = getenv("LSPH_SOURCE");
  snprintf(buf, sizeof buf, "%s/data/materials/%s", src ? src : ".", name);
  return buf;
}

static const char *write_tmp(const char *name, const char *text) {
  static char buf[512];
  snprintf(buf, sizeof buf, "%s/%s", test_tmpdir(), name);
  FILE *f = fopen(buf, "w");
  fputs(text, f);
  fclose(f);
  return buf;
}

static void expect_refusal(const char *name, const char *text, const char *needle) {
  lsph_material m;
  lsph_error e;
  lsph_error_clear(&e);
  const char *path = write_tmp(name, text);
  int st = lsph_material_read(path, &m, &e);
  CHECK(st != 0 && strstr(e.msg, needle) && strstr(e.msg, name) && !strchr(e.msg, '\n'),
        "%s: expected '%s', got '%s'", name, needle, e.msg);
}

int main(void) {
  lsph_material m;
  lsph_error e;
  /* Table 3 of the reference paper (Shuicheng) */
  int st = lsph_material_read(preset("shuicheng.toml"), &m, &e);
  CHECK(st == 0, "shuicheng: %s", e.msg);
  CHECK(!strcmp(m.name, "shuicheng"), "name %s", m.name);
  CHECK_CLOSE(m.density, 2150, 0, "shuicheng density");
  CHECK_CLOSE(m.viscosity, 255, 0, "shuicheng viscosity");
  CHECK_CLOSE(m.cohesion, 30000, 0, "shuicheng cohesion");
  CHECK_CLOSE(m.friction_angle_deg, 30, 0, "shuicheng friction angle");
  /* Table 1 (Moriguchi sand) */
  st = lsph_material_read(preset("moriguchi-sand.toml"), &m, &e);
  CHECK(st == 0, "moriguchi: %s", e.msg);
  CHECK_CLOSE(m.density, 1379, 0, "sand density");
  CHECK_CLOSE(m.viscosity, 1, 0, "sand viscosity");
  CHECK_CLOSE(m.cohesion, 0, 0, "sand cohesion");
  CHECK_CLOSE(m.friction_angle_deg, 40, 0, "sand friction angle");

  /* name from the file name, comments, table headers, quoted strings */
  const char *p = write_tmp("clay-lobe.toml",
                            "# a comment\n[material]\ndensity = 1800 # kg/m^3\n"
                            "viscosity=12.5\ncohesion = 5e3\nfriction_angle = 0\n");
  st = lsph_material_read(p, &m, &e);
  CHECK(st == 0 && !strcmp(m.name, "clay-lobe") && m.cohesion == 5000 &&
            m.viscosity == 12.5,
        "defaults: %s / %s", e.msg, m.name);

  expect_refusal("phi90.toml", "density=2000\nviscosity=1\ncohesion=0\nfriction_angle=90\n",
                 "friction angle");
  expect_refusal("phineg.toml", "density=2000\nviscosity=1\ncohesion=0\nfriction_angle=-1\n",
                 "friction angle");
  expect_refusal("visc.toml", "density=2000\nviscosity=-3\ncohesion=0\nfriction_angle=30\n",
                 "viscosity");
  expect_refusal("dens.toml", "density=0\nviscosity=3\ncohesion=0\nfriction_angle=30\n",
                 "density");
  expect_refusal("coh.toml", "density=2000\nviscosity=3\ncohesion=-1\nfriction_angle=30\n",
                 "cohesion");
  expect_refusal("typo.toml", "density=2000\nviscosty=3\ncohesion=0\nfriction_angle=30\n",
                 "unknown key 'viscosty'");
  expect_refusal("missing.toml", "density=2000\ncohesion=0\nfriction_angle=30\n",
                 "no 'viscosity'");
  expect_refusal("nan.toml", "density=heavy\n", "not a number");
  expect_refusal("noeq.toml", "density 2000\n", "key = value");

  /* validation of values given directly */
  lsph_material d = {"direct", 2000, 10, 0, 89.9};
  CHECK(lsph_material_validate(&d, "options", &e) == 0, "89.9 degrees is valid");
  d.friction_angle_deg = 90;
  CHECK(lsph_material_validate(&d, "options", &e) != 0, "90 degrees is refused");

  /* interning: equal materials share a row */
  lsph_materials t = {0, NULL};
  lsph_material a = {"a", 2000, 10, 0, 30}, b = {"b", 2000, 10, 0, 30};
  CHECK(lsph_materials_intern(&t, &a) == 0 && lsph_materials_intern(&t, &b) == 1 &&
            lsph_materials_intern(&t, &a) == 0 && t.n == 2,
        "intern");
  lsph_materials_free(&t);
  return test_summary("seed_material");
}
