// A validated closed surface: the mesh after validation's checks, with its unique edges,
// its connected components and their genus.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

using Edge = std::array<Index, 2>;  // always stored with [0] < [1]

struct SurfaceComponent {
  Index id = 0;                  // components are numbered by their smallest vertex id
  std::vector<Index> triangles;  // into Surface::mesh.triangles
  std::vector<Index> vertices;   // sorted global vertex ids
  Index num_edges = 0;
  int euler = 0;                 // V - E + F
  int genus = 0;
  Index min_vertex = 0;
};

struct Surface {
  TriangleMesh mesh;                       // triangles possibly re-wound (see reoriented)
  std::vector<Edge> edges;                 // unique edges, sorted lexicographically
  std::vector<std::array<Index, 3>> triangle_edges;  // edge ids of triangle t: (v0v1, v1v2, v2v0)
  std::vector<Index> component_of_triangle;
  std::vector<SurfaceComponent> components;
  Index reoriented_triangles = 0;          // triangles whose winding was flipped
  Index unreferenced_vertices = 0;
  std::vector<std::string> warnings;       // for the CLI to print on stderr
};

struct ValidateOptions {
  // Reject vertices at identical positions (the volume complex cannot separate them).
  bool check_coincident_vertices = true;
  bool check_zero_area = true;
  // Appended to the message of each problem repair_mesh() can fix (boundary, edges on an
  // even number of faces above two, pinched vertex, coincident vertices, duplicate,
  // repeated-vertex and zero-area faces), e.g. "; try --repair". Not to non-orientable
  // components or an edge on three faces.
  std::string repair_hint;
};

// Checks that `mesh` is a closed, manifold, orientable triangle surface without coincident
// vertices or degenerate / duplicate faces; orients every component consistently (keeping
// the winding of the majority of its faces: not necessarily outward) and splits it into
// components. Throws htloops::Error naming the
// first problem found and where. `name` prefixes the messages (the file name).
Surface validate_surface(TriangleMesh mesh, const std::string& name,
                         const ValidateOptions& options = {});

// Reverses the winding of triangle t whose edge ids are `edges` = (v0v1, v1v2, v2v0):
// (v0, v2, v1) with edges (v0v2, v2v1, v1v0).
inline void reverse_winding(Triangle& t, std::array<Index, 3>& edges) {
  std::swap(t[1], t[2]);
  std::swap(edges[0], edges[2]);
}

// Id of edge (a, b) in surface.edges, or -1.
Index find_edge(const Surface& surface, Index a, Index b);

}  // namespace htloops
