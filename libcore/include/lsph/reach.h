/* Where a landslide can reach: the energy-line (Fahrboeschung) cone of an
 * empirical volume - H/L relation, so that the terrain stage builds boundary
 * particles only there.
 *
 * Scheidegger 1973: log10(H/L) = -0.15666 log10(V) + 0.62419 (V in m^3), the
 * ratio of fall height H to travel distance L of the mass. A point of the
 * terrain is taken as reachable when it lies below the energy line from the
 * top of the release: z <= z_top - (H/L) / margin * d, with z_top the highest
 * terrain inside the release plus the release thickness and d the plan
 * distance to the release polygon (0 inside). The margin (default 2)
 * lowers the line's slope to cover the scatter of the relation (H/L of real
 * events spans about a factor of 2 about the fit). The cone is conservative:
 * every point below it is kept, reachable or not.
 *
 * The terrain stage (lsph_dem2bnd) applies it with --reach; a run whose flow
 * still arrives at the edge of the built terrain stops there with the
 * domain guard naming the particle (docs/dem2bnd.md). */
#ifndef LSPH_REACH_H
#define LSPH_REACH_H

#include <stddef.h>

#include "lsph/grid.h"
#include "lsph/particles.h"
#include "lsph/status.h"
#include "lsph/vectors.h"

#ifdef __cplusplus
extern "C" {
#endif

#define LSPH_REACH_DEFAULT_MARGIN 2.0

/* Scheidegger's H/L for a volume V (m^3), capped at 1 (45 degrees). */
double lsph_reach_ratio(double volume);

typedef struct lsph_reach_info {
  double volume;      /* m^3: release area x thickness */
  double ratio;       /* Scheidegger's H/L */
  double slope;       /* H/L / margin: the energy line used */
  double z_top;       /* m: apex of the line */
  double max_distance;/* m: the farthest plan distance from the release kept */
  size_t kept, cells; /* cells with data kept, cells with data before */
} lsph_reach_info;

/* Set every cell of g to NaN (no data) that is above the energy line and
 * farther than rim (m) from every cell below it, and fill info; the rim
 * keeps a border of terrain around the reachable cells, so that the edge
 * of the built terrain is never where the flow is. Fails when the release
 * has no terrain under it. */
int lsph_reach_mask(lsph_grid *g, const lsph_polygons *release, double thickness,
                    double margin, double rim, lsph_reach_info *info, lsph_error *e);

/* The fall height the speed of sound is sized on (terrain/fall_height.c):
 * from the top of the fluid f to the lowest surface particle (layer 0) of
 * b that the mass can reach, m; 0 without boundary. Terrain particles
 * count when they lie below the energy line of the mass's own volume
 * (sum of m / density, Scheidegger's H/L over the default margin) drawn
 * from the mass's convex hull; walls and obstacles, and all terrain in
 * 2D, count wherever they are. lsph-seed and lsph-run both take it, so the
 * seeded density and the run's EOS share one c0. */
double lsph_fall_height(int dim, const lsph_boundary *b, const lsph_fluid *f,
                        const lsph_materials *mat);

#ifdef __cplusplus
}
#endif
#endif
