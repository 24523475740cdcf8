#include "htloops/loops/shorten.hpp"

#include <algorithm>
#include <cmath>

#include "htloops/loops/walk.hpp"

namespace htloops {
namespace {

double step_length(const ComponentMesh& m, Index a, Index b) {
  const Point& p = m.points[a];
  const Point& q = m.points[b];
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

// Edge ids along a vertex sequence (open: no closing step).
std::vector<Index> path_edges(const ComponentMesh& m, const std::vector<Index>& path) {
  std::vector<Index> edges;
  for (size_t i = 0; i + 1 < path.size(); ++i) edges.push_back(m.find_edge(path[i], path[i + 1]));
  return edges;
}

bool bounds(const SurfaceHomology& h, std::vector<Index> edges) {
  const Bits c = h.coordinates(edges);
  return std::all_of(c.begin(), c.end(), [](std::uint64_t w) { return w == 0; });
}

}  // namespace

std::vector<Index> shorten_walk(const ComponentMesh& m, const SurfaceGraph& g,
                                const SurfaceHomology& h, std::vector<Index> walk,
                                const ShortenOptions& o) {
  BoundedDijkstra dijkstra(g);
  std::vector<Index> targets;
  std::vector<double> stretch, dist;
  for (int pass = 0; pass < o.max_passes; ++pass) {
    bool improved = false;
    for (size_t i = 0; i < walk.size();) {
      const size_t n = walk.size();
      if (n < 3) return walk;
      const double total = walk_length(m, walk);
      // Stretches from walk[i] forward over k = 2 .. K steps, up to half the loop.
      targets.clear();
      stretch.clear();
      double s = 0;
      for (size_t k = 1; k < n && static_cast<int>(k) <= o.window; ++k) {
        s += step_length(m, walk[(i + k - 1) % n], walk[(i + k) % n]);
        if (s > 0.5 * total) break;
        targets.push_back(walk[(i + k) % n]);
        stretch.push_back(s);
      }
      if (targets.size() < 2) {
        ++i;
        continue;
      }
      dist.assign(targets.size(), kInfinity);
      dijkstra.run(walk[i], targets.data(), targets.size(), stretch.back(), dist.data());
      // Candidates by gain, largest first; the first that keeps the class wins.
      std::vector<std::pair<double, size_t>> gains;
      for (size_t k = 1; k < targets.size(); ++k)  // k + 1 steps
        if (dist[k] < stretch[k] - 1e-9 * total) gains.push_back({stretch[k] - dist[k], k});
      std::sort(gains.begin(), gains.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
      });
      bool replaced = false;
      for (size_t c = 0; c < gains.size() && c < 8 && !replaced; ++c) {
        const size_t k = gains[c].second + 1;  // steps in the stretch
        std::vector<Index> rotated(walk.begin() + static_cast<std::ptrdiff_t>(i), walk.end());
        rotated.insert(rotated.end(), walk.begin(), walk.begin() + static_cast<std::ptrdiff_t>(i));
        const std::vector<Index> path = dijkstra.path_to(rotated[k]);
        std::vector<Index> cycle = path_edges(m, {rotated.begin(), rotated.begin() + static_cast<std::ptrdiff_t>(k) + 1});
        const std::vector<Index> shortcut = path_edges(m, path);
        cycle.insert(cycle.end(), shortcut.begin(), shortcut.end());
        if (!bounds(h, cycle)) continue;
        std::vector<Index> next = path;
        next.insert(next.end(), rotated.begin() + static_cast<std::ptrdiff_t>(k) + 1, rotated.end());
        if (next.size() >= 2 && next.front() == next.back()) next.pop_back();
        walk = std::move(next);
        replaced = true;
      }
      if (replaced) {
        improved = true;
        i = 0;  // the walk now starts where the shortcut began
      } else {
        ++i;
      }
    }
    if (!improved) break;
  }
  return walk;
}

}  // namespace htloops
