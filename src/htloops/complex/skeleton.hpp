// The 2-skeleton of a volume complex, split into surface, inside and outside simplices.
#pragma once

#include <vector>

#include "htloops/mesh/component_mesh.hpp"
#include "htloops/complex/volume_complex.hpp"

namespace htloops {

enum Side : std::int8_t { kOutside = 0, kInside = 1, kSurface = 2 };

struct SkeletonTriangle {
  std::array<Index, 3> edges;  // ids into Skeleton::edges
  Index tet0, tet1;            // the tets on both sides; tet1 = -1 on the box hull
};

struct Skeleton {
  std::vector<Edge> edges;               // all edges of K, sorted, [0] < [1]
  std::vector<Index> edge_begin;         // CSR over the lower endpoint
  std::vector<std::int8_t> edge_side;    // Side
  std::vector<Index> surface_edge;       // id in ComponentMesh::edges, or -1
  // Triangles of K that are not surface triangles, per side.
  std::vector<SkeletonTriangle> triangles[2];

  Index find_edge(Index a, Index b) const;
};

// The same result for any number of threads (1 or 2 are used).
Skeleton build_skeleton(const VolumeComplex& complex, const ComponentMesh& mesh, int threads = 1);

}  // namespace htloops
