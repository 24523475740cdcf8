// The reader on the real files of ../shared/data: the bad ones give their error kinds, the
// good ones their README's counts, the tricky ones read.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "htloops/core/errors.hpp"
#include "htloops/core/types.hpp"
#include "htloops/io/read_mesh.hpp"
#include "io_checks.hpp"

namespace htloops {
namespace {

using namespace testing_io;

const std::string kShared = HTLOOPS_SHARED_DIR;

TEST(IoRealFiles, BadFilesGiveTheRightKind) {
  const std::string bad = kShared + "/data/bad/";
  EXPECT_ERROR(file_error(bad + "empty.off"), ErrorKind::Empty, "empty.off: empty file");
  EXPECT_ERROR(file_error(bad + "truncated.off"), ErrorKind::Malformed,
               "truncated.off: truncated: header announces 8 vertices, file ends after 2 "
               "(line 4)");
  EXPECT_ERROR(file_error(bad + "truncated_binary.ply"), ErrorKind::Malformed,
               "truncated_binary.ply: truncated binary data: vertex element needs more bytes "
               "(file ends at byte 171)");
  EXPECT_ERROR(file_error(bad + "index_out_of_range.off"), ErrorKind::IndexOutOfRange,
               "index_out_of_range.off:8: face 1 refers to vertex 7, but the file has 4 "
               "vertices (0..3)");
  EXPECT_ERROR(file_error(bad + "nan_coordinate.off"), ErrorKind::NonFinite,
               "nan_coordinate.off:4: vertex 1 has a non-finite coordinate (nan)");
  EXPECT_ERROR(file_error(bad + "gamer__projective.off"), ErrorKind::Malformed,
               "gamer__projective.off: truncated: header announces 20 faces, file has 16");
}

TEST(IoRealFiles, BadFilesWithValidSyntaxRead) {
  // These are refused later (topology / geometry), not by the reader.
  for (const char* file :
       {"cfwen__eight.hole.off", "vhacd__crank.off", "gamer__klein.off", "cgal551__elk.off"}) {
    const TriangleMesh m = read_mesh(kShared + "/data/bad/" + file);
    expect_consistent(m);
    EXPECT_FALSE(m.triangles.empty()) << file;
  }
}

struct GoodFile {
  const char* file;
  std::size_t vertices;
  std::size_t faces;
  const char* format;
};

TEST(IoRealFiles, GoodFilesHaveTheReadmeCounts) {
  const GoodFile files[] = {
      {"igltests__TinyTorus.obj", 24, 48, "obj"},
      {"cfwen__eight.off", 766, 1536, "off"},
      {"avax__Kitten.off", 1850, 3700, "off"},
      {"trimesh__1002_tray_bottom.STL", 2216, 4520, "stl-ascii"},
      {"trimesh__fixed_top.ply", 2374, 4772, "ply-binary"},
      {"igltut__fertility.off", 4494, 9000, "off"},
      {"vhacd__casting.off", 5096, 10224, "off"},
      {"cgal551__knot2.off", 5760, 11520, "off"},
      {"cgal551__cheese.off", 8629, 17786, "off"},
      {"cgal551__turbine.off", 9210, 18460, "off"},
      {"c3dtm__rocker-arm.obj", 10044, 20088, "obj"},
      {"oded__skull.obj", 49999, 100002, "obj"},
      {"derived__cheese_subdiv2.ply", 142024, 284576, "ply-binary"},
      {"derived__Teapot_subdiv2.ply", 520162, 1040320, "ply-binary"},
  };
  for (const GoodFile& g : files) {
    SCOPED_TRACE(g.file);
    const TriangleMesh m = read_mesh(kShared + "/data/good/" + g.file);
    expect_consistent(m);
    EXPECT_EQ(m.vertices.size(), g.vertices);
    EXPECT_EQ(m.triangles.size(), g.faces);
    EXPECT_EQ(m.format, g.format);
    // All these files are triangle meshes: one triangle per face record.
    ASSERT_FALSE(m.source_face.empty());
    EXPECT_EQ(static_cast<std::size_t>(m.source_face.back()) + 1, g.faces);
  }
}

TEST(IoRealFiles, StlVerticesFollowFirstAppearance) {
  const std::string path = kShared + "/data/good/trimesh__1002_tray_bottom.STL";
  const TriangleMesh m = read_mesh(path);
  EXPECT_EQ(m.welded_corners, 3 * 4520 - 2216);
  EXPECT_EQ(m.triangles[0], (Triangle{0, 1, 2}));  // the first facet's corners are new
  const std::string text = slurp(path);
  std::size_t at = text.find("vertex");
  ASSERT_NE(at, std::string::npos);
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(text.c_str() + at, "vertex %lf %lf %lf", &x, &y, &z), 3);
  EXPECT_EQ(m.vertices[0], (Point{x, y, z}));
  EXPECT_EQ(m.source_line[0], 2);  // "solid ..." then "facet normal ..."
  // Every vertex id first appears after all smaller ids.
  Index next = 0;
  for (const Triangle& t : m.triangles) {
    for (Index v : t) {
      ASSERT_LE(v, next);
      if (v == next) ++next;
    }
  }
  EXPECT_EQ(static_cast<std::size_t>(next), m.vertices.size());
}

TEST(IoRealFiles, PolygonFacesAreTriangulated) {
  const TriangleMesh m = read_mesh(kShared + "/data/tricky/cgal551__double-torus-example.off");
  expect_consistent(m);
  EXPECT_EQ(m.vertices.size(), 231u);
  EXPECT_GT(m.triangles.size(), 220u);  // 220 polygons, some with up to 7 sides
  EXPECT_EQ(m.source_face.back(), 219);
  for (const Triangle& t : m.triangles) {
    EXPECT_NE(t[0], t[1]);
    EXPECT_NE(t[1], t[2]);
    EXPECT_NE(t[0], t[2]);
  }
  // Euler characteristic of a closed genus-2 surface: V - E + F = -2, with E = 3F/2.
  const auto v = static_cast<std::int64_t>(m.vertices.size());
  const auto f = static_cast<std::int64_t>(m.triangles.size());
  EXPECT_EQ(2 * v - f, -4);
}

TEST(IoRealFiles, TrickyFilesRead) {
  for (const char* file :
       {"c3dtm__spot.obj", "vhacd__octopus.off", "gamer__complex-myocardial-surfacemesh.off"}) {
    const TriangleMesh m = read_mesh(kShared + "/data/tricky/" + file);
    expect_consistent(m);
    EXPECT_FALSE(m.triangles.empty()) << file;
  }
}

}  // namespace
}  // namespace htloops
