#include "htloops/topology/loop_set.hpp"

#include "htloops/mesh/surface.hpp"

namespace htloops {

ComponentLoops component_counts(const SurfaceComponent& sc, Index c) {
  ComponentLoops out;
  out.component = c;
  out.genus = sc.genus;
  out.vertices = static_cast<Index>(sc.vertices.size());
  out.edges = sc.num_edges;
  out.triangles = static_cast<Index>(sc.triangles.size());
  return out;
}

std::vector<Loop> LoopSet::all_loops() const {
  std::vector<Loop> all;
  for (const ComponentLoops& c : components) all.insert(all.end(), c.loops.begin(), c.loops.end());
  return all;
}

LoopSet each_component(Index count, const std::function<ComponentLoops(Index)>& one) {
  LoopSet set;
  for (Index c = 0; c < count; ++c) set.components.push_back(one(c));
  return set;
}

}  // namespace htloops
