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
  lsph_material d = {"direct", 2000, 10, 0, 89.9, 0, 0.05};
  CHECK(lsph_material_validate(&d, "options", &e) == 0, "89.9 degrees is valid");
  d.friction_angle_deg = 90;
  CHECK(lsph_material_validate(&d, "options", &e) != 0, "90 degrees is refused");

  /* every row of the table (lsph/material_values.h): a preset key read
   * into its member, refused without it when REQUIRED, and its range's
   * bounds (lo given, hi given: refused, or accepted when closed) */
  const lsph_material_value *v = lsph_material_values();
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++) {
    for (int which = 0; which < 3; which++) { /* 0: lo, 1: hi, 2: without key k */
      char text[1024] = "name = rows\n", label[64];
      for (size_t j = 0; j < LSPH_MATERIAL_NVALUES; j++) {
        if (j == k && which == 2) continue;
        size_t len = strlen(text);
        snprintf(text + len, sizeof text - len, "%s = %.17g\n", v[j].key,
                 j == k && which == 1 ? v[j].hi : v[j].lo);
      }
      snprintf(label, sizeof label, "%s", v[k].key);
      for (char *c = label; *c; c++) *c = *c == '_' ? ' ' : *c;
      lsph_error_clear(&e);
      st = lsph_material_read(write_tmp("rows.toml", text), &m, &e);
      if (which == 0)
        CHECK(st == 0 && *lsph_material_at(&m, k) == v[k].lo, "%s = %g read: %s", v[k].key,
              v[k].lo, e.msg);
      else if (which == 1 && v[k].bounds == LSPH_MV_CC)
        CHECK(st == 0 && *lsph_material_at(&m, k) == v[k].hi, "%s = %g (closed) read: %s",
              v[k].key, v[k].hi, e.msg);
      else if (which == 1)
        CHECK(st == LSPH_EDATA && strstr(e.msg, label) && strstr(e.msg, "is not in ["),
              "%s = %g (open) refused: %s", v[k].key, v[k].hi, e.msg);
      else if (v[k].need == LSPH_MV_REQUIRED)
        CHECK(st == LSPH_EDATA && strstr(e.msg, v[k].key) && strstr(e.msg, "given"),
              "without %s: %s", v[k].key, e.msg);
      else
        CHECK(st == 0 && *lsph_material_at(&m, k) == v[k].dflt, "without %s: %s", v[k].key,
              e.msg);
    }
  }
  /* below lo: refused with the range, as the table writes it */
  d = (lsph_material){"direct", 0.5, 10, 0, 30, 0, 0.05};
  CHECK(lsph_material_validate(&d, "options", &e) == LSPH_EDATA &&
            !strcmp(e.msg, "options: density 0.5 kg/m^3 is not in [1, 100000]"),
        "density 0.5: '%s'", e.msg);
  d = (lsph_material){"direct", 2000, 10, 0, 30, 0, 0.05};
  lsph_material same = d;
  CHECK(lsph_material_equal(&d, &same), "equal");
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++) {
    same = d;
    *lsph_material_at(&same, k) += 1;
    CHECK(!lsph_material_equal(&d, &same), "%s differs: not equal", v[k].key);
  }

  /* interning: equal materials share a row */
  lsph_materials t = {0, NULL};
  lsph_material a = {"a", 2000, 10, 0, 30, 0, 0.05}, b = {"b", 2000, 10, 0, 30, 0, 0.05};
  CHECK(lsph_materials_intern(&t, &a) == 0 && lsph_materials_intern(&t, &b) == 1 &&
            lsph_materials_intern(&t, &a) == 0 && t.n == 2,
        "intern");
  lsph_materials_free(&t);
  return test_summary("seed_material");
}
