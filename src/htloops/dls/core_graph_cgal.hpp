// Internal to the DLS engine's core graphs (dls/core_graph.hpp), not installed: the CGAL
// types of its Voronoi diagram (a Delaunay triangulation of samples of the surface, the
// surface as a mesh with an AABB tree for side and crossing tests) and the stages that
// take them: the Voronoi complex of each side (core_graph_voronoi.cpp) and the samples of
// the surface (core_graph_sampling.cpp). Apart from core_graph_internal.hpp so that the
// stages without CGAL do not compile its triangulation and tree.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "htloops/core/vec.hpp"
#include "htloops/dls/cgal.hpp"
#include "htloops/dls/core_graph_internal.hpp"

namespace htloops::dls::detail {

using Vb = CGAL::Triangulation_vertex_base_with_info_3<Index, Kernel>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<Index, Kernel,
                                                     CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
using Mesh = CGAL::Surface_mesh<KPoint>;
using SideOf = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;
using Tree = SideOf::AABB_tree;

inline Point to_point(const KPoint& p) { return {p.x(), p.y(), p.z()}; }

// The Delaunay cells in iteration order (each cell's info() set to its index there) and
// the Voronoi vertex of each: the finite cells 0..finite_cells-1, the infinite ones the
// vertex at infinity (finite_cells).
struct DelaunayCells {
  std::vector<Delaunay::Cell_handle> cells;
  std::vector<Index> vertex;
};

DelaunayCells number_cells(const Delaunay& dt, Voronoi& vor);

// The Voronoi vertices: circumcentres, and the side of the surface each lies on (the
// vertex at infinity is outside), counted in `out`.
void locate_voronoi_vertices(const Delaunay& dt, const DelaunayCells& dc, const SideOf& side_of,
                             Voronoi& vor, CoreGraphs& out);

// The Voronoi edges, one per Delaunay facet (between the Voronoi vertices of its two
// cells, the finite one first), with their sides. Returns the edge of facet i of cell c
// at 4 c + i.
std::vector<Index> voronoi_edges(const DelaunayCells& dc, const std::vector<Point>& samples,
                                 const Tree& tree, const Routing& routing, Voronoi& vor);

// Whether a Voronoi facet misses the surface (a thin tube or wall can pierce a facet
// without touching its edges; such a facet spans a hole of its side and would kill the
// cycle around it). The facet is tested as a fan of triangles over its Voronoi vertices; a
// facet through infinity is cut far out (beyond the routing sphere, where it misses the
// surface): its rays go out to distance T, with one more point on their bisector.
class FacetPierceTest {
 public:
  FacetPierceTest(const Voronoi& vor, const Routing& routing, const Tree& tree)
      : vor_(vor), tree_(tree) {
    double far_radius = routing.rho;
    for (Index v = 0; v < vor.finite_cells; ++v)
      if (vor.side[v] != kNone)
        far_radius = std::max(far_radius, norm(sub(vor.centre[v], routing.centre)));
    far_t_ = 4 * (routing.rho + far_radius);
  }

  // ring: the facet's Voronoi edges around it; ring_vertex[k]: the Voronoi vertex before
  // ring edge k.
  bool misses_surface(const std::vector<Index>& ring, const std::vector<Index>& ring_vertex);

 private:
  const Voronoi& vor_;
  const Tree& tree_;
  double far_t_ = 0;
  std::vector<Point> polygon_;  // reused from facet to facet
};

// The Voronoi facets (duals of finite Delaunay edges) of each side: those all of whose
// edges are on the side (and, with check_facets, that the surface misses), with their
// rings of edges, Euclidean ties and dual samples; the pierced ones counted in `out`.
void voronoi_facets(const Delaunay& dt, const DelaunayCells& dc, const std::vector<Index>& edge_of,
                    bool check_facets, FacetPierceTest& pierce, Voronoi& vor, CoreGraphs& out);

// The samples of the surface (core_graph_sampling.cpp).

// The surface vertices, then for level L >= 1 the points of barycentric coordinates
// (i, j, k) / 2^L on every triangle (each edge's and each triangle's interior points once).
void refine_samples(const ComponentMesh& cm, int level, std::vector<Point>& samples,
                    std::vector<Index>& rep);

// Local thickness of the solid and of the space around it at each triangle: the distance
// along the normal, both ways, to the first other triangle hit, from the centroid and from
// the points halfway between it and each corner (the smallest of these; infinity if every
// ray escapes). The sampling theorems the paper relies on need samples dense relative to
// the local feature size, which is at most half this thickness.
std::vector<double> triangle_thickness(const ComponentMesh& cm, const Tree& tree);

// Sample level kAdaptiveLevel: the uniform level kAdaptiveBase plus, on every triangle
// whose longest edge exceeds kThinSpacing x its thickness, its bisection down to that
// spacing and the mirror points of those samples across the thin wall or gap.
constexpr int kAdaptiveLevel = 3;
constexpr int kAdaptiveBase = 2;
constexpr double kThinSpacing = 4.0;
// A uniform level past this many samples is not tried: the thin-wall level goes next,
// on the last uniform level tried (cheese: 8893 vertices, level 2 has 142k samples and
// the thin-wall level on it certifies; cheese_subdiv2, the same shape with 142k
// vertices, would reach 2.3M samples at level 2, and its level 0 has cheese's density).
constexpr Index kUniformMaxSamples = 200000;

// The number of samples of uniform level L: the vertices, 2^L - 1 points per edge and the
// interior points of each triangle's grid (refine_samples).
std::int64_t uniform_sample_count(const ComponentMesh& cm, int level);

// The thin-wall level is not tried past about this many samples (its base level and the
// bisection points; cheese_subdiv2 certifies with 1056559 in 2.7 GB): a surface far
// thinner than its triangles (a torus flattened to 1e-12 of its size) would need 10^24
// samples, and took all memory before this bound.
constexpr double kAdaptiveMaxSamples = 2.5e6;

// About how many points adaptive_samples' bisection adds: 2 area / spacing^2 on each
// thin triangle (the mirror points not counted).
double thin_sample_estimate(const ComponentMesh& cm, const std::vector<double>& thickness);

// Adaptive samples: the uniform level `base` everywhere, and where the surface is thin
// next to a triangle (spacing > kThinSpacing x its thickness) the vertices of its longest-
// edge bisection down to edges of at most that length (about 2 area / spacing^2 points,
// also on slivers). Midpoints are computed from the edge's ends in a fixed order, so a
// shared edge bisected from both sides gives the same points; duplicates are dropped.
void adaptive_samples(const ComponentMesh& cm, const Tree& tree, const std::vector<double>& thickness, int base,
                      std::vector<Point>& samples, std::vector<Index>& rep,
                      Index& refined);

}  // namespace htloops::dls::detail
