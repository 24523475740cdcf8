#include "htloops/api/repair_input.hpp"

#include <utility>

#include "htloops/util/number_text.hpp"

namespace htloops {

RepairedSurface repair_and_validate(TriangleMesh mesh, const std::string& name,
                                    const std::optional<RepairOptions>& repair, Interface who,
                                    const std::optional<VoxelRepairOptions>& voxel) {
  RepairedSurface out;
  ValidateOptions validate;
  if (voxel) {
    VoxelRepairReport report;
    mesh = voxel_repair(mesh, *voxel, name, &report);
    out.repair_line = "repair: " + name + ": by voxels of " + short_number_text(report.voxel_size) + ": " +
                      std::to_string(mesh.triangles.size()) + " triangles, the input's vertices within " +
                      short_number_text(report.max_distance) + " (mean " + short_number_text(report.mean_distance) +
                      ")";
    out.repair.voxel = report;
  } else if (repair) {
    const RepairReport report = repair_mesh(mesh, *repair, name);
    std::string line;
    for (const auto& [what, n] : report.counts())
      if (n != 0) line += (line.empty() ? "" : ", ") + what + " " + std::to_string(n);
    out.repair_line = "repair: " + name + ": " + (line.empty() ? std::string("no changes") : line);
    const std::string asked = spelled(who, "repair");
    if (report.holes_left_open > 0)
      validate.repair_hint = "; " + asked + " left " + std::to_string(report.holes_left_open) +
                             " hole(s) open, the largest with " +
                             std::to_string(report.largest_hole_left_open) + " edges (more than " +
                             spelled(who, "max_hole_edges", std::to_string(repair->max_hole_edges)) + ")";
    else if (report.lone_triangles_left > 0)
      validate.repair_hint = "; " + asked + " left " + std::to_string(report.lone_triangles_left) +
                             " lone triangle(s) open (" + spelled(who, "min_faces", "2") + " drops them)";
    out.repair.local = report;
  } else {
    validate.repair_hint = "; " + spelled(who, "repair") + " may fix this";
  }
  out.surface = validate_surface(std::move(mesh), name, validate);
  return out;
}

nlohmann::json repair_json(const RepairRecord& repair, const RepairOptions& options) {
  if (const std::optional<VoxelRepairReport>& v = repair.voxel)
    return {{"method", "voxel"},
            {"voxel_size", v->voxel_size},
            {"grid_points", v->dims},
            {"max_distance_to_input", v->max_distance},
            {"mean_distance_to_input", v->mean_distance},
            {"slivers_dropped", v->slivers_dropped},
            {"changed", true}};
  const std::optional<RepairReport>& report = repair.local;
  if (!report) return nullptr;
  nlohmann::json j = {{"weld_tolerance", options.weld_tolerance},
                      {"max_hole_edges", options.max_hole_edges},
                      {"min_faces", options.min_faces},
                      {"changed", report->changed()}};
  for (const auto& [what, n] : report->counts()) j[what] = n;
  return j;
}

}  // namespace htloops
