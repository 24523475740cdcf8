// The samples of the surface the Delaunay triangulation is built on (sample_level in
// dls/core_graph.hpp): the vertices, the uniform levels (each triangle split 4^L ways),
// and the thin-wall level (a finer bisection of triangles next to a thin wall or gap,
// with mirror points across it), and the local thickness that decides it. Separate from
// the Voronoi complex and the collapse: it reads only the surface and its AABB tree.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "htloops/core/vec.hpp"
#include "htloops/dls/core_graph_cgal.hpp"

namespace htloops::dls::detail {

// The surface vertices, then for level L >= 1 the points of barycentric coordinates
// (i, j, k) / 2^L on every triangle (each edge's and each triangle's interior points once).
void refine_samples(const ComponentMesh& cm, int level, std::vector<Point>& samples,
                    std::vector<Index>& rep) {
  samples = cm.points;
  rep.resize(samples.size());
  for (Index v = 0; v < cm.num_vertices(); ++v) rep[v] = v;
  if (level == 0) return;
  const int m = 1 << level;
  auto lerp = [](const Point& a, const Point& b, const Point& c, double wa, double wb, double wc) {
    return Point{wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1],
                 wa * a[2] + wb * b[2] + wc * c[2]};
  };
  for (const Edge& e : cm.edges)
    for (int i = 1; i < m; ++i) {
      const double w = static_cast<double>(i) / m;
      samples.push_back(lerp(cm.points[e[0]], cm.points[e[1]], cm.points[e[0]], 1 - w, w, 0));
      rep.push_back(2 * i <= m ? e[0] : e[1]);
    }
  for (const Triangle& t : cm.triangles)
    for (int i = 1; i < m; ++i)
      for (int j = 1; i + j < m; ++j) {
        const int k = m - i - j;
        samples.push_back(lerp(cm.points[t[0]], cm.points[t[1]], cm.points[t[2]],
                               static_cast<double>(i) / m, static_cast<double>(j) / m,
                               static_cast<double>(k) / m));
        rep.push_back(i >= j && i >= k ? t[0] : j >= k ? t[1] : t[2]);
      }
}

// Local thickness of the solid and of the space around it at each triangle: the distance
// along the normal, both ways, to the first other triangle hit, from the centroid and from
// the points halfway between it and each corner (the smallest of these; infinity if every
// ray escapes). The sampling theorems the paper relies on need samples dense relative to
// the local feature size, which is at most half this thickness.
std::vector<double> triangle_thickness(const ComponentMesh& cm, const Tree& tree) {
  std::vector<double> out(cm.triangles.size(), kInfinity);
  using Ray = Kernel::Ray_3;
  using Face = Mesh::Face_index;
  for (size_t t = 0; t < cm.triangles.size(); ++t) {
    const Point& a = cm.points[cm.triangles[t][0]];
    const Point& b = cm.points[cm.triangles[t][1]];
    const Point& c = cm.points[cm.triangles[t][2]];
    const Point n = triangle_normal(a, b, c);
    if (!(norm(n) > 0)) continue;
    const Point g = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    const Face self(static_cast<Mesh::size_type>(t));
    const auto skip = [&](Face f) { return f == self; };
    for (const Point* corner : {&g, &a, &b, &c}) {
      const Point o = {(g[0] + (*corner)[0]) / 2, (g[1] + (*corner)[1]) / 2, (g[2] + (*corner)[2]) / 2};
      const KPoint ko(o[0], o[1], o[2]);
      for (double sgn : {1.0, -1.0}) {
        const Ray ray(ko, Kernel::Vector_3(sgn * n[0], sgn * n[1], sgn * n[2]));
        const auto hit = tree.first_intersection(ray, skip);
        if (!hit) continue;
        if (const KPoint* p = boost::get<KPoint>(&hit->first))
          out[t] = std::min(out[t], norm(sub(to_point(*p), o)));
        else if (const KSegment* sgm = boost::get<KSegment>(&hit->first))
          out[t] = std::min(out[t], norm(sub(to_point(sgm->source()), o)));
      }
    }
  }
  return out;
}

// The number of samples of uniform level L: the vertices, 2^L - 1 points per edge and the
// interior points of each triangle's grid (refine_samples).
std::int64_t uniform_sample_count(const ComponentMesh& cm, int level) {
  const std::int64_t m = std::int64_t{1} << level;
  return cm.num_vertices() + cm.num_edges() * (m - 1) +
         static_cast<std::int64_t>(cm.triangles.size()) * ((m - 1) * (m - 2) / 2);
}

// About how many points adaptive_samples' bisection adds: 2 area / spacing^2 on each
// thin triangle (the mirror points not counted).
double thin_sample_estimate(const ComponentMesh& cm, const std::vector<double>& thickness) {
  double total = 0;
  for (size_t t = 0; t < cm.triangles.size(); ++t) {
    if (!std::isfinite(thickness[t])) continue;
    const double s = kThinSpacing * thickness[t];
    const Triangle& tr = cm.triangles[t];
    const Point& a = cm.points[tr[0]];
    const Point& b = cm.points[tr[1]];
    const Point& c = cm.points[tr[2]];
    const double area = triangle_area(a, b, c);
    total += s > 0 ? 2 * area / (s * s) : std::numeric_limits<double>::infinity();
  }
  return total;
}

// Adaptive samples: the uniform level `base` everywhere, and where the surface is thin
// next to a triangle (spacing > kThinSpacing x its thickness) the vertices of its longest-
// edge bisection down to edges of at most that length (about 2 area / spacing^2 points,
// also on slivers). Midpoints are computed from the edge's ends in a fixed order, so a
// shared edge bisected from both sides gives the same points; duplicates are dropped.
void adaptive_samples(const ComponentMesh& cm, const Tree& tree, const std::vector<double>& thickness, int base,
                      std::vector<Point>& samples, std::vector<Index>& rep,
                      Index& refined) {
  std::vector<Point> verts;  // the bisection's vertices of one triangle
  refine_samples(cm, base, samples, rep);
  refined = 0;
  std::map<Point, Index> seen;
  for (size_t i = 0; i < samples.size(); ++i) seen.emplace(samples[i], static_cast<Index>(i));
  auto d2 = [](const Point& p, const Point& q) {
    const Point d = sub(p, q);
    return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  };
  // The corner of an input triangle nearest to a new sample stands for it in geodesic sizes.
  auto nearest_corner = [&](const Triangle& t, const Point& x) {
    Index nearest = t[0];
    for (Index v : t)
      if (d2(cm.points[v], x) < d2(cm.points[nearest], x)) nearest = v;
    return nearest;
  };
  struct Tri {
    Point p[3];
  };
  std::vector<Tri> stack;
  std::mt19937_64 jitter(0x7417);
  std::uniform_real_distribution<double> unit01(0.0, 1.0);
  for (size_t t = 0; t < cm.triangles.size(); ++t) {
    if (!std::isfinite(thickness[t])) continue;
    const double s = kThinSpacing * thickness[t];
    const Triangle& tr = cm.triangles[t];
    const Point& a = cm.points[tr[0]];
    const Point& b = cm.points[tr[1]];
    const Point& c = cm.points[tr[2]];
    if (std::max({d2(a, b), d2(b, c), d2(c, a)}) <= s * s) continue;
    ++refined;
    verts.assign({a, b, c});
    stack.assign(1, Tri{{a, b, c}});
    while (!stack.empty()) {
      const Tri x = stack.back();
      stack.pop_back();
      int k = 0;  // the longest edge: p[k] p[k+1]
      double best = -1;
      for (int i = 0; i < 3; ++i)
        if (const double l = d2(x.p[i], x.p[(i + 1) % 3]); l > best) {
          best = l;
          k = i;
        }
      if (best <= s * s) continue;
      const Point& p = x.p[k];
      const Point& q = x.p[(k + 1) % 3];
      const Point& r = x.p[(k + 2) % 3];
      const Point& lo = p < q ? p : q;
      const Point& hi = p < q ? q : p;
      const Point m = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
      verts.push_back(m);
      if (seen.emplace(m, static_cast<Index>(samples.size())).second) {
        samples.push_back(m);
        rep.push_back(nearest_corner(tr, m));
      }
      stack.push_back(Tri{{p, m, r}});
      stack.push_back(Tri{{m, q, r}});
    }
    // Mirror points: each vertex, moved 1% towards the centroid (strictly inside the
    // triangle), projected along the normal both ways onto the first other triangle within
    // the spacing: samples facing each other across a thin wall or gap, so that the
    // Delaunay tets spanning it have their circumcentres in it.
    const Point u = sub(b, a);
    const Point n = triangle_normal(a, b, c);
    const Point g = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    const Mesh::Face_index self(static_cast<Mesh::size_type>(t));
    const auto skip = [&](Mesh::Face_index f) { return f == self; };
    // The rays lean by a pseudo-random tangent of 0.25 (deterministic): with rays exactly
    // along the normal, two mirror pairs of one triangle are four coplanar (cocircular)
    // points, and the flat Delaunay tets on them have circumcentres far away.
    const double nl = norm(n), ul = norm(u);
    const Point e1 = {u[0] / ul, u[1] / ul, u[2] / ul};
    const Point ne1 = cross(n, e1);
    const Point e2 = {ne1[0] / nl, ne1[1] / nl, ne1[2] / nl};
    for (const Point& v : verts) {
      const Point o = {0.99 * v[0] + 0.01 * g[0], 0.99 * v[1] + 0.01 * g[1], 0.99 * v[2] + 0.01 * g[2]};
      for (double sgn : {1.0, -1.0}) {
        const double th = 2 * std::acos(-1.0) * unit01(jitter);
        double dir[3];
        for (int k = 0; k < 3; ++k)
          dir[k] = sgn * n[k] / nl + 0.25 * (std::cos(th) * e1[k] + std::sin(th) * e2[k]);
        const Kernel::Ray_3 ray(KPoint(o[0], o[1], o[2]), Kernel::Vector_3(dir[0], dir[1], dir[2]));
        const auto hit = tree.first_intersection(ray, skip);
        if (!hit) continue;
        const KPoint* hp = boost::get<KPoint>(&hit->first);
        if (!hp) continue;
        const Point h = to_point(*hp);
        if (d2(h, o) > s * s) continue;
        if (!seen.emplace(h, static_cast<Index>(samples.size())).second) continue;
        samples.push_back(h);
        rep.push_back(nearest_corner(cm.triangles[static_cast<size_t>(hit->second)], h));
      }
    }
  }
}

}  // namespace htloops::dls::detail
