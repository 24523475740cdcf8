// Wavefront OBJ: `v x y z [w | r g b]` and `f` lines with `a`, `a/b`, `a//c`, `a/b/c` tokens,
// 1-based, negative = relative to the vertices read so far. Every other line type (vt, vn,
// g, o, s, usemtl, mtllib, l, p, ...) and '#' comments are ignored. A line that ends in a
// backslash continues on the next (the OBJ specification's long faces); messages give the
// number of its first line.
#include <string>
#include <vector>

#include "htloops/io/parse_util.hpp"

namespace htloops::io_detail {

TriangleMesh read_obj(std::string_view data, const std::string& name) {
  TriangleMesh mesh;
  mesh.format = "obj";
  LineReader lines(data, 0, 0, /*strip_comments=*/true);
  std::string_view line, token;
  std::int64_t number = 0;
  std::int64_t faces = 0;
  std::vector<Index> poly;

  std::string joined;  // a line continued with '\' and the lines it continues onto
  auto continued = [](std::string_view l) {
    while (!l.empty() && is_space(l.back())) l.remove_suffix(1);
    return !l.empty() && l.back() == '\\';
  };
  auto without_backslash = [](std::string_view l) {
    while (!l.empty() && is_space(l.back())) l.remove_suffix(1);
    l.remove_suffix(1);
    return l;
  };
  while (lines.next(line, number)) {
    if (continued(line)) {
      joined.assign(without_backslash(line));
      std::string_view more;
      std::int64_t more_number = 0, last = number;
      for (LineReader before = lines; lines.next(more, more_number); before = lines, last = more_number) {
        if (more_number != last + 1) {  // a blank or comment line was next: it ends the line
          lines = before;
          break;
        }
        joined += ' ';
        if (!continued(more)) {
          joined += more;
          break;
        }
        joined += without_backslash(more);
      }
      line = joined;
    }
    Tokens tokens(line);
    tokens.next(token);
    if (token == "v") {
      const auto v = static_cast<std::int64_t>(mesh.vertices.size());
      if (v >= kMaxElements) {
        fail(ErrorKind::Malformed, name, number, "too many vertices");
      }
      const Point p = read_point(tokens, v, number, name);
      mesh.vertices.push_back(p);
    } else if (token == "f") {
      if (faces >= kMaxElements) fail(ErrorKind::Malformed, name, number, "too many faces");
      const auto count = static_cast<std::int64_t>(mesh.vertices.size());
      poly.clear();
      while (tokens.next(token)) {
        const std::string_view first = token.substr(0, token.find('/'));
        std::int64_t i = 0;
        if (!parse_int(first, i)) {
          fail(ErrorKind::Malformed, name, number,
               "face " + std::to_string(faces) + ": expected a vertex index, got " + quote(token));
        }
        if (i == 0) {
          fail(ErrorKind::IndexOutOfRange, name, number,
               "face " + std::to_string(faces) +
                   " uses OBJ index 0 (OBJ indices start at 1, negative ones count back)");
        }
        const std::int64_t id = i > 0 ? i - 1 : count + i;
        if (id < 0) {
          fail(ErrorKind::IndexOutOfRange, name, number,
               "face " + std::to_string(faces) + " uses relative OBJ index " + std::to_string(i) +
                   ", but only " + std::to_string(count) + " vertices precede it");
        }
        // Positive indices may refer to vertices defined later: checked at the end.
        if (id >= kMaxElements) {
          fail(ErrorKind::IndexOutOfRange, name, number,
               "face " + std::to_string(faces) + " refers to vertex " + std::to_string(id) +
                   " (OBJ index " + std::to_string(i) + "), more than the file can have");
        }
        poly.push_back(static_cast<Index>(id));
      }
      if (poly.size() < 3) {
        fail(ErrorKind::Malformed, name, number,
             "face " + std::to_string(faces) + " has " + std::to_string(poly.size()) +
                 " vertices (a face needs at least 3)");
      }
      add_polygon(mesh, poly.data(), poly.size(), static_cast<Index>(faces), number, name);
      ++faces;
    }
  }

  const auto nv = static_cast<std::int64_t>(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (Index id : mesh.triangles[t]) {
      if (id >= nv) {
        fail(ErrorKind::IndexOutOfRange, name, mesh.source_line[t],
             "face " + std::to_string(mesh.source_face[t]) + " refers to vertex " +
                 std::to_string(id) + " (OBJ index " + std::to_string(std::int64_t{id} + 1) +
                 "), but the file has " + std::to_string(nv) + " vertices" +
                 (nv > 0 ? " (OBJ 1.." + std::to_string(nv) + ")" : std::string()));
      }
    }
  }
  require_faces(mesh, name);
  return mesh;
}

}  // namespace htloops::io_detail
