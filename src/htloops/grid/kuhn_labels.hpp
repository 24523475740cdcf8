// Grid points as inside/outside labels of a volume's iso-surface and what flipping them
// does to its topology (grid/label_repair and grid/voxel_pass choose flips with these).
// The inside of the iso-surface retracts onto the Kuhn subcomplex spanned by the inside
// grid points (grid/iso_surface.hpp), so its Euler characteristic is a sum over grid cubes
// of a table lookup, and a flip changes only the cubes around the flipped points.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/scalar_volume.hpp"

namespace htloops::kuhn {

// For each set of inside corners of a grid cube (bit dx + 2 dy + 4 dz for corner
// (dx, dy, dz) of the cube whose lowest corner is b), the Euler characteristic of the Kuhn
// simplices whose lowest vertex is b and whose vertices are all inside. A Kuhn simplex is a
// chain of corners 0 = A0 < A1 < ... < Ak (as sets of axes), so each simplex of the grid is
// counted at exactly one cube; summed over cubes this is the Euler characteristic of the
// inside subcomplex.
const std::array<int, 256>& chi_table();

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
  bool differs_from(const Labels& other) const { return dims_ != other.dims_ || inside_ != other.inside_; }

 private:
  std::array<std::int64_t, 3> dims_;
  std::vector<std::uint8_t> inside_;
};

// The Euler characteristic of the inside Kuhn simplices with a vertex in `points`, summed
// at their lowest vertices (the cubes `bases` whose corners include a point).
int local_chi(const Labels& labels, const std::vector<std::int64_t>& bases,
              const std::array<int, 256>& table);

// The cubes (by lowest corner, inside the grid) that have a corner in `points`; `stamp`
// (one entry per grid point) marks them with `mark`, so each is listed once.
std::vector<std::int64_t> cubes_at(const Labels& labels, const std::vector<std::int64_t>& points,
                                   std::vector<int>& stamp, int mark);

// Whether a Kuhn neighbour of p (along +-(dx, dy, dz), d in {0, 1}^3 not 0) is on the other
// side; the padding is outside.
bool touches_other_side(const Labels& labels, std::int64_t p);

// `x` as the file stores it: clamped to the type's range, rounded for integer types.
double through_type(double x, VoxelType type);

bool is_inside(double x, const IsoOptions& iso);

// The value flipped points get on side `inside`: the volume's value farthest from the
// iso-value on that side (a label map's own labels), else the voxel type's value nearest
// to the iso-value on that side. Error(Output) `<context>: no <type> value lies ...` when
// the voxel type has none there.
double flip_value(const ScalarVolume& v, const IsoOptions& iso, bool inside, const std::string& context);

}  // namespace htloops::kuhn
