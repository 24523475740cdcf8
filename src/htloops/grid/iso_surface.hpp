// Iso-surfaces of scalar volumes by marching tetrahedra on the Kuhn (Freudenthal)
// subdivision: each grid cube is split into 6 tets around its main diagonal
// (0,0,0)-(1,1,1), the same way in every cube, so the tets form a triangulation of the
// grid and the piecewise-linear level set is a closed 2-manifold by construction.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/io/scalar_volume.hpp"

namespace htloops {

struct IsoOptions {
  double iso = 0.5;
  bool inside_above = true;  // inside = {value >= iso} (true) or {value < iso} (false)
};

struct IsoStats {
  std::int64_t cut_edges = 0;      // grid (Kuhn) edges crossed by the surface = vertices
  std::int64_t inside_points = 0;  // grid points inside
  std::int64_t boundary_vertices = 0;  // vertices on edges to the padding layer
};

// The iso-surface of `volume` as a closed, manifold triangle mesh, every triangle wound
// counter-clockwise seen from outside (normals point from inside to outside).
//
// Rules (docs/design.md, "Iso-surfaces"):
//  * a point is inside iff value >= iso (--inside above) or value < iso (below): a value
//    exactly at the iso-value counts as above, as if the iso-value were iso - 0;
//  * one vertex per cut Kuhn edge (so the mesh is welded and watertight), placed by linear
//    interpolation clamped to [0.01, 0.99] of the edge, so no vertex lies on a grid point
//    and no triangle is degenerate;
//  * the volume is padded by one layer of outside points, so surfaces that reach the volume
//    boundary are closed there; vertices on edges to the padding lie halfway (half a voxel
//    beyond the boundary);
//  * quads (two inside, two outside corners) are split along the diagonal at their
//    smallest vertex id;
//  * every component is kept.
// Positions are world coordinates: origin + direction * (index .* spacing).
// `vertex_edges`, if given, receives for each vertex the Kuhn edge it lies on, as
// (padded point index) * 7 + direction - 1 (direction bits: 1 = +x, 2 = +y, 4 = +z; padded
// index i + (nx + 2) * (j + (ny + 2) * k) of unpadded point (i - 1, j - 1, k - 1)).
TriangleMesh extract_iso_surface(const ScalarVolume& volume, const IsoOptions& options,
                                 IsoStats* stats = nullptr,
                                 std::vector<std::int64_t>* vertex_edges = nullptr);

// The two ends of the Kuhn edge a `vertex_edges` entry names, in unpadded grid coordinates
// of a volume of `dims` points (-1 and dims[k] are the padding layer); `a` is the lower end.
struct KuhnEdgeEnds {
  std::array<std::int64_t, 3> a, b;
};
KuhnEdgeEnds kuhn_edge_ends(const std::array<std::int64_t, 3>& dims, std::int64_t code);

}  // namespace htloops
