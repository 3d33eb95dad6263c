/* Every value of a landslide material (a row of /materials), declared once.
 *
 * Generated from this table, or walked through it: the members of
 * lsph_material (lsph/particles.h) and their order; in source/material.c
 * the keys of a preset file and the list of them in the unknown-key
 * message, the required-key check, the range checks of reading and
 * validation, and equality; the columns of /materials and their units
 * (io/pipefile.c); lsph-seed's material options, their --help lines and
 * which a material given by options lacks (source/seed_cli.c); lsph-case's
 * material options and default material (source/case_cli.c); the options of an
 * ensemble member's material (ensemble/sample.c: an input named as a key
 * sets that value). A row is
 *
 *   X(member, key, option, meta, dflt, lo, hi, bounds, units, need,
 *     file_units, description, help)
 *
 *   member      the member of lsph_material (double)
 *   key         the preset key and the dataset /materials/KEY; a range
 *               message names the value by it, '_' read as ' '
 *   option      lsph-seed's and lsph-case's long option, without "--"
 *   meta        the option's argument in --help
 *   dflt        lsph-case's material (water), and the value an OPTIONAL
 *               row takes where a preset or a file does not give it
 *   lo, hi      the physical range, with bounds CC [lo, hi] or CO [lo, hi)
 *               (as in lsph/run_controls.h); outside it a value is a
 *               typing or unit error
 *   units       SI units of the value, named in the range message
 *               ("density -5 kg/m^3 is not in [1, 100000]")
 *   need        REQUIRED: every preset gives the key, every /materials has
 *               the column, a material of options alone needs the option;
 *               OPTIONAL: dflt stands where it is missing (a value added
 *               after presets and files were written)
 *   file_units  the units attribute of the column
 *   description the description attribute of the column
 *   help        lsph-seed's --help text; %R stands for the range
 *
 * The ranges: density from 1 kg/m^3 (a powder cloud) to 1e5 (above any
 * solid); Bingham viscosity up to 1e9 Pa s (a stiff clay paste is about
 * 1e4; the Cross model's mu0 is 1000 times mu_B, and a larger mu_B only
 * drives the time step to nothing); cohesion up to 1e8 Pa (intact rock);
 * the friction angle below 90 degrees (tan phi finite); the dilatancy angle
 * likewise, and at most phi (source/material.c: dilatancy beyond friction
 * does work the friction does not dissipate); the dilatancy limit a
 * volumetric strain (a dense sand's dilation to its critical state is a
 * few percent: 0.05 by default, docs/solver.md). Adding a value is
 * one row here plus its use in the physics (docs/architecture.md, "Add a
 * material value"). */
#ifndef LSPH_MATERIAL_VALUES_H
#define LSPH_MATERIAL_VALUES_H

/* clang-format off */
#define LSPH_MATERIAL_VALUES(X)                                                                    \
  X(density, "density", "density", "KG_M3", 1000.0, 1.0, 1e5, CC, "kg/m^3", REQUIRED, "kg/m^3",    \
    "bulk density rho", "density rho, in %R")                                                      \
  X(viscosity, "viscosity", "viscosity", "PA_S", 0.0, 0.0, 1e9, CC, "Pa s", REQUIRED, "Pa s",      \
    "Bingham viscosity mu_B", "Bingham viscosity mu_B, in %R")                                     \
  X(cohesion, "cohesion", "cohesion", "PA", 0.0, 0.0, 1e8, CC, "Pa", REQUIRED, "Pa",               \
    "cohesion c", "cohesion c, in %R")                                                             \
  X(friction_angle_deg, "friction_angle", "friction-angle", "DEG", 0.0, 0.0, 90.0, CO, "degrees",  \
    REQUIRED, "degree", "internal friction angle phi", "friction angle phi, in %R")                \
  X(dilatancy_angle_deg, "dilatancy_angle", "dilatancy-angle", "DEG", 0.0, 0.0, 90.0, CO,           \
    "degrees", OPTIONAL, "degree",                                                                 \
    "dilatancy angle psi of the elasto-plastic model, at most phi (0: no plastic volume change)",  \
    "dilatancy angle psi <= phi (default 0), in %R")                                              \
  X(dilatancy_limit, "dilatancy_limit", "dilatancy-limit", "EV", 0.05, 0.0, 1.0, CC, "", OPTIONAL, \
    "1", "plastic volumetric strain at the critical state, where the dilation stops",              \
    "critical-state dilation (default 0.05), in %R")
/* clang-format on */

enum lsph_mv_bounds { LSPH_MV_CC, LSPH_MV_CO };
enum lsph_mv_need { LSPH_MV_REQUIRED, LSPH_MV_OPTIONAL };

/* The number of rows. */
#define LSPH_MV_COUNT_ROW(...) +1
enum { LSPH_MATERIAL_NVALUES = 0 LSPH_MATERIAL_VALUES(LSPH_MV_COUNT_ROW) };
#undef LSPH_MV_COUNT_ROW

#endif
