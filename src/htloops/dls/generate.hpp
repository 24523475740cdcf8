// Generation (sections 7 and 8.2 of the DLS paper): for each knot K_i, a system of 2g
// loops through a base point at K_i's smallest skeleton edge (the Erickson-Whittlesey
// greedy system: shortest-path tree from the point, maximum spanning cotree by loop
// length), its linking matrix A with all knots, and J_i = sum_j (A^-1)_ij l_j, which links
// K_i once and no other knot: a handle loop for an inside knot, a tunnel loop for an
// outside one (Theorems 3 and 4). When one l_j already has that property it is taken
// as it is (the shortcut of section 8.2).
#pragma once

#include <string>

#include "htloops/dls/core_graph.hpp"
#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops::dls {

// The loops of component sc from its certified core graphs g (cl.loops, appends to
// cl.volume_method, cl.seconds["dls_generation"]).
void generate_loops_dls(const Surface& surface, const SurfaceComponent& sc, const CoreGraphs& g,
                        ComponentLoops& cl);

// Throws Error(NotGraphRetractable) when a component's core graphs cannot be certified.
LoopSet compute_loops_dls(const Surface& surface, const std::string& name,
                          CollapseOrder order = CollapseOrder::Geodesic);

}  // namespace htloops::dls
