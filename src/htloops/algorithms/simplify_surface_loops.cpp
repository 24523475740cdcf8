// Loops of a surface found on the surface alone, without a volume complex or TetGen
// (surface_candidates, simplify_internal.hpp): the fallback of simplify_topology()'s rounds
// when the engine's loops cannot all be removed or TetGen fails on a surface made by
// earlier rounds, and every round's loops with SimplifyOptions::surface_loops. Separate
// from the surgery and the rounds: it is a loop finder of its own (shortest-path trees and
// Z/2 homology classes), sharing nothing with them but the Loop it returns.
#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

#include "htloops/algorithms/simplify_internal.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/topology/surface_graph.hpp"
#include "htloops/topology/surface_homology.hpp"

namespace htloops::detail {

std::vector<SurfaceCandidate> surface_candidates(const Surface& surface, int bases) {
  std::vector<SurfaceCandidate> out;
  for (Index c = 0; c < static_cast<Index>(surface.components.size()); ++c) {
    if (surface.components[c].genus <= 0) continue;
    const ComponentMesh mesh = extract_component(surface, c);
    const SurfaceHomology homology(mesh);
    const SurfaceGraph graph(mesh);
    const std::vector<std::uint64_t> fp = homology.edge_fingerprints();
    const Index nv = mesh.num_vertices();
    ShortestPaths paths(graph);
    std::vector<double> dist(nv), to_bases(nv, kInfinity);
    std::vector<Index> parent(nv), parent_edge(nv), depth(nv);
    std::vector<std::uint64_t> path_fp(nv);
    std::set<std::vector<Index>> seen;
    Index base = 0;
    for (int b = 0; b < bases; ++b) {
      std::fill(dist.begin(), dist.end(), kInfinity);
      std::fill(parent.begin(), parent.end(), -1);
      std::vector<Index> settled;
      paths.clear();
      paths.add_source(base);
      paths.run(kInfinity, [&](Index v, double d) {
        settled.push_back(v);
        dist[v] = d;
        parent[v] = paths.parent(v);
        parent_edge[v] = paths.parent_edge(v);
        if (parent[v] < 0) {
          depth[v] = 0;
          path_fp[v] = 0;
        } else {
          depth[v] = depth[parent[v]] + 1;
          path_fp[v] = path_fp[parent[v]] ^ fp[parent_edge[v]];
        }
        return true;
      });
      // Off-tree edges whose cycle has a non-zero fingerprint (so a non-zero class), by
      // the length of the cycle through the base point.
      std::vector<std::pair<double, Index>> edges;
      for (Index e = 0; e < mesh.num_edges(); ++e) {
        const Index a = mesh.edges[e][0], z = mesh.edges[e][1];
        if (parent_edge[a] == e && parent[a] == z) continue;
        if (parent_edge[z] == e && parent[z] == a) continue;
        if ((path_fp[a] ^ path_fp[z] ^ fp[e]) == 0) continue;
        edges.push_back({dist[a] + dist[z] + mesh.edge_length(e), e});
      }
      std::sort(edges.begin(), edges.end());
      Z2Echelon basis(homology.rank());
      int found = 0;
      for (const auto& [unused, e] : edges) {
        if (found >= homology.rank()) break;
        // The cycle: a up to the meeting point, down to z, and the edge z-a.
        std::vector<Index> up{mesh.edges[e][0]}, down{mesh.edges[e][1]};
        std::vector<Index> cycle_edges{e};
        while (up.back() != down.back()) {
          std::vector<Index>& deeper = depth[up.back()] >= depth[down.back()] ? up : down;
          cycle_edges.push_back(parent_edge[deeper.back()]);
          deeper.push_back(parent[deeper.back()]);
        }
        Z2Vec coordinates = homology.sparse_coordinates(cycle_edges);
        if (!basis.add(coordinates)) continue;
        ++found;
        std::vector<Index> walk = up;  // a ... meeting point
        for (size_t k = down.size() - 1; k-- > 0;) walk.push_back(down[k]);  // ... z
        std::vector<Index> key = walk;
        std::sort(key.begin(), key.end());
        if (!seen.insert(key).second) continue;
        SurfaceCandidate candidate;
        candidate.loop.component = c;
        candidate.loop.length = 0;
        for (size_t k = 0; k < walk.size(); ++k)
          candidate.loop.length += norm(sub(mesh.points[walk[(k + 1) % walk.size()]], mesh.points[walk[k]]));
        candidate.loop.unshortened_length = candidate.loop.length;
        for (const Index v : walk) candidate.loop.vertices.push_back(mesh.global_vertex[v]);
        candidate.coordinates = std::move(coordinates);
        out.push_back(std::move(candidate));
      }
      // The next base point: the vertex farthest from all so far.
      for (const Index v : settled) to_bases[v] = std::min(to_bases[v], dist[v]);
      base = static_cast<Index>(std::max_element(to_bases.begin(), to_bases.end()) - to_bases.begin());
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const SurfaceCandidate& a, const SurfaceCandidate& b) {
    return a.loop.length < b.loop.length;
  });
  return out;
}

}  // namespace htloops::detail
