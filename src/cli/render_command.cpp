// `htloops render`: a PNG picture of a mesh and, from a report, its loops and features.
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "cli/input.hpp"
#include "cli/messages.hpp"
#include "cli/options.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/render/camera.hpp"
#include "htloops/render/render_image.hpp"
#include "htloops/report/report.hpp"

namespace {

struct RenderArgs {
  std::string mesh, report, output;
  std::string size = "1200x900", view = "auto", background = "white", loops = "all";
  std::optional<double> tube_pixels;  // not given: from the picture size
  bool no_hidden = false;
  bool quiet = false;
  cli_options::RepairArgs repair;
  cli_options::VolumeArgs volume;
};

int run_render(const RenderArgs& a) {
  cli_messages::set_quiet(a.quiet);
  using namespace htloops;
  RenderOptions options;
  const auto size = parse_size(a.size);
  options.width = size[0];
  options.height = size[1];
  options.view_direction = parse_view(a.view);
  options.background = parse_color(a.background);
  options.tube_pixels = a.tube_pixels;
  options.show_hidden = !a.no_hidden;
  cli_options::require_extension(a.output, "render -o", {"png"});
  check_output_paths({{"MESH", a.mesh}, {"--report", a.report}}, {{"-o", a.output}});
  const LoadedSurface loaded = load_surface(a.mesh, a.repair, a.volume);
  const Surface& surface = loaded.surface;
  for (const std::string& w : surface.warnings) cli_messages::warning(w);
  Picture picture = a.report.empty() ? Picture{} : read_picture_report(a.report, surface);
  // Keeping one kind keeps the shades the loops have in the full picture.
  if (a.loops != "all")
    std::erase_if(picture.loops, [&](const PictureLoop& l) {
      return (l.kind == LoopKind::Handle) != (a.loops == "handles");
    });
  write_png(a.output, render_picture(surface, picture, options));
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  RenderArgs& ra = *args;
  CLI::App* render = app.add_subcommand(
      "render", "draw a PNG picture of the mesh with its handle (green) and tunnel (red) loops");
  render->add_option("MESH", ra.mesh, cli_options::kMeshOrVolume)->required();
  using cli_options::add;
  add(render, "report", ra.report);
  cli_options::add(render, "output", ra.output)->required();
  add(render, "size", ra.size);
  CLI::Option* view = add(render, "view", ra.view);
  view->description(view->get_description() + " (names: " + htloops::view_names() + ")");
  add(render, "background", ra.background);
  add(render, "tube_pixels", ra.tube_pixels)->check(cli_options::positive());
  add(render, "kinds", ra.loops);
  add(render, "show_hidden", ra.no_hidden);
  cli_options::add_quiet_flag(render, args->quiet);
  cli_options::add_repair_options(render, args->repair);
  cli_options::add_volume_options(render, args->volume);
  return {render, [args] { return run_render(*args); }};
}
