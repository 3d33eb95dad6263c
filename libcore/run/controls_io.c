#include "controls_io.h"

#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "lsph/run_options.h"

/* one attribute per kind; the compiler checks the member's type */
static int write_F64(lsph_file *f, const char *n, const double *v, lsph_error *e) {
  return lsph_file_set_attr_f64(f, "/run", n, 1, v, e);
}
static int write_int(lsph_file *f, const char *n, const int *v, lsph_error *e) {
  return lsph_file_set_attr_i64(f, "/run", n, (int64_t)*v, e);
}
static int write_LONG(lsph_file *f, const char *n, const long *v, lsph_error *e) {
  return lsph_file_set_attr_i64(f, "/run", n, (int64_t)*v, e);
}
#define write_INT write_int
#define write_FLAG write_int
#define write_ENUM write_int

static int read_F64(lsph_file *f, const char *n, double *v, lsph_error *e) {
  return lsph_file_get_attr_f64(f, "/run", n, 1, v, e);
}
static int read_int(lsph_file *f, const char *n, int *v, lsph_error *e) {
  int64_t x;
  int rc = lsph_file_get_attr_i64(f, "/run", n, &x, e);
  if (!rc) *v = (int)x;
  return rc;
}
static int read_LONG(lsph_file *f, const char *n, long *v, lsph_error *e) {
  int64_t x;
  int rc = lsph_file_get_attr_i64(f, "/run", n, &x, e);
  if (!rc) *v = (long)x;
  return rc;
}
#define read_INT read_int
#define read_FLAG read_int
#define read_ENUM read_int

/* the name of an ENUM control beside its value (kernel_name, rheology_name) */
static int write_name(lsph_file *f, const char *member, const char *names, int v,
                      lsph_error *e) {
  char attr[64], name[64];
  snprintf(attr, sizeof attr, "%s_name", member);
  if (lsph_run_control_enum_name(names, v, name, sizeof name))
    lsph_run_control_enum_name(names, 0, name, sizeof name);
  return lsph_file_set_attr_str(f, "/run", attr, name, e);
}

int sph_controls_write(lsph_file *f, const lsph_solver_controls *c, lsph_error *e) {
  int rc;
#define W(kind, member, option, letter, meta, dflt, lo, hi, bounds, units, group, file, help)   \
  if (LSPH_RC_##file != LSPH_RC_NONE && (rc = write_##kind(f, #member, &c->member, e)))          \
    return rc;
#define NONE(...)
  LSPH_RUN_CONTROLS(W, NONE)
#undef W
#define W(kind, member, option, letter, meta, dflt, lo, hi, bounds, units, group, file, help)   \
  if (LSPH_RC_##file == LSPH_RC_NAMED && (rc = write_name(f, #member, meta, (int)c->member, e))) \
    return rc;
  LSPH_RUN_CONTROLS(W, NONE)
#undef W
  return LSPH_OK;
}

int sph_controls_read(lsph_file *f, lsph_solver_controls *c, lsph_error *e) {
  int rc;
  /* a run file from before the integrator control ran the predictor-corrector */
  if (!lsph_file_has_attr(f, "/run", "integrator")) c->integrator = LSPH_INTEGRATOR_PC;
  /* LATER: controls that run files written before them lack; the caller's
   * value (the default) stands, so that older runs can be resumed */
#define R(kind, member, option, letter, meta, dflt, lo, hi, bounds, units, group, file, help)   \
  if (LSPH_RC_##file != LSPH_RC_NONE &&                                                        \
      !(LSPH_RC_##file == LSPH_RC_LATER && !lsph_file_has_attr(f, "/run", #member)) &&         \
      (rc = read_##kind(f, #member, &c->member, e)))                                            \
    return rc;
  LSPH_RUN_CONTROLS(R, NONE)
#undef R
  return LSPH_OK;
}

void sph_controls_resume(lsph_solver_controls *c, const lsph_solver_controls *caller) {
#define K(kind, member, option, letter, meta, dflt, lo, hi, bounds, units, group, file, help)   \
  if (LSPH_RC_##group == LSPH_RC_RUN) c->member = caller->member;
  LSPH_RUN_CONTROLS(K, NONE)
#undef K
#undef NONE
}
