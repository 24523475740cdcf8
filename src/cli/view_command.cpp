// `htloops view`: one self-contained HTML file to turn the mesh and its loops in a browser.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "cli/input.hpp"
#include "cli/messages.hpp"
#include "cli/options.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/render/viewer_html.hpp"
#include "htloops/report/report.hpp"

namespace {

struct ViewArgs {
  std::string mesh, report, output, title;
  bool quiet = false;
  cli_options::RepairArgs repair;
  cli_options::VolumeArgs volume;
};

int run_view(const ViewArgs& a) {
  cli_messages::set_quiet(a.quiet);
  using namespace htloops;
  cli_options::require_extension(a.output, "view -o", {"html", "htm"});
  check_output_paths({{"MESH", a.mesh}, {"--report", a.report}}, {{"-o", a.output}});
  const LoadedSurface loaded = load_surface(a.mesh, a.repair, a.volume);
  const Surface& surface = loaded.surface;
  for (const std::string& w : surface.warnings) cli_messages::warning(w);
  const Picture picture = a.report.empty() ? Picture{} : read_picture_report(a.report, surface);
  ViewerOptions options;
  options.title = a.title.empty() ? std::filesystem::path(a.mesh).filename().string() : a.title;
  write_file_atomically(a.output, make_viewer_html(surface, picture, options));
  return 0;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  ViewArgs& va = *args;
  CLI::App* view = app.add_subcommand(
      "view", "write one self-contained HTML file (opens offline) to turn the mesh and its "
              "loops in a browser");
  view->add_option("MESH", va.mesh, cli_options::kMeshOrVolume)->required();
  cli_options::add(view, "report", va.report);
  cli_options::add(view, "output", va.output)->required();
  cli_options::add(view, "title", va.title);
  cli_options::add_quiet_flag(view, args->quiet);
  cli_options::add_repair_options(view, args->repair);
  cli_options::add_volume_options(view, args->volume);
  return {view, [args] { return run_view(*args); }};
}
