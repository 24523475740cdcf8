#include "htloops/mesh/nesting.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include "htloops/core/errors.hpp"

namespace htloops {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
}  // namespace

std::vector<char> inside_component(const Surface& surface, Index c, const std::vector<Point>& points) {
  if (points.empty()) return {};
  const SurfaceComponent& sc = surface.components[static_cast<size_t>(c)];
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex(surface.mesh.vertices.size());
  for (const Index v : sc.vertices) {
    const Point& p = surface.mesh.vertices[static_cast<size_t>(v)];
    vertex[static_cast<size_t>(v)] = mesh.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
  }
  for (const Index t : sc.triangles) {
    const Triangle& f = surface.mesh.triangles[static_cast<size_t>(t)];
    if (mesh.add_face(vertex[f[0]], vertex[f[1]], vertex[f[2]]) == Mesh::null_face())
      throw Error(ErrorKind::Internal, "nesting: component " + std::to_string(sc.id) +
                                           " is not a manifold oriented surface");
  }
  const CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(mesh);
  std::vector<char> out;
  out.reserve(points.size());
  for (const Point& p : points)
    out.push_back(side(Kernel::Point_3(p[0], p[1], p[2])) != CGAL::ON_UNBOUNDED_SIDE ? 1 : 0);
  return out;
}

std::vector<Point> witnesses_except(const Surface& surface, Index c) {
  std::vector<Point> out;
  for (size_t d = 0; d < surface.components.size(); ++d)
    if (static_cast<Index>(d) != c)
      out.push_back(surface.mesh.vertices[static_cast<size_t>(surface.components[d].min_vertex)]);
  return out;
}

}  // namespace htloops
