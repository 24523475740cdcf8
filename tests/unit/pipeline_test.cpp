// Unit tests of validation, surface homology, the volume complex, pairing and walks.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/hantun/hantun.hpp"
#include "htloops/topology/surface_homology.hpp"
#include "htloops/topology/walk.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/complex/skeleton.hpp"
#include "htloops/complex/volume_complex.hpp"
#include "synthetic.hpp"

namespace htloops {
namespace {

using testing::disjoint_union;
using testing::make_tetrahedron;
using testing::make_torus;

ErrorKind kind_of(const TriangleMesh& m) {
  try {
    validate_surface(m, "test");
  } catch (const Error& e) {
    return e.kind();
  }
  return ErrorKind::Internal;  // "no error"
}

std::string message_of(const TriangleMesh& m) {
  try {
    validate_surface(m, "test");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Edge ids of the closed walk through these local vertices; every step must be an edge.
std::vector<Index> checked_walk_edges(const ComponentMesh& m, const std::vector<Index>& walk) {
  const std::vector<Index> edges = htloops::walk_edges(m, walk);
  for (size_t i = 0; i < edges.size(); ++i)
    EXPECT_GE(edges[i], 0) << "step " << walk[i] << "-" << walk[(i + 1) % walk.size()]
                           << " is no edge";
  return edges;
}

TEST(Validate, TorusHasGenusOne) {
  const Surface s = validate_surface(make_torus(12, 6), "torus");
  ASSERT_EQ(s.components.size(), 1u);
  EXPECT_EQ(s.components[0].genus, 1);
  EXPECT_EQ(s.edges.size(), 3 * s.mesh.triangles.size() / 2);
  EXPECT_EQ(s.reoriented_triangles, 0);
}

TEST(Validate, ComponentsAreNumberedBySmallestVertex) {
  // Put the tetrahedron's vertices first: it must become component 0, genus 0.
  const Surface s = validate_surface(
      disjoint_union(make_tetrahedron({10, 0, 0}), make_torus(12, 6)), "two");
  ASSERT_EQ(s.components.size(), 2u);
  EXPECT_EQ(s.components[0].min_vertex, 0);
  EXPECT_EQ(s.components[0].genus, 0);
  EXPECT_EQ(s.components[1].genus, 1);
}

TEST(Validate, InconsistentWindingIsRepaired) {
  TriangleMesh m = make_torus(12, 6);
  std::mt19937 rng(7);
  int flipped = 0;
  for (auto& t : m.triangles)
    if (rng() % 5 == 0) {
      std::swap(t[1], t[2]);
      ++flipped;
    }
  ASSERT_GT(flipped, 0);
  const Surface s = validate_surface(m, "torus");
  EXPECT_EQ(s.reoriented_triangles, flipped);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("wound inconsistently"), std::string::npos);
  // Every interior edge now runs opposite ways in its two faces.
  std::set<std::pair<Index, Index>> directed;
  for (const auto& t : s.mesh.triangles)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(directed.insert({t[k], t[(k + 1) % 3]}).second);
}

TEST(Validate, RejectsBoundary) {
  TriangleMesh m = make_torus(12, 6);
  m.triangles.pop_back();
  EXPECT_EQ(kind_of(m), ErrorKind::Boundary);
  EXPECT_NE(message_of(m).find("3 boundary edge(s)"), std::string::npos) << message_of(m);
}

TEST(Validate, RejectsNonManifoldEdge) {
  TriangleMesh m = make_torus(12, 6);
  m.vertices.push_back({9, 9, 9});
  const Index a = m.triangles[0][0], b = m.triangles[0][1];
  const Index c = static_cast<Index>(m.vertices.size() - 1);
  m.triangles.push_back({a, b, c});
  m.source_face.push_back(999);
  m.source_line.push_back(0);
  EXPECT_EQ(kind_of(m), ErrorKind::NonManifold);
}

TEST(Validate, RejectsPinchedVertex) {
  // Two tetrahedra sharing vertex 0 only.
  TriangleMesh a = make_tetrahedron({0, 0, 0});
  TriangleMesh b = make_tetrahedron({-1, -1, -1});
  b.vertices[0] = a.vertices[0];
  TriangleMesh m = disjoint_union(a, b);
  for (auto& t : m.triangles)
    for (auto& v : t)
      if (v == 4) v = 0;
  EXPECT_EQ(kind_of(m), ErrorKind::NonManifold);
  EXPECT_NE(message_of(m).find("pinched"), std::string::npos);
}

TEST(Validate, RejectsCoincidentVertices) {
  TriangleMesh a = make_tetrahedron({0, 0, 0});
  TriangleMesh b = make_tetrahedron({1, 0, 0});  // its vertex 0 sits on a's vertex 1
  EXPECT_EQ(kind_of(disjoint_union(a, b)), ErrorKind::CoincidentVertices);
}

TEST(Validate, RejectsZeroAreaAndDuplicateFaces) {
  TriangleMesh flat = make_tetrahedron();
  flat.vertices[2] = {2, 0, 0};  // collinear with vertices 0 and 1
  EXPECT_EQ(kind_of(flat), ErrorKind::DegenerateFaces);
  TriangleMesh dup = make_tetrahedron();
  dup.triangles.push_back(dup.triangles[0]);
  dup.source_face.push_back(4);
  dup.source_line.push_back(0);
  EXPECT_EQ(kind_of(dup), ErrorKind::DegenerateFaces);
  TriangleMesh repeated = make_tetrahedron();
  repeated.triangles[0] = {0, 0, 1};
  EXPECT_EQ(kind_of(repeated), ErrorKind::DegenerateFaces);
}

TEST(Validate, RejectsEmpty) {
  EXPECT_EQ(kind_of(TriangleMesh{}), ErrorKind::Empty);
}

class TorusTest : public ::testing::Test {
 protected:
  static constexpr int nu = 16, nv = 8;
  Surface surface = validate_surface(make_torus(nu, nv), "torus");
  ComponentMesh mesh = extract_component(surface, 0);
  SurfaceHomology homology{mesh};

  std::vector<Index> meridian(int i) const {  // around the tube: a handle loop
    std::vector<Index> w;
    for (int j = 0; j < nv; ++j) w.push_back(i * nv + j);
    return w;
  }
  std::vector<Index> longitude(int j) const {  // around the hole: a tunnel loop
    std::vector<Index> w;
    for (int i = 0; i < nu; ++i) w.push_back(i * nv + j);
    return w;
  }
  Z2Vec coords(const std::vector<Index>& walk) const {
    return homology.sparse_coordinates(checked_walk_edges(mesh, walk));
  }
};

TEST_F(TorusTest, HomologyCoordinates) {
  EXPECT_EQ(homology.rank(), 2);
  const Z2Vec zero;
  // A triangle's boundary is null-homologous; meridians are not, and are all homologous.
  EXPECT_EQ(homology.sparse_coordinates({mesh.triangle_edges[5][0], mesh.triangle_edges[5][1],
                                  mesh.triangle_edges[5][2]}),
            zero);
  EXPECT_NE(coords(meridian(0)), zero);
  EXPECT_NE(coords(longitude(0)), zero);
  EXPECT_EQ(coords(meridian(0)), coords(meridian(5)));
  EXPECT_EQ(coords(longitude(0)), coords(longitude(3)));
  EXPECT_NE(coords(meridian(0)), coords(longitude(0)));
  Z2Echelon basis(homology.rank());
  auto sparse = [&](const std::vector<Index>& walk) {
    return homology.sparse_coordinates(checked_walk_edges(mesh, walk));
  };
  EXPECT_TRUE(basis.add(sparse(meridian(0))));
  EXPECT_TRUE(basis.add(sparse(longitude(0))));
  EXPECT_FALSE(basis.add(sparse(meridian(3))));
}

TEST_F(TorusTest, VolumeSidesAreConsistent) {
  const VolumeComplex k = build_complex_tetgen(mesh.points, mesh.triangles, "torus");
  ASSERT_EQ(k.inside.size(), k.tets.size());
  const Index inside = static_cast<Index>(std::count(k.inside.begin(), k.inside.end(), 1));
  EXPECT_GT(inside, 0);
  EXPECT_LT(inside, static_cast<Index>(k.tets.size()));
  // Surface vertices keep their ids and positions.
  for (Index v = 0; v < mesh.num_vertices(); ++v) EXPECT_EQ(k.points[v], mesh.points[v]);
  // Every inside tet lies within the torus's solid: its centroid is near the core circle.
  for (size_t t = 0; t < k.tets.size(); ++t) {
    if (!k.inside[t]) continue;
    Point c{0, 0, 0};
    for (Index v : k.tets[t])
      for (int d = 0; d < 3; ++d) c[d] += k.points[v][d] / 4;
    const double radial = std::hypot(c[0], c[1]) - 2.0;
    EXPECT_LT(std::hypot(radial, c[2]), 0.7 + 1e-6);
  }
  const Skeleton sk = build_skeleton(k, mesh);
  EXPECT_GT(sk.triangles[kInside].size(), 0u);
  EXPECT_GT(sk.triangles[kOutside].size(), 0u);
}

// Two threads (each half of the tets) give the skeleton of one, triangle for triangle.
TEST(Skeleton, TwoThreadsGiveTheSameSkeleton) {
  const Surface s = validate_surface(testing::make_torus(48, 16), "torus");
  const ComponentMesh m = extract_component(s, 0);
  const VolumeComplex k = build_complex_tetgen(m.points, m.triangles, "torus");
  ASSERT_GE(k.tets.size(), 4096u);  // else build_skeleton uses one thread anyway
  const Skeleton a = build_skeleton(k, m, 1), b = build_skeleton(k, m, 2);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.edge_side, b.edge_side);
  EXPECT_EQ(a.surface_edge, b.surface_edge);
  EXPECT_EQ(std::count(a.edge_side.begin(), a.edge_side.end(), -1), 0);
  for (int side : {0, 1}) {
    ASSERT_EQ(a.triangles[side].size(), b.triangles[side].size());
    for (size_t i = 0; i < a.triangles[side].size(); ++i) {
      EXPECT_EQ(a.triangles[side][i].edges, b.triangles[side][i].edges);
      EXPECT_EQ(a.triangles[side][i].tet0, b.triangles[side][i].tet0);
      EXPECT_EQ(a.triangles[side][i].tet1, b.triangles[side][i].tet1);
    }
  }
}

TEST_F(TorusTest, HandleIsMeridianAndTunnelIsLongitude) {
  const LoopSet set = compute_loops_hantun(surface, "torus");
  ASSERT_EQ(set.components.size(), 1u);
  const auto& loops = set.components[0].loops;
  ASSERT_EQ(loops.size(), 2u);
  for (const Loop& l : loops) {
    // Global and local ids agree on a single component.
    const Z2Vec c = coords(l.vertices);
    if (l.kind == LoopKind::Handle)
      EXPECT_EQ(c, coords(meridian(0)));
    else
      EXPECT_EQ(c, coords(longitude(0)));
    EXPECT_NEAR(l.length, walk_length(mesh, l.vertices), 1e-12);
  }
  EXPECT_EQ(loops[0].kind, LoopKind::Handle);
  EXPECT_EQ(loops[1].kind, LoopKind::Tunnel);
}

TEST_F(TorusTest, WalkJoinsPiecesAndDropsBoundaries) {
  // Two disjoint meridians (homologous: they cancel) plus a longitude plus a triangle's
  // boundary: the class is the longitude's, and the walk must be a single closed walk.
  std::vector<Index> cycle;
  auto add = [&](const std::vector<Index>& edges) {
    for (Index e : edges) {
      auto it = std::find(cycle.begin(), cycle.end(), e);
      if (it == cycle.end()) cycle.push_back(e); else cycle.erase(it);
    }
  };
  add(checked_walk_edges(mesh, meridian(2)));
  add(checked_walk_edges(mesh, longitude(4)));
  add(checked_walk_edges(mesh, meridian(9)));
  EXPECT_GE(cycle_pieces(mesh, cycle).size(), 1u);
  const std::vector<Index> walk = cycle_to_walk(mesh, homology, cycle);
  const Z2Vec target = homology.sparse_coordinates(cycle);
  EXPECT_EQ(coords(walk), target);
  // A lone meridian is one piece, and its walk is the meridian itself.
  const std::vector<Index> m0 = cycle_to_walk(mesh, homology, checked_walk_edges(mesh, meridian(0)));
  EXPECT_EQ(m0.size(), static_cast<size_t>(nv));
}

TEST(Pairing, TwoToriGetOneLoopPairEach) {
  const Surface s = validate_surface(
      disjoint_union(make_torus(12, 6), make_torus(12, 6, 2.0, 0.7, {10, 0, 0})), "two");
  const LoopSet set = compute_loops_hantun(s, "two");
  ASSERT_EQ(set.components.size(), 2u);
  for (const auto& c : set.components) {
    ASSERT_EQ(c.loops.size(), 2u);
    for (const Loop& l : c.loops) {
      EXPECT_EQ(l.component, c.component);
      for (Index v : l.vertices) EXPECT_EQ(s.components[c.component].min_vertex <= v, true);
    }
  }
}

TEST(Volume, SelfIntersectionIsReportedNotCrashed) {
  // Two interpenetrating tetrahedra: TetGen may abort or crash; we must get a typed error.
  TriangleMesh m = disjoint_union(make_tetrahedron({0, 0, 0}, 1.0),
                                  make_tetrahedron({0.2, 0.2, 0.2}, 1.0));
  const Surface s = validate_surface(m, "overlap");
  const ComponentMesh c0 = extract_component(s, 0);
  std::vector<Point> pts = s.mesh.vertices;
  std::vector<Triangle> tris = s.mesh.triangles;
  try {
    build_complex_tetgen(pts, tris, "overlap");
    FAIL() << "self-intersection not detected";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::SelfIntersection) << e.what();
  }
}

}  // namespace
}  // namespace htloops

namespace htloops {
namespace {

// Refinement 2 on a torus of radii R > r: the handle loop is close to a meridian (2 pi r)
// and the tunnel loop to the inner equator (2 pi (R - r)). A wandering loop is far longer.
// Also on the complex without TetGen's Delaunay recovery (tetgen_volume.cpp), which only
// surfaces above 600000 triangles take by default.
TEST(GeodesicOrder, TorusLoopsAreMeridianAndInnerEquator) {
  const double R = 2.0, r = 0.7, pi = std::acos(-1.0);
  const Surface s = validate_surface(testing::make_torus(96, 32, R, r), "torus");
  for (const size_t recovery_max : {size_t{600000}, size_t{0}}) {
    SCOPED_TRACE("delaunay_recovery_max_triangles " + std::to_string(recovery_max));
    HantunOptions options;
    options.threads = 2;
    options.volume.delaunay_recovery_max_triangles = recovery_max;
    const LoopSet set = compute_loops_hantun(s, "torus", options);
    EXPECT_EQ(set.components[0].volume_method.find("without Delaunay recovery") != std::string::npos,
              recovery_max == 0);
    ASSERT_EQ(set.components[0].loops.size(), 2u);
    for (const Loop& l : set.components[0].loops) {
      if (l.kind == LoopKind::Handle) {
        EXPECT_NEAR(l.length, 2 * pi * r, 0.03 * 2 * pi * r);
      } else {
        EXPECT_NEAR(l.length, 2 * pi * (R - r), 0.03 * 2 * pi * (R - r));
        // On the inner equator: every vertex at distance R - r from the axis.
        for (Index v : l.vertices) {
          const Point& p = s.mesh.vertices[v];
          EXPECT_NEAR(std::hypot(p[0], p[1]), R - r, 0.05);
        }
      }
    }
    EXPECT_GE(set.components[0].geodesic_rounds, 1);
  }
}

// The work budget binds: with none, no step after the first runs (its sample may, but
// the sizes stay exact only up to the first radius), and the loops are still g + g.
TEST(GeodesicOrder, BudgetZeroStopsAfterTheFirstStep) {
  const Surface s = validate_surface(testing::make_torus(96, 32, 2.0, 0.7), "torus");
  HantunOptions free_run, none;
  free_run.geodesic_budget = 1e9;
  none.geodesic_budget = 0;
  const ComponentLoops a = compute_loops_hantun(s, "torus", free_run).components[0];
  const ComponentLoops b = compute_loops_hantun(s, "torus", none).components[0];
  ASSERT_EQ(b.loops.size(), 2u);
  // The first radius here is 1/16 of the diagonal (8 mean edge lengths are more).
  EXPECT_DOUBLE_EQ(b.geodesic_radius, bounding_box(s.mesh.vertices).diagonal() / 16);
  EXPECT_GT(a.geodesic_radius, 2 * b.geodesic_radius);
}

TEST(GeodesicOrder, SameLoopsForAnyThreadCount) {
  const Surface s = validate_surface(testing::make_torus(48, 16), "torus");
  HantunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = compute_loops_hantun(s, "torus", one).all_loops();
  const auto b = compute_loops_hantun(s, "torus", two).all_loops();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].vertices, b[i].vertices);
    EXPECT_EQ(a[i].death, b[i].death);
  }
}

}  // namespace
}  // namespace htloops

namespace htloops {
namespace {

// The complexes TetGen builds for a torus of nu x nv quads with options a and b.
std::pair<VolumeComplex, VolumeComplex> torus_complexes(int nu, int nv, const ComplexOptions& a,
                                                        const ComplexOptions& b) {
  const Surface s = validate_surface(testing::make_torus(nu, nv), "torus");
  const ComponentMesh m = extract_component(s, 0);
  return {build_complex_tetgen(m.points, m.triangles, "torus", a),
          build_complex_tetgen(m.points, m.triangles, "torus", b)};
}

void expect_same_complex(const VolumeComplex& a, const VolumeComplex& b) {
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.neighbors, b.neighbors);
  EXPECT_EQ(a.inside, b.inside);
}

TEST(Volume, ConcurrentStrategiesGiveTheSameComplex) {
  ComplexOptions one, two;
  two.parallel_runs = 2;
  const auto [a, b] = torus_complexes(24, 8, one, two);
  expect_same_complex(a, b);
}

// A lone TetGen run pre-faults its heap on a second thread (tetgen_volume.cpp): only where
// page faults are taken may change. 36864 triangles: above the 64 MB it starts at.
TEST(Volume, PrefaultThreadGivesTheSameComplex) {
  ComplexOptions plain, prefault;
  prefault.prefault_thread = true;
  const auto [a, b] = torus_complexes(256, 72, plain, prefault);
  EXPECT_EQ(a.prefaulted_bytes, 0);
  EXPECT_GE(b.prefaulted_bytes, std::int64_t{64} << 20);
  expect_same_complex(a, b);
}

// Without TetGen's Delaunay recovery the complex still tiles the box, with the solid torus
// exactly its inside tets: the tets' volumes add up to the box's, the inside ones' to the
// volume the surface encloses (label_sides has checked the surface triangles already).
TEST(Volume, WithoutDelaunayRecoveryTheInsideIsStillTheSolid) {
  ComplexOptions with, without;
  without.delaunay_recovery_max_triangles = 0;
  const Surface s = validate_surface(testing::make_torus(96, 32), "torus");
  const ComponentMesh m = extract_component(s, 0);
  const VolumeComplex a = build_complex_tetgen(m.points, m.triangles, "torus", with);
  const VolumeComplex b = build_complex_tetgen(m.points, m.triangles, "torus", without);
  EXPECT_EQ(a.method.find("without Delaunay recovery"), std::string::npos) << a.method;
  EXPECT_NE(b.method.find("without Delaunay recovery"), std::string::npos) << b.method;
  auto tet_volume = [&](const VolumeComplex& k, const Tet& t) {
    const Point &p = k.points[t[0]], &q = k.points[t[1]], &r = k.points[t[2]], &w = k.points[t[3]];
    const Point u = sub(q, p), v = sub(r, p), x = sub(w, p);
    return std::abs(dot(u, cross(v, x))) / 6;
  };
  double enclosed = 0;  // divergence theorem over the outward-oriented triangles
  for (const Triangle& t : m.triangles)
    enclosed += dot(m.points[t[0]], cross(m.points[t[1]], m.points[t[2]])) / 6;
  enclosed = std::abs(enclosed);
  const std::array<Point, 8> corners = padded_box_corners(m.points, with.box_padding);
  const Point diagonal = sub(corners[7], corners[0]);
  const double box = diagonal[0] * diagonal[1] * diagonal[2];
  for (const VolumeComplex* k : {&a, &b}) {
    double all = 0, inside = 0;
    for (size_t t = 0; t < k->tets.size(); ++t) {
      const double vol = tet_volume(*k, k->tets[t]);
      all += vol;
      if (k->inside[t]) inside += vol;
    }
    EXPECT_NEAR(all, box, 1e-9 * box);
    EXPECT_NEAR(inside, enclosed, 1e-9 * box);
  }
}

}  // namespace
}  // namespace htloops
