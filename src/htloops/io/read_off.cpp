// OFF: a header word (OFF and its colour / normal / texture variants), the counts
// "nV nF nE" (on the header line or the next), nV vertex lines, nF face lines "k i0 .. ik-1".
// '#' comments and blank lines are allowed anywhere. Line-based, like the referee: extra
// columns (colours, normals, texture coordinates) are ignored.
//
// Binary OFF ("OFF BINARY", Geomview's): after the header line, the counts as three 32-bit
// integers, per vertex x y z as 32-bit floats (then 2, 4 or 3 more for the ST, C and N
// variants), per face k, k indices and a colour count c as 32-bit integers, then c 32-bit
// values. Geomview writes big-endian; writers on little-endian machines exist, so the byte
// order is the one whose counts fit the file.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "htloops/io/parse_util.hpp"

namespace htloops::io_detail {

namespace {

bool is_off_keyword(std::string_view word) {
  return word == "OFF" || word == "COFF" || word == "NOFF" || word == "CNOFF" || word == "STOFF" ||
         word == "NCOFF";
}

std::size_t tokens_on_line(std::string_view line) {
  Tokens tokens(line);
  std::string_view token;
  std::size_t n = 0;
  while (tokens.next(token)) ++n;
  return n;
}

// Some writers omit the vertex count of each face ("i j k" instead of "3 i j k"). Such a
// file is refused, as the referee refuses it, but an out-of-range index is reported as such
// first, being the more specific problem. `line` is the first face line.
[[noreturn]] void refuse_countless_faces(LineReader& lines, std::string_view line,
                                         std::int64_t number, std::int64_t nv, std::int64_t nf,
                                         const std::string& name) {
  const std::string first = std::string(line);
  const std::int64_t first_number = number;
  std::string_view token;
  for (std::int64_t f = 0; f < nf; ++f) {
    if (f > 0 && !lines.next(line, number)) break;
    Tokens tokens(line);
    std::int64_t id = 0;
    while (tokens.next(token) && parse_int(token, id)) {
      if (id < 0 || id >= nv) {
        fail(ErrorKind::IndexOutOfRange, name, number,
             "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) + ", but " +
                 vertex_range_text(nv) + " (and the face lines lack the leading vertex count)");
      }
    }
  }
  fail(ErrorKind::Malformed, name, first_number,
       "face 0: expected 'k i0 ... ik-1' with k >= 3 the number of vertices, got " + quote(first) +
           " (face lines without the vertex count are not OFF)");
}

// 32-bit words of a binary OFF body, in one byte order.
class Words {
 public:
  Words(std::string_view data, std::size_t pos, bool big) : data_(data), pos_(pos), big_(big) {}
  bool has(std::size_t words) const { return pos_ + 4 * words <= data_.size(); }
  std::uint32_t next() {
    std::uint32_t w;
    std::memcpy(&w, data_.data() + pos_, 4);
    pos_ += 4;
    if (big_ == (std::endian::native == std::endian::little)) w = __builtin_bswap32(w);
    return w;
  }
  std::int64_t integer() { return static_cast<std::int32_t>(next()); }
  double real() { return static_cast<double>(std::bit_cast<float>(next())); }
  void skip(std::size_t words) { pos_ += 4 * words; }
  std::size_t offset() const { return pos_; }

 private:
  std::string_view data_;
  std::size_t pos_;
  bool big_;
};

// Whether counts nv, nf fit the bytes after `pos`: every vertex `vertex_words` words, every
// face at least 5 (k = 3, three indices, a colour count).
bool counts_fit(std::int64_t nv, std::int64_t nf, std::size_t vertex_words, std::size_t bytes) {
  if (nv < 0 || nf < 0 || nv > kMaxElements || nf > kMaxElements) return false;
  const auto need = 4 * (3 + static_cast<std::uint64_t>(nv) * vertex_words + static_cast<std::uint64_t>(nf) * 5);
  return need <= bytes;
}

TriangleMesh read_off_binary(std::string_view data, std::size_t start, std::string_view keyword,
                             const std::string& name) {
  TriangleMesh mesh;
  mesh.format = "off";
  // The variants' extra floats per vertex: texture (ST) 2, colour (C) 4, normal (N) 3.
  std::size_t vertex_words = 3;
  if (keyword.find("ST") != std::string_view::npos) vertex_words += 2;
  if (keyword.find('C') != std::string_view::npos) vertex_words += 4;
  if (keyword.find('N') != std::string_view::npos) vertex_words += 3;
  const std::size_t bytes = data.size() - std::min(start, data.size());
  if (bytes < 12) fail(ErrorKind::Malformed, name, 0, "truncated: binary OFF ends before its counts");
  Words big(data, start, true), little(data, start, false);
  const std::int64_t nv_big = big.integer(), nf_big = big.integer();
  const std::int64_t nv_little = little.integer(), nf_little = little.integer();
  const bool big_fits = counts_fit(nv_big, nf_big, vertex_words, bytes);
  if (!big_fits && !counts_fit(nv_little, nf_little, vertex_words, bytes))
    fail(ErrorKind::Malformed, name, 0,
         "binary OFF: the counts " + std::to_string(nv_big) + " vertices, " + std::to_string(nf_big) +
             " faces (big-endian) or " + std::to_string(nv_little) + ", " + std::to_string(nf_little) +
             " (little-endian) do not fit its " + std::to_string(bytes) + " bytes of data");
  Words w(data, start, big_fits);
  const std::int64_t nv = w.integer(), nf = w.integer();
  w.skip(1);  // the edge count
  mesh.vertices.reserve(static_cast<std::size_t>(nv));
  for (std::int64_t v = 0; v < nv; ++v) {
    Point p;
    for (double& x : p) x = w.real();
    w.skip(vertex_words - 3);
    check_finite(p, v, 0, name);
    mesh.vertices.push_back(p);
  }
  std::vector<Index> poly;
  for (std::int64_t f = 0; f < nf; ++f) {
    const std::string where = "binary OFF face " + std::to_string(f) + " (byte " + std::to_string(w.offset()) + ")";
    if (!w.has(1)) fail(ErrorKind::Malformed, name, 0, "truncated: the file ends at " + where);
    const std::int64_t k = w.integer();
    if (k < 3 || k > kMaxElements)
      fail(ErrorKind::Malformed, name, 0, where + " has " + std::to_string(k) + " vertices (a face needs at least 3)");
    if (!w.has(static_cast<std::size_t>(k) + 1))
      fail(ErrorKind::Malformed, name, 0, "truncated: the file ends in " + where);
    poly.clear();
    for (std::int64_t i = 0; i < k; ++i) {
      const std::int64_t id = w.integer();
      if (id < 0 || id >= nv)
        fail(ErrorKind::IndexOutOfRange, name, 0,
             where + " refers to vertex " + std::to_string(id) + ", but " + vertex_range_text(nv));
      poly.push_back(static_cast<Index>(id));
    }
    const std::int64_t colours = w.integer();
    if (colours < 0 || colours > 4 || !w.has(static_cast<std::size_t>(colours)))
      fail(ErrorKind::Malformed, name, 0, where + ": colour count " + std::to_string(colours) + " (0 to 4)");
    w.skip(static_cast<std::size_t>(colours));
    add_polygon(mesh, poly.data(), poly.size(), static_cast<Index>(f), 0, name);
  }
  require_faces(mesh, name);
  return mesh;
}

}  // namespace

TriangleMesh read_off(std::string_view data, const std::string& name) {
  TriangleMesh mesh;
  mesh.format = "off";
  LineReader lines(data, 0, 0, /*strip_comments=*/true);
  std::string_view line, token;
  std::int64_t number = 0;

  if (!lines.next(line, number)) fail(ErrorKind::Empty, name, 0, "empty file (only comments)");
  Tokens header(line);
  header.next(token);
  if (!is_off_keyword(token)) {
    fail(ErrorKind::Malformed, name, number,
         "not an OFF file: first word is " + quote(token) +
             " (expected OFF, COFF, NOFF, CNOFF, STOFF or NCOFF)");
  }

  // Counts: the rest of the header line, or the next line.
  std::string_view count_tokens[3];
  int counts_found = 0;
  std::int64_t counts_line = number;
  while (counts_found < 3 && header.next(count_tokens[counts_found])) ++counts_found;
  if (counts_found > 0 && count_tokens[0] == "BINARY") return read_off_binary(data, lines.offset(), token, name);
  if (counts_found == 0) {
    if (!lines.next(line, number)) {
      fail(ErrorKind::Malformed, name, 0,
           "truncated: file ends after the header, before the vertex and face counts");
    }
    counts_line = number;
    Tokens counts(line);
    while (counts_found < 3 && counts.next(count_tokens[counts_found])) ++counts_found;
  }
  std::int64_t nv = 0, nf = 0, ne = 0;
  if (counts_found < 2 || !parse_int(count_tokens[0], nv) || !parse_int(count_tokens[1], nf) ||
      (counts_found == 3 && !parse_int(count_tokens[2], ne)) || nv < 0 || nf < 0) {
    fail(ErrorKind::Malformed, name, counts_line,
         "expected the counts 'nV nF nE', got " + quote(line));
  }
  if (nv > kMaxElements || nf > kMaxElements) {
    fail(ErrorKind::Malformed, name, counts_line,
         "header announces " + std::to_string(std::max(nv, nf)) +
             " elements, more than htloops supports (" + std::to_string(kMaxElements) + ")");
  }

  // Never trust the header for memory: a line is at least 2 bytes.
  const auto bound = static_cast<std::int64_t>(data.size() / 2 + 1);
  mesh.vertices.reserve(static_cast<std::size_t>(std::min(nv, bound)));
  mesh.triangles.reserve(static_cast<std::size_t>(std::min(nf, bound)));
  mesh.source_face.reserve(static_cast<std::size_t>(std::min(nf, bound)));
  mesh.source_line.reserve(static_cast<std::size_t>(std::min(nf, bound)));

  for (std::int64_t v = 0; v < nv; ++v) {
    if (!lines.next(line, number)) {
      fail(ErrorKind::Malformed, name, 0,
           "truncated: header announces " + std::to_string(nv) + " vertices, file ends after " +
               std::to_string(v) + " (line " + std::to_string(lines.line_count()) + ")");
    }
    Tokens tokens(line);
    const Point p = read_point(tokens, v, number, name);
    mesh.vertices.push_back(p);
  }

  std::vector<Index> poly;
  for (std::int64_t f = 0; f < nf; ++f) {
    if (!lines.next(line, number)) {
      fail(ErrorKind::Malformed, name, 0,
           "truncated: header announces " + std::to_string(nf) + " faces, file has " +
               std::to_string(f));
    }
    Tokens tokens(line);
    tokens.next(token);
    std::int64_t k = 0;
    if (!parse_int(token, k)) {
      fail(ErrorKind::Malformed, name, number,
           "face " + std::to_string(f) + ": expected a vertex count, got " + quote(token));
    }
    if (f == 0 && k != 2 && tokens_on_line(line) == 3) {
      refuse_countless_faces(lines, line, number, nv, nf, name);
    }
    if (k < 3) {
      fail(ErrorKind::Malformed, name, number,
           "face " + std::to_string(f) + " has " + std::to_string(k) +
               " vertices (a face needs at least 3)");
    }
    poly.clear();
    for (std::int64_t i = 0; i < k; ++i) {
      if (!tokens.next(token)) {
        fail(ErrorKind::Malformed, name, number,
             "face " + std::to_string(f) + " announces " + std::to_string(k) +
                 " vertices but lists " + std::to_string(i));
      }
      std::int64_t id = 0;
      if (!parse_int(token, id)) {
        fail(ErrorKind::Malformed, name, number,
             "face " + std::to_string(f) + ": expected a vertex index, got " + quote(token));
      }
      if (id < 0 || id >= nv) {
        fail(ErrorKind::IndexOutOfRange, name, number,
             "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) + ", but " +
                 vertex_range_text(nv));
      }
      poly.push_back(static_cast<Index>(id));
    }
    add_polygon(mesh, poly.data(), poly.size(), static_cast<Index>(f), number, name);
  }
  require_faces(mesh, name);
  return mesh;
}

}  // namespace htloops::io_detail
