// Topology simplification: surgery along handle and tunnel loops.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "htloops/algorithms/simplify.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/mesh/self_intersections.hpp"
#include "htloops/mesh/surface.hpp"
#include "synthetic.hpp"

namespace htloops {
namespace {

int total_genus(const Surface& s) {
  int g = 0;
  for (const SurfaceComponent& c : s.components) g += c.genus;
  return g;
}

// Checks what every output must be: closed, manifold, oriented (validate_surface throws
// otherwise), without self-intersections, of the reported genus.
Surface check_valid(const SimplifyResult& r) {
  Surface out = validate_surface(r.mesh, "output");
  EXPECT_EQ(out.reoriented_triangles, 0);
  EXPECT_TRUE(self_intersecting_pairs(out.mesh.vertices, out.mesh.triangles).empty());
  std::vector<int> genus;
  for (const SurfaceComponent& c : out.components) genus.push_back(c.genus);
  EXPECT_EQ(genus, r.genus_after);
  return out;
}

TEST(Simplify, CuttingTheTorusHandleLeavesASphereWithTwoCaps) {
  const double R = 2.0, r = 0.5;
  const Surface s = validate_surface(testing::make_torus(48, 16, R, r), "torus");
  SimplifyOptions o;
  o.kinds = SimplifyKinds::Handles;
  o.count = 1;
  const SimplifyResult res = simplify_topology(s, "torus", o);
  ASSERT_EQ(res.removed.size(), 1u);
  const Removal& cut = res.removed[0];
  EXPECT_EQ(cut.kind, LoopKind::Handle);
  // The meridian has 16 vertices and length about 2 pi r; its cap is about the flat disk
  // it bounds (a cap that wandered off the disk would be larger).
  EXPECT_EQ(cut.loop_vertices, 16);
  EXPECT_NEAR(cut.loop_length, 2 * std::numbers::pi * r, 0.05 * r);
  const double disk = cut.loop_length * cut.loop_length / (4 * std::numbers::pi);
  EXPECT_GT(cut.cap_area, 0.9 * disk);
  EXPECT_LT(cut.cap_area, 1.05 * disk);
  EXPECT_EQ(res.genus_before, std::vector<int>{1});
  EXPECT_EQ(res.genus_after, std::vector<int>{0});
  const Surface out = check_valid(res);
  EXPECT_EQ(total_genus(out), 0);
  EXPECT_EQ(out.mesh.vertices.size(), s.mesh.vertices.size() + static_cast<size_t>(cut.vertices_added));
  EXPECT_EQ(out.mesh.triangles.size(), s.mesh.triangles.size() + static_cast<size_t>(cut.faces_added));
}

TEST(Simplify, FillingTheTorusTunnelSpansTheHole) {
  const double R = 2.0, r = 0.5;
  const Surface s = validate_surface(testing::make_torus(48, 16, R, r), "torus");
  SimplifyOptions o;
  o.kinds = SimplifyKinds::Tunnels;
  o.max_length = std::numeric_limits<double>::infinity();  // every tunnel
  const SimplifyResult res = simplify_topology(s, "torus", o);
  ASSERT_EQ(res.removed.size(), 1u);
  EXPECT_EQ(res.removed[0].kind, LoopKind::Tunnel);
  // A loop around the hole, near the inner equator (length about 2 pi (R - r)), bounding
  // about a flat disk in the hole.
  const double length = res.removed[0].loop_length;
  EXPECT_GT(length, 2 * std::numbers::pi * (R - r) * 0.99);
  EXPECT_LT(length, 2 * std::numbers::pi * (R - r) * 1.05);
  const double disk = length * length / (4 * std::numbers::pi);
  EXPECT_GT(res.removed[0].cap_area, 0.9 * disk);
  EXPECT_LT(res.removed[0].cap_area, 1.05 * disk);
  EXPECT_EQ(total_genus(check_valid(res)), 0);
}

TEST(Simplify, Genus0OnTwoTorusComponentsAndMaxLengthSelects) {
  // Two tori of different sizes: --max-length between their handle lengths removes only
  // the small one's handle (its tunnel is longer), --genus0 both components' genus.
  TriangleMesh small = testing::make_torus(40, 12, 1.0, 0.2);
  TriangleMesh big = testing::make_torus(40, 12, 3.0, 0.8);
  for (Point& p : big.vertices) p[0] += 10;
  const Surface s = validate_surface(testing::disjoint_union(small, big), "two");
  SimplifyOptions o;
  o.max_length = 2.0;  // small meridian 2*pi*0.2 = 1.26; all other loops are longer
  const SimplifyResult one = simplify_topology(s, "two", o);
  ASSERT_EQ(one.removed.size(), 1u);
  EXPECT_EQ(one.removed[0].component, 0);
  EXPECT_EQ(one.genus_after, (std::vector<int>{0, 1}));
  check_valid(one);
  // The big torus's loops were not touched: they are kept, with their vertex ids.
  int kept_big = 0;
  for (const Loop& l : one.kept) kept_big += l.component != 0;
  EXPECT_EQ(kept_big, 2);

  SimplifyOptions all;
  all.genus0 = true;
  const SimplifyResult zero = simplify_topology(s, "two", all);
  EXPECT_EQ(zero.genus_after, (std::vector<int>{0, 0}));
  EXPECT_EQ(zero.removed.size(), 2u);
  check_valid(zero);
}

TEST(Simplify, ARemovalThatWouldBreakTheMeshIsRefusedNotWritten) {
  // A tetrahedron floats in the torus's hole, across the plane of the inner equator: every
  // cap tried for the tunnel runs through it, and the volume method's fill would enclose it,
  // so the fill is refused and the output is the input, valid.
  const TriangleMesh torus = testing::make_torus(48, 16, 2.0, 0.5);
  const Surface s = validate_surface(
      testing::disjoint_union(testing::make_tetrahedron({-0.3, -0.3, -0.3}, 0.6), torus), "t");
  SimplifyOptions o;
  o.loops.engine = Engine::Hantun;  // its tunnel loop runs along the inner equator
  o.kinds = SimplifyKinds::Tunnels;
  o.max_length = std::numeric_limits<double>::infinity();  // every tunnel
  const SimplifyResult res = simplify_topology(s, "t", o);
  EXPECT_TRUE(res.removed.empty());
  // Refused by surgery, then by the volume method it falls back on.
  ASSERT_EQ(res.refused.size(), 2u);
  for (const Refusal& r : res.refused) EXPECT_EQ(r.kind, LoopKind::Tunnel);
  EXPECT_NE(res.refused[0].reason.find("intersect"), std::string::npos) << res.refused[0].reason;
  // The volume method's fill would run around the tetrahedron and swallow it (its tets
  // around the hole made regular, algorithms/simplify_tets.cpp): embedded, but a component
  // enclosed that was not, which mesh/nesting finds.
  EXPECT_NE(res.refused[1].reason.find("tetrahedra would enclose another component"), std::string::npos)
      << res.refused[1].reason;
  EXPECT_EQ(res.genus_after, (std::vector<int>{0, 1}));
  // Loops from the surface alone were tried too (before the volume method), and none could
  // be filled either.
  ASSERT_EQ(res.notes.size(), 1u);
  EXPECT_NE(res.notes[0].find("surface alone"), std::string::npos) << res.notes[0];
  EXPECT_EQ(res.mesh.vertices, s.mesh.vertices);
  EXPECT_EQ(res.mesh.triangles, s.mesh.triangles);
  check_valid(res);
  // Its handle can still be cut.
  o.kinds = SimplifyKinds::Handles;
  EXPECT_EQ(simplify_topology(s, "t", o).genus_after, (std::vector<int>{0, 0}));
}

TEST(Simplify, LoopsFromTheSurfaceAloneNeedNoVolumeComplex) {
  // Surgery along simple non-separating cycles of the surface (no TetGen): each removal
  // lowers the genus by one, whichever side its cap is on, and the result is valid. Two
  // tori side by side and a genus-2 surface (the eight), all to genus 0.
  TriangleMesh small = testing::make_torus(40, 12, 1.0, 0.3);
  TriangleMesh big = testing::make_torus(48, 16, 3.0, 0.8);
  for (Point& p : big.vertices) p[0] += 10;
  const Surface s = validate_surface(testing::disjoint_union(small, big), "two");
  SimplifyOptions o;
  o.genus0 = true;
  o.surface_loops = true;
  const SimplifyResult res = simplify_topology(s, "two", o);
  EXPECT_EQ(res.genus_after, (std::vector<int>{0, 0}));
  ASSERT_EQ(res.removed.size(), 2u);
  for (const Removal& r : res.removed) {
    EXPECT_EQ(r.loop_source, "surface");
    EXPECT_EQ(r.method, SimplifyMethod::Surgery);
    EXPECT_GT(r.cap_area, 0);
  }
  // One per component: the two loops of one batch are apart and independent.
  EXPECT_NE(res.removed[0].component, res.removed[1].component);
  check_valid(res);

  // --count 1 on one torus: exactly one class goes.
  SimplifyOptions one = o;
  one.genus0 = false;
  one.count = 1;
  const Surface torus = validate_surface(testing::make_torus(48, 16, 2.0, 0.5), "torus");
  const SimplifyResult r1 = simplify_topology(torus, "torus", one);
  ASSERT_EQ(r1.removed.size(), 1u);
  EXPECT_EQ(r1.genus_after, std::vector<int>{0});
  const Surface out = check_valid(r1);
  EXPECT_EQ(out.components.size(), 1u);
}

TEST(Simplify, TheVolumeMethodMovesTheFeaturesTetrahedra) {
  // The papers' method on a torus: a loop's feature is a band around it; the tets on the
  // band's side move to the other side, and the torus becomes a sphere (outward, valid).
  // Here the handle's band leaves edges on four faces and the tunnel's works.
  const Surface s = validate_surface(testing::make_torus(64, 16, 2.0, 0.3), "torus");
  SimplifyOptions o;
  o.loops.engine = Engine::Hantun;  // the bands below are those of HanTun's loops
  o.method = SimplifyMethod::Volume;
  o.genus0 = true;
  const SimplifyResult res = simplify_topology(s, "torus", o);
  ASSERT_EQ(res.removed.size(), 1u) << (res.refused.empty() ? "" : res.refused[0].reason);
  EXPECT_GT(res.removed[0].faces_added, 0);
  EXPECT_EQ(res.genus_after, std::vector<int>{0});
  const Surface out = check_valid(res);
  double volume = 0;
  for (const Triangle& t : out.mesh.triangles) {
    const Point &a = out.mesh.vertices[t[0]], &b = out.mesh.vertices[t[1]], &c = out.mesh.vertices[t[2]];
    volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
              a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  // Outward (positive), and more than the torus's 2 pi^2 R r^2 after a fill (tets of the
  // hole joined the solid), less after a cut.
  const double torus = 2 * std::numbers::pi * std::numbers::pi * 2.0 * 0.09;
  EXPECT_GT(volume / 6, 0);
  if (res.removed[0].kind == LoopKind::Tunnel)
    EXPECT_GT(volume / 6, 1.05 * torus);
  else
    EXPECT_LT(volume / 6, 0.99 * torus);
  EXPECT_EQ(out.unreferenced_vertices, 0);

  // On a coarser torus both loops' moved tets leave edges on four faces; the tets of the
  // moved side around them move too (regularize in algorithms/simplify_tets.cpp), and the torus
  // becomes a sphere as surgery makes it.
  const Surface coarse = validate_surface(testing::make_torus(48, 16, 2.0, 0.5), "coarse");
  const SimplifyResult regular = simplify_topology(coarse, "coarse", o);
  ASSERT_EQ(regular.removed.size(), 1u) << (regular.refused.empty() ? "" : regular.refused[0].reason);
  EXPECT_EQ(regular.genus_after, std::vector<int>{0});
  EXPECT_EQ(check_valid(regular).components.size(), 1u);
  o.method = SimplifyMethod::Surgery;
  EXPECT_EQ(simplify_topology(coarse, "coarse", o).genus_after, std::vector<int>{0});
}

// The library refuses what says nothing or contradicts itself, as the CLI and Python do.
TEST(Simplify, OptionsAreValidatedByTheLibrary) {
  const Surface s = validate_surface(testing::make_torus(24, 8), "torus");
  auto refused = [&](const SimplifyOptions& o, const std::string& part) {
    try {
      simplify_topology(s, "torus", o);
      ADD_FAILURE() << "accepted; wanted: " << part;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Usage) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  refused({}, "say what to remove");
  SimplifyOptions o;
  o.genus0 = true;
  o.count = 1;
  refused(o, "give one of them");
  o.count.reset();
  o.kinds = SimplifyKinds::Tunnels;
  refused(o, "both kinds");
  o = {};
  o.genus0 = true;
  o.loops.engine = Engine::Dls;
  refused(o, "dls engine cannot");
  o = {};
  o.count = -1;
  refused(o, "count = -1 is negative");
  o.count = 1;
  o.time_limit = 0;
  refused(o, "time limit = 0 s");
  o.time_limit.reset();
  o.loops.threads = 0;
  refused(o, "threads = 0 is outside 1..256");
}

}  // namespace
}  // namespace htloops
