#include "htloops/dls/linking_number.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/dls/cgal.hpp"

namespace htloops::dls {
namespace {

// A knot lies off the surface in exact arithmetic, but it is built from rounded Voronoi
// constructions: one that meets a loop (coordinates of very different magnitudes, say; found
// by the fuzzer with a vertex at 1e300) is the DLS engine's refusal, not a bug.
constexpr const char* kKnotMeetsLoop =
    "a core-graph knot meets a loop (its rounded Voronoi constructions reach the surface); "
    "use --engine linking or hantun";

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
      throw Error(ErrorKind::NotGraphRetractable, kKnotMeetsLoop);
    return Hit::Degenerate;
  }
  return sq == CGAL::POSITIVE ? Hit::Plus : Hit::Minus;
}

}  // namespace

std::int64_t linking_number_cone(const std::vector<Point>& a_in, const std::vector<Point>& b_in) {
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

struct KnotLinker::Impl {
  struct Seg {
    Bbox box;
    std::uint32_t knot, index;  // segment index..index+1 (cyclically) of knots[knot]
  };
  struct Node {
    Bbox box;
    std::uint32_t first, count;  // leaf: segs[first, first + count); inner: count = 0,
                                 // children first and first + 1
  };
  std::vector<std::vector<KPoint>> knots;
  std::vector<Seg> segs;
  std::vector<Node> nodes;

  static Bbox merge(const Bbox& a, const Bbox& b) {
    Bbox m;
    for (int k = 0; k < 3; ++k) {
      m.lo[k] = std::min(a.lo[k], b.lo[k]);
      m.hi[k] = std::max(a.hi[k], b.hi[k]);
    }
    return m;
  }

  // Median split on the longest axis of the boxes' centres; leaves of at most 4 segments.
  void build(std::uint32_t node, std::uint32_t first, std::uint32_t count) {
    Bbox box = segs[first].box, centres;
    for (int k = 0; k < 3; ++k) centres.lo[k] = centres.hi[k] = segs[first].box.lo[k] + segs[first].box.hi[k];
    for (std::uint32_t i = first; i < first + count; ++i) {
      box = merge(box, segs[i].box);
      for (int k = 0; k < 3; ++k) {
        const double c = segs[i].box.lo[k] + segs[i].box.hi[k];
        centres.lo[k] = std::min(centres.lo[k], c);
        centres.hi[k] = std::max(centres.hi[k], c);
      }
    }
    nodes[node].box = box;
    if (count <= 4) {
      nodes[node].first = first;
      nodes[node].count = count;
      return;
    }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (centres.hi[k] - centres.lo[k] > centres.hi[axis] - centres.lo[axis]) axis = k;
    const std::uint32_t half = count / 2;
    const auto begin = segs.begin() + first;
    std::nth_element(begin, begin + half, begin + count, [axis](const Seg& a, const Seg& b) {
      return a.box.lo[axis] + a.box.hi[axis] < b.box.lo[axis] + b.box.hi[axis];
    });
    const auto child = static_cast<std::uint32_t>(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    nodes[node].first = child;
    nodes[node].count = 0;
    build(child, first, half);
    build(child + 1, first + half, count - half);
  }

  void query(const Bbox& q, std::vector<std::uint32_t>& out) const {
    out.clear();
    if (nodes.empty()) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes[stack[--top]];
      if (!overlap(n.box, q)) continue;
      if (n.count > 0) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
          if (overlap(segs[i].box, q)) out.push_back(i);
      } else {
        stack[top++] = n.first;
        stack[top++] = n.first + 1;
      }
    }
  }
};

KnotLinker::KnotLinker(const std::vector<std::vector<Point>>& in) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  for (const auto& p : in) {
    m.knots.push_back(clean(p));
    const auto& k = m.knots.back();
    if (k.size() < 3) continue;  // bounds nothing: links nothing
    for (size_t j = 0; j < k.size(); ++j)
      m.segs.push_back({bbox_of(k[j], k[(j + 1) % k.size()], k[j]),
                        static_cast<std::uint32_t>(m.knots.size() - 1), static_cast<std::uint32_t>(j)});
  }
  if (m.segs.empty()) return;
  m.nodes.reserve(2 * m.segs.size() / 4 + 2);
  m.nodes.emplace_back();
  m.build(0, 0, static_cast<std::uint32_t>(m.segs.size()));  // depth about log2(n / 4) < 64
}

KnotLinker::~KnotLinker() = default;

std::size_t KnotLinker::knots() const { return impl_->knots.size(); }

std::vector<std::int64_t> KnotLinker::row(const std::vector<Point>& loop) const {
  const Impl& m = *impl_;
  std::vector<std::int64_t> lk(m.knots.size(), 0);
  const std::vector<KPoint> a = clean(loop);
  if (a.size() < 3) return lk;  // a polyline on a segment bounds nothing
  Box box;
  double c[3] = {0, 0, 0};
  for (const KPoint& p : a) {
    box.add({p.x(), p.y(), p.z()});
    for (int k = 0; k < 3; ++k) c[k] += p[k];
  }
  for (double& x : c) x /= static_cast<double>(a.size());
  const double size = std::max(box.diagonal(), 1e-300);
  std::mt19937_64 rng(0x5eed);
  std::uniform_real_distribution<double> unit(-0.5, 0.5);
  std::vector<std::uint32_t> near;
  const size_t na = a.size();
  for (int attempt = 0; attempt < 64; ++attempt) {
    // Near the loop, so that the cone is about as small as the loop; a larger offset after
    // each 16 degenerate apexes.
    const double r = size * 0.1 * static_cast<double>(1 << (attempt / 16));
    const KPoint apex(c[0] + r * unit(rng), c[1] + r * unit(rng), c[2] + r * unit(rng));
    std::fill(lk.begin(), lk.end(), 0);
    bool degenerate = false;
    for (size_t i = 0; i < na && !degenerate; ++i) {
      const KPoint& u = a[i];
      const KPoint& v = a[(i + 1) % na];
      m.query(bbox_of(apex, u, v), near);
      for (const std::uint32_t s : near) {
        const Impl::Seg& sg = m.segs[s];
        const auto& k = m.knots[sg.knot];
        const Hit h = crossing(apex, u, v, k[sg.index], k[(sg.index + 1) % k.size()]);
        if (h == Hit::Plus) ++lk[sg.knot];
        else if (h == Hit::Minus) --lk[sg.knot];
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

namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using SegTraits = CGAL::Arr_segment_traits_2<EK>;
using ArrTraits = CGAL::Arr_consolidated_curve_data_traits_2<SegTraits, Index>;
using Arrangement = CGAL::Arrangement_2<ArrTraits>;

// One projection along (-alpha, -beta, 1): (x, y, z) -> (x + alpha z, y + beta z), exact
// (lazy exact numbers). Fills m with the signed crossing sums (2 lk) and returns true, or
// returns false if the projection is not generic for a red-blue pair: a segment projects
// to a point, a vertex of one colour projects onto a segment of the other, or two
// segments of different colours overlap. Red-red and blue-blue contacts are harmless.
bool sweep(const std::vector<std::vector<KPoint>>& A, const std::vector<std::vector<KPoint>>& B,
           double alpha, double beta, std::vector<std::vector<std::int64_t>>& m) {
  struct Seg {
    const KPoint *p, *q;
    size_t poly;
    bool red;
  };
  std::vector<Seg> segs;
  std::vector<ArrTraits::Curve_2> curves;
  const EK::FT fa(alpha), fb(beta);
  auto project = [&](const KPoint& p) {
    return EK::Point_2(EK::FT(p.x()) + fa * EK::FT(p.z()), EK::FT(p.y()) + fb * EK::FT(p.z()));
  };
  for (int colour = 0; colour < 2; ++colour) {
    const auto& polys = colour == 0 ? A : B;
    for (size_t i = 0; i < polys.size(); ++i) {
      const auto& poly = polys[i];
      if (poly.size() < 3) continue;  // bounds nothing
      std::vector<EK::Point_2> pr;
      pr.reserve(poly.size());
      for (const KPoint& p : poly) pr.push_back(project(p));
      for (size_t k = 0; k < poly.size(); ++k) {
        const size_t k1 = (k + 1) % poly.size();
        if (pr[k] == pr[k1]) return false;  // parallel to the projection direction
        curves.emplace_back(SegTraits::Curve_2(pr[k], pr[k1]), static_cast<Index>(segs.size()));
        segs.push_back({&poly[k], &poly[k1], i, colour == 0});
      }
    }
  }
  Arrangement arr;
  CGAL::insert(arr, curves.begin(), curves.end());
  std::vector<std::pair<Index, int>> here;  // segment id, incident halfedges carrying it
  std::vector<std::vector<std::int64_t>> sum(A.size(), std::vector<std::int64_t>(B.size(), 0));
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    if (v->is_isolated()) continue;
    here.clear();
    bool red = false, blue = false;
    auto he = v->incident_halfedges();
    const auto first = he;
    do {
      bool edge_red = false, edge_blue = false;
      for (const Index id : he->curve().data()) {
        (segs[id].red ? edge_red : edge_blue) = true;
        auto it = std::find_if(here.begin(), here.end(), [&](const auto& x) { return x.first == id; });
        if (it == here.end()) here.push_back({id, 1});
        else ++it->second;
      }
      if (edge_red && edge_blue) return false;  // overlap
      red = red || edge_red;
      blue = blue || edge_blue;
    } while (++he != first);
    if (!red || !blue) continue;
    for (const auto& [id, n] : here)
      if (n != 2) return false;  // a vertex of one colour on the other colour
    for (const auto& [r, nr] : here) {
      if (!segs[r].red) continue;
      for (const auto& [b, nb] : here) {
        if (segs[b].red) continue;
        // Proper crossing in the projection: the sign of the crossing is the sign of the
        // tetrahedron (p_r, q_r, p_b, q_b), whatever the direction (the vertical offset times
        // the projected orientation).
        const CGAL::Orientation o = CGAL::orientation(*segs[r].p, *segs[r].q, *segs[b].p, *segs[b].q);
        if (o == CGAL::COPLANAR)
          throw Error(ErrorKind::NotGraphRetractable, kKnotMeetsLoop);
        sum[segs[r].poly][segs[b].poly] += o == CGAL::POSITIVE ? 1 : -1;
      }
    }
  }
  for (size_t i = 0; i < A.size(); ++i)
    for (size_t j = 0; j < B.size(); ++j) {
      if (sum[i][j] % 2 != 0)
        throw Error(ErrorKind::Internal, "linking number: odd crossing sum in a projection");
      m[i][j] = sum[i][j] / 2;
    }
  return true;
}

}  // namespace

std::vector<std::vector<std::int64_t>> linking_matrix(const std::vector<std::vector<Point>>& A,
                                                      const std::vector<std::vector<Point>>& B,
                                                      LinkingMethod method) {
  std::vector<std::vector<std::int64_t>> m(A.size(), std::vector<std::int64_t>(B.size(), 0));
  std::vector<std::vector<KPoint>> a, b;
  double sa = 0, sb = 0;
  for (const auto& p : A) {
    a.push_back(clean(p));
    sa += static_cast<double>(a.back().size());
  }
  for (const auto& p : B) {
    b.push_back(clean(p));
    sb += static_cast<double>(b.back().size());
  }
  if (method == LinkingMethod::Automatic) {
    // All pairs cost sa * sb (triangle, segment) bounding-box tests: 2-3 ns each when the
    // polylines are small next to their distance (random rings), 18 ns on cheese's knots,
    // which span the model (the cone's triangles then overlap most segments). The sweep
    // costs (s + t + x) log2(s + t + x) steps of CGAL's exact arrangement, 4-8 us each
    // (lazy-exact points). x is unknown beforehand; it is taken as s + t. The factor 400
    // is between the two break-evens (about 300 and 2000).
    const double n = sa + sb;
    method = sa * sb <= 400.0 * 2 * n * std::log2(n + 2) ? LinkingMethod::AllPairs
                                                         : LinkingMethod::Sweep;
  }
  if (method == LinkingMethod::Sweep) {
    std::mt19937_64 rng(0x11c0);
    std::uniform_int_distribution<int> slope(-1024, 1024);
    for (int attempt = 0; attempt < 16; ++attempt) {
      const double alpha = slope(rng) / 1024.0, beta = slope(rng) / 1024.0;
      if (sweep(a, b, alpha, beta, m)) return m;
    }
    // 16 degenerate directions in a row (cannot happen for generic input): all pairs.
  }
  for (size_t i = 0; i < A.size(); ++i)
    for (size_t j = 0; j < B.size(); ++j) m[i][j] = linking_number_cone(A[i], B[j]);
  return m;
}

bool linking_matrix_along(const std::vector<std::vector<Point>>& A,
                          const std::vector<std::vector<Point>>& B, double alpha, double beta,
                          std::vector<std::vector<std::int64_t>>& m) {
  std::vector<std::vector<KPoint>> a, b;
  for (const auto& p : A) a.push_back(clean(p));
  for (const auto& p : B) b.push_back(clean(p));
  m.assign(A.size(), std::vector<std::int64_t>(B.size(), 0));
  return sweep(a, b, alpha, beta, m);
}

std::int64_t linking_number(const std::vector<Point>& a, const std::vector<Point>& b) {
  return linking_matrix({a}, {b})[0][0];
}

}  // namespace htloops::dls
