#include "htloops/grid/voxel_repair.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/util/union_find.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/util/number_text.hpp"

#ifdef HTLOOPS_WITH_OPENVDB
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#endif

namespace htloops {

bool voxel_repair_available() {
#ifdef HTLOOPS_WITH_OPENVDB
  return true;
#else
  return false;
#endif
}

#ifndef HTLOOPS_WITH_OPENVDB
TriangleMesh voxel_repair(const TriangleMesh&, const VoxelRepairOptions&, const std::string& name,
                          VoxelRepairReport*) {
  throw Error(ErrorKind::Usage, name + ": this build of htloops has no voxel repair (built without OpenVDB)");
}
#else
namespace {

// The one-sided Hausdorff distance from `from` to the triangles of `to`, and the mean.
std::pair<double, double> distances(const std::vector<Point>& from, const TriangleMesh& to) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Triangles = std::vector<K::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  auto point = [](const Point& p) { return K::Point_3(p[0], p[1], p[2]); };
  Triangles triangles;
  triangles.reserve(to.triangles.size());
  for (const Triangle& t : to.triangles)
    triangles.emplace_back(point(to.vertices[t[0]]), point(to.vertices[t[1]]), point(to.vertices[t[2]]));
  Tree tree(triangles.cbegin(), triangles.cend());
  tree.accelerate_distance_queries();
  double most = 0, sum = 0;
  for (const Point& p : from) {
    const double d = std::sqrt(tree.squared_distance(point(p)));
    most = std::max(most, d);
    sum += d;
  }
  return {most, from.empty() ? 0.0 : sum / static_cast<double>(from.size())};
}

// Drops the components of `m` thinner than half a voxel (mean thickness 2 volume / area: a
// flat open patch on a grid plane becomes such a sliver, not a solid anyone meant); returns
// how many it dropped.
Index drop_slivers(TriangleMesh& m, double h) {
  const Index nv = static_cast<Index>(m.vertices.size());
  UnionFind comps(nv);
  for (const Triangle& t : m.triangles) {
    comps.unite(t[0], t[1]);
    comps.unite(t[1], t[2]);
  }
  std::unordered_map<Index, std::pair<double, double>> volume_area;  // by root
  for (const Triangle& t : m.triangles) {
    const Point& a = m.vertices[t[0]];
    const Point& b = m.vertices[t[1]];
    const Point& c = m.vertices[t[2]];
    auto& [volume, area] = volume_area[comps.find(t[0])];
    volume += dot(a, cross(b, c)) / 6;
    area += triangle_area(a, b, c);
  }
  Index dropped = 0;
  std::unordered_map<Index, bool> thin;
  for (const auto& [root, va] : volume_area) {
    thin[root] = 2 * std::fabs(va.first) < 0.5 * h * va.second;
    dropped += thin[root];
  }
  if (dropped == 0) return 0;
  std::vector<Triangle> kept;
  for (const Triangle& t : m.triangles)
    if (!thin[comps.find(t[0])]) kept.push_back(t);
  m.triangles = std::move(kept);
  m.source_face.assign(m.triangles.size(), -1);
  m.source_line.assign(m.triangles.size(), 0);
  // Vertices on no face are dropped by validation's count; keep ids dense here.
  std::vector<Index> id(nv, -1);
  std::vector<Point> vertices;
  for (Triangle& t : m.triangles)
    for (Index& v : t) {
      if (id[v] < 0) {
        id[v] = static_cast<Index>(vertices.size());
        vertices.push_back(m.vertices[v]);
      }
      v = id[v];
    }
  m.vertices = std::move(vertices);
  return dropped;
}

}  // namespace

TriangleMesh voxel_repair(const TriangleMesh& soup, const VoxelRepairOptions& options, const std::string& name,
                          VoxelRepairReport* report) {
  static std::once_flag initialized;
  std::call_once(initialized, [] { openvdb::initialize(); });
  const Box box = bounding_box(soup);
  if (!options.voxel_size && !(box.diagonal() > 0))
    throw Error(ErrorKind::Empty, name + ": the voxel repair found no solid: the triangles span no volume "
                                         "(their vertices are all at one point)");
  const double h = options.voxel_size.value_or(box.diagonal() / 256);
  if (!(h > 0) || !std::isfinite(h))
    throw Error(ErrorKind::Usage, name + ": voxel size " + short_number_text(h) + " is not a number > 0");
  std::vector<openvdb::Vec3s> points;
  points.reserve(soup.vertices.size());
  for (const Point& p : soup.vertices)
    points.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(soup.triangles.size());
  for (const Triangle& t : soup.triangles)
    triangles.emplace_back(static_cast<openvdb::Index32>(t[0]), static_cast<openvdb::Index32>(t[1]),
                           static_cast<openvdb::Index32>(t[2]));
  const openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(h);
  const float band = 3.0f;  // voxels each side of the surface
  const openvdb::FloatGrid::Ptr field =
      openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*transform, points, triangles, band);
  // A dense copy around the band, two voxels beyond it, for the iso-surface.
  openvdb::CoordBBox active = field->evalActiveVoxelBoundingBox();
  if (active.empty())
    throw Error(ErrorKind::Empty, name + ": the voxel repair found no solid (no voxel near the surface)");
  active.expand(2);
  ScalarVolume volume;
  std::int64_t points_total = 1;
  for (int a = 0; a < 3; ++a) {
    volume.dims[a] = active.max()[a] - active.min()[a] + 1;
    volume.spacing[a] = h;
    volume.origin[a] = h * active.min()[a];
    points_total *= volume.dims[a];
  }
  if (points_total > (std::int64_t{1} << 31))
    throw Error(ErrorKind::Malformed, name + ": voxel size " + short_number_text(h) + " makes a grid of " +
                                          std::to_string(points_total) + " points; give a larger one");
  volume.values.resize(static_cast<std::size_t>(points_total));
  volume.format = "voxel repair";
  const openvdb::FloatGrid::ConstAccessor field_at = field->getConstAccessor();
  for (std::int64_t k = 0; k < volume.dims[2]; ++k)
    for (std::int64_t j = 0; j < volume.dims[1]; ++j)
      for (std::int64_t i = 0; i < volume.dims[0]; ++i)
        volume.values[volume.index(i, j, k)] = field_at.getValue(openvdb::Coord(
            active.min()[0] + static_cast<int>(i), active.min()[1] + static_cast<int>(j),
            active.min()[2] + static_cast<int>(k)));
  IsoOptions iso;
  iso.iso = 0;
  iso.inside_above = false;  // inside: negative distance
  TriangleMesh out = extract_iso_surface(volume, iso, nullptr, nullptr);
  const Index slivers = drop_slivers(out, h);
  if (out.triangles.empty())
    throw Error(ErrorKind::Empty, name + ": the voxel repair found no solid: at voxel size " + short_number_text(h) +
                                      " the triangles enclose nothing (open, or thinner than a voxel)");
  out.format = soup.format;
  if (report) {
    report->slivers_dropped = slivers;
    report->voxel_size = h;
    report->dims = volume.dims;
    const auto [most, mean] = distances(soup.vertices, out);
    report->max_distance = most;
    report->mean_distance = mean;
  }
  return out;
}
#endif

}  // namespace htloops
