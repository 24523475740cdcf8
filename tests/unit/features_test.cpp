// Features: the swept region around a loop.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "htloops/algorithms/features.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/io/write_mesh.hpp"
#include "htloops/hantun/hantun.hpp"
#include "synthetic.hpp"

namespace htloops {
namespace {

TEST(Features, TorusFeaturesAreBandsAroundTheirLoops) {
  // Each feature contains every face touching its loop; the tunnel's stops before the
  // outer equator.
  const Surface s = validate_surface(testing::make_torus(64, 16, 2.0, 0.3), "torus");
  const LoopSet loops = compute_loops_hantun(s, "torus");
  const FeatureSet fs = compute_features(s, loops);
  ASSERT_EQ(fs.features.size(), 2u);
  double total = 0;
  for (const Triangle& t : s.mesh.triangles) {
    const Point &a = s.mesh.vertices[t[0]], &b = s.mesh.vertices[t[1]], &c = s.mesh.vertices[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    total += 0.5 * std::hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]);
  }
  for (const Feature& f : fs.features) {
    EXPECT_GT(f.area, 0);
    EXPECT_LT(f.area, total);
    const Loop loop = loops.all_loops()[f.loop];  // a copy: all_loops() returns a temporary
    std::set<Index> faces(f.faces.begin(), f.faces.end());
    for (Index t = 0; t < static_cast<Index>(s.mesh.triangles.size()); ++t)
      for (Index v : s.mesh.triangles[t]) {
        if (std::find(loop.vertices.begin(), loop.vertices.end(), v) != loop.vertices.end()) {
          EXPECT_TRUE(faces.count(t)) << "face " << t << " touches the loop";
        }
      }
    if (f.kind == LoopKind::Tunnel) {
      // The front grows as the sweep leaves the inner equator (circumference 2 pi (R - r
      // cos v)); it passes 1.2 x the loop near cos v = 0.13, so the outer equator (j = 0)
      // stays out. (A meridian's front never grows on a torus: that feature is everything.)
      EXPECT_LT(f.area, 0.75 * total);
      for (Index t : f.faces)
        for (Index v : s.mesh.triangles[t]) EXPECT_NE(v % 16, 0) << "outer equator in feature";
    }
  }
}

TEST(WriteMesh, RoundTripsThroughTheReaders) {
  const TriangleMesh m = testing::make_torus(12, 6);
  MeshAttributes a;
  a.label.assign(m.triangles.size(), 3);
  a.rgb.assign(m.triangles.size(), {1, 2, 3});
  a.vertex_rgb.assign(m.vertices.size(), {4, 5, 6});
  for (const char* ext : {"ply", "off", "obj", "stl"}) {
    const TriangleMesh back = read_mesh_from_string(encode_mesh(m, ext, &a), ext, "x");
    ASSERT_EQ(back.triangles.size(), m.triangles.size()) << ext;
    ASSERT_EQ(back.vertices.size(), m.vertices.size()) << ext;
    if (std::string(ext) != "stl") {
      EXPECT_EQ(back.triangles, m.triangles) << ext;
      EXPECT_EQ(back.vertices, m.vertices) << ext;  // 17 digits / binary doubles
    }
  }
  EXPECT_THROW(encode_mesh(m, "xyz"), Error);
}

}  // namespace
}  // namespace htloops
