// The CGAL shim: the only C++ in the tree, behind the C API of
// lsph/cgal_shim.h. Every entry point catches exceptions and returns a status.
#include "lsph/cgal_shim.h"

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/version.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <exception>
#include <new>
#include <utility>
#include <vector>

extern "C" const char *lsph_cgal_version(void) { return CGAL_VERSION_STR; }

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point;
typedef CGAL::Triangulation_vertex_base_with_info_2<int, K> Vb_info;
typedef CGAL::Alpha_shape_vertex_base_2<K, Vb_info> Vb;
typedef CGAL::Alpha_shape_face_base_2<K> Fb;
typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
typedef CGAL::Delaunay_triangulation_2<K, Tds> Delaunay;
typedef CGAL::Alpha_shape_2<Delaunay> Alpha_shape;

struct Ring {
  std::vector<int> v;   // vertex ids, not closed
  std::vector<std::pair<double, double>> ep;  // probe of the edge from v[k]
  double signed_area;   // > 0 counter-clockwise (outer)
  double probe[2];      // a point strictly inside the shape, next to the ring
  int owner;            // for holes: index of the outer ring
};

const double kPi = 3.14159265358979323846;

// Clockwise angle in (0, 2 pi] turning from direction a to direction b.
double clockwise_turn(double ax, double ay, double bx, double by) {
  double t = std::atan2(ay, ax) - std::atan2(by, bx);
  while (t <= 0.0) t += 2.0 * kPi;
  while (t > 2.0 * kPi) t -= 2.0 * kPi;
  return t;
}

bool ring_contains(const Ring &r, const std::vector<double> &px,
                   const std::vector<double> &py, double x, double y) {
  bool in = false;
  size_t n = r.v.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    double xi = px[r.v[i]], yi = py[r.v[i]], xj = px[r.v[j]], yj = py[r.v[j]];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

void free_polygons(lsph_polygons *out) {
  for (size_t i = 0; i < out->n; i++) {
    std::free(out->p[i].ring_start);
    std::free(out->p[i].x);
    std::free(out->p[i].y);
  }
  std::free(out->p);
  out->p = nullptr;
  out->n = 0;
}

}  // namespace

extern "C" int lsph_cgal_alpha_outline(const double *x, const double *y,
                                       size_t n, double alpha_radius,
                                       lsph_polygons *out, double *area,
                                       lsph_error *e) {
  out->n = 0;
  out->p = nullptr;
  *area = 0.0;
  if (!(alpha_radius > 0.0) || !std::isfinite(alpha_radius))
    return lsph_fail(e, LSPH_EUSAGE, "alpha shape: radius %g must be positive",
                     alpha_radius);
  try {
    std::vector<Point> pts;
    pts.reserve(n);
    for (size_t i = 0; i < n; i++) {
      if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
        return lsph_fail(e, LSPH_EDATA, "alpha shape: point %zu is not finite", i);
      pts.emplace_back(x[i], y[i]);
    }
    // The triangulation merges duplicate points.
    Alpha_shape shape(pts.begin(), pts.end(), alpha_radius * alpha_radius,
                      Alpha_shape::REGULARIZED);
    if (shape.dimension() < 2) return LSPH_OK;

    std::vector<double> px, py;
    int nv = 0;
    for (auto v = shape.finite_vertices_begin(); v != shape.finite_vertices_end(); ++v) {
      v->info() = nv++;
      px.push_back(v->point().x());
      py.push_back(v->point().y());
    }

    // Directed boundary edges, the shape on their left, each with a probe
    // point (the centroid of the interior triangle it bounds).
    struct Edge { int a, b; double probe[2]; bool used; };
    std::vector<Edge> edges;
    std::vector<std::vector<int>> outgoing(nv);
    double total = 0.0;
    for (auto f = shape.finite_faces_begin(); f != shape.finite_faces_end(); ++f) {
      if (shape.classify(f) != Alpha_shape::INTERIOR) continue;
      const Point &p0 = f->vertex(0)->point(), &p1 = f->vertex(1)->point(),
                  &p2 = f->vertex(2)->point();
      total += 0.5 * ((p1.x() - p0.x()) * (p2.y() - p0.y()) -
                      (p2.x() - p0.x()) * (p1.y() - p0.y()));
      double cx = (p0.x() + p1.x() + p2.x()) / 3.0, cy = (p0.y() + p1.y() + p2.y()) / 3.0;
      for (int i = 0; i < 3; i++) {
        auto g = f->neighbor(i);
        if (!shape.is_infinite(g) && shape.classify(g) == Alpha_shape::INTERIOR) continue;
        Edge ed;
        ed.a = f->vertex(Delaunay::ccw(i))->info();
        ed.b = f->vertex(Delaunay::cw(i))->info();
        ed.probe[0] = cx;
        ed.probe[1] = cy;
        ed.used = false;
        outgoing[ed.a].push_back((int)edges.size());
        edges.push_back(ed);
      }
    }
    *area = total;
    if (edges.empty()) return LSPH_OK;

    // Chain the edges into rings. At a vertex where the shape touches itself,
    // take the outgoing edge first reached turning clockwise from the way we
    // came, which keeps each ring on one side of the pinch.
    std::vector<Ring> rings;
    for (size_t e0 = 0; e0 < edges.size(); e0++) {
      if (edges[e0].used) continue;
      Ring r;
      r.owner = -1;
      r.probe[0] = edges[e0].probe[0];
      r.probe[1] = edges[e0].probe[1];
      int cur = (int)e0;
      r.v.push_back(edges[cur].a);
      r.ep.emplace_back(edges[cur].probe[0], edges[cur].probe[1]);
      edges[cur].used = true;
      for (size_t guard = 0; guard <= edges.size(); guard++) {
        int u = edges[cur].a, v = edges[cur].b;
        int best = -1;
        double best_turn = 1e300;
        for (int c : outgoing[v]) {
          if (edges[c].used && c != (int)e0) continue;
          int w = edges[c].b;
          double t = clockwise_turn(px[u] - px[v], py[u] - py[v], px[w] - px[v],
                                    py[w] - py[v]);
          if (t < best_turn) {
            best_turn = t;
            best = c;
          }
        }
        if (best < 0)
          return lsph_fail(e, LSPH_EDATA, "alpha shape: open boundary at point (%g, %g)",
                           px[v], py[v]);
        if (best == (int)e0) break;
        r.v.push_back(v);
        r.ep.emplace_back(edges[best].probe[0], edges[best].probe[1]);
        edges[best].used = true;
        cur = best;
      }
      rings.push_back(std::move(r));
    }

    // A ring that passes a vertex twice (the shape touching itself) is split
    // there into two simple rings: e.g. an outer ring and a hole touching it.
    for (size_t i = 0; i < rings.size(); i++) {
      for (;;) {
        Ring &r = rings[i];
        size_t a = 0, b = 0;
        bool found = false;
        std::map<int, size_t> at;
        for (size_t k = 0; k < r.v.size() && !found; k++) {
          auto it = at.find(r.v[k]);
          if (it != at.end()) {
            a = it->second;
            b = k;
            found = true;
          } else {
            at[r.v[k]] = k;
          }
        }
        if (!found) break;
        Ring inner;
        inner.owner = -1;
        inner.v.assign(r.v.begin() + (long)a, r.v.begin() + (long)b);
        inner.ep.assign(r.ep.begin() + (long)a, r.ep.begin() + (long)b);
        r.v.erase(r.v.begin() + (long)a, r.v.begin() + (long)b);
        r.ep.erase(r.ep.begin() + (long)a, r.ep.begin() + (long)b);
        rings.push_back(std::move(inner));
      }
    }
    for (Ring &r : rings) {
      double s = 0.0;
      for (size_t i = 0, j = r.v.size() - 1; i < r.v.size(); j = i++)
        s += px[r.v[j]] * py[r.v[i]] - px[r.v[i]] * py[r.v[j]];
      r.signed_area = 0.5 * s;
      r.probe[0] = r.ep[0].first;
      r.probe[1] = r.ep[0].second;
    }

    // Each hole goes to the smallest outer ring holding its probe point.
    std::vector<int> outer_index(rings.size(), -1);
    int nouter = 0;
    for (size_t i = 0; i < rings.size(); i++)
      if (rings[i].signed_area > 0.0) outer_index[i] = nouter++;
    for (size_t i = 0; i < rings.size(); i++) {
      if (rings[i].signed_area > 0.0) continue;
      double best = 1e300;
      for (size_t j = 0; j < rings.size(); j++) {
        if (rings[j].signed_area <= 0.0 || rings[j].signed_area >= best) continue;
        if (ring_contains(rings[j], px, py, rings[i].probe[0], rings[i].probe[1])) {
          best = rings[j].signed_area;
          rings[i].owner = (int)j;
        }
      }
      if (rings[i].owner < 0)
        return lsph_fail(e, LSPH_EDATA, "alpha shape: a hole lies in no outer ring");
    }

    out->p = static_cast<lsph_polygon *>(std::calloc((size_t)nouter ? (size_t)nouter : 1,
                                                     sizeof(lsph_polygon)));
    if (!out->p) throw std::bad_alloc();
    out->n = (size_t)nouter;
    for (size_t j = 0; j < rings.size(); j++) {
      if (outer_index[j] < 0) continue;
      lsph_polygon *pg = &out->p[outer_index[j]];
      std::vector<size_t> members(1, j);
      for (size_t i = 0; i < rings.size(); i++)
        if (rings[i].owner == (int)j) members.push_back(i);
      size_t npts = 0;
      for (size_t m : members) npts += rings[m].v.size();
      pg->nrings = members.size();
      pg->ring_start = static_cast<size_t *>(std::malloc((members.size() + 1) * sizeof(size_t)));
      pg->x = static_cast<double *>(std::malloc(npts * sizeof(double)));
      pg->y = static_cast<double *>(std::malloc(npts * sizeof(double)));
      pg->feature = (long)outer_index[j];
      pg->name[0] = '\0';
      if (!pg->ring_start || !pg->x || !pg->y) {
        free_polygons(out);
        throw std::bad_alloc();
      }
      size_t k = 0;
      double a = 0.0;
      for (size_t r = 0; r < members.size(); r++) {
        pg->ring_start[r] = k;
        for (int vid : rings[members[r]].v) {
          pg->x[k] = px[vid];
          pg->y[k] = py[vid];
          k++;
        }
        a += rings[members[r]].signed_area;
      }
      pg->ring_start[members.size()] = k;
      pg->value = a;
    }
    return LSPH_OK;
  } catch (const std::bad_alloc &) {
    free_polygons(out);
    *area = 0.0;
    return lsph_fail(e, LSPH_ENOMEM, "alpha shape: out of memory (%zu points)", n);
  } catch (const std::exception &ex) {
    free_polygons(out);
    *area = 0.0;
    return lsph_fail(e, LSPH_EDATA, "alpha shape: CGAL failed: %s", ex.what());
  } catch (...) {
    free_polygons(out);
    *area = 0.0;
    return lsph_fail(e, LSPH_EDATA, "alpha shape: CGAL failed");
  }
}
