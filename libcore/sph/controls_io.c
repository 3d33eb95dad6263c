#include "controls_io.h"

#include <stddef.h>
#include <string.h>

#define CONTROLS_F64(X)                                                          \
  X(h_factor) X(mu0_ratio) X(shear_floor) X(poisson_ratio) X(shear_modulus)  \
  X(basal_friction_deg) X(ep_damping) X(cfl) X(viscous_factor) X(force_factor) \
  X(c0) X(c0_beta) X(h_max) X(alpha_pi) X(beta_pi) X(delta_xi) X(delta_eps)      \
  X(gravity) X(density_band) X(dt_floor) X(pairing_limit) X(freeze_speed) X(end_time) \
  X(rest_fraction) X(rest_time) X(max_time) X(snapshot_every) X(series_every)
#define CONTROLS_INT(X)                                                          \
  X(kernel) X(rheology) X(free_slip) X(delta_form) X(viscous_form) X(integrator)  \
  X(reorder_every) X(until_rest) X(terrain_hold)

int sph_controls_write(lsph_file *f, const lsph_solver_controls *c, lsph_error *e) {
  int rc;
#define W(n) if ((rc = lsph_file_set_attr_f64(f, "/run", #n, 1, &c->n, e))) return rc;
  CONTROLS_F64(W)
#undef W
#define W(n) if ((rc = lsph_file_set_attr_i64(f, "/run", #n, (int64_t)c->n, e))) return rc;
  CONTROLS_INT(W)
#undef W
  if ((rc = lsph_file_set_attr_i64(f, "/run", "max_steps", (int64_t)c->max_steps, e))) return rc;
  const char *k = c->kernel == LSPH_KERNEL_WENDLAND ? "wendland" : "cubic";
  const char *r = c->rheology == LSPH_RHEO_BINGHAM         ? "bingham"
                  : c->rheology == LSPH_RHEO_NEWTONIAN     ? "newtonian"
                  : c->rheology == LSPH_RHEO_ELASTOPLASTIC ? "elastoplastic"
                                                           : "cross";
  if ((rc = lsph_file_set_attr_str(f, "/run", "kernel_name", k, e))) return rc;
  return lsph_file_set_attr_str(f, "/run", "rheology_name", r, e);
}

/* Controls that run files written before them lack: the caller's value
 * (the default) stands, so that older runs can be resumed. */
static int added_later(const char *name) {
  static const char *later[] = {"dt_floor", "pairing_limit", "viscous_form", "max_steps",
                                "freeze_speed", "integrator", "poisson_ratio",
                                "shear_modulus", "basal_friction_deg", "ep_damping",
                                "terrain_hold"};
  for (size_t k = 0; k < sizeof later / sizeof *later; k++)
    if (!strcmp(name, later[k])) return 1;
  return 0;
}

int sph_controls_read(lsph_file *f, lsph_solver_controls *c, lsph_error *e) {
  int rc;
  /* a run file from before the integrator control ran the predictor-corrector */
  if (!lsph_file_has_attr(f, "/run", "integrator")) c->integrator = LSPH_INTEGRATOR_PC;
#define SKIP(n) (added_later(#n) && !lsph_file_has_attr(f, "/run", #n))
#define R(n) \
  if (!SKIP(n) && (rc = lsph_file_get_attr_f64(f, "/run", #n, 1, &c->n, e))) return rc;
  CONTROLS_F64(R)
#undef R
  int64_t v;
#define R(n)                                                                  \
  if (!SKIP(n)) {                                                             \
    if ((rc = lsph_file_get_attr_i64(f, "/run", #n, &v, e))) return rc;       \
    c->n = (int)v;                                                            \
  }
  CONTROLS_INT(R)
#undef R
  if (!SKIP(max_steps)) {
    if ((rc = lsph_file_get_attr_i64(f, "/run", "max_steps", &v, e))) return rc;
    c->max_steps = (long)v;
  }
#undef SKIP
  return LSPH_OK;
}
