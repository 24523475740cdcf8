#include "htloops/mesh/component_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace htloops {

Index ComponentMesh::find_edge(Index a, Index b) const {
  if (a > b) std::swap(a, b);
  if (a < 0 || a >= num_vertices()) return -1;
  const auto first = edges.begin() + edge_begin[a];
  const auto last = edges.begin() + edge_begin[a + 1];
  auto it = std::lower_bound(first, last, Edge{a, b});
  return it != last && (*it)[1] == b ? static_cast<Index>(it - edges.begin()) : -1;
}

double ComponentMesh::edge_length(Index e) const {
  const Point& p = points[edges[e][0]];
  const Point& q = points[edges[e][1]];
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

ComponentMesh extract_component(const Surface& s, Index c) {
  const SurfaceComponent& sc = s.components[c];
  ComponentMesh m;
  m.component = c;
  m.genus = sc.genus;
  m.global_vertex = sc.vertices;  // sorted, so local order follows input order
  std::vector<Index> local(s.mesh.vertices.size(), -1);
  for (size_t i = 0; i < sc.vertices.size(); ++i) {
    local[sc.vertices[i]] = static_cast<Index>(i);
    m.points.push_back(s.mesh.vertices[sc.vertices[i]]);
  }
  m.triangles.reserve(sc.triangles.size());
  for (Index t : sc.triangles) {
    const Triangle& f = s.mesh.triangles[t];
    m.triangles.push_back({local[f[0]], local[f[1]], local[f[2]]});
  }
  // Global edges are sorted by (a, b) and local ids preserve the order of global ids, so
  // the component's edges, taken in global order, are sorted in local ids too.
  std::vector<Index> global_edges;
  global_edges.reserve(3 * sc.triangles.size() / 2);
  for (Index t : sc.triangles)
    for (Index e : s.triangle_edges[t]) global_edges.push_back(e);
  std::sort(global_edges.begin(), global_edges.end());
  global_edges.erase(std::unique(global_edges.begin(), global_edges.end()), global_edges.end());
  m.edges.reserve(global_edges.size());
  for (Index e : global_edges) m.edges.push_back({local[s.edges[e][0]], local[s.edges[e][1]]});
  m.edge_begin.assign(m.points.size() + 1, 0);
  for (const Edge& e : m.edges) ++m.edge_begin[e[0] + 1];
  for (size_t v = 0; v < m.points.size(); ++v) m.edge_begin[v + 1] += m.edge_begin[v];
  m.triangle_edges.reserve(sc.triangles.size());
  for (Index t : sc.triangles) {
    std::array<Index, 3> te;
    for (int k = 0; k < 3; ++k) {
      te[k] = static_cast<Index>(
          std::lower_bound(global_edges.begin(), global_edges.end(), s.triangle_edges[t][k]) -
          global_edges.begin());
    }
    m.triangle_edges.push_back(te);
  }
  return m;
}

}  // namespace htloops
