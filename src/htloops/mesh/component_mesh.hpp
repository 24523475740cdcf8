// One connected component of a validated surface, with local dense vertex ids.
#pragma once

#include <vector>

#include "htloops/mesh/surface.hpp"

namespace htloops {

struct ComponentMesh {
  Index component = 0;
  int genus = 0;
  std::vector<Point> points;                         // local vertex id -> position
  std::vector<Index> global_vertex;                  // local vertex id -> input vertex id
  std::vector<Triangle> triangles;                   // local ids, consistently oriented
  std::vector<Edge> edges;                           // local ids, sorted, [0] < [1]
  std::vector<std::array<Index, 3>> triangle_edges;  // edge ids of (v0v1, v1v2, v2v0)
  std::vector<Index> edge_begin;                     // CSR: edges with lower vertex v

  Index num_vertices() const { return static_cast<Index>(points.size()); }
  Index num_edges() const { return static_cast<Index>(edges.size()); }
  // Local id of the edge between local vertices a and b, or -1.
  Index find_edge(Index a, Index b) const;
  double edge_length(Index e) const;
};

ComponentMesh extract_component(const Surface& surface, Index component);

}  // namespace htloops
