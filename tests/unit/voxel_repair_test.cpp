// Repair by voxels (grid/voxel_repair.hpp): overlapping bodies become their union, a closed,
// manifold, embedded surface; what encloses nothing is refused as empty.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "htloops/core/errors.hpp"
#include "htloops/grid/voxel_repair.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {
namespace {

// An axis-aligned box as 12 outward triangles, appended to `m`.
void add_box(TriangleMesh& m, const Point& lo, const Point& hi) {
  const auto base = static_cast<Index>(m.vertices.size());
  for (int c = 0; c < 8; ++c)
    m.vertices.push_back({c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({base + q[0], base + q[1], base + q[2]});
    m.triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
  m.source_face.resize(m.triangles.size(), -1);
  m.source_line.resize(m.triangles.size(), 0);
}

TEST(VoxelRepair, OverlappingBoxesBecomeTheirUnion) {
  if (!voxel_repair_available()) GTEST_SKIP() << "built without OpenVDB";
  TriangleMesh m;
  add_box(m, {0, 0, 0}, {2, 1, 1});
  add_box(m, {1, 0.25, 0.25}, {3, 0.75, 1.5});  // crosses the first one's walls
  VoxelRepairReport report;
  VoxelRepairOptions options;
  options.voxel_size = 0.1;
  const TriangleMesh out = voxel_repair(m, options, "boxes", &report);
  const Surface s = validate_surface(out, "boxes");  // closed, manifold, no coincident vertices
  ASSERT_EQ(s.components.size(), 1u);
  EXPECT_EQ(s.components[0].genus, 0);
  EXPECT_EQ(report.voxel_size, 0.1);
  // The first box's corner inside the second one is the farthest input vertex from the
  // union's surface; none is farther than the overlap's depth.
  EXPECT_GT(report.max_distance, 0.1);
  EXPECT_LT(report.max_distance, 0.6);
  EXPECT_LE(report.mean_distance, report.max_distance);
}

TEST(VoxelRepair, WhatEnclosesNothingIsRefused) {
  if (!voxel_repair_available()) GTEST_SKIP() << "built without OpenVDB";
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  flat.triangles = {{0, 1, 2}};
  try {
    voxel_repair(flat, {}, "flat");
    ADD_FAILURE() << "a lone triangle was made a solid";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Empty);
    EXPECT_NE(std::string(e.what()).find("found no solid"), std::string::npos) << e.what();
  }
  TriangleMesh point;
  point.vertices = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
  point.triangles = {{0, 1, 2}};
  EXPECT_THROW(voxel_repair(point, {}, "point"), Error);
  VoxelRepairOptions zero;
  zero.voxel_size = 0;
  try {
    voxel_repair(flat, zero, "flat");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
  }
}

}  // namespace
}  // namespace htloops
