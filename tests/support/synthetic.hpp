// Synthetic closed surfaces with known topology, for unit tests.
#pragma once

#include <cmath>

#include "htloops/core/types.hpp"

namespace htloops::testing {

// Torus with tube radius r around a circle of radius R in the xy-plane: nu steps around
// the z axis, nv around the tube. Vertex (i, j) has id i * nv + j. Slightly jittered
// so that TetGen meets no cospherical degeneracies.
inline TriangleMesh make_torus(int nu, int nv, double R = 2.0, double r = 0.7,
                               Point offset = {0, 0, 0}) {
  TriangleMesh m;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu + 1e-3 * std::sin(7.0 * i + 3.0 * j);
      const double v = 2 * pi * j / nv + 1e-3 * std::cos(5.0 * i + 2.0 * j);
      m.vertices.push_back({offset[0] + (R + r * std::cos(v)) * std::cos(u),
                            offset[1] + (R + r * std::cos(v)) * std::sin(u),
                            offset[2] + r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return static_cast<Index>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    m.source_face.push_back(static_cast<Index>(t));
    m.source_line.push_back(0);
  }
  m.format = "synthetic";
  return m;
}

// Appends mesh b to mesh a (disjoint union).
inline TriangleMesh disjoint_union(TriangleMesh a, const TriangleMesh& b) {
  const Index off = static_cast<Index>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const Triangle& t : b.triangles) {
    a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    a.source_face.push_back(static_cast<Index>(a.source_face.size()));
    a.source_line.push_back(0);
  }
  return a;
}

inline TriangleMesh make_tetrahedron(Point o = {0, 0, 0}, double s = 1.0) {
  TriangleMesh m;
  m.vertices = {{o[0], o[1], o[2]}, {o[0] + s, o[1], o[2]}, {o[0], o[1] + s, o[2]},
                {o[0], o[1], o[2] + s}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  m.source_face = {0, 1, 2, 3};
  m.source_line = {0, 0, 0, 0};
  m.format = "synthetic";
  return m;
}

}  // namespace htloops::testing
