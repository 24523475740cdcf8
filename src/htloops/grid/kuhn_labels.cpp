#include "htloops/grid/kuhn_labels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "htloops/core/errors.hpp"

namespace htloops::kuhn {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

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

}  // namespace

const std::array<int, 256>& chi_table() {
  static const std::array<int, 256> table = make_chi_table();
  return table;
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
double flip_value(const ScalarVolume& v, const IsoOptions& iso, bool inside, const std::string& context) {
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
    throw Error(ErrorKind::Output, context + ": no " + voxel_type_name(v.file_type) +
                                       " value lies " + (inside ? "inside" : "outside") +
                                       " the iso-surface at " + std::to_string(iso.iso));
  return best;
}

}  // namespace htloops::kuhn
