#include "htloops/pipeline/engines.hpp"

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/mesh/self_intersections.hpp"

namespace htloops {

void refuse_crossing_components(const Surface& s, const std::string& name) {
  const auto n = static_cast<Index>(s.components.size());
  std::vector<Box> boxes(n);
  for (Index c = 0; c < n; ++c)
    for (const Index t : s.components[c].triangles)
      for (const Index v : s.mesh.triangles[t]) boxes[c].add(s.mesh.vertices[v]);
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return boxes[a].lo[0] < boxes[b].lo[0]; });
  auto meet = [&](const Box& a, const Box& b) {
    for (int k = 0; k < 3; ++k)
      if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
    return true;
  };
  std::vector<Index> ids;  // the surface's own vertex ids, for the message
  for (Index i = 0; i < n; ++i)
    for (Index j = i + 1; j < n && boxes[order[j]].lo[0] <= boxes[order[i]].hi[0]; ++j) {
      const Index a = order[i], b = order[j];
      // Two spheres get no loops, crossing or not (the tricky data's octopus).
      if (s.components[a].genus == 0 && s.components[b].genus == 0) continue;
      if (!meet(boxes[a], boxes[b])) continue;
      const bool a_smaller = s.components[a].triangles.size() <= s.components[b].triangles.size();
      const Index small = a_smaller ? a : b, large = a_smaller ? b : a;
      std::vector<Triangle> triangles;
      std::vector<Index> focus;
      for (const Index t : s.components[small].triangles) {
        focus.push_back(static_cast<Index>(triangles.size()));
        triangles.push_back(s.mesh.triangles[t]);
      }
      for (const Index t : s.components[large].triangles) triangles.push_back(s.mesh.triangles[t]);
      const auto pairs = self_intersecting_pairs_near(s.mesh.vertices, triangles, focus, 1);
      if (pairs.empty()) continue;
      if (ids.empty()) {
        ids.resize(s.mesh.vertices.size());
        std::iota(ids.begin(), ids.end(), 0);
      }
      refuse_if_crossing(pairs, triangles, ids,
                         name + " (components " + std::to_string(std::min(a, b)) + " and " +
                             std::to_string(std::max(a, b)) + ")");
    }
}

const char* engine_name(Engine e) {
  switch (e) {
    case Engine::Hantun: return "hantun";
    case Engine::Linking: return "linking";
    case Engine::Dls: return "dls";
  }
  return "?";
}

Engine parse_engine(const std::string& name) {
  if (name == "hantun") return Engine::Hantun;
  if (name == "linking") return Engine::Linking;
  if (name == "dls") return Engine::Dls;
  throw Error(ErrorKind::Usage, "unknown engine '" + name + "' (hantun, linking or dls)");
}

ComponentLoops compute_component(const Surface& surface, Index component, const std::string& name,
                                 const EngineOptions& options) {
  if (options.engine == Engine::Hantun)
    return compute_component_hantun(surface, component, name, options.hantun);
  if (options.engine == Engine::Dls)
    throw Error(ErrorKind::Usage, name + ": the dls engine is not available here");
  LinkingOptions lo = options.linking;
  lo.hantun = options.hantun;
  return compute_component_linking(surface, component, name, lo);
}

LoopSet compute_loops(const Surface& surface, const std::string& name,
                      const EngineOptions& options) {
  if (options.engine == Engine::Dls)
    throw Error(ErrorKind::Usage, name + ": the dls engine is not available here");
  if (surface.components.size() > 1 && !options.linking.assume_embedded) refuse_crossing_components(surface, name);
  return each_component(static_cast<Index>(surface.components.size()),
                        [&](Index c) { return compute_component(surface, c, name, options); });
}

}  // namespace htloops
