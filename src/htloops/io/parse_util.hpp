// Internal helpers shared by the mesh readers: line and token scanning over an in-memory
// buffer, number parsing with std::from_chars, error messages, fan triangulation.
// Not part of the public API.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "htloops/core/errors.hpp"
#include "htloops/core/types.hpp"

namespace htloops::io_detail {

// The readers, one per format; `data` is the whole file, `name` is used in messages.
TriangleMesh read_off(std::string_view data, const std::string& name);
TriangleMesh read_obj(std::string_view data, const std::string& name);
TriangleMesh read_ply(std::string_view data, const std::string& name);
TriangleMesh read_stl(std::string_view data, const std::string& name);

// Throws Error(kind, "<name>:<line>: <what>"), or "<name>: <what>" when line <= 0.
[[noreturn]] void fail(ErrorKind kind, const std::string& name, std::int64_t line,
                       const std::string& what);

// A token for a message: 'abc', shortened and with unprintable bytes replaced.
std::string quote(std::string_view token);

// "nan", "inf" or "-inf".
std::string non_finite_name(double value);

// Decimal text of an integral double (used for indices read as floating point).
std::string number_text(double value);

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

inline bool is_blank(std::string_view s) {
  for (char c : s) {
    if (!is_space(c)) return false;
  }
  return true;
}

// "the file has 4 vertices (0..3)", for index-out-of-range messages.
std::string vertex_range_text(std::int64_t vertex_count);

// `s` in ASCII lower case.
inline std::string to_lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

// ASCII case-insensitive comparison with a lower-case word.
bool equals_lower(std::string_view s, std::string_view lower_word);

// Parses the whole token as a double: from_chars plus a leading '+', and values beyond the
// double range as +-inf / 0 like strtod (so "1e999" is reported as non-finite, not as junk).
bool parse_double(std::string_view token, double& value);

// Parses the whole token as a decimal integer (optional sign).
inline bool parse_int(std::string_view token, std::int64_t& value) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin != end && *begin == '-') return false;
  }
  if (begin == end) return false;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end;
}

// Whitespace-separated tokens of one line.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}

  bool next(std::string_view& token) {
    std::size_t i = pos_;
    const std::size_t n = text_.size();
    while (i < n && is_space(text_[i])) ++i;
    if (i == n) {
      pos_ = n;
      return false;
    }
    const std::size_t start = i;
    while (i < n && !is_space(text_[i])) ++i;
    token = text_.substr(start, i - start);
    pos_ = i;
    return true;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

// The non-blank lines of a buffer, with their 1-based numbers. Line breaks are "\n", "\r\n"
// and a lone "\r". Optionally removes '#' comments (to the end of the line) first.
class LineReader {
 public:
  LineReader(std::string_view data, std::size_t start, std::int64_t lines_before,
             bool strip_comments)
      : data_(data), pos_(start), line_(lines_before), strip_comments_(strip_comments) {}

  // The next non-blank line; false at the end of the data.
  bool next(std::string_view& line, std::int64_t& number);

  // Byte offset just after the last line returned (or the end, after next() returned false).
  std::size_t offset() const { return pos_; }

  // Number of the last line consumed: after next() returned false, the file's last line.
  std::int64_t line_count() const { return line_; }

 private:
  std::string_view data_;
  std::size_t pos_;
  std::int64_t line_;
  bool strip_comments_;
};

// Appends the fan triangulation (p0,p1,p2), (p0,p2,p3), ... of a polygon with k >= 3 ids.
void add_polygon(TriangleMesh& mesh, const Index* ids, std::size_t k, Index face, std::int64_t line,
                 const std::string& name);

// Throws Error(Empty) when the mesh has no triangles.
void require_faces(const TriangleMesh& mesh, const std::string& name);

// Throws Error(NonFinite) unless all three coordinates are finite.
void check_finite(const Point& p, std::int64_t vertex, std::int64_t line, const std::string& name);

// Reads the x y z of vertex `vertex` from the next three tokens (text formats), checking
// that they are numbers and finite; throws Malformed / NonFinite naming the line.
Point read_point(Tokens& tokens, std::int64_t vertex, std::int64_t line, const std::string& name);

// Highest vertex / face count we can index with Index.
constexpr std::int64_t kMaxElements = 2147483647;

}  // namespace htloops::io_detail
