// Tests of io/read_mesh: every format on small hand-written meshes, every error class, and
// robustness against truncated and corrupted input (the real files: tests/shared).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "htloops/core/errors.hpp"
#include "htloops/core/types.hpp"
#include "htloops/io/read_mesh.hpp"
#include "io_checks.hpp"
#include "test_data.hpp"

namespace htloops {
namespace {

using namespace testing_io;

using namespace std::string_literals;

TriangleMesh parse(const std::string& data, const std::string& ext) {
  return read_mesh_from_string(data, ext, "x." + ext);
}

// The error that parsing throws; a test failure if it parses.
Error parse_error(const std::string& data, const std::string& ext) {
  try {
    parse(data, ext);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without error:\n" << data.substr(0, 200);
  return Error(ErrorKind::Internal, "(no error)");
}

// Little- or big-endian binary writer for PLY and STL test files.
struct Bytes {
  std::string data;
  bool big_endian = false;

  template <class T>
  Bytes& put(T value) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
    data.append(b, sizeof(T));
    return *this;
  }
  Bytes& text(const std::string& s) {
    data += s;
    return *this;
  }
};

const std::vector<Point> kTetVertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<Triangle> kTetTriangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

void expect_tetrahedron(const TriangleMesh& m) {
  expect_consistent(m);
  EXPECT_EQ(m.vertices, kTetVertices);
  EXPECT_EQ(m.triangles, kTetTriangles);
  EXPECT_EQ(m.source_face, (std::vector<Index>{0, 1, 2, 3}));
  EXPECT_EQ(m.welded_corners, 0);
}

// ------------------------------------------------------------------------------------- OFF

const char* kTetOff =
    "OFF\n"
    "4 4 6\n"
    "0 0 0\n"
    "1 0 0\n"
    "0 1 0\n"
    "0 0 1\n"
    "3 0 2 1\n"
    "3 0 1 3\n"
    "3 1 2 3\n"
    "3 0 3 2\n";

TEST(IoOff, Tetrahedron) {
  const TriangleMesh m = parse(kTetOff, "off");
  expect_tetrahedron(m);
  EXPECT_EQ(m.format, "off");
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{7, 8, 9, 10}));
}

// The tetrahedron as binary OFF (Geomview's layout) in one byte order; `keyword` a variant
// (COFF: four colour floats per vertex), with a colour (one value) on every face.
std::string tet_off_binary(bool big_endian, const std::string& keyword = "OFF") {
  Bytes b;
  b.big_endian = big_endian;
  b.text(keyword + " BINARY\n").put<std::int32_t>(4).put<std::int32_t>(4).put<std::int32_t>(6);
  for (const Point& p : kTetVertices) {
    for (const double x : p) b.put(static_cast<float>(x));
    if (keyword == "COFF")
      for (int c = 0; c < 4; ++c) b.put(0.5f);
  }
  for (const Triangle& t : kTetTriangles) {
    b.put<std::int32_t>(3);
    for (const Index v : t) b.put<std::int32_t>(v);
    b.put<std::int32_t>(1).put<std::int32_t>(7);  // one colour value
  }
  return b.data;
}

TEST(IoOff, BinaryInBothByteOrders) {
  for (const bool big : {true, false})
    for (const std::string keyword : {"OFF", "COFF"}) {
      const TriangleMesh m = parse(tet_off_binary(big, keyword), "off");
      expect_tetrahedron(m);
      EXPECT_EQ(m.format, "off");
    }
  // Cut short, or with an index out of range: refused, naming the face and its byte.
  const std::string whole = tet_off_binary(true);
  EXPECT_ERROR(parse_error(whole.substr(0, whole.size() - 10), "off"), ErrorKind::Malformed,
               "truncated: the file ends in binary OFF face 3");
  std::string bad = whole;
  bad[bad.size() - 9] = 9;  // face 3's last index, big-endian: its low byte
  EXPECT_ERROR(parse_error(bad, "off"), ErrorKind::IndexOutOfRange, "binary OFF face 3 (byte");
  EXPECT_ERROR(parse_error("OFF BINARY\n\x7f\0\0\0\0\0\0\x7f\0\0\0\0"s, "off"), ErrorKind::Malformed,
               "do not fit its 12 bytes");
}

TEST(IoObj, ABackslashContinuesALine) {
  const TriangleMesh m = parse("v 0 0 0\nv 1 0 0 \\\n\nv 0 1 0\nv 0 0 \\\n 1\nf 1 3 \\\n 2\n"
                               "f 1 2 \\\n\t\\\n 4\nf 2 3 4\nf 1 4 3\n", "obj");
  expect_tetrahedron(m);
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{7, 9, 12, 13}));
}

TEST(IoOff, CommentsColoursCountsOnHeaderLineAndCrlf) {
  const std::string data =
      "# a comment before the header\r\n"
      "COFF 4 4 0 # counts on the header line\r\n"
      "\r\n"
      "0 0 0 255 0 0 255\r\n"
      "# a comment between vertices\r\n"
      "1 0 0 0 255 0 255\r\n"
      "0 1 0 0 0 255 255 # trailing comment\r\n"
      "0 0 1 9 9 9 9\r\n"
      "3 0 2 1 255 0 0\r\n"
      "3 0 1 3\r\n"
      "\r\n"
      "3 1 2 3 0.5 0.5 0.5 1\r\n"
      "3 0 3 2#no space before the comment\r\n";
  const TriangleMesh m = parse(data, "off");
  expect_tetrahedron(m);
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{9, 10, 12, 13}));
}

TEST(IoOff, NumberForms) {
  const TriangleMesh m =
      parse("OFF\n3 1 0\n+1.5 -0.25 1e-3\n.5 5. -0\n1E2 -2.5e+1 0.0\n3 0 1 2\n", "off");
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[0], (Point{1.5, -0.25, 1e-3}));
  EXPECT_EQ(m.vertices[1], (Point{0.5, 5.0, 0.0}));
  EXPECT_EQ(m.vertices[2], (Point{100.0, -25.0, 0.0}));
}

TEST(IoOff, CubeWithQuads) {
  const std::string data =
      "OFF\n8 6 12\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const TriangleMesh m = parse(data, "off");
  expect_consistent(m);
  ASSERT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.triangles[0], (Triangle{0, 3, 2}));
  EXPECT_EQ(m.triangles[1], (Triangle{0, 2, 1}));
  EXPECT_EQ(m.triangles[10], (Triangle{3, 0, 4}));
  EXPECT_EQ(m.triangles[11], (Triangle{3, 4, 7}));
  EXPECT_EQ(m.source_face, (std::vector<Index>{0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5}));
  EXPECT_EQ(m.source_line[11], 16);
}

const std::vector<Triangle> kPentagonFan = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};

TEST(IoFanTriangulation, PentagonInEveryFormat) {
  const TriangleMesh off =
      parse("OFF\n5 1 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 0 1 2 3 4\n", "off");
  EXPECT_EQ(off.triangles, kPentagonFan);
  EXPECT_EQ(off.source_face, (std::vector<Index>{0, 0, 0}));
  EXPECT_EQ(off.source_line, (std::vector<std::int64_t>{8, 8, 8}));

  // Rotating the polygon changes the fan: the first vertex is the apex.
  const TriangleMesh rotated =
      parse("OFF\n5 1 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 2 3 4 0 1\n", "off");
  EXPECT_EQ(rotated.triangles, (std::vector<Triangle>{{2, 3, 4}, {2, 4, 0}, {2, 0, 1}}));

  const TriangleMesh obj =
      parse("v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n", "obj");
  EXPECT_EQ(obj.triangles, kPentagonFan);

  const TriangleMesh ply = parse(
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 0 1 2 3 4\n",
      "ply");
  EXPECT_EQ(ply.triangles, kPentagonFan);
}

// ------------------------------------------------------------------------------------- OBJ

TEST(IoObj, TetrahedronWithAllIndexForms) {
  const std::string data =
      "# exported by hand\n"
      "mtllib tet.mtl\n"
      "o tet\n"
      "v 0 0 0\n"
      "v 1 0 0 1.0\n"          // optional w
      "v 0 1 0 0.5 0.5 0.5\n"  // vertex colours
      "v 0 0 1\n"
      "vt 0 0\nvt 1 0\nvt 0 1\n"
      "vn 0 0 1\n"
      "g side\n"
      "usemtl red\n"
      "s off\n"
      "f 1 3 2\n"           // a
      "f 1/1 2/2 4/3\n"     // a/b
      "f 2//1 3//1 4//1\n"  // a//c
      "l 1 2\n"
      "f -3/1/1 -1/2/1 -2/3/1\n";  // a/b/c, relative: 4 vertices so far -> 1 3 2 (0-based)
  const TriangleMesh m = parse(data, "obj");
  expect_consistent(m);
  EXPECT_EQ(m.format, "obj");
  EXPECT_EQ(m.vertices, kTetVertices);
  EXPECT_EQ(m.triangles, (std::vector<Triangle>{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {1, 3, 2}}));
  EXPECT_EQ(m.source_face, (std::vector<Index>{0, 1, 2, 3}));
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{15, 16, 17, 19}));
}

TEST(IoObj, RelativeIndicesUseTheCountSoFar) {
  // The second triangle's -1 is vertex 5 (0-based), defined after the first face.
  const std::string data = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nv 1 1 1\nf -1 -2 -3\n";
  const TriangleMesh m = parse(data, "obj");
  EXPECT_EQ(m.triangles, (std::vector<Triangle>{{0, 1, 2}, {4, 3, 2}}));
}

TEST(IoObj, CrlfAndQuads) {
  const TriangleMesh m = parse("v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nf 1 2 3 4\r\n", "obj");
  EXPECT_EQ(m.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{5, 5}));
}

// ------------------------------------------------------------------------------------- PLY

// A tetrahedron with uchar colours and a list property on the vertices, an extra element
// between vertex and face, and extra properties around the face list.
const char* kTetPlyAsciiHeader =
    "ply\n"
    "format ascii 1.0\n"
    "comment made by hand\n"
    "obj_info nothing\n"
    "element vertex 4\n"
    "property uchar red\n"
    "property float x\n"
    "property double y\n"
    "property list uchar float weights\n"
    "property int z\n"
    "property uchar green\n"
    "element material 2\n"
    "property float shininess\n"
    "property list int int ids\n"
    "element face 4\n"
    "property int flags\n"
    "property list uchar int vertex_indices\n"
    "property uchar blue\n"
    "end_header\n";

const char* kTetPlyAsciiBody =
    "255 0 0 2 0.5 0.5 0 7\n"
    "0 1 0 0 0 8\n"
    "9 0 1 3 1 2 3 0 9\n"
    "1 0 0 1 4 1 10\n"
    "0.5 3 1 2 3\n"
    "0.25 0\n"
    "17 3 0 2 1 1\n"
    "17 3 0 1 3 2\n"
    "17 3 1 2 3 3\n"
    "17 3 0 3 2 4\n";

TEST(IoPly, AsciiSkipsExtraElementsAndProperties) {
  const TriangleMesh m = parse(std::string(kTetPlyAsciiHeader) + kTetPlyAsciiBody, "ply");
  expect_tetrahedron(m);
  EXPECT_EQ(m.format, "ply-ascii");
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{26, 27, 28, 29}));
}

TEST(IoPly, AsciiCrlf) {
  std::string data = std::string(kTetPlyAsciiHeader) + kTetPlyAsciiBody;
  std::string crlf;
  for (char c : data) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const TriangleMesh m = parse(crlf, "ply");
  expect_tetrahedron(m);
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{26, 27, 28, 29}));
}

// The same tetrahedron in binary, with other types: double / short coordinates, an extra
// element with a list, vertex_index with uint8 count and uint32 indices.
std::string tet_ply_binary(bool big_endian) {
  Bytes b;
  b.big_endian = big_endian;
  b.text(std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\n"
         "comment binary test\n"
         "element vertex 4\n"
         "property double x\n"
         "property uchar red\n"
         "property float y\n"
         "property list ushort char offsets\n"
         "property short z\n"
         "element edge 2\n"
         "property list uint8 uint16 pair\n"
         "property float weight\n"
         "element face 4\n"
         "property list uint8 uint32 vertex_index\n"
         "property int16 flags\n"
         "end_header\n");
  for (std::size_t v = 0; v < kTetVertices.size(); ++v) {
    const Point& p = kTetVertices[v];
    b.put<double>(p[0]).put<std::uint8_t>(200).put<float>(static_cast<float>(p[1]));
    b.put<std::uint16_t>(static_cast<std::uint16_t>(v));  // list of v chars
    for (std::size_t i = 0; i < v; ++i) b.put<std::int8_t>(-1);
    b.put<std::int16_t>(static_cast<std::int16_t>(p[2]));
  }
  b.put<std::uint8_t>(2).put<std::uint16_t>(0).put<std::uint16_t>(1).put<float>(0.5f);
  b.put<std::uint8_t>(3).put<std::uint16_t>(1).put<std::uint16_t>(2).put<std::uint16_t>(3);
  b.put<float>(0.25f);
  for (const Triangle& t : kTetTriangles) {
    b.put<std::uint8_t>(3);
    for (Index v : t) b.put<std::uint32_t>(static_cast<std::uint32_t>(v));
    b.put<std::int16_t>(-7);
  }
  return b.data;
}

TEST(IoPly, BinaryLittleEndian) {
  const TriangleMesh m = parse(tet_ply_binary(false), "ply");
  expect_tetrahedron(m);
  EXPECT_EQ(m.format, "ply-binary");
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{0, 0, 0, 0}));
}

TEST(IoPly, BinaryBigEndian) {
  const TriangleMesh m = parse(tet_ply_binary(true), "ply");
  expect_tetrahedron(m);
  EXPECT_EQ(m.format, "ply-binary");
}

TEST(IoPly, BinaryWithCrlfHeaderAndFaceBeforeVertex) {
  Bytes b;
  b.text(
      "ply\r\nformat binary_little_endian 1.0\r\nelement face 1\r\n"
      "property list char short vertex_indices\r\nelement vertex 3\r\n"
      "property float x\r\nproperty float y\r\nproperty float z\r\nend_header\r\n");
  b.put<std::int8_t>(3).put<std::int16_t>(2).put<std::int16_t>(1).put<std::int16_t>(0);
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b.put<float>(c);
  const TriangleMesh m = parse(b.data, "ply");
  EXPECT_EQ(m.triangles, (std::vector<Triangle>{{2, 1, 0}}));
  EXPECT_EQ(m.vertices, (std::vector<Point>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
}

// ------------------------------------------------------------------------------------- STL

std::string tet_stl_ascii() {
  std::string s = "solid tet\n";
  for (const Triangle& t : kTetTriangles) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (Index v : t) {
      const Point& p = kTetVertices[static_cast<std::size_t>(v)];
      s += "      vertex " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " +
           std::to_string(p[2]) + "\n";
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid tet\n";
}

std::string tet_stl_binary(const std::string& header) {
  Bytes b;
  std::string h = header;
  h.resize(80, ' ');
  b.text(h).put<std::uint32_t>(4);
  for (const Triangle& t : kTetTriangles) {
    for (int i = 0; i < 3; ++i) b.put<float>(0.f);
    for (Index v : t) {
      for (double c : kTetVertices[static_cast<std::size_t>(v)]) {
        b.put<float>(static_cast<float>(c));
      }
    }
    b.put<std::uint16_t>(0);
  }
  return b.data;
}

// STL corners in file order are 0 2 1 | 0 1 3 | 1 2 3 | 0 3 2; first appearance renumbers
// the vertices 0 2 1 3 as 0 1 2 3.
const std::vector<Point> kTetStlVertices = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
const std::vector<Triangle> kTetStlTriangles = {{0, 1, 2}, {0, 2, 3}, {2, 1, 3}, {0, 3, 1}};

TEST(IoStl, AsciiWeldsCornersInFirstAppearanceOrder) {
  const TriangleMesh m = parse(tet_stl_ascii(), "stl");
  expect_consistent(m);
  EXPECT_EQ(m.format, "stl-ascii");
  EXPECT_EQ(m.vertices, kTetStlVertices);
  EXPECT_EQ(m.triangles, kTetStlTriangles);
  EXPECT_EQ(m.welded_corners, 8);
  EXPECT_EQ(m.source_face, (std::vector<Index>{0, 1, 2, 3}));
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{2, 9, 16, 23}));
}

TEST(IoStl, Binary) {
  const TriangleMesh m = parse(tet_stl_binary("binary tet"), "stl");
  expect_consistent(m);
  EXPECT_EQ(m.format, "stl-binary");
  EXPECT_EQ(m.vertices, kTetStlVertices);
  EXPECT_EQ(m.triangles, kTetStlTriangles);
  EXPECT_EQ(m.welded_corners, 8);
  EXPECT_EQ(m.source_line, (std::vector<std::int64_t>{0, 0, 0, 0}));
}

TEST(IoStl, BinaryWhoseHeaderStartsWithSolid) {
  const TriangleMesh m = parse(tet_stl_binary("solid but binary"), "stl");
  EXPECT_EQ(m.format, "stl-binary");
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles, kTetStlTriangles);
}

TEST(IoStl, PlusAndMinusZeroAreWelded) {
  std::string s = tet_stl_ascii();
  const std::string origin = "vertex 0.000000 0.000000 0.000000";
  const std::size_t first = s.find(origin);
  ASSERT_NE(first, std::string::npos);
  const std::size_t later = s.find(origin, first + 1);
  ASSERT_NE(later, std::string::npos);
  s.replace(later, origin.size(), "vertex -0.0 0.000000 -0");
  const TriangleMesh m = parse(s, "stl");
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles, kTetStlTriangles);
}

// A strip of n facets over the points P(k) = (k, k % 2, -0): vertex k is P(k), facet i is
// (i, i+1, i+2). Big enough for the weld table to grow several times.
TEST(IoStl, LongStripWeldsInOrderInBothEncodings) {
  constexpr int n = 5000;
  auto point = [](int k) { return Point{static_cast<double>(k), k % 2 ? 1.0 : 0.0, -0.0}; };
  std::string ascii = "solid strip\n";
  Bytes binary;
  binary.text(std::string(80, ' ')).put<std::uint32_t>(n);
  for (int i = 0; i < n; ++i) {
    ascii += "facet normal 0 0 1\nouter loop\n";
    for (int j = 0; j < 3; ++j) binary.put<float>(0.f);
    for (int k = i; k < i + 3; ++k) {
      const Point p = point(k);
      // The origin's later appearances are written as +0: still the same vertex.
      const char* z = k == 0 && i > 0 ? "0" : "-0";
      ascii += "vertex " + std::to_string(k) + " " + (k % 2 ? "1" : "0") + " " + z + "\n";
      for (double c : p) binary.put<float>(static_cast<float>(c));
    }
    ascii += "endloop\nendfacet\n";
    binary.put<std::uint16_t>(0);
  }
  ascii += "endsolid strip\n";
  for (const std::string& data : {ascii, binary.data}) {
    const TriangleMesh m = parse(data, "stl");
    expect_consistent(m);
    ASSERT_EQ(m.vertices.size(), static_cast<std::size_t>(n + 2));
    EXPECT_EQ(m.welded_corners, 3 * n - (n + 2));
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(m.triangles[i], (Triangle{i, i + 1, i + 2})) << m.format << " facet " << i;
    }
    for (int k = 0; k < n + 2; ++k) ASSERT_EQ(m.vertices[k], point(k)) << m.format;
    EXPECT_TRUE(std::signbit(m.vertices[0][2]));  // the first corner's -0 is kept
  }
}

TEST(IoStl, MultipleSolidsAndUpperCaseKeywords) {
  std::string s = tet_stl_ascii();
  std::string upper;
  for (char c : s) upper += static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  const TriangleMesh m = parse(s + upper, "stl");
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 8u);
  EXPECT_EQ(m.welded_corners, 20);
  EXPECT_EQ(m.source_face[7], 7);
}

// ------------------------------------------------------------------------- dispatch, files

class IoFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("htloops_io_test_" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string write(const std::string& file, const std::string& data) {
    const std::string path = (dir_ / file).string();
    std::ofstream(path, std::ios::binary) << data;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(IoFiles, ExtensionIsCaseInsensitive) {
  EXPECT_EQ(read_mesh(write("foo.STL", tet_stl_binary("x"))).format, "stl-binary");
  EXPECT_EQ(read_mesh(write("foo.Off", kTetOff)).format, "off");
  EXPECT_EQ(read_mesh(write("foo.PLY", tet_ply_binary(true))).format, "ply-binary");
  EXPECT_EQ(read_mesh(write("foo.bar.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")).format, "obj");
  EXPECT_EQ(read_mesh_from_string(kTetOff, ".OFF", "m").format, "off");
}

TEST_F(IoFiles, UnreadableFiles) {
  EXPECT_ERROR(file_error((dir_ / "missing.off").string()), ErrorKind::Unreadable,
               "missing.off: cannot open file");
  EXPECT_ERROR(file_error(dir_.string()), ErrorKind::Unreadable, "directory");
  std::filesystem::create_directories(dir_ / "folder.off");
  EXPECT_ERROR(file_error((dir_ / "folder.off").string()), ErrorKind::Unreadable, "directory");
  EXPECT_ERROR(file_error(write("mesh.xyz", kTetOff)), ErrorKind::Unreadable,
               "unknown mesh format '.xyz'");
  EXPECT_ERROR(file_error(write("mesh", kTetOff)), ErrorKind::Unreadable, "no file extension");
  const std::string locked = write("locked.off", kTetOff);
  std::filesystem::permissions(locked, std::filesystem::perms::none);
  if (!std::ifstream(locked)) {  // root can read anything: then the check is meaningless
    EXPECT_ERROR(file_error(locked), ErrorKind::Unreadable, "locked.off: cannot open file");
  }
  EXPECT_ERROR(parse_error(kTetOff, "stlx"), ErrorKind::Unreadable, "unknown mesh format");
}

// ---------------------------------------------------------------------------------- errors

TEST(IoErrors, Empty) {
  EXPECT_ERROR(parse_error("", "off"), ErrorKind::Empty, "x.off: empty file");
  EXPECT_ERROR(parse_error(" \n\r\n\t", "ply"), ErrorKind::Empty, "x.ply: empty file");
  EXPECT_ERROR(parse_error("", "stl"), ErrorKind::Empty, "empty file");
  EXPECT_ERROR(parse_error("# only a comment\n", "off"), ErrorKind::Empty, "empty file");
  EXPECT_ERROR(parse_error("OFF\n0 0 0\n", "off"), ErrorKind::Empty,
               "x.off: no faces (mesh is empty)");
  EXPECT_ERROR(parse_error("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "off"), ErrorKind::Empty,
               "no faces");
  EXPECT_ERROR(parse_error("v 0 0 0\nv 1 0 0\nvt 0 0\n", "obj"), ErrorKind::Empty, "no faces");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 0\n"
                           "property list uchar int vertex_indices\nend_header\n",
                           "ply"),
               ErrorKind::Empty, "no faces");
  EXPECT_ERROR(parse_error("solid x\nendsolid x\n", "stl"), ErrorKind::Empty, "no faces");
  Bytes b;
  b.text(std::string(80, 'h')).put<std::uint32_t>(0);
  EXPECT_ERROR(parse_error(b.data, "stl"), ErrorKind::Empty, "no faces");
}

TEST(IoErrors, OffMalformed) {
  EXPECT_ERROR(parse_error("OFX\n3 1 0\n", "off"), ErrorKind::Malformed,
               "x.off:1: not an OFF file");
  EXPECT_ERROR(parse_error("OFF BINARY\n", "off"), ErrorKind::Malformed, "binary OFF ends before its counts");
  EXPECT_ERROR(parse_error("OFF\n3 x 0\n", "off"), ErrorKind::Malformed,
               "x.off:2: expected the counts");
  EXPECT_ERROR(parse_error("OFF\n-3 1 0\n", "off"), ErrorKind::Malformed, "x.off:2:");
  EXPECT_ERROR(parse_error("OFF\n", "off"), ErrorKind::Malformed, "truncated");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\nabc 0 0\n", "off"), ErrorKind::Malformed,
               "x.off:3: vertex 0: expected 3 coordinates, got 'abc'");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 0\n1 0\n", "off"), ErrorKind::Malformed,
               "x.off:4: vertex 1: expected 3 coordinates, got 2");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 0\n1 0 1.5x\n", "off"), ErrorKind::Malformed,
               "got '1.5x'");
  EXPECT_ERROR(parse_error("OFF\n8 12 0\n0 0 0\n1 0 0\n", "off"), ErrorKind::Malformed,
               "x.off: truncated: header announces 8 vertices, file ends after 2 (line 4)");
  EXPECT_ERROR(parse_error("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "off"),
               ErrorKind::Malformed, "x.off: truncated: header announces 2 faces, file has 1");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "off"), ErrorKind::Malformed,
               "x.off:6: face 0 has 2 vertices");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "off"),
               ErrorKind::Malformed, "x.off:6: face 0 announces 4 vertices but lists 3");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1.0 2\n", "off"),
               ErrorKind::Malformed, "x.off:6: face 0: expected a vertex index, got '1.0'");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0 1 2\n", "off"), ErrorKind::Malformed,
               "x.off:6:");
  // Huge counts are refused or reported as truncation, without allocating for them.
  EXPECT_ERROR(parse_error("OFF\n2000000000 2000000000 0\n0 0 0\n", "off"), ErrorKind::Malformed,
               "file ends after 1");
  EXPECT_ERROR(parse_error("OFF\n9000000000 1 0\n0 0 0\n", "off"), ErrorKind::Malformed,
               "more than htloops supports");
}

TEST(IoErrors, OffIndexOutOfRange) {
  EXPECT_ERROR(parse_error("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 7\n", "off"),
               ErrorKind::IndexOutOfRange,
               "x.off:8: face 1 refers to vertex 7, but the file has 4 vertices (0..3)");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "off"),
               ErrorKind::IndexOutOfRange, "x.off:6: face 0 refers to vertex -1");
}

TEST(IoErrors, NonFinite) {
  EXPECT_ERROR(parse_error("OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "off"),
               ErrorKind::NonFinite, "x.off:3: vertex 0 has a non-finite coordinate (nan)");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", "off"),
               ErrorKind::NonFinite, "x.off:4: vertex 1 has a non-finite coordinate (inf)");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 -Infinity\n3 0 1 2\n", "off"),
               ErrorKind::NonFinite, "x.off:5: vertex 2 has a non-finite coordinate (-inf)");
  EXPECT_ERROR(parse_error("OFF\n3 1 0\n0 0 1e999\n1 0 0\n0 1 0\n3 0 1 2\n", "off"),
               ErrorKind::NonFinite, "(inf)");
  EXPECT_ERROR(parse_error("v 0 0 0\nv NaN 0 0\nv 0 1 0\nf 1 2 3\n", "obj"), ErrorKind::NonFinite,
               "x.obj:2: vertex 1");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 1\n"
                           "property list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n",
                           "ply"),
               ErrorKind::NonFinite, "x.ply:12: vertex 2 has a non-finite coordinate (inf)");
  Bytes b;
  b.text(
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n");
  b.big_endian = true;
  for (float c : {0.f, 0.f, 0.f, 1.f, std::nanf(""), 0.f, 0.f, 1.f, 0.f}) b.put<float>(c);
  b.put<std::uint8_t>(3).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int32_t>(2);
  EXPECT_ERROR(parse_error(b.data, "ply"), ErrorKind::NonFinite,
               "x.ply: vertex 1 has a non-finite coordinate (nan)");
  std::string stl = tet_stl_binary("x");
  const float inf = INFINITY;
  std::memcpy(&stl[84 + 50 + 12 + 4], &inf, 4);
  EXPECT_ERROR(parse_error(stl, "stl"), ErrorKind::NonFinite, "facet 1 has a non-finite");
  std::string ascii = tet_stl_ascii();
  ascii.replace(ascii.find("vertex 1.000000"), 15, "vertex nan");  // facet 0's third corner
  EXPECT_ERROR(parse_error(ascii, "stl"), ErrorKind::NonFinite,
               "x.stl:6: facet 0 has a non-finite vertex coordinate (nan)");
}

TEST(IoErrors, ObjMalformedAndOutOfRange) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  EXPECT_ERROR(parse_error(v + "f 1 2\n", "obj"), ErrorKind::Malformed,
               "x.obj:5: face 0 has 2 vertices");
  EXPECT_ERROR(parse_error(v + "f 1 2 3\nf 1 x 3\n", "obj"), ErrorKind::Malformed,
               "x.obj:6: face 1: expected a vertex index, got 'x'");
  EXPECT_ERROR(parse_error(v + "f 1 /2 3\n", "obj"), ErrorKind::Malformed, "x.obj:5:");
  EXPECT_ERROR(parse_error("v 0 0\n", "obj"), ErrorKind::Malformed,
               "x.obj:1: vertex 0: expected 3 coordinates, got 2");
  EXPECT_ERROR(parse_error("v 0 0 zero\n", "obj"), ErrorKind::Malformed, "got 'zero'");
  EXPECT_ERROR(parse_error(v + "f 1 2 3\nf 1 2 8\n", "obj"), ErrorKind::IndexOutOfRange,
               "x.obj:6: face 1 refers to vertex 7 (OBJ index 8), but the file has 4 vertices");
  EXPECT_ERROR(parse_error(v + "f 0 1 2\n", "obj"), ErrorKind::IndexOutOfRange,
               "x.obj:5: face 0 uses OBJ index 0");
  EXPECT_ERROR(parse_error(v + "f -1 -2 -5\n", "obj"), ErrorKind::IndexOutOfRange,
               "x.obj:5: face 0 uses relative OBJ index -5, but only 4 vertices");
  EXPECT_ERROR(parse_error(v + "f 1 2 99999999999\n", "obj"), ErrorKind::IndexOutOfRange,
               "x.obj:5:");
}

const std::string kPlyTriHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kPlyTriVertices = "0 0 0\n1 0 0\n0 1 0\n";

TEST(IoErrors, PlyHeader) {
  EXPECT_ERROR(parse_error("plx\n", "ply"), ErrorKind::Malformed, "not a PLY file");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement vertex 3\n", "ply"),
               ErrorKind::Malformed, "no 'end_header'");
  EXPECT_ERROR(parse_error("ply\nformat binary_middle_endian 1.0\nend_header\n", "ply"),
               ErrorKind::Malformed, "x.ply:2: unsupported PLY format 'binary_middle_endian'");
  EXPECT_ERROR(parse_error("ply\nelement vertex 0\nend_header\n", "ply"), ErrorKind::Malformed,
               "no 'format' line");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nproperty float x\nend_header\n", "ply"),
               ErrorKind::Malformed, "x.ply:3: bad PLY header: 'property' before any 'element'");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement vertex 3\nproperty real x\n", "ply"),
               ErrorKind::Malformed, "x.ply:4: bad PLY header: unknown property type 'real'");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement vertex -3\n", "ply"),
               ErrorKind::Malformed, "x.ply:3:");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement face 1\n"
                           "property list float int vertex_indices\n",
                           "ply"),
               ErrorKind::Malformed, "count type must be an integer");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nbogus line\n", "ply"), ErrorKind::Malformed,
               "x.ply:3: bad PLY header: unexpected line 'bogus line'");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 1\n"
                           "property list uchar int corners\nend_header\n" +
                               kPlyTriVertices + "3 0 1 2\n",
                           "ply"),
               ErrorKind::Malformed, "no 'vertex_indices'");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nelement face 1\n"
                           "property list uchar int vertex_indices\nend_header\n",
                           "ply"),
               ErrorKind::Malformed, "no 'z' property");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement face 1\n"
                           "property list uchar int vertex_indices\nend_header\n3 0 1 2\n",
                           "ply"),
               ErrorKind::Malformed, "no 'vertex' element");
  EXPECT_ERROR(parse_error("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n" +
                               kPlyTriVertices,
                           "ply"),
               ErrorKind::Empty, "no 'face' element");
}

TEST(IoErrors, PlyAsciiData) {
  EXPECT_ERROR(parse_error(kPlyTriHeader + kPlyTriVertices + "2 0 1\n", "ply"),
               ErrorKind::Malformed, "x.ply:13: face 0 has 2 vertices");
  EXPECT_ERROR(parse_error(kPlyTriHeader + kPlyTriVertices + "3 0 1 5\n", "ply"),
               ErrorKind::IndexOutOfRange,
               "x.ply:13: face 0 refers to vertex 5, but the file has 3 vertices (0..2)");
  EXPECT_ERROR(parse_error(kPlyTriHeader + kPlyTriVertices + "3 0 1.5 2\n", "ply"),
               ErrorKind::Malformed, "x.ply:13: face 0: vertex index 1.5 is not an integer");
  EXPECT_ERROR(parse_error(kPlyTriHeader + kPlyTriVertices + "4 0 1 2\n", "ply"),
               ErrorKind::Malformed, "x.ply:13: face 0: list 'vertex_indices' announces 4");
  EXPECT_ERROR(parse_error(kPlyTriHeader + "0 0 0\n1 0\n", "ply"), ErrorKind::Malformed,
               "x.ply:11: vertex 1: line ends before property 'z'");
  EXPECT_ERROR(parse_error(kPlyTriHeader + "0 0 0\n1 0 a\n", "ply"), ErrorKind::Malformed,
               "x.ply:11: vertex 1: expected a number for property 'z', got 'a'");
  EXPECT_ERROR(parse_error(kPlyTriHeader + "0 0 0\n1 0 0\n", "ply"), ErrorKind::Malformed,
               "x.ply: truncated: header announces 3 vertices, file ends after 2 (line 11)");
  EXPECT_ERROR(parse_error(kPlyTriHeader + kPlyTriVertices, "ply"), ErrorKind::Malformed,
               "truncated: header announces 1 faces, file ends after 0");
}

std::string binary_tri_ply(std::uint8_t k, std::int32_t last_index) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n");
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b.put<float>(c);
  b.put<std::uint8_t>(k);
  for (std::uint8_t i = 0; i + 1 < k; ++i) b.put<std::int32_t>(i);
  if (k > 0) b.put<std::int32_t>(last_index);
  return b.data;
}

TEST(IoErrors, PlyBinaryData) {
  EXPECT_EQ(parse(binary_tri_ply(3, 2), "ply").triangles, (std::vector<Triangle>{{0, 1, 2}}));
  EXPECT_ERROR(parse_error(binary_tri_ply(3, 3), "ply"), ErrorKind::IndexOutOfRange,
               "x.ply: face 0 refers to vertex 3, but the file has 3 vertices (0..2)");
  EXPECT_ERROR(parse_error(binary_tri_ply(3, -2), "ply"), ErrorKind::IndexOutOfRange,
               "refers to vertex -2");
  EXPECT_ERROR(parse_error(binary_tri_ply(2, 1), "ply"), ErrorKind::Malformed,
               "x.ply: face 0 has 2 vertices");
  const std::string good = binary_tri_ply(3, 2);
  const std::string cut = good.substr(0, good.size() - 3);
  EXPECT_ERROR(parse_error(cut, "ply"), ErrorKind::Malformed,
               "x.ply: truncated binary data: face element needs more bytes (file ends at byte " +
                   std::to_string(cut.size()) + ")");
  EXPECT_ERROR(parse_error(good.substr(0, good.size() - 14), "ply"), ErrorKind::Malformed,
               "truncated binary data: vertex element");
  // A header announcing far more data than the file holds fails before allocating.
  std::string huge = good;
  huge.replace(huge.find("vertex 3"), 8, "vertex 2000000000");
  EXPECT_ERROR(parse_error(huge, "ply"), ErrorKind::Malformed, "truncated binary data");
}

TEST(IoErrors, Stl) {
  std::string s = tet_stl_ascii();
  const std::size_t loop_end = s.find("    endloop");
  std::string four = s;
  four.insert(loop_end, "      vertex 5 5 5\n");
  EXPECT_ERROR(parse_error(four, "stl"), ErrorKind::Malformed,
               "x.stl:7: facet 0 has more than 3 vertices");
  std::string two = s;
  const std::size_t third = s.find("      vertex 1.000000");
  two.erase(third, s.find('\n', third) + 1 - third);
  EXPECT_ERROR(parse_error(two, "stl"), ErrorKind::Malformed,
               "x.stl:6: expected 'vertex', got 'endloop'");
  EXPECT_ERROR(parse_error(s.substr(0, s.find("endloop", s.size() / 2)), "stl"),
               ErrorKind::Malformed, "truncated: file ends where 'endloop' was expected");
  EXPECT_ERROR(parse_error(s.substr(0, s.rfind("endsolid")), "stl"), ErrorKind::Malformed,
               "without 'endsolid'");
  EXPECT_ERROR(parse_error("solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 a\n", "stl"),
               ErrorKind::Malformed, "x.stl:4: facet 0: expected 3 vertex coordinates, got 'a'");
  EXPECT_ERROR(parse_error("solid x\nfacets\n", "stl"), ErrorKind::Malformed,
               "x.stl:2: expected 'facet' or 'endsolid'");
  const std::string bin = tet_stl_binary("binary");
  EXPECT_ERROR(parse_error(bin.substr(0, bin.size() - 1), "stl"), ErrorKind::Malformed,
               "binary STL header announces 4 triangles (284 bytes), but the file has 283");
  EXPECT_ERROR(parse_error("hello", "stl"), ErrorKind::Malformed, "not an STL file");
}

// ------------------------------------------------------------------------------ robustness

// Parses `data`; returns true if it parsed. Any exception other than htloops::Error fails.
bool parses_or_throws_error(const std::string& data, const std::string& ext) {
  try {
    const TriangleMesh m = read_mesh_from_string(data, ext, "fuzz");
    expect_consistent(m);
    EXPECT_FALSE(m.triangles.empty());
    for (const Point& p : m.vertices) {
      for (double c : p) EXPECT_TRUE(std::isfinite(c));
    }
    return true;
  } catch (const Error&) {
    return false;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "unexpected exception: " << e.what();
  } catch (...) {
    ADD_FAILURE() << "unexpected non-std exception";
  }
  return false;
}

TEST(IoRobustness, TruncatedAndCorruptedInputParsesOrThrowsError) {
  struct Seed {
    std::string data;
    std::string ext;
    bool valid;
  };
  const std::vector<Seed> seeds = {
      {kTetOff, "off", true},
      {"OFF\n5 1 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 0 1 2 3 4\n", "off", true},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1/1 -3//2 3/1/1\nf -4 -3 -1\n", "obj", true},
      {std::string(kTetPlyAsciiHeader) + kTetPlyAsciiBody, "ply", true},
      {tet_ply_binary(false), "ply", true},
      {tet_off_binary(true), "off", true},
      {tet_off_binary(false, "COFF"), "off", true},
      {tet_ply_binary(true), "ply", true},
      {tet_stl_ascii(), "stl", true},
      {tet_stl_binary("solid"), "stl", true},
      {slurp(testing_data::data("torus.obj")), "obj", true},
      {slurp(testing_data::data("cfwen__eight.hole.off")), "off", true},
      // A binary PLY cut inside its vertex data: only corruption of the header matters.
      {slurp(testing_data::data("trimesh__fixed_top.ply")).substr(0, 4000), "ply", false},
  };
  std::mt19937 rng(20240611);
  int parsed = 0, refused = 0;
  for (const auto& [data, ext, valid] : seeds) {
    ASSERT_EQ(parses_or_throws_error(data, ext), valid) << data.substr(0, 80);
    // Truncation at many positions, including every position of small files.
    const std::size_t step = std::max<std::size_t>(1, data.size() / 150);
    for (std::size_t n = 0; n < data.size(); n += step) {
      (parses_or_throws_error(data.substr(0, n), ext) ? parsed : refused)++;
    }
    // Random byte flips, and random bytes replaced by characters that matter to parsers.
    const std::string special = " \n\r\t#-+.e/0123456789nanif\0\xff"s;
    for (int trial = 0; trial < 300; ++trial) {
      std::string s = data;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng() % s.size();
        if (rng() % 2 == 0) {
          s[at] = static_cast<char>(s[at] ^ static_cast<char>(1u << (rng() % 8)));
        } else {
          s[at] = special[rng() % special.size()];
        }
      }
      (parses_or_throws_error(s, ext) ? parsed : refused)++;
    }
  }
  // Both outcomes occur: the corruptions are neither all harmless nor all fatal.
  EXPECT_GT(parsed, 100);
  EXPECT_GT(refused, 100);
}

TEST(IoRobustness, GarbageInEveryFormat) {
  std::mt19937 rng(7);
  for (const char* ext : {"off", "obj", "ply", "stl"}) {
    for (int trial = 0; trial < 200; ++trial) {
      std::string s(1 + rng() % 300, '\0');
      for (char& c : s) c = static_cast<char>(rng() % 256);
      parses_or_throws_error(s, ext);
      parses_or_throws_error(std::string(ext == std::string("stl") ? "solid " : "ply\n") + s, ext);
    }
  }
}

}  // namespace
}  // namespace htloops
