// Repair on request: the fixable defects of real scans and CAD exports, each
// counted, so that validate_surface() then accepts the mesh. What repair cannot fix
// (edges on more than two faces, a non-orientable component, self-intersections) is left
// to the usual errors and exit codes.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

struct RepairOptions {
  // Vertices at most this far apart (Euclidean) become one; 0: identical positions only.
  double weld_tolerance = 0;
  // Holes with at most this many boundary edges are filled (triangulated, refined and
  // faired by CGAL); larger ones are left open (and validation refuses them). 0: none. A
  // scan's missing patch is a few hundred edges; filling and fairing one of 768 edges takes
  // seconds (bench/RESULTS.md, "Large holes"), so the bound keeps the time of one hole so.
  Index max_hole_edges = 1000;
  // Components (connected through shared vertices) with fewer faces are dropped.
  Index min_faces = 0;
};

// What repair_mesh() changed. Every count is a change; all zero: the mesh is as it was
// (vertex ids included).
struct RepairReport {
  Index welded_vertices = 0;         // vertices merged into another within the tolerance
  Index repeated_vertex_faces = 0;   // faces using one vertex twice (after welding): dropped
  Index duplicate_faces = 0;         // faces on the same vertices as an earlier face: dropped
  Index internal_wall_faces = 0;     // pairs of faces on the same vertices with opposite windings
                                     // whose edges are on four faces or more: the two sides of a
                                     // wall between two bodies, both dropped (the bodies merge)
  Index non_manifold_edges = 0;      // edges on more than two faces: their faces paired into
                                     // sheets (the endpoints are then split as pinched vertices)
  Index small_components = 0;        // components under min_faces: dropped
  Index small_component_faces = 0;   // their faces
  Index reoriented_faces = 0;        // faces re-wound to orient each component consistently
  Index non_manifold_vertices = 0;   // pinched vertices (several fans): split, each copy moved
                                     // 1% of the way into its own fan
  Index split_vertex_copies = 0;     // vertices added by splitting them
  Index zero_area_faces = 0;         // faces with collinear corners: removed by edge collapses/flips
  Index holes_filled = 0;
  Index hole_faces_added = 0;
  Index hole_vertices_added = 0;
  Index holes_left_open = 0;         // holes with more than max_hole_edges edges
  Index largest_hole_left_open = 0;  // edges of the largest of them
  Index lone_triangles_left = 0;     // components of one triangle: not filled (it would be
                                     // the same triangle reversed); min_faces drops them
  Index unreferenced_vertices_dropped = 0;  // vertices on no face (after the above): dropped

  // Every count with its name, in the order above (for reports and messages).
  std::vector<std::pair<std::string, Index>> counts() const;
  // Whether anything changed (vertex ids are then those of the repaired mesh).
  bool changed() const;
};

// Repairs `mesh` in place, in this order: weld vertices; drop faces that use a vertex twice,
// duplicate faces and internal walls; drop components under min_faces; pair the faces around
// each edge on more than two faces into sheets; orient every component consistently; split
// non-manifold vertices (the endpoints of paired edges among them); remove zero-area faces;
// fill holes up to max_hole_edges; drop vertices on no face. Surviving vertices keep their
// order (ids shift down past dropped ones); added vertices and faces follow; added faces
// have source_face -1. Throws htloops::Error, prefixed by `name`, for what it cannot repair:
// NonManifold (an edge whose faces' windings do not alternate around it and that is not on
// two faces of each body that meets there), NonOrientable, Empty (nothing left),
// IndexOutOfRange.
//
// The sheets: around an edge on 2k faces, sorted by their angle about the edge, each face is
// paired with its neighbour on the side its body lies on (behind its outward normal; the
// mesh's signed volume says which winding is outward), which then winds the edge the other
// way. So bodies that touch along an edge, or at a vertex, come apart as separate closed
// surfaces, and a body folded onto itself along an edge opens there. Where the windings do
// not alternate (a body wound inside out among others), the faces are paired within each
// body (connected through edges on two faces), if each has two there.
RepairReport repair_mesh(TriangleMesh& mesh, const RepairOptions& options = {},
                         const std::string& name = "mesh");

}  // namespace htloops
