#include "htloops/io/write_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "htloops/core/errors.hpp"

namespace htloops {
namespace {

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // little-endian machine (x86-64, aarch64)
  out.append(bytes, sizeof(T));
}

std::string encode_ply(const TriangleMesh& m, const MeshAttributes* a) {
  const bool label = a && a->label.size() == m.triangles.size();
  const bool rgb = a && a->rgb.size() == m.triangles.size();
  const bool vertex_rgb = a && a->vertex_rgb.size() == m.vertices.size();
  std::ostringstream h;
  h << "ply\nformat binary_little_endian 1.0\ncomment written by htloops\n"
    << "element vertex " << m.vertices.size() << "\nproperty double x\nproperty double y\n"
    << "property double z\n";
  if (vertex_rgb) h << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  h << "element face " << m.triangles.size()
    << "\nproperty list uchar int vertex_indices\n";
  if (label) h << "property int " << a->label_name << "\n";
  if (rgb) h << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  h << "end_header\n";
  std::string out = h.str();
  out.reserve(out.size() + m.vertices.size() * 24 + m.triangles.size() * 20);
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    for (double c : m.vertices[v]) put(out, c);
    if (vertex_rgb)
      for (std::uint8_t c : a->vertex_rgb[v]) put(out, c);
  }
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    put(out, std::uint8_t{3});
    for (Index v : m.triangles[t]) put(out, static_cast<std::int32_t>(v));
    if (label) put(out, a->label[t]);
    if (rgb)
      for (std::uint8_t c : a->rgb[t]) put(out, c);
  }
  return out;
}

std::string encode_text(const TriangleMesh& m, bool obj) {
  std::ostringstream out;
  out << std::setprecision(17);
  if (!obj) out << "OFF\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
  for (const Point& p : m.vertices) out << (obj ? "v " : "") << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (const Triangle& t : m.triangles) {
    if (obj)
      out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    else
      out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  return out.str();
}

std::string encode_stl(const TriangleMesh& m) {
  std::string out(80, '\0');
  const char* title = "binary STL written by htloops";
  std::memcpy(out.data(), title, std::strlen(title));
  put(out, static_cast<std::uint32_t>(m.triangles.size()));
  for (const Triangle& t : m.triangles) {
    const Point &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& x : n) {
      x = len > 0 ? x / len : 0;
      put(out, static_cast<float>(x));
    }
    for (const Point* p : {&a, &b, &c})
      for (double x : *p) put(out, static_cast<float>(x));
    put(out, std::uint16_t{0});
  }
  return out;
}

}  // namespace

std::string extension_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string encode_mesh(const TriangleMesh& m, const std::string& extension,
                        const MeshAttributes* a) {
  std::string ext = extension;
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "ply") return encode_ply(m, a);
  if (ext == "off") return encode_text(m, false);
  if (ext == "obj") return encode_text(m, true);
  if (ext == "stl") return encode_stl(m);
  throw Error(ErrorKind::Output, "cannot write meshes as '" + extension + "' (use .ply .off .obj .stl)");
}

}  // namespace htloops
