#include "htloops/linking/symbolic.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <algorithm>
#include <memory>

namespace htloops::linking {
namespace {

using IA = CGAL::Interval_nt<false>;  // callers hold a CGAL::Protect_FPU_rounding<true>
using Exact = CGAL::Mpzf;

template <class NT>
using Vec = std::array<NT, 3>;

// A vector b + eps * a + delta * c; `has` says which of the three parts are present (an
// absent part is zero by construction, which saves most of the work).
// Each part carries a tag naming the exact vector it is (0: no name), so that a determinant
// with two equal or opposite parts (an edge point's tangent and the edge it lies on) is
// known to vanish without arithmetic: in intervals it would not come out as exactly zero.
template <class NT>
struct PolyVec {
  std::array<Vec<NT>, 3> part;
  std::array<std::uint64_t, 3> tag{0, 0, 0};
  std::uint8_t has = 0;  // bit s: part[s] present (0: constant, 1: eps, 2: delta)
};

std::uint64_t point_tag(Index v) { return (std::uint64_t{1} << 62) | static_cast<std::uint64_t>(v); }
// p - q and q - p: one line.
std::uint64_t difference_tag(Index p, Index q) {
  const auto a = static_cast<std::uint64_t>(std::min(p, q)), b = static_cast<std::uint64_t>(std::max(p, q));
  return (std::uint64_t{2} << 62) | (a << 31) | b;
}
std::uint64_t tag_of_difference(std::uint64_t a, std::uint64_t b) {
  if (a >> 62 == 1 && b >> 62 == 1 && a != b)
    return difference_tag(static_cast<Index>(a & 0x7fffffff), static_cast<Index>(b & 0x7fffffff));
  return 0;
}

template <class NT>
Vec<NT> coords(const Point& p) {
  return {NT(p[0]), NT(p[1]), NT(p[2])};
}
template <class NT>
Vec<NT> minus(const Vec<NT>& a, const Vec<NT>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class NT>
Vec<NT> plus(const Vec<NT>& a, const Vec<NT>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class NT>
Vec<NT> negated(const Vec<NT>& a) {
  return {-a[0], -a[1], -a[2]};
}
template <class NT>
Vec<NT> crossed(const Vec<NT>& a, const Vec<NT>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class NT>
NT det(const Vec<NT>& a, const Vec<NT>& b, const Vec<NT>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

template <class NT>
PolyVec<NT> realize(const PushedPoint& x, const std::vector<Point>& pts) {
  PolyVec<NT> v;
  const Vec<NT> w = coords<NT>(pts[x.w]);
  v.part[0] = w;
  v.tag[0] = point_tag(x.w);
  v.has = 1;
  if (x.kind == PushedPoint::Vertex) return v;
  const Vec<NT> dp = minus(coords<NT>(pts[x.p]), w);
  const Vec<NT> dq = minus(coords<NT>(pts[x.q]), w);
  if (x.kind == PushedPoint::Face) {
    v.part[1] = plus(dp, dq);
    v.part[2] = crossed(dp, dq);
  } else {
    const Vec<NT> dr = minus(coords<NT>(pts[x.r]), w);
    v.part[1] = dp;
    v.tag[1] = difference_tag(x.p, x.w);
    if (x.bend > 0)
      v.part[2] = plus(dq, dr);
    else if (x.bend < 0)
      v.part[2] = negated(plus(dq, dr));
    else
      v.part[2] = crossed(dq, dp);
  }
  v.has = 7;
  return v;
}

template <class NT>
PolyVec<NT> difference(const PolyVec<NT>& a, const PolyVec<NT>& b) {
  PolyVec<NT> out;
  out.has = a.has | b.has;
  for (int s = 0; s < 3; ++s) {
    const bool ha = a.has >> s & 1, hb = b.has >> s & 1;
    if (ha && hb) {
      out.part[s] = minus(a.part[s], b.part[s]);
      out.tag[s] = tag_of_difference(a.tag[s], b.tag[s]);
    } else if (ha) {
      out.part[s] = a.part[s];
      out.tag[s] = a.tag[s];
    } else if (hb) {
      out.part[s] = negated(b.part[s]);
      out.tag[s] = b.tag[s];
    }
  }
  return out;
}

template <class NT>
PolyVec<NT> constant(const Point& p) {
  PolyVec<NT> v;
  v.part[0] = coords<NT>(p);
  v.tag[0] = std::uint64_t{3} << 62;  // the projection direction
  v.has = 1;
  return v;
}

// The monomials eps^i delta^j of a determinant of three such vectors, in the order of
// their size as eps -> 0 and delta << eps^k: fewer deltas first, then fewer eps.
constexpr std::array<std::array<int, 2>, 10> kOrder{
    {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {0, 1}, {1, 1}, {2, 1}, {0, 2}, {1, 2}, {0, 3}}};

// The coefficient of eps^i delta^j in det(X, Y, Z); `any` is false when it is zero by
// construction (no choice of present parts has i eps parts and j delta parts).
template <class NT>
NT coefficient(const PolyVec<NT>& X, const PolyVec<NT>& Y, const PolyVec<NT>& Z, int i, int j,
               bool& any) {
  NT sum(0);
  any = false;
  for (int a = 0; a < 3; ++a) {
    if (!(X.has >> a & 1)) continue;
    for (int b = 0; b < 3; ++b) {
      if (!(Y.has >> b & 1)) continue;
      for (int c = 0; c < 3; ++c) {
        if (!(Z.has >> c & 1)) continue;
        const int ni = (a == 1) + (b == 1) + (c == 1), nj = (a == 2) + (b == 2) + (c == 2);
        if (ni != i || nj != j) continue;
        const std::uint64_t tx = X.tag[a], ty = Y.tag[b], tz = Z.tag[c];
        if ((tx && (tx == ty || tx == tz)) || (ty && ty == tz)) {
          any = true;  // a zero term: two parts on one line
          continue;
        }
        const NT t = det(X.part[a], Y.part[b], Z.part[c]);
        sum = any ? sum + t : t;
        any = true;
      }
    }
  }
  return sum;
}

constexpr int kUncertain = 2;

// Sign of det(X, Y, Z) in intervals from monomial `at` on; kUncertain (and `at` left at the
// monomial that could not be decided) when an interval contains zero but is not {0}.
int interval_sign(const PolyVec<IA>& X, const PolyVec<IA>& Y, const PolyVec<IA>& Z, int& at) {
  for (; at < static_cast<int>(kOrder.size()); ++at) {
    bool any = false;
    const IA v = coefficient(X, Y, Z, kOrder[at][0], kOrder[at][1], any);
    if (!any) continue;
    if (v.inf() > 0) return 1;
    if (v.sup() < 0) return -1;
    if (v.inf() == 0 && v.sup() == 0) continue;  // exactly zero
    return kUncertain;
  }
  return 0;
}

int exact_sign(const PolyVec<Exact>& X, const PolyVec<Exact>& Y, const PolyVec<Exact>& Z,
               int at) {
  for (; at < static_cast<int>(kOrder.size()); ++at) {
    bool any = false;
    const Exact v = coefficient(X, Y, Z, kOrder[at][0], kOrder[at][1], any);
    if (!any) continue;
    const int s = static_cast<int>(v.sign());
    if (s != 0) return s;
  }
  return 0;
}

// The five determinants of a crossing test: the four sides and the depth.
struct Segments {
  const PushedPoint *a1, *a2, *b1, *b2;
};

template <class NT>
struct Realized {
  PolyVec<NT> da, db, b1a1, b2a1, a1b1, a2b1, d;
};

template <class NT>
Realized<NT> realize_all(const Projection& pr, const Segments& s) {
  const auto& pts = *pr.points;
  const PolyVec<NT> a1 = realize<NT>(*s.a1, pts), a2 = realize<NT>(*s.a2, pts);
  const PolyVec<NT> b1 = realize<NT>(*s.b1, pts), b2 = realize<NT>(*s.b2, pts);
  Realized<NT> r;
  r.da = difference(a2, a1);
  r.db = difference(b2, b1);
  r.b1a1 = difference(b1, a1);
  r.b2a1 = difference(b2, a1);
  r.a1b1 = difference(a1, b1);
  r.a2b1 = difference(a2, b1);
  r.d = constant<NT>(pr.d);
  return r;
}

// Which determinant: 0..3 the sides, 4 the depth det(da, db, a1 - b1), 5 det(da, db, d).
template <class NT>
void operands(const Realized<NT>& r, int which, const PolyVec<NT>*& x, const PolyVec<NT>*& y,
              const PolyVec<NT>*& z) {
  switch (which) {
    case 0: x = &r.da, y = &r.b1a1, z = &r.d; break;
    case 1: x = &r.da, y = &r.b2a1, z = &r.d; break;
    case 2: x = &r.db, y = &r.a1b1, z = &r.d; break;
    case 3: x = &r.db, y = &r.a2b1, z = &r.d; break;
    case 4: x = &r.da, y = &r.db, z = &r.a1b1; break;
    default: x = &r.da, y = &r.db, z = &r.d; break;
  }
}

CrossingTest cross_generic(const Projection& pr, const Segments& s) {
  Realized<IA> ri;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    ri = realize_all<IA>(pr, s);
  }
  std::unique_ptr<Realized<Exact>> re;  // built on the first undecided interval
  auto sign_of = [&](int which) {
    const PolyVec<IA>*x, *y, *z;
    operands(ri, which, x, y, z);
    int at = 0;
    int si;
    {
      CGAL::Protect_FPU_rounding<true> upward;
      si = interval_sign(*x, *y, *z, at);
    }
    if (si != kUncertain) return si;
    // Exact arithmetic, in the default rounding mode again.
    if (!re) re = std::make_unique<Realized<Exact>>(realize_all<Exact>(pr, s));
    const PolyVec<Exact>*ex, *ey, *ez;
    operands(*re, which, ex, ey, ez);
    return exact_sign(*ex, *ey, *ez, at);
  };
  CrossingTest t;
  const int s0 = sign_of(0), s1 = sign_of(1);
  if (s0 == 0 || s1 == 0) return t.degenerate = true, t;
  if (s0 == s1) return t;
  const int s2 = sign_of(2), s3 = sign_of(3);
  if (s2 == 0 || s3 == 0) return t.degenerate = true, t;
  if (s2 == s3) return t;
  // A(s) - B(t) = lambda d at the crossing: lambda = det(da, db, a1 - b1) / det(da, db, d).
  const int depth = sign_of(4), parallel = sign_of(5);
  if (depth == 0 || parallel == 0) return t.degenerate = true, t;
  t.crosses = true;
  t.first_above = depth * parallel > 0;
  return t;
}

}  // namespace

int projected_orientation(const Projection& pr, Index p, Index q, Index r) {
  const auto& pts = *pr.points;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const Vec<IA> a = coords<IA>(pts[p]);
    const IA v = det(minus(coords<IA>(pts[q]), a), minus(coords<IA>(pts[r]), a), coords<IA>(pr.d));
    if (v.inf() > 0) return 1;
    if (v.sup() < 0) return -1;
    if (v.inf() == 0 && v.sup() == 0) return 0;
  }
  const Vec<Exact> a = coords<Exact>(pts[p]);
  return static_cast<int>(
      det(minus(coords<Exact>(pts[q]), a), minus(coords<Exact>(pts[r]), a), coords<Exact>(pr.d))
          .sign());
}

int orientation3(const std::vector<Point>& pts, Index a, Index b, Index c, Index e) {
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const Vec<IA> o = coords<IA>(pts[a]);
    const IA v = det(minus(coords<IA>(pts[b]), o), minus(coords<IA>(pts[c]), o),
                     minus(coords<IA>(pts[e]), o));
    if (v.inf() > 0) return 1;
    if (v.sup() < 0) return -1;
    if (v.inf() == 0 && v.sup() == 0) return 0;
  }
  const Vec<Exact> o = coords<Exact>(pts[a]);
  return static_cast<int>(det(minus(coords<Exact>(pts[b]), o), minus(coords<Exact>(pts[c]), o),
                              minus(coords<Exact>(pts[e]), o))
                              .sign());
}

CrossingTest cross_segments(const Projection& pr, const PushedPoint& a1, const PushedPoint& a2,
                            const PushedPoint& b1, const PushedPoint& b2) {
  return cross_generic(pr, Segments{&a1, &a2, &b1, &b2});
}

CrossingTest cross_edges(const Projection& pr, Index a1, Index a2, Index b1, Index b2) {
  CrossingTest t;
  const int s0 = projected_orientation(pr, a1, a2, b1), s1 = projected_orientation(pr, a1, a2, b2);
  if (s0 == 0 || s1 == 0) return t.degenerate = true, t;
  if (s0 == s1) return t;
  const int s2 = projected_orientation(pr, b1, b2, a1), s3 = projected_orientation(pr, b1, b2, a2);
  if (s2 == 0 || s3 == 0) return t.degenerate = true, t;
  if (s2 == s3) return t;
  PushedPoint p1, p2, q1, q2;
  p1.w = a1, p2.w = a2, q1.w = b1, q2.w = b2;
  return cross_generic(pr, Segments{&p1, &p2, &q1, &q2});
}

}  // namespace htloops::linking
