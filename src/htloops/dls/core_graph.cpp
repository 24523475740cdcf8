#include "htloops/dls/core_graph.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <limits>
#include <queue>
#include <random>
#include <sstream>
#include <tuple>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/dls/cgal.hpp"
#include "htloops/dls/linking_number.hpp"
#include "htloops/topology/surface_graph.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/mesh/enclosed_volume.hpp"
#include "htloops/mesh/self_intersections.hpp"
#include "htloops/util/union_find.hpp"

namespace htloops::dls {
namespace {

using Vb = CGAL::Triangulation_vertex_base_with_info_3<Index, Kernel>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<Index, Kernel,
                                                     CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
using Mesh = CGAL::Surface_mesh<KPoint>;
using SideOf = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;
using Tree = SideOf::AABB_tree;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

constexpr int kInside = 0, kOutside = 1, kNone = 2;
const char* side_name(int s) { return s == kInside ? "inside" : "outside"; }

Point to_point(const KPoint& p) { return {p.x(), p.y(), p.z()}; }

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

// Bareiss fraction-free determinant; throws on overflow.
std::int64_t determinant(std::vector<std::vector<std::int64_t>> m) {
  const size_t n = m.size();
  if (n == 0) return 1;
  std::int64_t sign = 1, prev = 1;
  for (size_t k = 0; k + 1 < n; ++k) {
    if (m[k][k] == 0) {
      size_t p = k + 1;
      while (p < n && m[p][k] == 0) ++p;
      if (p == n) return 0;
      std::swap(m[p], m[k]);
      sign = -sign;
    }
    for (size_t i = k + 1; i < n; ++i)
      for (size_t j = k + 1; j < n; ++j) {
        std::int64_t a, b;
        if (__builtin_mul_overflow(m[i][j], m[k][k], &a) ||
            __builtin_mul_overflow(m[i][k], m[k][j], &b) || __builtin_sub_overflow(a, b, &a))
          throw Error(ErrorKind::Internal, "linking matrix determinant overflows 64 bits");
        m[i][j] = a / prev;
      }
    prev = m[k][k];
  }
  return sign * m[n - 1][n - 1];
}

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

// One side's complex seen from its edges: the facets around each Voronoi edge (CSR) and
// how many of them are still there (an edge with one left is free).
struct EdgeFacets {
  std::vector<Index> count;
  std::vector<Index> begin, facets;
};

EdgeFacets edge_facets(const Voronoi::Facets& F, Index ne) {
  const Index nf = static_cast<Index>(F.key.size());
  EdgeFacets ef;
  ef.count.assign(ne, 0);
  for (Index e : F.edges) ++ef.count[e];
  ef.begin.assign(ne + 1, 0);
  for (Index e = 0; e < ne; ++e) ef.begin[e + 1] = ef.begin[e] + ef.count[e];
  ef.facets.resize(ef.begin.back());
  std::vector<Index> fill(ef.begin.begin(), ef.begin.end() - 1);
  for (Index f = 0; f < nf; ++f)
    for (Index k = F.begin[f]; k < F.begin[f + 1]; ++k) ef.facets[fill[F.edges[k]]++] = f;
  return ef;
}

// The Voronoi edges of the side's complex (those with a facet), its vertex, edge and facet
// counts recorded in g.
std::vector<char> complex_closure(const Voronoi& vor, const EdgeFacets& ef, Index nf, CoreGraph& g) {
  const Index ne = static_cast<Index>(vor.edges.size());
  std::vector<char> in_closure(ne, 0), vertex_seen(vor.finite_cells + 1, 0);
  for (Index e = 0; e < ne; ++e)
    if (ef.count[e] > 0) {
      in_closure[e] = 1;
      ++g.complex_edges;
      for (Index v : {vor.edges[e].a, vor.edges[e].b})
        if (!vertex_seen[v]) {
          vertex_seen[v] = 1;
          ++g.complex_vertices;
        }
    }
  g.complex_facets = nf;
  return in_closure;
}

// When the collapse is stuck: the facets that close a 2-cycle among the live ones (zero
// columns of the Z/2 boundary reduction, pivot = largest edge id). Closed pockets (b2 > 0)
// cannot be part of a complex homotopy equivalent to a side (H2 of either side of a
// connected surface is 0): they are a sampling artefact, and removing these facets
// punctures them. Stuck facets without a pocket are a true obstruction.
std::vector<Index> pocket_closing_facets(const Voronoi::Facets& F,
                                         const std::vector<char>& facet_alive, Index ne) {
  const Index nf = static_cast<Index>(F.key.size());
  std::vector<std::vector<Index>> cols;
  std::vector<Index> pivot_col(ne, -1), closing_facets;
  for (Index f = 0; f < nf; ++f) {
    if (!facet_alive[f]) continue;
    std::vector<Index> col(F.edges.begin() + F.begin[f], F.edges.begin() + F.begin[f + 1]);
    std::sort(col.begin(), col.end());
    while (!col.empty() && pivot_col[col.back()] >= 0) {
      const std::vector<Index>& other = cols[pivot_col[col.back()]];
      std::vector<Index> sum;
      std::set_symmetric_difference(col.begin(), col.end(), other.begin(), other.end(),
                                    std::back_inserter(sum));
      col.swap(sum);
    }
    if (col.empty()) {
      closing_facets.push_back(f);
    } else {
      pivot_col[col.back()] = static_cast<Index>(cols.size());
      cols.push_back(std::move(col));
    }
  }
  return closing_facets;
}

// Collapses the side's facets through free edges, smallest (key, tie) first, puncturing
// closed pockets when stuck. Records g.facets_left (0 on success) and g.pockets_punctured;
// returns the edges removed with a facet.
std::vector<char> collapse_facets(const Voronoi::Facets& F, EdgeFacets& ef, CoreGraph& g) {
  const Index nf = static_cast<Index>(F.key.size());
  const Index ne = static_cast<Index>(ef.count.size());
  std::vector<Index>& count = ef.count;
  std::vector<char> facet_alive(nf, 1), edge_removed(ne, 0);
  using Item = std::tuple<double, double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  auto has_free = [&](Index f) {
    for (Index k = F.begin[f]; k < F.begin[f + 1]; ++k)
      if (count[F.edges[k]] == 1) return true;
    return false;
  };
  for (Index f = 0; f < nf; ++f)
    if (has_free(f)) heap.push({F.key[f], F.tie[f], f});
  Index left = nf;
  auto remove_facet = [&](Index f) {
    facet_alive[f] = 0;
    --left;
    for (Index k = F.begin[f]; k < F.begin[f + 1]; ++k) {
      const Index e = F.edges[k];
      if (--count[e] == 1)
        for (Index j = ef.begin[e]; j < ef.begin[e + 1]; ++j)
          if (facet_alive[ef.facets[j]])
            heap.push({F.key[ef.facets[j]], F.tie[ef.facets[j]], ef.facets[j]});
    }
  };
  for (;;) {
    while (!heap.empty()) {
      const Index f = std::get<2>(heap.top());
      heap.pop();
      if (!facet_alive[f]) continue;
      Index free_edge = -1;
      for (Index k = F.begin[f]; k < F.begin[f + 1]; ++k)
        if (count[F.edges[k]] == 1) {
          free_edge = F.edges[k];
          break;
        }
      if (free_edge < 0) continue;
      edge_removed[free_edge] = 1;
      remove_facet(f);
    }
    if (left == 0) break;
    const std::vector<Index> closing_facets = pocket_closing_facets(F, facet_alive, ne);
    if (closing_facets.empty()) break;
    g.pockets_punctured += static_cast<Index>(closing_facets.size());
    for (Index f : closing_facets) remove_facet(f);
  }
  g.facets_left = left;
  return edge_removed;
}

// Collapses free edges (degree-1 vertices) of what the facet collapse left until only
// cycles remain; returns the edges that remain.
std::vector<char> collapse_free_edges(const Voronoi& vor, const std::vector<char>& in_closure,
                                      const std::vector<char>& edge_removed) {
  const Index ne = static_cast<Index>(vor.edges.size());
  const Index nv = vor.finite_cells + 1;
  std::vector<Index> deg(nv, 0);
  std::vector<std::vector<Index>> inc(nv);
  std::vector<char> edge_alive(ne, 0);
  for (Index e = 0; e < ne; ++e)
    if (in_closure[e] && !edge_removed[e]) {
      edge_alive[e] = 1;
      ++deg[vor.edges[e].a];
      ++deg[vor.edges[e].b];
      inc[vor.edges[e].a].push_back(e);
      inc[vor.edges[e].b].push_back(e);
    }
  std::vector<Index> leaves;
  for (Index v = 0; v < nv; ++v)
    if (deg[v] == 1) leaves.push_back(v);
  while (!leaves.empty()) {
    const Index v = leaves.back();
    leaves.pop_back();
    if (deg[v] != 1) continue;
    for (Index e : inc[v])
      if (edge_alive[e]) {
        edge_alive[e] = 0;
        --deg[v];
        const Index w = vor.edges[e].a == v ? vor.edges[e].b : vor.edges[e].a;
        if (--deg[w] == 1) leaves.push_back(w);
        break;
      }
  }
  return edge_alive;
}

// The skeleton's link to the Voronoi diagram: the Voronoi edge of each skeleton edge, and
// the skeleton vertex at infinity (-1 if none).
struct SkeletonOrigin {
  std::vector<Index> vor_edge;
  Index infinity = -1;
};

// The skeleton (the edges left) with local vertex ids into g.points and g.edges; the
// vertex at infinity is placed at the routing's north pole.
SkeletonOrigin extract_skeleton(const Voronoi& vor, const std::vector<char>& edge_alive,
                                const Routing& routing, CoreGraph& g) {
  const Index ne = static_cast<Index>(vor.edges.size());
  std::vector<Index> local(vor.finite_cells + 1, -1);
  SkeletonOrigin origin;
  Index sv = 0;
  for (Index e = 0; e < ne; ++e)
    if (edge_alive[e]) {
      for (Index v : {vor.edges[e].a, vor.edges[e].b})
        if (local[v] < 0) {
          local[v] = sv++;
          g.points.push_back(v == vor.finite_cells ? routing.north() : vor.centre[v]);
        }
      g.edges.push_back({local[vor.edges[e].a], local[vor.edges[e].b]});
      origin.vor_edge.push_back(e);
    }
  g.skeleton_vertices = sv;
  g.skeleton_edges = static_cast<Index>(g.edges.size());
  origin.infinity = local[vor.finite_cells];
  return origin;
}

// Geodesic size of each skeleton edge: the geodesic circle through the three vertices of
// its dual Delaunay triangle, on the surface's edge graph.
// A* with the larger of the Euclidean distance (an edge path is never shorter than the
// straight segment) and the landmark bound as heuristic, both admissible and consistent.
void size_skeleton_edges(const Voronoi& vor, const SkeletonOrigin& origin, const ComponentMesh& cm,
                         const SurfaceGraph& sg, const LandmarkTable& landmarks,
                         const std::vector<Index>& rep, CoreGraph& g) {
  AStarSearch astar(sg);
  auto distance = [&](Index a, Index b) {
    const Point& pb = cm.points[b];
    const auto bound = [&](Index v) {
      return std::max(norm(sub(cm.points[v], pb)), landmarks.bound(v, b));
    };
    return astar.run(a, b, bound);
  };
  const Index se = g.skeleton_edges;
  g.edge_size.resize(se);
  for (Index k = 0; k < se; ++k) {
    const auto& ts = vor.edges[origin.vor_edge[k]].tri;
    const std::array<Index, 3> t = {rep[ts[0]], rep[ts[1]], rep[ts[2]]};
    g.edge_size[k] = distance(t[0], t[1]) + distance(t[1], t[2]) + distance(t[2], t[0]);
  }
}

// The graph structure of the skeleton: nodes of degree > 2 (one per plain cycle), chains
// between them, components and cycle rank.
void count_graph(CoreGraph& g) {
  const Index sv = g.skeleton_vertices, se = g.skeleton_edges;
  std::vector<Index> sdeg(sv, 0);
  for (const auto& e : g.edges) {
    ++sdeg[e[0]];
    ++sdeg[e[1]];
  }
  UnionFind uf(sv);
  for (const auto& e : g.edges) uf.unite(e[0], e[1]);
  std::vector<char> comp_has_node(sv, 0), comp_seen(sv, 0);
  for (Index v = 0; v < sv; ++v) {
    if (sdeg[v] > 2) {
      ++g.nodes;
      comp_has_node[uf.find(v)] = 1;
    }
    if (!comp_seen[uf.find(v)]) {
      comp_seen[uf.find(v)] = 1;
      ++g.graph_components;
    }
  }
  g.graph_edges = se - (sv - g.nodes);
  for (Index v = 0; v < sv; ++v)
    if (uf.find(v) == v && !comp_has_node[v]) {  // a plain cycle: one node, one edge
      ++g.nodes;
      ++g.graph_edges;
    }
  g.cycle_rank = static_cast<int>(se - sv + g.graph_components);
}

// A maximum spanning forest of the skeleton by geodesic size, rooted: each vertex's edge to
// its parent and its depth, and the edges left out (each closes one knot). On the skeleton
// this is the paper's maximum spanning tree of the graph with g(E) = min over the chain E:
// Kruskal meets a chain's smallest edge last, and that is the edge left out.
struct SpanningForest {
  std::vector<Index> parent_edge, depth, closing;
};

SpanningForest max_spanning_forest(const CoreGraph& g) {
  const Index sv = g.skeleton_vertices, se = g.skeleton_edges;
  std::vector<Index> order(se);
  for (Index k = 0; k < se; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](Index a, Index b) { return g.edge_size[a] > g.edge_size[b]; });
  UnionFind forest(sv);
  std::vector<std::vector<Index>> tree_inc(sv);
  SpanningForest out;
  for (Index k : order) {
    if (forest.unite(g.edges[k][0], g.edges[k][1])) {
      tree_inc[g.edges[k][0]].push_back(k);
      tree_inc[g.edges[k][1]].push_back(k);
    } else {
      out.closing.push_back(k);
    }
  }
  out.parent_edge.assign(sv, -1);
  out.depth.assign(sv, -1);
  for (Index r = 0; r < sv; ++r) {
    if (out.depth[r] >= 0) continue;
    out.depth[r] = 0;
    std::vector<Index> stack{r};
    while (!stack.empty()) {
      const Index v = stack.back();
      stack.pop_back();
      for (Index k : tree_inc[v]) {
        const Index w = g.edges[k][0] == v ? g.edges[k][1] : g.edges[k][0];
        if (out.depth[w] >= 0) continue;
        out.depth[w] = out.depth[v] + 1;
        out.parent_edge[w] = k;
        stack.push_back(w);
      }
    }
  }
  return out;
}

// The knot closed by skeleton edge c: its cycle in the forest as a polyline, with every
// pass through infinity routed over the routing sphere; its size and base triangle.
Knot knot_of(Index c, const SpanningForest& forest, const Voronoi& vor,
             const SkeletonOrigin& origin, const ComponentMesh& cm,
             const std::vector<Index>& rep, const Routing& routing, const CoreGraph& g) {
  auto other = [&](Index k, Index v) { return g.edges[k][0] == v ? g.edges[k][1] : g.edges[k][0]; };
  const std::vector<Index>& depth = forest.depth;
  const std::vector<Index>& parent_edge = forest.parent_edge;
  const Index inf_local = origin.infinity;
  // The cycle as (vertex, edge to the next vertex): u -> ... -> lca -> ... -> v -> u.
  Index u = g.edges[c][0], v = g.edges[c][1];
  std::vector<std::pair<Index, Index>> up, down;  // u side forwards, v side backwards
  Index x = u, y = v;
  while (x != y) {
    if (depth[x] >= depth[y]) {
      up.push_back({x, parent_edge[x]});
      x = other(parent_edge[x], x);
    } else {
      down.push_back({y, parent_edge[y]});
      y = other(parent_edge[y], y);
    }
  }
  std::vector<std::pair<Index, Index>> cycle = up;
  // From the lca down to v: vertex then the edge towards v.
  Index cur = x;
  for (auto it = down.rbegin(); it != down.rend(); ++it) {
    cycle.push_back({cur, it->second});
    cur = it->first;
  }
  cycle.push_back({cur, c});  // cur == v, closing edge back to u
  Knot knot;
  for (size_t i = 0; i < cycle.size(); ++i) {
    const auto [vx, ed] = cycle[i];
    const Index next = other(ed, vx);
    const VEdge& ve = vor.edges[origin.vor_edge[ed]];
    if (vx != inf_local) knot.polyline.push_back(g.points[vx]);
    if (next == inf_local) {
      knot.polyline.push_back(ve.exit);
      for (const Point& p : routing.route_from(ve.exit)) knot.polyline.push_back(p);
    } else if (vx == inf_local) {
      std::vector<Point> r = routing.route_from(ve.exit);
      r.pop_back();  // the common point is already there
      std::reverse(r.begin(), r.end());
      for (const Point& p : r) knot.polyline.push_back(p);
      knot.polyline.push_back(ve.exit);
    }
  }
  knot.size = g.edge_size[c];
  const auto& t = vor.edges[origin.vor_edge[c]].tri;
  for (int k = 0; k < 3; ++k) knot.base_triangle[k] = cm.global_vertex[rep[t[k]]];
  return knot;
}

// Collapses one side's complex and builds its core graph and knots.
void build_graph(const Voronoi& vor, int s, const ComponentMesh& cm, const SurfaceGraph& sg,
                 const LandmarkTable& landmarks, const std::vector<Index>& rep,
                 const Routing& routing, CoreGraph& g) {
  const auto& F = vor.facets[s];
  EdgeFacets ef = edge_facets(F, static_cast<Index>(vor.edges.size()));
  const std::vector<char> in_closure =
      complex_closure(vor, ef, static_cast<Index>(F.key.size()), g);
  const std::vector<char> edge_removed = collapse_facets(F, ef, g);
  if (g.facets_left > 0) return;
  const std::vector<char> edge_alive = collapse_free_edges(vor, in_closure, edge_removed);
  const SkeletonOrigin origin = extract_skeleton(vor, edge_alive, routing, g);
  size_skeleton_edges(vor, origin, cm, sg, landmarks, rep, g);
  count_graph(g);
  const SpanningForest forest = max_spanning_forest(g);
  for (Index c : forest.closing) g.knots.push_back(knot_of(c, forest, vor, origin, cm, rep, routing, g));
  // Smallest geodesic size first (the most significant handles and tunnels last).
  std::stable_sort(g.knots.begin(), g.knots.end(),
                   [](const Knot& a, const Knot& b) { return a.size < b.size; });
}

struct MgfStats {
  std::int64_t pairs = 0, settled = 0, capped = 0;
};

// How far past its lower bound (Euclidean or landmark) a facet's medial geodesic value is
// searched exactly.
constexpr double kMgfReach = 3.0;
// ... and within this many settled vertices per pair (a bounded cost per facet).
constexpr std::int64_t kMgfSettle = 256;

// The medial geodesic function of every facet of both complexes: the geodesic distance on
// the surface's edge graph between the surface vertices standing for its dual Delaunay
// edge's two samples. Pairs are deduplicated (a Delaunay edge has one facet, but at
// levels >= 1 many sample pairs share their surface vertices). Geodesic: one Dijkstra per
// source vertex, stopped when all its partners are settled; each pair is given to its
// endpoint with more partners, so that few sources cover all pairs. GeodesicAStar: one A*
// per pair with the Euclidean distance to the target as the lower bound.
MgfStats medial_geodesic_keys(const ComponentMesh& cm, const SurfaceGraph& sg,
                              const LandmarkTable& landmarks, const std::vector<Index>& rep,
                              CollapseOrder order, Voronoi::Facets (&facets)[2]) {
  MgfStats st;
  auto pair_key = [](Index u, Index v) {
    if (u > v) std::swap(u, v);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) |
           static_cast<std::uint32_t>(v);
  };
  std::vector<std::uint64_t> pairs;
  for (const auto& F : facets)
    for (const auto& e : F.ends)
      if (rep[e[0]] != rep[e[1]]) pairs.push_back(pair_key(rep[e[0]], rep[e[1]]));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  st.pairs = static_cast<std::int64_t>(pairs.size());
  std::vector<double> dist(pairs.size(), kInfinity);
  auto lo = [](std::uint64_t k) { return static_cast<Index>(k >> 32); };
  auto hi = [](std::uint64_t k) { return static_cast<Index>(k & 0xffffffffu); };
  if (order == CollapseOrder::Geodesic) {
    AStarSearch astar(sg);
    for (size_t i = 0; i < pairs.size(); ++i) {
      const Index a = lo(pairs[i]), b = hi(pairs[i]);
      const Point& pb = cm.points[b];
      const auto bound = [&](Index v) {
        return std::max(norm(sub(cm.points[v], pb)), landmarks.bound(v, b));
      };
      // Exact within kMgfReach x the pair's lower bound and kMgfSettle settled vertices;
      // beyond, the search's lower bound is the key. Such pairs (across a pot's interior,
      // say) lie deep in the medial axis and collapse last either way; searching them out
      // made the 1M-face Teapot take > 780 s.
      const double cap = kMgfReach * bound(a);
      double reached = cap;
      dist[i] = astar.run(a, b, bound, cap, &st.settled, kMgfSettle, &reached);
      if (!std::isfinite(dist[i])) {
        dist[i] = std::min(cap, reached);
        ++st.capped;
      }
    }
  } else if (order == CollapseOrder::GeodesicEuclideanAStar) {
    AStarSearch astar(sg);
    for (size_t i = 0; i < pairs.size(); ++i) {
      const Index a = lo(pairs[i]), b = hi(pairs[i]);
      const Point& pb = cm.points[b];
      dist[i] = astar.run(a, b, [&](Index v) { return norm(sub(cm.points[v], pb)); }, kInfinity,
                          &st.settled);
    }
  } else {
    const Index nv = cm.num_vertices();
    std::vector<Index> partners(nv, 0);
    for (std::uint64_t k : pairs) {
      ++partners[lo(k)];
      ++partners[hi(k)];
    }
    // source of each pair, then the pairs grouped by source (CSR)
    std::vector<Index> source(pairs.size()), begin(nv + 1, 0);
    for (size_t i = 0; i < pairs.size(); ++i) {
      const Index a = lo(pairs[i]), b = hi(pairs[i]);
      source[i] = partners[a] >= partners[b] ? a : b;
      ++begin[source[i] + 1];
    }
    for (Index v = 0; v < nv; ++v) begin[v + 1] += begin[v];
    std::vector<Index> slot(pairs.size()), fill(begin.begin(), begin.end() - 1);
    for (size_t i = 0; i < pairs.size(); ++i) slot[fill[source[i]]++] = static_cast<Index>(i);
    BoundedDijkstra dijkstra(sg);
    std::vector<Index> targets;
    std::vector<double> d;
    for (Index v = 0; v < nv; ++v) {
      if (begin[v] == begin[v + 1]) continue;
      targets.clear();
      for (Index k = begin[v]; k < begin[v + 1]; ++k) {
        const std::uint64_t p = pairs[slot[k]];
        targets.push_back(lo(p) == v ? hi(p) : lo(p));
      }
      d.resize(targets.size());
      st.settled += dijkstra.run(v, targets.data(), targets.size(), kInfinity, d.data());
      for (size_t k = 0; k < targets.size(); ++k) dist[slot[begin[v] + k]] = d[k];
    }
  }
  for (auto& F : facets)
    for (size_t f = 0; f < F.ends.size(); ++f) {
      const Index a = rep[F.ends[f][0]], b = rep[F.ends[f][1]];
      if (a == b) continue;
      const std::uint64_t k = pair_key(a, b);
      F.key[f] = dist[std::lower_bound(pairs.begin(), pairs.end(), k) - pairs.begin()];
    }
  return st;
}

// The Delaunay cells in iteration order (each cell's info() set to its index there) and
// the Voronoi vertex of each: the finite cells 0..finite_cells-1, the infinite ones the
// vertex at infinity (finite_cells).
struct DelaunayCells {
  std::vector<Delaunay::Cell_handle> cells;
  std::vector<Index> vertex;
};

DelaunayCells number_cells(const Delaunay& dt, Voronoi& vor) {
  DelaunayCells dc;
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    c->info() = static_cast<Index>(dc.cells.size());
    dc.cells.push_back(c);
  }
  dc.vertex.resize(dc.cells.size());
  for (size_t i = 0; i < dc.cells.size(); ++i)
    if (!dt.is_infinite(dc.cells[i])) dc.vertex[i] = vor.finite_cells++;
  for (size_t i = 0; i < dc.cells.size(); ++i)
    if (dt.is_infinite(dc.cells[i])) dc.vertex[i] = vor.finite_cells;
  return dc;
}

// The Voronoi vertices: circumcentres, and the side of the surface each lies on (the
// vertex at infinity is outside), counted in `out`.
void locate_voronoi_vertices(const Delaunay& dt, const DelaunayCells& dc, const SideOf& side_of,
                             Voronoi& vor, CoreGraphs& out) {
  const Index inf = vor.finite_cells;
  vor.centre.resize(inf);
  vor.side.assign(inf + 1, kNone);
  vor.side[inf] = kOutside;
  for (size_t i = 0; i < dc.cells.size(); ++i) {
    if (dc.vertex[i] == inf) continue;
    const KPoint c = dt.dual(dc.cells[i]);
    const Index v = dc.vertex[i];
    vor.centre[v] = to_point(c);
    if (!std::isfinite(c.x()) || !std::isfinite(c.y()) || !std::isfinite(c.z())) continue;
    const CGAL::Bounded_side b = side_of(c);
    vor.side[v] = b == CGAL::ON_BOUNDED_SIDE ? kInside : b == CGAL::ON_UNBOUNDED_SIDE ? kOutside : kNone;
    if (vor.side[v] == kInside) ++out.voronoi_inside;
    else if (vor.side[v] == kOutside) ++out.voronoi_outside;
    else ++out.voronoi_on_surface;
  }
}

// The side of a Voronoi edge e (e.a finite), the dual of facet fi of cell fc: an edge
// between two vertices of one side is on it if its segment misses the surface; a ray from
// an outside vertex is outside if it reaches the routing sphere (e.exit) without crossing it.
void classify_voronoi_edge(VEdge& e, Delaunay::Cell_handle fc, int fi, const Voronoi& vor,
                           const std::vector<Point>& samples, const Tree& tree,
                           const Routing& routing) {
  const Index inf = vor.finite_cells;
  for (int k = 0, m = 0; k < 4; ++k)
    if (k != fi) e.tri[m++] = fc->vertex(k)->info();
  const int s = vor.side[e.a];
  if (e.b != inf && s != kNone && vor.side[e.b] == s) {
    const KPoint p(vor.centre[e.a][0], vor.centre[e.a][1], vor.centre[e.a][2]);
    const KPoint q(vor.centre[e.b][0], vor.centre[e.b][1], vor.centre[e.b][2]);
    if (p == q || !tree.do_intersect(KSegment(p, q))) e.side = s;
  } else if (e.b == inf && s == kOutside) {
    // A ray, perpendicular to the hull facet, away from the cell.
    const Point& p0 = samples[e.tri[0]];
    const Point& p1 = samples[e.tri[1]];
    const Point& p2 = samples[e.tri[2]];
    const Point& pi = samples[fc->vertex(fi)->info()];
    double u[3], w[3], d[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = p1[k] - p0[k];
      w[k] = p2[k] - p0[k];
    }
    d[0] = u[1] * w[2] - u[2] * w[1];
    d[1] = u[2] * w[0] - u[0] * w[2];
    d[2] = u[0] * w[1] - u[1] * w[0];
    const double dot = d[0] * (pi[0] - p0[0]) + d[1] * (pi[1] - p0[1]) + d[2] * (pi[2] - p0[2]);
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (len > 0) {
      for (double& x : d) x = (dot > 0 ? -x : x) / len;
      e.exit = routing.exit_point(vor.centre[e.a], d);
      const KPoint p(vor.centre[e.a][0], vor.centre[e.a][1], vor.centre[e.a][2]);
      const KPoint q(e.exit[0], e.exit[1], e.exit[2]);
      if (!tree.do_intersect(KSegment(p, q))) e.side = kOutside;
    }
  }
}

// The Voronoi edges, one per Delaunay facet (between the Voronoi vertices of its two
// cells, the finite one first), with their sides. Returns the edge of facet i of cell c
// at 4 c + i.
std::vector<Index> voronoi_edges(const DelaunayCells& dc, const std::vector<Point>& samples,
                                 const Tree& tree, const Routing& routing, Voronoi& vor) {
  const Index inf = vor.finite_cells;
  std::vector<Index> edge_of(4 * dc.cells.size(), -1);
  for (size_t ci = 0; ci < dc.cells.size(); ++ci) {
    const auto c = dc.cells[ci];
    for (int i = 0; i < 4; ++i) {
      const auto nb = c->neighbor(i);
      if (static_cast<size_t>(nb->info()) < ci) continue;
      VEdge e;
      e.a = dc.vertex[ci];
      e.b = dc.vertex[nb->info()];
      Delaunay::Cell_handle fc = c;
      int fi = i;
      if (e.a == inf) {
        std::swap(e.a, e.b);
        fc = nb;
        fi = nb->index(c);
      }
      const Index id = static_cast<Index>(vor.edges.size());
      edge_of[4 * ci + i] = id;
      edge_of[4 * nb->info() + nb->index(c)] = id;
      if (e.a != inf) classify_voronoi_edge(e, fc, fi, vor, samples, tree, routing);
      vor.edges.push_back(e);
    }
  }
  return edge_of;
}

// Whether a Voronoi facet misses the surface (a thin tube or wall can pierce a facet
// without touching its edges; such a facet spans a hole of its side and would kill the
// cycle around it). The facet is tested as a fan of triangles over its Voronoi vertices; a
// facet through infinity is cut far out (beyond the routing sphere, where it misses the
// surface): its rays go out to distance T, with one more point on their bisector.
class FacetPierceTest {
 public:
  FacetPierceTest(const Voronoi& vor, const Routing& routing, const Tree& tree)
      : vor_(vor), tree_(tree) {
    double far_radius = routing.rho;
    for (Index v = 0; v < vor.finite_cells; ++v)
      if (vor.side[v] != kNone)
        far_radius = std::max(far_radius, norm(sub(vor.centre[v], routing.centre)));
    far_t_ = 4 * (routing.rho + far_radius);
  }

  // ring: the facet's Voronoi edges around it; ring_vertex[k]: the Voronoi vertex before
  // ring edge k.
  bool misses_surface(const std::vector<Index>& ring, const std::vector<Index>& ring_vertex) {
    const Index inf = vor_.finite_cells;
    const double far_t = far_t_;
    std::vector<Point>& polygon = polygon_;
    polygon.clear();
    const size_t m = ring.size();
    for (size_t k = 0; k < m; ++k) {
      const Index v = ring_vertex[k];
      if (v != inf) {
        polygon.push_back(vor_.centre[v]);
        continue;
      }
      // v is infinity: ring edge k-1 is the ray from a, ring edge k the ray to b.
      const VEdge& ra = vor_.edges[ring[(k + m - 1) % m]];
      const VEdge& rb = vor_.edges[ring[k]];
      if (ra.b != inf || rb.b != inf) return true;  // not a facet through infinity: keep as before
      const Point& a = vor_.centre[ra.a];
      const Point& b = vor_.centre[rb.a];
      Point da = sub(ra.exit, a), db = sub(rb.exit, b);
      const double la = norm(da), lb = norm(db);
      if (!(la > 0) || !(lb > 0)) return true;
      for (int i = 0; i < 3; ++i) {
        da[i] /= la;
        db[i] /= lb;
      }
      polygon.push_back({a[0] + far_t * da[0], a[1] + far_t * da[1], a[2] + far_t * da[2]});
      Point u = {da[0] + db[0], da[1] + db[1], da[2] + db[2]};
      const double lu = norm(u);
      if (lu > 1e-6) {
        polygon.push_back({(a[0] + b[0]) / 2 + far_t * u[0] / lu, (a[1] + b[1]) / 2 + far_t * u[1] / lu,
                           (a[2] + b[2]) / 2 + far_t * u[2] / lu});
      }
      polygon.push_back({b[0] + far_t * db[0], b[1] + far_t * db[1], b[2] + far_t * db[2]});
    }
    auto kp = [](const Point& p) { return KPoint(p[0], p[1], p[2]); };
    const KPoint p0 = kp(polygon[0]);
    for (size_t i = 1; i + 1 < polygon.size(); ++i) {
      const KPoint p1 = kp(polygon[i]), p2 = kp(polygon[i + 1]);
      if (CGAL::collinear(p0, p1, p2)) continue;  // its points are on the other triangles' sides
      if (tree_.do_intersect(KTriangle(p0, p1, p2))) return false;
    }
    return true;
  }

 private:
  const Voronoi& vor_;
  const Tree& tree_;
  double far_t_ = 0;
  std::vector<Point> polygon_;  // reused from facet to facet
};

// The finite Delaunay edges, each as (its incident cell of smallest index, i < j), in
// cell order. Not CGAL's finite_edges iterator: it reports an edge at its incident cell of
// smallest *address* (the cells have no time stamps, so handles compare by pointer), and
// the cells' addresses follow the heap layout (ASLR, malloc tunables, earlier
// allocations). The facets' numbering and their rings' start and direction then did too,
// and the collapse breaks ties of (key, tie) by facet number and takes a facet's first
// free edge: the same input gave different core graphs and loops from run to run.
std::vector<Delaunay::Edge> finite_edges_in_cell_order(const Delaunay& dt,
                                                       const DelaunayCells& dc) {
  std::vector<Delaunay::Edge> finite_edges;
  for (size_t ci = 0; ci < dc.cells.size(); ++ci) {
    const Delaunay::Cell_handle c = dc.cells[ci];
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 4; ++j) {
        if (dt.is_infinite(c->vertex(i)) || dt.is_infinite(c->vertex(j))) continue;
        auto circ = dt.incident_cells(c, i, j);
        const auto done = circ;
        bool smallest = true;
        do {
          if (static_cast<size_t>(circ->info()) < ci) {
            smallest = false;
            break;
          }
        } while (++circ != done);
        if (smallest) finite_edges.emplace_back(c, i, j);
      }
  }
  return finite_edges;
}

// The Voronoi facets (duals of finite Delaunay edges) of each side: those all of whose
// edges are on the side (and, with check_facets, that the surface misses), with their
// rings of edges, Euclidean ties and dual samples; the pierced ones counted in `out`.
void voronoi_facets(const Delaunay& dt, const DelaunayCells& dc, const std::vector<Index>& edge_of,
                    bool check_facets, FacetPierceTest& pierce, Voronoi& vor, CoreGraphs& out) {
  const Index inf = vor.finite_cells;
  std::vector<Index> ring_vertex;
  for (const Delaunay::Edge& de : finite_edges_in_cell_order(dt, dc)) {
    std::vector<Index> ring;
    ring_vertex.clear();
    int s = -1;
    bool ok = true;
    auto circ = dt.incident_cells(de), done = circ;
    do {
      const Delaunay::Cell_handle c = circ;
      ++circ;
      const Delaunay::Cell_handle c_next = circ;
      const Index e = edge_of[4 * static_cast<size_t>(c->info()) + static_cast<size_t>(c->index(c_next))];
      const VEdge& ve = vor.edges[e];
      if (ve.a == inf && ve.b == inf) continue;  // the two infinite cells of a hull edge
      if (ve.side == kNone || (s >= 0 && ve.side != s)) {
        ok = false;
        break;
      }
      s = ve.side;
      ring.push_back(e);
      ring_vertex.push_back(dc.vertex[static_cast<size_t>(c->info())]);
    } while (circ != done);
    if (!ok || s < 0 || ring.size() < 2) continue;
    if (check_facets && !pierce.misses_surface(ring, ring_vertex)) {
      ++(s == kInside ? out.inside : out.outside).facets_pierced;
      continue;
    }
    auto& F = vor.facets[s];
    F.edges.insert(F.edges.end(), ring.begin(), ring.end());
    F.begin.push_back(static_cast<Index>(F.edges.size()));
    const auto vp = de.first->vertex(de.second), vq = de.first->vertex(de.third);
    F.tie.push_back(std::sqrt(CGAL::to_double(CGAL::squared_distance(vp->point(), vq->point()))));
    F.ends.push_back({vp->info(), vq->info()});
  }
}

// Collapse keys: the medial geodesic function of each facet, or the Euclidean length.
void collapse_keys(const ComponentMesh& cm, const SurfaceGraph& sg, const LandmarkTable& landmarks,
                   const std::vector<Index>& rep, CollapseOrder order, Voronoi& vor,
                   CoreGraphs& out) {
  for (int s : {kInside, kOutside}) {
    auto& F = vor.facets[s];
    if (order == CollapseOrder::Euclidean) F.key = F.tie;
    else F.key.assign(F.tie.size(), 0.0);
  }
  if (order != CollapseOrder::Euclidean) {
    const MgfStats st = medial_geodesic_keys(cm, sg, landmarks, rep, order, vor.facets);
    out.mgf_pairs = st.pairs;
    out.mgf_settled = st.settled;
    out.mgf_capped = st.capped;
  }
}

// Why the core graphs cannot stand for the sides (nothing if they can): a complex that
// does not collapse to a graph, or a cycle rank below the genus (strict: other than it).
void check_cycle_ranks(const CoreGraphs& out, bool strict, std::ostringstream& why) {
  for (int s : {kInside, kOutside}) {
    const CoreGraph& g = s == kInside ? out.inside : out.outside;
    const bool bad = g.facets_left > 0 || g.cycle_rank < out.genus ||
                     (strict && g.cycle_rank != out.genus);
    if (bad && !why.str().empty()) why << "; ";
    if (g.facets_left > 0)
      why << "the " << side_name(s) << " Voronoi 2-complex does not collapse to a graph ("
          << g.facets_left << " of " << g.complex_facets
          << " facets left, and no closed pocket to puncture): the surface is not "
             "graph-retractable";
    else if (g.cycle_rank < out.genus || (strict && g.cycle_rank != out.genus))
      why << "the " << side_name(s) << " core graph has cycle rank " << g.cycle_rank
          << ", not the genus " << out.genus;
  }
}

// Up to g of the vectors vec(count - 1), ..., vec(0), from the last down, each kept if it
// raises the rank mod a prime; the indices kept, in increasing order.
template <class Vec>
std::vector<size_t> independent_from_last(size_t count, int g, Vec&& vec) {
  constexpr std::int64_t p = 2147483647;
  std::vector<std::vector<std::int64_t>> basis;  // echelon rows mod p
  std::vector<size_t> pivots, kept;
  for (size_t k = count; k-- > 0 && kept.size() < static_cast<size_t>(g);) {
    std::vector<std::int64_t> v = vec(k);
    for (auto& x : v) x = ((x % p) + p) % p;
    for (size_t b = 0; b < basis.size(); ++b) {
      const std::int64_t f = v[pivots[b]];
      if (f == 0) continue;
      for (size_t c = 0; c < v.size(); ++c) v[c] = ((v[c] - f * basis[b][c]) % p + p) % p;
    }
    size_t piv = 0;
    while (piv < v.size() && v[piv] == 0) ++piv;
    if (piv == v.size()) continue;
    // normalise the pivot to 1: multiply by its inverse (Fermat)
    std::int64_t inv = 1, base = v[piv], e = p - 2;
    while (e > 0) {
      if (e & 1) inv = inv * base % p;
      base = base * base % p;
      e >>= 1;
    }
    for (auto& x : v) x = x * inv % p;
    basis.push_back(v);
    pivots.push_back(piv);
    kept.push_back(k);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

// The linking matrix of all inside knots with all outside knots. Knots are tried from
// the largest geodesic size down: a row (column) is kept if it raises the rank (mod a
// prime); the kept g x g minor must then have determinant +-1 exactly. On success the
// sides keep the g knots chosen; otherwise `why` says what failed.
void certify_by_linking(CoreGraphs& out, std::ostringstream& why) {
  const int g = out.genus;
  const size_t ri = out.inside.knots.size(), ro = out.outside.knots.size();
  std::vector<std::vector<Point>> pi, po;
  for (const Knot& k : out.inside.knots) pi.push_back(k.polyline);
  for (const Knot& k : out.outside.knots) po.push_back(k.polyline);
  const std::vector<std::vector<std::int64_t>> L = linking_matrix(pi, po);
  // knots are sorted by increasing size, so index order is size order
  const std::vector<size_t> rows = independent_from_last(ri, g, [&](size_t i) { return L[i]; });
  const std::vector<size_t> cols = independent_from_last(ro, g, [&](size_t j) {
    std::vector<std::int64_t> c;
    for (size_t i : rows) c.push_back(L[i][j]);
    return c;
  });
  if (rows.size() != static_cast<size_t>(g) || cols.size() != static_cast<size_t>(g)) {
    why << "the core-graph knots do not link with rank " << g << " (rank " << rows.size()
        << " of " << ri << " inside and " << ro << " outside knots)";
    return;
  }
  out.knot_linking.assign(g, std::vector<std::int64_t>(g, 0));
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) out.knot_linking[i][j] = L[rows[i]][cols[j]];
  out.knot_linking_determinant = determinant(out.knot_linking);
  if (std::llabs(out.knot_linking_determinant) != 1) {
    why << "the core-graph knots are not bases of H1(I) and H1(O): their linking matrix "
           "has determinant "
        << out.knot_linking_determinant << ", not +-1";
    return;
  }
  std::vector<Knot> ki, ko;
  for (size_t i : rows) ki.push_back(out.inside.knots[i]);
  for (size_t j : cols) ko.push_back(out.outside.knots[j]);
  out.inside.knots = std::move(ki);
  out.outside.knots = std::move(ko);
}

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
  out.seconds["delaunay"] = since(t0);
  t0 = Clock::now();

  Voronoi vor;
  const DelaunayCells dc = number_cells(dt, vor);
  out.delaunay_tets = vor.finite_cells;
  locate_voronoi_vertices(dt, dc, side_of, vor, out);
  out.seconds["voronoi_sides"] = since(t0);
  t0 = Clock::now();

  const Box box = bounding_box(cm.points);
  Routing routing;
  routing.centre = box.centre();
  routing.rho = std::max(box.diagonal(), 1e-300);  // 2x the half diagonal
  const std::vector<Index> edge_of = voronoi_edges(dc, samples, tree, routing, vor);
  FacetPierceTest pierce(vor, routing, tree);
  voronoi_facets(dt, dc, edge_of, check_facets, pierce, vor, out);
  out.seconds["voronoi_complex"] = since(t0);
  t0 = Clock::now();

  collapse_keys(cm, sg, landmarks, rep, order, vor, out);
  out.seconds["medial_geodesic"] = since(t0);
  t0 = Clock::now();

  build_graph(vor, kInside, cm, sg, landmarks, rep, routing, out.inside);
  build_graph(vor, kOutside, cm, sg, landmarks, rep, routing, out.outside);
  out.seconds["collapse_and_knots"] = since(t0);
  t0 = Clock::now();

  std::ostringstream why;
  check_cycle_ranks(out, strict, why);
  if (why.str().empty()) certify_by_linking(out, why);
  out.seconds["certificate"] = since(t0);
  out.problem = why.str();
  return out;
}

// The surface vertices, then for level L >= 1 the points of barycentric coordinates
// (i, j, k) / 2^L on every triangle (each edge's and each triangle's interior points once).
void refine_samples(const ComponentMesh& cm, int level, std::vector<Point>& samples,
                    std::vector<Index>& rep) {
  samples = cm.points;
  rep.resize(samples.size());
  for (Index v = 0; v < cm.num_vertices(); ++v) rep[v] = v;
  if (level == 0) return;
  const int m = 1 << level;
  auto lerp = [](const Point& a, const Point& b, const Point& c, double wa, double wb, double wc) {
    return Point{wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1],
                 wa * a[2] + wb * b[2] + wc * c[2]};
  };
  for (const Edge& e : cm.edges)
    for (int i = 1; i < m; ++i) {
      const double w = static_cast<double>(i) / m;
      samples.push_back(lerp(cm.points[e[0]], cm.points[e[1]], cm.points[e[0]], 1 - w, w, 0));
      rep.push_back(2 * i <= m ? e[0] : e[1]);
    }
  for (const Triangle& t : cm.triangles)
    for (int i = 1; i < m; ++i)
      for (int j = 1; i + j < m; ++j) {
        const int k = m - i - j;
        samples.push_back(lerp(cm.points[t[0]], cm.points[t[1]], cm.points[t[2]],
                               static_cast<double>(i) / m, static_cast<double>(j) / m,
                               static_cast<double>(k) / m));
        rep.push_back(i >= j && i >= k ? t[0] : j >= k ? t[1] : t[2]);
      }
}

// Local thickness of the solid and of the space around it at each triangle: the distance
// along the normal, both ways, to the first other triangle hit, from the centroid and from
// the points halfway between it and each corner (the smallest of these; infinity if every
// ray escapes). The sampling theorems the paper relies on need samples dense relative to
// the local feature size, which is at most half this thickness.
std::vector<double> triangle_thickness(const ComponentMesh& cm, const Tree& tree) {
  std::vector<double> out(cm.triangles.size(), kInfinity);
  using Ray = Kernel::Ray_3;
  using Face = Mesh::Face_index;
  for (size_t t = 0; t < cm.triangles.size(); ++t) {
    const Point& a = cm.points[cm.triangles[t][0]];
    const Point& b = cm.points[cm.triangles[t][1]];
    const Point& c = cm.points[cm.triangles[t][2]];
    const Point n = triangle_normal(a, b, c);
    if (!(norm(n) > 0)) continue;
    const Point g = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    const Face self(static_cast<Mesh::size_type>(t));
    const auto skip = [&](Face f) { return f == self; };
    for (const Point* corner : {&g, &a, &b, &c}) {
      const Point o = {(g[0] + (*corner)[0]) / 2, (g[1] + (*corner)[1]) / 2, (g[2] + (*corner)[2]) / 2};
      const KPoint ko(o[0], o[1], o[2]);
      for (double sgn : {1.0, -1.0}) {
        const Ray ray(ko, Kernel::Vector_3(sgn * n[0], sgn * n[1], sgn * n[2]));
        const auto hit = tree.first_intersection(ray, skip);
        if (!hit) continue;
        if (const KPoint* p = boost::get<KPoint>(&hit->first))
          out[t] = std::min(out[t], norm(sub(to_point(*p), o)));
        else if (const KSegment* sgm = boost::get<KSegment>(&hit->first))
          out[t] = std::min(out[t], norm(sub(to_point(sgm->source()), o)));
      }
    }
  }
  return out;
}

// Sample level kAdaptiveLevel: the uniform level kAdaptiveBase plus, on every triangle
// whose longest edge exceeds kThinSpacing x its thickness, its bisection down to that
// spacing and the mirror points of those samples across the thin wall or gap.
constexpr int kAdaptiveLevel = 3;
constexpr int kAdaptiveBase = 2;
constexpr double kThinSpacing = 4.0;
// A uniform level past this many samples is not tried: the thin-wall level goes next,
// on the last uniform level tried (cheese: 8893 vertices, level 2 has 142k samples and
// the thin-wall level on it certifies; cheese_subdiv2, the same shape with 142k
// vertices, would reach 2.3M samples at level 2, and its level 0 has cheese's density).
constexpr Index kUniformMaxSamples = 200000;

// The number of samples of uniform level L: the vertices, 2^L - 1 points per edge and the
// interior points of each triangle's grid (refine_samples).
std::int64_t uniform_sample_count(const ComponentMesh& cm, int level) {
  const std::int64_t m = std::int64_t{1} << level;
  return cm.num_vertices() + cm.num_edges() * (m - 1) +
         static_cast<std::int64_t>(cm.triangles.size()) * ((m - 1) * (m - 2) / 2);
}

// The thin-wall level is not tried past about this many samples (its base level and the
// bisection points; cheese_subdiv2 certifies with 1056559 in 2.7 GB): a surface far
// thinner than its triangles (a torus flattened to 1e-12 of its size) would need 10^24
// samples, and took all memory before this bound.
constexpr double kAdaptiveMaxSamples = 2.5e6;

// About how many points adaptive_samples' bisection adds: 2 area / spacing^2 on each
// thin triangle (the mirror points not counted).
double thin_sample_estimate(const ComponentMesh& cm, const std::vector<double>& thickness) {
  double total = 0;
  for (size_t t = 0; t < cm.triangles.size(); ++t) {
    if (!std::isfinite(thickness[t])) continue;
    const double s = kThinSpacing * thickness[t];
    const Triangle& tr = cm.triangles[t];
    const Point& a = cm.points[tr[0]];
    const Point& b = cm.points[tr[1]];
    const Point& c = cm.points[tr[2]];
    const double area = triangle_area(a, b, c);
    total += s > 0 ? 2 * area / (s * s) : std::numeric_limits<double>::infinity();
  }
  return total;
}

// Adaptive samples: the uniform level `base` everywhere, and where the surface is thin
// next to a triangle (spacing > kThinSpacing x its thickness) the vertices of its longest-
// edge bisection down to edges of at most that length (about 2 area / spacing^2 points,
// also on slivers). Midpoints are computed from the edge's ends in a fixed order, so a
// shared edge bisected from both sides gives the same points; duplicates are dropped.
void adaptive_samples(const ComponentMesh& cm, const Tree& tree, const std::vector<double>& thickness, int base,
                      std::vector<Point>& samples, std::vector<Index>& rep,
                      Index& refined) {
  std::vector<Point> verts;  // the bisection's vertices of one triangle
  refine_samples(cm, base, samples, rep);
  refined = 0;
  std::map<Point, Index> seen;
  for (size_t i = 0; i < samples.size(); ++i) seen.emplace(samples[i], static_cast<Index>(i));
  auto d2 = [](const Point& p, const Point& q) {
    const Point d = sub(p, q);
    return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  };
  // The corner of an input triangle nearest to a new sample stands for it in geodesic sizes.
  auto nearest_corner = [&](const Triangle& t, const Point& x) {
    Index nearest = t[0];
    for (Index v : t)
      if (d2(cm.points[v], x) < d2(cm.points[nearest], x)) nearest = v;
    return nearest;
  };
  struct Tri {
    Point p[3];
  };
  std::vector<Tri> stack;
  std::mt19937_64 jitter(0x7417);
  std::uniform_real_distribution<double> unit01(0.0, 1.0);
  for (size_t t = 0; t < cm.triangles.size(); ++t) {
    if (!std::isfinite(thickness[t])) continue;
    const double s = kThinSpacing * thickness[t];
    const Triangle& tr = cm.triangles[t];
    const Point& a = cm.points[tr[0]];
    const Point& b = cm.points[tr[1]];
    const Point& c = cm.points[tr[2]];
    if (std::max({d2(a, b), d2(b, c), d2(c, a)}) <= s * s) continue;
    ++refined;
    verts.assign({a, b, c});
    stack.assign(1, Tri{{a, b, c}});
    while (!stack.empty()) {
      const Tri x = stack.back();
      stack.pop_back();
      int k = 0;  // the longest edge: p[k] p[k+1]
      double best = -1;
      for (int i = 0; i < 3; ++i)
        if (const double l = d2(x.p[i], x.p[(i + 1) % 3]); l > best) {
          best = l;
          k = i;
        }
      if (best <= s * s) continue;
      const Point& p = x.p[k];
      const Point& q = x.p[(k + 1) % 3];
      const Point& r = x.p[(k + 2) % 3];
      const Point& lo = p < q ? p : q;
      const Point& hi = p < q ? q : p;
      const Point m = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
      verts.push_back(m);
      if (seen.emplace(m, static_cast<Index>(samples.size())).second) {
        samples.push_back(m);
        rep.push_back(nearest_corner(tr, m));
      }
      stack.push_back(Tri{{p, m, r}});
      stack.push_back(Tri{{m, q, r}});
    }
    // Mirror points: each vertex, moved 1% towards the centroid (strictly inside the
    // triangle), projected along the normal both ways onto the first other triangle within
    // the spacing: samples facing each other across a thin wall or gap, so that the
    // Delaunay tets spanning it have their circumcentres in it.
    const Point u = sub(b, a);
    const Point n = triangle_normal(a, b, c);
    const Point g = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    const Mesh::Face_index self(static_cast<Mesh::size_type>(t));
    const auto skip = [&](Mesh::Face_index f) { return f == self; };
    // The rays lean by a pseudo-random tangent of 0.25 (deterministic): with rays exactly
    // along the normal, two mirror pairs of one triangle are four coplanar (cocircular)
    // points, and the flat Delaunay tets on them have circumcentres far away.
    const double nl = norm(n), ul = norm(u);
    const Point e1 = {u[0] / ul, u[1] / ul, u[2] / ul};
    const Point ne1 = cross(n, e1);
    const Point e2 = {ne1[0] / nl, ne1[1] / nl, ne1[2] / nl};
    for (const Point& v : verts) {
      const Point o = {0.99 * v[0] + 0.01 * g[0], 0.99 * v[1] + 0.01 * g[1], 0.99 * v[2] + 0.01 * g[2]};
      for (double sgn : {1.0, -1.0}) {
        const double th = 2 * std::acos(-1.0) * unit01(jitter);
        double dir[3];
        for (int k = 0; k < 3; ++k)
          dir[k] = sgn * n[k] / nl + 0.25 * (std::cos(th) * e1[k] + std::sin(th) * e2[k]);
        const Kernel::Ray_3 ray(KPoint(o[0], o[1], o[2]), Kernel::Vector_3(dir[0], dir[1], dir[2]));
        const auto hit = tree.first_intersection(ray, skip);
        if (!hit) continue;
        const KPoint* hp = boost::get<KPoint>(&hit->first);
        if (!hp) continue;
        const Point h = to_point(*hp);
        if (d2(h, o) > s * s) continue;
        if (!seen.emplace(h, static_cast<Index>(samples.size())).second) continue;
        samples.push_back(h);
        rep.push_back(nearest_corner(cm.triangles[static_cast<size_t>(hit->second)], h));
      }
    }
  }
}

}  // namespace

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
  const double landmark_seconds = since(tl);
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
      thin_seconds = since(tt);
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
