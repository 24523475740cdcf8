// Detection (section 7, Theorem 3 of the DLS paper): a loop on a graph-retractable surface
// is a handle iff it links some inside knot and no outside knot, a tunnel iff it links
// some outside knot and no inside knot. (A handle is trivial in H1(I) = H1(S^3 \ O-core),
// i.e. links no outside knot, and nontrivial in H1(O) = H1(S^3 \ I-core), i.e. links an
// inside knot.)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "htloops/dls/core_graph.hpp"
#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops::dls {

struct DlsLoopClass {
  LoopClassKind kind = LoopClassKind::Neither;       // Theorem 3 with integer linking numbers
  LoopClassKind kind_mod2 = LoopClassKind::Neither;  // the same rule with linking numbers mod 2 (classes over Z/2, as
                          // the exact classifier and the referee count a walk's edges)
  Index component = -1;
  std::vector<std::int64_t> inside_linking, outside_linking;  // lk(loop, K^I_i), lk(loop, K^O_i)
};

// Core graphs of every component that one of `loops` lies on (others are skipped: their
// entry has an empty `problem` and no knots). Throws Error(NotGraphRetractable) naming the
// component when its core graphs cannot be certified, Error(Malformed) when a walk is not
// along mesh edges or spans two components.
std::vector<CoreGraphs> core_graphs_for(const Surface& surface,
                                        const std::vector<std::vector<Index>>& loops,
                                        const std::string& name);

std::vector<DlsLoopClass> classify_loops_dls(const Surface& surface,
                                             const std::vector<CoreGraphs>& graphs,
                                             const std::vector<std::vector<Index>>& loops);

// The component a closed walk of input vertex ids lies on; throws Error(Malformed).
Index walk_component(const Surface& surface, const std::vector<Index>& walk, size_t which);

}  // namespace htloops::dls
