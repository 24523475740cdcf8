#include "htloops/render/tubes.hpp"

#include <cmath>

#include "htloops/core/vec.hpp"

namespace htloops {
namespace {

Point unit(const Point& a) {
  const double n = norm(a);
  return n > 0 ? scale(a, 1 / n) : Point{0, 0, 0};
}

// Any unit vector perpendicular to unit t.
Point perpendicular(const Point& t) {
  const Point a = std::abs(t[0]) < 0.6 ? Point{1, 0, 0} : Point{0, 1, 0};
  return unit(sub(a, scale(t, dot(a, t))));
}

// An icosahedron subdivided once, on the unit sphere: 42 vertices, 80 triangles.
struct UnitSphere {
  std::vector<Point> points;
  std::vector<std::uint32_t> triangles;
};

const UnitSphere& unit_sphere() {
  static const UnitSphere sphere = [] {
    UnitSphere s;
    const double g = (1 + std::sqrt(5.0)) / 2;
    const double base[12][3] = {{-1, g, 0}, {1, g, 0},  {-1, -g, 0}, {1, -g, 0},
                                {0, -1, g}, {0, 1, g},  {0, -1, -g}, {0, 1, -g},
                                {g, 0, -1}, {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    for (const auto& p : base) s.points.push_back(unit({p[0], p[1], p[2]}));
    const std::uint32_t faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10},
                                        {0, 10, 11}, {1, 5, 9}, {5, 11, 4},  {11, 10, 2},
                                        {10, 7, 6}, {7, 1, 8},  {3, 9, 4},   {3, 4, 2},
                                        {3, 2, 6},  {3, 6, 8},  {3, 8, 9},   {4, 9, 5},
                                        {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      s.points.push_back(unit(add(s.points[a], s.points[b])));
      return static_cast<std::uint32_t>(s.points.size() - 1);
    };
    // Edge midpoints are shared through a small map keyed by the vertex pair.
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> mid(12);
    auto shared_midpoint = [&](std::uint32_t a, std::uint32_t b) {
      if (a > b) std::swap(a, b);
      for (const auto& [other, id] : mid[a])
        if (other == b) return id;
      const std::uint32_t id = midpoint(a, b);
      mid[a].push_back({b, id});
      return id;
    };
    for (const auto& f : faces) {
      const std::uint32_t a = shared_midpoint(f[0], f[1]), b = shared_midpoint(f[1], f[2]),
                          c = shared_midpoint(f[2], f[0]);
      for (const std::uint32_t t : {f[0], a, c, f[1], b, a, f[2], c, b, a, b, c})
        s.triangles.push_back(t);
    }
    return s;
  }();
  return sphere;
}

void append_sphere(const Point& centre, double radius, TubeMesh& out) {
  const UnitSphere& s = unit_sphere();
  const auto base = static_cast<std::uint32_t>(out.positions.size());
  for (const Point& p : s.points) {
    out.positions.push_back(add(centre, scale(p, radius)));
    out.normals.push_back(p);
  }
  for (std::uint32_t t : s.triangles) out.triangles.push_back(base + t);
}

}  // namespace

void append_tube(const std::vector<Point>& input, double radius, int sides, TubeMesh& out) {
  // Drop repeated points (zero-length segments have no direction).
  std::vector<Point> c;
  for (const Point& p : input)
    if (c.empty() || norm(sub(p, c.back())) > 0) c.push_back(p);
  while (c.size() > 1 && norm(sub(c.front(), c.back())) == 0) c.pop_back();
  const std::size_t n = c.size();
  if (n < 2) {
    if (n == 1) append_sphere(c[0], radius, out);
    return;
  }
  std::vector<Point> dir(n);  // dir[i]: from c[i] to c[i+1]
  for (std::size_t i = 0; i < n; ++i) dir[i] = unit(sub(c[(i + 1) % n], c[i]));

  const double sharp = std::cos(100.0 * M_PI / 180.0);
  std::vector<Point> tangent(n), bend(n);
  std::vector<double> stretch(n, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Point& in = dir[(i + n - 1) % n];
    const Point& o = dir[i];
    const double cos_turn = dot(in, o);
    const Point sum = add(in, o);
    if (cos_turn < sharp || norm(sum) < 1e-9) {
      // Sharp turn: a plain ring across the outgoing direction, the sphere hides the joint.
      tangent[i] = o;
      append_sphere(c[i], radius, out);
      continue;
    }
    tangent[i] = unit(sum);
    bend[i] = unit(sub(o, in));                      // in the bisecting plane
    stretch[i] = 1 / std::sqrt((1 + cos_turn) / 2);  // 1 / cos(turn / 2)
  }

  // Parallel transport of the frame, then the angle that closes it, spread evenly.
  std::vector<Point> u(n);
  u[0] = perpendicular(tangent[0]);
  for (std::size_t i = 1; i <= n; ++i) {
    const Point& t = tangent[i % n];
    const Point& prev = u[i - 1];
    // prev along t (a right-angle turn between rings) leaves nothing to transport.
    const Point projected = sub(prev, scale(t, dot(prev, t)));
    const Point next = norm(projected) > 1e-6 ? unit(projected) : perpendicular(t);
    if (i < n) {
      u[i] = next;
    } else {
      const double closing = std::atan2(dot(cross(next, u[0]), t), dot(next, u[0]));
      for (std::size_t k = 1; k < n; ++k) {
        const double a = closing * static_cast<double>(k) / static_cast<double>(n);
        const Point v = cross(tangent[k], u[k]);
        u[k] = add(scale(u[k], std::cos(a)), scale(v, std::sin(a)));
      }
    }
  }

  const auto base = static_cast<std::uint32_t>(out.positions.size());
  const auto s = static_cast<std::uint32_t>(sides);
  for (std::size_t i = 0; i < n; ++i) {
    const Point v = cross(tangent[i], u[i]);
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * M_PI * k / sides;
      const Point d = add(scale(u[i], std::cos(a)), scale(v, std::sin(a)));
      Point offset = scale(d, radius);
      if (stretch[i] != 1.0) offset = add(offset, scale(bend[i], radius * (stretch[i] - 1) * dot(d, bend[i])));
      out.positions.push_back(add(c[i], offset));
      out.normals.push_back(d);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r0 = base + static_cast<std::uint32_t>(i) * s;
    const std::uint32_t r1 = base + static_cast<std::uint32_t>((i + 1) % n) * s;
    for (std::uint32_t k = 0; k < s; ++k) {
      const std::uint32_t k1 = (k + 1) % s;
      for (const std::uint32_t t : {r0 + k, r0 + k1, r1 + k1, r0 + k, r1 + k1, r1 + k})
        out.triangles.push_back(t);
    }
  }
}

std::vector<Point> vertex_normals(const TriangleMesh& mesh) {
  std::vector<Point> n(mesh.vertices.size(), Point{0, 0, 0});
  for (const Triangle& t : mesh.triangles) {
    const Point& a = mesh.vertices[t[0]];
    const Point f = cross(sub(mesh.vertices[t[1]], a), sub(mesh.vertices[t[2]], a));
    for (Index v : t) n[v] = add(n[v], f);  // |f| = twice the area: area weighting
  }
  for (Point& p : n) p = unit(p);
  return n;
}

std::vector<Point> corner_normals(const TriangleMesh& mesh, double crease_degrees) {
  const std::size_t nt = mesh.triangles.size(), nv = mesh.vertices.size();
  std::vector<Point> face(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Triangle& f = mesh.triangles[t];
    const Point& a = mesh.vertices[f[0]];
    face[t] = cross(sub(mesh.vertices[f[1]], a), sub(mesh.vertices[f[2]], a));
  }
  // Triangles around each vertex, in CSR.
  std::vector<std::size_t> start(nv + 1, 0);
  for (const Triangle& f : mesh.triangles)
    for (Index v : f) ++start[v + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::size_t> fill(start.begin(), start.end() - 1), around(start[nv]);
  for (std::size_t t = 0; t < nt; ++t)
    for (Index v : mesh.triangles[t]) around[fill[v]++] = t;

  const double cos_crease = std::cos(crease_degrees * M_PI / 180.0);
  std::vector<Point> out(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Point ft = unit(face[t]);
    for (int k = 0; k < 3; ++k) {
      const Index v = mesh.triangles[t][k];
      Point sum{0, 0, 0};
      for (std::size_t i = start[v]; i < start[v + 1]; ++i) {
        const Point& fo = face[around[i]];
        if (dot(unit(fo), ft) >= cos_crease) sum = add(sum, fo);
      }
      const Point nrm = unit(sum);
      out[3 * t + k] = norm(nrm) > 0 ? nrm : ft;
    }
  }
  return out;
}

}  // namespace htloops
