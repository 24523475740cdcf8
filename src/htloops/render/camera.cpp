#include "htloops/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"

namespace htloops {
namespace {

Point normalized(const Point& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

const std::map<std::string, Point>& named_views() {
  static const std::map<std::string, Point> v = {
      {"+x", {1, 0, 0}},     {"-x", {-1, 0, 0}},   {"+y", {0, 1, 0}},   {"-y", {0, -1, 0}},
      {"+z", {0, 0, 1}},     {"-z", {0, 0, -1}},   {"front", {0, 0, 1}}, {"back", {0, 0, -1}},
      {"right", {1, 0, 0}},  {"left", {-1, 0, 0}}, {"top", {0, 1, 0}},  {"bottom", {0, -1, 0}},
      {"iso", {1, 1, 1}}};
  return v;
}

}  // namespace

std::string view_names() {
  std::string s = "auto";
  for (const auto& [name, dir] : named_views()) s += " " + name;
  return s + " or X,Y,Z";
}

Point parse_view(const std::string& spec) {
  if (spec == "auto") return {0, 0, 0};
  const auto it = named_views().find(spec);
  if (it != named_views().end()) return normalized(it->second);
  Point d{};
  std::string rest = spec;
  for (char& c : rest)
    if (c == ',') c = ' ';
  std::istringstream in(rest);
  std::string extra;
  if (!(in >> d[0] >> d[1] >> d[2]) || (in >> extra) ||
      std::count(spec.begin(), spec.end(), ',') != 2)
    throw Error(ErrorKind::Usage, "--view " + spec + ": expected " + view_names());
  if (!std::isfinite(dot(d, d)) || dot(d, d) == 0)
    throw Error(ErrorKind::Usage, "--view " + spec + ": the direction must be a non-zero vector");
  return normalized(d);
}

Camera frame_points(const std::vector<Point>& points, const Point& direction, int width,
                    int height) {
  Camera cam;
  const Point back = normalized(direction);  // from the scene towards the eye
  Point up_hint{0, 1, 0};
  if (std::abs(back[1]) > 0.95) up_hint = {0, 0, back[1] > 0 ? -1.0 : 1.0};
  const Point right = normalized(cross(up_hint, back));
  const Point up = cross(back, right);

  // Camera-frame coordinates of the points; the box centre is the first guess of the target.
  std::vector<Point> q;
  q.reserve(points.size());
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY, zlo = INFINITY,
         zhi = -INFINITY;
  for (const Point& p : points) {
    q.push_back({dot(p, right), dot(p, up), dot(p, back)});
    xlo = std::min(xlo, q.back()[0]), xhi = std::max(xhi, q.back()[0]);
    ylo = std::min(ylo, q.back()[1]), yhi = std::max(yhi, q.back()[1]);
    zlo = std::min(zlo, q.back()[2]), zhi = std::max(zhi, q.back()[2]);
  }
  if (points.empty()) xlo = xhi = ylo = yhi = zlo = zhi = 0;
  double xc = 0.5 * (xlo + xhi), yc = 0.5 * (ylo + yhi);
  const double zc = 0.5 * (zlo + zhi);
  const double depth = 0.5 * (zhi - zlo);
  const double aspect = static_cast<double>(width) / height;
  const double ty = std::tan(cam.fov_y_degrees * M_PI / 360.0), tx = ty * aspect;
  const double margin = 1.06;
  // The smallest distance at which every point projects inside the image, then the
  // target moved to the middle of the projected extent, twice.
  double distance = 0;
  for (int round = 0; round < 3; ++round) {
    distance = 0;
    for (const Point& p : q) {
      const double dz = p[2] - zc;
      distance = std::max(distance, margin * std::abs(p[0] - xc) / tx + dz);
      distance = std::max(distance, margin * std::abs(p[1] - yc) / ty + dz);
    }
    if (distance <= depth) distance = depth + std::max(depth, 1.0);
    if (round == 2) break;
    double ulo = INFINITY, uhi = -INFINITY, vlo = INFINITY, vhi = -INFINITY;
    for (const Point& p : q) {
      const double d = distance - (p[2] - zc);
      ulo = std::min(ulo, (p[0] - xc) / d), uhi = std::max(uhi, (p[0] - xc) / d);
      vlo = std::min(vlo, (p[1] - yc) / d), vhi = std::max(vhi, (p[1] - yc) / d);
    }
    if (q.empty()) break;
    xc += 0.5 * (ulo + uhi) * distance;
    yc += 0.5 * (vlo + vhi) * distance;
  }
  const double half_h = distance * ty;
  for (int k = 0; k < 3; ++k) {
    cam.target[k] = xc * right[k] + yc * up[k] + zc * back[k];
    cam.eye[k] = cam.target[k] + distance * back[k];
  }
  cam.up = up;
  const double pad = 0.1 * (depth + half_h);  // room for tubes and rounding
  cam.near_plane = std::max(distance - depth - pad, 0.5 * (distance - depth));
  cam.far_plane = distance + depth + pad;
  cam.world_per_pixel = 2 * distance * ty / height;

  // view = [right up back]^T translated by -eye
  Mat4& v = cam.view;
  v = {};
  for (int k = 0; k < 3; ++k) {
    v[4 * k + 0] = static_cast<float>(right[k]);
    v[4 * k + 1] = static_cast<float>(up[k]);
    v[4 * k + 2] = static_cast<float>(back[k]);
  }
  v[12] = static_cast<float>(-dot(right, cam.eye));
  v[13] = static_cast<float>(-dot(up, cam.eye));
  v[14] = static_cast<float>(-dot(back, cam.eye));
  v[15] = 1;
  const double f = 1 / ty, n = cam.near_plane, fa = cam.far_plane;
  Mat4& p = cam.projection;
  p = {};
  p[0] = static_cast<float>(f / aspect);
  p[5] = static_cast<float>(f);
  p[10] = static_cast<float>((fa + n) / (n - fa));
  p[11] = -1;
  p[14] = static_cast<float>(2 * fa * n / (n - fa));
  return cam;
}

}  // namespace htloops
