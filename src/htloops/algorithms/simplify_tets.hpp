// The papers' volume method of topology simplification (HanTun section 6, DLS section 9):
// the tetrahedra of the volume complex whose four vertices lie on a loop's feature move to
// the other side of the surface (inside to outside to cut a handle, outside to inside to
// fill a tunnel), and the new surface is the boundary between the sides.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "htloops/algorithms/features.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/complex/volume_complex.hpp"

namespace htloops {

struct TetRemoval {
  TriangleMesh mesh;      // the whole surface, other components unchanged
  double new_area = 0;    // area of the faces that were not on the surface before
  Index tets_moved = 0;
  Index vertices_added = 0;  // Steiner points of the complex that became surface vertices
  Index faces_added = 0;
};

// Removes `feature` (of loop kind `kind`) from component `component` (an index into
// surface.components) by moving tets. Returns the new mesh, or nothing with `reason` set
// when no tet moves or the result is not a closed manifold surface of one genus less.
std::optional<TetRemoval> remove_feature_by_tets(const Surface& surface, Index component,
                                                    const Feature& feature,
                                                    const ComplexOptions& volume,
                                                    const std::string& name,
                                                    std::string& reason);

}  // namespace htloops
