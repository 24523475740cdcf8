// The two surfaces of Figure 4 of the DLS paper (Dey, Li, Sun 2007,
// section on graph-retractable surfaces), on which the DLS engine must refuse (issue 5),
// and Bing's house with two rooms (make_house, below):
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
// 2-manifold by construction); the house likewise, from exact distances. Used by
// tools/gen_knotty_solid.cpp and tests/unit/dls_test.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/scalar_volume.hpp"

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

// The boundary of the solid {sdf < 0} (sdf negative inside), sampled on the grid of
// spacing h over the box [lo, hi] and extracted by marching tetrahedra, outward oriented.
template <class Sdf>
TriangleMesh solid_surface(const Point& lo, const Point& hi, double h, const Sdf& sdf) {
  ScalarVolume vol;
  for (int k = 0; k < 3; ++k) {
    vol.dims[k] = static_cast<std::int64_t>(std::ceil((hi[k] - lo[k]) / h)) + 1;
    vol.spacing[k] = h;
  }
  vol.origin = lo;
  vol.values.resize(static_cast<size_t>(vol.dims[0] * vol.dims[1] * vol.dims[2]));
  for (std::int64_t k = 0; k < vol.dims[2]; ++k)
    for (std::int64_t j = 0; j < vol.dims[1]; ++j)
      for (std::int64_t i = 0; i < vol.dims[0]; ++i) {
        const Point p{lo[0] + static_cast<double>(i) * h, lo[1] + static_cast<double>(j) * h,
                      lo[2] + static_cast<double>(k) * h};
        const double s = sdf(p);
        // A value exactly 0 would count as inside; nudge it so no grid point is on the surface.
        vol.values[vol.index(i, j, k)] = s == 0 ? -1e-12 : -s;
      }
  IsoOptions options;
  options.iso = 0;
  options.inside_above = true;
  return extract_iso_surface(vol, options);
}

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
  const double far = kTube + 2 * kSmooth + 2 * h;
  return solid_surface(dlo, dhi, h, [&](const Point& p) {
    double s = box_sdf(p, lo, hi);
    if (cup) s = smin(s, handle.distance(p, far) - kTube);
    return smax(s, kTube - tunnel.distance(p, far));
  });
}

// ---------------------------------------------------------------------------------------
// Bing's house with two rooms, thickened (issue 5, item 6: a side whose Voronoi complex is
// contractible but not collapsible). The 2-complex K: the surface of the box
// [-3, 3] x [-2, 2] x [0, 4], split by a middle floor z = 2 into two rooms; the upper room is
// entered by a vertical tube (radius kHouseTube) from a hole in the bottom face z = 0 at
// x = -1.5, up through the lower room to a hole in the middle floor; the lower room by a tube
// from a hole in the top face z = 4 at x = +1.5, down through the upper room to a hole in the
// middle floor; and two supporting walls in the plane y = 0, one in each room from its tube
// to the near end wall (x = -3 below, x = +3 above), which cut each room (a solid torus
// around the tube) into a ball. Every edge of K bounds two or three of its faces: no free
// edge, so K does not collapse, yet K is contractible (the classic example). The solid is
// the kHouseWall-neighbourhood of K, {dist(p, K) <= kHouseWall}: walls of equal thickness,
// rounded convex edges of radius kHouseWall centred on K (no medial-axis fins), sharp
// concave edges, so its medial axis is K itself, bent near the junctions. A regular
// neighbourhood of a contractible 2-complex in R^3 is a 3-ball: boundary genus 0.
//
// With handle = true a solid handle (a tube of radius kHouseHandle around the half circle
// (3 + 1.2 cos t, 1.2 sin t, 1), |t| <= pi/2, cut flat at x = 3) is attached to the outside
// of the end wall x = +3 at the lower room: the solid is a ball with a 1-handle (boundary
// genus 1), and its medial axis is K with an arc attached at two points, still with no free
// edge.
inline constexpr double kHouseWall = 0.2;    // half thickness of every wall
inline constexpr double kHouseTube = 0.55;   // radius of the two tubes (their mid-surface)
inline constexpr double kHouseHandle = 0.3;  // radius of the outside handle

// Distance to the planar rectangle {p[axis] = c, lo <= the other two coordinates <= hi}
// minus the discs (centre in those two coordinates, radius) `holes`, none of which comes
// near the rectangle's edges.
inline double plate_distance(const Point& p, int axis, double c, double lo0, double hi0,
                             double lo1, double hi1,
                             const std::vector<std::array<double, 3>>& holes) {
  const int a0 = (axis + 1) % 3, a1 = (axis + 2) % 3;
  const double u = p[a0], v = p[a1];
  const double du = std::max({lo0 - u, u - hi0, 0.0}), dv = std::max({lo1 - v, v - hi1, 0.0});
  double planar = std::sqrt(du * du + dv * dv);
  for (const auto& [cu, cv, r] : holes)
    planar = std::max(planar, r - std::hypot(u - cu, v - cv));
  return std::hypot(p[axis] - c, planar);
}

// Distance to the vertical cylinder surface {hypot(x - cx, y - cy) = r, z0 <= z <= z1}.
inline double cylinder_distance(const Point& p, double cx, double cy, double r, double z0,
                                double z1) {
  const double radial = std::hypot(p[0] - cx, p[1] - cy) - r;
  const double axial = std::max({z0 - p[2], p[2] - z1, 0.0});
  return std::hypot(radial, axial);
}

// Distance to Bing's house K (above), or to K' (slit).
inline double house_distance(const Point& p, bool slit) {
  const double X = 3, Y = 2, Z = 4, F = 2, ax = -1.5, bx = 1.5, r = kHouseTube;
  using Holes = std::vector<std::array<double, 3>>;
  static const Holes none, at_a{{ax, 0, r}}, at_b{{bx, 0, r}}, both{{ax, 0, r}, {bx, 0, r}};
  double d = std::min({plate_distance(p, 0, -X, -Y, Y, 0, Z, none),   // end walls
                       plate_distance(p, 0, X, -Y, Y, 0, Z, none),
                       plate_distance(p, 1, -Y, 0, Z, -X, X, none),   // side walls
                       plate_distance(p, 1, Y, 0, Z, -X, X, none),
                       plate_distance(p, 2, 0, -X, X, -Y, Y, at_a),   // bottom, tube a's door
                       plate_distance(p, 2, Z, -X, X, -Y, Y, at_b),   // top, tube b's door
                       cylinder_distance(p, ax, 0, r, 0, F),          // tube a, lower room
                       cylinder_distance(p, bx, 0, r, F, Z)});        // tube b, upper room
  if (!slit) {
    d = std::min(d, plate_distance(p, 2, F, -X, X, -Y, Y, both));  // middle floor
  } else {  // the floor but x in [ax - 0.5, ax + 0.5], y < 0 (hole a is cut from all three)
    d = std::min({d, plate_distance(p, 2, F, -X, ax - 0.5, -Y, Y, at_a),
                  plate_distance(p, 2, F, ax + 0.5, X, -Y, Y, both),
                  plate_distance(p, 2, F, ax - 0.5, ax + 0.5, 0, Y, at_a)});
  }
  // The supporting walls in y = 0: lower room from x = -3 to tube a, upper from tube b to +3.
  d = std::min(d, plate_distance(p, 1, 0, 0, F, -X, ax - r, none));
  d = std::min(d, plate_distance(p, 1, 0, F, Z, bx + r, X, none));
  return d;
}

// Signed distance (negative inside) to the solid handle: a tube of radius kHouseHandle around
// the half circle (3 + 1.2 cos t, 1.2 sin t, 1), |t| <= pi/2, cut flat at x = 3 (the end
// wall's mid-plane, so that nothing of it shows inside the room).
inline double house_handle_sdf(const Point& p) {
  const double R = 1.2, u = p[0] - 3, v = p[1], w = p[2] - 1;
  const double tube =
      u >= 0 ? std::hypot(std::hypot(u, v) - R, w) : std::hypot(std::abs(v) - R, w);
  return std::max(tube - kHouseHandle, -u);
}

// The surface of the thickened house (genus 0), the house with the handle (genus 1) or the
// slit house (genus 1) at grid spacing h, outward oriented.
enum class House { Plain, Handle, Slit };
inline TriangleMesh make_house(House shape, double h) {
  const bool handle = shape == House::Handle;
  const double pad = kHouseWall + 3 * h;
  const Point dlo{-3 - pad, -2 - pad, -pad};
  const Point dhi{(handle ? 3 + 1.2 + kHouseHandle : 3.0) + pad, 2 + pad, 4 + pad};
  return solid_surface(dlo, dhi, h, [&](const Point& p) {
    const double s = house_distance(p, shape == House::Slit) - kHouseWall;
    return handle ? std::min(s, house_handle_sdf(p)) : s;
  });
}

}  // namespace htloops::knotty

