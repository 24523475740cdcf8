// `htloops features MESH -o OUT.ply`: the surface region around each handle and tunnel.
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/input.hpp"
#include "cli/messages.hpp"
#include "cli/options.hpp"
#include "htloops/algorithms/features.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/io/write_mesh.hpp"
#include "htloops/pipeline/run_engine.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/render/picture.hpp"
#include "htloops/report/report.hpp"
#include "htloops/report/results_json.hpp"

namespace {

struct FeaturesArgs {
  std::string mesh, output, report, json;
  double ratio = htloops::FeatureOptions{}.ratio;
  std::string engine = htloops::engine_name(htloops::LoopsOptions{}.engine);
  int threads = htloops::LoopsOptions{}.threads;
  bool quiet = false;
  cli_options::RepairArgs repair;
  cli_options::VolumeArgs volume;
};

int run_features(const FeaturesArgs& a) {
  cli_messages::set_quiet(a.quiet);
  using namespace htloops;
  const std::string ext = extension_of(a.output);
  if (ext != "ply" && ext != "off" && ext != "obj" && ext != "stl")
    throw Error(ErrorKind::Output, a.output + ": unknown mesh format (use .ply .off .obj .stl)");
  check_output_paths({{"MESH", a.mesh}, {"--report", a.report}},
                     {{"-o", a.output}, {"--json", a.json}});
  const LoadedSurface loaded = load_surface(a.mesh, a.repair, a.volume);
  const Surface& surface = loaded.surface;
  for (const std::string& w : surface.warnings) cli_messages::warning(w);
  LoopSet loops;
  if (!a.report.empty()) {
    // Loops from an earlier `htloops loops --json` (checked against the mesh).
    const Picture p = read_picture_report(a.report, surface);
    std::map<Index, ComponentLoops> by_component;
    for (const PictureLoop& l : p.loops) {
      ComponentLoops& c = by_component[l.component];
      c.component = l.component;
      c.loops.push_back({l.kind, l.component, l.vertices, l.length, l.length, 0.0});
    }
    for (auto& [id, c] : by_component) loops.components.push_back(std::move(c));
  } else {
    LoopsOptions options;
    options.name = a.mesh;
    options.engine = parse_engine(a.engine);
    options.threads = a.threads;
    if (!a.quiet) options.progress = [](const std::string& s) { cli_messages::progress(s); };
    options.warning = [](const std::string& w) { cli_messages::warning(w); };
    loops = run_engine(surface, options, nullptr, nullptr);
  }
  FeatureOptions fo;
  fo.ratio = a.ratio;
  const FeatureSet features = compute_features(surface, loops, fo);

  // Faces coloured by feature: handles in greens, tunnels in reds, the rest light grey.
  // Vertices too (many viewers show only those): a vertex takes the colour of the lowest
  // numbered feature among its faces.
  auto color_of = [&](Index f) -> std::array<std::uint8_t, 3> {
    if (f < 0) return {200, 200, 200};
    const auto shade = static_cast<std::uint8_t>(120 + (37 * f) % 120);
    if (features.features[f].kind == LoopKind::Handle) return {40, shade, 40};
    return {shade, 40, 40};
  };
  MeshAttributes attributes;
  attributes.label = std::vector<std::int32_t>(features.face_label.begin(), features.face_label.end());
  attributes.rgb.resize(surface.mesh.triangles.size());
  std::vector<Index> vertex_feature(surface.mesh.vertices.size(), -1);
  for (size_t t = 0; t < features.face_label.size(); ++t) {
    const Index f = features.face_label[t];
    attributes.rgb[t] = color_of(f);
    if (f < 0) continue;
    for (Index v : surface.mesh.triangles[t])
      if (vertex_feature[v] < 0 || f < vertex_feature[v]) vertex_feature[v] = f;
  }
  attributes.vertex_rgb.reserve(vertex_feature.size());
  for (Index f : vertex_feature) attributes.vertex_rgb.push_back(color_of(f));
  write_file_atomically(a.output, encode_mesh(surface.mesh, ext, &attributes));

  const std::vector<Loop> all = loops.all_loops();
  nlohmann::json report = features_json(surface, a.mesh, a.report.empty() ? a.engine : std::string("from --report"),
                                        a.ratio, features, all);
  if (loaded.repair) report["repair"] = repair_json(loaded, a.repair);
  std::ostringstream summary;
  for (size_t i = 0; i < features.features.size(); ++i) {
    const Feature& f = features.features[i];
    summary << "feature " << i << ": " << loop_kind_name(f.kind) << ", component " << f.component
            << ", " << f.faces.size() << " faces, area " << f.area << ", loop length "
            << f.loop_length << '\n';
  }
  if (!a.json.empty()) write_file_atomically(a.json, report.dump(1) + "\n");
  std::cout << summary.str();
  return 0;
}

}  // namespace

Command add_features_command(CLI::App& app) {
  auto args = std::make_shared<FeaturesArgs>();
  CLI::App* sub = app.add_subcommand(
      "features", "mark the surface region around each handle and tunnel loop");
  sub->add_option("MESH", args->mesh, cli_options::kMeshOrVolume)->required();
  cli_options::add(sub, "output", args->output)->required();
  using cli_options::add;
  add(sub, "report", args->report);
  add(sub, "json", args->json);
  add(sub, "ratio", args->ratio)->check(cli_options::positive());
  add(sub, "threads", args->threads)->check(cli_options::thread_count());
  add(sub, "engine", args->engine);
  cli_options::add_quiet_flag(sub, args->quiet);
  cli_options::add_repair_options(sub, args->repair);
  cli_options::add_volume_options(sub, args->volume);
  return {sub, [args] { return run_features(*args); }};
}
