#include "htloops/dls/generate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "htloops/core/errors.hpp"
#include "htloops/dls/core_graph.hpp"
#include "htloops/dls/linking_number.hpp"
#include "htloops/topology/surface_graph.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/util/union_find.hpp"
#include "htloops/util/timer.hpp"

namespace htloops::dls {
namespace {

using Walk = std::vector<Index>;  // closed walk of local vertex ids, starting at the base point

// Removes out-and-back spurs (x y x -> x), cyclically: same homotopy class.
Walk without_spurs(const Walk& w) {
  Walk s;
  for (Index v : w) {
    if (s.size() >= 2 && s[s.size() - 2] == v) {
      s.pop_back();
      continue;
    }
    if (!s.empty() && s.back() == v) continue;
    s.push_back(v);
  }
  // cyclic spurs at the seam
  size_t b = 0;
  while (s.size() - b >= 3 && s[b + 1] == s.back()) {
    s.pop_back();
    ++b;
  }
  Walk out(s.begin() + static_cast<std::ptrdiff_t>(b), s.end());
  while (out.size() > 1 && out.back() == out.front()) out.pop_back();
  return out;
}

// The Erickson-Whittlesey greedy system of 2g loops through `base`, shortest first.
std::vector<Walk> greedy_system(const ComponentMesh& cm, const SurfaceGraph& sg, Index base) {
  const Index nv = cm.num_vertices(), ne = cm.num_edges();
  BoundedDijkstra dj(sg);
  std::vector<Index> all(nv);
  for (Index v = 0; v < nv; ++v) all[v] = v;
  std::vector<double> dist(nv);
  dj.run(base, all.data(), all.size(), kInfinity, dist.data());
  std::vector<Index> parent(nv, -1), parent_edge(nv, -1);
  // The shortest-path tree: for each vertex, a neighbour on a shortest path (ties broken
  // by the first slot, so the tree is deterministic).
  std::vector<char> tree_edge(ne, 0);
  for (Index v = 0; v < nv; ++v) {
    if (v == base) continue;
    for (Index k = sg.begin[v]; k < sg.begin[v + 1]; ++k) {
      const Index w = sg.to[k];
      if (dist[w] + sg.length[k] == dist[v] && dist[w] < dist[v]) {
        parent[v] = w;
        parent_edge[v] = sg.edge[k];
        break;
      }
    }
    if (parent[v] < 0) {  // rounding: take the best neighbour
      double best = kInfinity;
      for (Index k = sg.begin[v]; k < sg.begin[v + 1]; ++k)
        if (dist[sg.to[k]] < dist[v] && dist[sg.to[k]] + sg.length[k] < best) {
          best = dist[sg.to[k]] + sg.length[k];
          parent[v] = sg.to[k];
          parent_edge[v] = sg.edge[k];
        }
    }
    if (parent[v] < 0) throw Error(ErrorKind::Internal, "DLS: no shortest-path tree");
    tree_edge[parent_edge[v]] = 1;
  }
  // Edge -> its two triangles; cotree = maximum spanning tree of the dual graph on the
  // non-tree edges, weighted by the length of the loop each closes.
  std::vector<std::array<Index, 2>> tri_of(ne, {-1, -1});
  for (Index t = 0; t < static_cast<Index>(cm.triangles.size()); ++t)
    for (Index e : cm.triangle_edges[t]) (tri_of[e][0] < 0 ? tri_of[e][0] : tri_of[e][1]) = t;
  std::vector<Index> cand;
  std::vector<double> weight(ne, 0);
  for (Index e = 0; e < ne; ++e)
    if (!tree_edge[e]) {
      weight[e] = dist[cm.edges[e][0]] + cm.edge_length(e) + dist[cm.edges[e][1]];
      cand.push_back(e);
    }
  std::stable_sort(cand.begin(), cand.end(), [&](Index a, Index b) { return weight[a] > weight[b]; });
  UnionFind dual(static_cast<Index>(cm.triangles.size()));
  std::vector<Index> leftover;
  for (Index e : cand)
    if (!dual.unite(tri_of[e][0], tri_of[e][1])) leftover.push_back(e);
  std::reverse(leftover.begin(), leftover.end());  // shortest loop first
  if (static_cast<int>(leftover.size()) != 2 * cm.genus)
    throw Error(ErrorKind::Internal, "DLS: tree-cotree left " + std::to_string(leftover.size()) +
                                         " edges, not 2g");
  auto to_base = [&](Index v) {  // v, parent(v), ..., base
    Walk p{v};
    while (p.back() != base) p.push_back(parent[p.back()]);
    return p;
  };
  std::vector<Walk> loops;
  for (Index e : leftover) {
    Walk pu = to_base(cm.edges[e][0]), pv = to_base(cm.edges[e][1]);
    Walk w(pu.rbegin(), pu.rend());          // base ... u
    w.insert(w.end(), pv.begin(), pv.end() - 1);  // v ... (before base)
    loops.push_back(std::move(w));
  }
  return loops;
}

// Integer inverse of a unimodular matrix (Gauss-Jordan in long double, rounded, checked
// exactly).
std::vector<std::vector<std::int64_t>> integer_inverse(const std::vector<std::vector<std::int64_t>>& a) {
  const size_t n = a.size();
  std::vector<std::vector<long double>> m(n, std::vector<long double>(2 * n, 0));
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) m[i][j] = static_cast<long double>(a[i][j]);
    m[i][n + i] = 1;
  }
  for (size_t c = 0; c < n; ++c) {
    size_t p = c;
    for (size_t r = c + 1; r < n; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[p][c])) p = r;
    if (std::fabs(m[p][c]) < 0.5L) throw Error(ErrorKind::Internal, "DLS: singular linking matrix");
    std::swap(m[p], m[c]);
    const long double d = m[c][c];
    for (auto& x : m[c]) x /= d;
    for (size_t r = 0; r < n; ++r)
      if (r != c && m[r][c] != 0) {
        const long double f = m[r][c];
        for (size_t k = 0; k < 2 * n; ++k) m[r][k] -= f * m[c][k];
      }
  }
  std::vector<std::vector<std::int64_t>> inv(n, std::vector<std::int64_t>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) inv[i][j] = static_cast<std::int64_t>(std::llround(m[i][n + j]));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      std::int64_t s = 0;
      for (size_t k = 0; k < n; ++k) s += inv[i][k] * a[k][j];
      if (s != (i == j ? 1 : 0)) throw Error(ErrorKind::Internal, "DLS: linking matrix not unimodular");
    }
  return inv;
}

}  // namespace

void generate_loops_dls(const Surface& surface, const SurfaceComponent& sc, const CoreGraphs& g,
                        ComponentLoops& cl) {
  const auto t1 = Clock::now();
  const ComponentMesh cm = extract_component(surface, sc.id);
  const SurfaceGraph sg(cm);
  std::vector<Index> local(surface.mesh.vertices.size(), -1);
  for (Index v = 0; v < cm.num_vertices(); ++v) local[cm.global_vertex[v]] = v;
  std::vector<const Knot*> knots;
  for (const Knot& k : g.inside.knots) knots.push_back(&k);
  for (const Knot& k : g.outside.knots) knots.push_back(&k);
  const size_t n = knots.size();
  auto poly = [&](const Walk& w) {
    std::vector<Point> p;
    for (Index v : w) p.push_back(cm.points[v]);
    return p;
  };
  std::vector<std::vector<Point>> knot_polys;
  for (const Knot* k : knots) knot_polys.push_back(k->polyline);
  // The loops are small next to the knots: the cone from an apex near each loop, against
  // a tree of the knots' segments built once.
  const KnotLinker linker(knot_polys);
  int shortcuts = 0;
  for (size_t i = 0; i < n; ++i) {
    const Index base = local[knots[i]->base_triangle[0]];
    const std::vector<Walk> system = greedy_system(cm, sg, base);
    // The linking numbers of the system's loops with all knots, one loop at a time: the
    // shortcut usually stops at the first loop.
    std::vector<std::vector<std::int64_t>> A;
    auto rows_up_to = [&](size_t li) {
      while (A.size() <= li) A.push_back(linker.row(poly(system[A.size()])));
    };
    Walk J;
    for (size_t li = 0; li < system.size(); ++li) {  // shortest first: section 8.2's shortcut
      const Walk& l = system[li];
      rows_up_to(li);
      const auto& r = A[li];
      bool unit = std::llabs(r[i]) == 1;
      for (size_t k = 0; k < n && unit; ++k)
        if (k != i && r[k] != 0) unit = false;
      if (unit) {
        J = r[i] > 0 ? l : Walk(l.rbegin(), l.rend());
        ++shortcuts;
        break;
      }
    }
    if (J.empty()) {
      rows_up_to(system.size() - 1);
      const auto inv = integer_inverse(A);
      for (size_t j = 0; j < n; ++j) {
        const std::int64_t c = inv[i][j];
        for (std::int64_t t = 0; t < std::llabs(c); ++t) {
          if (c > 0) J.insert(J.end(), system[j].begin(), system[j].end());
          else {
            J.push_back(system[j][0]);
            J.insert(J.end(), system[j].rbegin(), system[j].rend() - 1);
          }
        }
      }
    }
    J = without_spurs(J);
    // The loop must link K_i once and no other knot.
    const std::vector<std::int64_t> check = linker.row(poly(J));
    for (size_t k = 0; k < n; ++k)
      if (std::llabs(check[k]) != (k == i ? 1 : 0))
        throw Error(ErrorKind::Internal, "DLS: generated loop " + std::to_string(i) +
                                             " does not link its knot once and no other");
    Loop loop;
    loop.kind = i < n / 2 ? LoopKind::Handle : LoopKind::Tunnel;
    loop.component = sc.id;
    for (size_t k = 0; k < J.size(); ++k) {
      loop.vertices.push_back(cm.global_vertex[J[k]]);
      const Index e = cm.find_edge(J[k], J[(k + 1) % J.size()]);
      if (e < 0) throw Error(ErrorKind::Internal, "DLS: generated walk leaves the edges");
      loop.length += cm.edge_length(e);
    }
    loop.unshortened_length = loop.length;
    loop.death = knots[i]->size;
    cl.loops.push_back(std::move(loop));
  }
  cl.volume_method += "; " + std::to_string(shortcuts) + " of " + std::to_string(n) +
                      " loops directly from a greedy system (section 8.2 shortcut)";
  cl.seconds["dls_generation"] =
      seconds_since(t1);
}

LoopSet compute_loops_dls(const Surface& surface, const std::string& name, CollapseOrder order) {
  LoopSet out;
  for (const SurfaceComponent& sc : surface.components) {
    ComponentLoops cl;
    cl.component = sc.id;
    cl.genus = sc.genus;
    cl.vertices = static_cast<Index>(sc.vertices.size());
    cl.edges = sc.num_edges;
    cl.triangles = static_cast<Index>(sc.triangles.size());
    if (sc.genus == 0) {
      out.components.push_back(std::move(cl));
      continue;
    }
    const auto t0 = Clock::now();
    refuse_unembedded(surface, sc.id, name);
    const CoreGraphs g = compute_core_graphs(surface, sc.id, 3, false, order);
    if (!g.problem.empty())
      throw Error(ErrorKind::NotGraphRetractable,
                  name + ": component " + std::to_string(sc.id) + " (genus " +
                      std::to_string(sc.genus) + "): DLS engine refuses: " + g.problem +
                      "; use the hantun engine");
    for (const auto& [k, v] : g.seconds) cl.seconds["dls_" + k] = v;
    cl.volume_method = "dls: Voronoi of " + std::to_string(g.samples) + " samples (level " +
                       std::to_string(g.sample_level) + ")";
    try {
      generate_loops_dls(surface, sc, g, cl);
    } catch (const Error& e) {  // the linking numbers' refusal, named with its component
      if (e.kind() != ErrorKind::NotGraphRetractable) throw;
      throw Error(e.kind(), name + ": component " + std::to_string(sc.id) + ": " + e.what());
    }
    cl.seconds["dls_total"] =
        seconds_since(t0);
    out.components.push_back(std::move(cl));
  }
  return out;
}

}  // namespace htloops::dls
