// gen_delaunay_surface: closed surfaces that are subcomplexes of a 3D Delaunay triangulation,
// of known genus, for the Delaunay path's tests and benchmark (issue 4, item 4).
//
// usage: gen_delaunay_surface SHAPE CELLS OUT.ply [SEED]
//   SHAPE: torus (genus 1), genus3 (a slab with 3 holes), two_tori (genus 1 + 1);
//   CELLS: grid cells along each axis of [-1.2, 1.2]^3 near the surface (the face count
//   grows as CELLS^2: 5.4k faces for the torus at 40, 100k for genus3 at 178).
//
// Points: a jittered grid of spacing h = 2.4 / CELLS within 4h of the shape's surface, and
// one of spacing 3h elsewhere. The solid is the set of Delaunay tets (CGAL) whose centroid
// is inside the shape, grown until its boundary is a 2-manifold: at an edge with more than
// two boundary triangles, or a vertex whose boundary triangles form more than one fan, every
// tet around it joins the solid. The boundary of any set of Delaunay tets is a subcomplex
// of the Delaunay triangulation of the points, and so of that of its own vertices (an
// empty sphere stays empty when points are removed). Writes the boundary (outward
// oriented, only its vertices) and prints one line: vertices, faces, genus per component.
// Exits 1 when the genus is not the shape's (then try another CELLS or SEED), 2 on usage.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/io/write_mesh.hpp"
#include "htloops/util/union_find.hpp"

namespace {

using htloops::Index;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<Index, Kernel>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<char, Kernel,
                                                     CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
using P3 = Kernel::Point_3;

// Signed distance (approximately; negative inside) and the genus of each component.
struct Shape {
  std::function<double(double, double, double)> f;
  std::vector<int> genus;
};

double torus(double x, double y, double z, double big, double small) {
  return std::hypot(std::hypot(x, y) - big, z) - small;
}

bool shape_of(const std::string& name, Shape& s) {
  if (name == "torus") {
    s = {[](double x, double y, double z) { return torus(x, y, z, 0.6, 0.28); }, {1}};
  } else if (name == "genus3") {
    s = {[](double x, double y, double z) {
           const double box = std::max({std::abs(x) - 0.9, std::abs(y) - 0.4, std::abs(z) - 0.22});
           double holes = 1e9;
           for (double c : {-0.55, 0.0, 0.55}) holes = std::min(holes, std::hypot(x - c, y) - 0.17);
           return std::max(box, -holes);
         },
         {3}};
  } else if (name == "two_tori") {
    s = {[](double x, double y, double z) {
           return std::min(torus(x + 0.5, y, z, 0.32, 0.13), torus(z, y, x - 0.5, 0.32, 0.13));
         },
         {1, 1}};
  } else {
    return false;
  }
  return true;
}

std::uint64_t key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

int main(int argc, char** argv) {
  Shape shape;
  if (argc < 4 || argc > 5 || !shape_of(argv[1], shape) || std::atoi(argv[2]) < 8) {
    std::cerr << "usage: gen_delaunay_surface torus|genus3|two_tori CELLS(>=8) OUT.ply [SEED]\n";
    return 2;
  }
  const int cells = std::atoi(argv[2]);
  const std::string out = argv[3];
  std::mt19937_64 rng(argc == 5 ? std::stoull(argv[4]) : 1);
  const double lo = -1.2, h = 2.4 / cells;
  std::uniform_real_distribution<double> jitter(-0.35, 0.35);

  std::vector<std::pair<P3, Index>> points;
  auto grid = [&](double step, bool near) {
    const int m = static_cast<int>(std::lround(2.4 / step));
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j <= m; ++j)
        for (int k = 0; k <= m; ++k) {
          const double x = lo + step * (i + jitter(rng)), y = lo + step * (j + jitter(rng)),
                       z = lo + step * (k + jitter(rng));
          if ((std::abs(shape.f(x, y, z)) < 4 * h) == near)
            points.emplace_back(P3(x, y, z), static_cast<Index>(points.size()));
        }
  };
  grid(h, true);
  grid(3 * h, false);
  Delaunay dt(points.begin(), points.end());
  std::vector<Delaunay::Vertex_handle> handle(points.size());
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) handle[v->info()] = v;
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    c->info() = 0;
    if (dt.is_infinite(c)) continue;
    const P3 g = CGAL::centroid(c->vertex(0)->point(), c->vertex(1)->point(),
                                c->vertex(2)->point(), c->vertex(3)->point());
    c->info() = shape.f(g.x(), g.y(), g.z()) < 0 ? 1 : 0;
  }

  std::vector<htloops::Triangle> faces;
  for (int round = 0;; ++round) {
    // The boundary, oriented so that the solid is behind it.
    faces.clear();
    for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
      if (!c->info()) continue;
      for (int i = 0; i < 4; ++i) {
        if (c->neighbor(i)->info()) continue;
        Delaunay::Vertex_handle v[3] = {c->vertex((i + 1) % 4), c->vertex((i + 2) % 4),
                                        c->vertex((i + 3) % 4)};
        if (CGAL::orientation(v[0]->point(), v[1]->point(), v[2]->point(),
                              c->vertex(i)->point()) == CGAL::POSITIVE)
          std::swap(v[1], v[2]);
        faces.push_back({v[0]->info(), v[1]->info(), v[2]->info()});
      }
    }
    // Non-manifold edges (more than two triangles) and vertices (more than one fan).
    std::unordered_map<std::uint64_t, int> edge_count;
    for (const auto& t : faces)
      for (int k = 0; k < 3; ++k) ++edge_count[key(t[k], t[(k + 1) % 3])];
    std::vector<std::uint64_t> bad_edges;
    for (const auto& [e, count] : edge_count)
      if (count != 2) bad_edges.push_back(e);
    // Link edges per vertex; a vertex is bad when its link has more than one component.
    std::unordered_map<Index, std::vector<std::pair<Index, Index>>> link;
    for (const auto& t : faces)
      for (int k = 0; k < 3; ++k) link[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
    std::vector<Index> bad_vertices;
    for (auto& [v, edges] : link) {
      std::unordered_map<Index, Index> local;
      for (const auto& [a, b] : edges) {
        local.emplace(a, static_cast<Index>(local.size()));
        local.emplace(b, static_cast<Index>(local.size()));
      }
      htloops::UnionFind uf(static_cast<Index>(local.size()));
      Index parts = static_cast<Index>(local.size());
      for (const auto& [a, b] : edges)
        if (uf.unite(local[a], local[b])) --parts;
      if (parts != 1) bad_vertices.push_back(v);
    }
    if (bad_edges.empty() && bad_vertices.empty()) break;
    if (round > 200) {
      std::cerr << "gen_delaunay_surface: no 2-manifold after 200 rounds\n";
      return 1;
    }
    std::vector<Delaunay::Cell_handle> around;
    auto grow = [&](Index v, Index other) {
      around.clear();
      dt.incident_cells(handle[v], std::back_inserter(around));
      for (auto c : around)
        if (!dt.is_infinite(c) && (other < 0 || c->has_vertex(handle[other]))) c->info() = 1;
    };
    for (std::uint64_t e : bad_edges)
      grow(static_cast<Index>(e >> 32), static_cast<Index>(e & 0xffffffffu));
    for (Index v : bad_vertices) grow(v, -1);
  }

  // Keep only the boundary's vertices; genus per component from the Euler characteristic.
  htloops::TriangleMesh mesh;
  std::vector<Index> id(points.size(), -1);
  for (auto& t : faces)
    for (Index& v : t) {
      if (id[v] < 0) {
        id[v] = static_cast<Index>(mesh.vertices.size());
        const P3& p = handle[v]->point();
        mesh.vertices.push_back({p.x(), p.y(), p.z()});
      }
      v = id[v];
    }
  mesh.triangles = faces;
  const Index nv = static_cast<Index>(mesh.vertices.size());
  htloops::UnionFind uf(nv);
  for (const auto& t : faces) {
    uf.unite(t[0], t[1]);
    uf.unite(t[0], t[2]);
  }
  std::unordered_map<Index, std::array<std::int64_t, 3>> vef;  // root -> V, E, F
  for (Index v = 0; v < nv; ++v) ++vef[uf.find(v)][0];
  for (const auto& t : faces) {
    auto& c = vef[uf.find(t[0])];
    c[1] += 3;  // each edge is in two triangles: halved below
    ++c[2];
  }
  std::vector<int> genus;
  for (const auto& [root, c] : vef) genus.push_back(static_cast<int>((2 - (c[0] - c[1] / 2 + c[2])) / 2));
  std::sort(genus.begin(), genus.end());
  std::vector<int> want = shape.genus;
  std::sort(want.begin(), want.end());
  std::ofstream(out, std::ios::binary) << htloops::encode_mesh(mesh, "ply");
  std::cout << out << ": " << nv << " vertices, " << faces.size() << " faces, genus";
  for (int g : genus) std::cout << ' ' << g;
  std::cout << (genus == want ? "" : " (NOT the shape's)") << '\n';
  return genus == want ? 0 : 1;
}
