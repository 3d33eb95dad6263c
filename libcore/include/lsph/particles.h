/* Particle sets, struct-of-arrays. Positions are metres relative to the
 * file's local origin (lsph_meta.origin), so float precision holds in UTM
 * coordinates. In 2D (profiles) the plane is (x, z): x runs along the
 * profile, z is elevation, y and the y components are zero. Gravity is
 * always -z. */
#ifndef LSPH_PARTICLES_H
#define LSPH_PARTICLES_H

#include <stddef.h>
#include <stdint.h>

#include "lsph/material_values.h"

#ifdef __cplusplus
extern "C" {
#endif

enum lsph_boundary_kind {
  LSPH_BND_TERRAIN = 0,  /* the ground surface from the DEM */
  LSPH_BND_OBSTACLE = 1, /* a structure whose load `run` records */
  LSPH_BND_WALL = 2      /* tank or flume walls of validation cases */
};

typedef struct lsph_boundary {
  size_t n;
  double *x, *y, *z;    /* position, m, relative to the origin */
  double *nx, *ny, *nz; /* outward unit normal (pointing into the flow side) */
  double *volume;       /* particle volume, m^3 (m^2 in 2D) */
  uint8_t *kind;        /* enum lsph_boundary_kind */
  uint8_t *friction;    /* 1: friction boundary (paper eqs 22-24); 0: free slip */
  uint8_t *layer;       /* layer k lies (k + 1/2) dp below the wall surface */
} lsph_boundary;

typedef struct lsph_fluid {
  size_t n;
  double *x, *y, *z;    /* position, m, relative to the origin */
  double *vx, *vy, *vz; /* velocity, m/s */
  double *rho;          /* density, kg/m^3 */
  double *p;            /* pressure, Pa */
  double *m;            /* mass, kg (kg/m in 2D) */
  int32_t *material;    /* row of the material table */
} lsph_fluid;

/* A material: its name and one double per row of lsph/material_values.h
 * (density rho kg/m^3, Bingham viscosity mu_B Pa s, cohesion c Pa,
 * friction_angle_deg phi degrees), in the table's order. */
#define LSPH_MV_MEMBER(member, ...) double member;
typedef struct lsph_material {
  char name[64];
  LSPH_MATERIAL_VALUES(LSPH_MV_MEMBER)
} lsph_material;
#undef LSPH_MV_MEMBER

typedef struct lsph_materials {
  size_t n;
  lsph_material *m;
} lsph_materials;

/* Allocate every array for n particles (zeroed); on failure all are NULL. */
int lsph_boundary_alloc(lsph_boundary *b, size_t n);
void lsph_boundary_free(lsph_boundary *b);
/* Grow or shrink keeping the first min(old, n) entries. */
int lsph_boundary_resize(lsph_boundary *b, size_t n);

int lsph_fluid_alloc(lsph_fluid *f, size_t n);
void lsph_fluid_free(lsph_fluid *f);
int lsph_fluid_resize(lsph_fluid *f, size_t n);

int lsph_materials_add(lsph_materials *t, const lsph_material *m);
void lsph_materials_free(lsph_materials *t);

/* Bytes per particle of each set (what lsph_*_alloc allocates), for memory
 * estimates made before allocating. */
size_t lsph_boundary_bytes_per_particle(void);
size_t lsph_fluid_bytes_per_particle(void);

#ifdef __cplusplus
}
#endif
#endif
