// The volume complex K of one surface component: a tetrahedralization of a box around it in
// which every surface triangle is a face, with each tet labelled inside or outside.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

using Tet = std::array<Index, 4>;

struct VolumeComplex {
  // Points [0, num_surface_vertices) are the surface vertices, in the order given; then the
  // box corners and any Steiner points TetGen added (never on the surface).
  std::vector<Point> points;
  Index num_surface_vertices = 0;
  std::vector<Tet> tets;
  // neighbors[t][i]: the tet across the face opposite tets[t][i], or -1 on the box hull.
  std::vector<Tet> neighbors;
  // 1 for tets inside the surface, 0 outside. From adjacency alone: crossing a surface
  // triangle flips the side, and the tets on the box hull are outside.
  std::vector<std::int8_t> inside;
  // Bit i of surface_faces[t]: the face opposite tets[t][i] is a surface triangle. Set with
  // `inside` by label_sides, so that later passes need no triangle lookups.
  std::vector<std::uint8_t> surface_faces;
  std::string method;       // how K was built, e.g. "tetgen -pYMQFO0zJn"
  int attempts = 0;         // tetgen runs it took
  std::int64_t prefaulted_bytes = 0;  // heap the accepted TetGen run pre-faulted (ComplexOptions)
  double tetgen_seconds = 0;  // the accepted run's time in TetGen, in its child
  std::vector<std::string> notes;  // what failed before (for the report and stderr)
  // Why the Delaunay path (complex/delaunay_complex.hpp) was tried and not taken, else empty.
  std::string delaunay_fallback;
  double delaunay_seconds = 0;  // time of the Delaunay path's test when tried, else 0
};

struct ComplexOptions {
  double box_padding = 0.5;          // the box is the bounding box grown by this x its size
  // Per TetGen run, in seconds (infinity: no limit); empty: default_tetgen_timeout of the
  // surface's triangles.
  std::optional<double> tetgen_timeout_seconds;
  bool allow_perturbation = true;    // -Y on a copy moved by 1e-6 x shortest edge
  // TetGen strategies run this many at a time (each a process); the result is the same.
  int parallel_runs = 1;
  // ... but one at a time above this many triangles (each run may need gigabytes).
  size_t parallel_max_triangles = 600000;
  // A TetGen run that has both cores to itself pre-faults its heap on a second thread
  // (tetgen_volume.cpp, prefault_heap): same result, less of its time in page faults.
  bool prefault_thread = false;
  // TetGen's last step, Delaunay recovery (flips that make the recovered tetrahedralization
  // constrained Delaunay again), runs up to this many triangles and is left out above: K
  // need only contain the surface (the paper's section 3), and at a million faces the flips
  // are a quarter of TetGen's time while changing few tets (docs/design.md).
  size_t delaunay_recovery_max_triangles = 600000;
};

// TetGen's time limit per run when none is given: 10 s + 1 ms per surface triangle (10.5 s
// for 500 triangles, 110 s for 100k, 1010 s for 1M). TetGen takes well under a second up
// to 10k triangles and about 20 s at 1M on two shared cores (docs/design.md), so a run
// that reaches the limit has hung on a bad surface; a hang is then found in seconds on
// small inputs, not after half an hour.
inline double default_tetgen_timeout(size_t triangles) {
  return 10.0 + 1e-3 * static_cast<double>(triangles);
}

// `options` for a run with `threads` threads: with two or more, TetGen strategies race two
// at a time and a lone TetGen run pre-faults its heap on a second thread.
inline ComplexOptions with_threads(ComplexOptions options, int threads) {
  options.parallel_runs = std::max(options.parallel_runs, std::min(threads, 2));
  options.prefault_thread = options.prefault_thread || threads >= 2;
  return options;
}

// The 8 corners of the box around `points` grown by `padding` x its largest side (and a
// little more, relative to the coordinates' magnitude), corner i at (x, y, z) = (hi or lo
// by bits 0, 1, 2 of i). The box of both the TetGen and the Delaunay path.
std::array<Point, 8> padded_box_corners(const std::vector<Point>& points, double padding);

// Builds K for the closed surface given by `points` and `triangles` (ids into points).
// TetGen runs in a forked child process, so that an abort inside it cannot take the caller
// down; when a run fails or loses surface triangles, the next recovery strategy is tried.
// Throws Error(SelfIntersection) when TetGen reports intersecting triangles, and
// Error(VolumeFailed) when every strategy failed. `vertex_ids`, if given, names the points
// in messages (e.g. by their input ids).
VolumeComplex build_complex_tetgen(const std::vector<Point>& points,
                                  const std::vector<Triangle>& triangles,
                                  const std::string& name, const ComplexOptions& options = {},
                                  const std::vector<Index>* vertex_ids = nullptr);

// Labels tets inside/outside by flooding from the hull, flipping at surface triangles.
// Also checks that every surface triangle is a face of exactly two tets on opposite sides.
// Throws Error(VolumeFailed) naming the first missing triangle, Error(Internal) on an
// inconsistent labelling.
void label_sides(VolumeComplex& complex, const std::vector<Triangle>& triangles,
                 const std::string& name);

}  // namespace htloops
