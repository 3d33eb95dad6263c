/* Every per-particle array of the solver's fluid state, declared once.
 *
 * The struct's members (state.h), their allocation and freeing (sim.c), the
 * reorder into cell order (integrate.c) and the checkpoint's columns
 * (checkpoint.c, rest.c) are all generated from these two lists, so that a
 * field added here reaches every one of them. A row is
 *
 *   X(type, name, n, model, kept, checkpoint, column, units, description)
 *
 *   type        the element type
 *   name        the member of sph_fluid_state: `type *name` in
 *               SPH_FLUID_SCALARS, `type *name[n]` in SPH_FLUID_VECTORS
 *               (n = 3: x, y, z; n = T_N: xx, yy, zz, xy, xz, yz)
 *   model       SPH_ALL: allocated for every run; SPH_PLASTIC: only for the
 *               elasto-plastic model (NULL otherwise)
 *   kept        SPH_KEPT: permuted by sph_reorder, because it is state or
 *               what one evaluation leaves for the next step (a lagged rate,
 *               what a particle held at rest keeps for its neighbours);
 *               SPH_FRESH: derived anew in every evaluation, not permuted
 *   checkpoint  the checkpoint groups that keep it (bits; double fields
 *               only): SPH_CK_STATE (/run/checkpoint), SPH_CK_LAGGED
 *               (/lagged, with pec), SPH_CK_REST (/rest, with the rest
 *               economy); with SPH_CK_SINCE, a column added after
 *               checkpoints were written: read when present, else left 0
 *   column      the checkpoint column's name ("" when not kept); a vector's
 *               components are column_x.. or column_xx..
 *   units       SI units of one value ("1" for a number)
 *   description what it is; also the checkpoint column's description
 *
 * id (the particle's row in /fluid) and the material index are listed too;
 * the checkpoint keeps id itself (checkpoint.c), since it permutes the
 * masses and materials on reading. */
#ifndef LSPH_SPH_FLUID_FIELDS_H
#define LSPH_SPH_FLUID_FIELDS_H

enum { SPH_ALL = 0, SPH_PLASTIC = 1 };
enum { SPH_FRESH = 0, SPH_KEPT = 1 };
enum { SPH_CK_STATE = 1, SPH_CK_LAGGED = 2, SPH_CK_REST = 4, SPH_CK_SINCE = 8 };

#define SPH_FLUID_SCALARS(X)                                                                       \
  /* the state */                                                                                  \
  X(double, x, 1, SPH_ALL, SPH_KEPT, SPH_CK_STATE, "x", "m", "position x")                         \
  X(double, y, 1, SPH_ALL, SPH_KEPT, SPH_CK_STATE, "y", "m", "position y")                         \
  X(double, z, 1, SPH_ALL, SPH_KEPT, SPH_CK_STATE, "z", "m", "position z")                         \
  X(double, vx, 1, SPH_ALL, SPH_KEPT, SPH_CK_STATE, "vx", "m/s", "velocity x")                     \
  X(double, vy, 1, SPH_ALL, SPH_KEPT, SPH_CK_STATE, "vy", "m/s", "velocity y")                     \
  X(double, vz, 1, SPH_ALL, SPH_KEPT, SPH_CK_STATE, "vz", "m/s", "velocity z")                     \
  X(double, rho, 1, SPH_ALL, SPH_KEPT, SPH_CK_STATE, "rho", "kg/m^3", "density")                   \
  X(double, m, 1, SPH_ALL, SPH_KEPT, 0, "", "kg", "mass (from /fluid through id)")                 \
  X(int32_t, mat, 1, SPH_ALL, SPH_KEPT, 0, "", "1", "material row (from /fluid through id)")       \
  X(int64_t, id, 1, SPH_ALL, SPH_KEPT, 0, "", "1", "row in /fluid of this working slot")           \
  /* the start of the step: the last state that passed the guards */                               \
  X(double, x0, 1, SPH_ALL, SPH_KEPT, 0, "", "m", "position x at the start of the step")           \
  X(double, y0, 1, SPH_ALL, SPH_KEPT, 0, "", "m", "position y at the start of the step")           \
  X(double, z0, 1, SPH_ALL, SPH_KEPT, 0, "", "m", "position z at the start of the step")           \
  X(double, vx0, 1, SPH_ALL, SPH_KEPT, 0, "", "m/s", "velocity x at the start of the step")        \
  X(double, vy0, 1, SPH_ALL, SPH_KEPT, 0, "", "m/s", "velocity y at the start of the step")        \
  X(double, vz0, 1, SPH_ALL, SPH_KEPT, 0, "", "m/s", "velocity z at the start of the step")        \
  X(double, rho_0, 1, SPH_ALL, SPH_KEPT, 0, "", "kg/m^3", "density at the start of the step")      \
  /* an evaluation's rates and what the guards and the series read of it */                        \
  X(double, p, 1, SPH_ALL, SPH_KEPT, SPH_CK_LAGGED, "p", "Pa", "pressure (Tait)")                  \
  X(double, ax, 1, SPH_ALL, SPH_KEPT, SPH_CK_LAGGED, "ax", "m/s^2", "acceleration x")              \
  X(double, ay, 1, SPH_ALL, SPH_KEPT, SPH_CK_LAGGED, "ay", "m/s^2", "acceleration y")              \
  X(double, az, 1, SPH_ALL, SPH_KEPT, SPH_CK_LAGGED, "az", "m/s^2", "acceleration z")              \
  X(double, drho, 1, SPH_ALL, SPH_KEPT, SPH_CK_LAGGED, "drho", "kg/(m^3 s)", "density rate")       \
  X(double, mu, 1, SPH_ALL, SPH_KEPT, SPH_CK_LAGGED | SPH_CK_REST, "mu", "Pa s",                   \
    "effective viscosity of the rheology")                                                         \
  X(double, gdot, 1, SPH_ALL, SPH_KEPT, SPH_CK_REST, "gdot", "1/s", "shear rate")                  \
  X(double, wall_gap, 1, SPH_ALL, SPH_KEPT, SPH_CK_LAGGED | SPH_CK_REST, "wall_gap", "m",          \
    "signed distance to the nearest surface boundary particle")                                    \
  X(double, wall_kind, 1, SPH_ALL, SPH_KEPT, SPH_CK_LAGGED | SPH_CK_SINCE, "wall_kind", "1",       \
    "kind of the nearest surface boundary particle (enum lsph_boundary_kind)")                     \
  X(double, near2, 1, SPH_ALL, SPH_KEPT, SPH_CK_LAGGED | SPH_CK_REST, "near2", "m^2",              \
    "squared distance to the nearest fluid neighbour")                                             \
  /* per-particle factors of the pair sums, so that the pair loops do not                          \
   * divide */                                                                                     \
  X(double, vol, 1, SPH_ALL, SPH_FRESH, 0, "", "m^3", "volume m/rho")                              \
  X(double, p_rho2, 1, SPH_ALL, SPH_FRESH, 0, "", "Pa m^6/kg^2", "p/rho^2")                        \
  X(double, sound, 1, SPH_ALL, SPH_FRESH, 0, "", "m/s", "speed of sound")                          \
  /* the rest economy (rest.c): held at rest, this step's "moving" mark, how                       \
   * long the neighbourhood has been still (the checkpoint keeps `frozen`                          \
   * itself, rest.c) */                                                                            \
  X(uint8_t, frozen, 1, SPH_ALL, SPH_KEPT, 0, "", "1", "held at rest")                             \
  X(uint8_t, moving, 1, SPH_ALL, SPH_FRESH, 0, "", "1", "moving this step")                        \
  X(double, still, 1, SPH_ALL, SPH_KEPT, SPH_CK_REST, "still", "s",                                \
    "time the particle's neighbourhood has been still")                                            \
  /* the elasto-plastic model's friction boundary per evaluation (forces.c):                       \
   * the scale of the tangential wall-stress force */                                              \
  X(double, wall_r, 1, SPH_PLASTIC, SPH_KEPT, 0, "", "1",                                          \
    "scale of the tangential wall-stress force (friction bound)")                                  \
  /* the elasto-plastic model's dilation (plasticity.h): the reference                             \
   * density of the EOS is rho0 exp(-evp) */                                                       \
  X(double, evp, 1, SPH_PLASTIC, SPH_KEPT, SPH_CK_STATE | SPH_CK_SINCE,                            \
    "plastic_volume_strain", "1",                                                                  \
    "plastic volumetric strain, dilation positive (elasto-plastic, psi > 0)")                      \
  X(double, gp, 1, SPH_PLASTIC, SPH_KEPT, SPH_CK_STATE | SPH_CK_SINCE,                             \
    "plastic_shear_strain", "1",                                                                   \
    "accumulated plastic shear strain (elasto-plastic)")

#define SPH_FLUID_VECTORS(X)                                                                       \
  X(double, tau, T_N, SPH_ALL, SPH_KEPT, SPH_CK_REST, "tau", "Pa", "viscous stress tensor")        \
  X(double, tau_rho2, T_N, SPH_ALL, SPH_KEPT, SPH_CK_REST, "tau_rho2", "Pa m^6/kg^2", "tau/rho^2") \
  X(double, grho, 3, SPH_ALL, SPH_KEPT, SPH_CK_REST, "grho", "kg/m^4",                             \
    "renormalised density gradient (delta-SPH, Marrone)")                                          \
  /* the elasto-plastic model (plasticity.h) */                                                    \
  X(double, sig, T_N, SPH_PLASTIC, SPH_KEPT, SPH_CK_STATE, "stress", "Pa",                         \
    "deviatoric stress of the elasto-plastic model")                                               \
  X(double, sig0, T_N, SPH_PLASTIC, SPH_KEPT, 0, "", "Pa",                                         \
    "deviatoric stress at the start of the step")                                                  \
  X(double, dsig, T_N, SPH_PLASTIC, SPH_KEPT, SPH_CK_LAGGED, "stress_rate", "Pa/s",                \
    "rate of the deviatoric stress (Jaumann)")                                                     \
  X(double, wall_n, 3, SPH_PLASTIC, SPH_KEPT, 0, "", "1",                                          \
    "the particle's wall normal (friction bound)")

#endif
