// STL, ascii or binary. STL stores each triangle's three corners; corners with identical
// coordinates are welded into one vertex, with ids in order of first appearance (as the
// referee does with np.unique). Binary is detected by the exact size 84 + 50 * count, even
// when the 80-byte header starts with "solid".
#include <bit>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <vector>

#include "htloops/io/parse_util.hpp"

namespace htloops::io_detail {

namespace {

// Welds corners by exact coordinates: an open-addressing hash table (linear probing) whose
// entries hold the key (the coordinates' bit patterns) and the vertex id, so that a probe
// touches one cache line and never the vertex array. Scalar is float for binary STL (16-byte
// entries), double for ascii. Measured on a 1M-facet binary STL: 1.5x faster than keeping only
// ids in the table, which made every hit a second cache miss into the vertices.
template <class Scalar>
class Welder {
  using Bits = std::conditional_t<sizeof(Scalar) == 4, std::uint32_t, std::uint64_t>;
  struct Entry {
    Bits key[3];
    Index id;
  };

 public:
  Welder(TriangleMesh& mesh, std::size_t expected_vertices) : mesh_(mesh) {
    std::size_t cap = 16;
    while (cap < expected_vertices + expected_vertices / 2) cap *= 2;
    table_.assign(cap, Entry{{0, 0, 0}, -1});
  }

  // Hints the cache about the slot that add(p) will probe first.
  void prefetch(const Scalar (&p)[3]) const {
    Bits key[3];
    make_key(p, key);
    __builtin_prefetch(table_.data() + (hash(key) & (table_.size() - 1)));
  }

  Index add(const Scalar (&p)[3]) {
    Bits key[3];
    make_key(p, key);
    const std::size_t mask = table_.size() - 1;
    std::size_t slot = hash(key) & mask;
    for (;;) {
      const Entry& e = table_[slot];
      if (e.id < 0) break;
      if (e.key[0] == key[0] && e.key[1] == key[1] && e.key[2] == key[2]) {
        ++mesh_.welded_corners;
        return e.id;
      }
      slot = (slot + 1) & mask;
    }
    const auto id = static_cast<Index>(mesh_.vertices.size());
    // The first corner's own coordinates (so a -0 stays -0, as in the referee).
    mesh_.vertices.push_back(
        {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])});
    table_[slot] = Entry{{key[0], key[1], key[2]}, id};
    if (10 * mesh_.vertices.size() > 7 * table_.size()) grow();
    return id;
  }

 private:
  static void make_key(const Scalar (&p)[3], Bits (&key)[3]) {
    for (int i = 0; i < 3; ++i) {
      // -0 and +0 are the same point (np.unique in the referee merges them too)
      key[i] = p[i] == 0 ? Bits{0} : std::bit_cast<Bits>(p[i]);
    }
  }

  static std::size_t hash(const Bits (&key)[3]) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (Bits k : key) {
      h ^= static_cast<std::uint64_t>(k);
      h *= 0xff51afd7ed558ccdULL;
      h ^= h >> 33;
    }
    h *= 0xc4ceb9fe1a85ec53ULL;
    h ^= h >> 29;
    return static_cast<std::size_t>(h);
  }

  void grow() {
    std::vector<Entry> old(table_.size() * 2, Entry{{0, 0, 0}, -1});
    old.swap(table_);
    const std::size_t mask = table_.size() - 1;
    for (const Entry& e : old) {
      if (e.id < 0) continue;
      std::size_t slot = hash(e.key) & mask;
      while (table_[slot].id >= 0) slot = (slot + 1) & mask;
      table_[slot] = e;
    }
  }

  TriangleMesh& mesh_;
  std::vector<Entry> table_;
};

template <class Scalar>
void check_corner(const Scalar (&p)[3], std::int64_t facet, std::int64_t line,
                  const std::string& name) {
  for (Scalar c : p) {
    if (!std::isfinite(c)) {
      fail(ErrorKind::NonFinite, name, line,
           "facet " + std::to_string(facet) + " has a non-finite vertex coordinate (" +
               non_finite_name(static_cast<double>(c)) + ")");
    }
  }
}

template <class Scalar>
void add_triangle(TriangleMesh& mesh, Welder<Scalar>& welder, const Scalar (&corners)[3][3],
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

void decode_binary_facet(const char* record, float (&corners)[3][3]) {
  for (int i = 0; i < 3; ++i) {
    for (int c = 0; c < 3; ++c) {
      std::uint32_t u;
      std::memcpy(&u, record + 12 + 12 * i + 4 * c, 4);
      if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
      corners[i][c] = std::bit_cast<float>(u);
    }
  }
}

TriangleMesh read_binary(std::string_view data, std::uint32_t count, const std::string& name) {
  TriangleMesh mesh;
  mesh.format = "stl-binary";
  mesh.triangles.reserve(count);
  mesh.source_face.reserve(count);
  mesh.source_line.reserve(count);
  mesh.vertices.reserve(count / 2 + 3);  // a closed mesh has about T/2 vertices
  Welder<float> welder(mesh, count / 2 + 3);
  const char* records = data.data() + 84;
  // Each probe is a cache miss: prefetching the slots of the facet a few records ahead
  // overlaps them.
  constexpr std::uint32_t kAhead = 8;
  float corners[3][3];
  for (std::uint32_t f = 0; f < count; ++f) {
    if (count - f > kAhead) {
      decode_binary_facet(records + 50 * static_cast<std::size_t>(f + kAhead), corners);
      for (const auto& p : corners) welder.prefetch(p);
    }
    decode_binary_facet(records + 50 * static_cast<std::size_t>(f), corners);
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
  Welder<double> welder(mesh, data.size() / 500 + 16);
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
      fail(ErrorKind::Malformed, name, line, "expected 'facet' or 'endsolid', got " + quote(token));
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
    double corners[3][3];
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
           "truncated: file ends where 'endloop' was expected (line " + std::to_string(in.line()) +
               ")");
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

// As the referee: the first word starts with "solid" (names are sometimes glued to it).
bool starts_with_solid(std::string_view data) {
  std::size_t i = 0;
  while (i < data.size() && is_space(data[i])) ++i;
  return data.size() - i >= 5 && equals_lower(data.substr(i, 5), "solid");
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
  } else if (starts_with_solid(data) && data.substr(0, 1024).find('\0') == std::string_view::npos) {
    mesh = read_ascii(data, name);
  } else if (data.size() >= 84) {
    fail(ErrorKind::Malformed, name, 0,
         "binary STL header announces " + std::to_string(count) + " triangles (" +
             std::to_string(84 + 50 * static_cast<std::uint64_t>(count)) +
             " bytes), but the file has " + std::to_string(data.size()) + " bytes");
  } else {
    fail(ErrorKind::Malformed, name, 0,
         "not an STL file: no 'solid' at the start, and too short (" + std::to_string(data.size()) +
             " bytes) for binary STL");
  }
  require_faces(mesh, name);
  return mesh;
}

}  // namespace htloops::io_detail
