// Shortening loops within their homology class: better than the paper's loops, which are
// the first surface cycles of a reduction and zigzag within the band they close.
#pragma once

#include <cstdint>
#include <vector>

#include "htloops/topology/surface_graph.hpp"
#include "htloops/topology/surface_homology.hpp"

namespace htloops {

struct ShortenOptions {
  int rounds = 3;         // bands around the improved loop
  int start_vertices = 8; // loops through this many vertices of the walk are tried
  double band_edges = 6;  // band radius, in mean edge lengths of the walk
  int states_per_vertex = 4;
};

// Shortest closed walks in the same class of H1(M; Z/2) as `walk`, through a few of its
// vertices, within a band around it: a Dijkstra over (vertex, class fingerprint) states,
// i.e. over the cover of the band that unwraps the loop's class. The class is unchanged
// (confirmed exactly), so a handle loop stays a handle loop, a tunnel loop a tunnel loop,
// and a basis stays a basis; the result is never longer than the input.
class LoopShortener {
 public:
  LoopShortener(const ComponentMesh& mesh, const SurfaceGraph& graph,
                const SurfaceHomology& homology, const std::vector<std::uint64_t>& fingerprints,
                ShortenOptions options = {});
  std::vector<Index> shorten(std::vector<Index> walk);

 private:
  // The shortest closed walk from start with this class fingerprint within band_.
  std::vector<Index> shortest_through(Index start, std::uint64_t target);
  const ComponentMesh& m_;
  const SurfaceGraph& g_;
  const SurfaceHomology& h_;
  const std::vector<std::uint64_t>& fp_;
  ShortenOptions o_;
  // Per-vertex scratch, reused across calls (stamped instead of cleared).
  ShortestPaths band_;  // the vertices near the walk
  std::vector<std::uint32_t> state_stamp_;
  std::vector<Index> first_state_;
  std::uint32_t state_gen_ = 0;
};

}  // namespace htloops
