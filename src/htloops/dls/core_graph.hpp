// Core graphs of the inside and the outside of one surface component, and their knots
// (sections 5 and 8.1 of the DLS paper): the Voronoi diagram of the surface vertices, the
// 2-complexes of Voronoi facets on each side, collapsed to graphs, maximum spanning trees
// by geodesic size, and one knot K_i per edge left out of the tree.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/dls/collapse_order.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops::dls {


struct Knot {
  std::vector<Point> polyline;   // closed: the last point joins the first
  double size = 0;               // geodesic size of the edge that closes it (its smallest)
  // Input vertex ids of the Delaunay triangle dual to that edge (the paper's base points).
  std::array<Index, 3> base_triangle{};
};

struct CoreGraph {
  // The side's Voronoi 2-complex: vertices, edges and facets that lie on this side.
  Index complex_vertices = 0, complex_edges = 0, complex_facets = 0;
  Index facets_left = 0;          // facets no collapse removed (0 on success)
  Index pockets_punctured = 0;    // closed 2-cycles met when stuck, one facet removed each
  Index facets_pierced = 0;       // facets whose edges are on this side but the surface crosses them
  Index skeleton_vertices = 0, skeleton_edges = 0;  // after collapsing free edges
  Index nodes = 0, graph_edges = 0;  // the graph: nodes of degree > 2 and chains between them
  Index graph_components = 0;
  int cycle_rank = 0;
  // The skeleton (for pictures and tests): points and edges, with each edge's geodesic size.
  std::vector<Point> points;
  std::vector<std::array<Index, 2>> edges;
  std::vector<double> edge_size;
  std::vector<Knot> knots;
};

struct CoreGraphs {
  Index component = 0;
  int genus = 0;
  // 0: the surface vertices; 1, 2: each triangle split 4^L ways; 3: level 2 plus, on
  // triangles next to a thin wall or gap (longest edge > 4x the thickness along the
  // normal), a finer bisection and the mirror points of its samples across the gap.
  int sample_level = 0;
  Index thin_triangles = 0;      // level 3: the triangles refined and mirrored
  Index samples = 0;             // points of the Delaunay triangulation
  Index delaunay_tets = 0;
  Index voronoi_inside = 0, voronoi_outside = 0, voronoi_on_surface = 0;  // Voronoi vertices
  CoreGraph inside, outside;
  // lk(K^I_i, K^O_j); a g x g matrix of determinant +-1 certifies that the inside knots are
  // a basis of H1(I) and the outside knots one of H1(O) (Alexander duality: the linking
  // pairing H1(I) x H1(O) -> Z is perfect).
  std::vector<std::vector<std::int64_t>> knot_linking;
  std::int64_t knot_linking_determinant = 0;
  // Empty if the knots are certified; otherwise why the DLS engine cannot answer here.
  std::string problem;
  // Medial geodesic function: distinct surface vertex pairs searched, vertices settled.
  std::int64_t mgf_pairs = 0, mgf_settled = 0;
  std::int64_t mgf_capped = 0;  // pairs farther than kMgfReach x their lower bound: keyed by that cap
  std::map<std::string, double> seconds;
};

// Tries the surface vertices, then denser samples of the surface (levels 1..max_level,
// from min_level:
// the points of barycentric coordinates (i,j,k)/2^L of every triangle; level 3: level 2
// plus samples across thin walls, see sample_level; a uniform level of more than 200k
// samples is skipped, level 3 then builds on the last uniform level tried) until the knots are certified. Throws Error(Internal) only on a bug; a surface the method cannot handle gives
// a non-empty `problem` instead, saying what each level found.
// strict: the paper's condition, cycle rank == g on both sides. Otherwise a larger cycle
// rank is allowed, and g knots per side are chosen whose g x g linking matrix is unimodular.
// pierce_test: a facet all of whose edges are on a side is kept only if the surface misses
// it too (a fan of exact triangle tests; off by default: on cheese no inside facet is
// pierced and the pierced outside facets are exactly the punctured pockets).
// Core graphs and linking numbers are those of an embedded surface: Error(SelfIntersection)
// for a component that is flat (encloses no volume) or intersects itself (CGAL's exact
// test), named "<name> (component c)". Run before compute_core_graphs: on such a surface
// the knots never certify, and denser samples were tried for minutes.
void refuse_unembedded(const Surface& surface, Index component, const std::string& name);

CoreGraphs compute_core_graphs(const Surface& surface, Index component, int max_level = 3,
                               bool strict = false,
                               CollapseOrder order = CollapseOrder::Geodesic,
                               int min_level = 0, bool pierce_test = false);

}  // namespace htloops::dls
