// The linking form of a closed surface component: V(a, b) = lk(a, b+) mod 2, b+ being b
// pushed off the surface to the outside, for a family of surface cycles, exactly.
//
// The push-off is linear on chains (docs/design.md, "The linking engine"): every edge e is
// pushed to a path p(e) that runs through the interior of one face next to e, lifted off it
// by an infinitesimal, and every vertex w to a point above one face of its star; around w,
// p(e) turns through the faces of the star to that point. So V = C^T X C, where C says
// which cycles hold which edge and X(e, e') counts (mod 2) the crossings, seen along a
// generic direction d, where edge e passes above p(e'). For edges without a common vertex
// this is the crossing of e and e' themselves; for edges that share one, a few exact
// predicates on symbolic points. The intersection form Omega on the surface comes out of
// the same construction combinatorially, and V + V^T = Omega is the first check.
#pragma once

#include <cstdint>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/topology/z2.hpp"
#include "htloops/mesh/component_mesh.hpp"

namespace htloops::linking {

struct LinkingForm {
  int size = 0;              // number of cycles
  std::vector<Z2Vec> V;      // V[i] holds j iff lk(z_i, z_j+) = 1 mod 2
  std::vector<Z2Vec> omega;  // omega[i] holds j iff z_i . z_j = 1 on the surface, mod 2
  Point direction{0, 0, 0};   // the projection direction used
  int directions_tried = 0;   // directions tried (the others had a degenerate projection)
  std::int64_t union_edges = 0;     // distinct edges over all cycles
  std::int64_t far_tests = 0;       // exact crossing tests of edges without a common vertex
  std::int64_t far_crossings = 0;   // ... that cross in projection
  std::int64_t near_tests = 0;      // tests of an edge against a pushed path next to it
};

// `cycles` are lists of local edge ids (a Z/2 chain each: an edge listed twice cancels);
// each must be a cycle. Same result for any thread count.
LinkingForm compute_linking_form(const ComponentMesh& mesh,
                                 const std::vector<std::vector<Index>>& cycles, int threads = 1);

}  // namespace htloops::linking
