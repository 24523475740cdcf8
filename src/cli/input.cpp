#include "cli/input.hpp"

#include <iostream>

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
    std::cerr << "htloops: repair: " << name << ": " << (line.empty() ? "no changes" : line) << '\n';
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

LoadedSurface load_surface(const std::string& path, const cli_options::RepairArgs& repair) {
  return repair_and_validate(htloops::read_mesh(path), path, repair);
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
