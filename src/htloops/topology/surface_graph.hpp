// The surface's edge graph with edge lengths, a bounded multi-target Dijkstra and a
// goal-directed (A*) search on it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

#include "htloops/mesh/component_mesh.hpp"

namespace htloops {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The surface's edge graph in CSR form, with edge lengths.
struct SurfaceGraph {
  std::vector<Index> begin, to, edge;  // CSR: neighbour and edge id per slot
  std::vector<Index> from;             // per slot: the vertex whose slot it is
  std::vector<double> length;
  SurfaceGraph() = default;
  explicit SurfaceGraph(const ComponentMesh& m) : begin(m.num_vertices() + 1, 0) {
    for (const Edge& e : m.edges) {
      ++begin[e[0] + 1];
      ++begin[e[1] + 1];
    }
    for (Index v = 0; v < m.num_vertices(); ++v) begin[v + 1] += begin[v];
    to.resize(begin.back());
    edge.resize(begin.back());
    from.resize(begin.back());
    length.resize(begin.back());
    std::vector<Index> fill(begin.begin(), begin.end() - 1);
    for (Index e = 0; e < m.num_edges(); ++e) {
      const double l = m.edge_length(e);
      const Index a = m.edges[e][0], b = m.edges[e][1];
      from[fill[a]] = a;
      to[fill[a]] = b;
      edge[fill[a]] = e;
      length[fill[a]++] = l;
      from[fill[b]] = b;
      to[fill[b]] = a;
      edge[fill[b]] = e;
      length[fill[b]++] = l;
    }
  }
};

// Dijkstra on the surface's edge graph: the one implementation every shortest-path search
// on the surface uses (HanTun's geodesic sizes, the linking engine's trees, shortening's
// bands, walks, simplify's candidates, landmarks). From one or several sources at distance
// 0, vertices are settled in increasing (distance, vertex id) order, so ties break the same
// way everywhere; a vertex is reached when a path to it within the radius is known, and its
// predecessor is the first vertex that gave its shortest distance. State is reused across
// searches (stamps instead of clearing).
class ShortestPaths {
 public:
  explicit ShortestPaths(const SurfaceGraph& g) : g_(g), state_(g.begin.size() - 1) {}

  // Starts a new search: every vertex unreached, no sources.
  void clear() {
    generation_ += 2;
    heap_.clear();
  }
  // A source at distance 0 (again: no effect).
  void add_source(Index v) {
    if (reached(v)) return;
    state_[v] = {0.0, -1, generation_};
    heap_.push_back({0.0, v});
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  }
  // Settles the vertices within `radius` of the sources in order, calling settle(v, d) for
  // each; the search stops early when settle returns false. Returns how many it settled.
  template <class Settle>
  std::int64_t run(double radius, Settle&& settle) {
    std::int64_t settled = 0;
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
      const auto [d, v] = heap_.back();
      heap_.pop_back();
      State& sv = state_[v];
      if (sv.stamp != generation_ || d > sv.dist) continue;  // stale, or settled already
      sv.stamp = generation_ + 1;
      ++settled;
      for (Index k = g_.begin[v]; k < g_.begin[v + 1]; ++k) __builtin_prefetch(&state_[g_.to[k]]);
      for (Index k = g_.begin[v]; k < g_.begin[v + 1]; ++k) {
        const Index w = g_.to[k];
        const double nd = d + g_.length[k];
        State& sw = state_[w];
        const bool unreached = sw.stamp != generation_ && sw.stamp != generation_ + 1;
        if (nd <= radius && (unreached || (sw.stamp == generation_ && nd < sw.dist))) {
          sw = {nd, k, generation_};
          heap_.push_back({nd, w});
          std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
        }
      }
      if (!settle(v, d)) break;
    }
    return settled;
  }
  // Settles everything within `radius`.
  std::int64_t run(double radius = kInfinity) {
    return run(radius, [](Index, double) { return true; });
  }

  bool reached(Index v) const { return state_[v].stamp == generation_ || settled(v); }
  bool settled(Index v) const { return state_[v].stamp == generation_ + 1; }
  double distance(Index v) const { return reached(v) ? state_[v].dist : kInfinity; }
  // The edge and the vertex before v on its shortest path (-1 for a source).
  Index parent_edge(Index v) const { return state_[v].slot < 0 ? -1 : g_.edge[state_[v].slot]; }
  Index parent(Index v) const { return state_[v].slot < 0 ? -1 : g_.from[state_[v].slot]; }
  // The shortest path from a source to v (reached), as vertices from the source to v.
  std::vector<Index> path_to(Index v) const {
    std::vector<Index> path{v};
    while (parent(path.back()) != -1) path.push_back(parent(path.back()));
    std::reverse(path.begin(), path.end());
    return path;
  }

 private:
  // Distance, the graph slot it came through and stamp side by side: one cache line per
  // vertex reached (the searches of a large surface are bound by memory, not arithmetic).
  // stamp == generation_: reached; generation_ + 1: settled.
  struct State {
    double dist = kInfinity;
    Index slot = -1;
    std::uint32_t stamp = 0;
  };
  const SurfaceGraph& g_;
  std::vector<State> state_;
  std::uint32_t generation_ = 2;  // fresh states (stamp 0) are neither reached nor settled
  std::vector<std::pair<double, Index>> heap_;
};

// Dijkstra from one source until every target is settled or the radius is passed.
class BoundedDijkstra {
 public:
  explicit BoundedDijkstra(const SurfaceGraph& g) : paths_(g), target_(g.begin.size() - 1, 0) {}

  // After run(): the shortest path from the source to v (which run() reached), as
  // vertices from the source to v.
  std::vector<Index> path_to(Index v) const { return paths_.path_to(v); }

  // Writes the distance to targets[i] into out[i] (+inf beyond the radius). Returns how
  // many vertices it settled.
  std::int64_t run(Index source, const Index* targets, size_t count, double radius, double* out) {
    ++target_generation_;
    size_t remaining = 0;
    for (size_t i = 0; i < count; ++i)
      if (target_[targets[i]] != target_generation_) {
        target_[targets[i]] = target_generation_;
        ++remaining;
      }
    paths_.clear();
    paths_.add_source(source);
    const std::int64_t settled = remaining == 0 ? 0 : paths_.run(radius, [&](Index v, double) {
      if (target_[v] == target_generation_) {
        target_[v] = 0;
        --remaining;
      }
      return remaining > 0;
    });
    for (size_t i = 0; i < count; ++i) {
      const double d = paths_.distance(targets[i]);
      out[i] = d <= radius ? d : kInfinity;
    }
    return settled;
  }

  double distance(Index v) const { return paths_.distance(v); }

 private:
  ShortestPaths paths_;
  std::vector<std::uint32_t> target_;
  std::uint32_t target_generation_ = 0;
};

// A* from one source to one target, guided by a lower bound h(v) of the distance from v
// to the target (admissible and consistent: Euclidean distance, landmark bounds). State is
// reused across searches, as in BoundedDijkstra.
class AStarSearch {
 public:
  explicit AStarSearch(const SurfaceGraph& g) : g_(g), state_(g.begin.size() - 1) {}

  // The distance from s to t, or +inf if it exceeds the radius; adds the vertices it
  // settles to *settled, if given. With `max_settled`, a search that settles that many
  // vertices without reaching t stops and returns +inf with *bound set to a lower bound of
  // the distance (the smallest key left: every path not yet explored is at least as long).
  template <class LowerBound>
  double run(Index s, Index t, const LowerBound& h, double radius = kInfinity,
             std::int64_t* settled = nullptr,
             std::int64_t max_settled = std::numeric_limits<std::int64_t>::max(),
             double* bound = nullptr) {
    std::int64_t count = 0;
    ++generation_;
    heap_.clear();
    set(s, 0.0);
    heap_.push_back({h(s), 0.0, s});
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
      const Entry e = heap_.back();
      heap_.pop_back();
      if (e.f > radius) break;
      if (e.g > get(e.v)) continue;  // stale entry (the heuristic is not evaluated again)
      if (e.v == t) {
        if (settled) ++*settled;
        return e.g <= radius ? e.g : kInfinity;
      }
      if (count++ >= max_settled) {
        if (bound) *bound = e.f;
        return kInfinity;
      }
      if (settled) ++*settled;
      const Index k0 = g_.begin[e.v], k1 = g_.begin[e.v + 1];
      // The neighbours' states and bounds are cache misses on a large surface: ask for all
      // of them before the first is needed, so that they overlap.
      for (Index k = k0; k < k1; ++k) {
        __builtin_prefetch(&state_[g_.to[k]]);
        if constexpr (requires { h.prefetch(Index{}); }) h.prefetch(g_.to[k]);
      }
      for (Index k = k0; k < k1; ++k) {
        const Index w = g_.to[k];
        const double nd = e.g + g_.length[k];
        State& sw = state_[w];
        if (sw.stamp != generation_) {  // first reached: its bound, once per search
          sw = {kInfinity, h(w), generation_};
        } else if (nd >= sw.dist) {
          continue;
        }
        const double fw = nd + sw.h;
        if (fw > radius) continue;
        sw.dist = nd;
        heap_.push_back({fw, nd, w});
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
      }
    }
    return kInfinity;
  }

 private:
  struct State {
    double dist = kInfinity;
    double h = 0;  // the lower bound to the target, evaluated when first reached
    std::uint32_t stamp = 0;
  };
  // Heap entries carry g, so that a popped entry is recognised as stale without the
  // heuristic (a landmark bound reads two cache lines of the vertex's distances).
  struct Entry {
    double f, g;
    Index v;
    bool operator>(const Entry& o) const { return f > o.f || (f == o.f && v > o.v); }
  };
  double get(Index v) const { return state_[v].stamp == generation_ ? state_[v].dist : kInfinity; }
  void set(Index v, double d) { state_[v] = {d, 0.0, generation_}; }
  const SurfaceGraph& g_;
  std::vector<State> state_;
  std::uint32_t generation_ = 0;
  std::vector<Entry> heap_;
};

// Landmark lower bounds (ALT): by the triangle inequality |d(L, u) - d(L, v)| <= d(u, v)
// for every landmark L, a lower bound that, unlike the Euclidean one, sees that a pair
// across a thin gap is far apart on the surface. Admissible and consistent, so an A*
// guided by it pops its target exact. Stored as floats, interleaved per vertex (one cache
// line for 16 landmarks); the bound is shrunk by more than the float rounding so that it
// stays a lower bound.
class LandmarkTable {
 public:
  LandmarkTable() = default;
  LandmarkTable(const std::vector<std::vector<double>>& fields, Index n)
      : k_(static_cast<int>(fields.size())), d_(static_cast<size_t>(n) * fields.size()) {
    double largest = 0;
    for (int k = 0; k < k_; ++k)
      for (Index v = 0; v < n; ++v) {
        d_[static_cast<size_t>(v) * k_ + k] = static_cast<float>(fields[k][v]);
        if (std::isfinite(fields[k][v])) largest = std::max(largest, fields[k][v]);
      }
    slack_ = 4e-7 * largest;  // two float roundings of values up to `largest`
  }
  // Brings v's distances towards the cache (a hint; see AStarSearch::run).
  void prefetch(Index v) const {
    const float* a = d_.data() + static_cast<size_t>(v) * k_;
    for (int k = 0; k < k_; k += 16) __builtin_prefetch(a + k);
  }
  double bound(Index u, Index v) const {
    const float* a = d_.data() + static_cast<size_t>(u) * k_;
    const float* b = d_.data() + static_cast<size_t>(v) * k_;
    float m = 0;
    for (int k = 0; k < k_; ++k) m = std::max(m, std::abs(a[k] - b[k]));
    return std::max(0.0, (static_cast<double>(m) - slack_) * (1 - 1e-9));
  }

 private:
  int k_ = 0;
  std::vector<float> d_;
  double slack_ = 0;
};

// `count` landmarks by farthest-point sampling from vertex 0 (each the vertex farthest from
// those before; fewer if the graph runs out of distinct vertices), with their full
// Dijkstra distance fields.
inline LandmarkTable farthest_point_landmarks(const SurfaceGraph& graph, int count) {
  const Index n = static_cast<Index>(graph.begin.size()) - 1;
  std::vector<std::vector<double>> fields;
  std::vector<double> nearest(n, kInfinity);
  Index next = 0;
  ShortestPaths paths(graph);
  for (int k = 0; k < count && n > 0; ++k) {
    paths.clear();
    paths.add_source(next);
    paths.run();
    std::vector<double> d(n);
    for (Index v = 0; v < n; ++v) d[v] = paths.distance(v);
    Index far = 0;
    for (Index v = 0; v < n; ++v) {
      nearest[v] = std::min(nearest[v], d[v]);
      if (nearest[v] > nearest[far]) far = v;
    }
    fields.push_back(std::move(d));
    if (nearest[far] == 0) break;
    next = far;
  }
  return LandmarkTable(fields, n);
}

}  // namespace htloops
