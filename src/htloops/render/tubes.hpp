// Triangle meshes for the pictures, independent of any graphics API: tubes around closed
// polylines and per-vertex normals of the surface.
#pragma once

#include <cstdint>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

struct TubeMesh {
  std::vector<Point> positions;    // #P
  std::vector<Point> normals;      // #P, unit, outward
  std::vector<std::uint32_t> triangles;  // 3 ids per triangle, counter-clockwise from outside
};

// Appends to `out` a closed tube of the given radius around the closed polyline `centres`
// (the last point joins the first), `sides` vertices per ring. Joints are mitred (the ring
// in the bisecting plane, stretched so the tube keeps its width through the bend) and the
// frame is parallel-transported with its closing twist spread over the loop, so the tube
// neither pinches nor twists; at sharp turns (over 100 degrees, e.g. a walk going back
// along its edge) a sphere covers the joint.
void append_tube(const std::vector<Point>& centres, double radius, int sides, TubeMesh& out);

// Area-weighted unit normals per vertex (zero for vertices on no triangle).
std::vector<Point> vertex_normals(const TriangleMesh& mesh);

// Per corner (3 per triangle), the area-weighted average of the normals of the triangles
// around that vertex within `crease_degrees` of this triangle's: smooth on curved parts,
// sharp along the creases of mechanical parts.
std::vector<Point> corner_normals(const TriangleMesh& mesh, double crease_degrees = 55);

}  // namespace htloops
