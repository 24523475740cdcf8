// Axis-aligned bounding boxes.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

struct Box {
  Point lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()};
  Point hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()};

  void add(const Point& p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  double diagonal() const { return std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]); }
  double largest_side() const { return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}); }
  Point centre() const {
    return {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  }
};

inline Box bounding_box(const std::vector<Point>& points) {
  Box b;
  for (const Point& p : points) b.add(p);
  return b;
}

// The box of the vertices that faces use (unreferenced vertices are ignored).
inline Box bounding_box(const TriangleMesh& mesh) {
  Box b;
  for (const Triangle& t : mesh.triangles)
    for (Index v : t) b.add(mesh.vertices[v]);
  return b;
}

}  // namespace htloops
