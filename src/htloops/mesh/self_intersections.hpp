// Exact self-intersection test of a closed triangle surface (CGAL, exact predicates).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

// Pairs of triangles (ids into `triangles`) that intersect other than in a shared edge or a
// shared vertex, found with CGAL::Polygon_mesh_processing::self_intersections on the
// Epick kernel (exact predicates). `triangles` must form a manifold, oriented surface, as
// validate_surface leaves it. At most `max_pairs` pairs are returned (0 = all).
std::vector<std::pair<Index, Index>> self_intersecting_pairs(
    const std::vector<Point>& points, const std::vector<Triangle>& triangles,
    size_t max_pairs = 0);

// The same, restricted to pairs with at least one triangle in `focus`: only the triangles
// whose bounding boxes meet the focus's bounding box are tested, so that checking a local
// change of a large mesh costs little. With max_pairs > 0 the search stops after that many
// pairs among the nearby triangles; when the triangles outside `focus` do not intersect
// each other (a local change of an embedded surface), each of them involves the focus, so
// max_pairs = 1 answers "does the change intersect anything" sooner when it does.
std::vector<std::pair<Index, Index>> self_intersecting_pairs_near(
    const std::vector<Point>& points, const std::vector<Triangle>& triangles,
    const std::vector<Index>& focus, size_t max_pairs = 0);

// Throws Error(SelfIntersection), "<name>: surface intersects itself: the triangles at
// vertices a b c and d e f intersect" for the first of `pairs` (vertices named by
// `vertex_ids`, e.g. input ids); does nothing when `pairs` is empty.
void refuse_if_crossing(const std::vector<std::pair<Index, Index>>& pairs,
                        const std::vector<Triangle>& triangles,
                        const std::vector<Index>& vertex_ids, const std::string& name);

}  // namespace htloops
