// The volume complex K of a Delaunay surface: when every triangle of the
// surface is a face of the 3D Delaunay triangulation of its vertices and the 8 corners of
// the padded box, that triangulation is K. No constrained tetrahedralization (TetGen), no
// Steiner points. The test costs one Delaunay triangulation; when it fails, the caller
// falls back to TetGen (build_complex_delaunay_or_tetgen).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/complex/volume_complex.hpp"

namespace htloops {

// K = the Delaunay triangulation (CGAL, exact predicates) of `points` followed by the 8
// corners of padded_box_corners(points, options.box_padding): its hull is the box, so every
// tet is finite; points are in that order; labels from label_sides; method "delaunay
// (CGAL)". Returns nullopt, with `why` set to one line ("not a Delaunay subcomplex: N of M
// triangles are not Delaunay faces, first at vertices a b c"), when some surface triangle is
// not a face. With co-spherical points the Delaunay triangulation is not unique: the one
// CGAL's symbolic perturbation picks decides, so a surface that is a subcomplex of another
// may be refused. That is only a fallback, never a wrong K. Note that the box corners can
// also take a triangle out: one on the hull of `points` whose empty spheres all reach past
// the box. `vertex_ids`, if given, names the points in messages.
std::optional<VolumeComplex> build_complex_delaunay(const std::vector<Point>& points,
                                                   const std::vector<Triangle>& triangles,
                                                   const std::string& name,
                                                   const ComplexOptions& options, std::string& why,
                                                   const std::vector<Index>* vertex_ids = nullptr);

// A quick, sampled, necessary test: false (with `why`) when one of up to `sample` evenly
// spread surface triangles has no empty sphere through its corners already among the
// surface vertices near it (so it is not a Delaunay face); true otherwise, which proves
// nothing. The spheres through a triangle's corners have centres on its axis; each nearby
// vertex keeps the centre on one side of a threshold, and a triangle is refused when the
// thresholds leave no centre (by a relative margin of 1e-9, so rounding refuses nothing
// that is Delaunay). Costs a grid over the vertices and a few neighbours per sampled
// triangle: milliseconds where the triangulation takes seconds.
bool may_be_delaunay_surface(const std::vector<Point>& points,
                             const std::vector<Triangle>& triangles, std::string& why,
                             size_t sample = 4096, const std::vector<Index>* vertex_ids = nullptr);

// The Delaunay path, else build_complex_tetgen with the reason in `delaunay_fallback`; the
// Delaunay path's time (success or not) in `delaunay_seconds`. With `quick_rejection`,
// may_be_delaunay_surface runs first and a surface it refuses goes to TetGen at once (for
// `--volume-complex auto`, where most meshes are not Delaunay surfaces).
VolumeComplex build_complex_delaunay_or_tetgen(const std::vector<Point>& points,
                                              const std::vector<Triangle>& triangles,
                                              const std::string& name,
                                              const ComplexOptions& options = {},
                                              const std::vector<Index>* vertex_ids = nullptr,
                                              bool quick_rejection = false);

}  // namespace htloops
