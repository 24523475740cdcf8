// Basic types shared by every stage of the pipeline.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace htloops {

// One index type for vertices, edges, triangles and tets: dense ids into flat arrays.
using Index = std::int32_t;

using Point = std::array<double, 3>;
using Triangle = std::array<Index, 3>;

// A triangle soup as read from a file, before validation.
// Vertex ids are the file's vertex order (after STL welding). Polygons are fan-triangulated
// around their first vertex, as the referee does, so that loops walk the same edges.
struct TriangleMesh {
  std::vector<Point> vertices;      // #V
  std::vector<Triangle> triangles;  // #T, ids into vertices
  // For each triangle, the 0-based face record of the file it came from (polygons give
  // several triangles), and the 1-based line of that record (0 for binary files).
  std::vector<Index> source_face;
  std::vector<std::int64_t> source_line;
  std::string format;  // "off", "obj", "ply-ascii", "ply-binary", "stl-ascii", "stl-binary"
  std::int64_t welded_corners = 0;  // STL: corners merged into an earlier vertex
};

}  // namespace htloops
