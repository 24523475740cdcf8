#include "cli/dls_classify.hpp"

#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "htloops/core/errors.hpp"
#include "htloops/dls/detect.hpp"
#include "htloops/report/report.hpp"
#include "htloops/report/results_json.hpp"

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
  const nlohmann::json out = dls_classify_json(mesh_path, graphs, classes, loops);
  std::ostringstream summary;
  for (size_t i = 0; i < classes.size(); ++i) {
    const dls::DlsLoopClass& c = classes[i];
    summary << "loop " << i << ": " << loop_class_name(c.kind);
    if (c.kind_mod2 != c.kind) summary << " (" << loop_class_name(c.kind_mod2) << " over Z/2)";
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
