// The side a closed component's triangles face, from the sign of the volume they enclose.
#pragma once

#include <string>

#include "htloops/mesh/component_mesh.hpp"

namespace htloops {

// Whether the triangles of the closed component `m` are wound so that their normals point
// out of the solid (validation makes the winding consistent, not outward): the sign of the
// enclosed volume, sum over triangles of det(a - o, b - o, c - o) / 6, in doubles with an
// error bound and exactly (CGAL::Mpzf) when the sum is within it. A component that
// encloses exactly no volume (a flat one: its two sides lie on each other, so it is not
// embedded) is refused: Error(SelfIntersection), "<name>: encloses no volume (...)". Both
// engines check it before anything else (TetGen crashes or runs for minutes on one).
bool wound_outward(const ComponentMesh& m, const std::string& name);

}  // namespace htloops
