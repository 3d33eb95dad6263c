/* Ray queries against a triangle mesh through Embree 3: inside tests for
 * closed meshes (seed --mesh), first hits along a ray and closest points
 * (particles that cross the terrain). The scene stores single-precision
 * vertices, so give coordinates relative to a nearby origin (the file's
 * local origin), not raw UTM values. All queries are thread-safe once the
 * scene is built. */
#ifndef LSPH_RAYCAST_H
#define LSPH_RAYCAST_H

#include <stddef.h>
#include <stdint.h>

#include "lsph/mesh_io.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lsph_raycast lsph_raycast;

/* Build the scene of mesh m (copied; m may be freed afterwards). */
int lsph_raycast_new(const lsph_mesh *m, lsph_raycast **out, lsph_error *e);
void lsph_raycast_free(lsph_raycast *rc);

/* Winding number of the mesh about p measured along the ray p + t*dir
 * (t > 0): the sum over the triangles the ray crosses of +1 where it
 * leaves through an outward-facing triangle and -1 where it enters. For a
 * closed, consistently oriented mesh it is 1 inside (-1 if the mesh faces
 * inwards) and 0 outside, whatever the direction, unless the ray grazes an
 * edge or a vertex. */
int lsph_raycast_winding(const lsph_raycast *rc, const double p[3],
                         const double dir[3]);

/* 1 when p is inside the closed mesh: three rays in fixed, mutually
 * skew directions (none along an axis, so lattice-aligned meshes are
 * never grazed by all of them) vote, and two of three decide. */
int lsph_raycast_inside(const lsph_raycast *rc, const double p[3]);

/* First hit along p + t*dir for 0 < t <= tmax: returns 1 and fills *t and
 * *tri (either may be NULL) when there is one, else 0. */
int lsph_raycast_first_hit(const lsph_raycast *rc, const double p[3],
                           const double dir[3], double tmax, double *t,
                           size_t *tri);

/* The point q of the mesh closest to p and its distance (computed in double
 * precision on the triangle Embree's point query finds); tri may be NULL. */
double lsph_raycast_closest(const lsph_raycast *rc, const double p[3], double q[3],
                            size_t *tri);

#ifdef __cplusplus
}
#endif
#endif
