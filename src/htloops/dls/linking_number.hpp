// Exact signed linking numbers of two disjoint closed polylines (section 7 of the DLS
// paper, "Computing and characterizing handle and tunnel loops", Dey, Li, Sun 2008).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops::dls {

// lk(a, b) for closed polylines a and b (the last point joins the first; a repeated first
// point at the end and consecutive repeated points are ignored): linking_matrix({a}, {b})
// below. Throws Error(Internal) if b meets a.
std::int64_t linking_number(const std::vector<Point>& a, const std::vector<Point>& b);

// The cone method for one pair: the signed number of crossings of b's segments with the
// cone from a generic apex over a; every test an exact orient3d sign (CGAL's filtered
// predicates) on the given doubles, an apex for which b touches an edge of the cone or the
// apex replaced by another one. O(|a| |b|) tests with a bounding-box filter. Sign: +1 when
// b crosses the cone triangle (apex, a_i, a_i+1) from its negative to its positive side
// (the sweep has the same convention).
std::int64_t linking_number_cone(const std::vector<Point>& a, const std::vector<Point>& b);

enum class LinkingMethod {
  Automatic,  // AllPairs when |A| |B| is small next to (|A| + |B|) log, else Sweep
  AllPairs,   // linking_number_cone for every pair: O(|A| |B|) in total segments
  Sweep,      // section 7: one sweep of all segments projected to a plane
};

// lk(A_i, B_j) for all i, j. Sweep: every segment of A and B projected along a generic
// rational direction (exact lazy-exact coordinates), CGAL's sweep-line arrangement of
// the projected segments (O((s + t + x) log(s + t + x)) for s + t segments and x
// crossings, the bound of the paper's section 7, for all pairs at once), and at each
// proper crossing of an A segment pq with a B segment rs the sign of orient3d(p, q, r, s)
// (the crossing's sign, exactly; lk = half the signed sum over all crossings). A direction
// under which a vertex of one side projects onto a segment of the other, or segments of
// the two sides overlap, is replaced (16 tries, then AllPairs). Throws Error(Internal) if
// some A_i meets some B_j.
std::vector<std::vector<std::int64_t>> linking_matrix(
    const std::vector<std::vector<Point>>& A, const std::vector<std::vector<Point>>& B,
    LinkingMethod method = LinkingMethod::Automatic);

// One sweep along (-alpha, -beta, 1), as linking_matrix's Sweep does for each direction it
// tries: false (and m unspecified) if the direction is not generic for A against B.
bool linking_matrix_along(const std::vector<std::vector<Point>>& A,
                          const std::vector<std::vector<Point>>& B, double alpha, double beta,
                          std::vector<std::vector<std::int64_t>>& m);

// Many loops against one fixed set of closed polylines (the knots): lk(loop, K_j) for all
// j, with linking_number_cone's convention (the cone over the loop), by the cone from an
// apex near the loop: its centroid moved by a pseudo-random offset of a tenth of the
// loop's size (another one when a knot touches a cone edge). Every knot segment is in a
// bounding-volume hierarchy of their boxes, built once, and each cone triangle is tested
// exactly (filtered orient3d on the input doubles) only against the segments whose boxes
// meet its box. For a small loop the cone is small, so the cost is a few tree queries
// instead of |loop| x |knots| box tests, and the orientation tests see no far apex (with
// the apex drawn in the box of loop and knots, cheese's knots through far circumcentres
// made the filters fail and fall back to exact arithmetic). Throws Error(Internal) if the
// loop meets a knot.
class KnotLinker {
 public:
  explicit KnotLinker(const std::vector<std::vector<Point>>& knots);
  ~KnotLinker();
  KnotLinker(const KnotLinker&) = delete;
  KnotLinker& operator=(const KnotLinker&) = delete;
  std::vector<std::int64_t> row(const std::vector<Point>& loop) const;
  std::size_t knots() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace htloops::dls
