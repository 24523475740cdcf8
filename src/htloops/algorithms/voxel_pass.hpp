// Topology simplification of an iso-surface in its volume: small handles and
// tunnels removed by flipping grid points, before surgery deals with what is left.
//
// Why: the iso-surface of any labelling of the grid is a closed, embedded manifold
// (grid/iso_surface.hpp), so a flip can never make the surface intersect itself; only the
// topology has to be checked. On segmentations most handles and tunnels are one or two
// voxels across, where surgery's caps (algorithms/simplify.hpp) are refused: the staircase
// surface turns too sharply around them for a disk just inside it.
//
// How: in rounds, the loops of the iso-surface (the engine of options.loops); for each
// eligible loop, shortest first, the grid points at the ends of its vertices' Kuhn edges on
// the removed side (inside for a handle, outside for a tunnel) flip together if that raises
// the Euler characteristic of the inside Kuhn subcomplex by exactly one (cutting a solid
// along a disk, or adding a 2-handle across a tunnel; computed exactly in the cubes around
// the points, grid/kuhn_labels.hpp) and none of them is next to a point flipped in this
// round. Then the iso-surface is extracted again: its components and total genus must be
// the round's start less one genus per flipped loop; if not, bisection finds the first
// flip that breaks it, which is rolled back (its points barred from later rounds), and the
// flips after it are checked again the same way (util/keep_passing.hpp, up to 8 rollbacks
// a round). Loops that are thicker than their own Kuhn edges (the flips would
// carve a groove, not a cut) change the Euler characteristic by something else and are left
// to surgery.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "htloops/algorithms/simplify.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

struct VoxelPassResult {
  ScalarVolume volume;  // the input's grid and header with the flipped values
  int rounds = 0;
  int cuts = 0, fills = 0;  // loops removed
  std::int64_t flipped_to_outside = 0, flipped_to_inside = 0;
  // The values flipped points get (kuhn::flip_value: a label map keeps its labels).
  double outside_value = 0, inside_value = 0;
  int refused = 0;  // loops of the last round whose flips did not raise the characteristic by one
  int rolled_back = 0;  // loops whose flips passed locally but not the check of the new surface
  std::vector<int> genus_before, genus_after;  // per component of the first and last iso-surfaces
  Surface surface;  // the last iso-surface, validated: what surgery goes on with
  double seconds = 0;
};

// Removes what `options` asks for (genus0, count, max_length, handles/tunnels, prefer) as far
// as single-layer flips can, within options.max_rounds and options.time_limit. Throws
// Error(Output) only when the voxel type has no value on a needed side of the iso-value.
VoxelPassResult voxel_pass(const ScalarVolume& volume, const IsoOptions& iso,
                           const SimplifyOptions& options, const std::string& name);

}  // namespace htloops
