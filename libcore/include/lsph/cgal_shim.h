/* The C API of the CGAL shim (libcore/geometry/cgal_shim.cpp, the only C++ in
 * the tree). Exceptions never cross it: failures come back as a status. */
#ifndef LSPH_CGAL_SHIM_H
#define LSPH_CGAL_SHIM_H

#include <stddef.h>

#include "lsph/status.h"
#include "lsph/vectors.h"

#ifdef __cplusplus
extern "C" {
#endif

const char *lsph_cgal_version(void);

/* The outline of a 2D point set as a CGAL alpha shape (CGAL::Alpha_shape_2
 * over a Delaunay triangulation, Epick kernel).
 *
 * alpha_radius (m) is the radius of the empty disc: a Delaunay triangle
 * belongs to the shape when its circumradius is at most alpha_radius (CGAL's
 * alpha is alpha_radius squared). The region is the union of those triangles;
 * its boundary is returned as polygons in out, each an outer ring
 * (counter-clockwise) followed by its holes (clockwise), vertices at input
 * points, rings not closed (the lsph_polygon convention). Where two parts
 * touch at one point they become separate rings through that point. value
 * of every polygon is its area; *area is the total, the sum of the triangle
 * areas (so it equals the signed sum of the ring areas). Fewer than three
 * distinct points, or all collinear, give no polygon and area 0.
 * Duplicate points are merged. out must be empty on entry; on failure it is
 * left empty. */
int lsph_cgal_alpha_outline(const double *x, const double *y, size_t n,
                            double alpha_radius, lsph_polygons *out,
                            double *area, lsph_error *e);

#ifdef __cplusplus
}
#endif
#endif
