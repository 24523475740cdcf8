// Persistence pairing over Z/2 for one side (inside or outside) of the volume complex:
// steps 2 and 3 of section 5.1 of Dey, Li, Sun, Cohen-Steiner 2008 ("HanTun").
//
// The filtration is the surface, then this side's edges and triangles. Surface classes
// that this side's triangles kill are handle loops (inside) or tunnel loops (outside).
// Each side is paired in its own filtration (surface, then that side only), so a tunnel
// loop is a boundary in O itself and a handle loop in I itself.
#pragma once

#include <cstdint>
#include <vector>

#include "htloops/topology/surface_homology.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/complex/skeleton.hpp"

namespace htloops {

// Step 1 of the paper done literally: the reduced columns of the surface triangles (in
// triangle order, rows in surface edge order), by pivot. Only needed with Refinement 1
// off; the default path replaces it by tree-cotree coordinates.
struct SurfaceReduction {
  std::vector<std::vector<Index>> column_of_pivot;  // per surface edge; empty if unpaired
  std::int64_t column_additions = 0;
};
SurfaceReduction reduce_surface(const ComponentMesh& mesh);

struct SidePairingOptions {
  // Filtration value of every skeleton edge (e.g. its geodesic size); empty = index order.
  // A triangle enters at the largest value of its edges.
  const std::vector<double>* edge_size = nullptr;
  // Refinement 1 off: instead of the first column that lies on the surface, output the
  // fully reduced column (the paper's Step 2/3 loop), reduced further with these columns.
  const SurfaceReduction* full_reduction = nullptr;
};

struct KilledLoop {
  std::vector<Index> surface_edges;  // local edge ids of the component mesh (a Z/2 cycle)
  double death = 0;                  // filtration value of the triangle that killed it
};

struct SidePairingResult {
  std::vector<KilledLoop> loops;     // exactly g, in the order they were killed
  Index side_edges = 0;
  Index side_triangles = 0;
  Index positive_triangles = 0;      // found by the dual union-find, never reduced
  Index reduced_triangles = 0;       // columns reduced before the g-th class died
  std::int64_t column_additions = 0;
};

SidePairingResult pair_side(const Skeleton& skeleton, const VolumeComplex& complex,
                            const SurfaceHomology& homology, Index num_surface_edges, Side side,
                            int genus, const SidePairingOptions& options = {});

}  // namespace htloops
