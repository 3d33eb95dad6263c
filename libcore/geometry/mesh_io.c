/* Triangle mesh readers (ASCII OBJ, ASCII/binary STL, ASCII PLY), vertex
 * welding, the closed-manifold check and the divergence-theorem volume. */
#include "lsph/mesh_io.h"

#include "lsph/checked.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ---- growable arrays ---------------------------------------------------- */

typedef struct mesh_builder {
  lsph_mesh m;
  size_t cap_v, cap_t;
} mesh_builder;

static int add_vertex(mesh_builder *b, double x, double y, double z) {
  if (b->m.nv == b->cap_v) {
    size_t cap = b->cap_v ? 2 * b->cap_v : 256;
    double *v = realloc(b->m.v, 3 * cap * sizeof *v);
    if (!v) return -1;
    b->m.v = v;
    b->cap_v = cap;
  }
  double *p = b->m.v + 3 * b->m.nv++;
  p[0] = x;
  p[1] = y;
  p[2] = z;
  return 0;
}

static int add_triangle(mesh_builder *b, uint32_t i, uint32_t j, uint32_t k) {
  if (b->m.nt == b->cap_t) {
    size_t cap = b->cap_t ? 2 * b->cap_t : 256;
    uint32_t *t = realloc(b->m.t, 3 * cap * sizeof *t);
    if (!t) return -1;
    b->m.t = t;
    b->cap_t = cap;
  }
  uint32_t *p = b->m.t + 3 * b->m.nt++;
  p[0] = i;
  p[1] = j;
  p[2] = k;
  return 0;
}

/* A polygon of n corners as a fan of triangles. */
static int add_polygon(mesh_builder *b, const uint32_t *idx, size_t n) {
  for (size_t c = 1; c + 1 < n; c++)
    if (add_triangle(b, idx[0], idx[c], idx[c + 1])) return -1;
  return 0;
}

void lsph_mesh_free(lsph_mesh *m) {
  free(m->v);
  free(m->t);
  memset(m, 0, sizeof *m);
}

/* ---- whole-file reading ------------------------------------------------- */

static int slurp(const char *path, char **buf, size_t *len, lsph_error *e) {
  FILE *fp = fopen(path, "rb");
  if (!fp) return lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(errno));
  size_t cap = 1 << 16, n = 0;
  char *s = malloc(cap + 1);
  for (;;) {
    if (!s) {
      fclose(fp);
      return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory reading the mesh", path);
    }
    size_t got = fread(s + n, 1, cap - n, fp);
    n += got;
    if (n < cap) break;
    cap *= 2;
    char *t = realloc(s, cap + 1);
    if (!t) free(s);
    s = t;
  }
  int bad = ferror(fp);
  fclose(fp);
  if (bad) {
    free(s);
    return lsph_fail(e, LSPH_EIO, "%s: read error", path);
  }
  s[n] = '\0';
  *buf = s;
  *len = n;
  return LSPH_OK;
}

/* Next whitespace-separated token within the current line (*p advanced);
 * NULL at the end of the line. */
static const char *line_token(const char **p, size_t *len) {
  const char *s = *p;
  /* every blank but the newline (a token ends at any isspace(), so a
     vertical tab or form feed left here would give an empty token forever) */
  while (*s && *s != '\n' && isspace((unsigned char)*s)) s++;
  if (!*s || *s == '\n') {
    *p = s;
    return NULL;
  }
  const char *t = s;
  while (*s && !isspace((unsigned char)*s)) s++;
  *len = (size_t)(s - t);
  *p = s;
  return t;
}

static const char *next_line(const char *p) {
  while (*p && *p != '\n') p++;
  return *p ? p + 1 : p;
}

static int parse_num(const char *t, size_t len, double *v) {
  char tmp[64];
  if (len == 0 || len >= sizeof tmp) return -1;
  memcpy(tmp, t, len);
  tmp[len] = '\0';
  char *end;
  errno = 0;
  *v = strtod(tmp, &end);
  return (*end || errno || !isfinite(*v)) ? -1 : 0;
}

/* ---- OBJ ---------------------------------------------------------------- */

static int read_obj(const char *path, const char *s, mesh_builder *b, lsph_error *e) {
  uint32_t *idx = NULL;
  size_t cap = 0;
  long line = 0;
  int rc = LSPH_OK;
  for (const char *p = s; *p && rc == LSPH_OK; p = next_line(p)) {
    line++;
    const char *q = p;
    size_t len;
    const char *t = line_token(&q, &len);
    if (!t) continue;
    if (len == 1 && t[0] == 'v') {
      double c[3];
      for (int k = 0; k < 3; k++) {
        const char *u = line_token(&q, &len);
        if (!u || parse_num(u, len, &c[k])) {
          rc = lsph_fail(e, LSPH_EDATA, "%s: line %ld: bad vertex", path, line);
          break;
        }
      }
      if (rc == LSPH_OK && add_vertex(b, c[0], c[1], c[2]))
        rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
    } else if (len == 1 && t[0] == 'f') {
      size_t n = 0;
      const char *u;
      while ((u = line_token(&q, &len))) {
        /* "i", "i/j", "i//k", "i/j/k": the vertex index is before the first slash */
        char tmp[32];
        size_t l = 0;
        while (l < len && u[l] != '/') l++;
        if (l == 0 || l >= sizeof tmp) {
          rc = lsph_fail(e, LSPH_EDATA, "%s: line %ld: bad face index", path, line);
          break;
        }
        memcpy(tmp, u, l);
        tmp[l] = '\0';
        char *end;
        long i = strtol(tmp, &end, 10);
        if (*end || i == 0) {
          rc = lsph_fail(e, LSPH_EDATA, "%s: line %ld: bad face index", path, line);
          break;
        }
        long vi = i > 0 ? i - 1 : (long)b->m.nv + i; /* negative: relative */
        if (vi < 0 || (size_t)vi >= b->m.nv) {
          rc = lsph_fail(e, LSPH_EDATA,
                         "%s: line %ld: face refers to vertex %ld of %zu", path,
                         line, i, b->m.nv);
          break;
        }
        if (n == cap) {
          cap = cap ? 2 * cap : 16;
          uint32_t *r = realloc(idx, cap * sizeof *r);
          if (!r) {
            rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
            break;
          }
          idx = r;
        }
        idx[n++] = (uint32_t)vi;
      }
      if (rc == LSPH_OK && n < 3)
        rc = lsph_fail(e, LSPH_EDATA, "%s: line %ld: face with fewer than 3 corners",
                       path, line);
      if (rc == LSPH_OK && add_polygon(b, idx, n))
        rc = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
    }
    /* vt, vn, g, o, s, usemtl, mtllib, l, comments: not needed */
  }
  free(idx);
  return rc;
}

/* ---- STL ---------------------------------------------------------------- */

static float le_float(const unsigned char *p) {
  uint32_t u = (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
               (uint32_t)p[3] << 24;
  float f;
  memcpy(&f, &u, sizeof f);
  return f;
}

static int read_stl_binary(const char *path, const unsigned char *s, size_t ntri,
                           mesh_builder *b, lsph_error *e) {
  for (size_t i = 0; i < ntri; i++) {
    const unsigned char *r = s + 84 + 50 * i + 12; /* skip the normal */
    uint32_t base = (uint32_t)b->m.nv;
    for (int k = 0; k < 3; k++) {
      double x = le_float(r + 12 * k), y = le_float(r + 12 * k + 4),
             z = le_float(r + 12 * k + 8);
      if (!isfinite(x) || !isfinite(y) || !isfinite(z))
        return lsph_fail(e, LSPH_EDATA, "%s: triangle %zu has a non-finite vertex",
                         path, i + 1);
      if (add_vertex(b, x, y, z)) return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
    }
    if (add_triangle(b, base, base + 1, base + 2))
      return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
  }
  return LSPH_OK;
}

static int tok_is(const char *t, size_t len, const char *word) {
  return strlen(word) == len && strncasecmp(t, word, len) == 0;
}

/* Next token across lines. */
static const char *any_token(const char **p, size_t *len) {
  for (;;) {
    const char *t = line_token(p, len);
    if (t) return t;
    if (!**p) return NULL;
    (*p)++; /* past the newline */
  }
}

static int read_stl_ascii(const char *path, const char *s, mesh_builder *b,
                          lsph_error *e) {
  uint32_t idx[64];
  size_t n = 0, facets = 0;
  const char *p = s, *t;
  size_t len;
  while ((t = any_token(&p, &len))) {
    if (tok_is(t, len, "vertex")) {
      double c[3];
      for (int k = 0; k < 3; k++) {
        const char *u = any_token(&p, &len);
        if (!u || parse_num(u, len, &c[k]))
          return lsph_fail(e, LSPH_EDATA, "%s: facet %zu: bad vertex", path, facets + 1);
      }
      if (n == sizeof idx / sizeof *idx)
        return lsph_fail(e, LSPH_EDATA, "%s: facet %zu has too many vertices", path,
                         facets + 1);
      idx[n++] = (uint32_t)b->m.nv;
      if (add_vertex(b, c[0], c[1], c[2]))
        return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
    } else if (tok_is(t, len, "endloop")) {
      if (n < 3)
        return lsph_fail(e, LSPH_EDATA, "%s: facet %zu has fewer than 3 vertices",
                         path, facets + 1);
      if (add_polygon(b, idx, n)) return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
      n = 0;
      facets++;
    }
  }
  return LSPH_OK;
}

static int read_stl(const char *path, const char *s, size_t len, mesh_builder *b,
                    lsph_error *e) {
  const unsigned char *u = (const unsigned char *)s;
  if (len >= 84) {
    size_t ntri = (size_t)u[80] | (size_t)u[81] << 8 | (size_t)u[82] << 16 |
                  (size_t)u[83] << 24;
    if (len == 84 + 50 * ntri) return read_stl_binary(path, u, ntri, b, e);
  }
  const char *p = s;
  while (*p && isspace((unsigned char)*p)) p++;
  if (strncasecmp(p, "solid", 5) != 0)
    return lsph_fail(e, LSPH_EDATA,
                     "%s: neither ASCII STL (no 'solid') nor binary STL (size does "
                     "not match the triangle count)", path);
  return read_stl_ascii(path, s, b, e);
}

/* ---- PLY (ASCII) -------------------------------------------------------- */

#define PLY_MAX_PROPS 32
#define PLY_MAX_ELEMENTS 16

typedef struct ply_element {
  char name[32];
  size_t count;
  int nprops;
  int is_list[PLY_MAX_PROPS];
  char prop[PLY_MAX_PROPS][32];
} ply_element;

/* A count from a PLY file (elements, list lengths): every element row or
 * list entry takes at least one byte, so no count exceeds the file's size. */
static int ply_count(double v, size_t len, const char *path, const char *what,
                     size_t *n, lsph_error *e) {
  return lsph_size_from_f64(v, len, path, what, n, e);
}

static int read_ply(const char *path, const char *s, size_t slen, mesh_builder *b,
                    lsph_error *e) {
  ply_element el[PLY_MAX_ELEMENTS];
  int nel = 0, ascii = 0;
  const char *p = s;
  size_t len;
  const char *t = line_token(&p, &len);
  if (!t || !tok_is(t, len, "ply"))
    return lsph_fail(e, LSPH_EDATA, "%s: not a PLY file (no 'ply' magic)", path);
  for (;;) {
    p = next_line(p);
    if (!*p) return lsph_fail(e, LSPH_EDATA, "%s: PLY header has no end_header", path);
    const char *q = p;
    t = line_token(&q, &len);
    if (!t) continue;
    if (tok_is(t, len, "end_header")) {
      p = next_line(p);
      break;
    }
    if (tok_is(t, len, "format")) {
      const char *f = line_token(&q, &len);
      if (!f || !tok_is(f, len, "ascii"))
        return lsph_fail(e, LSPH_EDATA,
                         "%s: binary PLY is not supported; save it as ASCII PLY", path);
      ascii = 1;
    } else if (tok_is(t, len, "element")) {
      if (nel == PLY_MAX_ELEMENTS)
        return lsph_fail(e, LSPH_EDATA, "%s: too many PLY elements", path);
      ply_element *x = &el[nel++];
      memset(x, 0, sizeof *x);
      const char *nm = line_token(&q, &len);
      if (!nm) return lsph_fail(e, LSPH_EDATA, "%s: bad PLY element line", path);
      snprintf(x->name, sizeof x->name, "%.*s", (int)len, nm);
      const char *c = line_token(&q, &len);
      double cnt;
      if (!c || parse_num(c, len, &cnt))
        return lsph_fail(e, LSPH_EDATA, "%s: bad PLY element count", path);
      int st = ply_count(cnt, slen, path, "PLY element count", &x->count, e);
      if (st) return st;
    } else if (tok_is(t, len, "property")) {
      if (!nel) return lsph_fail(e, LSPH_EDATA, "%s: PLY property before any element", path);
      ply_element *x = &el[nel - 1];
      if (x->nprops == PLY_MAX_PROPS)
        return lsph_fail(e, LSPH_EDATA, "%s: too many PLY properties", path);
      const char *ty = line_token(&q, &len);
      if (!ty) return lsph_fail(e, LSPH_EDATA, "%s: bad PLY property line", path);
      int list = tok_is(ty, len, "list");
      if (list) {
        line_token(&q, &len); /* count type */
        line_token(&q, &len); /* index type */
      }
      const char *nm = line_token(&q, &len);
      if (!nm) return lsph_fail(e, LSPH_EDATA, "%s: bad PLY property line", path);
      x->is_list[x->nprops] = list;
      snprintf(x->prop[x->nprops], sizeof x->prop[0], "%.*s", (int)len, nm);
      x->nprops++;
    }
    /* comment, obj_info: skipped */
  }
  if (!ascii) return lsph_fail(e, LSPH_EDATA, "%s: PLY header has no format line", path);

  uint32_t idx[256];
  for (int k = 0; k < nel; k++) {
    ply_element *x = &el[k];
    int is_vertex = !strcmp(x->name, "vertex"), is_face = !strcmp(x->name, "face");
    int px = -1, py = -1, pz = -1, pf = -1;
    for (int j = 0; j < x->nprops; j++) {
      if (!x->is_list[j] && !strcmp(x->prop[j], "x")) px = j;
      if (!x->is_list[j] && !strcmp(x->prop[j], "y")) py = j;
      if (!x->is_list[j] && !strcmp(x->prop[j], "z")) pz = j;
      if (x->is_list[j] && pf < 0 &&
          (!strcmp(x->prop[j], "vertex_indices") || !strcmp(x->prop[j], "vertex_index")))
        pf = j;
    }
    if (is_vertex && (px < 0 || py < 0 || pz < 0))
      return lsph_fail(e, LSPH_EDATA, "%s: PLY vertex element lacks x, y or z", path);
    if (is_face && pf < 0)
      return lsph_fail(e, LSPH_EDATA, "%s: PLY face element has no vertex_indices", path);
    for (size_t r = 0; r < x->count; r++) {
      double c[3] = {0, 0, 0};
      size_t n = 0;
      for (int j = 0; j < x->nprops; j++) {
        const char *u = any_token(&p, &len);
        double v;
        if (!u || parse_num(u, len, &v))
          return lsph_fail(e, LSPH_EDATA, "%s: PLY %s %zu: bad or missing value", path,
                           x->name, r);
        if (!x->is_list[j]) {
          if (j == px) c[0] = v;
          if (j == py) c[1] = v;
          if (j == pz) c[2] = v;
          continue;
        }
        size_t cnt;
        int st = ply_count(v, slen, path, "PLY list length", &cnt, e);
        if (st) return st;
        for (size_t i = 0; i < cnt; i++) {
          u = any_token(&p, &len);
          if (!u || parse_num(u, len, &v))
            return lsph_fail(e, LSPH_EDATA, "%s: PLY %s %zu: bad list value", path,
                             x->name, r);
          if (j == pf) {
            size_t vi;
            int st = lsph_size_from_f64(v, UINT32_MAX - 1, path, "PLY vertex index", &vi, e);
            if (st) return st;
            if (n == sizeof idx / sizeof *idx)
              return lsph_fail(e, LSPH_EDATA, "%s: PLY face %zu has too many corners", path, r);
            idx[n++] = (uint32_t)vi;
          }
        }
      }
      if (is_vertex && add_vertex(b, c[0], c[1], c[2]))
        return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
      if (is_face) {
        if (n < 3)
          return lsph_fail(e, LSPH_EDATA, "%s: PLY face %zu has fewer than 3 corners", path, r);
        if (add_polygon(b, idx, n)) return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", path);
      }
    }
  }
  for (size_t i = 0; i < 3 * b->m.nt; i++)
    if (b->m.t[i] >= b->m.nv)
      return lsph_fail(e, LSPH_EDATA, "%s: PLY face refers to vertex %u of %zu", path,
                       b->m.t[i], b->m.nv);
  return LSPH_OK;
}

/* ---- welding ------------------------------------------------------------ */

static const double *weld_coords;

static int cmp_vertex(const void *a, const void *b) {
  const double *p = weld_coords + 3 * *(const uint32_t *)a;
  const double *q = weld_coords + 3 * *(const uint32_t *)b;
  for (int k = 0; k < 3; k++) {
    if (p[k] < q[k]) return -1;
    if (p[k] > q[k]) return 1;
  }
  return 0;
}

int lsph_mesh_weld(lsph_mesh *m, lsph_error *e) {
  if (m->nv == 0) return LSPH_OK;
  uint32_t *order = malloc(m->nv * sizeof *order);
  uint32_t *remap = malloc(m->nv * sizeof *remap);
  double *v = malloc(3 * m->nv * sizeof *v);
  if (!order || !remap || !v) {
    free(order);
    free(remap);
    free(v);
    return lsph_fail(e, LSPH_ENOMEM, "mesh: out of memory welding vertices");
  }
  for (size_t i = 0; i < m->nv; i++) order[i] = (uint32_t)i;
  weld_coords = m->v; /* qsort has no context argument; welding is not reentrant */
  qsort(order, m->nv, sizeof *order, cmp_vertex);
  size_t nu = 0;
  for (size_t i = 0; i < m->nv; i++) {
    if (i == 0 || cmp_vertex(&order[i - 1], &order[i]) != 0) {
      memcpy(v + 3 * nu, m->v + 3 * order[i], 3 * sizeof *v);
      nu++;
    }
    remap[order[i]] = (uint32_t)(nu - 1);
  }
  size_t nt = 0;
  for (size_t i = 0; i < m->nt; i++) {
    uint32_t a = remap[m->t[3 * i]], b = remap[m->t[3 * i + 1]],
             c = remap[m->t[3 * i + 2]];
    if (a == b || b == c || a == c) continue; /* degenerate */
    m->t[3 * nt] = a;
    m->t[3 * nt + 1] = b;
    m->t[3 * nt + 2] = c;
    nt++;
  }
  free(order);
  free(remap);
  free(m->v);
  m->v = v;
  m->nv = nu;
  m->nt = nt;
  return LSPH_OK;
}

/* ---- reading ------------------------------------------------------------ */

int lsph_mesh_read(const char *path, lsph_mesh *m, lsph_error *e) {
  memset(m, 0, sizeof *m);
  const char *dot = strrchr(path, '.');
  const char *slash = strrchr(path, '/');
  if (!dot || (slash && dot < slash))
    return lsph_fail(e, LSPH_EUSAGE, "%s: unknown mesh format (use .obj, .stl or .ply)",
                     path);
  int kind = !strcasecmp(dot, ".obj") ? 1 : !strcasecmp(dot, ".stl") ? 2
           : !strcasecmp(dot, ".ply") ? 3 : 0;
  if (!kind)
    return lsph_fail(e, LSPH_EUSAGE, "%s: unknown mesh format '%s' (use .obj, .stl or .ply)",
                     path, dot);
  char *s = NULL;
  size_t len = 0;
  int rc = slurp(path, &s, &len, e);
  if (rc) return rc;
  mesh_builder b;
  memset(&b, 0, sizeof b);
  rc = kind == 1 ? read_obj(path, s, &b, e)
     : kind == 2 ? read_stl(path, s, len, &b, e)
                 : read_ply(path, s, len, &b, e);
  free(s);
  if (rc == LSPH_OK && b.m.nt == 0)
    rc = lsph_fail(e, LSPH_EDATA, "%s: mesh has no triangles", path);
  if (rc == LSPH_OK) rc = lsph_mesh_weld(&b.m, e);
  if (rc == LSPH_OK && b.m.nt == 0)
    rc = lsph_fail(e, LSPH_EDATA, "%s: mesh has only degenerate triangles", path);
  if (rc) {
    lsph_mesh_free(&b.m);
    return rc;
  }
  *m = b.m;
  return LSPH_OK;
}

/* ---- closedness --------------------------------------------------------- */

typedef struct mesh_edge {
  uint32_t lo, hi; /* vertex indices, lo < hi */
  uint32_t tri;
  int forward; /* 1 when the triangle runs lo -> hi */
} mesh_edge;

static int cmp_edge(const void *a, const void *b) {
  const mesh_edge *p = a, *q = b;
  if (p->lo != q->lo) return p->lo < q->lo ? -1 : 1;
  if (p->hi != q->hi) return p->hi < q->hi ? -1 : 1;
  return p->forward - q->forward;
}

int lsph_mesh_check_closed(const lsph_mesh *m, const char *name, lsph_error *e) {
  if (m->nt < 4)
    return lsph_fail(e, LSPH_EDATA, "%s: mesh is not closed (%zu triangles cannot "
                     "enclose a volume)", name, m->nt);
  size_t ne = 3 * m->nt;
  mesh_edge *ed = malloc(ne * sizeof *ed);
  if (!ed) return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory checking the mesh", name);
  for (size_t i = 0; i < m->nt; i++)
    for (int k = 0; k < 3; k++) {
      uint32_t a = m->t[3 * i + k], b = m->t[3 * i + (k + 1) % 3];
      mesh_edge *x = &ed[3 * i + k];
      x->lo = a < b ? a : b;
      x->hi = a < b ? b : a;
      x->tri = (uint32_t)i;
      x->forward = a < b;
    }
  qsort(ed, ne, sizeof *ed, cmp_edge);
  size_t open = 0, nonmanifold = 0, flipped = 0;
  size_t first_bad = ne;
  int first_kind = 0;
  for (size_t i = 0; i < ne;) {
    size_t j = i;
    while (j < ne && ed[j].lo == ed[i].lo && ed[j].hi == ed[i].hi) j++;
    size_t cnt = j - i;
    int kind = 0;
    if (cnt == 1) kind = 1, open++;
    else if (cnt > 2) kind = 2, nonmanifold++;
    else if (ed[i].forward == ed[i + 1].forward) kind = 3, flipped++;
    if (kind && first_bad == ne) first_bad = i, first_kind = kind;
    i = j;
  }
  int rc = LSPH_OK;
  if (first_bad < ne) {
    const mesh_edge *x = &ed[first_bad];
    const double *p = m->v + 3 * x->lo, *q = m->v + 3 * x->hi;
    const char *what = first_kind == 1 ? "is not closed"
                     : first_kind == 2 ? "is not manifold"
                                       : "is not consistently oriented";
    rc = lsph_fail(e, LSPH_EDATA,
                   "%s: mesh %s (%zu open, %zu non-manifold, %zu wrongly oriented "
                   "edges; first: (%g, %g, %g)-(%g, %g, %g)); a mass mesh must be a "
                   "closed surface, every edge shared by exactly two triangles of "
                   "opposite orientation", name, what, open, nonmanifold, flipped,
                   p[0], p[1], p[2], q[0], q[1], q[2]);
  }
  free(ed);
  return rc;
}

double lsph_mesh_signed_volume(const lsph_mesh *m) {
  /* sum of tetrahedra (centroid, triangle): the centroid keeps the terms
   * small when the mesh is far from the coordinate origin */
  double c[3] = {0, 0, 0};
  for (size_t i = 0; i < m->nv; i++)
    for (int k = 0; k < 3; k++) c[k] += m->v[3 * i + k];
  for (int k = 0; k < 3; k++) c[k] /= m->nv ? (double)m->nv : 1.0;
  double vol = 0;
  for (size_t i = 0; i < m->nt; i++) {
    const double *a = m->v + 3 * m->t[3 * i], *b = m->v + 3 * m->t[3 * i + 1],
                 *d = m->v + 3 * m->t[3 * i + 2];
    double ax = a[0] - c[0], ay = a[1] - c[1], az = a[2] - c[2];
    double bx = b[0] - c[0], by = b[1] - c[1], bz = b[2] - c[2];
    double dx = d[0] - c[0], dy = d[1] - c[1], dz = d[2] - c[2];
    vol += ax * (by * dz - bz * dy) - ay * (bx * dz - bz * dx) + az * (bx * dy - by * dx);
  }
  return vol / 6.0;
}

void lsph_mesh_bounds(const lsph_mesh *m, double b[6]) {
  for (int k = 0; k < 3; k++) {
    b[k] = INFINITY;
    b[k + 3] = -INFINITY;
  }
  for (size_t i = 0; i < m->nv; i++)
    for (int k = 0; k < 3; k++) {
      double x = m->v[3 * i + k];
      if (x < b[k]) b[k] = x;
      if (x > b[k + 3]) b[k + 3] = x;
    }
}

void lsph_mesh_translate(lsph_mesh *m, const double offset[3]) {
  for (size_t i = 0; i < m->nv; i++)
    for (int k = 0; k < 3; k++) m->v[3 * i + k] -= offset[k];
}
