// What validation (surface.cpp) and repair (repair.cpp) both read off a triangle soup: the
// triangles paired across each edge, the fans of corners around each vertex, and a
// consistent winding of each component. Nothing here throws: each caller words its own
// errors from the counts and first records here.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/util/union_find.hpp"

namespace htloops::mesh_detail {

// Side (f[corner], f[corner + 1]) of triangle `tri`, keyed by its endpoints a < b.
struct HalfEdgeRecord {
  Index a = -1, b = -1;
  Index tri = -1;
  std::int8_t corner = 0;
  bool operator<(const HalfEdgeRecord& o) const {
    return a != o.a ? a < o.a : (b != o.b ? b < o.b : tri < o.tri);
  }
};

// The two triangles on an edge on exactly two faces: (t1, corner1, t2, corner2), t1 < t2.
using AdjacentPair = std::array<Index, 4>;

struct EdgePairing {
  std::vector<AdjacentPair> adjacent;  // in edge order (edges sorted by their endpoints)
  Index boundary_edges = 0;            // edges on one face
  Index nonmanifold_edges = 0;         // edges on more than two faces
  // The first of each (in edge order, its smallest triangle's record); valid when counted.
  HalfEdgeRecord first_boundary, first_nonmanifold;
  Index first_nonmanifold_faces = 0;   // how many faces the first non-manifold edge is on
  // The records of every edge on more than two faces, an edge per entry (repair pairs them).
  std::vector<std::vector<HalfEdgeRecord>> nonmanifold;
  // With `edge_ids` only: the unique edges (a < b), sorted, and the edge ids of triangle t's
  // sides (v0v1, v1v2, v2v0).
  std::vector<std::array<Index, 2>> edges;
  std::vector<std::array<Index, 3>> triangle_edges;
};

// Sorts the half-edge records of `triangles` by (a, b, tri) and groups them by edge. Each
// triangle's three vertices are distinct (both callers drop or refuse the others first).
EdgePairing pair_edges(const std::vector<Triangle>& triangles, bool edge_ids);

// Corners 3 t + i (vertex triangles[t][i]) joined across the edges of `adjacent`: a vertex
// whose corners are in more than one set is pinched (each set is one fan of faces).
UnionFind fan_corners(const std::vector<Triangle>& triangles,
                      const std::vector<AdjacentPair>& adjacent);

struct Orientation {
  // Components through `adjacent` by breadth-first search from the smallest unvisited
  // triangle: each component's triangles in the order visited.
  std::vector<std::vector<Index>> components;
  std::vector<Index> component_of_triangle;  // into components
  // Triangles to re-wind so that each component keeps the winding of the majority of its
  // faces (a tie keeps the first triangle's), and how many.
  std::vector<char> rewind;
  Index rewound = 0;
  Index inconsistent_edges = 0;  // edges of `adjacent` whose two faces' windings disagree
  // A component without a consistent winding: its first triangle and the two triangles
  // found in conflict (-1: none). The search stops there, so the rest is incomplete.
  Index conflict_seed = -1, conflict_a = -1, conflict_b = -1;
};

// The components of `triangles` through the pairs `adjacent` (pair_edges) and the
// re-winding that orients each consistently. `triangles` is not changed.
Orientation orient_components(const std::vector<Triangle>& triangles,
                              const std::vector<AdjacentPair>& adjacent);

// Each triangle's vertices in increasing order, with its index, sorted: faces on the same
// three vertices (either winding) are adjacent, the earlier face first.
std::vector<std::pair<Triangle, Index>> sorted_face_keys(const std::vector<Triangle>& triangles);

}  // namespace htloops::mesh_detail
