/* Triangle meshes from files: the shapes of landslide masses (seed --mesh)
 * and of obstacles. Readers for ASCII OBJ, ASCII and binary STL and ASCII
 * PLY; polygons with more than three corners are split into a fan of
 * triangles. Vertices at exactly the same coordinates are merged (STL
 * stores every triangle's corners separately), so that closedness can be
 * checked on shared edges. Coordinates are kept as read (double). */
#ifndef LSPH_MESH_IO_H
#define LSPH_MESH_IO_H

#include <stddef.h>
#include <stdint.h>

#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lsph_mesh {
  size_t nv, nt;
  double *v;   /* 3*nv coordinates */
  uint32_t *t; /* 3*nt vertex indices, counter-clockwise seen from outside
                  for a well-oriented closed surface */
} lsph_mesh;

/* Read path; the format comes from the extension (.obj, .stl, .ply, any
 * case). Empty meshes, indices out of range and binary PLY are refused
 * with one line naming the file. On failure m is left empty. */
int lsph_mesh_read(const char *path, lsph_mesh *m, lsph_error *e);

/* Merge vertices with identical coordinates, drop triangles that repeat a
 * vertex, and renumber. Called by lsph_mesh_read; for meshes built in
 * memory. */
int lsph_mesh_weld(lsph_mesh *m, lsph_error *e);

/* 0 when every edge is shared by exactly two triangles that traverse it in
 * opposite directions (a closed, consistently oriented 2-manifold).
 * Otherwise LSPH_EDATA with "NAME: mesh is not closed (edge a-b ...)" or
 * "... is not manifold ..." naming the first bad edge. */
int lsph_mesh_check_closed(const lsph_mesh *m, const char *name, lsph_error *e);

/* Signed volume by the divergence theorem (positive for outward-facing
 * triangles), in the units of the coordinates cubed. */
double lsph_mesh_signed_volume(const lsph_mesh *m);

/* b = {xmin, ymin, zmin, xmax, ymax, zmax}. */
void lsph_mesh_bounds(const lsph_mesh *m, double b[6]);

/* Translate every vertex by -offset (e.g. to coordinates relative to a
 * file's origin). */
void lsph_mesh_translate(lsph_mesh *m, const double offset[3]);

void lsph_mesh_free(lsph_mesh *m);

#ifdef __cplusplus
}
#endif
#endif
