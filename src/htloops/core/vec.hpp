// Small vector arithmetic on Points (3D, double), shared by the geometric code.
#pragma once

#include <cmath>

#include "htloops/core/types.hpp"

namespace htloops {

inline Point add(const Point& a, const Point& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Point sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Point scale(const Point& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Point cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Point& a) { return std::sqrt(dot(a, a)); }

// (b - a) x (c - a): twice the area, along the normal of a, b, c counterclockwise.
inline Point triangle_normal(const Point& a, const Point& b, const Point& c) {
  return cross(sub(b, a), sub(c, a));
}
inline double triangle_area(const Point& a, const Point& b, const Point& c) {
  return 0.5 * norm(triangle_normal(a, b, c));
}

}  // namespace htloops
