// Scalar volumes sampled from implicit shapes (positive inside), for the iso-surface tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/io/scalar_volume.hpp"

namespace htloops::testing_fields {

using Field = std::function<double(double, double, double)>;

// Samples f at world points origin + index * spacing.
inline ScalarVolume sample(std::array<std::int64_t, 3> dims, double spacing, Point origin, const Field& f) {
  ScalarVolume v;
  v.dims = dims;
  v.spacing = {spacing, spacing, spacing};
  v.origin = origin;
  v.values.resize(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (std::int64_t k = 0; k < dims[2]; ++k)
    for (std::int64_t j = 0; j < dims[1]; ++j)
      for (std::int64_t i = 0; i < dims[0]; ++i)
        v.values[v.index(i, j, k)] = f(origin[0] + static_cast<double>(i) * spacing,
                                       origin[1] + static_cast<double>(j) * spacing,
                                       origin[2] + static_cast<double>(k) * spacing);
  return v;
}

// Positive inside a torus around the z axis (radii R, r) centred at c.
inline Field torus(double R, double r, Point c = {0, 0, 0}) {
  return [=](double x, double y, double z) {
    x -= c[0], y -= c[1], z -= c[2];
    const double q = std::sqrt(x * x + y * y) - R;
    return r * r - q * q - z * z;
  };
}
inline Field ball(double r, Point c) {
  return [=](double x, double y, double z) {
    x -= c[0], y -= c[1], z -= c[2];
    return r * r - x * x - y * y - z * z;
  };
}
inline Field unite(std::vector<Field> fs) {
  return [fs](double x, double y, double z) {
    double m = -1e300;
    for (const Field& f : fs) m = std::max(m, f(x, y, z));
    return m;
  };
}
// A slab |x|<a, |y|<b, |z|<h with nx * ny round holes of radius rh along z.
inline Field holey_slab(double a, double b, double h, int nx, int ny, double rh) {
  return [=](double x, double y, double z) {
    double f = std::min({a - std::abs(x), b - std::abs(y), h - std::abs(z)});
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const double cx = -a + (2 * a) * (i + 0.5) / nx, cy = -b + (2 * b) * (j + 0.5) / ny;
        f = std::min(f, std::hypot(x - cx, y - cy) - rh);
      }
    return f;
  };
}

}  // namespace htloops::testing_fields
