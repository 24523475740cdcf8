#include "htloops/core/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <tetgen.h>

namespace htloops {
namespace {

void init_predicates() {
  static std::once_flag once;
  // nofilter = 1: no static filter, so the result does not depend on the coordinate bounds
  // passed here; the adaptive exact arithmetic still makes easy cases fast. TetGen itself
  // only ever runs in forked children (volume/), so this global state is ours alone.
  std::call_once(once, [] { exactinit(0, 0, 1, 1.0, 1.0, 1.0); });
}

}  // namespace

double orient3d_exact(const Point& a, const Point& b, const Point& c, const Point& d) {
  init_predicates();
  Point pa = a, pb = b, pc = c, pd = d;
  return orient3d(pa.data(), pb.data(), pc.data(), pd.data());
}

bool collinear_exact(const Point& a, const Point& b, const Point& c) {
  // a, b, c are collinear iff they are coplanar with each of four affinely independent
  // points (if they span a plane, not all four can lie in it).
  const double s = std::max({std::abs(a[0]), std::abs(a[1]), std::abs(a[2]), 1.0});
  const Point probes[4] = {{0, 0, 0}, {4 * s, 0, 0}, {0, 4 * s, 0}, {0, 0, 4 * s}};
  for (const Point& p : probes) {
    if (orient3d_exact(a, b, c, p) != 0.0) return false;
  }
  return true;
}

}  // namespace htloops
