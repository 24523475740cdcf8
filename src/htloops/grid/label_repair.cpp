#include "htloops/grid/label_repair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include "htloops/core/errors.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// For each set of inside corners of a grid cube (bit dx + 2 dy + 4 dz for corner
// (dx, dy, dz) of the cube whose lowest corner is b), the Euler characteristic of the Kuhn
// simplices whose lowest vertex is b and whose vertices are all inside. A Kuhn simplex is a
// chain of corners 0 = A0 < A1 < ... < Ak (as sets of axes), so each simplex of the grid is
// counted at exactly one cube; summed over cubes this is the Euler characteristic of the
// inside subcomplex.
std::array<int, 256> make_chi_table() {
  std::array<int, 256> table{};
  // Chains as (corner set, last corner, length), grown by any strict superset of the last.
  struct Chain {
    unsigned corners;
    unsigned last;
    int length;
  };
  std::vector<Chain> chains = {{1u, 0u, 1}}, all;
  while (!chains.empty()) {
    const Chain c = chains.back();
    chains.pop_back();
    all.push_back(c);
    for (unsigned next = 0; next < 8; ++next)
      if (next != c.last && (next & c.last) == c.last)
        chains.push_back({c.corners | (1u << next), next, c.length + 1});
  }
  for (unsigned mask = 0; mask < 256; ++mask)
    for (const Chain& c : all)
      if ((c.corners & ~mask) == 0) table[mask] += c.length % 2 == 1 ? 1 : -1;
  return table;
}

// Inside (1) or outside (0) per grid point; points beyond the grid are the padding, outside.
class Labels {
 public:
  Labels(const ScalarVolume& v, const IsoOptions& iso) : dims_(v.dims), inside_(v.values.size()) {
    for (size_t p = 0; p < v.values.size(); ++p)
      inside_[p] = static_cast<std::uint8_t>(iso.inside_above ? v.values[p] >= iso.iso
                                                               : v.values[p] < iso.iso);
  }
  bool in_grid(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < dims_[0] && j < dims_[1] && k < dims_[2];
  }
  std::int64_t id(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return i + dims_[0] * (j + dims_[1] * k);
  }
  bool inside(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return in_grid(i, j, k) && inside_[static_cast<size_t>(id(i, j, k))];
  }
  bool inside(std::int64_t p) const { return inside_[static_cast<size_t>(p)]; }
  void flip(std::int64_t p) {
    std::uint8_t& x = inside_[static_cast<size_t>(p)];
    x = static_cast<std::uint8_t>(1 - x);
  }
  std::array<std::int64_t, 3> point(std::int64_t p) const {
    return {p % dims_[0], (p / dims_[0]) % dims_[1], p / (dims_[0] * dims_[1])};
  }
  const std::array<std::int64_t, 3>& dims() const { return dims_; }
  size_t size() const { return inside_.size(); }

 private:
  std::array<std::int64_t, 3> dims_;
  std::vector<std::uint8_t> inside_;
};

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

// `x` as the file stores it: clamped to the type's range, rounded for integer types.
double through_type(double x, VoxelType type) {
  auto as = [x](auto tag) {
    using T = decltype(tag);
    const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
    const double hi = static_cast<double>(std::numeric_limits<T>::max());
    double y = std::clamp(x, lo, hi);
    // The largest 64-bit integers are not doubles (2^64 - 1 rounds up to 2^64, beyond the
    // type): the nearest double below it converts.
    if constexpr (std::is_integral_v<T>) y = std::round(std::min(y, std::nextafter(hi, 0.0)));
    return static_cast<double>(static_cast<T>(y));
  };
  switch (type) {
    case VoxelType::UInt8: return as(std::uint8_t{});
    case VoxelType::Int8: return as(std::int8_t{});
    case VoxelType::UInt16: return as(std::uint16_t{});
    case VoxelType::Int16: return as(std::int16_t{});
    case VoxelType::UInt32: return as(std::uint32_t{});
    case VoxelType::Int32: return as(std::int32_t{});
    case VoxelType::UInt64: return as(std::uint64_t{});
    case VoxelType::Int64: return as(std::int64_t{});
    case VoxelType::Float32: return as(float{});
    case VoxelType::Float64: return x;
  }
  return x;
}

bool is_inside(double x, const IsoOptions& iso) {
  return iso.inside_above ? x >= iso.iso : x < iso.iso;
}

// The value flipped points get on side `inside`: the volume's value farthest from the
// iso-value on that side (a label map's own labels), else the voxel type's value nearest
// to the iso-value on that side.
double flip_value(const ScalarVolume& v, const IsoOptions& iso, bool inside, const std::string& name) {
  const bool above = inside == iso.inside_above;  // the wanted side is value >= iso
  bool found = false;
  double best = 0;
  for (const double x : v.values)
    if (is_inside(x, iso) == inside && (!found || (above ? x > best : x < best))) {
      best = x;
      found = true;
    }
  if (!found) {
    const bool integer = v.file_type != VoxelType::Float32 && v.file_type != VoxelType::Float64;
    if (integer) {
      best = above ? std::ceil(iso.iso) : std::ceil(iso.iso) - 1;
    } else {
      // The float (of the file's precision) nearest to the iso-value on the wanted side.
      const double towards = above ? kInfinity : -kInfinity;
      if (v.file_type == VoxelType::Float32) {
        const auto f = static_cast<float>(iso.iso);
        best = static_cast<double>(f);
        if (above ? best < iso.iso : best >= iso.iso)
          best = static_cast<double>(std::nextafter(f, static_cast<float>(towards)));
      } else {
        best = above ? iso.iso : std::nextafter(iso.iso, towards);
      }
    }
  }
  best = through_type(best, v.file_type);
  if (is_inside(best, iso) != inside)
    throw Error(ErrorKind::Output, name + ": --write-volume: no " + voxel_type_name(v.file_type) +
                                       " value lies " + (inside ? "inside" : "outside") +
                                       " the iso-surface at " + std::to_string(iso.iso));
  return best;
}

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

// The Euler characteristic of the inside Kuhn simplices with a vertex in `points`, summed
// at their lowest vertices (the cubes `bases` whose corners include a point).
int local_chi(const Labels& labels, const std::vector<std::int64_t>& bases,
              const std::array<int, 256>& table) {
  int chi = 0;
  for (const std::int64_t b : bases) {
    const auto [i, j, k] = labels.point(b);
    unsigned mask = 0;
    for (int c = 0; c < 8; ++c)
      if (labels.inside(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))) mask |= 1u << c;
    chi += table[mask];
  }
  return chi;
}

// The cubes (by lowest corner, inside the grid) that have a corner in `points`.
std::vector<std::int64_t> cubes_at(const Labels& labels, const std::vector<std::int64_t>& points,
                                   std::vector<int>& stamp, int mark) {
  std::vector<std::int64_t> out;
  for (const std::int64_t p : points) {
    const auto [i, j, k] = labels.point(p);
    for (int c = 0; c < 8; ++c) {
      const std::int64_t a = i - (c & 1), b = j - ((c >> 1) & 1), d = k - ((c >> 2) & 1);
      if (!labels.in_grid(a, b, d)) continue;  // a cube based in the padding has an outside corner there
      const std::int64_t q = labels.id(a, b, d);
      if (stamp[static_cast<size_t>(q)] == mark) continue;
      stamp[static_cast<size_t>(q)] = mark;
      out.push_back(q);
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

// Whether a Kuhn neighbour of p (along +-(dx, dy, dz), d in {0, 1}^3 not 0) is on the other
// side; the padding is outside.
bool touches_other_side(const Labels& labels, std::int64_t p) {
  const auto [i, j, k] = labels.point(p);
  const bool side = labels.inside(p);
  for (int m = 1; m < 8; ++m)
    for (const int s : {1, -1}) {
      const std::int64_t di = s * (m & 1), dj = s * ((m >> 1) & 1), dk = s * ((m >> 2) & 1);
      if (labels.inside(i + di, j + dj, k + dk) != side) return true;
    }
  return false;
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
  static const std::array<int, 256> table = make_chi_table();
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
  for (size_t c = 0; c < caps.size(); ++c) (try_cap(c) ? pass.order : deferred).push_back(c);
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
  result.outside_value = flip_value(volume, iso, false, name);
  result.inside_value = flip_value(volume, iso, true, name);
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
    if (pass.flips[culprit].empty())
      throw Error(ErrorKind::Output,
                  name + ": --write-volume: the grid points along removal " + std::to_string(culprit) +
                      kind(culprit) + " do not make a clean slab, even grown by " +
                      std::to_string(options.max_layers) + " layer(s), nor does a single point near it" +
                      (skip[culprit] > 0 ? " other than those that changed the topology elsewhere" : ""));
    if (attempt + 1 >= options.max_retries)
      throw Error(ErrorKind::Output, name + ": --write-volume: the flipped volume's iso-surface " +
                                         mismatch + "; removal " + std::to_string(culprit) +
                                         kind(culprit) + " is the first whose flips change it otherwise");
    ++skip[culprit];
  }
}

}  // namespace htloops
