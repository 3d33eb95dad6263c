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
} sph_material_row;

typedef struct sph_fluid_state {
  size_t n;
  double *x, *y, *z, *vx, *vy, *vz, *rho, *m;
  int32_t *mat;
  int64_t *id;
  /* start of the step (the last state that passed the guards) */
  double *x0, *y0, *z0, *vx0, *vy0, *vz0, *rho_0;
  /* derived per evaluation */
  double *p, *ax, *ay, *az, *drho, *mu, *gdot;
  double *tau[T_N];
  double *grho[3];    /* renormalised density gradient (delta-SPH, Marrone) */
  double *wall_gap;   /* signed distance to the nearest surface boundary particle */
  double *wall_kind;  /* that particle's kind (enum lsph_boundary_kind), for the guard */
  double *near2;      /* squared distance to the nearest fluid neighbour */
  /* per-particle factors of the pair sums, derived per evaluation so that
   * the pair loops do not divide: m/rho, p/rho^2, c, tau/rho^2 */
  double *vol, *p_rho2, *sound;
  double *tau_rho2[T_N];
  /* the rest economy (rest.c): held at rest, how long its neighbourhood
   * has been still, and this step's "moving" mark */
  uint8_t *frozen, *moving;
  double *still;      /* s */
  /* the elasto-plastic model (plasticity.h): the deviatoric stress (state,
   * Pa), its value at the start of the step, and its rate (Pa/s, derived
   * per evaluation; with pec the lagged rate of the last mid-point) */
  double *sig[T_N], *sig0[T_N], *dsig[T_N];
  /* its friction boundary per evaluation (forces.c): the particle's wall
   * normal and the scale of the tangential wall-stress force */
  double *wall_n[3], *wall_r;
} sph_fluid_state;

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
/* fall_height.c: from the top of the mass to the lowest terrain within
 * its energy-line reach (or the lowest wall), m; 0 without boundary */
double sph_fall_height(int dim, const lsph_boundary *b, const lsph_fluid *f,
                       const lsph_materials *mat);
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
