// `htloops loops`: read, validate, compute handle and tunnel loops, write the outputs.
#include <sys/resource.h>

#include <chrono>
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "htloops/dls/generate.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/loops/hantun.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/render/image.hpp"
#include "htloops/render/render_image.hpp"
#include "htloops/report/report.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double peak_rss_mb() {
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);  // TetGen runs in child processes
  return static_cast<double>(std::max(self.ru_maxrss, children.ru_maxrss)) / 1024.0;
}

struct LoopsArgs {
  std::string mesh, json, polyline, png;
  bool quiet = false;
  int threads = 2;
  double tetgen_timeout = 1800;
  bool no_perturb = false;
  bool no_geodesic = false;
  bool no_first_surface_loop = false;
  bool no_shorten = false;
  double max_radius = 0.25;
  std::string engine = "hantun";
};

int run_loops(const LoopsArgs& a) {
  using namespace htloops;
  const auto start = Clock::now();
  // Fail on unwritable outputs now, not after the computation.
  if (!a.json.empty()) check_writable(a.json);
  if (!a.polyline.empty()) check_writable(a.polyline);
  if (!a.png.empty()) check_writable(a.png);
  auto progress = [&](const std::string& s) {
    if (!a.quiet) std::cerr << "htloops: " << s << '\n';
  };

  RunInfo info;
  info.input_path = a.mesh;
  auto t = Clock::now();
  TriangleMesh mesh = read_mesh(a.mesh);
  info.seconds["read"] = since(t);
  progress("read " + std::to_string(mesh.vertices.size()) + " vertices, " +
           std::to_string(mesh.triangles.size()) + " triangles");

  t = Clock::now();
  const Surface surface = validate_surface(std::move(mesh), a.mesh);
  info.seconds["validate"] = since(t);
  for (const std::string& w : surface.warnings) std::cerr << "htloops: warning: " << w << '\n';

  HantunOptions options;
  options.threads = a.threads;
  options.volume.tetgen_timeout_seconds = a.tetgen_timeout;
  options.volume.allow_perturbation = !a.no_perturb;
  options.progress = progress;
  options.geodesic_order = !a.no_geodesic;
  options.first_surface_loop = !a.no_first_surface_loop;
  options.shorten = !a.no_shorten;
  options.max_radius = a.max_radius;
  t = Clock::now();
  const LoopSet loops = a.engine == "dls" ? dls::compute_loops_dls(surface, a.mesh)
                                           : compute_loops_hantun(surface, a.mesh, options);
  if (a.engine == "dls") info.engine = "dls";
  info.seconds["loops"] = since(t);
  for (const ComponentLoops& c : loops.components)
    if (!c.notes.empty())
      std::cerr << "htloops: warning: component " << c.component << " needed "
                << c.volume_method << " after " << c.notes.size()
                << " failed TetGen run(s): " << c.notes.front() << '\n';

  info.seconds["total"] = since(start);
  info.peak_rss_mb = peak_rss_mb();
  if (!a.json.empty())
    write_file_atomically(a.json, make_report(surface, loops, info).dump(1) + "\n");
  if (!a.polyline.empty()) write_file_atomically(a.polyline, make_polyline_obj(surface, loops));
  if (!a.png.empty()) write_png(a.png, render_picture(surface, picture_from_loops(surface, loops)));
  std::cout << make_summary(surface, loops, info);
  return 0;
}


}  // namespace

Command add_loops_command(CLI::App& app) {
  auto args = std::make_shared<LoopsArgs>();
  LoopsArgs& la = *args;
  CLI::App* loops = app.add_subcommand(
      "loops", "compute g handle and g tunnel loops for every component of genus g");
  loops->add_option("MESH", la.mesh, "closed triangle mesh: .off .obj .ply .stl")->required();
  loops->add_option("--json", la.json, "write the JSON report (the referee's format)");
  loops->add_option("--polyline", la.polyline, "write the loops as OBJ polylines (`l` lines)");
  loops->add_option("--png", la.png,
                    "write a picture of the loops (as `htloops render` with its defaults)");
  loops->add_option("--threads", la.threads, "threads (1 or more)")->check(CLI::PositiveNumber);
  loops->add_option("--engine", la.engine,
                    "hantun (default, any surface) or dls (linking with core graphs; "
                    "graph-retractable surfaces)")
      ->check(CLI::IsMember({"hantun", "dls"}));
  loops->add_option("--tetgen-timeout", la.tetgen_timeout,
                    "seconds per TetGen run before it is abandoned (0 = none)");
  loops->add_flag("--no-perturb", la.no_perturb,
                  "never retry TetGen on a slightly perturbed copy");
  loops->add_flag("--no-geodesic", la.no_geodesic,
                  "Refinement 2 off: inside/outside simplices in tetrahedralization order, "
                  "not by geodesic size (topologically correct, geometrically wandering loops)");
  loops->add_flag("--no-first-surface-loop", la.no_first_surface_loop,
                  "Refinement 1 off: output the fully reduced loop of each killing triangle "
                  "(as the paper's section 5.1), not the first one that lies on the surface");
  loops->add_flag("--no-shorten", la.no_shorten,
                  "keep the loops as the pairing finds them (no shortening within their "
                  "homology class)");
  loops->add_option("--geodesic-max-radius", la.max_radius,
                    "geodesic sizes are exact up to this fraction of the bounding-box "
                    "diagonal; larger ones are ordered by Euclidean lower bound")
      ->check(CLI::PositiveNumber);
  loops->add_flag("-q,--quiet", la.quiet, "no progress messages on stderr");
  return {loops, [args] { return run_loops(*args); }};
}
