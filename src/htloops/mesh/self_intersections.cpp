#include "htloops/mesh/self_intersections.hpp"

#include <algorithm>
#include <iterator>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include "htloops/core/errors.hpp"

namespace htloops {

namespace {

// Self-intersecting pairs among the triangles `subset` (ids into `triangles`).
std::vector<std::pair<Index, Index>> pairs_among(const std::vector<Point>& points,
                                                 const std::vector<Triangle>& triangles,
                                                 const std::vector<Index>& subset,
                                                 size_t max_pairs) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex(points.size());
  std::vector<char> added(points.size(), 0);
  for (const Index t : subset)
    for (const Index v : triangles[t])
      if (!added[v]) {
        added[v] = 1;
        vertex[v] = mesh.add_vertex(K::Point_3(points[v][0], points[v][1], points[v][2]));
      }
  for (size_t i = 0; i < subset.size(); ++i) {
    const Triangle& tri = triangles[subset[i]];
    const Mesh::Face_index f = mesh.add_face(vertex[tri[0]], vertex[tri[1]], vertex[tri[2]]);
    // Faces are added in order, so face index i is subset[i].
    if (f == Mesh::null_face() || static_cast<size_t>(f.idx()) != i)
      throw Error(ErrorKind::Internal,
                  "self-intersection test: triangle " + std::to_string(subset[i]) +
                      " does not fit a manifold oriented surface");
  }
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> found;
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (max_pairs > 0)
    PMP::self_intersections(mesh, std::back_inserter(found),
                            CGAL::parameters::maximum_number(static_cast<unsigned>(max_pairs)));
  else
    PMP::self_intersections(mesh, std::back_inserter(found));
  std::vector<std::pair<Index, Index>> pairs;
  pairs.reserve(found.size());
  for (const auto& [a, b] : found) pairs.emplace_back(subset[a.idx()], subset[b.idx()]);
  return pairs;
}

}  // namespace

std::vector<std::pair<Index, Index>> self_intersecting_pairs(const std::vector<Point>& points,
                                                             const std::vector<Triangle>& triangles,
                                                             size_t max_pairs) {
  std::vector<Index> all(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) all[t] = static_cast<Index>(t);
  return pairs_among(points, triangles, all, max_pairs);
}

std::vector<std::pair<Index, Index>> self_intersecting_pairs_near(
    const std::vector<Point>& points, const std::vector<Triangle>& triangles,
    const std::vector<Index>& focus, size_t max_pairs) {
  if (focus.empty()) return {};
  Point lo = points[triangles[focus[0]][0]], hi = lo;
  for (const Index t : focus)
    for (const Index v : triangles[t])
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], points[v][k]);
        hi[k] = std::max(hi[k], points[v][k]);
      }
  std::vector<char> in_focus(triangles.size(), 0);
  for (const Index t : focus) in_focus[t] = 1;
  std::vector<Index> near;
  for (size_t t = 0; t < triangles.size(); ++t) {
    bool meets = true;
    for (int k = 0; k < 3 && meets; ++k) {
      const double a = points[triangles[t][0]][k], b = points[triangles[t][1]][k],
                   c = points[triangles[t][2]][k];
      meets = std::max({a, b, c}) >= lo[k] && std::min({a, b, c}) <= hi[k];
    }
    if (meets || in_focus[t]) near.push_back(static_cast<Index>(t));
  }
  std::vector<std::pair<Index, Index>> candidates;
  try {
    candidates = pairs_among(points, triangles, near, max_pairs);
  } catch (const Error&) {
    // The nearby triangles do not form a surface CGAL can hold (two fans of one vertex
    // without a shared edge): test them all.
    candidates = self_intersecting_pairs(points, triangles, max_pairs);
  }
  std::vector<std::pair<Index, Index>> pairs;
  for (const auto& pr : candidates)
    if (in_focus[pr.first] || in_focus[pr.second]) pairs.push_back(pr);
  return pairs;
}

void refuse_if_crossing(const std::vector<std::pair<Index, Index>>& pairs,
                        const std::vector<Triangle>& triangles,
                        const std::vector<Index>& vertex_ids, const std::string& name) {
  if (pairs.empty()) return;
  auto at = [&](Index t) {
    const Triangle& f = triangles[t];
    return std::to_string(vertex_ids[f[0]]) + " " + std::to_string(vertex_ids[f[1]]) + " " +
           std::to_string(vertex_ids[f[2]]);
  };
  throw Error(ErrorKind::SelfIntersection, name + ": surface intersects itself: the triangles at vertices " +
                                               at(pairs[0].first) + " and " + at(pairs[0].second) +
                                               " intersect");
}

}  // namespace htloops
