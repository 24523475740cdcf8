// The volume complex K of an iso-surface component straight from the grid (the
// paper's section 1): the Kuhn tets of the padded grid around the component, those
// cut by the surface split into a tet and a prism or two prisms along it, and the prisms
// into tets. No TetGen: every surface triangle is a face of K by construction.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/complex/volume_complex.hpp"

namespace htloops {

// What the extraction knew: the volume, the rule, and each vertex's Kuhn edge (by global
// vertex id of the extracted mesh).
struct IsoGrid {
  const ScalarVolume* volume = nullptr;
  IsoOptions options;
  std::vector<std::int64_t> vertex_edges;
};

// K for `mesh`, one component of the mesh extract_iso_surface made with `grid`: the Kuhn
// tets of the padded grid points in the component's bounding box grown by one point
// (clamped to the padded grid). Points [0, mesh.num_vertices()) are the component's
// vertices, then the grid points of the box. Tets cut by other components stay whole.
// Prisms are split with every quadrilateral face cut along the diagonal at its smallest
// point id, which is what extract_iso_surface does for its quads, so neighbouring pieces
// agree. Labels come from label_sides. Throws Error(Internal) if the pieces do not fit.
VolumeComplex build_complex_grid(const IsoGrid& grid, const ComponentMesh& mesh,
                                const std::string& name);

// The rule of `--volume-complex auto`: the grid when its box has at most as many grid
// points as the component has triangles (or at most 100k points), else TetGen, whose
// complex adapts to the surface: in bench/RESULTS.md ("Iso-surfaces: grid against TetGen")
// the grid is faster at about half a grid point per triangle and TetGen at more than one.
bool prefer_grid_complex(const IsoGrid& grid, const ComponentMesh& mesh);

}  // namespace htloops
