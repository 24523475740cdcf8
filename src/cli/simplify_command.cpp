// `htloops simplify MESH -o OUT.ply`: remove small handles and tunnels by surgery.
#include <chrono>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/input.hpp"
#include "cli/messages.hpp"
#include "htloops/util/timer.hpp"
#include "cli/options.hpp"
#include "htloops/api/option_table.hpp"
#include "htloops/algorithms/simplify.hpp"
#include "htloops/algorithms/simplify_iso.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/io/write_mesh.hpp"
#include "htloops/hantun/hantun.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/report/report.hpp"
#include "htloops/report/results_json.hpp"

namespace {

struct SimplifyArgs {
  std::string mesh, output, json, method = "surgery", engine = "linking", write_volume;
  std::optional<double> max_length, max_relative_length;  // not given: no limit
  std::optional<int> count;
  bool handles = false, tunnels = false, genus0 = false, quiet = false, surface_loops = false;
  bool no_voxel_pass = false, no_volume_fallback = false;
  double feature_ratio = htloops::SimplifyOptions{}.feature_ratio;
  int threads = htloops::LoopsOptions{}.threads;
  double offset = htloops::SimplifyOptions{}.offset;
  int max_rounds = htloops::SimplifyOptions{}.max_rounds;
  std::optional<double> time_limit;
  std::string prefer = "cheaper";
  cli_options::RepairArgs repair;
  cli_options::VolumeArgs volume;
};

int run_simplify(const SimplifyArgs& a) {
  cli_messages::set_quiet(a.quiet);
  using namespace htloops;
  const auto start = Clock::now();
  const std::string ext = extension_of(a.output);
  if (ext != "ply" && ext != "off" && ext != "obj" && ext != "stl")
    throw Error(ErrorKind::Output, a.output + ": unknown mesh format (use .ply .off .obj .stl)");
  const std::string volume_ext = volume_extension(a.write_volume);
  if (!a.write_volume.empty() && volume_ext != "nii.gz" && volume_ext != "nii" &&
      volume_ext != "nrrd" && volume_ext != "nhdr" && volume_ext != "mha" && volume_ext != "mhd")
    throw Error(ErrorKind::Output, a.write_volume +
                                       ": unknown volume format for --write-volume (use .nii.gz "
                                       ".nii .nrrd .nhdr .mha .mhd)");
  if (!a.write_volume.empty() && !is_volume_path(a.mesh))
    throw Error(ErrorKind::Usage, "simplify: --write-volume needs a volume input (with --iso); " +
                                      a.mesh + " is a mesh");
  if (!a.write_volume.empty() && a.repair.enabled())
    throw Error(ErrorKind::Usage,
                "simplify: --write-volume flips the voxels of the volume's own iso-surface, "
                "which is always closed and manifold; drop --repair");
  SimplifyOptions options;
  options.genus0 = a.genus0;
  options.count = a.count;
  if (a.handles != a.tunnels) options.kinds = a.handles ? SimplifyKinds::Handles : SimplifyKinds::Tunnels;
  options.max_length = a.max_length;
  options.max_relative_length = a.max_relative_length;
  options.loops.name = a.mesh;
  options.loops.threads = a.threads;
  options.loops.engine = parse_engine(a.engine);
  options.loops.warning = [](const std::string& w) { cli_messages::warning(w); };
  options.offset = a.offset;
  options.max_rounds = a.max_rounds;
  options.time_limit = a.time_limit;
  options.prefer = a.prefer == "cut"    ? SimplifyPrefer::Cut
                   : a.prefer == "fill" ? SimplifyPrefer::Fill
                                        : SimplifyPrefer::Cheaper;
  options.surface_loops = a.surface_loops;
  options.volume_fallback = !a.no_volume_fallback;
  options.feature_ratio = a.feature_ratio;
  options.method = a.method == "volume" ? SimplifyMethod::Volume : SimplifyMethod::Surgery;
  if (!a.quiet) {
    options.progress = [](const std::string& s) { cli_messages::progress(s); };
    options.loops.progress = options.progress;
  }
  validate(options, speller(Interface::Cli));
  check_output_paths({{"MESH", a.mesh}},
                     {{"-o", a.output}, {"--json", a.json}, {"--write-volume", a.write_volume}});
  // A volume stays loaded for the voxel pass and --write-volume.
  LoadedSurface loaded = load_surface(a.mesh, a.repair, a.volume, is_volume_path(a.mesh));
  for (const std::string& w : loaded.surface.warnings) cli_messages::warning(w);

  // Volumes: small handles and tunnels go by flipping grid points first; surgery takes the
  // iso-surface of what that leaves. The label map is made before anything is written: if
  // it cannot be made right, nothing is.
  IsoSimplifyResult run;
  if (loaded.volume && !a.repair.enabled()) {
    IsoSimplifyOptions what;
    what.voxel_pass = !a.no_voxel_pass;
    what.label_map = !a.write_volume.empty();
    run = simplify_iso(*loaded.volume, loaded.iso, std::move(loaded.surface), options, what, a.mesh);
  } else {
    run.surgery = simplify_topology(loaded.surface, a.mesh, options);
    run.surface = std::move(loaded.surface);
  }
  const SimplifyResult& result = run.surgery;
  const std::optional<VoxelPassResult>& pass = run.pass;
  for (const std::string& n : result.notes) cli_messages::warning(n);
  if (const std::optional<LabelRepairResult>& repaired = run.label_map) {
    const std::string ve = volume_extension(a.write_volume);
    write_volume(repaired->volume, a.write_volume, loaded.volume->file_type, ve != "nii");
    const std::string by_pass =
        pass ? std::to_string(pass->flipped_to_outside) + " point(s) to outside and " +
                   std::to_string(pass->flipped_to_inside) + " to inside by the voxel pass, "
             : std::string();
    int genus = 0;
    for (const int g : repaired->genus) genus += g;
    cli_messages::progress("--write-volume " + a.write_volume + ": flipped " + by_pass +
                           std::to_string(repaired->flipped_to_outside) + " point(s) to outside, " +
                           std::to_string(repaired->flipped_to_inside) + " to inside along " +
                           std::to_string(result.removed.size()) + " removal(s) of the surface; its iso-surface: " +
                           std::to_string(repaired->genus.size()) + " component(s), genus " +
                           std::to_string(genus));
    if (!repaired->dropped.empty())
      cli_messages::warning("--write-volume " + a.write_volume + ": " + std::to_string(repaired->dropped.size()) +
                            " removal(s) could not be carried into the grid, so its genus is " +
                            std::to_string(genus) + " where the mesh's is " + std::to_string(run.genus_after()) +
                            " (first: " + repaired->dropped_reason + ")");
  }
  write_file_atomically(a.output, encode_mesh(result.mesh, ext, nullptr));

  std::ostringstream summary;
  summary << a.output << ": genus " << run.genus_before() << " -> " << run.genus_after() << ", removed ";
  if (pass)
    summary << run.removed() << " loop(s): "
            << pass->cuts + pass->fills << " by flipping "
            << pass->flipped_to_outside + pass->flipped_to_inside << " grid point(s) in "
            << pass->rounds << " round(s), " << result.removed.size() << " by surgery in "
            << result.rounds << " round(s)";
  else
    summary << result.removed.size() << " loop(s) in " << result.rounds << " round(s)";
  if (!result.refused.empty()) summary << ", refused " << result.refused.size();
  if (result.partial) summary << "; partial: " << result.partial_reason;
  summary << '\n';
  for (const Refusal& r : result.refused)
    summary << "refused: " << loop_kind_name(r.kind) << " of length " << r.loop_length
            << " in component " << r.component << ": " << r.reason << '\n';

  if (!a.json.empty()) {
    const double total = seconds_since(start);
    nlohmann::json report = simplify_iso_json(run, a.mesh, a.output, a.write_volume, a.engine, total);
    if (loaded.repair) report["repair"] = repair_json(loaded, a.repair);
    report["prefer"] = a.prefer;
    write_file_atomically(a.json, report.dump(1) + "\n");
  }
  std::cout << summary.str();
  return 0;
}

}  // namespace

Command add_simplify_command(CLI::App& app) {
  auto args = std::make_shared<SimplifyArgs>();
  CLI::App* sub = app.add_subcommand(
      "simplify", "remove handles (cut) and tunnels (fill) by surgery along their loops");
  sub->add_option("MESH", args->mesh, cli_options::kMeshOrVolume)->required();
  cli_options::add(sub, "output", args->output)->required();
  using cli_options::add;
  SimplifyArgs& sa = *args;
  add(sub, "genus0", sa.genus0);
  add(sub, "count", sa.count)->check(cli_options::non_negative());
  add(sub, "max_length", sa.max_length)->check(cli_options::non_negative());
  add(sub, "max_relative_length", sa.max_relative_length)->check(cli_options::non_negative());
  add(sub, "handles", sa.handles);
  add(sub, "tunnels", sa.tunnels);
  add(sub, "json", sa.json);
  add(sub, "method", sa.method);
  add(sub, "surface_loops", sa.surface_loops);
  add(sub, "volume_fallback", sa.no_volume_fallback);
  add(sub, "feature_ratio", sa.feature_ratio)->check(cli_options::positive());
  add(sub, "offset", sa.offset)->check(cli_options::positive());
  add(sub, "max_rounds", sa.max_rounds)->check(cli_options::finite_number(1, 1e6, false, "1..1e6"));
  add(sub, "time_limit", sa.time_limit)->check(cli_options::positive());
  add(sub, "prefer", sa.prefer);
  add(sub, "threads", sa.threads)->check(cli_options::thread_count());
  add(sub, "engine", sa.engine);
  cli_options::add_quiet_flag(sub, sa.quiet);
  add(sub, "voxel_pass", sa.no_voxel_pass);
  add(sub, "write_volume", sa.write_volume);
  cli_options::add_repair_options(sub, args->repair);
  cli_options::add_volume_options(sub, args->volume);
  return {sub, [args] { return run_simplify(*args); }};
}
