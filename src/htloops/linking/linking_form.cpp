#include "htloops/linking/linking_form.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/linking/symbolic.hpp"
#include "htloops/util/parallel_for.hpp"

namespace htloops::linking {
namespace {

// Directions tried in turn; a direction is replaced only when some projection is
// degenerate at every order of the perturbation (it lies in the plane of a face, say).
constexpr std::array<Point, 8> kDirections{{{0.3826834323650898, 0.5720614028176843, 0.7253743710122876},
                                            {-0.6234898018587335, 0.4338837391175581, 0.6510321638291124},
                                            {0.8090169943749475, -0.2628655560595668, 0.5257311121191336},
                                            {0.1305261922200516, 0.9238795325112867, -0.3598950365349881},
                                            {-0.4539904997395468, -0.5877852522924731, 0.6691306063588582},
                                            {0.7071067811865476, 0.3090169943749474, -0.6358474369214610},
                                            {0.2588190451025208, -0.8660254037844386, -0.4275550934302820},
                                            {-0.9510565162951535, 0.1564344650402309, 0.2664047508712930}}};

// One vertex's corners (face, x, y): the face is (w, x, y), counterclockwise from outside.
struct Corner {
  Index face, x, y;
};

class Pushoff {
 public:
  Pushoff(const ComponentMesh& m, const std::vector<char>& needed) : m_(m) {
    const Index nv = m.num_vertices();
    begin_.assign(nv + 1, 0);
    std::vector<Index> degree(nv, 0);
    for (const Triangle& t : m.triangles)
      for (int k = 0; k < 3; ++k)
        if (needed[t[k]]) ++degree[t[k]];
    for (Index v = 0; v < nv; ++v) begin_[v + 1] = begin_[v] + degree[v];
    rot_.resize(begin_[nv]);
    std::vector<Index> fill(begin_.begin(), begin_.end() - 1);
    for (Index f = 0; f < static_cast<Index>(m.triangles.size()); ++f) {
      const Triangle& t = m.triangles[f];
      for (int k = 0; k < 3; ++k)
        if (needed[t[k]]) rot_[fill[t[k]]++] = {f, t[(k + 1) % 3], t[(k + 2) % 3]};
    }
    // Counterclockwise order: the next corner's x is this corner's y.
    for (Index v = 0; v < nv; ++v) {
      const Index b = begin_[v], n = begin_[v + 1] - b;
      for (Index i = 0; i + 1 < n; ++i) {
        const Index want = rot_[b + i].y;
        for (Index j = i + 1; j < n; ++j)
          if (rot_[b + j].x == want) {
            std::swap(rot_[b + i + 1], rot_[b + j]);
            break;
          }
        if (rot_[b + i + 1].x != want)
          throw Error(ErrorKind::Internal, "linking: the star of a vertex is not a disk");
      }
    }
  }

  Index degree(Index w) const { return begin_[w + 1] - begin_[w]; }
  const Corner& corner(Index w, Index k) const { return rot_[begin_[w] + k]; }
  // Position in w's rotation of the corner whose x is `x` (the face with directed edge w->x).
  Index position_of_x(Index w, Index x) const {
    for (Index k = 0; k < degree(w); ++k)
      if (corner(w, k).x == x) return k;
    throw Error(ErrorKind::Internal, "linking: edge missing from a vertex star");
  }

  PushedPoint face_point(Index w, Index k) const {
    const Corner& c = corner(w, k);
    PushedPoint p;
    p.kind = PushedPoint::Face;
    p.w = w;
    p.p = c.x;
    p.q = c.y;
    return p;
  }
  // Between positions k and k + 1: on edge (w, y_k).
  PushedPoint edge_point(Index w, Index k) const {
    const Corner& a = corner(w, k);
    const Corner& b = corner(w, (k + 1) % degree(w));
    PushedPoint p;
    p.kind = PushedPoint::Edge;
    p.w = w;
    p.p = a.y;
    p.q = a.x;
    p.r = b.y;
    p.bend = static_cast<std::int8_t>(orientation3(m_.points, w, a.x, a.y, b.y));
    return p;
  }
  // The pushed path at w from the face at position k counterclockwise to the face at
  // position 0 (the point w is pushed to): face, edge, face, ... points.
  void walk(Index w, Index k, std::vector<PushedPoint>& out) const {
    out.clear();
    out.push_back(face_point(w, k));
    for (Index j = k; j != 0;) {
      out.push_back(edge_point(w, j));
      j = (j + 1) % degree(w);
      out.push_back(face_point(w, j));
    }
  }

 private:
  const ComponentMesh& m_;
  std::vector<Index> begin_;
  std::vector<Corner> rot_;
};

// The nonzero entries of X and X_M as pairs of union edges (ua, ub), each pair listed once
// per crossing: V = C^T X C is then summed per pair of cycles, mod 2 (so the work is the
// crossings that exist and the cycles through their edges, not the pairs of cycles).
struct Accumulator {
  std::vector<std::pair<Index, Index>> x, x_surface;
  std::int64_t far_tests = 0, far_crossings = 0, near_tests = 0;
  bool degenerate = false;
};

class FormBuilder {
 public:
  FormBuilder(const ComponentMesh& m, const std::vector<std::vector<Index>>& cycles, int threads)
      : m_(m), cycles_(cycles), threads_(std::max(1, threads)) {
    n_ = static_cast<int>(cycles.size());
    unit_of_edge_.assign(m.num_edges(), -1);
    for (int i = 0; i < n_; ++i)
      for (Index e : cycles[i]) {
        if (e < 0 || e >= m.num_edges()) throw Error(ErrorKind::Internal, "linking: bad edge id");
        if (unit_of_edge_[e] < 0) {
          unit_of_edge_[e] = static_cast<Index>(units_.size());
          units_.push_back(e);
        }
      }
    const size_t nu = units_.size();
    c_.assign(nu, {});
    for (int i = 0; i < n_; ++i)
      for (Index e : cycles[i]) {  // i increases: each list stays sorted
        Z2Vec& c = c_[unit_of_edge_[e]];
        if (!c.empty() && c.back() == i)
          c.pop_back();
        else
          c.push_back(i);
      }
    // Edges whose class vector is zero (listed an even number of times everywhere) take no
    // part; the others, per vertex.
    std::vector<char> needed(m.num_vertices(), 0);
    vbegin_.assign(m.num_vertices() + 1, 0);
    for (size_t u = 0; u < nu; ++u) {
      if (!nonzero(u)) continue;
      for (Index v : m.edges[units_[u]]) {
        needed[v] = 1;
        ++vbegin_[v + 1];
      }
    }
    for (Index v = 0; v < m.num_vertices(); ++v) vbegin_[v + 1] += vbegin_[v];
    vunits_.resize(vbegin_.back());
    std::vector<Index> fill(vbegin_.begin(), vbegin_.end() - 1);
    for (size_t u = 0; u < nu; ++u)
      if (nonzero(u))
        for (Index v : m.edges[units_[u]]) vunits_[fill[v]++] = static_cast<Index>(u);
    for (Index v = 0; v < m.num_vertices(); ++v)
      if (needed[v]) vertices_.push_back(v);
    pushoff_ = std::make_unique<Pushoff>(m, needed);
  }

  LinkingForm run() {
    LinkingForm out;
    out.size = n_;
    out.union_edges = static_cast<std::int64_t>(units_.size());
    for (const Point& d : kDirections) {
      ++out.directions_tried;
      Projection pr;
      pr.d = d;
      pr.points = &m_.points;
      std::vector<Accumulator> acc(threads_);
      run_threads([&](int t) { near_field(pr, t, acc[t]); });
      bool degenerate = false;
      for (auto& a : acc) degenerate |= a.degenerate;
      if (!degenerate) {
        const Grid grid = build_grid(pr);
        run_threads([&](int t) { far_field(pr, grid, t, acc[t]); });
      }
      for (auto& a : acc) degenerate |= a.degenerate;
      if (degenerate) continue;
      std::vector<std::pair<Index, Index>> x, x_surface;
      for (auto& a : acc) {
        x.insert(x.end(), a.x.begin(), a.x.end());
        x_surface.insert(x_surface.end(), a.x_surface.begin(), a.x_surface.end());
        out.far_tests += a.far_tests;
        out.far_crossings += a.far_crossings;
        out.near_tests += a.near_tests;
      }
      out.V = cycle_form(x);
      out.omega = cycle_form(x_surface);
      out.direction = d;
      return out;
    }
    throw Error(ErrorKind::Internal, "linking: every projection direction tried was degenerate");
  }

 private:
  bool nonzero(size_t u) const { return !c_[u].empty(); }

  // C^T X C: entry (i, j) is the parity of the pairs (ua, ub) with cycle i through ua and
  // cycle j through ub; as sorted rows, whatever order the pairs came in.
  std::vector<Z2Vec> cycle_form(std::vector<std::pair<Index, Index>>& pairs) const {
    std::vector<std::uint64_t> entries;
    for (const auto& [ua, ub] : pairs)
      for (std::int32_t i : c_[ua])
        for (std::int32_t j : c_[ub])
          entries.push_back(static_cast<std::uint64_t>(i) << 32 | static_cast<std::uint32_t>(j));
    std::vector<std::pair<Index, Index>>().swap(pairs);
    std::sort(entries.begin(), entries.end());
    std::vector<Z2Vec> rows(n_);
    for (size_t k = 0; k < entries.size();) {
      size_t l = k;
      while (l < entries.size() && entries[l] == entries[k]) ++l;
      if ((l - k) % 2) rows[entries[k] >> 32].push_back(static_cast<std::int32_t>(entries[k] & 0xffffffffu));
      k = l;
    }
    return rows;
  }

  // f(k) for k in [0, threads): job k takes the k-th of every `threads` items and its own
  // accumulator, so the sums do not depend on which thread ran which job.
  template <class F>
  void run_threads(F&& f) {
    parallel_for(threads_, static_cast<size_t>(threads_),
                 [&](size_t job, int) { f(static_cast<int>(job)); });
  }

  // Position in w's rotation (w an end of e = (a, b), a < b) of the face holding the
  // directed edge a -> b: at a its corner has x = b; at b that face's corner has y = a, the
  // one before the corner whose x is a.
  Index face_position(Index e, Index w) const {
    const Index a = m_.edges[e][0], b = m_.edges[e][1];
    if (w == a) return pushoff_->position_of_x(a, b);
    const Index deg = pushoff_->degree(b);
    return (pushoff_->position_of_x(b, a) + deg - 1) % deg;
  }
  // The turn of p(e) at its end w, to w's point.
  void path_near(Index e, Index w, std::vector<PushedPoint>& pts) const {
    pushoff_->walk(w, face_position(e, w), pts);
  }
  // The middle segment of p(e): in the face holding a -> b, from near a to near b.
  std::array<PushedPoint, 2> middle(Index e) const {
    const Index a = m_.edges[e][0], b = m_.edges[e][1];
    return {pushoff_->face_point(a, face_position(e, a)), pushoff_->face_point(b, face_position(e, b))};
  }

  // Crossings (mod 2) where edge ea (as it is, on the surface) passes above the polyline
  // `path` and, if given, the segment `mid`.
  int crossings_above(const Projection& pr, Index ea, const std::vector<PushedPoint>& path,
                      const std::array<PushedPoint, 2>* mid, Accumulator& acc) const {
    PushedPoint a1, a2;
    a1.w = m_.edges[ea][0];
    a2.w = m_.edges[ea][1];
    int parity = 0;
    auto test = [&](const PushedPoint& p, const PushedPoint& q) {
      ++acc.near_tests;
      const CrossingTest t = cross_segments(pr, a1, a2, p, q);
      if (t.degenerate) acc.degenerate = true;
      if (t.crosses && t.first_above) parity ^= 1;
    };
    for (size_t k = 0; k + 1 < path.size(); ++k) test(path[k], path[k + 1]);
    if (mid) test((*mid)[0], (*mid)[1]);
    return parity;
  }

  // The same against the whole pushed path of eb near both of its ends and in the middle.
  int crossings_with_path(const Projection& pr, Index ea, Index eb, Accumulator& acc) const {
    std::vector<PushedPoint> pts;
    const std::array<PushedPoint, 2> mid = middle(eb);
    int parity = crossings_above(pr, ea, {}, &mid, acc);
    for (Index w : m_.edges[eb]) {
      path_near(eb, w, pts);
      parity ^= crossings_above(pr, ea, pts, nullptr, acc);
    }
    return parity;
  }

  void near_field(const Projection& pr, int t, Accumulator& acc) const {
    std::vector<PushedPoint> turn;
    for (size_t i = t; i < vertices_.size(); i += threads_) {
      const Index w = vertices_[i];
      for (Index kb = vbegin_[w]; kb < vbegin_[w + 1]; ++kb) {
        const Index ub = vunits_[kb];
        const Index eb = units_[ub];
        // p(eb) near w: its turn, the middle, and the position the turn starts from.
        path_near(eb, w, turn);
        const std::array<PushedPoint, 2> mid = middle(eb);
        const Index k = face_position(eb, w);
        for (Index ka = vbegin_[w]; ka < vbegin_[w + 1]; ++ka) {
          const Index ua = vunits_[ka];
          const Index ea = units_[ua];
          // The middle of p(eb) once per pair: at the shared vertex, or at the lower end of
          // an edge paired with itself.
          const bool with_middle = ea != eb || w == m_.edges[eb][0];
          if (crossings_above(pr, ea, turn, with_middle ? &mid : nullptr, acc))
            acc.x.push_back({ua, ub});
          if (acc.degenerate) return;
          // On the surface: p(eb)'s turn at w crosses the edges (w, y_j) from its face's
          // position to the end of the rotation.
          const Index other = m_.edges[ea][0] == w ? m_.edges[ea][1] : m_.edges[ea][0];
          if (k == 0) continue;
          for (Index j = k; j < pushoff_->degree(w); ++j)
            if (pushoff_->corner(w, j).y == other) {
              acc.x_surface.push_back({ua, ub});
              break;
            }
        }
      }
    }
  }

  struct Box {
    double x0, y0, x1, y1;
  };
  // The union edges projected to a plane (for bucketing only: the tests are exact), in a
  // uniform grid of about their own size, as CSR.
  struct Grid {
    std::vector<Index> live;  // union edges taking part
    std::vector<Box> box;
    double X0 = 0, Y0 = 0, cell = 1;
    long nx = 1, ny = 1;
    std::vector<Index> count, items;
    long cx(double x) const { return std::clamp(static_cast<long>((x - X0) / cell), 0L, nx - 1); }
    long cy(double y) const { return std::clamp(static_cast<long>((y - Y0) / cell), 0L, ny - 1); }
  };
  Grid build_grid(const Projection& pr) const {
    Grid g;
    Point e1 = cross(pr.d, std::abs(pr.d[0]) < 0.9 ? Point{1, 0, 0} : Point{0, 1, 0});
    e1 = scale(e1, 1 / norm(e1));
    const Point e2 = cross(pr.d, e1);
    for (size_t u = 0; u < units_.size(); ++u)
      if (nonzero(u)) g.live.push_back(static_cast<Index>(u));
    if (g.live.size() < 2) return g;
    g.box.resize(g.live.size());
    double X0 = kInf, Y0 = kInf, X1 = -kInf, Y1 = -kInf, sum = 0;
    for (size_t i = 0; i < g.live.size(); ++i) {
      const Edge& ed = m_.edges[units_[g.live[i]]];
      const Point& p = m_.points[ed[0]];
      const Point& q = m_.points[ed[1]];
      const double px = dot(p, e1), py = dot(p, e2), qx = dot(q, e1), qy = dot(q, e2);
      Box& b = g.box[i];
      b = {std::min(px, qx), std::min(py, qy), std::max(px, qx), std::max(py, qy)};
      X0 = std::min(X0, b.x0), Y0 = std::min(Y0, b.y0);
      X1 = std::max(X1, b.x1), Y1 = std::max(Y1, b.y1);
      sum += std::max(b.x1 - b.x0, b.y1 - b.y0);
    }
    g.X0 = X0, g.Y0 = Y0;
    g.cell = std::max({sum / static_cast<double>(g.live.size()) * 2, (X1 - X0) / 4096,
                       (Y1 - Y0) / 4096, 1e-300});
    g.nx = std::max(1L, static_cast<long>((X1 - X0) / g.cell) + 1);
    g.ny = std::max(1L, static_cast<long>((Y1 - Y0) / g.cell) + 1);
    g.count.assign(static_cast<size_t>(g.nx * g.ny) + 1, 0);
    for (const Box& b : g.box)
      for (long j = g.cy(b.y0); j <= g.cy(b.y1); ++j)
        for (long i = g.cx(b.x0); i <= g.cx(b.x1); ++i) ++g.count[j * g.nx + i + 1];
    for (size_t k = 1; k < g.count.size(); ++k) g.count[k] += g.count[k - 1];
    g.items.resize(g.count.back());
    std::vector<Index> fill(g.count.begin(), g.count.end() - 1);
    for (size_t n = 0; n < g.box.size(); ++n)
      for (long j = g.cy(g.box[n].y0); j <= g.cy(g.box[n].y1); ++j)
        for (long i = g.cx(g.box[n].x0); i <= g.cx(g.box[n].x1); ++i)
          g.items[fill[j * g.nx + i]++] = static_cast<Index>(n);
    return g;
  }

  void far_field(const Projection& pr, const Grid& g, int t, Accumulator& acc) const {
    if (g.live.size() < 2) return;
    const auto& box = g.box;
    const auto& live = g.live;
    const auto& count = g.count;
    const auto& items = g.items;
    const long nx = g.nx, ny = g.ny;
    auto cx = [&](double x) { return g.cx(x); };
    auto cy = [&](double y) { return g.cy(y); };
    for (long j = t; j < ny; j += threads_)
      for (long i = 0; i < nx; ++i) {
        const long c = j * nx + i;
        for (Index s = count[c]; s < count[c + 1]; ++s)
          for (Index r = s + 1; r < count[c + 1]; ++r) {
            const Index p = items[s], q = items[r];
            const Box &bp = box[p], &bq = box[q];
            if (bp.x0 > bq.x1 || bq.x0 > bp.x1 || bp.y0 > bq.y1 || bq.y0 > bp.y1) continue;
            // Each pair once: in the cell of the lower corner of the boxes' overlap.
            if (cx(std::max(bp.x0, bq.x0)) != i || cy(std::max(bp.y0, bq.y0)) != j) continue;
            const Index up = live[p], uq = live[q];
            const Edge& a = m_.edges[units_[up]];
            const Edge& b = m_.edges[units_[uq]];
            if (a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1]) continue;
            ++acc.far_tests;
            const CrossingTest ct = cross_edges(pr, a[0], a[1], b[0], b[1]);
            if (!ct.degenerate) {
              if (!ct.crosses) continue;
              ++acc.far_crossings;
              if (ct.first_above)
                acc.x.push_back({up, uq});
              else
                acc.x.push_back({uq, up});
              continue;
            }
            // A projection through a vertex of the other edge: the pushed paths decide
            // (both ways: each edge against the other's push-off, turns included).
            if (crossings_with_path(pr, units_[up], units_[uq], acc)) acc.x.push_back({up, uq});
            if (crossings_with_path(pr, units_[uq], units_[up], acc)) acc.x.push_back({uq, up});
            if (acc.degenerate) return;
          }
      }
  }

  static constexpr double kInf = 1e300;
  const ComponentMesh& m_;
  const std::vector<std::vector<Index>>& cycles_;
  int threads_;
  int n_ = 0;
  std::vector<Index> unit_of_edge_, units_;  // edge -> union id, union id -> edge
  std::vector<Z2Vec> c_;                     // per union edge: which cycles hold it
  std::vector<Index> vbegin_, vunits_;       // per vertex: its union edges
  std::vector<Index> vertices_;              // vertices with a union edge
  std::unique_ptr<Pushoff> pushoff_;
};

}  // namespace

LinkingForm compute_linking_form(const ComponentMesh& mesh,
                                 const std::vector<std::vector<Index>>& cycles, int threads) {
  FormBuilder builder(mesh, cycles, threads);
  return builder.run();
}

}  // namespace htloops::linking
