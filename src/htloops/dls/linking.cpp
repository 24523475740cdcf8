#include "htloops/dls/linking.hpp"

#include <algorithm>
#include <random>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/dls/cgal.hpp"

namespace htloops::dls {
namespace {

std::vector<KPoint> clean(const std::vector<Point>& in) {
  std::vector<KPoint> out;
  for (const Point& p : in) {
    const KPoint q(p[0], p[1], p[2]);
    if (out.empty() || out.back() != q) out.push_back(q);
  }
  while (out.size() > 1 && out.back() == out.front()) out.pop_back();
  return out;
}

struct Bbox {
  double lo[3], hi[3];
};

Bbox bbox_of(const KPoint& p, const KPoint& q, const KPoint& r) {
  Bbox b;
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = std::min({p[k], q[k], r[k]});
    b.hi[k] = std::max({p[k], q[k], r[k]});
  }
  return b;
}

bool overlap(const Bbox& a, const Bbox& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

enum class Hit { None, Plus, Minus, Degenerate };

// Does segment pq cross triangle abc (a is the apex, bc an edge of the polyline)?
Hit crossing(const KPoint& a, const KPoint& b, const KPoint& c, const KPoint& p,
             const KPoint& q) {
  const CGAL::Orientation sp = CGAL::orientation(a, b, c, p);
  const CGAL::Orientation sq = CGAL::orientation(a, b, c, q);
  if (sp == sq) {
    if (sp != CGAL::COPLANAR) return Hit::None;
    // Segment in the triangle's plane: degenerate only if it meets the triangle.
    return CGAL::do_intersect(KTriangle(a, b, c), KSegment(p, q)) ? Hit::Degenerate : Hit::None;
  }
  if (sp == CGAL::COPLANAR || sq == CGAL::COPLANAR) {
    // One end in the plane: it touches the triangle there or misses it.
    const KPoint& on = sp == CGAL::COPLANAR ? p : q;
    return CGAL::do_intersect(KTriangle(a, b, c), on) ? Hit::Degenerate : Hit::None;
  }
  const CGAL::Orientation o1 = CGAL::orientation(p, q, a, b);
  const CGAL::Orientation o2 = CGAL::orientation(p, q, b, c);
  const CGAL::Orientation o3 = CGAL::orientation(p, q, c, a);
  const bool any_pos = o1 == CGAL::POSITIVE || o2 == CGAL::POSITIVE || o3 == CGAL::POSITIVE;
  const bool any_neg = o1 == CGAL::NEGATIVE || o2 == CGAL::NEGATIVE || o3 == CGAL::NEGATIVE;
  if (any_pos && any_neg) return Hit::None;
  if (o1 == CGAL::COPLANAR || o2 == CGAL::COPLANAR || o3 == CGAL::COPLANAR) {
    // Through the boundary of the triangle. Through bc means b meets a.
    if (o2 == CGAL::COPLANAR && CGAL::do_intersect(KSegment(b, c), KSegment(p, q)))
      throw Error(ErrorKind::Internal, "linking number of two polylines that intersect");
    return Hit::Degenerate;
  }
  return sq == CGAL::POSITIVE ? Hit::Plus : Hit::Minus;
}

}  // namespace

std::int64_t linking_number(const std::vector<Point>& a_in, const std::vector<Point>& b_in) {
  const std::vector<KPoint> a = clean(a_in), b = clean(b_in);
  if (a.size() < 3 || b.size() < 3) return 0;  // a polyline on a segment bounds nothing
  Box box;
  for (const KPoint& p : a) box.add({p.x(), p.y(), p.z()});
  for (const KPoint& p : b) box.add({p.x(), p.y(), p.z()});
  const Point centre = box.centre();
  const double size = std::max(box.diagonal(), 1e-300);
  std::mt19937_64 rng(0x5eed);
  std::uniform_real_distribution<double> unit(-0.5, 0.5);
  const size_t na = a.size(), nb = b.size();
  std::vector<Bbox> seg_box(nb);
  for (size_t j = 0; j < nb; ++j) seg_box[j] = bbox_of(b[j], b[(j + 1) % nb], b[j]);
  for (int attempt = 0; attempt < 64; ++attempt) {
    // A generic apex: pseudo-random in the boxes' neighbourhood, deterministic.
    const KPoint apex(centre[0] + size * unit(rng), centre[1] + size * unit(rng),
                      centre[2] + size * unit(rng));
    std::int64_t lk = 0;
    bool degenerate = false;
    for (size_t i = 0; i < na && !degenerate; ++i) {
      const KPoint& u = a[i];
      const KPoint& v = a[(i + 1) % na];
      const Bbox tb = bbox_of(apex, u, v);
      for (size_t j = 0; j < nb; ++j) {
        if (!overlap(tb, seg_box[j])) continue;
        const Hit h = crossing(apex, u, v, b[j], b[(j + 1) % nb]);
        if (h == Hit::Plus) ++lk;
        else if (h == Hit::Minus) --lk;
        else if (h == Hit::Degenerate) {
          degenerate = true;
          break;
        }
      }
    }
    if (!degenerate) return lk;
  }
  throw Error(ErrorKind::Internal, "linking number: no generic apex found in 64 attempts");
}

}  // namespace htloops::dls
