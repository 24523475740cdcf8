// Topology simplification of a volume's iso-surface (`htloops simplify VOLUME --iso T`,
// the facade's simplify_topology_iso, Python's simplify_iso): the voxel pass first
// (algorithms/voxel_pass.hpp), surgery on the iso-surface it leaves (algorithms/simplify.hpp), and, when
// asked, the label map whose iso-surface has the simplified topology (grid/label_repair.hpp).
// One sequence for every caller, so that the CLI and the APIs remove the same loops.
#pragma once

#include <optional>
#include <string>

#include "htloops/algorithms/simplify.hpp"
#include "htloops/algorithms/voxel_pass.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/grid/label_repair.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

struct IsoSimplifyOptions {
  // Flip grid points first (only with SimplifyMethod::Surgery; the volume method moves tets
  // of the surface's own volume complex).
  bool voxel_pass = true;
  // Also return the volume with the pass's flips and voxels flipped along surgery's caps.
  // A removal whose voxels cannot be made right is left out of it (LabelRepairResult::
  // dropped): the label map then keeps that handle or tunnel, the mesh does not.
  bool label_map = false;
};

struct IsoSimplifyResult {
  std::optional<VoxelPassResult> pass;  // when it ran; pass->surface is moved to `surface`
  Surface surface;          // what surgery started from: the pass's last iso-surface, or the input's
  SimplifyResult surgery;   // its removals, refusals and the simplified mesh
  std::optional<LabelRepairResult> label_map;  // when asked
  // Totals over the components: before the pass (or surgery), and after surgery.
  int genus_before() const;
  int genus_after() const;
  int removed() const;      // by the pass and by surgery
};

// `surface` is `volume`'s iso-surface under `iso`, validated (validate_surface). The pass's
// removals count against options.count, and options.time_limit is the whole run's
// (options.started: the pass's start unless set). Throws what simplify_topology and
// repair_labels throw (Error(Output) when the volume's own iso-surface does not have the
// genera of `surface`, or no value of its voxel type lies on a needed side).
IsoSimplifyResult simplify_iso(const ScalarVolume& volume, const IsoOptions& iso, Surface surface,
                               SimplifyOptions options, const IsoSimplifyOptions& what,
                               const std::string& name);

}  // namespace htloops
