// `htloops classify MESH LOOPS.json`: is each given loop a handle, a tunnel, or neither?
#include <filesystem>
#include <fstream>
#include <limits>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/input.hpp"
#include "cli/messages.hpp"
#include "cli/options.hpp"
#include "cli/dls_classify.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/io/input_file.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/algorithms/classify.hpp"
#include "htloops/htloops.hpp"
#include "htloops/pipeline/run_engine.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/report/report.hpp"
#include "htloops/report/results_json.hpp"

namespace {

struct ClassifyArgs {
  std::string mesh, loops, json;
  std::string engine = "hantun";  // "exact": the same, its older name
  bool quiet = false;
  int threads = htloops::ClassifyOptions{}.threads;
  cli_options::RepairArgs repair;
  cli_options::VolumeArgs volume;
};

std::vector<std::vector<htloops::Index>> read_loops(const std::string& path) {
  using htloops::Error;
  using htloops::ErrorKind;
  htloops::require_regular_input(path, "a JSON file");
  std::ifstream f(path);
  if (!f) throw Error(ErrorKind::Unreadable, path + ": cannot open");
  nlohmann::json j;
  try {
    f >> j;
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorKind::Malformed, path + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("loops") || !j["loops"].is_array())
    throw Error(ErrorKind::Malformed, path + ": expected an object with a \"loops\" list");
  std::vector<std::vector<htloops::Index>> loops;
  for (size_t i = 0; i < j["loops"].size(); ++i) {
    const auto& l = j["loops"][i];
    if (!l.is_object() || !l.contains("vertices") || !l["vertices"].is_array())
      throw Error(ErrorKind::Malformed,
                  path + ": loop " + std::to_string(i) + " has no \"vertices\" list");
    std::vector<htloops::Index> walk;
    for (const auto& v : l["vertices"]) {
      if (!v.is_number_integer())
        throw Error(ErrorKind::Malformed,
                    path + ": loop " + std::to_string(i) + ": vertex ids must be integers");
      // Checked before narrowing: 2^32 would wrap to vertex 0.
      const bool fits = v.is_number_unsigned()
                            ? v.get<std::uint64_t>() <= std::numeric_limits<htloops::Index>::max()
                            : v.get<std::int64_t>() >= 0 &&
                                  v.get<std::int64_t>() <= std::numeric_limits<htloops::Index>::max();
      if (!fits)
        throw Error(ErrorKind::Malformed, path + ": loop " + std::to_string(i) + ": vertex id " +
                                              v.dump() + " does not exist");
      walk.push_back(v.get<htloops::Index>());
    }
    loops.push_back(std::move(walk));
  }
  return loops;
}

int run_classify(const ClassifyArgs& a) {
  cli_messages::set_quiet(a.quiet);
  using namespace htloops;
  check_output_paths({{"MESH", a.mesh}, {"LOOPS", a.loops}}, {{"--json", a.json}});
  const std::vector<std::vector<Index>> loops = read_loops(a.loops);
  const LoadedSurface loaded = load_surface(a.mesh, a.repair, a.volume);
  const Surface& surface = loaded.surface;
  for (const std::string& w : surface.warnings) cli_messages::warning(w);
  if (a.engine == "dls") return run_classify_dls(surface, a.mesh, a.loops, a.json, loops);
  std::function<void(const std::string&)> progress;
  if (!a.quiet) progress = [](const std::string& s) { cli_messages::progress(s); };
  const Engine reference_engine = a.engine == "linking" ? Engine::Linking : Engine::Hantun;
  const LoopSet reference = reference_loops(surface, a.mesh, reference_engine, a.threads, progress);
  std::vector<LoopClass> classes;
  try {
    classes = classify_loops(surface, reference, loops);
  } catch (const Error& e) {
    throw Error(e.kind(), a.loops + ": " + e.what());
  }
  nlohmann::json out = classify_json(a.mesh, engine_name(reference_engine), classes, loops);
  if (loaded.repair) out["repair"] = repair_json(loaded, a.repair);
  std::ostringstream summary;
  for (size_t i = 0; i < classes.size(); ++i) {
    const LoopClass& c = classes[i];
    summary << "loop " << i << ": " << loop_class_name(c.kind);
    if (c.trivial) summary << " (null-homologous on the surface)";
    else if (c.kind == LoopClassKind::Neither)
      summary << " (sum of " << c.handle_part.size() << " handle and " << c.tunnel_part.size()
              << " tunnel classes)";
    summary << ", component " << c.component << '\n';
  }
  if (!a.json.empty()) write_file_atomically(a.json, out.dump(1) + "\n");
  std::cout << summary.str();
  return 0;
}

}  // namespace

Command add_classify_command(CLI::App& app) {
  auto args = std::make_shared<ClassifyArgs>();
  CLI::App* sub = app.add_subcommand(
      "classify", "label each given loop handle, tunnel or neither (exact, over Z/2)");
  sub->add_option("MESH", args->mesh, cli_options::kMeshOrVolume)->required();
  sub->add_option("LOOPS", args->loops,
                  "JSON with {\"loops\": [{\"vertices\": [...]}, ...]} (input vertex ids)")
      ->required();
  using cli_options::add;
  add(sub, "json", args->json);
  add(sub, "threads", args->threads)->check(cli_options::thread_count());
  add(sub, "engine", args->engine);
  cli_options::add_quiet_flag(sub, args->quiet);
  cli_options::add_repair_options(sub, args->repair);
  cli_options::add_volume_options(sub, args->volume);
  return {sub, [args] { return run_classify(*args); }};
}
