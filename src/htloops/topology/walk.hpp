// From a Z/2 cycle of surface edges to one closed walk along surface edges.
#pragma once

#include <vector>

#include "htloops/topology/surface_homology.hpp"
#include "htloops/mesh/component_mesh.hpp"

namespace htloops {

// The connected pieces of a cycle (edge sets in which every vertex has even degree).
std::vector<std::vector<Index>> cycle_pieces(const ComponentMesh& mesh,
                                             const std::vector<Index>& cycle_edges);

// A closed walk (local vertex ids, last joined back to first, no repeat at the end) whose
// edges sum to the given cycle mod 2. Pieces that bound on the surface (zero coordinates)
// are dropped first, which keeps the class; the pieces left are joined by shortest paths
// walked there and back, which adds nothing mod 2.
std::vector<Index> cycle_to_walk(const ComponentMesh& mesh, const SurfaceHomology& homology,
                                 const std::vector<Index>& cycle_edges);

double walk_length(const ComponentMesh& mesh, const std::vector<Index>& walk);

// The edge id of every step of a closed walk (the last step joins the last vertex to the
// first), -1 for a step that is not a mesh edge.
std::vector<Index> walk_edges(const ComponentMesh& mesh, const std::vector<Index>& walk);

}  // namespace htloops
