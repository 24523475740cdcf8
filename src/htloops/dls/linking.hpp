// Exact signed linking numbers of two disjoint closed polylines (section 7 of the DLS
// paper, "Computing and characterizing handle and tunnel loops", Dey, Li, Sun 2008).
#pragma once

#include <cstdint>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops::dls {

// lk(a, b) for closed polylines a and b (the last point joins the first; a repeated first
// point at the end and consecutive repeated points are ignored). Computed as the signed
// number of crossings of b's segments with the cone from a generic apex over a: every
// test is an exact orient3d sign (CGAL's filtered predicates) on the given doubles, and an
// apex for which b touches an edge of the cone or the apex is replaced by another one.
// Throws Error(Internal) if b meets a. Sign: +1 when b crosses the cone triangle
// (apex, a_i, a_i+1) from its negative to its positive side.
std::int64_t linking_number(const std::vector<Point>& a, const std::vector<Point>& b);

}  // namespace htloops::dls
