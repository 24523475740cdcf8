// `htloops repair MESH -o OUT`: repair a mesh and write it, checked as every
// subcommand checks its input.
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/input.hpp"
#include "cli/messages.hpp"
#include "cli/options.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/io/write_mesh.hpp"
#include "htloops/report/report.hpp"

namespace {

struct RepairCommandArgs {
  std::string mesh, output, json;
  bool quiet = false;
  cli_options::RepairArgs repair;
};

int run_repair(const RepairCommandArgs& a) {
  cli_messages::set_quiet(a.quiet);
  using namespace htloops;
  const std::string ext = extension_of(a.output);
  if (ext != "ply" && ext != "off" && ext != "obj" && ext != "stl")
    throw Error(ErrorKind::Output, a.output + ": unknown mesh format (use .ply .off .obj .stl)");
  check_output_paths({{"MESH", a.mesh}}, {{"-o", a.output}, {"--json", a.json}});
  const LoadedSurface loaded = load_surface(a.mesh, a.repair);
  const Surface& surface = loaded.surface;
  for (const std::string& w : surface.warnings) cli_messages::warning(w);
  write_file_atomically(a.output, encode_mesh(surface.mesh, ext));
  int genus = 0;
  for (const SurfaceComponent& c : surface.components) genus += c.genus;
  if (!a.json.empty()) {
    nlohmann::json report;
    report["tool"] = tool_json();
    report["input"] = {{"path", a.mesh}};
    report["output"] = {{"path", a.output},
                        {"vertices", surface.mesh.vertices.size()},
                        {"triangles", surface.mesh.triangles.size()},
                        {"components", surface.components.size()},
                        {"genus", genus}};
    report["repair"] = repair_json(loaded, a.repair);
    write_file_atomically(a.json, report.dump(1) + "\n");
  }
  std::cout << a.output << ": " << surface.mesh.vertices.size() << " vertices, "
            << surface.mesh.triangles.size() << " triangles, " << surface.components.size()
            << " component(s), genus " << genus << '\n';
  return 0;
}

}  // namespace

Command add_repair_command(CLI::App& app) {
  auto args = std::make_shared<RepairCommandArgs>();
  CLI::App* sub = app.add_subcommand(
      "repair",
      "repair a mesh: weld coincident vertices, drop duplicate, repeated-vertex and zero-area "
      "faces and internal walls, pair the faces of edges on more than two faces into bodies, "
      "orient, split non-manifold vertices, fill small holes, drop small components; the "
      "result is checked as every subcommand checks its input");
  sub->add_option("MESH", args->mesh, "triangle mesh: .off .obj .ply .stl")->required();
  cli_options::add(sub, "output", args->output)->required();
  cli_options::add(sub, "json", args->json);
  cli_options::add_quiet_flag(sub, args->quiet);
  cli_options::add_repair_options(sub, args->repair, /*always=*/true);
  return {sub, [args] { return run_repair(*args); }};
}
