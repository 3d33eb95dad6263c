/* Material presets (key = value text), their validation and the table of
 * the values (lsph/material_values.h). */
#include "lsph/material.h"

#include "lsph/keyvalue.h"
#include "lsph/text.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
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

#define ROW(member, key, option, meta, dflt, lo, hi, bounds, units, need, file_units,    \
            description, help)                                                         \
  {#member, key, option, meta, dflt, lo, hi, LSPH_MV_##bounds, units, LSPH_MV_##need,  \
   file_units, description, help, offsetof(lsph_material, member)},
static const lsph_material_value rows[LSPH_MATERIAL_NVALUES] = {LSPH_MATERIAL_VALUES(ROW)};
#undef ROW

const lsph_material_value *lsph_material_values(void) { return rows; }

double *lsph_material_at(lsph_material *m, size_t k) {
  return (double *)((char *)m + rows[k].offset);
}

double lsph_material_get(const lsph_material *m, size_t k) {
  return *(const double *)((const char *)m + rows[k].offset);
}

void lsph_material_range(size_t k, char *out, size_t size) {
  lsph_text_range(rows[k].lo, rows[k].hi, 1, rows[k].bounds == LSPH_MV_CC, out, size);
}

void lsph_material_defaults(lsph_material *m) {
  memset(m, 0, sizeof *m);
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++) *lsph_material_at(m, k) = rows[k].dflt;
}

int lsph_material_read(const char *path, lsph_material *m, lsph_error *e) {
  lsph_material_defaults(m);
  FILE *fp = fopen(path, "r");
  if (!fp) return lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(errno));
  int seen[LSPH_MATERIAL_NVALUES] = {0}, named = 0;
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
    size_t k = 0;
    while (k < LSPH_MATERIAL_NVALUES && strcmp(ln.key, rows[k].key)) k++;
    if (k == LSPH_MATERIAL_NVALUES) {
      char known[256] = "name";
      for (size_t j = 0; j < LSPH_MATERIAL_NVALUES; j++) {
        size_t len = strlen(known);
        snprintf(known + len, sizeof known - len, ", %s", rows[j].key);
      }
      rc = lsph_fail(e, LSPH_EDATA, "%s: line %ld: unknown key '%.40s' (known: %s)", path,
                     ln.line, ln.key, known);
      break;
    }
    if ((rc = lsph_kv_number(&ln, path, lsph_material_at(m, k), e))) break;
    seen[k] = 1;
  }
  fclose(fp);
  if (rc) return rc;
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
    if (!seen[k] && rows[k].need == LSPH_MV_REQUIRED)
      return lsph_fail(e, LSPH_EDATA, "%s: no '%s' given", path, rows[k].key);
  if (!named) default_name(path, m->name, sizeof m->name);
  return lsph_material_validate(m, path, e);
}

int lsph_material_validate(const lsph_material *m, const char *what, lsph_error *e) {
  if (!m->name[0]) return lsph_fail(e, LSPH_EDATA, "%s: material has no name", what);
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++) {
    const lsph_material_value *r = &rows[k];
    const double v = lsph_material_get(m, k);
    if (v >= r->lo && (r->bounds == LSPH_MV_CC ? v <= r->hi : v < r->hi)) continue;
    char label[64], range[80];
    snprintf(label, sizeof label, "%s", r->key);
    for (char *c = label; *c; c++)
      if (*c == '_') *c = ' ';
    lsph_material_range(k, range, sizeof range);
    return lsph_fail(e, LSPH_EDATA, "%s: %s %g%s%s is not in %s", what, label, v,
                     *r->units ? " " : "", r->units, range);
  }
  /* dilation beyond friction would do work that the friction does not
   * dissipate (psi <= phi, Vermeer & de Borst 1984) */
  if (m->dilatancy_angle_deg > m->friction_angle_deg)
    return lsph_fail(e, LSPH_EDATA,
                     "%s: dilatancy angle %g degrees is larger than the friction angle %g", what,
                     m->dilatancy_angle_deg, m->friction_angle_deg);
  return LSPH_OK;
}

int lsph_material_equal(const lsph_material *a, const lsph_material *b) {
  if (strcmp(a->name, b->name)) return 0;
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++)
    if (lsph_material_get(a, k) != lsph_material_get(b, k)) return 0;
  return 1;
}

long lsph_materials_intern(lsph_materials *t, const lsph_material *m) {
  for (size_t i = 0; i < t->n; i++)
    if (lsph_material_equal(&t->m[i], m)) return (long)i;
  if (lsph_materials_add(t, m)) return -1;
  return (long)t->n - 1;
}
