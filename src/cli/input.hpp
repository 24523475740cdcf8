// Reading a mesh for a subcommand: repair on request (--repair), then validation, with the
// repair's changes on stderr and a hint at --repair when it was not given and would help.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/options.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/api/repair_input.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/mesh/repair.hpp"
#include "htloops/mesh/surface.hpp"

struct LoadedSurface {
  htloops::Surface surface;
  htloops::RepairRecord repair;  // what --repair (or --repair-method voxel) did
  // A volume input and its rule, when load_surface was asked to keep them.
  std::optional<htloops::ScalarVolume> volume;
  htloops::IsoOptions iso;
};

// Repairs `mesh` (read from `name`) if `repair.repair`, printing one line of changes on
// stderr, and validates it. A problem repair could fix, met without --repair, says so.
LoadedSurface repair_and_validate(htloops::TriangleMesh mesh, const std::string& name,
                                  const cli_options::RepairArgs& repair);

// The volume `path` with the .raw options, if given (Error(Usage) without --iso).
htloops::ScalarVolume read_volume_input(const std::string& path, const cli_options::VolumeArgs& volume);

// read_mesh(path), or the iso-surface of the volume `path` (Error(Usage) for volume options
// with a mesh), then repair_and_validate(). With `keep_volume`, a volume input stays in the
// result (for simplify --write-volume).
LoadedSurface load_surface(const std::string& path, const cli_options::RepairArgs& repair,
                           const cli_options::VolumeArgs& volume = {}, bool keep_volume = false);

// The report's "repair" object: the options and every count, or the voxel repair's size
// and distances (null without --repair).
nlohmann::json repair_json(const LoadedSurface& loaded, const cli_options::RepairArgs& repair);
