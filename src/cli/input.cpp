#include "cli/input.hpp"

#include "cli/messages.hpp"

#include <iostream>

#include "htloops/api/repair_input.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/read_mesh.hpp"

LoadedSurface repair_and_validate(htloops::TriangleMesh mesh, const std::string& name,
                                  const cli_options::RepairArgs& repair) {
  using namespace htloops;
  std::optional<RepairOptions> options;
  std::optional<VoxelRepairOptions> voxel;
  if (repair.method == "voxel") voxel = VoxelRepairOptions{repair.voxel_size};
  else if (repair.repair) options = repair.options();
  RepairedSurface r = htloops::repair_and_validate(std::move(mesh), name, options, Interface::Cli, voxel);
  // A warning, not progress: the mesh the loops refer to is not the file's (with -q it is
  // printed when the run succeeds).
  if (r.repair) cli_messages::warning(r.repair_line);
  LoadedSurface loaded;
  loaded.surface = std::move(r.surface);
  loaded.repair = r.repair;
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

nlohmann::json repair_json(const LoadedSurface& loaded, const cli_options::RepairArgs& repair) {
  return htloops::repair_json(loaded.repair, repair.options());
}
