// Exact classification of given loops as handle, tunnel or neither, from the subspaces
// the HanTun pairing finds: H1(M) = ker(H1(M) -> H1(I)) (+) ker(H1(M) -> H1(O)), spanned by
// the g handle and the g tunnel loops of each component. A loop is a handle loop iff its
// class lies in the first, a tunnel loop iff in the second (Definitions 1 and 2 of the
// HanTun paper). No core graph is needed, and surfaces need not be graph-retractable.
#pragma once

#include <string>
#include <vector>

#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

struct LoopClass {
  LoopClassKind kind = LoopClassKind::Neither;
  Index component = -1;
  bool trivial = false;          // null-homologous on the surface (then kind is "neither")
  // The class as a sum of the reference loops of its component (indices into that
  // component's handle loops and tunnel loops, in the reference's order).
  std::vector<int> handle_part, tunnel_part;
};

// `loops` are closed walks of input vertex ids. Throws Error(Malformed) naming the loop
// and the step when a walk is not along mesh edges or spans two components.
std::vector<LoopClass> classify_loops(const Surface& surface, const LoopSet& reference,
                                      const std::vector<std::vector<Index>>& loops);

}  // namespace htloops
