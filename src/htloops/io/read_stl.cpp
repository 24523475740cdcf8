// STL, ascii or binary. STL stores each triangle's three corners; corners with identical
// coordinates are welded into one vertex, with ids in order of first appearance (as the
// referee does with np.unique). Binary is detected by the exact size 84 + 50 * count, even
// when the 80-byte header starts with "solid".
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

#include "htloops/io/parse_util.hpp"

namespace htloops::io_detail {

namespace {

// Welds corners by exact coordinates: an open-addressing hash table of vertex ids, keyed by
// the bit patterns of the three doubles. Measured: a hash table is several times faster than
// std::unordered_map for millions of corners, and needs no per-node allocation.
class Welder {
 public:
  explicit Welder(TriangleMesh& mesh, std::size_t expected_vertices) : mesh_(mesh) {
    std::size_t cap = 16;
    while (cap < 2 * expected_vertices) cap *= 2;
    table_.assign(cap, -1);
  }

  Index add(Point p) {
    for (double& c : p) {
      if (c == 0) c = 0;  // -0 and +0 are the same point (np.unique also merges them)
    }
    const std::size_t mask = table_.size() - 1;
    std::size_t slot = hash(p) & mask;
    for (;;) {
      const Index id = table_[slot];
      if (id < 0) break;
      const Point& q = mesh_.vertices[static_cast<std::size_t>(id)];
      if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2]) {
        ++mesh_.welded_corners;
        return id;
      }
      slot = (slot + 1) & mask;
    }
    const auto id = static_cast<Index>(mesh_.vertices.size());
    mesh_.vertices.push_back(p);
    table_[slot] = id;
    if (2 * mesh_.vertices.size() > table_.size()) grow();
    return id;
  }

 private:
  static std::size_t hash(const Point& p) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (double c : p) {
      h ^= std::bit_cast<std::uint64_t>(c);
      h *= 0xff51afd7ed558ccdULL;
      h ^= h >> 33;
    }
    h *= 0xc4ceb9fe1a85ec53ULL;
    h ^= h >> 29;
    return static_cast<std::size_t>(h);
  }

  void grow() {
    table_.assign(table_.size() * 2, -1);
    const std::size_t mask = table_.size() - 1;
    for (std::size_t v = 0; v < mesh_.vertices.size(); ++v) {
      std::size_t slot = hash(mesh_.vertices[v]) & mask;
      while (table_[slot] >= 0) slot = (slot + 1) & mask;
      table_[slot] = static_cast<Index>(v);
    }
  }

  TriangleMesh& mesh_;
  std::vector<Index> table_;
};

void check_corner(const Point& p, std::int64_t facet, std::int64_t line,
                  const std::string& name) {
  for (double c : p) {
    if (!std::isfinite(c)) {
      fail(ErrorKind::NonFinite, name, line,
           "facet " + std::to_string(facet) + " has a non-finite vertex coordinate (" +
               non_finite_name(c) + ")");
    }
  }
}

void add_triangle(TriangleMesh& mesh, Welder& welder, const Point (&corners)[3],
                  std::int64_t facet, std::int64_t line, const std::string& name) {
  if (facet >= kMaxElements) fail(ErrorKind::Malformed, name, line, "too many facets");
  Triangle t{};
  for (int i = 0; i < 3; ++i) {
    check_corner(corners[i], facet, line, name);
    t[i] = welder.add(corners[i]);
  }
  mesh.triangles.push_back(t);
  mesh.source_face.push_back(static_cast<Index>(facet));
  mesh.source_line.push_back(line);
}

TriangleMesh read_binary(std::string_view data, std::uint32_t count, const std::string& name) {
  TriangleMesh mesh;
  mesh.format = "stl-binary";
  mesh.triangles.reserve(count);
  mesh.source_face.reserve(count);
  mesh.source_line.reserve(count);
  mesh.vertices.reserve(count / 2 + 3);  // a closed mesh has about T/2 vertices
  Welder welder(mesh, count / 2 + 3);
  const char* record = data.data() + 84;
  for (std::uint32_t f = 0; f < count; ++f, record += 50) {
    Point corners[3];
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < 3; ++c) {
        std::uint32_t u;
        std::memcpy(&u, record + 12 + 12 * i + 4 * c, 4);
        if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
        corners[i][c] = std::bit_cast<float>(u);
      }
    }
    add_triangle(mesh, welder, corners, f, 0, name);
  }
  return mesh;
}

// Tokens of the whole buffer with their line numbers.
class TokenStream {
 public:
  explicit TokenStream(std::string_view data) : data_(data) {}

  bool next(std::string_view& token, std::int64_t& line) {
    skip_space();
    if (pos_ == data_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
    token = data_.substr(start, pos_ - start);
    line = line_;
    return true;
  }

  void skip_line() {
    while (pos_ < data_.size() && data_[pos_] != '\n' && data_[pos_] != '\r') ++pos_;
  }

  std::int64_t line() const { return line_; }

 private:
  void skip_space() {
    while (pos_ < data_.size() && is_space(data_[pos_])) {
      if (data_[pos_] == '\n') {
        ++line_;
      } else if (data_[pos_] == '\r' && (pos_ + 1 == data_.size() || data_[pos_ + 1] != '\n')) {
        ++line_;  // a lone '\r' ends a line too
      }
      ++pos_;
    }
  }

  std::string_view data_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 1;
};

TriangleMesh read_ascii(std::string_view data, const std::string& name) {
  TriangleMesh mesh;
  mesh.format = "stl-ascii";
  Welder welder(mesh, data.size() / 500 + 16);
  TokenStream in(data);
  std::string_view token;
  std::int64_t line = 0;
  std::int64_t facets = 0;

  auto expect = [&](std::string_view word) {
    if (!in.next(token, line)) {
      fail(ErrorKind::Malformed, name, 0,
           "truncated: file ends where '" + std::string(word) + "' was expected (line " +
               std::to_string(in.line()) + ")");
    }
    if (!equals_lower(token, word)) {
      fail(ErrorKind::Malformed, name, line,
           "expected '" + std::string(word) + "', got " + quote(token));
    }
  };

  in.next(token, line);  // the caller checked that the first word is "solid"
  in.skip_line();        // the solid's name
  for (;;) {
    if (!in.next(token, line)) {
      fail(ErrorKind::Malformed, name, 0,
           "truncated: file ends without 'endsolid' (line " + std::to_string(in.line()) + ")");
    }
    if (equals_lower(token, "endsolid")) {
      in.skip_line();
      if (!in.next(token, line)) break;
      if (!equals_lower(token, "solid")) {
        fail(ErrorKind::Malformed, name, line,
             "expected 'solid' or the end of the file after 'endsolid', got " + quote(token));
      }
      in.skip_line();
      continue;
    }
    if (!equals_lower(token, "facet")) {
      fail(ErrorKind::Malformed, name, line,
           "expected 'facet' or 'endsolid', got " + quote(token));
    }
    const std::int64_t facet_line = line;
    expect("normal");
    for (int i = 0; i < 3; ++i) {  // the normal is recomputed downstream: not checked
      if (!in.next(token, line)) {
        fail(ErrorKind::Malformed, name, 0,
             "truncated: file ends in a facet normal (line " + std::to_string(in.line()) + ")");
      }
    }
    expect("outer");
    expect("loop");
    Point corners[3];
    for (auto& corner : corners) {
      expect("vertex");
      for (int c = 0; c < 3; ++c) {
        if (!in.next(token, line)) {
          fail(ErrorKind::Malformed, name, 0,
               "truncated: file ends in a vertex (line " + std::to_string(in.line()) + ")");
        }
        if (!parse_double(token, corner[c])) {
          fail(ErrorKind::Malformed, name, line,
               "facet " + std::to_string(facets) + ": expected 3 vertex coordinates, got " +
                   quote(token));
        }
      }
      check_corner(corner, facets, line, name);
    }
    if (!in.next(token, line)) {
      fail(ErrorKind::Malformed, name, 0,
           "truncated: file ends where 'endloop' was expected (line " +
               std::to_string(in.line()) + ")");
    }
    if (equals_lower(token, "vertex")) {
      fail(ErrorKind::Malformed, name, line,
           "facet " + std::to_string(facets) + " has more than 3 vertices");
    }
    if (!equals_lower(token, "endloop")) {
      fail(ErrorKind::Malformed, name, line, "expected 'endloop', got " + quote(token));
    }
    expect("endfacet");
    add_triangle(mesh, welder, corners, facets, facet_line, name);
    ++facets;
  }
  return mesh;
}

bool starts_with_solid(std::string_view data) {
  std::size_t i = 0;
  while (i < data.size() && is_space(data[i])) ++i;
  return data.size() - i >= 5 && equals_lower(data.substr(i, 5), "solid") &&
         (data.size() - i == 5 || is_space(data[i + 5]));
}

}  // namespace

TriangleMesh read_stl(std::string_view data, const std::string& name) {
  std::uint32_t count = 0;
  if (data.size() >= 84) {
    std::memcpy(&count, data.data() + 80, 4);
    if constexpr (std::endian::native == std::endian::big) count = __builtin_bswap32(count);
  }
  TriangleMesh mesh;
  if (data.size() >= 84 && data.size() == 84 + 50 * static_cast<std::uint64_t>(count)) {
    mesh = read_binary(data, count, name);
  } else if (starts_with_solid(data) &&
             data.substr(0, 1024).find('\0') == std::string_view::npos) {
    mesh = read_ascii(data, name);
  } else if (data.size() >= 84) {
    fail(ErrorKind::Malformed, name, 0,
         "binary STL header announces " + std::to_string(count) + " triangles (" +
             std::to_string(84 + 50 * static_cast<std::uint64_t>(count)) +
             " bytes), but the file has " + std::to_string(data.size()) + " bytes");
  } else {
    fail(ErrorKind::Malformed, name, 0,
         "not an STL file: no 'solid' at the start, and too short (" +
             std::to_string(data.size()) + " bytes) for binary STL");
  }
  require_faces(mesh, name);
  return mesh;
}

}  // namespace htloops::io_detail
