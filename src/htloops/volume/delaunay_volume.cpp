// Volume complex from CGAL's 3D Delaunay triangulation, for surfaces that are subcomplexes
// of it.
#include "htloops/volume/delaunay_volume.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>

#include <chrono>
#include <utility>

#include "htloops/core/errors.hpp"
#include "htloops/volume/surface_lookup.hpp"

namespace htloops {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<Index, Kernel>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<Index, Kernel,
                                                     CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

}  // namespace

std::optional<VolumeComplex> build_volume_delaunay(const std::vector<Point>& points,
                                                   const std::vector<Triangle>& triangles,
                                                   const std::string& name,
                                                   const VolumeOptions& options, std::string& why,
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

VolumeComplex build_volume_delaunay_or_tetgen(const std::vector<Point>& points,
                                              const std::vector<Triangle>& triangles,
                                              const std::string& name,
                                              const VolumeOptions& options,
                                              const std::vector<Index>* vertex_ids) {
  std::string why;
  const auto start = std::chrono::steady_clock::now();
  std::optional<VolumeComplex> k =
      build_volume_delaunay(points, triangles, name, options, why, vertex_ids);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!k) {
    k = build_volume_tetgen(points, triangles, name, options, vertex_ids);
    k->delaunay_fallback = why;
  }
  k->delaunay_seconds = seconds;
  return std::move(*k);
}

}  // namespace htloops
