// Core graphs of one surface component (dls/core_graph.hpp): the public entry points and
// one attempt with a set of samples, which runs the stages in order. The stages are by
// role: core_graph_sampling.cpp the samples, core_graph_voronoi.cpp the Voronoi complex of
// each side, core_graph_collapse.cpp its collapse to the core graph and knots,
// core_graph_certify.cpp the certificate by linking numbers.
#include "htloops/dls/core_graph.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/dls/core_graph_cgal.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/mesh/enclosed_volume.hpp"
#include "htloops/mesh/self_intersections.hpp"
#include "htloops/topology/surface_graph.hpp"
#include "htloops/util/timer.hpp"

namespace htloops::dls {
namespace detail {
namespace {

// One attempt with the given sample points (the surface vertices first); rep[i] is the
// surface vertex standing in for sample i in geodesic sizes.
CoreGraphs attempt(const ComponentMesh& cm, const SurfaceGraph& sg,
                   const LandmarkTable& landmarks, const Tree& tree, const SideOf& side_of,
                   const std::vector<Point>& samples, const std::vector<Index>& rep, bool strict,
                   CollapseOrder order, bool check_facets) {
  CoreGraphs out;
  out.genus = cm.genus;
  const Index n = static_cast<Index>(samples.size());
  auto t0 = Clock::now();

  // Delaunay triangulation of the surface vertices.
  std::vector<std::pair<KPoint, Index>> pts(n);
  for (Index v = 0; v < n; ++v)
    pts[v] = {KPoint(samples[v][0], samples[v][1], samples[v][2]), v};
  Delaunay dt(pts.begin(), pts.end());
  if (dt.dimension() < 3) {
    out.problem = "the surface vertices are coplanar";
    return out;
  }
  out.seconds["delaunay"] = seconds_since(t0);
  t0 = Clock::now();

  Voronoi vor;
  const DelaunayCells dc = number_cells(dt, vor);
  out.delaunay_tets = vor.finite_cells;
  locate_voronoi_vertices(dt, dc, side_of, vor, out);
  out.seconds["voronoi_sides"] = seconds_since(t0);
  t0 = Clock::now();

  const Box box = bounding_box(cm.points);
  Routing routing;
  routing.centre = box.centre();
  routing.rho = std::max(box.diagonal(), 1e-300);  // 2x the half diagonal
  const std::vector<Index> edge_of = voronoi_edges(dc, samples, tree, routing, vor);
  FacetPierceTest pierce(vor, routing, tree);
  voronoi_facets(dt, dc, edge_of, check_facets, pierce, vor, out);
  out.seconds["voronoi_complex"] = seconds_since(t0);
  t0 = Clock::now();

  collapse_keys(cm, sg, landmarks, rep, order, vor, out);
  out.seconds["medial_geodesic"] = seconds_since(t0);
  t0 = Clock::now();

  build_graph(vor, kInside, cm, sg, landmarks, rep, routing, out.inside);
  build_graph(vor, kOutside, cm, sg, landmarks, rep, routing, out.outside);
  out.seconds["collapse_and_knots"] = seconds_since(t0);
  t0 = Clock::now();

  std::ostringstream why;
  check_cycle_ranks(out, strict, why);
  if (why.str().empty()) certify_by_linking(out, why);
  out.seconds["certificate"] = seconds_since(t0);
  out.problem = why.str();
  return out;
}

}  // namespace
}  // namespace detail

void refuse_unembedded(const Surface& surface, Index component, const std::string& name) {
  const std::string cname = name + " (component " + std::to_string(component) + ")";
  const ComponentMesh mesh = extract_component(surface, component);
  wound_outward(mesh, cname);
  refuse_if_crossing(self_intersecting_pairs(mesh.points, mesh.triangles, 1), mesh.triangles,
                     mesh.global_vertex, cname);
}

CoreGraphs compute_core_graphs(const Surface& surface, Index component, int max_level,
                               bool strict, CollapseOrder order, int min_level,
                               bool pierce_test) {
  using namespace detail;
  const ComponentMesh cm = extract_component(surface, component);
  // The surface for point location and segment tests.
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vid(cm.points.size());
  for (Index v = 0; v < cm.num_vertices(); ++v)
    vid[v] = mesh.add_vertex(KPoint(cm.points[v][0], cm.points[v][1], cm.points[v][2]));
  for (const Triangle& t : cm.triangles)
    if (mesh.add_face(vid[t[0]], vid[t[1]], vid[t[2]]) == Mesh::null_face())
      throw Error(ErrorKind::Internal, "DLS: the surface is not a valid halfedge mesh");
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.build();
  const SideOf side_of(tree);
  const SurfaceGraph sg(cm);
  const auto tl = Clock::now();
  const LandmarkTable landmarks = farthest_point_landmarks(sg, 16);
  const double landmark_seconds = seconds_since(tl);
  CoreGraphs out;
  std::vector<std::string> tried;
  std::map<std::string, double> seconds;  // summed over the levels tried
  int adaptive_base = kAdaptiveBase;
  for (int level = min_level; level <= std::min(max_level, kAdaptiveLevel); ++level) {
    Index thin_triangles = 0;
    double thin_seconds = 0;
    std::vector<Point> samples;
    std::vector<Index> rep;
    if (level > min_level && level < kAdaptiveLevel && max_level >= kAdaptiveLevel &&
        uniform_sample_count(cm, level) > kUniformMaxSamples) {
      adaptive_base = level - 1;
      level = kAdaptiveLevel;
    }
    if (level < kAdaptiveLevel) {
      refine_samples(cm, level, samples, rep);
    } else {
      const auto tt = Clock::now();
      const std::vector<double> thickness = triangle_thickness(cm, tree);
      const double estimate = static_cast<double>(uniform_sample_count(cm, adaptive_base)) +
                              thin_sample_estimate(cm, thickness);
      if (estimate > kAdaptiveMaxSamples) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "the thin-wall level would need about %.3g samples, more than %.3g "
                      "(the surface is much thinner than its triangles)",
                      estimate, kAdaptiveMaxSamples);
        out.problem = text;
        tried.push_back(text);
        break;
      }
      adaptive_samples(cm, tree, thickness, adaptive_base, samples, rep, thin_triangles);
      thin_seconds = seconds_since(tt);
    }
    out = attempt(cm, sg, landmarks, tree, side_of, samples, rep, strict, order, pierce_test);
    out.component = component;
    out.sample_level = level;
    out.samples = static_cast<Index>(samples.size());
    out.thin_triangles = thin_triangles;
    if (level == kAdaptiveLevel) out.seconds["thin_samples"] = thin_seconds;
    for (const auto& [k, v] : out.seconds) seconds[k] += v;
    if (out.problem.empty()) break;
    tried.push_back("with " + std::to_string(samples.size()) + " samples: " + out.problem);
    // A complex that does not collapse to a graph even with its closed pockets punctured is
    // the paper's failure case (a side that does not retract to a graph, or a "house with two
    // rooms"): denser samples are not tried, the surface is refused.
    if (out.inside.facets_left > 0 || out.outside.facets_left > 0) break;
  }
  out.seconds = seconds;
  out.seconds["landmarks"] = landmark_seconds;
  if (!out.problem.empty()) {
    std::string all;
    for (size_t i = 0; i < tried.size(); ++i) all += (i ? "; " : "") + tried[i];
    out.problem = all;
  }
  return out;
}

}  // namespace htloops::dls
