#include "htloops/grid/label_repair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include "htloops/core/errors.hpp"
#include "htloops/grid/kuhn_labels.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {
namespace {

using namespace kuhn;

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// World to index space: the inverse of world = origin + direction * (index .* spacing).
class ToIndex {
 public:
  explicit ToIndex(const ScalarVolume& v) : origin_(v.origin) {
    std::array<double, 9> m{};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[3 * r + c] = v.direction[3 * r + c] * v.spacing[c];
    const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                       m[2] * (m[3] * m[7] - m[4] * m[6]);
    if (!(std::abs(det) > 0))
      throw Error(ErrorKind::Output, "--write-volume: the volume's direction times spacing is singular");
    inverse_ = {(m[4] * m[8] - m[5] * m[7]) / det, (m[2] * m[7] - m[1] * m[8]) / det,
                (m[1] * m[5] - m[2] * m[4]) / det, (m[5] * m[6] - m[3] * m[8]) / det,
                (m[0] * m[8] - m[2] * m[6]) / det, (m[2] * m[3] - m[0] * m[5]) / det,
                (m[3] * m[7] - m[4] * m[6]) / det, (m[1] * m[6] - m[0] * m[7]) / det,
                (m[0] * m[4] - m[1] * m[3]) / det};
  }
  Point operator()(const Point& w) const {
    const Point d = {w[0] - origin_[0], w[1] - origin_[1], w[2] - origin_[2]};
    Point out{};
    for (int r = 0; r < 3; ++r)
      out[r] = inverse_[3 * r] * d[0] + inverse_[3 * r + 1] * d[1] + inverse_[3 * r + 2] * d[2];
    return out;
  }

 private:
  Point origin_;
  std::array<double, 9> inverse_{};
};

// The cap's grid points on side `from_inside` whose cube of half-width `h` around them (in
// index space) meets one of the triangles; each once (stamp marks them).
std::vector<std::int64_t> points_along(const std::vector<std::array<Point, 3>>& triangles,
                                       const ToIndex& to_index, const Labels& labels,
                                       bool from_inside, double h, std::vector<int>& stamp,
                                       int mark) {
  std::vector<std::int64_t> out;
  const auto& dims = labels.dims();
  for (const auto& tri : triangles) {
    std::array<Point, 3> q;
    for (int c = 0; c < 3; ++c) q[c] = to_index(tri[c]);
    const Kernel::Triangle_3 t(Kernel::Point_3(q[0][0], q[0][1], q[0][2]),
                               Kernel::Point_3(q[1][0], q[1][1], q[1][2]),
                               Kernel::Point_3(q[2][0], q[2][1], q[2][2]));
    if (t.is_degenerate()) continue;
    std::array<std::int64_t, 3> lo{}, hi{};
    for (int d = 0; d < 3; ++d) {
      const double a = std::min({q[0][d], q[1][d], q[2][d]}) - h;
      const double b = std::max({q[0][d], q[1][d], q[2][d]}) + h;
      lo[d] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil(a)));
      hi[d] = std::min<std::int64_t>(dims[d] - 1, static_cast<std::int64_t>(std::floor(b)));
    }
    for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
          const std::int64_t p = labels.id(i, j, k);
          if (stamp[static_cast<size_t>(p)] == mark || labels.inside(p) != from_inside) continue;
          const auto x = static_cast<double>(i), y = static_cast<double>(j), z = static_cast<double>(k);
          if (!CGAL::do_intersect(t, CGAL::Bbox_3(x - h, y - h, z - h, x + h, y + h, z + h))) continue;
          stamp[static_cast<size_t>(p)] = mark;
          out.push_back(p);
        }
  }
  return out;
}

// How far from a cap (half-width of the cube, in index space) a single point may be flipped
// instead of the cap's own voxels.
constexpr double kNearby = 1.5;

// Squared distance in index space from grid point p to the nearest cap triangle.
double distance_to(const std::array<std::int64_t, 3>& p, const std::vector<std::array<Point, 3>>& triangles,
                   const ToIndex& to_index) {
  const Kernel::Point_3 q(static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2]));
  double best = kInfinity;
  for (const auto& tri : triangles) {
    std::array<Kernel::Point_3, 3> c;
    for (int k = 0; k < 3; ++k) {
      const Point x = to_index(tri[k]);
      c[k] = Kernel::Point_3(x[0], x[1], x[2]);
    }
    const Kernel::Triangle_3 t(c[0], c[1], c[2]);
    if (!t.is_degenerate()) best = std::min(best, CGAL::to_double(CGAL::squared_distance(q, t)));
  }
  return best;
}

std::string genus_text(std::vector<int> g) {
  std::sort(g.begin(), g.end());
  int total = 0;
  for (const int x : g) total += x;
  return std::to_string(g.size()) + " component(s) of total genus " + std::to_string(total);
}


// The caps' flips, one cap after the other on the labels the caps before it left: for cap
// c its skip[c]-th clean choice (its voxels grown by 0, 1, ... layers, then single points
// near it). A cap without one waits until the others are done and is tried once more.
struct Pass {
  std::vector<std::vector<std::int64_t>> flips;  // per cap
  std::vector<LabelCapResult> caps;
  std::vector<size_t> order;  // the order the caps were flipped in
};

Pass flip_caps(const Labels& start, const ToIndex& to_index, const std::vector<LabelCap>& caps,
               const std::vector<int>& skip, const LabelRepairOptions& options) {
  const std::array<int, 256>& table = chi_table();
  Labels labels = start;
  std::vector<int> point_stamp(labels.size(), -1), cube_stamp(labels.size(), -1);
  int mark = 0;
  Pass pass;
  pass.flips.resize(caps.size());
  pass.caps.resize(caps.size());
  // Flips `points` if that raises the inside's Euler characteristic by exactly one (cutting
  // along a disk or filling across one; anything else leaks, severs or encloses), and it is
  // the wanted choice; else leaves the labels as they were.
  auto try_flip = [&](const std::vector<std::int64_t>& points, int& valid, int wanted) {
    ++mark;
    const std::vector<std::int64_t> cubes = cubes_at(labels, points, cube_stamp, mark);
    const int before = local_chi(labels, cubes, table);
    for (const std::int64_t p : points) labels.flip(p);
    if (local_chi(labels, cubes, table) - before == 1 && valid++ == wanted) return true;
    for (const std::int64_t p : points) labels.flip(p);
    return false;
  };
  auto try_cap = [&](size_t c) {
    const LabelCap& cap = caps[c];
    int valid = 0;
    for (int layer = 0; layer <= options.max_layers; ++layer) {
      ++mark;
      std::vector<std::int64_t> points =
          points_along(*cap.triangles, to_index, labels, cap.cut, 0.5 + layer, point_stamp, mark);
      if (points.empty() || !try_flip(points, valid, skip[c])) continue;
      pass.caps[c] = {static_cast<std::int64_t>(points.size()), layer, false};
      pass.flips[c] = std::move(points);
      return true;
    }
    // A single grid point can carry two handles (its inside neighbours in three pieces) or
    // none of the cap's while its neighbour does: then one point near the cap, nearest
    // first, with a neighbour on the other side (so no cavity nor new component).
    ++mark;
    const std::vector<std::int64_t> near =
        points_along(*cap.triangles, to_index, labels, cap.cut, kNearby, point_stamp, mark);
    std::vector<std::pair<double, std::int64_t>> by_distance;
    for (const std::int64_t p : near)
      by_distance.push_back({distance_to(labels.point(p), *cap.triangles, to_index), p});
    std::sort(by_distance.begin(), by_distance.end());
    for (const auto& [unused, p] : by_distance) {
      if (!touches_other_side(labels, p) || !try_flip({p}, valid, skip[c])) continue;
      pass.caps[c] = {1, options.max_layers, true};
      pass.flips[c] = {p};
      return true;
    }
    return false;
  };
  // A cap without a clean choice even then flips nothing: the flips of caps beside it may
  // have cut its handle too (one voxel can carry two), which the check of the whole
  // iso-surface tells; if they did not, that check names it.
  std::vector<size_t> deferred;
  for (size_t c = 0; c < caps.size(); ++c)
    if (skip[c] >= 0) (try_cap(c) ? pass.order : deferred).push_back(c);  // < 0: dropped
  for (const size_t c : deferred) {
    if (!try_cap(c)) pass.caps[c] = {0, options.max_layers, false};
    pass.order.push_back(c);
  }
  return pass;
}

}  // namespace

LabelRepairResult repair_labels(const ScalarVolume& volume, const IsoOptions& iso,
                                const std::vector<LabelCap>& caps,
                                const std::vector<int>& genus_before, const std::string& name,
                                const LabelRepairOptions& options) {
  LabelRepairResult result;
  result.outside_value = flip_value(volume, iso, false, name + ": --write-volume");
  result.inside_value = flip_value(volume, iso, true, name + ": --write-volume");
  const Labels start(volume, iso);
  const ToIndex to_index(volume);
  auto kind = [&](size_t c) {
    return std::string(" (a ") + (caps[c].cut ? "cut handle" : "filled tunnel") + ")";
  };
  // The volume with the flips of the first `k` caps of `pass`, as written, and whether its
  // iso-surface has the genera of the input less those caps' removals.
  auto check = [&](const Pass& pass, size_t k, ScalarVolume& out, std::vector<int>& genus) {
    out = volume;
    std::vector<int> want = genus_before;
    for (size_t n = 0; n < k; ++n) {
      const size_t c = pass.order[n];
      --want.at(static_cast<size_t>(caps[c].component));
      for (const std::int64_t p : pass.flips[c])
        out.values[static_cast<size_t>(p)] = caps[c].cut ? result.outside_value : result.inside_value;
    }
    for (double& x : out.values) x = through_type(x, volume.file_type);
    const TriangleMesh mesh = extract_iso_surface(out, iso);
    genus.clear();
    if (!mesh.triangles.empty())
      for (const SurfaceComponent& sc : validate_surface(mesh, name + " (flipped volume)").components)
        genus.push_back(sc.genus);
    std::vector<int> got = genus;
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    if (got != want && k == pass.order.size())
      result.genus_text = std::string("has ") + genus_text(got) + ", the simplified surface " + genus_text(want);
    return got == want;
  };
  std::vector<int> skip(caps.size(), 0);
  for (int attempt = 0;; ++attempt) {
    const Pass pass = flip_caps(start, to_index, caps, skip, options);
    ScalarVolume out;
    std::vector<int> genus;
    if (check(pass, pass.order.size(), out, genus)) {
      result.volume = std::move(out);
      result.genus = std::move(genus);
      result.caps = pass.caps;
      for (size_t c = 0; c < caps.size(); ++c)
        (caps[c].cut ? result.flipped_to_outside : result.flipped_to_inside) += pass.caps[c].flipped;
      return result;
    }
    const std::string mismatch = result.genus_text;
    // The first cap whose flips break it: prefixes of the pass's order, the empty one
    // (the input) right.
    if (!check(pass, 0, out, genus))
      throw Error(ErrorKind::Output, name + ": --write-volume: the volume's own iso-surface does not "
                                            "have the genera of the surface simplified");
    size_t good = 0, bad = pass.order.size();
    while (bad - good > 1) {
      const size_t mid = (good + bad) / 2;
      (check(pass, mid, out, genus) ? good : bad) = mid;
    }
    const size_t culprit = pass.order[bad - 1];
    // Fails, or with drop_failing leaves the cap out and goes on with the others.
    auto give_up = [&](const std::string& why) {
      if (!options.drop_failing) throw Error(ErrorKind::Output, name + ": --write-volume: " + why);
      skip[culprit] = -1;
      result.dropped.push_back(culprit);
      if (result.dropped_reason.empty()) result.dropped_reason = why;
    };
    if (pass.flips[culprit].empty())
      give_up("the grid points along removal " + std::to_string(culprit) + kind(culprit) +
              " do not make a clean slab, even grown by " + std::to_string(options.max_layers) +
              " layer(s), nor does a single point near it" +
              (skip[culprit] > 0 ? " other than those that changed the topology elsewhere" : ""));
    else if (attempt + 1 >= options.max_retries)
      give_up("the flipped volume's iso-surface " + mismatch + "; removal " + std::to_string(culprit) +
              kind(culprit) + " is the first whose flips change it otherwise");
    else
      ++skip[culprit];
  }
}

}  // namespace htloops
