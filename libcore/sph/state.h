/* The solver's working state (struct of arrays) and the internal steps that
 * act on it. Fluid arrays are kept in a working order (sorted by cell every
 * few steps); id[] maps each working slot to the particle's original row. */
#ifndef LSPH_SPH_STATE_H
#define LSPH_SPH_STATE_H

#include <stddef.h>
#include <stdint.h>

#include "lsph/heightfield.h"
#include "lsph/solver.h"
#include "cells.h"
#include "fluid_fields.h"
#include "kernel.h"
#include "pairs.h"

/* Symmetric tensor components. */
enum { T_XX = 0, T_YY, T_ZZ, T_XY, T_XZ, T_YZ, T_N };

typedef struct sph_material_row {
  double rho0, mu_b, cohesion, tan_phi;
  /* the elasto-plastic model (plasticity.h): shear modulus, Pa; tan of the
   * friction boundary's angle (also the terrain hold's, terrain_hold.c) */
  double shear_modulus, tan_phi_basal;
  double mu_damping;  /* Pa s, the damping viscosity (plasticity.h) */
  /* its dilation (plasticity.h): tan psi, the plastic volumetric strain of
   * the critical state, and the bulk modulus rho0 c0^2, Pa */
  double tan_psi, dilatancy_limit, bulk_modulus;
} sph_material_row;

/* The fluid, one array per field of fluid_fields.h (the working order:
 * id[] maps each slot to its row in /fluid). */
typedef struct sph_fluid_state {
  size_t n;
#define SPH_DECLARE_SCALAR(type, name, n_, model, kept, ck, col, units, desc) type *name;
#define SPH_DECLARE_VECTOR(type, name, n_, model, kept, ck, col, units, desc) type *name[n_];
  SPH_FLUID_SCALARS(SPH_DECLARE_SCALAR)
  SPH_FLUID_VECTORS(SPH_DECLARE_VECTOR)
#undef SPH_DECLARE_SCALAR
#undef SPH_DECLARE_VECTOR
} sph_fluid_state;

/* Every per-particle array of the boundary state, declared once (the
 * struct's members, their allocation, freeing and the memory count of
 * lsph_sim_memory are generated from it): X(type, member, written), the
 * member as an lvalue of a sph_boundary_state *b, written SPH_BND_ALL when
 * every particle's value is set at the start, SPH_BND_ACTIVE when only the
 * active particles' are (the extrapolated values: the other pages of these
 * arrays stay untouched, and not resident). */
enum { SPH_BND_ALL = 0, SPH_BND_ACTIVE = 1 };
#define SPH_BOUNDARY_ARRAYS(X)                                                                     \
  X(double, x, SPH_BND_ALL)                                                                        \
  X(double, y, SPH_BND_ALL)                                                                        \
  X(double, z, SPH_BND_ALL)                                                                        \
  X(double, nx, SPH_BND_ALL)                                                                       \
  X(double, ny, SPH_BND_ALL)                                                                       \
  X(double, nz, SPH_BND_ALL)                                                                       \
  X(double, vol, SPH_BND_ALL)                                                                      \
  X(uint8_t, kind, SPH_BND_ALL)                                                                    \
  X(uint8_t, friction, SPH_BND_ALL)                                                                \
  X(uint8_t, layer, SPH_BND_ALL)                                                                   \
  X(int64_t, key, SPH_BND_ALL)                                                                     \
  X(double, rho, SPH_BND_ALL)                                                                      \
  X(double, rho0, SPH_BND_ALL)                                                                     \
  X(double, p, SPH_BND_ACTIVE)                                                                     \
  X(double, vx, SPH_BND_ACTIVE)                                                                    \
  X(double, vy, SPH_BND_ACTIVE)                                                                    \
  X(double, vz, SPH_BND_ACTIVE)                                                                    \
  X(double, sumw, SPH_BND_ACTIVE)                                                                  \
  X(double, tau[0], SPH_BND_ACTIVE)                                                                \
  X(double, tau[1], SPH_BND_ACTIVE)                                                                \
  X(double, tau[2], SPH_BND_ACTIVE)                                                                \
  X(double, tau[3], SPH_BND_ACTIVE)                                                                \
  X(double, tau[4], SPH_BND_ACTIVE)                                                                \
  X(double, tau[5], SPH_BND_ACTIVE)

typedef struct sph_boundary_state {
  size_t n;
  double *x, *y, *z, *nx, *ny, *nz, *vol;
  uint8_t *kind, *friction, *layer;
  int64_t *key;       /* global lattice cell, sorted ascending */
  /* extrapolated from the fluid (Adami), valid on active particles */
  double *p, *rho, *rho0, *vx, *vy, *vz, *sumw;
  double *tau[T_N];
} sph_boundary_state;

struct lsph_sim {
  int dim;
  double dp;
  lsph_solver_controls c;
  sph_kernel k;
  double c0, h_max, gravity;
  size_t nmat;
  sph_material_row *mat;
  int plastic;              /* the elasto-plastic model: a stress state */
  int viscous;              /* some material can have a viscosity: mu_B > 0, or
                               plain Bingham with a yield stress; else the
                               velocity gradient, stresses and viscous forces
                               are 0 and their sums are skipped */
  sph_fluid_state f;
  sph_boundary_state b;
  sph_cells cells;
  sph_pairs pairs;          /* neighbour lists of the current evaluation */
  sph_lattice lat;          /* global lattice the boundary is sorted on */
  double dom_lo[3], dom_hi[3]; /* the domain; leaving it is a blow-up */
  int has_domain;
  double time, dt;
  int dt_limit;
  long steps;
  int evaluated;            /* the state is prepared for a step: its rates,
                               guards and time step are up to date */
  int lagged;               /* the rates are the last step's mid-point's, which
                               stand for the state's own (pec integrator) */
  int have_good;            /* x0.. hold a state that passed the guards */
  double good_time;
  double direction[3];      /* travel direction (docs/solver.md) */
  int direction_fixed;
  double com0[3];
  double obstacle_force[3];
  size_t *perm;             /* scratch for reordering */
  double *scratch;
  /* maxima of the last evaluation for the time step */
  double max_c, max_v, max_nu, max_a;
  /* the rest economy: particles held now; particle-evaluations skipped and
   * done in all */
  size_t frozen;
  double evals_skipped, evals_total;
  /* the terrain as a height function (terrain_hold.c; NULL: none), the
   * particles it held in the last step, and in all: particle-steps and
   * steps with one or more */
  lsph_heightfield *terrain;
  int terrain_slip;         /* no terrain particle carries friction */
  size_t terrain_held;
  double terrain_held_total;
  long terrain_held_steps;
};

/* sim.c */
int sph_evaluate(lsph_sim *s, int record, lsph_error *e);
/* forces.c: per-fluid passes */
void sph_fluid_pressure(lsph_sim *s);
void sph_fluid_gradients(lsph_sim *s);
void sph_fluid_rates(lsph_sim *s);
/* walls.c: per-boundary passes */
void sph_wall_extrapolate(lsph_sim *s);
void sph_wall_stress(lsph_sim *s);
void sph_wall_obstacle_force(lsph_sim *s, double out[3]);
/* rest.c: after a step, hold at rest the particles whose neighbourhood has
 * been still long enough and release those next to one that moves */
void sph_rest_update(lsph_sim *s);
/* terrain_hold.c: after a step, put the fluid particles below the terrain
 * surface back on it */
void sph_terrain_hold(lsph_sim *s);
/* timestep.c */
double sph_time_step(lsph_sim *s, int *limit);
/* integrate.c */
int sph_integrate(lsph_sim *s, double dt, lsph_error *e);
void sph_reorder(lsph_sim *s);
/* guards.c */
/* Bin the fluid into the neighbour grid and find the active boundary. */
int sph_cells_bin(lsph_sim *s, lsph_error *e);
int sph_guard_finite(lsph_sim *s, const char *stage, lsph_error *e);
int sph_guard_state(lsph_sim *s, lsph_error *e);
int sph_guard_time_step(lsph_sim *s, lsph_error *e);
int sph_guard_pairing(lsph_sim *s, lsph_error *e);
/* How many fluid particles sit closer than dp/4 to a fluid neighbour, and
 * the working slot of the one with the closest neighbour. */
void sph_pairing(const lsph_sim *s, size_t *paired, size_t *closest);

#endif
