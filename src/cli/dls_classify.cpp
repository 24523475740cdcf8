#include "cli/dls_classify.hpp"

#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "htloops/core/errors.hpp"
#include "htloops/dls/detect.hpp"
#include "htloops/report/report.hpp"

namespace {
nlohmann::json core_graph_json(const htloops::dls::CoreGraph& g) {
  return {{"complex_vertices", g.complex_vertices}, {"complex_edges", g.complex_edges},
          {"complex_facets", g.complex_facets},     {"facets_left", g.facets_left}, {"pockets_punctured", g.pockets_punctured},
          {"facets_pierced", g.facets_pierced},
          {"skeleton_vertices", g.skeleton_vertices}, {"skeleton_edges", g.skeleton_edges},
          {"nodes", g.nodes},                       {"graph_edges", g.graph_edges},
          {"cycle_rank", g.cycle_rank},             {"knots", g.knots.size()}};
}
}  // namespace

int run_classify_dls(const htloops::Surface& surface, const std::string& mesh_path,
                     const std::string& loops_path, const std::string& json_path,
                     const std::vector<std::vector<htloops::Index>>& loops) {
  using namespace htloops;
  std::vector<dls::CoreGraphs> graphs;
  std::vector<dls::DlsLoopClass> classes;
  try {
    graphs = dls::core_graphs_for(surface, loops, mesh_path);
    classes = dls::classify_loops_dls(surface, graphs, loops);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Malformed) throw Error(e.kind(), loops_path + ": " + e.what());
    throw;
  }
  nlohmann::json out;
  out["tool"] = tool_json();
  out["mesh"] = {{"path", mesh_path}};
  out["engine"] = "dls";
  out["core_graphs"] = nlohmann::json::array();
  for (const dls::CoreGraphs& g : graphs) {
    if (g.inside.knots.empty() && g.outside.knots.empty()) continue;
    nlohmann::json seconds = g.seconds;
    out["core_graphs"].push_back({{"component", g.component},
                                  {"genus", g.genus},
                                  {"sample_level", g.sample_level},
                                  {"samples", g.samples},
                                  {"delaunay_tets", g.delaunay_tets},
                                  {"voronoi_vertices", {{"inside", g.voronoi_inside},
                                                        {"outside", g.voronoi_outside},
                                                        {"on_surface", g.voronoi_on_surface}}},
                                  {"inside", core_graph_json(g.inside)},
                                  {"outside", core_graph_json(g.outside)},
                                  {"knot_linking", g.knot_linking},
                                  {"knot_linking_determinant", g.knot_linking_determinant},
                                  {"seconds", seconds}});
  }
  out["loops"] = nlohmann::json::array();
  std::ostringstream summary;
  for (size_t i = 0; i < classes.size(); ++i) {
    const dls::DlsLoopClass& c = classes[i];
    out["loops"].push_back({{"index", i},
                            {"kind", c.kind},
                            {"kind_mod2", c.kind_mod2},
                            {"component", c.component},
                            {"linking", {{"inside", c.inside_linking}, {"outside", c.outside_linking}}},
                            {"vertices", loops[i]}});
    summary << "loop " << i << ": " << c.kind;
    if (c.kind_mod2 != c.kind) summary << " (" << c.kind_mod2 << " over Z/2)";
    summary << ", component " << c.component << ", linking inside [";
    for (size_t k = 0; k < c.inside_linking.size(); ++k) summary << (k ? " " : "") << c.inside_linking[k];
    summary << "] outside [";
    for (size_t k = 0; k < c.outside_linking.size(); ++k) summary << (k ? " " : "") << c.outside_linking[k];
    summary << "]\n";
  }
  if (!json_path.empty()) write_file_atomically(json_path, out.dump(1) + "\n");
  std::cout << summary.str();
  return 0;
}
