// `htloops loops`: read, validate, compute handle and tunnel loops, write the outputs.
#include <sys/resource.h>

#include <chrono>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/input.hpp"
#include "cli/messages.hpp"
#include "cli/options.hpp"
#include "htloops/htloops.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/io/write_mesh.hpp"
#include "htloops/render/image.hpp"
#include "htloops/render/render_image.hpp"
#include "htloops/report/report.hpp"
#include "htloops/util/timer.hpp"

namespace {

double peak_rss_mb() {
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);  // TetGen runs in child processes
  return static_cast<double>(std::max(self.ru_maxrss, children.ru_maxrss)) / 1024.0;
}

struct LoopsArgs {
  std::string mesh, json, polyline, png, vtp, mrk_json;
  bool quiet = false;
  // Defaults are the library's (LoopsOptions).
  int threads = htloops::LoopsOptions{}.threads;
  std::optional<double> tetgen_timeout;  // "none" is infinity
  bool no_perturb = false;
  std::string delaunay_recovery = "auto";
  bool no_geodesic = false;
  bool no_first_surface_loop = false;
  bool no_shorten = false;
  double max_radius = htloops::LoopsOptions{}.hantun.geodesic_max_radius;
  double budget = htloops::LoopsOptions{}.hantun.geodesic_budget;
  // Volume inputs: the iso-surface is the mesh.
  std::string write_surface;
  cli_options::VolumeArgs volume;
  std::string volume_complex = "auto";
  bool delaunay = false;  // = --volume-complex delaunay
  std::string engine = htloops::engine_name(htloops::LoopsOptions{}.engine);
  std::optional<int> linking_roots;
  // Options only HanTun has: given without --engine, they select it.
  std::vector<const CLI::Option*> hantun_only;
  const CLI::Option* engine_option = nullptr;
  std::string dls_collapse = htloops::dls::collapse_order_name(htloops::LoopsOptions{}.dls.collapse);
  cli_options::RepairArgs repair;
  int min_genus = 0;
};


// The library's options for `a` (their defaults are LoopsOptions's own).
htloops::LoopsOptions loops_options(const LoopsArgs& a,
                                    const std::function<void(const std::string&)>& progress) {
  using namespace htloops;
  LoopsOptions o;
  o.name = a.mesh;
  o.threads = a.threads;
  o.shorten = !a.no_shorten;
  o.linking.roots = a.linking_roots;
  LoopsOptions::Hantun& h = o.hantun;
  h.tetgen_timeout = a.tetgen_timeout;
  h.tetgen_perturb = !a.no_perturb;
  if (a.delaunay_recovery == "always")
    h.tetgen_delaunay_recovery_max_triangles = std::numeric_limits<size_t>::max();
  else if (a.delaunay_recovery == "never")
    h.tetgen_delaunay_recovery_max_triangles = 0;
  h.geodesic_order = !a.no_geodesic;
  h.first_surface_loop = !a.no_first_surface_loop;
  h.geodesic_max_radius = a.max_radius;
  h.geodesic_budget = a.budget;
  o.dls.collapse = dls::parse_collapse_order(a.dls_collapse);
  std::string how = a.volume_complex;
  if (a.delaunay) {
    if (how != "auto" && how != "delaunay")
      throw Error(ErrorKind::Usage, "--delaunay contradicts --volume-complex " + how);
    how = "delaunay";
  }
  if (how == "grid" && !is_volume_path(a.mesh))
    throw Error(ErrorKind::Usage, a.mesh + ": --volume-complex grid needs a volume input");
  h.volume_complex = parse_volume_complex(how);
  std::string engine = a.engine;
  if (a.engine_option && a.engine_option->count() == 0)
    for (const CLI::Option* opt : a.hantun_only)
      if (opt->count() > 0) {
        engine = "hantun";
        progress(opt->get_name() + " is an option of the HanTun engine: using --engine hantun");
        break;
      }
  o.engine = parse_engine(engine);
  o.progress = progress;
  o.warning = [](const std::string& w) { cli_messages::warning(w); };
  validate(o);
  return o;
}

int run_loops(const LoopsArgs& a) {
  cli_messages::set_quiet(a.quiet);
  using namespace htloops;
  const auto start = Clock::now();
  const bool volume_input = is_volume_path(a.mesh);
  if (!volume_input && (a.volume.iso || !a.volume.raw_dims.empty()))
    throw Error(ErrorKind::Usage, a.mesh + ": --iso and --dims need a volume "
                                           "input (.nrrd .nhdr .mha .mhd .nii .nii.gz .vtk .raw)");
  if (!volume_input && !a.write_surface.empty() && !a.repair.enabled())
    throw Error(ErrorKind::Usage, a.mesh + ": --write-surface writes the iso-surface of a volume "
                                           "input or the repaired mesh of --repair");
  if (!a.write_surface.empty()) {
    const std::string ext = extension_of(a.write_surface);
    if (ext != "ply" && ext != "off" && ext != "obj")
      throw Error(ErrorKind::Output, a.write_surface + ": --write-surface writes .ply, .off or .obj files; name it so");
  }
  cli_options::require_extension(a.polyline, "--polyline", {"obj"});
  cli_options::require_extension(a.vtp, "--vtp", {"vtp"});
  cli_options::require_extension(a.png, "--png", {"png"});
  if (!a.mrk_json.empty() && !cli_options::ends_with_lower(a.mrk_json, ".mrk.json"))
    throw Error(ErrorKind::Output,
                a.mrk_json + ": --mrk-json writes 3D Slicer markups, .mrk.json files; name it so");
  // Fail on unwritable, non-regular, clashing outputs now, not after the computation.
  check_output_paths({{"MESH", a.mesh}}, {{"--json", a.json},
                                          {"--polyline", a.polyline},
                                          {"--vtp", a.vtp},
                                          {"--mrk-json", a.mrk_json},
                                          {"--png", a.png},
                                          {"--write-surface", a.write_surface}});
  auto progress = [&](const std::string& s) {
    cli_messages::progress(s);
  };

  RunInfo info;
  info.input_path = a.mesh;
  const LoopsOptions options = loops_options(a, progress);
  Diagnostics d;
  LoadedSurface loaded;
  info.report_min_genus = a.min_genus;
  info.report_min_faces = a.repair.min_faces;
  nlohmann::json iso_report;
  auto t = Clock::now();
  if (volume_input) {
    const ScalarVolume volume = read_volume_input(a.mesh, a.volume);
    info.seconds["read_volume"] = seconds_since(t);
    IsoOptions iso;
    iso.iso = *a.volume.iso;
    iso.inside_above = a.volume.inside == "above";
    compute_loops_iso(volume, iso, options, &d);
    iso_report = {{"iso", iso.iso},
                  {"inside", a.volume.inside},
                  {"format", volume.format},
                  {"voxel_type", voxel_type_name(volume.file_type)},
                  {"dims", volume.dims},
                  {"spacing", volume.spacing},
                  {"origin", volume.origin},
                  {"inside_points", d.iso.inside_points},
                  {"vertices_on_volume_boundary", d.iso.boundary_vertices},
                  {"surface", a.write_surface},
                  {"volume_complex", volume_complex_name(options.hantun.volume_complex)}};
  } else {
    TriangleMesh mesh = read_mesh(a.mesh);
    info.seconds["read"] = seconds_since(t);
    progress("read " + std::to_string(mesh.vertices.size()) + " vertices, " +
             std::to_string(mesh.triangles.size()) + " triangles");
    // Repaired on request, validated with a hint at --repair, then the facade's loops.
    t = Clock::now();
    loaded = repair_and_validate(std::move(mesh), a.mesh, a.repair);
    const double validate_seconds = seconds_since(t);
    for (const std::string& w : loaded.surface.warnings) options.warning(w);
    compute_loops(std::move(loaded.surface), options, &d);
    d.seconds["validate"] = validate_seconds;
  }
  for (const auto& [stage, seconds] : d.seconds) info.seconds[stage] = seconds;
  info.engine = d.engine;
  const Surface& surface = d.surface;
  const LoopSet& loops = d.detail;

  info.seconds["total"] = seconds_since(start);
  info.peak_rss_mb = peak_rss_mb();
  info.huge_pages = huge_pages_in_use();
  if (!a.write_surface.empty())
    write_file_atomically(a.write_surface, encode_mesh(surface.mesh, extension_of(a.write_surface)));
  if (!a.json.empty()) {
    nlohmann::json report = make_report(surface, loops, info);
    if (volume_input) report["iso"] = iso_report;
    if (loaded.repair) report["repair"] = repair_json(loaded, a.repair);
    write_file_atomically(a.json, report.dump(1) + "\n");
  }
  if (!a.polyline.empty()) write_file_atomically(a.polyline, make_polyline_obj(surface, loops));
  if (!a.vtp.empty()) write_file_atomically(a.vtp, make_polyline_vtp(surface, loops));
  if (!a.mrk_json.empty()) write_file_atomically(a.mrk_json, make_markups_json(surface, loops));
  if (!a.png.empty()) write_png(a.png, render_picture(surface, picture_from_loops(surface, loops)));
  RunInfo shown = info;  // the summary's first line names the input: keep it one line
  shown.input_path = cli_messages::one_line(info.input_path);
  std::cout << make_summary(surface, loops, shown);
  return 0;
}


}  // namespace

Command add_loops_command(CLI::App& app) {
  auto args = std::make_shared<LoopsArgs>();
  LoopsArgs& la = *args;
  CLI::App* loops = app.add_subcommand(
      "loops", "compute g handle and g tunnel loops for every component of genus g");
  loops->add_option("MESH", la.mesh,
                    "closed triangle mesh: .off .obj .ply .stl, or a scalar volume: .nrrd .nhdr "
                    ".mha .mhd .nii .nii.gz .vtk .raw (with --iso)")
      ->required();
  cli_options::add_volume_options(loops, la.volume);
  using cli_options::add;
  add(loops, "write_surface", la.write_surface);
  cli_options::add_repair_options(loops, la.repair);
  add(loops, "min_genus", la.min_genus)->check(cli_options::finite_number(0, 1e9, false, "0..1e9"));
  add(loops, "volume_complex", la.volume_complex);
  add(loops, "delaunay", la.delaunay);
  add(loops, "json", la.json);
  add(loops, "polyline", la.polyline);
  add(loops, "vtp", la.vtp);
  add(loops, "mrk_json", la.mrk_json);
  add(loops, "png", la.png);
  add(loops, "threads", la.threads)->check(cli_options::thread_count());
  add(loops, "engine", la.engine);
  add(loops, "linking_roots", la.linking_roots)
      ->check(cli_options::finite_number(1, std::numeric_limits<int>::max(), false, "POSITIVE"));
  add(loops, "dls_collapse", la.dls_collapse);
  add(loops, "tetgen_timeout", la.tetgen_timeout)
      ->transform(cli_options::seconds_or_none(htloops::kMaxTetgenTimeout));
  add(loops, "tetgen_perturb", la.no_perturb);
  add(loops, "tetgen_delaunay_recovery", la.delaunay_recovery);
  add(loops, "geodesic_order", la.no_geodesic);
  add(loops, "first_surface_loop", la.no_first_surface_loop);
  add(loops, "shorten", la.no_shorten);
  add(loops, "geodesic_max_radius", la.max_radius)->check(cli_options::positive());
  add(loops, "geodesic_budget", la.budget)->check(cli_options::non_negative());
  cli_options::add_quiet_flag(loops, la.quiet);
  for (const char* name : {"--volume-complex", "--delaunay", "--tetgen-timeout", "--no-perturb",
                           "--tetgen-delaunay-recovery", "--no-geodesic",
                           "--no-first-surface-loop", "--geodesic-max-radius",
                           "--geodesic-budget"})
    la.hantun_only.push_back(loops->get_option(name));
  la.engine_option = loops->get_option("--engine");
  return {loops, [args] { return run_loops(*args); }};
}
