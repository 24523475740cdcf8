// repair_mesh (src/htloops/mesh/repair.hpp): each repair on a small defect, counted; what it
// cannot repair is refused with the usual error kinds.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "htloops/core/errors.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/mesh/repair.hpp"
#include "htloops/mesh/surface.hpp"
#include "test_data.hpp"

namespace htloops {
namespace {

const std::string kEight = testing_data::example("eight.off");

TriangleMesh soup(std::vector<Point> vertices, std::vector<Triangle> triangles) {
  TriangleMesh m;
  m.vertices = std::move(vertices);
  m.triangles = std::move(triangles);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    m.source_face.push_back(static_cast<Index>(t));
    m.source_line.push_back(0);
  }
  return m;
}

// The octahedron: 6 vertices, 8 faces, wound outward.
TriangleMesh octahedron() {
  return soup({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
              {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

int total_genus(const Surface& s) {
  int g = 0;
  for (const SurfaceComponent& c : s.components) g += c.genus;
  return g;
}

ErrorKind kind_of_validation(const TriangleMesh& m) {
  try {
    validate_surface(m, "m");
  } catch (const Error& e) {
    return e.kind();
  }
  return ErrorKind::Internal;  // = accepted, for these tests
}

TEST(Repair, ClosedMeshIsLeftAsItIs) {
  TriangleMesh m = read_mesh(kEight);
  const TriangleMesh before = m;
  const RepairReport r = repair_mesh(m);
  EXPECT_FALSE(r.changed());
  EXPECT_EQ(m.vertices, before.vertices);
  EXPECT_EQ(m.triangles, before.triangles);
}

TEST(Repair, DeletedFaceIsFilled) {
  TriangleMesh m = read_mesh(kEight);
  m.triangles.erase(m.triangles.begin() + 100);
  m.source_face.erase(m.source_face.begin() + 100);
  m.source_line.erase(m.source_line.begin() + 100);
  EXPECT_EQ(kind_of_validation(m), ErrorKind::Boundary);
  const RepairReport r = repair_mesh(m);
  EXPECT_EQ(r.holes_filled, 1);
  EXPECT_EQ(r.hole_faces_added, 1);
  EXPECT_EQ(total_genus(validate_surface(m, "m")), 2);
  EXPECT_EQ(m.source_face.back(), -1) << "the added face comes last, from no file record";
}

TEST(Repair, HolesOverTheLimitStayOpen) {
  TriangleMesh m = read_mesh(kEight);
  m.triangles.erase(m.triangles.begin() + 100);
  m.source_face.erase(m.source_face.begin() + 100);
  m.source_line.erase(m.source_line.begin() + 100);
  RepairOptions o;
  o.max_hole_edges = 2;
  const RepairReport r = repair_mesh(m, o);
  EXPECT_EQ(r.holes_filled, 0);
  EXPECT_EQ(r.holes_left_open, 1);
  EXPECT_EQ(r.largest_hole_left_open, 3);
  EXPECT_EQ(kind_of_validation(m), ErrorKind::Boundary);
}

// The faces around vertex `centre` get their own copies of its neighbours, moved by `shift`.
TriangleMesh with_seam_around(TriangleMesh m, Index centre, double shift, Index* copies) {
  std::vector<Index> copy(m.vertices.size(), -1);
  *copies = 0;
  for (Triangle& t : m.triangles) {
    if (t[0] != centre && t[1] != centre && t[2] != centre) continue;
    for (Index& v : t) {
      if (v == centre) continue;
      if (copy[v] == -1) {
        copy[v] = static_cast<Index>(m.vertices.size());
        Point p = m.vertices[v];
        p[0] += shift;
        m.vertices.push_back(p);
        ++*copies;
      }
      v = copy[v];
    }
  }
  return m;
}

TEST(Repair, SeamIsWeldedWithinTheTolerance) {
  Index copies = 0;
  TriangleMesh exact = with_seam_around(read_mesh(kEight), 10, 0, &copies);
  ASSERT_GT(copies, 2);
  RepairReport r = repair_mesh(exact);
  EXPECT_EQ(r.welded_vertices, copies);
  EXPECT_EQ(total_genus(validate_surface(exact, "m")), 2);

  TriangleMesh near = with_seam_around(read_mesh(kEight), 10, 1e-9, &copies);
  TriangleMesh not_welded = near;
  RepairOptions no_holes;
  no_holes.max_hole_edges = 0;  // (else both sides of the seam would be filled)
  r = repair_mesh(not_welded, no_holes);  // identical positions only: the seam stays
  EXPECT_EQ(r.welded_vertices, 0);
  EXPECT_EQ(kind_of_validation(not_welded), ErrorKind::Boundary);
  RepairOptions o;
  o.weld_tolerance = 1e-6;
  r = repair_mesh(near, o);
  EXPECT_EQ(r.welded_vertices, copies);
  EXPECT_EQ(r.holes_filled, 0);
  EXPECT_EQ(total_genus(validate_surface(near, "m")), 2);
}

TEST(Repair, DuplicateAndRepeatedVertexFacesAreDropped) {
  TriangleMesh m = octahedron();
  const TriangleMesh original = m;
  m = soup(m.vertices, {m.triangles[0], m.triangles[1], {m.triangles[1][0], m.triangles[1][2], m.triangles[1][1]},
                        {0, 0, 4}, m.triangles[2], m.triangles[3], m.triangles[4], m.triangles[5],
                        m.triangles[6], m.triangles[7]});
  EXPECT_EQ(kind_of_validation(m), ErrorKind::DegenerateFaces);
  const RepairReport r = repair_mesh(m);
  EXPECT_EQ(r.duplicate_faces, 1);
  EXPECT_EQ(r.repeated_vertex_faces, 1);
  EXPECT_EQ(m.triangles, original.triangles);
}

TEST(Repair, ZeroAreaFaceIsRemoved) {
  // Split edge 0-2 at its midpoint 6 on the side of face (0 2 4) only, and close the slit
  // with the zero-area face (2 0 6).
  TriangleMesh m = octahedron();
  m.vertices.push_back({0.5, 0.5, 0});
  std::vector<Triangle> t = m.triangles;
  t[0] = {0, 6, 4};
  t.push_back({6, 2, 4});
  t.push_back({2, 0, 6});
  m = soup(m.vertices, t);
  EXPECT_EQ(kind_of_validation(m), ErrorKind::DegenerateFaces);
  const RepairReport r = repair_mesh(m);
  EXPECT_EQ(r.zero_area_faces, 1);
  const Surface s = validate_surface(m, "m");
  EXPECT_EQ(s.components.size(), 1u);
  EXPECT_EQ(total_genus(s), 0);
}

TEST(Repair, PinchedVertexIsSplitIntoDistinctVertices) {
  // Two octahedra touching at one vertex: vertex 0 of the first is vertex 1 of the second.
  TriangleMesh a = octahedron();
  std::vector<Point> v = a.vertices;
  std::vector<Triangle> t = a.triangles;
  std::vector<Index> id(6);
  for (Index i = 0; i < 6; ++i) {
    if (i == 1) {
      id[i] = 0;
      continue;
    }
    id[i] = static_cast<Index>(v.size());
    v.push_back({a.vertices[i][0] + 2, a.vertices[i][1], a.vertices[i][2]});
  }
  for (const Triangle& f : a.triangles) t.push_back({id[f[0]], id[f[1]], id[f[2]]});
  TriangleMesh m = soup(v, t);
  EXPECT_EQ(kind_of_validation(m), ErrorKind::NonManifold);
  const RepairReport r = repair_mesh(m);
  EXPECT_EQ(r.non_manifold_vertices, 1);
  EXPECT_EQ(r.split_vertex_copies, 1);
  const Surface s = validate_surface(m, "m");  // coincident vertices would be refused
  EXPECT_EQ(s.components.size(), 2u);
}

TEST(Repair, SmallComponentsAreDropped) {
  TriangleMesh m = read_mesh(kEight);
  const size_t faces = m.triangles.size();
  const Index base = static_cast<Index>(m.vertices.size());
  m.vertices.push_back({10, 0, 0});
  m.vertices.push_back({10.1, 0, 0});
  m.vertices.push_back({10, 0.1, 0});
  m.triangles.push_back({base, base + 1, base + 2});
  m.source_face.push_back(static_cast<Index>(faces));
  m.source_line.push_back(0);
  TriangleMesh kept = m;
  RepairReport r = repair_mesh(kept);  // min_faces 0: a lone triangle is not filled
  EXPECT_EQ(r.lone_triangles_left, 1);
  EXPECT_EQ(kind_of_validation(kept), ErrorKind::Boundary);
  RepairOptions o;
  o.min_faces = 2;
  r = repair_mesh(m, o);
  EXPECT_EQ(r.small_components, 1);
  EXPECT_EQ(r.small_component_faces, 1);
  EXPECT_EQ(r.unreferenced_vertices_dropped, 3);
  EXPECT_EQ(m.triangles.size(), faces);
  EXPECT_EQ(total_genus(validate_surface(m, "m")), 2);
}

// Two unit cubes as one export writes them: each closed and wound outward, vertices shared
// where they touch. `second` is the other cube's corner; `inside_out` winds it the other way.
TriangleMesh two_cubes(const Point& second, bool inside_out = false) {
  std::vector<Point> v;
  std::vector<Triangle> t;
  auto id = [&](const Point& p) {
    for (size_t i = 0; i < v.size(); ++i)
      if (v[i] == p) return static_cast<Index>(i);
    v.push_back(p);
    return static_cast<Index>(v.size() - 1);
  };
  for (const Point& o : {Point{0, 0, 0}, second}) {
    auto c = [&](double i, double j, double k) { return id({o[0] + i, o[1] + j, o[2] + k}); };
    const std::vector<std::array<Index, 4>> squares = {
        {c(0, 0, 0), c(0, 1, 0), c(1, 1, 0), c(1, 0, 0)}, {c(0, 0, 1), c(1, 0, 1), c(1, 1, 1), c(0, 1, 1)},
        {c(0, 0, 0), c(1, 0, 0), c(1, 0, 1), c(0, 0, 1)}, {c(0, 1, 0), c(0, 1, 1), c(1, 1, 1), c(1, 1, 0)},
        {c(0, 0, 0), c(0, 0, 1), c(0, 1, 1), c(0, 1, 0)}, {c(1, 0, 0), c(1, 1, 0), c(1, 1, 1), c(1, 0, 1)}};
    const bool flip = inside_out && o == second;
    for (const auto& q : squares) {
      // Split along the diagonal from the smallest corner, as both cubes see a shared square.
      int s = 0;
      for (int i = 1; i < 4; ++i)
        if (v[q[i]] < v[q[s]]) s = i;
      const Index a = q[s], b = q[(s + 1) % 4], c2 = q[(s + 2) % 4], d = q[(s + 3) % 4];
      t.push_back(flip ? Triangle{a, c2, b} : Triangle{a, b, c2});
      t.push_back(flip ? Triangle{a, d, c2} : Triangle{a, c2, d});
    }
  }
  return soup(v, t);
}

TEST(Repair, BodiesTouchingAtAnEdgeComeApart) {
  for (const bool inside_out : {false, true}) {
    TriangleMesh m = two_cubes({1, 1, 0}, inside_out);
    EXPECT_EQ(kind_of_validation(m), ErrorKind::NonManifold);
    const RepairReport r = repair_mesh(m);
    EXPECT_EQ(r.non_manifold_edges, 1) << inside_out;
    EXPECT_EQ(r.non_manifold_vertices, 2) << inside_out;  // the edge's ends, split per body
    const Surface s = validate_surface(m, "m");
    ASSERT_EQ(s.components.size(), 2u);
    EXPECT_EQ(total_genus(s), 0);
    for (const SurfaceComponent& c : s.components) EXPECT_EQ(c.triangles.size(), 12u);
  }
}

TEST(Repair, AWallBetweenTwoBodiesGoesAndAStrayCopyStays) {
  // Two cubes sharing a square: its two sides (opposite windings, edges on four faces) go,
  // and the union is one box.
  TriangleMesh wall = two_cubes({1, 0, 0});
  const RepairReport r = repair_mesh(wall);
  EXPECT_EQ(r.internal_wall_faces, 4);
  EXPECT_EQ(r.duplicate_faces, 0);
  const Surface s = validate_surface(wall, "m");
  EXPECT_EQ(s.components.size(), 1u);
  EXPECT_EQ(s.mesh.triangles.size(), 20u);
  // A face written twice, once reversed, on a closed surface (its edges on three faces): a
  // copy, and the earlier face stays.
  TriangleMesh copy = octahedron();
  copy.triangles.push_back({copy.triangles[0][0], copy.triangles[0][2], copy.triangles[0][1]});
  copy = soup(copy.vertices, copy.triangles);
  const RepairReport c = repair_mesh(copy);
  EXPECT_EQ(c.duplicate_faces, 1);
  EXPECT_EQ(c.internal_wall_faces, 0);
  EXPECT_EQ(copy.triangles, octahedron().triangles);
}

TEST(Repair, WhatItCannotRepairIsRefused) {
  // An edge on three faces.
  TriangleMesh m = octahedron();
  m.vertices.push_back({0.5, 0.5, 2});
  m = soup(m.vertices, [&] {
    std::vector<Triangle> t = m.triangles;
    t.push_back({0, 2, 6});
    return t;
  }());
  try {
    repair_mesh(m);
    ADD_FAILURE() << "an edge on three faces was repaired";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::NonManifold);
    EXPECT_NE(std::string(e.what()).find("is on 3 faces, an odd number"), std::string::npos) << e.what();
  }
  // A Moebius band: no consistent winding.
  const Index n = 6;
  std::vector<Point> v;
  for (Index i = 0; i < n; ++i) v.push_back({static_cast<double>(i), 0, 0});
  for (Index i = 0; i < n; ++i) v.push_back({static_cast<double>(i), 1, 0});
  std::vector<Triangle> t;
  for (Index i = 0; i + 1 < n; ++i) {
    t.push_back({i, i + 1, n + i + 1});
    t.push_back({i, n + i + 1, n + i});
  }
  t.push_back({n - 1, n, 0});          // the last quad, twisted: top n-1 to bottom 0
  t.push_back({n - 1, 0, 2 * n - 1});  // and bottom n-1 to top 0
  TriangleMesh band = soup(v, t);
  EXPECT_THROW(
      {
        try {
          repair_mesh(band);
        } catch (const Error& e) {
          EXPECT_EQ(e.kind(), ErrorKind::NonOrientable) << e.what();
          throw;
        }
      },
      Error);
}

TEST(Repair, ValidationNamesRepairOnlyForWhatItFixes) {
  ValidateOptions o;
  o.repair_hint = "; try --repair";
  TriangleMesh open = octahedron();
  open.triangles.pop_back();
  open.source_face.pop_back();
  open.source_line.pop_back();
  try {
    validate_surface(open, "m", o);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("try --repair"), std::string::npos) << e.what();
  }
  TriangleMesh three = octahedron();
  three.vertices.push_back({0.5, 0.5, 2});
  three = soup(three.vertices, [&] {
    std::vector<Triangle> t = three.triangles;
    t.push_back({0, 2, 6});
    return t;
  }());
  try {
    validate_surface(three, "m", o);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::NonManifold);
    EXPECT_EQ(std::string(e.what()).find("--repair"), std::string::npos) << e.what();
  }
  // An edge on four faces (two bodies touching there) repair does pair.
  try {
    validate_surface(two_cubes({1, 1, 0}), "m", o);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::NonManifold);
    EXPECT_NE(std::string(e.what()).find("try --repair"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace htloops
