// The DLS generation stage alone, on knots cached in a file (the core graphs of a large
// mesh take minutes; the generation is what this measures).
//   dls_generation_bench MESH KNOTS [N]
// KNOTS missing: the core graphs of component 0 at sample level 3 only (no levels 0-2)
// are computed and saved there. Then the generation runs (KnotLinker, as the engine does)
// and, for the first N loops generated (default 0), the linking rows are recomputed with
// linking_matrix (Automatic: what the generation used before KnotLinker), timed and
// compared.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "htloops/dls/core_graph.hpp"
#include "htloops/dls/generate.hpp"
#include "htloops/dls/linking_number.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/mesh/surface.hpp"

namespace {

using namespace htloops;

void save(const std::string& path, const dls::CoreGraphs& g) {
  std::ofstream f(path);
  f.precision(17);
  f << g.genus << " " << g.sample_level << " " << g.samples << "\n";
  for (const dls::CoreGraph* side : {&g.inside, &g.outside}) {
    f << side->knots.size() << "\n";
    for (const dls::Knot& k : side->knots) {
      f << k.size << " " << k.base_triangle[0] << " " << k.base_triangle[1] << " "
        << k.base_triangle[2] << " " << k.polyline.size() << "\n";
      for (const Point& p : k.polyline) f << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
  }
}

bool load(const std::string& path, dls::CoreGraphs& g) {
  std::ifstream f(path);
  if (!f) return false;
  f >> g.genus >> g.sample_level >> g.samples;
  for (dls::CoreGraph* side : {&g.inside, &g.outside}) {
    size_t n = 0;
    f >> n;
    side->knots.resize(n);
    for (dls::Knot& k : side->knots) {
      size_t m = 0;
      f >> k.size >> k.base_triangle[0] >> k.base_triangle[1] >> k.base_triangle[2] >> m;
      k.polyline.resize(m);
      for (Point& p : k.polyline) f >> p[0] >> p[1] >> p[2];
    }
  }
  return static_cast<bool>(f);
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: dls_generation_bench MESH KNOTS [N]\n";
    return 2;
  }
  const size_t compare = argc > 3 ? std::stoul(argv[3]) : 0;
  const Surface surface = validate_surface(read_mesh(argv[1]), argv[1]);
  const SurfaceComponent& sc = surface.components.at(0);
  dls::CoreGraphs g;
  if (!load(argv[2], g)) {
    const auto t = std::chrono::steady_clock::now();
    g = dls::compute_core_graphs(surface, sc.id, 3, false, dls::CollapseOrder::Geodesic, 3);
    std::printf("core graphs at level 3: %.1f s, problem '%s'\n", since(t), g.problem.c_str());
    if (!g.problem.empty()) return 1;
    save(argv[2], g);
  }
  size_t segments = 0;
  for (const auto* side : {&g.inside, &g.outside})
    for (const auto& k : side->knots) segments += k.polyline.size();
  std::printf("genus %d, %zu + %zu knots, %zu knot vertices\n", g.genus, g.inside.knots.size(),
              g.outside.knots.size(), segments);
  ComponentLoops cl;
  dls::generate_loops_dls(surface, sc, g, cl);
  double length = 0;
  size_t vertices = 0;
  for (const Loop& l : cl.loops) {
    length += l.length;
    vertices += l.vertices.size();
  }
  std::printf("generation %.2f s: %zu loops, %zu vertices, total length %.6f; %s\n",
              cl.seconds["dls_generation"], cl.loops.size(), vertices, length,
              cl.volume_method.c_str());
  std::vector<std::vector<Point>> knots;
  for (const auto* side : {&g.inside, &g.outside})
    for (const auto& k : side->knots) knots.push_back(k.polyline);
  auto t = std::chrono::steady_clock::now();
  const dls::KnotLinker linker(knots);
  std::printf("KnotLinker build %.3f s\n", since(t));
  double t_new = 0, t_old = 0;
  for (size_t i = 0; i < std::min(compare, cl.loops.size()); ++i) {
    std::vector<Point> poly;
    for (Index v : cl.loops[i].vertices) poly.push_back(surface.mesh.vertices[v]);
    t = std::chrono::steady_clock::now();
    const auto a = linker.row(poly);
    t_new += since(t);
    t = std::chrono::steady_clock::now();
    const auto b = dls::linking_matrix({poly}, knots)[0];
    t_old += since(t);
    if (a != b) {
      std::printf("loop %zu: rows differ\n", i);
      return 1;
    }
  }
  if (compare > 0)
    std::printf("%zu loops: KnotLinker %.3f s, linking_matrix %.3f s, same rows\n",
                std::min(compare, cl.loops.size()), t_new, t_old);
  return 0;
}
