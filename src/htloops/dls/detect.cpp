#include "htloops/dls/detect.hpp"

#include <algorithm>
#include <memory>

#include "htloops/core/errors.hpp"
#include "htloops/dls/linking_number.hpp"

namespace htloops::dls {

Index walk_component(const Surface& surface, const std::vector<Index>& walk, size_t which) {
  const std::string where = "loop " + std::to_string(which);
  const Index nv = static_cast<Index>(surface.mesh.vertices.size());
  if (walk.empty()) throw Error(ErrorKind::Malformed, where + " is empty");
  for (Index v : walk)
    if (v < 0 || v >= nv)
      throw Error(ErrorKind::Malformed, where + ": vertex " + std::to_string(v) + " out of range");
  std::vector<Index> w = walk;
  if (w.size() > 1 && w.front() == w.back()) w.pop_back();
  Index comp = -1;
  for (size_t i = 0; i < w.size(); ++i) {
    const Index a = w[i], b = w[(i + 1) % w.size()];
    if (w.size() == 1) break;
    const Index e = find_edge(surface, a, b);
    if (e < 0)
      throw Error(ErrorKind::Malformed, where + ": step " + std::to_string(i) + " (" +
                                            std::to_string(a) + " -> " + std::to_string(b) +
                                            ") is not a mesh edge");
  }
  // The component of the first vertex: the component of a triangle using it.
  for (size_t t = 0; t < surface.mesh.triangles.size() && comp < 0; ++t)
    for (Index v : surface.mesh.triangles[t])
      if (v == w[0]) comp = surface.component_of_triangle[t];
  if (comp < 0)
    throw Error(ErrorKind::Malformed, where + ": vertex " + std::to_string(w[0]) + " is on no face");
  return comp;
}

std::vector<CoreGraphs> core_graphs_for(const Surface& surface,
                                        const std::vector<std::vector<Index>>& loops,
                                        const std::string& name) {
  std::vector<char> needed(surface.components.size(), 0);
  for (size_t i = 0; i < loops.size(); ++i) needed[walk_component(surface, loops[i], i)] = 1;
  std::vector<CoreGraphs> out(surface.components.size());
  for (size_t c = 0; c < surface.components.size(); ++c) {
    out[c].component = static_cast<Index>(c);
    out[c].genus = surface.components[c].genus;
    if (!needed[c] || surface.components[c].genus == 0) continue;
    refuse_unembedded(surface, static_cast<Index>(c), name);
    out[c] = compute_core_graphs(surface, static_cast<Index>(c));
    if (!out[c].problem.empty())
      throw Error(ErrorKind::NotGraphRetractable,
                  name + ": component " + std::to_string(c) + " (genus " +
                      std::to_string(out[c].genus) + "): DLS engine refuses: " + out[c].problem +
                      "; use the exact engine");
  }
  return out;
}

std::vector<DlsLoopClass> classify_loops_dls(const Surface& surface,
                                             const std::vector<CoreGraphs>& graphs,
                                             const std::vector<std::vector<Index>>& loops) {
  std::vector<DlsLoopClass> out;
  std::vector<std::unique_ptr<KnotLinker>> linkers(graphs.size());  // per component, on demand
  for (size_t i = 0; i < loops.size(); ++i) {
    DlsLoopClass c;
    c.component = walk_component(surface, loops[i], i);
    std::vector<Point> poly;
    for (Index v : loops[i]) poly.push_back(surface.mesh.vertices[v]);
    const CoreGraphs& g = graphs.at(c.component);
    if (g.genus > 0 && (static_cast<int>(g.inside.knots.size()) != g.genus ||
                        static_cast<int>(g.outside.knots.size()) != g.genus))
      throw Error(ErrorKind::Internal, "DLS: no core graphs for component " +
                                           std::to_string(c.component));
    auto& linker = linkers.at(static_cast<size_t>(c.component));
    if (!linker) {
      std::vector<std::vector<Point>> knots;
      for (const Knot& k : g.inside.knots) knots.push_back(k.polyline);
      for (const Knot& k : g.outside.knots) knots.push_back(k.polyline);
      linker = std::make_unique<KnotLinker>(knots);
    }
    const std::vector<std::int64_t> row = linker->row(poly);
    c.inside_linking.assign(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(g.inside.knots.size()));
    c.outside_linking.assign(row.begin() + static_cast<std::ptrdiff_t>(g.inside.knots.size()), row.end());
    auto rule = [&](std::int64_t modulus) {
      auto nonzero = [&](std::int64_t x) { return modulus ? x % modulus != 0 : x != 0; };
      const bool in = std::any_of(c.inside_linking.begin(), c.inside_linking.end(), nonzero);
      const bool outl = std::any_of(c.outside_linking.begin(), c.outside_linking.end(), nonzero);
      return in && !outl ? LoopClassKind::Handle : outl && !in ? LoopClassKind::Tunnel : LoopClassKind::Neither;
    };
    c.kind = rule(0);
    c.kind_mod2 = rule(2);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace htloops::dls
