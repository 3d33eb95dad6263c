/* The SPH solver of `run` (docs/solver.md): weakly compressible SPH with
 * delta-SPH, Tait EOS, Cross / Bingham / Newtonian rheology with a
 * Mohr-Coulomb yield stress, Adami walls with the friction boundary, and the
 * predictor-corrector of the paper (eqs 4-28), in 2D and 3D.
 *
 * Two levels: lsph_sim (here, the numerical core, sph/) runs a scene held
 * in memory (tests, other tools); lsph/run.h's lsph_run_file, in the run
 * wing (run/), reads a seeded pipeline file, runs it and writes /run. */
#ifndef LSPH_SOLVER_H
#define LSPH_SOLVER_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "lsph/log.h"
#include "lsph/particles.h"
#include "lsph/run_controls.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

enum lsph_kernel_type { LSPH_KERNEL_CUBIC = 0, LSPH_KERNEL_WENDLAND = 1 };
/* The rheology: the paper's Cross model, plain Bingham, Newtonian, or the
 * elasto-plastic model (docs/solver.md, "Elasto-plastic"): a hypoelastic
 * deviatoric stress (Jaumann rate) bounded by Drucker-Prager matched to
 * Mohr-Coulomb, solid below yield, with a Coulomb friction boundary. */
enum lsph_rheology {
  LSPH_RHEO_CROSS = 0,
  LSPH_RHEO_BINGHAM = 1,
  LSPH_RHEO_NEWTONIAN = 2,
  LSPH_RHEO_ELASTOPLASTIC = 3
};
enum lsph_delta_form { LSPH_DELTA_NONE = 0, LSPH_DELTA_PLAIN = 1, LSPH_DELTA_MARRONE = 2 };
/* The viscous force: the divergence of the stress tau = 2 mu_eff D' (the
 * paper's eqs 23-24), or Morris et al. 1997's pairwise Laplacian with the
 * same mu_eff. */
enum lsph_viscous_form { LSPH_VISCOUS_STRESS = 0, LSPH_VISCOUS_MORRIS = 1 };
/* The time integrator: the paper's predictor-corrector (eqs 25-27), whose
 * predictor takes the rates of the step's start, two evaluations a step; or
 * the same step with the predictor taking the rates of the last step's
 * mid-point (predict-evaluate-correct, as PySPH's PECIntegrator), one
 * evaluation a step (docs/solver.md, "Time integration"). */
enum lsph_integrator { LSPH_INTEGRATOR_PC = 0, LSPH_INTEGRATOR_PEC = 1 };
enum lsph_dt_limit { LSPH_DT_CFL = 0, LSPH_DT_VISCOUS = 1, LSPH_DT_FORCE = 2 };

/* The artificial viscosity's alpha for the elasto-plastic model (lsph-run
 * takes it when --alpha is not given): 1, as in elasto-plastic SPH for soils
 * (Bui et al. 2008); with the paper's 0.1 the elastic waves of a mass at
 * rest ring on and ratchet it down a slope (docs/solver.md). */
#define LSPH_EP_ALPHA 1.0

/* Every physical and numerical control, one member per C row of the table
 * in lsph/run_controls.h (which gives each its default, range, units and
 * meaning); lsph/run.h's lsph_solver_defaults gives the defaults (the
 * paper's values).
 * Zero in the "auto" fields (h_factor, c0, h_max, shear_modulus) means:
 * derive from the scene; basal_friction_deg < 0: the material's. */
#define LSPH_RC_MEMBER(kind, member, ...) LSPH_RC_TYPE_##kind member;
#define LSPH_RC_NO_MEMBER(...)
typedef struct lsph_solver_controls {
  LSPH_RUN_CONTROLS(LSPH_RC_MEMBER, LSPH_RC_NO_MEMBER)
} lsph_solver_controls;
#undef LSPH_RC_MEMBER
#undef LSPH_RC_NO_MEMBER

/* ---- a scene in memory ---- */

typedef struct lsph_sim lsph_sim;

/* Copies the particles. dp is the particle spacing of the scene. */
int lsph_sim_create(int dim, double dp, const lsph_boundary *b, const lsph_fluid *f,
                    const lsph_materials *mat, const lsph_solver_controls *c,
                    lsph_sim **out, lsph_error *e);
void lsph_sim_free(lsph_sim *s);
/* The bytes the sim holds on the heap: the state arrays of the field
 * tables, the neighbour lists with their slots as sized, the packed rows,
 * the boundary, the cell lists and the terrain (docs/performance.md,
 * "Memory"). resident 1: the pages a run has written by its peak (the
 * rows in use, the fluid's boundary lists whole, the boundary's
 * extrapolated values on its active particles), what peak RSS measures;
 * 2: the pages written so far (the fluid's boundary lists as the builds so
 * far wrote them); 0: the capacity allocated. */
size_t lsph_sim_memory(const lsph_sim *s, int resident);

/* The terrain of a scene on a DEM as a height function: after every step a
 * fluid particle below its surface is put back on it (docs/solver.md,
 * "Terrain that holds"). The sim takes t over (frees it); NULL removes it. */
struct lsph_heightfield;
int lsph_sim_set_terrain(lsph_sim *s, struct lsph_heightfield *t);

/* Advance one time step. A blow-up (NaN, density out of band, a particle
 * through a boundary or out of the domain) fails with LSPH_EBLOWUP and a line
 * naming step, time, particle and cause; the state before it stays
 * available through lsph_sim_fluid(s, 1, ...). */
int lsph_sim_step(lsph_sim *s, lsph_error *e);
/* Step until time >= t. */
int lsph_sim_advance_to(lsph_sim *s, double t, lsph_error *e);

/* The particles in their original order: which 0 the current state, 1 the
 * last state that passed the guards (differs only after a blow-up). */
int lsph_sim_fluid(const lsph_sim *s, int which, lsph_fluid *out);
/* The elasto-plastic model's stress, in the same order and for the same
 * state as lsph_sim_fluid: stress[6 i + k] the deviatoric stress of
 * particle i in XDMF's Tensor6 order (xx, xy, xz, yy, yz, zz), Pa, and
 * yield[i] = sqrt(J2) / (c + p tan(phi)) of its material, 1 on the yield
 * surface (its largest value; below it the mass is elastic). Either
 * pointer may be NULL. LSPH_EUSAGE when the run is not elasto-plastic. */
int lsph_sim_is_plastic(const lsph_sim *s);
int lsph_sim_plastic_state(const lsph_sim *s, int which, double *stress, double *yield,
                           lsph_error *e);
/* The elasto-plastic model's accumulated plastic strains, in the same order:
 * shear[i] the plastic shear strain, volume[i] the plastic volumetric strain
 * (dilation positive; 0 with the dilatancy angle 0), as of the end of the
 * last step (for the last good state too). Either pointer may be NULL. */
int lsph_sim_plastic_strain(const lsph_sim *s, double *shear, double *volume, lsph_error *e);

typedef struct lsph_sim_stats {
  double time, dt;         /* current time; the step about to be taken (or last) */
  int dt_limit;            /* enum lsph_dt_limit of that step */
  long steps;
  double h, c0, h_max;
  double kinetic_energy, max_speed, mass;
  double momentum[3];
  double front, rear, front_speed, rear_speed; /* along `direction` */
  double direction[3];
  double obstacle_force[3];/* N (N/m in 2D) on kind=1 boundaries */
  double max_pressure;
  size_t active_boundary;  /* boundary particles near fluid in the last evaluation */
  /* the terrain that holds: particles put back on it in the last step, and
   * in all (particle-steps) and the steps that needed it */
  double terrain_held, terrain_held_total;
  long terrain_held_steps;
  /* pairing: the share of the fluid closer than dp/4 to a fluid neighbour,
   * and the particle (its row) with the closest neighbour, at that distance */
  double paired_share, closest_pair_m;
  long closest_particle;
} lsph_sim_stats;

/* Statistics of the current state (evaluates it if needed). */
int lsph_sim_stats_get(lsph_sim *s, lsph_sim_stats *st, lsph_error *e);

/* Mean pressure of the fluid particles whose position lies within radius r
 * of (x, y, z); NaN if none. For tests and probes. */
double lsph_sim_probe_pressure(const lsph_sim *s, double x, double y, double z, double r);

#ifdef __cplusplus
}
#endif
#endif
