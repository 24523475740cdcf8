// Internal to the DLS engine's core graphs (dls/core_graph.hpp), not installed: the Voronoi
// complex every stage shares (sides, Voronoi edges and facets, the routing of rays to one
// point beyond the surface) and the stages that need no CGAL: the collapse of each side's
// complex to its core graph and knots (core_graph_collapse.cpp) and their certification
// by linking numbers (core_graph_certify.cpp). The CGAL side is core_graph_cgal.hpp.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/dls/collapse_order.hpp"
#include "htloops/dls/core_graph.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/topology/surface_graph.hpp"

namespace htloops::dls::detail {

constexpr int kInside = 0, kOutside = 1, kNone = 2;
inline const char* side_name(int s) { return s == kInside ? "inside" : "outside"; }

// A Voronoi edge: dual of a Delaunay facet (the triangle `tri`), between the Voronoi
// vertices of two cells; b == infinity for a ray (dual of a hull facet).
struct VEdge {
  Index a = 0, b = 0;
  std::array<Index, 3> tri{};  // local surface vertex ids
  int side = kNone;
  Point exit{};                // rays: where the ray leaves the routing sphere
};

// Rays are routed to one point beyond the bounding box: along the ray to the sphere of
// radius r (>= 2x the box's half diagonal) around the box centre, then on that sphere to
// its north pole, then down the axis to the common point. Everything after the exit point
// is farther from the centre than 0.98 r, so it misses the surface.
struct Routing {
  Point centre{};
  double rho = 1;  // the sphere of the common point
  Point north() const { return {centre[0], centre[1], centre[2] + rho}; }

  // Points after `exit` (radius r) up to and including the common point.
  std::vector<Point> route_from(const Point& exit) const {
    std::vector<Point> out;
    double u[3], r = 0;
    for (int k = 0; k < 3; ++k) {
      u[k] = exit[k] - centre[k];
      r += u[k] * u[k];
    }
    r = std::sqrt(r);
    for (double& x : u) x /= r;
    const double n[3] = {0, 0, 1};
    const double c = std::clamp(u[2], -1.0, 1.0);
    double w[3] = {n[0] - c * u[0], n[1] - c * u[1], n[2] - c * u[2]};
    double wl = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (wl < 1e-9) {  // at a pole: any direction perpendicular to u
      w[0] = 1;
      w[1] = w[2] = 0;
      wl = 1;
    }
    for (double& x : w) x /= wl;
    const double theta = std::acos(c);
    const double pi = std::acos(-1.0);
    const int steps = std::max(1, static_cast<int>(std::ceil(theta / (pi / 9))));  // <= 20 deg
    if (theta > 1e-12)
      for (int s = 1; s <= steps; ++s) {
        const double phi = theta * s / steps;
        Point p;
        for (int k = 0; k < 3; ++k) p[k] = centre[k] + r * (std::cos(phi) * u[k] + std::sin(phi) * w[k]);
        out.push_back(p);
      }
    out.push_back({centre[0], centre[1], centre[2] + r});
    out.push_back(north());
    return out;
  }

  // The exit point of the ray from p in direction d (unit).
  Point exit_point(const Point& p, const double d[3]) const {
    double wv[3], wd = 0, ww = 0;
    for (int k = 0; k < 3; ++k) {
      wv[k] = p[k] - centre[k];
      wd += wv[k] * d[k];
      ww += wv[k] * wv[k];
    }
    const double r = std::max(rho, 2 * std::sqrt(ww));
    const double t = -wd + std::sqrt(wd * wd + r * r - ww);
    return {p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2]};
  }
};

struct Voronoi {
  Index finite_cells = 0;  // Voronoi vertex ids 0..finite_cells-1; infinity = finite_cells
  std::vector<Point> centre;  // circumcentres
  std::vector<int> side;      // per Voronoi vertex (infinity: outside)
  std::vector<VEdge> edges;
  // Facets (duals of finite Delaunay edges) on a side: their edges (CSR) and collapse key.
  // key: the medial geodesic function (or the Euclidean length) of the dual Delaunay
  // edge; tie: its Euclidean length (breaks ties of the geodesic key, e.g. two samples
  // standing for one surface vertex at levels >= 1).
  struct Facets {
    std::vector<Index> begin{0}, edges;
    std::vector<double> key, tie;
    std::vector<std::array<Index, 2>> ends;  // the dual Delaunay edge's samples
  } facets[2];
};

// Collapses one side's complex and builds its core graph and knots (core_graph_collapse.cpp).
void build_graph(const Voronoi& vor, int s, const ComponentMesh& cm, const SurfaceGraph& sg,
                 const LandmarkTable& landmarks, const std::vector<Index>& rep,
                 const Routing& routing, CoreGraph& g);

// Collapse keys: the medial geodesic function of each facet, or the Euclidean length.
void collapse_keys(const ComponentMesh& cm, const SurfaceGraph& sg, const LandmarkTable& landmarks,
                   const std::vector<Index>& rep, CollapseOrder order, Voronoi& vor,
                   CoreGraphs& out);

// Why the core graphs cannot stand for the sides (nothing if they can): a complex that
// does not collapse to a graph, or a cycle rank below the genus (strict: other than it).
void check_cycle_ranks(const CoreGraphs& out, bool strict, std::ostringstream& why);

// The linking matrix of all inside knots with all outside knots. Knots are tried from
// the largest geodesic size down: a row (column) is kept if it raises the rank (mod a
// prime); the kept g x g minor must then have determinant +-1 exactly. On success the
// sides keep the g knots chosen; otherwise `why` says what failed.
void certify_by_linking(CoreGraphs& out, std::ostringstream& why);

}  // namespace htloops::dls::detail
