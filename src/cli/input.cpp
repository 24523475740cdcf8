#include "cli/input.hpp"

#include "cli/messages.hpp"

#include <iostream>

#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/read_mesh.hpp"

LoadedSurface repair_and_validate(htloops::TriangleMesh mesh, const std::string& name,
                                  const cli_options::RepairArgs& repair) {
  using namespace htloops;
  LoadedSurface loaded;
  ValidateOptions validate;
  if (repair.repair) {
    const RepairReport report = repair_mesh(mesh, repair.options(), name);
    std::string line;
    for (const auto& [what, n] : report.counts())
      if (n != 0) line += (line.empty() ? "" : ", ") + what + " " + std::to_string(n);
    // A warning, not progress: the mesh the loops refer to is not the file's (with -q it is
    // printed when the run succeeds).
    cli_messages::warning("repair: " + name + ": " + (line.empty() ? std::string("no changes") : line));
    if (report.holes_left_open > 0)
      validate.repair_hint = std::string("; --repair left ") + std::to_string(report.holes_left_open) +
                             " hole(s) open, the largest with " +
                             std::to_string(report.largest_hole_left_open) +
                             " edges (more than --max-hole-edges " +
                             std::to_string(repair.max_hole_edges) + ")";
    else if (report.lone_triangles_left > 0)
      validate.repair_hint = std::string("; --repair left ") +
                             std::to_string(report.lone_triangles_left) +
                             " lone triangle(s) open (--min-faces 2 drops them)";
    loaded.repair = report;
  } else {
    validate.repair_hint = "; --repair may fix this";
  }
  loaded.surface = validate_surface(std::move(mesh), name, validate);
  return loaded;
}

htloops::ScalarVolume read_volume_input(const std::string& path, const cli_options::VolumeArgs& a) {
  using namespace htloops;
  if (!a.iso) throw Error(ErrorKind::Usage, path + ": a volume input needs --iso VALUE");
  RawVolumeSpec raw;
  if (!a.raw_dims.empty()) {
    if (a.raw_dims.size() != 3 || a.raw_spacing.size() != 3 || a.raw_origin.size() != 3)
      throw Error(ErrorKind::Usage, "--dims, --spacing and --origin take three numbers each");
    for (int d = 0; d < 3; ++d) {
      raw.dims[d] = a.raw_dims[d];
      raw.spacing[d] = a.raw_spacing[d];
      raw.origin[d] = a.raw_origin[d];
    }
    if (a.raw_type.empty()) throw Error(ErrorKind::Usage, path + ": a .raw volume needs --type");
    raw.type = parse_voxel_type(a.raw_type);
    raw.big_endian = a.raw_endian == "big";
  }
  return read_volume(path, a.raw_dims.empty() ? nullptr : &raw);
}

LoadedSurface load_surface(const std::string& path, const cli_options::RepairArgs& repair,
                           const cli_options::VolumeArgs& volume, bool keep_volume) {
  using namespace htloops;
  if (!is_volume_path(path)) {
    if (volume.iso || !volume.raw_dims.empty())
      throw Error(ErrorKind::Usage, path + ": --iso and --dims need a volume input (.nrrd .nhdr "
                                           ".mha .mhd .nii .nii.gz .vtk .raw)");
    return repair_and_validate(read_mesh(path), path, repair);
  }
  ScalarVolume v = read_volume_input(path, volume);
  IsoOptions iso;
  iso.iso = *volume.iso;
  iso.inside_above = volume.inside == "above";
  TriangleMesh mesh = extract_iso_surface(v, iso, nullptr, nullptr);
  if (mesh.triangles.empty())
    throw Error(ErrorKind::Empty, path + ": no iso-surface at " + std::to_string(iso.iso) +
                                      " (every voxel is on the same side)");
  LoadedSurface loaded = repair_and_validate(std::move(mesh), path, repair);
  loaded.iso = iso;
  if (keep_volume) loaded.volume = std::move(v);
  return loaded;
}

nlohmann::json repair_json(const std::optional<htloops::RepairReport>& report,
                           const cli_options::RepairArgs& repair) {
  if (!report) return nullptr;
  nlohmann::json j = {{"weld_tolerance", repair.weld_tolerance},
                      {"max_hole_edges", repair.max_hole_edges},
                      {"min_faces", repair.min_faces},
                      {"changed", report->changed()}};
  for (const auto& [what, n] : report->counts()) j[what] = n;
  return j;
}
