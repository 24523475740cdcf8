// Which components of a surface lie inside which: a removal must not change it. Filling a
// tunnel around another component would swallow it (the volume method can do this without
// any intersection: the tets of the hole join the solid around it), cutting a handle could
// free one it held.
#pragma once

#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

// For each point of `points`, whether it lies inside the solid bounded by component c of
// `surface` (an index into surface.components), by CGAL's Side_of_triangle_mesh with exact
// predicates. A point on that component's surface counts as inside.
std::vector<char> inside_component(const Surface& surface, Index c, const std::vector<Point>& points);

// One vertex of each component but c (its smallest), in component order: what
// inside_component is asked about to compare the nesting around c before and after c changed.
std::vector<Point> witnesses_except(const Surface& surface, Index c);

}  // namespace htloops
