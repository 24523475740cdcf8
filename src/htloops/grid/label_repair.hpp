// A volume whose iso-surface has the topology of a simplified surface
// (`simplify VOLUME --iso T --write-volume OUT`): each removal's cap becomes grid points
// flipped across the iso-value, a cut handle's inside points along its cap to outside, a
// filled tunnel's outside points to inside, as few as the checks below allow.
//
// Why it works: the inside of the iso-surface retracts onto the Kuhn subcomplex spanned by
// the inside grid points (iso_surface.hpp), and every Kuhn edge that crosses a cap has an
// end point whose voxel (the unit cube around it, in index space) meets the cap. Flipping
// every point of the cut side whose voxel meets the cap therefore leaves no edge of that
// side across it. Whether the digital slab is a clean disk is checked, not assumed: the
// Euler characteristic of the inside subcomplex (computed in the cap's box, so exactly
// what the flips change) must rise by one per cap, else the voxel is grown by one layer
// and the cap tried again, and then single points near the cap (one voxel can carry two
// handles, or none while its neighbour carries the cap's); at the end the iso-surface is
// extracted again and must have the expected genera. A volume that fails either check is
// never returned.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/scalar_volume.hpp"

namespace htloops {

// One removal: its cap's triangles in world coordinates, and which way its points flip.
struct LabelCap {
  bool cut = true;  // a handle: inside points become outside; else a tunnel: outside -> inside
  const std::vector<std::array<Point, 3>>* triangles = nullptr;
  Index component = 0;  // whose genus it lowers: an index into genus_before
};

struct LabelRepairOptions {
  // How many times a cap's voxels may grow by one layer (a half-width of 0.5, 1.5, ... in
  // index space) before the repair gives up.
  int max_layers = 3;
  // How many times the flips are redone after the check of the new iso-surface fails, each
  // time with another clean choice for the first removal whose flips made it fail.
  int max_retries = 8;
  // A cap it cannot make right is dropped (listed in LabelRepairResult::dropped, the volume
  // keeps that handle or tunnel) instead of failing the whole repair.
  bool drop_failing = false;
};

struct LabelCapResult {
  std::int64_t flipped = 0;  // grid points this cap flipped (none flipped twice)
  int layers = 0;            // how many layers its voxels grew by
  // When its voxels never gave a clean slab: one grid point within 1.5 voxels of the cap
  // that lowers the genus by one was flipped instead (a point can carry two handles, or a
  // thin cap pass between grid points beside the one that does).
  bool nearby_point = false;
};

struct LabelRepairResult {
  ScalarVolume volume;  // the input's grid and header, the flipped values
  // The values written into flipped points: the lowest outside value of the volume for
  // points cut out and the highest inside value for points filled in (0 and 1 on a 0/1
  // label map at 0.5; swapped with inside below); if the volume has no value on that side,
  // the value of the voxel type nearest to the iso-value on it.
  double outside_value = 0, inside_value = 0;
  std::int64_t flipped_to_outside = 0, flipped_to_inside = 0;
  std::vector<LabelCapResult> caps;  // parallel to the caps given
  std::vector<int> genus;            // of the new iso-surface, per component (its order)
  // With drop_failing: the caps not carried (into `caps`), and why the first was not.
  std::vector<size_t> dropped;
  std::string dropped_reason;
  std::string genus_text;            // internal: the last mismatch, for the message
};

// Flips the points of `volume` along `caps` so that its iso-surface under `iso`, whose
// components have the genera `genus_before`, has those less one per cap of the component
// (compared in any order). When the new iso-surface's genera differ, prefixes of the caps
// find the first cap whose flips break them, and the flips are redone with its next clean
// choice (up to max_retries times). Values are rounded to the volume's file_type as
// written. Throws Error(Output) `<name>: --write-volume: <what>` (one line) when a cap has
// no clean choice left, when no value of the voxel type lies on the needed side of the
// iso-value, or when the genera still differ after max_retries (naming the first cap).
LabelRepairResult repair_labels(const ScalarVolume& volume, const IsoOptions& iso,
                                const std::vector<LabelCap>& caps,
                                const std::vector<int>& genus_before, const std::string& name,
                                const LabelRepairOptions& options = {});

}  // namespace htloops
