/* The accuracy the validation ladder backs, against resolution: how far from
 * a published answer the run-out came out at each number of particles
 * across the flow's thickness (docs/validation.md), for `lsph-run --dry-run
 * --target-error` (docs/solver.md, "Dry run").
 *
 * The table is the run-out (L - L0)/L0 of the ladder's granular column
 * collapse (`lsph-case column`, 2D, cubic kernel, friction walls, the Cross
 * model of a Mohr-Coulomb sand) in the short regime a = H0/L0 <= 1.8, the
 * regime of a release much wider than it is thick, against Lube et al. 2005
 * (Phys. Rev. E 72, 041301: (L - L0)/L0 = 1.2 a), indexed by the particles
 * across the column height H0/dp. Its errors do not fall steadily with
 * resolution (the a = 0.5 column's grow from 1.8% to 10%), so the bound at a
 * resolution is the worst error any column of the table showed at that or
 * any finer resolution the ladder ran, each column interpolated in log-log
 * between its spacings and never beyond them. */
#ifndef LSPH_ACCURACY_H
#define LSPH_ACCURACY_H

#include <stddef.h>

#include "lsph/particles.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lsph_accuracy_row {
  const char *series;   /* the ladder's case and options, e.g. "column a=1" */
  double particles;     /* particles across the column height, H0/dp */
  double dp;            /* m, the ladder's spacing */
  double value;         /* lsph's (L - L0)/L0 */
  double reference;     /* Lube et al. 2005's 1.2 a */
  const char *source;   /* where the number is recorded, and when it was run */
} lsph_accuracy_row;

/* The measured rows, grouped by series, each series by increasing particles. */
size_t lsph_accuracy_table(const lsph_accuracy_row **rows);
/* |value / reference - 1| of a row. */
double lsph_accuracy_row_error(const lsph_accuracy_row *r);
/* One line naming the quantity, the cases and the reference. */
const char *lsph_accuracy_basis(void);
/* The range of particles across that the table covers. */
double lsph_accuracy_coarsest_measured(void);
double lsph_accuracy_finest_measured(void);

typedef struct lsph_accuracy_bound {
  double error;         /* the bound; NaN when coarser than the ladder ran */
  double at_particles;  /* where the worst error was measured or interpolated */
  const char *series;   /* the series that gave it (NULL with NaN) */
  int range;            /* -1 coarser than the table, 0 within, +1 finer */
} lsph_accuracy_bound;

/* The worst error of the table at `particles` across or any finer resolution
 * it covers. Coarser than the table: error NaN. Finer: the bound at the
 * table's finest resolution (nothing is extrapolated). Non-increasing in
 * particles. */
lsph_accuracy_bound lsph_accuracy_bound_at(double particles);

/* The fewest particles across (within the table's range) whose bound is at
 * most target; 0 when none (target below what the ladder reached), the
 * table's coarsest when it already meets target there (nothing coarser was
 * run). target > 0. */
double lsph_accuracy_particles_for(double target);

/* The flow's thickness in particles: the fluid's particle count over the
 * number of dp-wide cells its particles cover when projected on the terrain
 * under it (the mean normal of the boundary's surface particles within the
 * fluid's horizontal extent, facing up; +z when there are none), that is
 * the mean thickness normal to the terrain over dp. For a column on a floor
 * it is H0/dp, the table's index. Also gives the normal (may be NULL).
 * Returns 0 when there is no fluid or memory runs out. */
double lsph_release_particles_across(const lsph_fluid *f, const lsph_boundary *b, int dim,
                                     double dp, double normal[3]);

#ifdef __cplusplus
}
#endif
#endif
