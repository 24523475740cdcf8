#include "htloops/io/parse_util.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace htloops::io_detail {

void fail(ErrorKind kind, const std::string& name, std::int64_t line, const std::string& what) {
  if (line > 0) throw Error(kind, name + ":" + std::to_string(line) + ": " + what);
  throw Error(kind, name + ": " + what);
}

std::string quote(std::string_view token) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > kMax) out += "...";
  out += "'";
  return out;
}

std::string non_finite_name(double value) {
  if (std::isnan(value)) return "nan";
  return value < 0 ? "-inf" : "inf";
}

std::string number_text(double value) {
  if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 9e18) {
    return std::to_string(static_cast<std::int64_t>(value));
  }
  if (!std::isfinite(value)) return non_finite_name(value);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

std::string vertex_range_text(std::int64_t n) {
  if (n == 0) return "the file has no vertices";
  return "the file has " + std::to_string(n) + " vertices (0.." + std::to_string(n - 1) + ")";
}

bool equals_lower(std::string_view s, std::string_view lower_word) {
  if (s.size() != lower_word.size()) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != lower_word[i]) return false;
  }
  return true;
}

bool parse_double(std::string_view token, double& value) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin != end && (*begin == '-' || *begin == '+')) return false;
  }
  if (begin == end) return false;
  auto [ptr, ec] = std::from_chars(begin, end, value, std::chars_format::general);
  if (ptr != end) return false;
  if (ec == std::errc()) return true;
  if (ec != std::errc::result_out_of_range) return false;
  // Out of range: the text is a valid number; strtod gives +-HUGE_VAL (inf) or 0 / denormal.
  const std::string copy(begin, end);
  value = std::strtod(copy.c_str(), nullptr);
  return true;
}

bool LineReader::next(std::string_view& line, std::int64_t& number) {
  const std::size_t n = data_.size();
  const char* d = data_.data();
  while (pos_ < n) {
    const std::size_t start = pos_;
    std::size_t i = start;
    while (i < n && d[i] != '\n' && d[i] != '\r') ++i;
    const std::size_t stop = i;
    if (i < n) {
      if (d[i] == '\r' && i + 1 < n && d[i + 1] == '\n') ++i;
      ++i;
    }
    pos_ = i;
    ++line_;
    std::string_view text(d + start, stop - start);
    if (strip_comments_) {
      const std::size_t hash = text.find('#');
      if (hash != std::string_view::npos) text = text.substr(0, hash);
    }
    if (!is_blank(text)) {
      line = text;
      number = line_;
      return true;
    }
  }
  return false;
}

void add_polygon(TriangleMesh& mesh, const Index* ids, std::size_t k, Index face, std::int64_t line,
                 const std::string& name) {
  if (mesh.triangles.size() + (k - 2) > static_cast<std::size_t>(kMaxElements)) {
    fail(ErrorKind::Malformed, name, line,
         "too many triangles (more than " + std::to_string(kMaxElements) + ")");
  }
  for (std::size_t i = 1; i + 1 < k; ++i) {
    mesh.triangles.push_back({ids[0], ids[i], ids[i + 1]});
    mesh.source_face.push_back(face);
    mesh.source_line.push_back(line);
  }
}

void require_faces(const TriangleMesh& mesh, const std::string& name) {
  if (mesh.triangles.empty()) fail(ErrorKind::Empty, name, 0, "no faces (mesh is empty)");
}

void check_finite(const Point& p, std::int64_t vertex, std::int64_t line, const std::string& name) {
  for (double c : p) {
    if (!std::isfinite(c)) {
      fail(ErrorKind::NonFinite, name, line,
           "vertex " + std::to_string(vertex) + " has a non-finite coordinate (" +
               non_finite_name(c) + ")");
    }
  }
}

Point read_point(Tokens& tokens, std::int64_t v, std::int64_t number, const std::string& name) {
  Point p{};
  std::string_view token;
  for (int c = 0; c < 3; ++c) {
    if (!tokens.next(token)) {
      fail(ErrorKind::Malformed, name, number,
           "vertex " + std::to_string(v) + ": expected 3 coordinates, got " + std::to_string(c));
    }
    if (!parse_double(token, p[c])) {
      fail(ErrorKind::Malformed, name, number,
           "vertex " + std::to_string(v) + ": expected 3 coordinates, got " + quote(token));
    }
  }
  check_finite(p, v, number, name);
  return p;
}

}  // namespace htloops::io_detail
