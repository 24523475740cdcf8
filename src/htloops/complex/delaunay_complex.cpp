// Volume complex from CGAL's 3D Delaunay triangulation, for surfaces that are subcomplexes
// of it.
#include "htloops/complex/delaunay_complex.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/complex/surface_lookup.hpp"
#include "htloops/util/timer.hpp"

namespace htloops {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<Index, Kernel>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<Index, Kernel,
                                                     CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

}  // namespace

std::optional<VolumeComplex> build_complex_delaunay(const std::vector<Point>& points,
                                                   const std::vector<Triangle>& triangles,
                                                   const std::string& name,
                                                   const ComplexOptions& options, std::string& why,
                                                   const std::vector<Index>* vertex_ids) {
  const Index n = static_cast<Index>(points.size());
  VolumeComplex k;
  k.points = points;
  const std::array<Point, 8> corners = padded_box_corners(points, options.box_padding);
  k.points.insert(k.points.end(), corners.begin(), corners.end());
  k.num_surface_vertices = n;

  std::vector<std::pair<Kernel::Point_3, Index>> input;
  input.reserve(k.points.size());
  for (size_t i = 0; i < k.points.size(); ++i)
    input.emplace_back(Kernel::Point_3(k.points[i][0], k.points[i][1], k.points[i][2]),
                       static_cast<Index>(i));
  Delaunay dt(input.begin(), input.end());  // spatially sorted insertion
  if (dt.dimension() != 3 || dt.number_of_vertices() != k.points.size()) {
    why = "not a Delaunay subcomplex: the points are not in 3D or some coincide";
    return std::nullopt;
  }

  // Which surface triangles are Delaunay faces (each facet of the triangulation once),
  // before K is built, so that a refusal costs little more than the triangulation.
  const SurfaceTriangleLookup lookup(triangles, n);
  std::vector<char> found(triangles.size(), 0);
  for (auto f = dt.finite_facets_begin(); f != dt.finite_facets_end(); ++f) {
    const auto& [c, i] = *f;
    const Index s = lookup.find(
        {c->vertex((i + 1) % 4)->info(), c->vertex((i + 2) % 4)->info(), c->vertex((i + 3) % 4)->info()});
    if (s >= 0) found[s] = 1;
  }
  size_t missing = 0, first = 0;
  for (size_t s = 0; s < found.size(); ++s)
    if (!found[s] && missing++ == 0) first = s;
  if (missing > 0) {
    auto vid = [&](Index v) { return std::to_string(vertex_ids ? (*vertex_ids)[v] : v); };
    const Triangle& f = triangles[first];
    why = "not a Delaunay subcomplex: " + std::to_string(missing) + " of " +
          std::to_string(triangles.size()) +
          " triangles are not Delaunay faces, first at vertices " + vid(f[0]) + " " + vid(f[1]) +
          " " + vid(f[2]);
    return std::nullopt;
  }

  // Tets in Hilbert order of their centroids: CGAL's cell container is in no useful order,
  // and the pairing and geodesic stages run faster on a local one (docs/design.md).
  std::vector<std::pair<Kernel::Point_3, Delaunay::Cell_handle>> cells;
  cells.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    cells.emplace_back(CGAL::centroid(c->vertex(0)->point(), c->vertex(1)->point(),
                                      c->vertex(2)->point(), c->vertex(3)->point()),
                       c);
  using Traits = CGAL::Spatial_sort_traits_adapter_3<
      Kernel, CGAL::First_of_pair_property_map<std::pair<Kernel::Point_3, Delaunay::Cell_handle>>>;
  CGAL::hilbert_sort(cells.begin(), cells.end(), Traits());
  Index id = 0;
  for (const auto& [centroid, c] : cells) c->info() = id++;
  k.tets.resize(static_cast<size_t>(id));
  k.neighbors.resize(static_cast<size_t>(id));
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    Tet& tet = k.tets[c->info()];
    Tet& nb = k.neighbors[c->info()];
    // CGAL's neighbor(i) is opposite vertex(i), as K's neighbors[t][i] is opposite tets[t][i].
    for (int i = 0; i < 4; ++i) {
      tet[i] = c->vertex(i)->info();
      nb[i] = dt.is_infinite(c->neighbor(i)) ? -1 : c->neighbor(i)->info();
    }
  }

  label_sides(k, triangles, name);
  k.method = "delaunay (CGAL)";
  return k;
}

bool may_be_delaunay_surface(const std::vector<Point>& points,
                             const std::vector<Triangle>& triangles, std::string& why,
                             size_t sample, const std::vector<Index>* vertex_ids) {
  const Index n = static_cast<Index>(points.size());
  if (n == 0 || triangles.empty() || sample == 0) return true;
  // A uniform grid of about 2 vertices per cell.
  const Box box = bounding_box(points);
  const double side = std::max(box.largest_side(), 1e-300);
  const int res = std::clamp(static_cast<int>(std::cbrt(static_cast<double>(n) / 2.0)), 1, 1024);
  const double cell = side / res;
  auto coord = [&](double x, int d) {
    return std::clamp(static_cast<int>((x - box.lo[d]) / cell), 0, res - 1);
  };
  auto index = [&](int x, int y, int z) { return (static_cast<size_t>(z) * res + y) * res + x; };
  const size_t ncell = static_cast<size_t>(res) * res * res;
  std::vector<Index> begin(ncell + 1, 0), items(n);
  for (const Point& p : points) ++begin[index(coord(p[0], 0), coord(p[1], 1), coord(p[2], 2)) + 1];
  for (size_t c = 0; c < ncell; ++c) begin[c + 1] += begin[c];
  {
    std::vector<Index> fill(begin.begin(), begin.end() - 1);
    for (Index v = 0; v < n; ++v) {
      const Point& p = points[v];
      items[fill[index(coord(p[0], 0), coord(p[1], 1), coord(p[2], 2))]++] = v;
    }
  }
  const size_t stride = std::max<size_t>(1, triangles.size() / sample);
  for (size_t ti = 0; ti < triangles.size(); ti += stride) {
    const Triangle& t = triangles[ti];
    const Point &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
    const Point ab = sub(b, a), ac = sub(c, a), nrm = cross(ab, ac);
    const double nn = dot(nrm, nrm);
    if (!(nn > 0)) continue;  // degenerate: left to the full test
    // Circumcentre o of abc, and the unit axis u of its pencil of spheres.
    const Point o = add(a, scale(add(scale(cross(nrm, ab), dot(ac, ac)),
                                     scale(cross(ac, nrm), dot(ab, ab))),
                                 1.0 / (2.0 * nn)));
    const Point u = scale(nrm, 1.0 / std::sqrt(nn));
    const double r2 = dot(sub(a, o), sub(a, o));
    const double r = std::sqrt(r2);
    const double margin = 1e-9 * (r + std::abs(o[0]) + std::abs(o[1]) + std::abs(o[2]));
    // Centre o + s u: vertex p is inside iff 2 s h > |p - o|^2 - r^2, h = (p - a).u.
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    bool refused = false;
    const int reach = static_cast<int>(std::ceil(1.5 * r / cell));
    const int cx = coord(o[0], 0), cy = coord(o[1], 1), cz = coord(o[2], 2);
    if (reach > 8) continue;  // a large sphere: too many neighbours for a quick test
    for (int z = std::max(0, cz - reach); z <= std::min(res - 1, cz + reach) && !refused; ++z)
      for (int y = std::max(0, cy - reach); y <= std::min(res - 1, cy + reach) && !refused; ++y)
        for (int x = std::max(0, cx - reach); x <= std::min(res - 1, cx + reach) && !refused; ++x) {
          const size_t ci = index(x, y, z);
          for (Index j = begin[ci]; j < begin[ci + 1]; ++j) {
            const Index v = items[j];
            if (v == t[0] || v == t[1] || v == t[2]) continue;
            const Point& p = points[v];
            const double d = dot(sub(p, o), sub(p, o)) - r2;
            const double h = dot(sub(p, a), u);
            if (std::abs(h) <= margin) {
              if (d < -margin * r) refused = true;  // in the plane, inside the circumcircle
              continue;
            }
            const double s0 = d / (2 * h);
            if (h > 0) hi = std::min(hi, s0);
            else lo = std::max(lo, s0);
          }
          if (lo > hi + margin) refused = true;
        }
    if (refused) {
      auto vid = [&](Index v) { return std::to_string(vertex_ids ? (*vertex_ids)[v] : v); };
      why = "not a Delaunay subcomplex: the triangle at vertices " + vid(t[0]) + " " + vid(t[1]) +
            " " + vid(t[2]) + " has no empty sphere through its corners (a sampled test)";
      return false;
    }
  }
  return true;
}

VolumeComplex build_complex_delaunay_or_tetgen(const std::vector<Point>& points,
                                              const std::vector<Triangle>& triangles,
                                              const std::string& name,
                                              const ComplexOptions& options,
                                              const std::vector<Index>* vertex_ids,
                                              bool quick_rejection) {
  std::string why;
  const auto start = Clock::now();
  std::optional<VolumeComplex> k;
  if (!quick_rejection || may_be_delaunay_surface(points, triangles, why, 4096, vertex_ids))
    k = build_complex_delaunay(points, triangles, name, options, why, vertex_ids);
  const double seconds =
      seconds_since(start);
  if (!k) {
    k = build_complex_tetgen(points, triangles, name, options, vertex_ids);
    k->delaunay_fallback = why;
  }
  k->delaunay_seconds = seconds;
  return std::move(*k);
}

}  // namespace htloops
