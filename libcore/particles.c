#include "lsph/particles.h"

#include <stdlib.h>
#include <string.h>

/* Each set lists its arrays once; alloc, resize and free walk the list. */
#define BOUNDARY_F64(X) X(x) X(y) X(z) X(nx) X(ny) X(nz) X(volume)
#define BOUNDARY_U8(X) X(kind) X(friction) X(layer)
#define FLUID_F64(X) X(x) X(y) X(z) X(vx) X(vy) X(vz) X(rho) X(p) X(m)
#define FLUID_I32(X) X(material)

static int grow(void **p, size_t old_n, size_t n, size_t size) {
  void *q = realloc(*p, (n ? n : 1) * size);
  if (!q) return -1;
  if (n > old_n) memset((char *)q + old_n * size, 0, (n - old_n) * size);
  *p = q;
  return 0;
}

int lsph_boundary_resize(lsph_boundary *b, size_t n) {
  int bad = 0;
#define R(f) bad |= grow((void **)&b->f, b->n, n, sizeof *b->f);
  BOUNDARY_F64(R) BOUNDARY_U8(R)
#undef R
  if (bad) return -1;
  b->n = n;
  return 0;
}

int lsph_boundary_alloc(lsph_boundary *b, size_t n) {
  memset(b, 0, sizeof *b);
  if (lsph_boundary_resize(b, n)) {
    lsph_boundary_free(b);
    return -1;
  }
  return 0;
}

void lsph_boundary_free(lsph_boundary *b) {
#define F(f) free(b->f);
  BOUNDARY_F64(F) BOUNDARY_U8(F)
#undef F
  memset(b, 0, sizeof *b);
}

size_t lsph_boundary_bytes_per_particle(void) {
  size_t s = 0;
#define S(f) s += sizeof *((lsph_boundary *)0)->f;
  BOUNDARY_F64(S) BOUNDARY_U8(S)
#undef S
  return s;
}

int lsph_fluid_resize(lsph_fluid *f, size_t n) {
  int bad = 0;
#define R(a) bad |= grow((void **)&f->a, f->n, n, sizeof *f->a);
  FLUID_F64(R) FLUID_I32(R)
#undef R
  if (bad) return -1;
  f->n = n;
  return 0;
}

int lsph_fluid_alloc(lsph_fluid *f, size_t n) {
  memset(f, 0, sizeof *f);
  if (lsph_fluid_resize(f, n)) {
    lsph_fluid_free(f);
    return -1;
  }
  return 0;
}

void lsph_fluid_free(lsph_fluid *f) {
#define F(a) free(f->a);
  FLUID_F64(F) FLUID_I32(F)
#undef F
  memset(f, 0, sizeof *f);
}

size_t lsph_fluid_bytes_per_particle(void) {
  size_t s = 0;
#define S(a) s += sizeof *((lsph_fluid *)0)->a;
  FLUID_F64(S) FLUID_I32(S)
#undef S
  return s;
}

int lsph_materials_add(lsph_materials *t, const lsph_material *m) {
  lsph_material *q = realloc(t->m, (t->n + 1) * sizeof *q);
  if (!q) return -1;
  q[t->n] = *m;
  t->m = q;
  t->n++;
  return 0;
}

void lsph_materials_free(lsph_materials *t) {
  free(t->m);
  t->m = NULL;
  t->n = 0;
}
