// The Delaunay path's volume complex (complex/delaunay_complex.hpp) on surfaces small enough
// to reason about by hand. Generated Delaunay surfaces of genus > 0 and the CLI are tested
// by tests/delaunay_referee.sh.
#include <gtest/gtest.h>

#include <algorithm>

#include "htloops/complex/delaunay_complex.hpp"
#include "synthetic.hpp"

using namespace htloops;

namespace {

const std::vector<Triangle> kTetSurface = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

}  // namespace

// A tetrahedron's boundary: its four faces are Delaunay faces (its circumsphere is far
// from the box corners), and the inside of K is that one tet.
TEST(DelaunayVolume, TetrahedronIsItsOwnInside) {
  const std::vector<Point> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::string why;
  const std::optional<VolumeComplex> k = build_complex_delaunay(points, kTetSurface, "tet", {}, why);
  ASSERT_TRUE(k) << why;
  EXPECT_EQ(k->method, "delaunay (CGAL)");
  EXPECT_EQ(k->num_surface_vertices, 4);
  EXPECT_EQ(k->points.size(), 12u);  // no Steiner points: the 8 box corners only
  ASSERT_EQ(k->inside.size(), k->tets.size());
  ASSERT_EQ(std::count(k->inside.begin(), k->inside.end(), 1), 1);
  const size_t in = std::find(k->inside.begin(), k->inside.end(), 1) - k->inside.begin();
  Tet t = k->tets[in];
  std::sort(t.begin(), t.end());
  EXPECT_EQ(t, (Tet{0, 1, 2, 3}));
  // Every tet is finite and its neighbour relation is symmetric.
  for (size_t a = 0; a < k->tets.size(); ++a)
    for (int i = 0; i < 4; ++i) {
      const Index b = k->neighbors[a][i];
      if (b < 0) continue;
      EXPECT_NE(std::find(k->neighbors[b].begin(), k->neighbors[b].end(), static_cast<Index>(a)),
                k->neighbors[b].end());
    }
}

// A tetrahedron flattened onto its base: every sphere through the base triangle that
// leaves out the apex (0.01 above it) is so large that it holds box corners, so the base is
// no Delaunay face. Nor is the side face 1 2 3: it is obtuse at the apex, and its spheres
// (radius > 1, centres beyond the edge 1 2) hold a box corner near (1.5, 1.5, +-0.5), the
// caveat in delaunay_volume.hpp. The sides 0 1 3 and 0 3 2 have small empty spheres. The
// combined builder falls back to TetGen and says why.
TEST(DelaunayVolume, FlatTetrahedronFallsBackToTetgen) {
  const std::vector<Point> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0.01}};
  std::string why;
  EXPECT_FALSE(build_complex_delaunay(points, kTetSurface, "flat", {}, why));
  EXPECT_EQ(why, "not a Delaunay subcomplex: 2 of 4 triangles are not Delaunay faces, first at "
                 "vertices 0 2 1");
  const VolumeComplex k = build_complex_delaunay_or_tetgen(points, kTetSurface, "flat");
  EXPECT_EQ(k.method.rfind("tetgen", 0), 0u) << k.method;
  EXPECT_EQ(k.delaunay_fallback, why);
  EXPECT_EQ(std::count(k.inside.begin(), k.inside.end(), 1), 1);
}

// The quick test of --volume-complex auto is only a necessary condition: whenever it
// refuses a surface, the full test (the triangulation) must refuse it too; and it must
// accept what is Delaunay (the tetrahedron here, generated surfaces in
// tests/delaunay_referee.sh, which go through auto).
TEST(DelaunayVolume, QuickRejectionIsSound) {
  std::string why;
  EXPECT_TRUE(may_be_delaunay_surface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, kTetSurface,
                                      why))
      << why;
  int refused = 0;
  for (const auto& [nu, nv] : {std::pair{6, 3}, {8, 4}, {12, 6}, {24, 12}, {48, 16}, {64, 8}}) {
    const TriangleMesh torus = htloops::testing::make_torus(nu, nv);
    std::string quick, full;
    if (may_be_delaunay_surface(torus.vertices, torus.triangles, quick, torus.triangles.size()))
      continue;
    ++refused;
    EXPECT_NE(quick.find("has no empty sphere"), std::string::npos) << quick;
    EXPECT_FALSE(build_complex_delaunay(torus.vertices, torus.triangles, "torus", {}, full))
        << nu << " x " << nv << ": the quick test refused (" << quick
        << ") what the triangulation accepts";
  }
  EXPECT_GT(refused, 0) << "no torus was refused: the quick test tests nothing";
}
