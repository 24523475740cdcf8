#include "htloops/render/viewer_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/report/report.hpp"

namespace htloops {
namespace {

std::string base64(const void* data, std::size_t size) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const unsigned v = (unsigned{b[i]} << 16) | (i + 1 < size ? unsigned{b[i + 1]} << 8 : 0u) |
                       (i + 2 < size ? unsigned{b[i + 2]} : 0u);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < size ? digits[(v >> 6) & 63] : '=';
    out += i + 2 < size ? digits[v & 63] : '=';
  }
  return out;
}

// Typed arrays are read in the browser's byte order, little-endian on every platform
// that runs one; copying through memcpy keeps this host's (little-endian too on x86/ARM).
template <class T>
std::string base64_array(const std::vector<T>& v) {
  return base64(v.data(), v.size() * sizeof(T));
}

std::string hex_color(const Rgb& c) {
  char s[8];
  auto byte = [](float x) { return static_cast<int>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255)); };
  std::snprintf(s, sizeof s, "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
  return s;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string make_viewer_html(const Surface& s, const Picture& picture, const ViewerOptions& options) {
  // Positions relative to the bounding box centre: float32 keeps them precise.
  const Point centre = bounding_box(s.mesh).centre();
  const double diagonal = bounding_box_diagonal(s);
  std::vector<float> positions;
  positions.reserve(3 * s.mesh.vertices.size());
  for (const Point& p : s.mesh.vertices)
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(p[k] - centre[k]));
  std::vector<std::uint32_t> triangles;
  triangles.reserve(3 * s.mesh.triangles.size());
  for (const Triangle& t : s.mesh.triangles)
    for (Index v : t) triangles.push_back(static_cast<std::uint32_t>(v));

  nlohmann::json data;
  data["title"] = options.title;
  data["offset"] = centre;
  data["bbox_diagonal"] = diagonal;
  data["tube_radius"] = 0.003 * diagonal;
  data["surface_color"] = hex_color(surface_color());
  data["positions"] = base64_array(positions);
  data["triangles"] = base64_array(triangles);
  std::vector<std::int32_t> loop_vertices;
  nlohmann::json loops = nlohmann::json::array();
  for (const PictureLoop& l : picture.loops) {
    loops.push_back({{"kind", loop_kind_name(l.kind)},
                     {"component", l.component},
                     {"length", l.length},
                     {"color", hex_color(l.color)},
                     {"start", loop_vertices.size()},
                     {"count", l.vertices.size()}});
    loop_vertices.insert(loop_vertices.end(), l.vertices.begin(), l.vertices.end());
  }
  data["loops"] = loops;
  data["loop_vertices"] = base64_array(loop_vertices);
  std::vector<std::int32_t> feature_faces;
  nlohmann::json features = nlohmann::json::array();
  for (const PictureFeature& f : picture.features) {
    features.push_back({{"kind", f.kind},
                        {"color", hex_color(f.color)},
                        {"start", feature_faces.size()},
                        {"count", f.faces.size()}});
    feature_faces.insert(feature_faces.end(), f.faces.begin(), f.faces.end());
  }
  data["features"] = features;
  data["feature_faces"] = base64_array(feature_faces);

  // Inside <script>, "</script" would end the element: '<' only occurs in JSON strings,
  // where \u003c means the same.
  std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string escaped;
  escaped.reserve(json.size());
  for (char c : json) {
    if (c == '<')
      escaped += "\\u003c";
    else
      escaped += c;
  }
  const std::string_view script = viewer_script();
  std::string html;
  html.reserve(escaped.size() + script.size() + 1024);
  html += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"htloops view\">\n";
  html += "<title>htloops: " + html_escape(options.title) + "</title>\n</head>\n<body>\n";
  html += "<script id=\"htloops-data\" type=\"application/json\">" + escaped + "</script>\n";
  html += "<script>\n";
  html += script;
  html += "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace htloops
