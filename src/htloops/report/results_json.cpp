#include "htloops/report/results_json.hpp"

#include "htloops/report/report.hpp"

namespace htloops {
namespace {

nlohmann::json core_graph_json(const dls::CoreGraph& g) {
  return {{"complex_vertices", g.complex_vertices}, {"complex_edges", g.complex_edges},
          {"complex_facets", g.complex_facets},     {"facets_left", g.facets_left}, {"pockets_punctured", g.pockets_punctured},
          {"facets_pierced", g.facets_pierced},
          {"skeleton_vertices", g.skeleton_vertices}, {"skeleton_edges", g.skeleton_edges},
          {"nodes", g.nodes},                       {"graph_edges", g.graph_edges},
          {"cycle_rank", g.cycle_rank},             {"knots", g.knots.size()}};
}

}  // namespace

nlohmann::json simplify_json(const Surface& input, const SimplifyResult& result,
                             const std::string& input_path, const std::string& output_path,
                             const std::string& engine, double total_seconds) {
  nlohmann::json report;
  report["tool"] = tool_json();
  report["tool"]["engine"] = engine;
  report["input"] = {{"path", input_path},
                     {"vertices", input.mesh.vertices.size()},
                     {"triangles", input.mesh.triangles.size()},
                     {"genus", result.genus_before}};
  report["output"] = {{"path", output_path},
                      {"vertices", result.mesh.vertices.size()},
                      {"triangles", result.mesh.triangles.size()},
                      {"genus", result.genus_after}};
  report["rounds"] = result.rounds;
  report["partial"] = result.partial;
  report["partial_reason"] = result.partial ? nlohmann::json(result.partial_reason) : nlohmann::json();
  report["notes"] = result.notes;
  report["vertex_ids"] = result.vertex_map.empty()
                             ? "input ids kept; added vertices follow"
                             : "renumbered: vertices left on no face by the volume method were dropped";
  report["removed"] = nlohmann::json::array();
  for (const Removal& r : result.removed)
    report["removed"].push_back({{"kind", loop_kind_name(r.kind)},
                                 {"operation", r.kind == LoopKind::Handle ? "cut" : "fill"},
                                 {"method", r.method == SimplifyMethod::Volume ? "volume" : "surgery"},
                                 {"loop_source", r.loop_source},
                                 {"component", r.component},
                                 {"round", r.round},
                                 {"loop_length", r.loop_length},
                                 {"loop_vertices", r.loop_vertices},
                                 {"cap_area", r.cap_area},
                                 {"vertices_added", r.vertices_added},
                                 {"faces_added", r.faces_added}});
  report["refused"] = nlohmann::json::array();
  for (const Refusal& r : result.refused)
    report["refused"].push_back({{"kind", loop_kind_name(r.kind)},
                                 {"component", r.component},
                                 {"round", r.round},
                                 {"loop_length", r.loop_length},
                                 {"reason", r.reason}});
  // Input loops that survive unchanged (same vertex ids) on the output.
  report["kept_loops"] = nlohmann::json::array();
  for (const Loop& l : result.kept)
    report["kept_loops"].push_back({{"kind", loop_kind_name(l.kind)},
                                    {"component", l.component},
                                    {"length", l.length},
                                    {"vertices", l.vertices}});
  report["seconds"] = {{"loops", result.seconds_loops},
                       {"surgery", result.seconds_surgery},
                       {"checks", result.seconds_checks},
                       {"total", total_seconds}};
  return report;
}

nlohmann::json voxel_pass_json(const VoxelPassResult& pass) {
  return {{"rounds", pass.rounds},
          {"cuts", pass.cuts},
          {"fills", pass.fills},
          {"flipped_to_outside", pass.flipped_to_outside},
          {"flipped_to_inside", pass.flipped_to_inside},
          {"outside_value", pass.outside_value},
          {"inside_value", pass.inside_value},
          {"left_to_surgery", pass.refused},
          {"rolled_back", pass.rolled_back},
          {"genus_before", pass.genus_before},
          {"genus_after", pass.genus_after},
          {"seconds", pass.seconds}};
}

nlohmann::json label_repair_json(const LabelRepairResult& repair, const std::string& path) {
  int total = 0;
  for (const int g : repair.genus) total += g;
  nlohmann::json removals = nlohmann::json::array();
  for (const LabelCapResult& c : repair.caps)
    removals.push_back({{"flipped", c.flipped}, {"layers", c.layers}, {"nearby_point", c.nearby_point}});
  return {{"path", path},
          {"voxel_type", voxel_type_name(repair.volume.file_type)},
          {"dims", repair.volume.dims},
          {"outside_value", repair.outside_value},
          {"inside_value", repair.inside_value},
          {"flipped_to_outside", repair.flipped_to_outside},
          {"flipped_to_inside", repair.flipped_to_inside},
          {"removals", removals},
          {"genus", repair.genus},
          {"total_genus", total},
          {"partial", !repair.dropped.empty()},
          {"dropped_removals", repair.dropped},
          {"dropped_reason", repair.dropped_reason}};
}

nlohmann::json simplify_iso_json(const IsoSimplifyResult& run, const std::string& input_path,
                                 const std::string& output_path, const std::string& label_map_path,
                                 const std::string& engine, double total_seconds) {
  nlohmann::json report = simplify_json(run.surface, run.surgery, input_path, output_path, engine, total_seconds);
  report["volume"] = run.label_map ? label_repair_json(*run.label_map, label_map_path) : nlohmann::json();
  report["voxel_pass"] = run.pass ? voxel_pass_json(*run.pass) : nlohmann::json();
  return report;
}

nlohmann::json classify_json(const std::string& mesh_path, const std::string& engine,
                             const std::vector<LoopClass>& classes,
                             const std::vector<std::vector<Index>>& loops) {
  nlohmann::json out;
  out["tool"] = tool_json();
  out["tool"]["engine"] = engine;
  out["mesh"] = {{"path", mesh_path}};
  out["loops"] = nlohmann::json::array();
  for (size_t i = 0; i < classes.size(); ++i) {
    const LoopClass& c = classes[i];
    out["loops"].push_back({{"index", i},
                            {"kind", loop_class_name(c.kind)},
                            {"component", c.component},
                            {"trivial", c.trivial},
                            {"handle_part", c.handle_part},
                            {"tunnel_part", c.tunnel_part},
                            {"vertices", loops[i]}});
  }
  return out;
}

nlohmann::json dls_classify_json(const std::string& mesh_path,
                                 const std::vector<dls::CoreGraphs>& graphs,
                                 const std::vector<dls::DlsLoopClass>& classes,
                                 const std::vector<std::vector<Index>>& loops) {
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
  for (size_t i = 0; i < classes.size(); ++i) {
    const dls::DlsLoopClass& c = classes[i];
    out["loops"].push_back({{"index", i},
                            {"kind", loop_class_name(c.kind)},
                            {"kind_mod2", loop_class_name(c.kind_mod2)},
                            {"component", c.component},
                            {"linking", {{"inside", c.inside_linking}, {"outside", c.outside_linking}}},
                            {"vertices", loops[i]}});
  }
  return out;
}

nlohmann::json features_json(const Surface& surface, const std::string& mesh_path,
                             const std::string& engine, double ratio, const FeatureSet& features,
                             const std::vector<Loop>& loops) {
  nlohmann::json report;
  report["tool"] = tool_json();
  report["tool"]["engine"] = engine;
  report["mesh"] = {{"path", mesh_path}, {"triangles", surface.mesh.triangles.size()}};
  report["ratio"] = ratio;
  report["features"] = nlohmann::json::array();
  report["loops"] = nlohmann::json::array();
  for (size_t i = 0; i < features.features.size(); ++i) {
    const Feature& f = features.features[i];
    report["features"].push_back({{"loop", f.loop},
                                  {"kind", loop_kind_name(f.kind)},
                                  {"component", f.component},
                                  {"area", f.area},
                                  {"loop_length", f.loop_length},
                                  {"sweep_radius", {f.radius[0], f.radius[1]}},
                                  {"faces", f.faces}});
    report["loops"].push_back({{"kind", loop_kind_name(loops[i].kind)},
                               {"component", loops[i].component},
                               {"length", loops[i].length},
                               {"vertices", loops[i].vertices}});
  }
  return report;
}

}  // namespace htloops
