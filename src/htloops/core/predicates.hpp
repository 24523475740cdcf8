// Exact geometric predicates (Shewchuk's, as shipped with TetGen).
#pragma once

#include "htloops/core/types.hpp"

namespace htloops {

// Sign of the orientation of (a, b, c, d): > 0, < 0 or 0 (coplanar), exactly.
double orient3d_exact(const Point& a, const Point& b, const Point& c, const Point& d);

// True when a, b and c are collinear (the triangle has zero area), exactly.
bool collinear_exact(const Point& a, const Point& b, const Point& c);

}  // namespace htloops
