// Repair by voxels, for what cannot be mended face by face (self-intersections, overlapping
// bodies, soups of loose triangles): the input's triangles become a narrow-band signed
// distance field (OpenVDB's mesh to level set, whose sign the outside decides by flood fill,
// so overlapping bodies give their union and loose open triangles enclose nothing), and the
// zero level of that field is this library's own iso-surface (grid/iso_surface: closed,
// manifold and embedded by construction). The result is near the input only at the voxel
// size: the report says how near.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "htloops/core/types.hpp"

namespace htloops {

struct VoxelRepairOptions {
  // Edge of a voxel, > 0; empty: the bounding-box diagonal / 256.
  std::optional<double> voxel_size;
};

struct VoxelRepairReport {
  double voxel_size = 0;
  std::array<std::int64_t, 3> dims{0, 0, 0};  // grid points of the dense field
  // The one-sided Hausdorff distance from the input's vertices to the repaired surface, and
  // the mean of those distances.
  double max_distance = 0, mean_distance = 0;
  // Components of the zero level thinner than half a voxel (2 volume / area), dropped: what
  // an open flat patch on a grid plane becomes.
  Index slivers_dropped = 0;
};

// Whether this build has it (OpenVDB found when it was configured).
bool voxel_repair_available();

// The repaired surface of `soup` (any triangles: open, non-manifold, self-intersecting).
// Error(Usage) without OpenVDB or for a voxel size <= 0; Error(Empty), naming `name`, when
// the triangles enclose no solid at that voxel size (open, or thinner than a voxel);
// Error(Malformed) for a grid of more than 2^31 points (a voxel size too small).
TriangleMesh voxel_repair(const TriangleMesh& soup, const VoxelRepairOptions& options, const std::string& name,
                          VoxelRepairReport* report = nullptr);

}  // namespace htloops
