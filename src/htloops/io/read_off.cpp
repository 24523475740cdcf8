// OFF: a header word (OFF and its colour / normal / texture variants), the counts
// "nV nF nE" (on the header line or the next), nV vertex lines, nF face lines "k i0 .. ik-1".
// '#' comments and blank lines are allowed anywhere. Line-based, like the referee: extra
// columns (colours, normals, texture coordinates) are ignored.
#include <algorithm>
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
  if (counts_found > 0 && count_tokens[0] == "BINARY") {
    fail(ErrorKind::Malformed, name, number, "binary OFF is not supported");
  }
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
