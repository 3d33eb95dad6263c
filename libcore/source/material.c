/* Material presets (key = value text) and their validation. */
#include "lsph/material.h"

#include "lsph/keyvalue.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void default_name(const char *path, char *name, size_t len) {
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  snprintf(name, len, "%s", base);
  char *dot = strrchr(name, '.');
  if (dot && dot != name) *dot = '\0';
}

int lsph_material_read(const char *path, lsph_material *m, lsph_error *e) {
  memset(m, 0, sizeof *m);
  FILE *fp = fopen(path, "r");
  if (!fp) return lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(errno));
  enum { K_DENSITY, K_VISCOSITY, K_COHESION, K_FRICTION, NKEYS };
  static const char *keys[NKEYS] = {"density", "viscosity", "cohesion", "friction_angle"};
  double *dst[NKEYS] = {&m->density, &m->viscosity, &m->cohesion, &m->friction_angle_deg};
  int seen[NKEYS] = {0}, named = 0;
  lsph_kv_line ln = {0};
  int rc;
  while (!(rc = lsph_kv_next(fp, path, &ln, e)) && !ln.eof) {
    if (ln.header) continue; /* a TOML table header: the keys below still apply */
    if (!strcmp(ln.key, "name")) {
      char name[sizeof m->name + 1];
      rc = lsph_kv_string(&ln, path, 1, name, sizeof name, e);
      if (rc || strlen(name) >= sizeof m->name) {
        if (!rc)
          rc = lsph_fail(e, LSPH_EDATA, "%s: line %ld: name longer than %zu characters",
                         path, ln.line, sizeof m->name - 1);
        break;
      }
      snprintf(m->name, sizeof m->name, "%s", name);
      named = 1;
      continue;
    }
    int k = 0;
    while (k < NKEYS && strcmp(ln.key, keys[k])) k++;
    if (k == NKEYS) {
      rc = lsph_fail(e, LSPH_EDATA,
                     "%s: line %ld: unknown key '%.40s' (known: name, density, viscosity, "
                     "cohesion, friction_angle)", path, ln.line, ln.key);
      break;
    }
    if ((rc = lsph_kv_number(&ln, path, dst[k], e))) break;
    seen[k] = 1;
  }
  fclose(fp);
  if (rc) return rc;
  for (int k = 0; k < NKEYS; k++)
    if (!seen[k]) return lsph_fail(e, LSPH_EDATA, "%s: no '%s' given", path, keys[k]);
  if (!named) default_name(path, m->name, sizeof m->name);
  return lsph_material_validate(m, path, e);
}

int lsph_material_validate(const lsph_material *m, const char *what, lsph_error *e) {
  if (!m->name[0]) return lsph_fail(e, LSPH_EDATA, "%s: material has no name", what);
  if (!(m->density >= LSPH_DENSITY_MIN && m->density <= LSPH_DENSITY_MAX))
    return lsph_fail(e, LSPH_EDATA, "%s: density %g kg/m^3 is outside %g to %g", what,
                     m->density, LSPH_DENSITY_MIN, LSPH_DENSITY_MAX);
  if (!(m->viscosity >= 0 && m->viscosity <= LSPH_VISCOSITY_MAX))
    return lsph_fail(e, LSPH_EDATA, "%s: viscosity %g Pa s is outside 0 to %g", what,
                     m->viscosity, LSPH_VISCOSITY_MAX);
  if (!(m->cohesion >= 0 && m->cohesion <= LSPH_COHESION_MAX))
    return lsph_fail(e, LSPH_EDATA, "%s: cohesion %g Pa is outside 0 to %g", what,
                     m->cohesion, LSPH_COHESION_MAX);
  if (!(m->friction_angle_deg >= 0 && m->friction_angle_deg < 90))
    return lsph_fail(e, LSPH_EDATA,
                     "%s: friction angle %g degrees must be in [0, 90)", what,
                     m->friction_angle_deg);
  return LSPH_OK;
}

int lsph_material_equal(const lsph_material *a, const lsph_material *b) {
  return !strcmp(a->name, b->name) && a->density == b->density &&
         a->viscosity == b->viscosity && a->cohesion == b->cohesion &&
         a->friction_angle_deg == b->friction_angle_deg;
}

long lsph_materials_intern(lsph_materials *t, const lsph_material *m) {
  for (size_t i = 0; i < t->n; i++)
    if (lsph_material_equal(&t->m[i], m)) return (long)i;
  if (lsph_materials_add(t, m)) return -1;
  return (long)t->n - 1;
}
