// Exact predicates on a symbolically pushed-off copy of the surface (the linking engine).
//
// A pushed-off point is  base + eps * alpha + delta * beta  with two infinitesimals,
// 0 < delta << eps^k for every k as eps -> 0: "eps" moves a point tangentially into a face
// next to its vertex, "delta" lifts it off the surface to the outside. alpha and beta are
// exact polynomial expressions in the input coordinates (sums and cross products of edge
// vectors), never rounded: every predicate is the sign of a polynomial in (eps, delta),
// decided by its first nonzero coefficient in the order delta^0 eps^0, eps^1, ...,
// delta^1 eps^0, ..., evaluated first in interval arithmetic and, when an interval
// contains zero, again in exact arithmetic (CGAL's Mpzf). See docs/design.md, "The
// linking engine".
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops::linking {

// Which pushed-off point: described combinatorially by vertex ids of the component.
struct PushedPoint {
  enum Kind : std::uint8_t { Vertex, Face, Edge };
  Kind kind = Vertex;
  // Edge points: +1 where the exterior angle at the edge is below pi (the next face rises
  // to the outside), -1 above pi, 0 for coplanar faces.
  std::int8_t bend = 0;
  Index w = -1;  // the vertex this point is near (the point itself for Vertex)
  // Face: the face (w, p, q), counterclockwise seen from outside: alpha = (p-w) + (q-w),
  //       inside the face's angle at w; beta = (p-w) x (q-w), its outward normal.
  // Edge: on edge (w, p) between faces (w, q, p) and (w, p, r): alpha = p - w;
  //       beta = +-((q-w) + (r-w)) (bend +1 / -1) or (q-w) x (p-w) (bend 0): a direction
  //       into the exterior dihedral wedge with a positive part along both face normals.
  Index p = -1, q = -1, r = -1;
};

// A projection direction and the component's points; the predicates below are exact for
// the given doubles.
struct Projection {
  Point d{0, 0, 1};
  const std::vector<Point>* points = nullptr;
};

// Sign (+1, -1 or 0) of det(q - p, r - p, d) for input points: the orientation of the
// projected triangle.
int projected_orientation(const Projection& pr, Index p, Index q, Index r);

// Sign of det(b - a, c - a, e - a) (> 0: e on the side of the normal (b-a) x (c-a)).
int orientation3(const std::vector<Point>& points, Index a, Index b, Index c, Index e);

// The result of projecting two segments along d.
struct CrossingTest {
  bool degenerate = false;  // some orientation was zero at every order: pick another d
  bool crosses = false;     // the projections cross at one interior point of both
  bool first_above = false; // ... where the first segment lies further along d
};

// Segments [a1, a2] and [b1, b2] of pushed-off points.
CrossingTest cross_segments(const Projection& pr, const PushedPoint& a1, const PushedPoint& a2,
                            const PushedPoint& b1, const PushedPoint& b2);

// The same for segments of input vertices, with a cheaper filter.
CrossingTest cross_edges(const Projection& pr, Index a1, Index a2, Index b1, Index b2);

}  // namespace htloops::linking
