// The collapse of each side's Voronoi 2-complex to its core graph, and its knots (sections
// 5 and 8.1 of the DLS paper): the collapse keys (the medial geodesic function of each
// facet, or its length), facets collapsed through free edges smallest first (closed
// pockets punctured), free edges collapsed to a skeleton, the geodesic size of its edges,
// the graph's counts, a maximum spanning forest and one knot per edge left out. Separate
// from the Voronoi complex's construction (core_graph_voronoi.cpp): it works on the
// complex alone, without CGAL.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <queue>
#include <tuple>
#include <vector>

#include "htloops/core/vec.hpp"
#include "htloops/dls/core_graph_internal.hpp"
#include "htloops/util/union_find.hpp"
#include "htloops/topology/z2.hpp"

namespace htloops::dls::detail {
namespace {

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
  Z2Echelon boundaries(ne);
  std::vector<Index> closing_facets;
  for (Index f = 0; f < nf; ++f) {
    if (!facet_alive[f]) continue;
    Z2Vec col(F.edges.begin() + F.begin[f], F.edges.begin() + F.begin[f + 1]);
    std::sort(col.begin(), col.end());
    if (!boundaries.add(std::move(col))) closing_facets.push_back(f);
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
}  // namespace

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

namespace {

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

}  // namespace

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

}  // namespace htloops::dls::detail
