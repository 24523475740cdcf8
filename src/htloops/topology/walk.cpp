#include "htloops/topology/walk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

#include "htloops/core/errors.hpp"
#include "htloops/topology/surface_graph.hpp"

namespace htloops {
namespace {

// Local adjacency of an edge subset: vertex -> incident edges of the subset.
struct SubGraph {
  std::unordered_map<Index, std::vector<Index>> incident;
  SubGraph(const ComponentMesh& m, const std::vector<Index>& edges) {
    for (Index e : edges) {
      incident[m.edges[e][0]].push_back(e);
      incident[m.edges[e][1]].push_back(e);
    }
  }
};

// Hierholzer's algorithm on one connected piece; returns the vertex sequence, closed.
std::vector<Index> euler_circuit(const ComponentMesh& m, const std::vector<Index>& edges) {
  SubGraph g(m, edges);
  for (const auto& [v, inc] : g.incident)
    if (inc.size() % 2 != 0)
      throw Error(ErrorKind::Internal, "loop is not a cycle: vertex of odd degree");
  std::unordered_map<Index, char> used;
  std::unordered_map<Index, size_t> next;
  const Index start = std::min(m.edges[edges[0]][0], m.edges[edges[0]][1]);
  std::vector<Index> stack{start}, circuit;
  while (!stack.empty()) {
    const Index v = stack.back();
    auto& inc = g.incident[v];
    size_t& k = next[v];
    while (k < inc.size() && used[inc[k]]) ++k;
    if (k == inc.size()) {
      circuit.push_back(v);
      stack.pop_back();
    } else {
      const Index e = inc[k];
      used[e] = 1;
      stack.push_back(m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0]);
    }
  }
  circuit.pop_back();  // the circuit ends where it started
  return circuit;
}

// Shortest path on the surface from any vertex of `from` to any vertex of `to`.
std::vector<Index> shortest_path(const ComponentMesh& m, const std::vector<Index>& from,
                                 const std::vector<Index>& to) {
  const SurfaceGraph g(m);
  ShortestPaths paths(g);
  std::vector<char> target(m.num_vertices(), 0);
  for (Index v : to) target[v] = 1;
  for (Index v : from) paths.add_source(v);
  Index found = -1;
  paths.run(kInfinity, [&](Index v, double) {
    if (target[v]) found = v;
    return found < 0;
  });
  if (found >= 0) return paths.path_to(found);
  throw Error(ErrorKind::Internal, "loop pieces lie on different components");
}

}  // namespace

std::vector<std::vector<Index>> cycle_pieces(const ComponentMesh& m,
                                             const std::vector<Index>& edges) {
  SubGraph g(m, edges);
  std::unordered_map<Index, char> seen;
  std::vector<std::vector<Index>> pieces;
  for (Index e0 : edges) {
    if (seen[e0]) continue;
    std::vector<Index> piece, stack{e0};
    seen[e0] = 1;
    while (!stack.empty()) {
      const Index e = stack.back();
      stack.pop_back();
      piece.push_back(e);
      for (Index v : m.edges[e])
        for (Index f : g.incident[v])
          if (!seen[f]) {
            seen[f] = 1;
            stack.push_back(f);
          }
    }
    std::sort(piece.begin(), piece.end());
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

std::vector<Index> cycle_to_walk(const ComponentMesh& m, const SurfaceHomology& h,
                                 const std::vector<Index>& edges) {
  std::vector<std::vector<Index>> kept;
  for (auto& piece : cycle_pieces(m, edges)) {
    if (!h.sparse_coordinates(piece).empty()) kept.push_back(std::move(piece));
  }
  if (kept.empty()) throw Error(ErrorKind::Internal, "loop bounds on the surface");
  std::vector<Index> walk = euler_circuit(m, kept[0]);
  for (size_t i = 1; i < kept.size(); ++i) {
    std::vector<Index> next = euler_circuit(m, kept[i]);
    const std::vector<Index> path = shortest_path(m, walk, next);
    // Rotate both walks so they start at the path's ends, then splice:
    // walk (from a) + path a..b + next (from b, back to b) + path b..a.
    const auto a = std::find(walk.begin(), walk.end(), path.front());
    std::rotate(walk.begin(), a, walk.end());
    const auto b = std::find(next.begin(), next.end(), path.back());
    std::rotate(next.begin(), b, next.end());
    std::vector<Index> joined = walk;
    joined.insert(joined.end(), path.begin(), path.end() - 1);
    joined.insert(joined.end(), next.begin(), next.end());
    if (path.size() > 1) {  // else the pieces touch (at a vertex of an earlier path)
      joined.push_back(path.back());
      joined.insert(joined.end(), path.rbegin() + 1, path.rend() - 1);
    }
    walk = std::move(joined);
  }
  return walk;
}

std::vector<Index> walk_edges(const ComponentMesh& m, const std::vector<Index>& walk) {
  std::vector<Index> edges;
  edges.reserve(walk.size());
  for (size_t i = 0; i < walk.size(); ++i)
    edges.push_back(m.find_edge(walk[i], walk[(i + 1) % walk.size()]));
  return edges;
}

double walk_length(const ComponentMesh& m, const std::vector<Index>& walk) {
  double total = 0;
  for (size_t i = 0; i < walk.size(); ++i) {
    const Point& p = m.points[walk[i]];
    const Point& q = m.points[walk[(i + 1) % walk.size()]];
    total += std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
  }
  return total;
}

}  // namespace htloops
