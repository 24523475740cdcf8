// The two surfaces of Figure 4 of the DLS paper (Dey, Li, Sun 2007,
// section on graph-retractable surfaces), on which the DLS engine must refuse (issue 5):
//
//   tunnel (genus 1): a rounded box minus a tube around a trefoil knot one of whose lobes
//     sticks out of the box's -y face. The outside part of the knot is a boundary-parallel
//     arc, so the arc inside the box is knotted: I = box minus a knotted arc is a knot
//     complement (pi_1 not free), not homotopy equivalent to a graph. O (the outside of the
//     box and the tunnel) is a circle up to homotopy.
//   cup (genus 2, the "knotty cup"): the same box, longer in x, with the knotted tunnel
//     and a knotted handle: a solid trefoil tube, one lobe merged into the box's +x face,
//     so the tube outside the box is a knotted arc. Neither I nor O is homotopy equivalent
//     to a graph.
//
// The solid is {f >= 0} of a smooth (polynomial smooth min/max, k = 0.15) combination of
// signed distances, sampled on a regular grid and extracted with htloops'
// extract_iso_surface (marching tetrahedra on the Kuhn subdivision: a closed, embedded
// 2-manifold by construction). Used by tools/gen_knotty_solid.cpp and tests/dls_test.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/volume.hpp"

namespace htloops::knotty {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTube = 0.35;   // tube radius around each knot
inline constexpr double kSmooth = 0.15; // smooth min/max blending width
inline constexpr double kRound = 0.3;   // box corner radius

inline double smin(double a, double b) {
  const double h = std::clamp(0.5 + 0.5 * (b - a) / kSmooth, 0.0, 1.0);
  return b + (a - b) * h - kSmooth * h * (1 - h);
}
inline double smax(double a, double b) { return -smin(-a, -b); }

// Signed distance to a box [lo, hi] with rounded edges (negative inside).
inline double box_sdf(const Point& p, const Point& lo, const Point& hi) {
  double outside = 0, inside = -1e300;
  for (int i = 0; i < 3; ++i) {
    const double c = 0.5 * (lo[i] + hi[i]), half = 0.5 * (hi[i] - lo[i]) - kRound;
    const double q = std::abs(p[i] - c) - half;
    outside += std::max(q, 0.0) * std::max(q, 0.0);
    inside = std::max(inside, q);
  }
  return std::sqrt(outside) + std::min(inside, 0.0) - kRound;
}

// A closed polyline around a trefoil: (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t), whose
// lobe tips are at radius 3 (one at (0, -3, 0)), mapped by `map`.
struct Knot {
  std::vector<Point> p;
  Point lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};

  template <class Map>
  Knot(int n, Map map) {
    for (int i = 0; i < n; ++i) {
      const double t = 2 * kPi * i / n;
      p.push_back(map(Point{std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t),
                            -std::sin(3 * t)}));
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p.back()[k]);
        hi[k] = std::max(hi[k], p.back()[k]);
      }
    }
  }
  // Distance to the polyline, or a lower bound >= `far` when it is farther than that.
  double distance(const Point& q, double far) const {
    double box = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::max({lo[k] - q[k], q[k] - hi[k], 0.0});
      box += d * d;
    }
    if (box > far * far) return std::sqrt(box);
    double best = 1e300;
    for (size_t i = 0; i < p.size(); ++i) {
      const Point& a = p[i];
      const Point& b = p[(i + 1) % p.size()];
      double ab2 = 0, t = 0;
      for (int k = 0; k < 3; ++k) {
        ab2 += (b[k] - a[k]) * (b[k] - a[k]);
        t += (q[k] - a[k]) * (b[k] - a[k]);
      }
      t = std::clamp(t / ab2, 0.0, 1.0);
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        const double d = a[k] + t * (b[k] - a[k]) - q[k];
        d2 += d * d;
      }
      best = std::min(best, d2);
    }
    return std::sqrt(best);
  }
};

// The surface of the tunnel (cup = false, genus 1) or the knotty cup (cup = true, genus 2)
// at grid spacing h, outward oriented.
inline TriangleMesh make_knotty_solid(bool cup, double h) {
  // The box: the tunnel's knot sticks out of the face y = -2.3 with its lobe at (0, -3, 0)
  // (the knot crosses that plane twice, at t = pi -+ 0.405, and nowhere else comes below
  // y = -1.55); it stays 0.4 away from the other faces. For the cup the box reaches
  // x = 5, and the handle's knot is turned so that its lobe points to -x and crosses that
  // face at 0.7 of its depth.
  const Point lo{-3.5, -2.3, -1.8}, hi{cup ? 5.0 : 3.5, 2.9, 1.8};
  const Knot tunnel(1200, [](const Point& q) { return q; });
  const Knot handle(1200, [&](const Point& q) { return Point{q[1] + hi[0] + 2.3, -q[0], q[2]}; });
  Point dlo = lo, dhi = hi;
  for (int k = 0; k < 3; ++k) {
    dlo[k] = std::min(dlo[k], tunnel.lo[k] - kTube) - 3 * h;
    dhi[k] = std::max(dhi[k], tunnel.hi[k] + kTube) + 3 * h;
    if (cup) {
      dlo[k] = std::min(dlo[k], handle.lo[k] - kTube - 3 * h);
      dhi[k] = std::max(dhi[k], handle.hi[k] + kTube + 3 * h);
    }
  }
  ScalarVolume vol;
  for (int k = 0; k < 3; ++k) {
    vol.dims[k] = static_cast<std::int64_t>(std::ceil((dhi[k] - dlo[k]) / h)) + 1;
    vol.spacing[k] = h;
  }
  vol.origin = dlo;
  vol.values.resize(static_cast<size_t>(vol.dims[0] * vol.dims[1] * vol.dims[2]));
  const double far = kTube + 2 * kSmooth + 2 * h;
  for (std::int64_t k = 0; k < vol.dims[2]; ++k)
    for (std::int64_t j = 0; j < vol.dims[1]; ++j)
      for (std::int64_t i = 0; i < vol.dims[0]; ++i) {
        const Point p{dlo[0] + static_cast<double>(i) * h, dlo[1] + static_cast<double>(j) * h,
                      dlo[2] + static_cast<double>(k) * h};
        double s = box_sdf(p, lo, hi);  // negative inside the solid
        if (cup) s = smin(s, handle.distance(p, far) - kTube);
        s = smax(s, kTube - tunnel.distance(p, far));
        // A value exactly 0 would count as inside; nudge it so no grid point is on the surface.
        vol.values[vol.index(i, j, k)] = s == 0 ? -1e-12 : -s;
      }
  IsoOptions options;
  options.iso = 0;
  options.inside_above = true;
  return extract_iso_surface(vol, options);
}

}  // namespace htloops::knotty

