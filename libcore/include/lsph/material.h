/* Landslide materials: the rheology parameters of one row of /materials
 * (Bingham viscosity, Mohr-Coulomb cohesion and friction angle, density),
 * read from small preset files or given directly, and validated. Every
 * value, its key, option, range and column are one row of the table in
 * lsph/material_values.h. */
#ifndef LSPH_MATERIAL_H
#define LSPH_MATERIAL_H

#include <stddef.h>

#include "lsph/particles.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Read a preset: one `key = value` per line, `#` starts a comment, string
 * values may be quoted (a TOML subset). Keys: name and the keys of the
 * table (density kg/m^3, viscosity = Bingham mu_B Pa s, cohesion Pa,
 * friction_angle degrees); every REQUIRED key is required, an OPTIONAL one
 * takes its default, unknown keys are refused (typos would otherwise pass
 * silently). name defaults to the file's base name without extension. The
 * result is validated. */
int lsph_material_read(const char *path, lsph_material *m, lsph_error *e);

/* Check every value against the table's range ("what: density -5 kg/m^3
 * is not in [1, 100000]") and a non-empty name. `what` names the material's
 * origin in the message. */
int lsph_material_validate(const lsph_material *m, const char *what, lsph_error *e);

/* No name, every value its table default (lsph-case's water). */
void lsph_material_defaults(lsph_material *m);

/* 1 when a and b have the same name and parameters. */
int lsph_material_equal(const lsph_material *a, const lsph_material *b);

/* Index of m in t, adding it when absent; -1 when out of memory. */
long lsph_materials_intern(lsph_materials *t, const lsph_material *m);

/* One row of the table of lsph/material_values.h, for the code that walks
 * it (the preset reader, /materials, lsph-seed's options, tests). */
typedef struct lsph_material_value {
  const char *member;      /* of lsph_material ("friction_angle_deg") */
  const char *key;         /* preset key and /materials column ("friction_angle") */
  const char *option;      /* long option without "--" ("friction-angle") */
  const char *meta;        /* its argument in --help ("DEG") */
  double dflt, lo, hi;
  int bounds;              /* enum lsph_mv_bounds: LSPH_MV_CC or LSPH_MV_CO */
  const char *units;       /* of messages ("degrees") */
  int need;                /* enum lsph_mv_need */
  const char *file_units;  /* the column's units attribute ("degree") */
  const char *description; /* the column's description attribute */
  const char *help;        /* lsph-seed --help text, %R: the range */
  size_t offset;           /* of the member in lsph_material */
} lsph_material_value;

/* The rows, LSPH_MATERIAL_NVALUES of them, in the table's order. */
const lsph_material_value *lsph_material_values(void);
/* Value k of m (the member of row k). */
double *lsph_material_at(lsph_material *m, size_t k);
double lsph_material_get(const lsph_material *m, size_t k);
/* The range of row k as "[lo, hi)" (lsph_text_range) into out. */
void lsph_material_range(size_t k, char *out, size_t size);

#ifdef __cplusplus
}
#endif
#endif
