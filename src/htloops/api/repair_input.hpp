// A mesh as every entry point takes it (the CLI's subcommands, the Python functions):
// repaired on request, then validated. A problem that repair could fix, met without it,
// says so, and one that repair left, says how to get further, in the words of the
// interface that asked ("--repair may fix this", "repair=True may fix this").
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "htloops/api/option_table.hpp"
#include "htloops/grid/voxel_repair.hpp"
#include "htloops/mesh/repair.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

// What repair did: face by face, by voxels, or nothing (false).
struct RepairRecord {
  std::optional<RepairReport> local;
  std::optional<VoxelRepairReport> voxel;
  explicit operator bool() const { return local || voxel; }
};

struct RepairedSurface {
  Surface surface;
  RepairRecord repair;
  // "repair: NAME: welded_vertices 3, ..." or "repair: NAME: no changes": what the caller
  // shows as a warning (the loops refer to the repaired mesh, not the file's).
  std::string repair_line;
};

// Repairs `mesh` (named `name` in messages) with `repair` if given (face by face), or by
// voxels with `voxel` (grid/voxel_repair: a new surface near the input), and validates it.
RepairedSurface repair_and_validate(TriangleMesh mesh, const std::string& name,
                                    const std::optional<RepairOptions>& repair, Interface who,
                                    const std::optional<VoxelRepairOptions>& voxel = std::nullopt);

// A report's "repair" object: the options and every count, or the voxel repair's size and
// distances (null without a repair).
nlohmann::json repair_json(const RepairRecord& repair, const RepairOptions& options);

}  // namespace htloops
