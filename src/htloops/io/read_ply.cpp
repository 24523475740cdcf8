// PLY, ascii or binary (little / big endian): any elements and properties, all scalar types,
// list properties with any count and index types. Only `vertex` (x, y, z) and `face`
// (`vertex_indices` or `vertex_index` list) are used; other elements and properties are
// skipped. Ascii records are one per line, as the referee reads them.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "htloops/io/parse_util.hpp"

namespace htloops::io_detail {

namespace {

enum class Scalar : std::uint8_t { I8, U8, I16, U16, I32, U32, F32, F64 };

bool scalar_from_name(std::string_view s, Scalar& out) {
  struct Entry {
    std::string_view name;
    Scalar type;
  };
  static constexpr Entry kTypes[] = {
      {"char", Scalar::I8},    {"int8", Scalar::I8},     {"uchar", Scalar::U8},
      {"uint8", Scalar::U8},   {"short", Scalar::I16},   {"int16", Scalar::I16},
      {"ushort", Scalar::U16}, {"uint16", Scalar::U16},  {"int", Scalar::I32},
      {"int32", Scalar::I32},  {"uint", Scalar::U32},    {"uint32", Scalar::U32},
      {"float", Scalar::F32},  {"float32", Scalar::F32}, {"double", Scalar::F64},
      {"float64", Scalar::F64}};
  for (const Entry& e : kTypes) {
    if (e.name == s) {
      out = e.type;
      return true;
    }
  }
  return false;
}

std::size_t size_of(Scalar t) {
  switch (t) {
    case Scalar::I8:
    case Scalar::U8:
      return 1;
    case Scalar::I16:
    case Scalar::U16:
      return 2;
    case Scalar::I32:
    case Scalar::U32:
    case Scalar::F32:
      return 4;
    case Scalar::F64:
      return 8;
  }
  return 1;
}

bool is_integer(Scalar t) { return t != Scalar::F32 && t != Scalar::F64; }

// Reads one binary scalar as a double (exact for every integer type).
double load(const unsigned char* p, Scalar t, bool swap) {
  switch (t) {
    case Scalar::I8:
      return static_cast<std::int8_t>(p[0]);
    case Scalar::U8:
      return p[0];
    case Scalar::I16:
    case Scalar::U16: {
      std::uint16_t u;
      std::memcpy(&u, p, 2);
      if (swap) u = __builtin_bswap16(u);
      return t == Scalar::I16 ? static_cast<double>(static_cast<std::int16_t>(u)) : u;
    }
    case Scalar::I32:
    case Scalar::U32:
    case Scalar::F32: {
      std::uint32_t u;
      std::memcpy(&u, p, 4);
      if (swap) u = __builtin_bswap32(u);
      if (t == Scalar::I32) return static_cast<std::int32_t>(u);
      if (t == Scalar::U32) return u;
      float f;
      std::memcpy(&f, &u, 4);
      return f;
    }
    case Scalar::F64: {
      std::uint64_t u;
      std::memcpy(&u, p, 8);
      if (swap) u = __builtin_bswap64(u);
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
  }
  return 0;
}

enum class Role : std::uint8_t { Skip, X, Y, Z, Indices };

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::U8;
  Scalar type = Scalar::F32;
  Role role = Role::Skip;
};

struct Element {
  std::string name;
  std::int64_t count = 0;
  std::vector<Property> props;
  bool is_vertex = false;
  bool is_face = false;
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t data_start = 0;     // first byte after the end_header line
  std::int64_t header_lines = 0;  // number of the end_header line
  std::int64_t vertex_count = 0;
};

// "vertices", "faces", or "'edge' records".
std::string plural(const Element& e) {
  if (e.is_vertex) return "vertices";
  if (e.is_face) return "faces";
  return "'" + e.name + "' records";
}

// "vertex 3", "face 3", "'edge' record 3".
std::string record_name(const Element& e, std::int64_t r) {
  if (e.is_vertex) return "vertex " + std::to_string(r);
  if (e.is_face) return "face " + std::to_string(r);
  return "'" + e.name + "' record " + std::to_string(r);
}

Header parse_header(std::string_view data, const std::string& name) {
  Header h;
  LineReader lines(data, 0, 0, /*strip_comments=*/false);
  std::string_view line, token;
  std::int64_t number = 0;
  if (data.substr(0, 3) != "ply" || !lines.next(line, number) || number != 1 ||
      !is_blank(line.substr(3))) {
    fail(ErrorKind::Malformed, name, 0, "not a PLY file (the first line is not 'ply')");
  }
  bool have_format = false;
  for (;;) {
    if (!lines.next(line, number)) {
      fail(ErrorKind::Malformed, name, 0,
           "bad PLY header: no 'end_header' line (file ends at line " +
               std::to_string(lines.line_count()) + ")");
    }
    Tokens tokens(line);
    tokens.next(token);
    if (token == "comment" || token == "obj_info") continue;
    if (token == "end_header") {
      h.data_start = lines.offset();
      h.header_lines = number;
      break;
    }
    std::string_view a, b, c, d;
    const bool has_a = tokens.next(a);
    const bool has_b = has_a && tokens.next(b);
    if (token == "format") {
      if (!has_a)
        fail(ErrorKind::Malformed, name, number, "bad PLY header: 'format' without a value");
      if (a == "ascii") {
        h.format = Format::Ascii;
      } else if (a == "binary_little_endian") {
        h.format = Format::BinaryLittle;
      } else if (a == "binary_big_endian") {
        h.format = Format::BinaryBig;
      } else {
        fail(ErrorKind::Malformed, name, number,
             "unsupported PLY format " + quote(a) +
                 " (expected ascii, binary_little_endian or binary_big_endian)");
      }
      have_format = true;
    } else if (token == "element") {
      std::int64_t count = 0;
      if (!has_b || !parse_int(b, count) || count < 0) {
        fail(ErrorKind::Malformed, name, number,
             "bad PLY header: expected 'element <name> <count>', got " + quote(line));
      }
      Element e;
      e.name = std::string(a);
      e.count = count;
      e.is_vertex = a == "vertex";
      e.is_face = a == "face";
      for (const Element& other : h.elements) {
        if (other.name == e.name && (e.is_vertex || e.is_face)) {
          fail(ErrorKind::Malformed, name, number,
               "bad PLY header: a second '" + e.name + "' element");
        }
      }
      if ((e.is_vertex || e.is_face) && count > kMaxElements) {
        fail(ErrorKind::Malformed, name, number,
             "header announces " + std::to_string(count) + " " + plural(e) +
                 ", more than htloops supports (" + std::to_string(kMaxElements) + ")");
      }
      h.elements.push_back(std::move(e));
    } else if (token == "property") {
      if (h.elements.empty()) {
        fail(ErrorKind::Malformed, name, number, "bad PLY header: 'property' before any 'element'");
      }
      Property p;
      if (a == "list") {
        const bool has_c = has_b && tokens.next(c);
        const bool has_d = has_c && tokens.next(d);
        if (!has_d) {
          fail(ErrorKind::Malformed, name, number,
               "bad PLY header: expected 'property list <count type> <type> <name>', got " +
                   quote(line));
        }
        p.is_list = true;
        if (!scalar_from_name(b, p.count_type) || !scalar_from_name(c, p.type)) {
          fail(ErrorKind::Malformed, name, number,
               "bad PLY header: unknown property type in " + quote(line));
        }
        if (!is_integer(p.count_type)) {
          fail(ErrorKind::Malformed, name, number,
               "bad PLY header: list count type must be an integer type, got " + quote(b));
        }
        p.name = std::string(d);
      } else {
        if (!has_b) {
          fail(ErrorKind::Malformed, name, number,
               "bad PLY header: expected 'property <type> <name>', got " + quote(line));
        }
        if (!scalar_from_name(a, p.type)) {
          fail(ErrorKind::Malformed, name, number,
               "bad PLY header: unknown property type " + quote(a));
        }
        p.name = std::string(b);
      }
      h.elements.back().props.push_back(std::move(p));
    } else {
      fail(ErrorKind::Malformed, name, number, "bad PLY header: unexpected line " + quote(line));
    }
  }
  if (!have_format) fail(ErrorKind::Malformed, name, 0, "bad PLY header: no 'format' line");

  // Roles of the properties we need.
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  for (Element& e : h.elements) {
    if (e.is_vertex) {
      vertex = &e;
      const char* axes[3] = {"x", "y", "z"};
      const Role roles[3] = {Role::X, Role::Y, Role::Z};
      for (int i = 0; i < 3; ++i) {
        auto it = std::find_if(e.props.begin(), e.props.end(),
                               [&](const Property& p) { return p.name == axes[i]; });
        if (it == e.props.end()) {
          fail(ErrorKind::Malformed, name, 0,
               std::string("PLY vertex element has no '") + axes[i] + "' property");
        }
        if (it->is_list) {
          fail(ErrorKind::Malformed, name, 0,
               std::string("PLY vertex property '") + axes[i] + "' is a list");
        }
        it->role = roles[i];
      }
      h.vertex_count = e.count;
    } else if (e.is_face) {
      face = &e;
      auto it = std::find_if(e.props.begin(), e.props.end(),
                             [](const Property& p) { return p.name == "vertex_indices"; });
      if (it == e.props.end()) {
        it = std::find_if(e.props.begin(), e.props.end(),
                          [](const Property& p) { return p.name == "vertex_index"; });
      }
      if (it == e.props.end() || !it->is_list) {
        fail(ErrorKind::Malformed, name, 0,
             "PLY face element has no 'vertex_indices' (or 'vertex_index') list property");
      }
      it->role = Role::Indices;
    }
  }
  if (vertex == nullptr) fail(ErrorKind::Malformed, name, 0, "PLY file has no 'vertex' element");
  if (face == nullptr) {
    fail(ErrorKind::Empty, name, 0, "PLY file has no 'face' element (no faces, mesh is empty)");
  }
  return h;
}

// A face's vertex index as read (a double holds every integer type exactly).
Index to_index(double v, std::int64_t nv, std::int64_t face, std::int64_t line,
               const std::string& name) {
  if (!std::isfinite(v) || v != std::floor(v)) {
    fail(
        ErrorKind::Malformed, name, line,
        "face " + std::to_string(face) + ": vertex index " + number_text(v) + " is not an integer");
  }
  if (v < 0 || v >= static_cast<double>(nv)) {
    fail(ErrorKind::IndexOutOfRange, name, line,
         "face " + std::to_string(face) + " refers to vertex " + number_text(v) + ", but " +
             vertex_range_text(nv));
  }
  return static_cast<Index>(v);
}

void finish_face(TriangleMesh& mesh, const std::vector<Index>& poly, std::int64_t face,
                 std::int64_t line, const std::string& name) {
  if (poly.size() < 3) {
    fail(ErrorKind::Malformed, name, line,
         "face " + std::to_string(face) + " has " + std::to_string(poly.size()) +
             " vertices (a face needs at least 3)");
  }
  add_polygon(mesh, poly.data(), poly.size(), static_cast<Index>(face), line, name);
}

void reserve_for(TriangleMesh& mesh, const Element& e, std::size_t bound) {
  const auto n = static_cast<std::size_t>(std::min<std::int64_t>(e.count, kMaxElements));
  if (e.is_vertex) mesh.vertices.reserve(std::min(n, bound));
  if (e.is_face) {
    mesh.triangles.reserve(std::min(n, bound));
    mesh.source_face.reserve(std::min(n, bound));
    mesh.source_line.reserve(std::min(n, bound));
  }
}

void read_ascii(const Header& h, std::string_view data, const std::string& name,
                TriangleMesh& mesh) {
  LineReader lines(data, h.data_start, h.header_lines, /*strip_comments=*/false);
  std::string_view line, token;
  std::int64_t number = 0;
  std::vector<Index> poly;
  for (const Element& e : h.elements) {
    reserve_for(mesh, e, data.size() / 4 + 1);
    for (std::int64_t r = 0; r < e.count; ++r) {
      if (!lines.next(line, number)) {
        fail(ErrorKind::Malformed, name, 0,
             "truncated: header announces " + std::to_string(e.count) + " " + plural(e) +
                 ", file ends after " + std::to_string(r) + " (line " +
                 std::to_string(lines.line_count()) + ")");
      }
      Tokens tokens(line);
      Point p{};
      poly.clear();
      for (const Property& prop : e.props) {
        double value = 0;
        if (!tokens.next(token)) {
          fail(ErrorKind::Malformed, name, number,
               record_name(e, r) + ": line ends before property '" + prop.name + "'");
        }
        if (!parse_double(token, value)) {
          fail(ErrorKind::Malformed, name, number,
               record_name(e, r) + ": expected a number for property '" + prop.name + "', got " +
                   quote(token));
        }
        if (!prop.is_list) {
          if (prop.role == Role::X) p[0] = value;
          if (prop.role == Role::Y) p[1] = value;
          if (prop.role == Role::Z) p[2] = value;
          continue;
        }
        if (!(value >= 0) || value != std::floor(value) || value > 1e9) {
          fail(ErrorKind::Malformed, name, number,
               record_name(e, r) + ": bad list length " + quote(token) + " for property '" +
                   prop.name + "'");
        }
        const auto k = static_cast<std::int64_t>(value);
        for (std::int64_t i = 0; i < k; ++i) {
          if (!tokens.next(token)) {
            fail(ErrorKind::Malformed, name, number,
                 record_name(e, r) + ": list '" + prop.name + "' announces " + std::to_string(k) +
                     " values but the line has " + std::to_string(i));
          }
          if (!parse_double(token, value)) {
            fail(ErrorKind::Malformed, name, number,
                 record_name(e, r) + ": expected a number in list '" + prop.name + "', got " +
                     quote(token));
          }
          if (prop.role == Role::Indices) {
            poly.push_back(to_index(value, h.vertex_count, r, number, name));
          }
        }
      }
      if (e.is_vertex) {
        check_finite(p, r, number, name);
        mesh.vertices.push_back(p);
      } else if (e.is_face) {
        finish_face(mesh, poly, r, number, name);
      }
    }
  }
}

void read_binary(const Header& h, std::string_view data, const std::string& name,
                 TriangleMesh& mesh) {
  const bool swap = h.format == Format::BinaryBig;
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::size_t size = data.size();
  std::size_t pos = h.data_start;
  std::vector<Index> poly;
  for (const Element& e : h.elements) {
    auto truncated = [&]() {
      fail(ErrorKind::Malformed, name, 0,
           "truncated binary data: " + e.name + " element needs more bytes (file ends at byte " +
               std::to_string(size) + ")");
    };
    std::size_t min_record = 0;  // every scalar and every list's count
    bool has_list = false;
    for (const Property& p : e.props) {
      min_record += size_of(p.is_list ? p.count_type : p.type);
      has_list = has_list || p.is_list;
    }
    if (e.count > 0 && min_record > 0 &&
        static_cast<std::uint64_t>(e.count) > (size - pos) / min_record) {
      truncated();
    }
    if (!e.is_vertex && !e.is_face && !has_list) {  // fixed-size records: one jump
      pos += static_cast<std::size_t>(e.count) * min_record;
      continue;
    }
    reserve_for(mesh, e, size);
    for (std::int64_t r = 0; r < e.count; ++r) {
      Point p{};
      poly.clear();
      for (const Property& prop : e.props) {
        if (!prop.is_list) {
          const std::size_t sz = size_of(prop.type);
          if (size - pos < sz) truncated();
          const double value = load(bytes + pos, prop.type, swap);
          pos += sz;
          if (prop.role == Role::X) p[0] = value;
          if (prop.role == Role::Y) p[1] = value;
          if (prop.role == Role::Z) p[2] = value;
          continue;
        }
        const std::size_t csz = size_of(prop.count_type);
        if (size - pos < csz) truncated();
        const double count = load(bytes + pos, prop.count_type, swap);
        pos += csz;
        if (count < 0) {
          fail(ErrorKind::Malformed, name, 0,
               record_name(e, r) + ": negative list length " + number_text(count) +
                   " for property '" + prop.name + "'");
        }
        const auto k = static_cast<std::size_t>(count);
        const std::size_t isz = size_of(prop.type);
        if ((size - pos) / isz < k) truncated();
        if (prop.role == Role::Indices) {
          for (std::size_t i = 0; i < k; ++i) {
            poly.push_back(
                to_index(load(bytes + pos, prop.type, swap), h.vertex_count, r, 0, name));
            pos += isz;
          }
        } else {
          pos += k * isz;
        }
      }
      if (e.is_vertex) {
        check_finite(p, r, 0, name);
        mesh.vertices.push_back(p);
      } else if (e.is_face) {
        finish_face(mesh, poly, r, 0, name);
      }
    }
  }
}

}  // namespace

TriangleMesh read_ply(std::string_view data, const std::string& name) {
  const Header header = parse_header(data, name);
  TriangleMesh mesh;
  if (header.format == Format::Ascii) {
    mesh.format = "ply-ascii";
    read_ascii(header, data, name, mesh);
  } else {
    mesh.format = "ply-binary";
    read_binary(header, data, name, mesh);
  }
  require_faces(mesh, name);
  return mesh;
}

}  // namespace htloops::io_detail
