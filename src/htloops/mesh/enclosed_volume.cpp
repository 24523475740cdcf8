#include "htloops/mesh/enclosed_volume.hpp"

#include <cmath>

#include <CGAL/Mpzf.h>

#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"

namespace htloops {

bool wound_outward(const ComponentMesh& m, const std::string& name) {
  Point o{0, 0, 0};
  for (const Point& p : m.points)
    for (int i = 0; i < 3; ++i) o[i] += p[i] / static_cast<double>(m.points.size());
  double sum = 0, magnitude = 0;
  for (const Triangle& t : m.triangles) {
    const Point a = sub(m.points[t[0]], o), b = sub(m.points[t[1]], o), c = sub(m.points[t[2]], o);
    sum += dot(a, cross(b, c));
    magnitude += norm(a) * norm(b) * norm(c);
  }
  if (std::abs(sum) > 1e-10 * magnitude) return sum > 0;
  CGAL::Mpzf exact(0);
  for (const Triangle& t : m.triangles) {
    const Point& a = m.points[t[0]];
    const Point& b = m.points[t[1]];
    const Point& c = m.points[t[2]];
    // det(a, b, c) about the origin: the same sum as about o for a closed surface.
    using M = CGAL::Mpzf;
    exact = exact + M(a[0]) * (M(b[1]) * M(c[2]) - M(b[2]) * M(c[1])) -
            M(a[1]) * (M(b[0]) * M(c[2]) - M(b[2]) * M(c[0])) +
            M(a[2]) * (M(b[0]) * M(c[1]) - M(b[1]) * M(c[0]));
  }
  if (exact.sign() == 0)
    throw Error(ErrorKind::SelfIntersection,
                name + ": encloses no volume (a flat surface: its sides touch, so it is not embedded)");
  return exact.sign() > 0;
}

}  // namespace htloops
