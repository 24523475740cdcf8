// Shortening loops without changing their class: better than the paper's loops, which are
// the first surface cycles of a reduction and zigzag within the band they close.
#pragma once

#include <vector>

#include "htloops/loops/surface_graph.hpp"
#include "htloops/loops/surface_homology.hpp"

namespace htloops {

struct ShortenOptions {
  int max_passes = 8;
  int window = 256;  // longest stretch (in steps) that one shortcut replaces
};

// Repeatedly replaces a stretch of the closed walk by a shortest surface path between its
// ends, when that is shorter and the stretch and the path together bound on the surface
// (zero Z/2 coordinates). The class in H1(M; Z/2) is unchanged, so a handle loop stays a
// handle loop, a tunnel loop a tunnel loop, and a basis stays a basis.
std::vector<Index> shorten_walk(const ComponentMesh& mesh, const SurfaceGraph& graph,
                                const SurfaceHomology& homology, std::vector<Index> walk,
                                const ShortenOptions& options = {});

}  // namespace htloops
