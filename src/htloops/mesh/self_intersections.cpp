#include "htloops/mesh/self_intersections.hpp"

#include <iterator>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include "htloops/core/errors.hpp"

namespace htloops {

std::vector<std::pair<Index, Index>> self_intersecting_pairs(const std::vector<Point>& points,
                                                             const std::vector<Triangle>& triangles,
                                                             size_t max_pairs) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  Mesh mesh;
  mesh.reserve(static_cast<Mesh::size_type>(points.size()),
               static_cast<Mesh::size_type>(3 * triangles.size() / 2),
               static_cast<Mesh::size_type>(triangles.size()));
  std::vector<Mesh::Vertex_index> v(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    v[i] = mesh.add_vertex(K::Point_3(points[i][0], points[i][1], points[i][2]));
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    const Mesh::Face_index f = mesh.add_face(v[tri[0]], v[tri[1]], v[tri[2]]);
    // Faces are added in order, so face index t is triangle t.
    if (f == Mesh::null_face() || static_cast<size_t>(f.idx()) != t)
      throw Error(ErrorKind::Internal,
                  "self-intersection test: triangle " + std::to_string(t) +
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
  for (const auto& [a, b] : found)
    pairs.emplace_back(static_cast<Index>(a.idx()), static_cast<Index>(b.idx()));
  return pairs;
}

}  // namespace htloops
