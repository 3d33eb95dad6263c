/* Embree 3 scene of one triangle mesh: winding-number inside tests (all
 * crossings along a ray gathered by a context filter), first hits and
 * closest points. */
#include "lsph/raycast.h"

#include <embree3/rtcore.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct lsph_raycast {
  RTCDevice device;
  RTCScene scene;
  lsph_mesh mesh; /* double-precision copy for signs and closest points */
  double scale;   /* bounding-box diagonal, for merging coincident hits */
};

/* Directions of the voting rays: unit vectors, none along an axis or a
 * lattice diagonal. */
static const double vote_dir[3][3] = {
    {0.26726124191242440, 0.53452248382484880, 0.80178372573727320},
    {-0.62469504755442430, 0.23426064283290910, 0.74535599249992990},
    {0.48507125007266594, -0.72760687510899890, 0.48507125007266594},
};

static void tri_normal(const lsph_mesh *m, size_t t, double n[3]) {
  const double *a = m->v + 3 * m->t[3 * t], *b = m->v + 3 * m->t[3 * t + 1],
               *c = m->v + 3 * m->t[3 * t + 2];
  double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  n[0] = u[1] * w[2] - u[2] * w[1];
  n[1] = u[2] * w[0] - u[0] * w[2];
  n[2] = u[0] * w[1] - u[1] * w[0];
}

int lsph_raycast_new(const lsph_mesh *m, lsph_raycast **out, lsph_error *e) {
  *out = NULL;
  if (m->nt == 0 || m->nv == 0)
    return lsph_fail(e, LSPH_EDATA, "raycast: empty mesh");
  lsph_raycast *rc = calloc(1, sizeof *rc);
  if (!rc) return lsph_fail(e, LSPH_ENOMEM, "raycast: out of memory");
  rc->mesh.nv = m->nv;
  rc->mesh.nt = m->nt;
  rc->mesh.v = malloc(3 * m->nv * sizeof *rc->mesh.v);
  rc->mesh.t = malloc(3 * m->nt * sizeof *rc->mesh.t);
  if (!rc->mesh.v || !rc->mesh.t) {
    lsph_raycast_free(rc);
    return lsph_fail(e, LSPH_ENOMEM, "raycast: out of memory");
  }
  memcpy(rc->mesh.v, m->v, 3 * m->nv * sizeof *m->v);
  memcpy(rc->mesh.t, m->t, 3 * m->nt * sizeof *m->t);
  double b[6];
  lsph_mesh_bounds(m, b);
  rc->scale = sqrt((b[3] - b[0]) * (b[3] - b[0]) + (b[4] - b[1]) * (b[4] - b[1]) +
                   (b[5] - b[2]) * (b[5] - b[2]));

  rc->device = rtcNewDevice(NULL);
  if (!rc->device) {
    lsph_raycast_free(rc);
    return lsph_fail(e, LSPH_EDATA, "raycast: cannot start Embree (error %d)",
                     (int)rtcGetDeviceError(NULL));
  }
  rc->scene = rtcNewScene(rc->device);
  rtcSetSceneFlags(rc->scene,
                   RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(rc->scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry g = rtcNewGeometry(rc->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  float *vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                      3 * sizeof(float), m->nv);
  unsigned *ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                         3 * sizeof(unsigned), m->nt);
  if (!vb || !ib) {
    rtcReleaseGeometry(g);
    lsph_raycast_free(rc);
    return lsph_fail(e, LSPH_ENOMEM, "raycast: Embree could not allocate the mesh buffers");
  }
  for (size_t i = 0; i < 3 * m->nv; i++) vb[i] = (float)m->v[i];
  for (size_t i = 0; i < 3 * m->nt; i++) ib[i] = m->t[i];
  rtcCommitGeometry(g);
  rtcAttachGeometry(rc->scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(rc->scene);
  enum RTCError err = rtcGetDeviceError(rc->device);
  if (err != RTC_ERROR_NONE) {
    lsph_raycast_free(rc);
    return lsph_fail(e, LSPH_EDATA, "raycast: Embree failed to build the scene (error %d)",
                     (int)err);
  }
  *out = rc;
  return LSPH_OK;
}

void lsph_raycast_free(lsph_raycast *rc) {
  if (!rc) return;
  if (rc->scene) rtcReleaseScene(rc->scene);
  if (rc->device) rtcReleaseDevice(rc->device);
  lsph_mesh_free(&rc->mesh);
  free(rc);
}

/* ---- all crossings along a ray ------------------------------------------ */

#define MAX_CROSSINGS 512

typedef struct crossing {
  double t;
  int sign; /* +1 leaving through an outward face, -1 entering */
  uint32_t tri;
} crossing;

typedef struct crossing_context {
  struct RTCIntersectContext ctx; /* first, so the filter can cast back */
  const lsph_raycast *rc;
  double dir[3];
  int n, overflow;
  crossing hit[MAX_CROSSINGS];
} crossing_context;

static void gather_crossing(const struct RTCFilterFunctionNArguments *args) {
  crossing_context *cc = (crossing_context *)args->context;
  for (unsigned i = 0; i < args->N; i++) {
    if (!args->valid[i]) continue;
    /* the C API lacks the RTCHitN/RTCRayN accessors: SOA layout, primID
     * is the 6th hit field and tfar (the candidate distance) the 9th ray
     * field */
    unsigned prim = ((const unsigned *)args->hit)[5 * args->N + i];
    float t = ((const float *)args->ray)[8 * args->N + i];
    args->valid[i] = 0; /* reject: traversal goes on to the next crossing */
    int dup = 0;
    for (int k = 0; k < cc->n && !dup; k++) dup = cc->hit[k].tri == prim;
    if (dup) continue; /* the same triangle reported twice (spatial splits) */
    if (cc->n == MAX_CROSSINGS) {
      cc->overflow = 1;
      continue;
    }
    double nrm[3];
    tri_normal(&cc->rc->mesh, prim, nrm);
    double d = nrm[0] * cc->dir[0] + nrm[1] * cc->dir[1] + nrm[2] * cc->dir[2];
    int sign = d > 0 ? 1 : d < 0 ? -1 : 0;
    if (!sign) continue; /* the ray runs within the triangle's plane */
    cc->hit[cc->n].t = t;
    cc->hit[cc->n].sign = sign;
    cc->hit[cc->n].tri = prim;
    cc->n++;
  }
}

static int cmp_crossing(const void *a, const void *b) {
  double s = ((const crossing *)a)->t, t = ((const crossing *)b)->t;
  return s < t ? -1 : s > t;
}

static void set_ray(struct RTCRayHit *rh, const double p[3], const double dir[3],
                    double tmax) {
  memset(rh, 0, sizeof *rh);
  rh->ray.org_x = (float)p[0];
  rh->ray.org_y = (float)p[1];
  rh->ray.org_z = (float)p[2];
  rh->ray.dir_x = (float)dir[0];
  rh->ray.dir_y = (float)dir[1];
  rh->ray.dir_z = (float)dir[2];
  rh->ray.tnear = 0.0f;
  rh->ray.tfar = (float)tmax;
  rh->ray.mask = 0xFFFFFFFFu;
  rh->hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh->hit.primID = RTC_INVALID_GEOMETRY_ID;
}

int lsph_raycast_winding(const lsph_raycast *rc, const double p[3],
                         const double dir[3]) {
  crossing_context cc;
  rtcInitIntersectContext(&cc.ctx);
  cc.ctx.filter = gather_crossing;
  cc.rc = rc;
  double len = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  for (int k = 0; k < 3; k++) cc.dir[k] = dir[k] / len;
  cc.n = 0;
  cc.overflow = 0;
  struct RTCRayHit rh;
  set_ray(&rh, p, cc.dir, INFINITY);
  rtcIntersect1(rc->scene, &cc.ctx, &rh);
  /* A ray through a shared edge or vertex reports each triangle there:
   * crossings of the same sense at the same distance count once. */
  qsort(cc.hit, (size_t)cc.n, sizeof *cc.hit, cmp_crossing);
  double eps = 1e-6 * (rc->scale > 0 ? rc->scale : 1.0);
  int w = 0;
  for (int i = 0; i < cc.n; i++) {
    int same = 0;
    for (int k = i - 1; k >= 0 && cc.hit[i].t - cc.hit[k].t <= eps && !same; k--)
      same = cc.hit[k].sign == cc.hit[i].sign;
    if (!same) w += cc.hit[i].sign;
  }
  return w;
}

int lsph_raycast_inside(const lsph_raycast *rc, const double p[3]) {
  int votes = 0;
  for (int r = 0; r < 3; r++) {
    votes += lsph_raycast_winding(rc, p, vote_dir[r]) != 0;
    if (votes == 2 || (r == 1 && votes == 0)) break; /* decided */
  }
  return votes >= 2;
}

int lsph_raycast_first_hit(const lsph_raycast *rc, const double p[3],
                           const double dir[3], double tmax, double *t,
                           size_t *tri) {
  struct RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  double len = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  double d[3] = {dir[0] / len, dir[1] / len, dir[2] / len};
  struct RTCRayHit rh;
  set_ray(&rh, p, d, tmax * len);
  rtcIntersect1(rc->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return 0;
  if (t) *t = rh.ray.tfar / len;
  if (tri) *tri = rh.hit.primID;
  return 1;
}

/* ---- closest point ------------------------------------------------------ */

static double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Closest point q on triangle (a, b, c) to p, by the Voronoi regions of
 * the triangle's vertices, edges and face. */
static void closest_on_triangle(const double p[3], const double a[3], const double b[3],
                                const double c[3], double q[3]) {
  double ab[3], ac[3], ap[3];
  for (int k = 0; k < 3; k++) {
    ab[k] = b[k] - a[k];
    ac[k] = c[k] - a[k];
    ap[k] = p[k] - a[k];
  }
  double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
  if (d1 <= 0 && d2 <= 0) {
    memcpy(q, a, 3 * sizeof *q);
    return;
  }
  double bp[3];
  for (int k = 0; k < 3; k++) bp[k] = p[k] - b[k];
  double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
  if (d3 >= 0 && d4 <= d3) {
    memcpy(q, b, 3 * sizeof *q);
    return;
  }
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double v = d1 / (d1 - d3);
    for (int k = 0; k < 3; k++) q[k] = a[k] + v * ab[k];
    return;
  }
  double cp[3];
  for (int k = 0; k < 3; k++) cp[k] = p[k] - c[k];
  double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
  if (d6 >= 0 && d5 <= d6) {
    memcpy(q, c, 3 * sizeof *q);
    return;
  }
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double w = d2 / (d2 - d6);
    for (int k = 0; k < 3; k++) q[k] = a[k] + w * ac[k];
    return;
  }
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    for (int k = 0; k < 3; k++) q[k] = b[k] + w * (c[k] - b[k]);
    return;
  }
  double den = 1.0 / (va + vb + vc);
  double v = vb * den, w = vc * den;
  for (int k = 0; k < 3; k++) q[k] = a[k] + ab[k] * v + ac[k] * w;
}

typedef struct closest_query {
  const lsph_mesh *mesh;
  double p[3];
  double best, q[3];
  double scale;
  size_t tri;
} closest_query;

static bool closest_visit(struct RTCPointQueryFunctionArguments *args) {
  closest_query *cq = args->userPtr;
  const lsph_mesh *m = cq->mesh;
  unsigned t = args->primID;
  double q[3];
  closest_on_triangle(cq->p, m->v + 3 * m->t[3 * t], m->v + 3 * m->t[3 * t + 1],
                      m->v + 3 * m->t[3 * t + 2], q);
  double d = sqrt((q[0] - cq->p[0]) * (q[0] - cq->p[0]) +
                  (q[1] - cq->p[1]) * (q[1] - cq->p[1]) +
                  (q[2] - cq->p[2]) * (q[2] - cq->p[2]));
  if (d < cq->best) {
    cq->best = d;
    memcpy(cq->q, q, sizeof q);
    cq->tri = t;
    /* shrink the search, with a margin for the single-precision scene */
    float r = (float)(d * (1 + 1e-5) + 1e-6 * cq->scale);
    if (r < args->query->radius) {
      args->query->radius = r;
      return true;
    }
  }
  return false;
}

double lsph_raycast_closest(const lsph_raycast *rc, const double p[3], double q[3],
                            size_t *tri) {
  closest_query cq;
  cq.mesh = &rc->mesh;
  memcpy(cq.p, p, sizeof cq.p);
  cq.best = INFINITY;
  cq.scale = rc->scale;
  cq.tri = 0;
  struct RTCPointQuery pq;
  pq.x = (float)p[0];
  pq.y = (float)p[1];
  pq.z = (float)p[2];
  pq.time = 0.0f;
  pq.radius = INFINITY;
  struct RTCPointQueryContext pctx;
  rtcInitPointQueryContext(&pctx);
  rtcPointQuery(rc->scene, &pq, &pctx, closest_visit, &cq);
  if (q) memcpy(q, cq.q, sizeof cq.q);
  if (tri) *tri = cq.tri;
  return cq.best;
}
