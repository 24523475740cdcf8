#include "htloops/topology/shorten.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "htloops/topology/walk.hpp"

namespace htloops {
namespace {

struct State {
  Index vertex;
  std::uint64_t fingerprint;
  double dist;
  Index prev;       // previous state, -1 at the start
  Index next_same;  // next state of the same vertex
};

}  // namespace

LoopShortener::LoopShortener(const ComponentMesh& mesh, const SurfaceGraph& graph,
                             const SurfaceHomology& homology,
                             const std::vector<std::uint64_t>& fingerprints, ShortenOptions options)
    : m_(mesh), g_(graph), h_(homology), fp_(fingerprints), o_(options),
      band_(graph), state_stamp_(mesh.num_vertices(), 0), first_state_(mesh.num_vertices(), -1) {}

std::vector<Index> LoopShortener::shortest_through(Index start, std::uint64_t target) {
  using Item = std::pair<double, Index>;
  // Dijkstra over (vertex, fingerprint) in the band, from (start, 0) to (start, target).
  ++state_gen_;
  std::vector<State> states;
  auto find_or_add = [&](Index v, std::uint64_t f, double d, Index prev) -> Index {
    if (state_stamp_[v] != state_gen_) {
      state_stamp_[v] = state_gen_;
      first_state_[v] = -1;
    }
    int count = 0;
    for (Index s = first_state_[v]; s != -1; s = states[s].next_same, ++count)
      if (states[s].fingerprint == f) {
        if (d < states[s].dist) {
          states[s].dist = d;
          states[s].prev = prev;
          return s;
        }
        return -1;
      }
    if (count >= o_.states_per_vertex) return -1;
    states.push_back({v, f, d, prev, first_state_[v]});
    first_state_[v] = static_cast<Index>(states.size() - 1);
    return first_state_[v];
  };
  std::priority_queue<Item, std::vector<Item>, std::greater<>> sheap;
  sheap.push({0.0, find_or_add(start, 0, 0.0, -1)});
  Index found = -1;
  while (!sheap.empty()) {
    const auto [d, s] = sheap.top();
    sheap.pop();
    if (d > states[s].dist) continue;
    const Index v = states[s].vertex;
    const std::uint64_t f = states[s].fingerprint;
    if (v == start && f == target && s != 0) {
      found = s;
      break;
    }
    for (Index k = g_.begin[v]; k < g_.begin[v + 1]; ++k) {
      const Index w = g_.to[k];
      if (!band_.reached(w)) continue;
      const Index t = find_or_add(w, f ^ fp_[g_.edge[k]], d + g_.length[k], s);
      if (t >= 0) sheap.push({d + g_.length[k], t});
    }
  }
  if (found < 0) return {};
  std::vector<Index> loop;
  for (Index s = found; s != -1; s = states[s].prev) loop.push_back(states[s].vertex);
  loop.pop_back();  // the start appears at both ends
  std::reverse(loop.begin(), loop.end());
  return loop;
}

std::vector<Index> LoopShortener::shorten(std::vector<Index> walk) {
  if (walk.size() < 3) return walk;
  const Z2Vec cls = h_.sparse_coordinates(walk_edges(m_, walk));
  for (int round = 0; round < o_.rounds; ++round) {
    const std::vector<Index> edges = walk_edges(m_, walk);
    std::uint64_t target = 0;
    for (Index e : edges) target ^= fp_[e];
    const double length = walk_length(m_, walk);
    const double radius = o_.band_edges * length / static_cast<double>(walk.size());
    std::vector<Index> best = walk;
    double best_length = length;
    // The band: vertices within `radius` of the walk (multi-source Dijkstra).
    band_.clear();
    for (Index v : walk) band_.add_source(v);
    band_.run(radius);
    const size_t tries = std::min<size_t>(static_cast<size_t>(o_.start_vertices), walk.size());
    for (size_t t = 0; t < tries; ++t) {
      const Index start = walk[t * walk.size() / tries];
      std::vector<Index> candidate = shortest_through(start, target);
      if (candidate.size() < 3) continue;
      const double l = walk_length(m_, candidate);
      if (l < best_length - 1e-12 * length &&
          h_.sparse_coordinates(walk_edges(m_, candidate)) == cls) {
        best = std::move(candidate);
        best_length = l;
      }
    }
    if (best_length >= length - 1e-9 * length) break;
    walk = std::move(best);
  }
  return walk;
}

}  // namespace htloops
