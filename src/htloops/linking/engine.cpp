#include "htloops/linking/engine.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include "htloops/core/errors.hpp"
#include "htloops/linking/linking_form.hpp"
#include "htloops/loops/shorten.hpp"
#include "htloops/loops/surface_graph.hpp"
#include "htloops/loops/surface_homology.hpp"
#include "htloops/loops/walk.hpp"
#include "htloops/mesh/component_mesh.hpp"

namespace htloops {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Runs f(i) for i in [0, n) on `threads` threads; rethrows the first error.
template <class F>
void parallel_for(int threads, size_t n, F&& f) {
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    try {
      for (size_t i; (i = next.fetch_add(1)) < n;) f(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && static_cast<size_t>(t) < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

// A full shortest-path tree of the surface's edge graph (ties by vertex id: deterministic).
struct PathTree {
  std::vector<double> dist;
  std::vector<Index> parent_edge;  // -1 at the root
  std::vector<Index> order;        // vertices in the order they were settled
};

PathTree shortest_path_tree(const ComponentMesh& m, const SurfaceGraph& g, Index root) {
  PathTree t;
  const Index nv = m.num_vertices();
  t.dist.assign(nv, kInfinity);
  t.parent_edge.assign(nv, -1);
  t.order.reserve(nv);
  std::vector<std::pair<double, Index>> heap{{0.0, root}};
  t.dist[root] = 0;
  std::vector<char> done(nv, 0);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>());
    const auto [d, v] = heap.back();
    heap.pop_back();
    if (done[v]) continue;
    done[v] = 1;
    t.order.push_back(v);
    for (Index k = g.begin[v]; k < g.begin[v + 1]; ++k) {
      const Index w = g.to[k];
      const double nd = d + g.length[k];
      if (nd < t.dist[w]) {
        t.dist[w] = nd;
        t.parent_edge[w] = g.edge[k];
        heap.push_back({nd, w});
        std::push_heap(heap.begin(), heap.end(), std::greater<>());
      }
    }
  }
  return t;
}

Index other_end(const ComponentMesh& m, Index e, Index v) {
  return m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0];
}

// The loop of candidate edge e = (a, b) in a tree: a up to the lowest common ancestor, down
// to b (the walk closes with b -> a, which is e). Its class is the through-root loop's.
std::vector<Index> candidate_walk(const ComponentMesh& m, const PathTree& t, Index e) {
  const Index a = m.edges[e][0], b = m.edges[e][1];
  std::vector<Index> up_a{a}, up_b{b};
  for (Index v = a; t.parent_edge[v] >= 0;) up_a.push_back(v = other_end(m, t.parent_edge[v], v));
  for (Index v = b; t.parent_edge[v] >= 0;) up_b.push_back(v = other_end(m, t.parent_edge[v], v));
  // Both end at the root: drop the common tail but the lowest common ancestor.
  while (up_a.size() > 1 && up_b.size() > 1 && up_a[up_a.size() - 2] == up_b[up_b.size() - 2]) {
    up_a.pop_back();
    up_b.pop_back();
  }
  up_b.pop_back();  // the common ancestor is the last of up_a
  std::vector<Index> walk = std::move(up_a);
  walk.insert(walk.end(), up_b.rbegin(), up_b.rend());
  return walk;
}

struct Candidate {
  double length = 0;  // through the root: d(a) + |ab| + d(b)
  int root = 0;       // index into the roots
  Index edge = -1;
  Bits x;             // class coordinates
  bool operator<(const Candidate& o) const {
    if (length != o.length) return length < o.length;
    if (root != o.root) return root < o.root;
    return edge < o.edge;
  }
};

// Roots spread over the component: farthest-point sampling in Euclidean distance from
// vertex 0 (cheap; the trees from them are geodesic).
std::vector<Index> spread_roots(const ComponentMesh& m, int k) {
  const Index nv = m.num_vertices();
  k = std::min<Index>(k, nv);
  std::vector<double> d2(nv, kInfinity);
  std::vector<Index> roots{0};
  while (static_cast<int>(roots.size()) < k) {
    const Point& r = m.points[roots.back()];
    Index best = 0;
    for (Index v = 0; v < nv; ++v) {
      const Point& p = m.points[v];
      const double dx = p[0] - r[0], dy = p[1] - r[1], dz = p[2] - r[2];
      d2[v] = std::min(d2[v], dx * dx + dy * dy + dz * dz);
      if (d2[v] > d2[best]) best = v;
    }
    if (d2[best] == 0) break;
    roots.push_back(best);
  }
  return roots;
}

// The shortest candidate of every nonzero class seen from this root.
void root_candidates(const ComponentMesh& m, const SurfaceGraph& g, const SurfaceHomology& h,
                     Index root, int root_index, std::map<Bits, Candidate>& best) {
  const PathTree t = shortest_path_tree(m, g, root);
  const int words = h.words();
  std::vector<std::uint64_t> a(static_cast<size_t>(m.num_vertices()) * words, 0);
  for (Index v : t.order) {
    const Index e = t.parent_edge[v];
    if (e < 0) continue;
    const Index p = other_end(m, e, v);
    const std::uint64_t* mask = h.edge_mask(e);
    for (int w = 0; w < words; ++w)
      a[static_cast<size_t>(v) * words + w] = a[static_cast<size_t>(p) * words + w] ^ mask[w];
  }
  Bits x(words);
  for (Index e = 0; e < m.num_edges(); ++e) {
    const Index u = m.edges[e][0], v = m.edges[e][1];
    if (t.parent_edge[u] == e || t.parent_edge[v] == e) continue;
    const std::uint64_t* mask = h.edge_mask(e);
    bool nonzero = false;
    for (int w = 0; w < words; ++w) {
      x[w] = a[static_cast<size_t>(u) * words + w] ^ a[static_cast<size_t>(v) * words + w] ^ mask[w];
      nonzero |= x[w] != 0;
    }
    if (!nonzero) continue;
    Candidate c;
    c.length = t.dist[u] + t.dist[v] + m.edge_length(e);
    c.root = root_index;
    c.edge = e;
    auto it = best.find(x);
    if (it == best.end()) {
      c.x = x;
      best.emplace(x, std::move(c));
    } else if (c < it->second) {
      c.x = x;
      it->second = std::move(c);
    }
  }
}

// Z/2 matrices as rows of bits.
using Rows = std::vector<Bits>;

bool bit(const Bits& b, int i) { return b[i / 64] >> (i % 64) & 1; }
void flip(Bits& b, int i) { b[i / 64] ^= std::uint64_t{1} << (i % 64); }
bool is_zero(const Bits& b) {
  for (auto w : b)
    if (w) return false;
  return true;
}

// x M: the XOR of the rows of M where x has a one.
Bits times(const Bits& x, const Rows& m, int words) {
  Bits out(words, 0);
  for (size_t i = 0; i < m.size(); ++i)
    if (bit(x, static_cast<int>(i)))
      for (int w = 0; w < words; ++w) out[w] ^= m[i][w];
  return out;
}

Rows product(const Rows& a, const Rows& b, int words) {
  Rows out;
  for (const Bits& row : a) out.push_back(times(row, b, words));
  return out;
}

Rows transpose(const Rows& a, int n, int words) {
  Rows out(n, Bits(words, 0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (bit(a[i], j)) flip(out[j], i);
  return out;
}

// Gauss-Jordan on [A | I]: with `inverse`, A^-1 (A must be invertible); else the rows x
// with x A = 0 (a basis of A's left kernel).
Rows gauss(const Rows& a, int n, int words, bool inverse) {
  Rows left = a, right(n, Bits(words, 0));
  for (int i = 0; i < n; ++i) flip(right[i], i);
  int rank = 0;
  for (int col = 0; col < n; ++col) {
    int pivot = -1;
    for (int r = rank; r < n; ++r)
      if (bit(left[r], col)) {
        pivot = r;
        break;
      }
    if (pivot < 0) continue;
    std::swap(left[rank], left[pivot]);
    std::swap(right[rank], right[pivot]);
    for (int r = 0; r < n; ++r)
      if (r != rank && bit(left[r], col))
        for (int w = 0; w < words; ++w) left[r][w] ^= left[rank][w], right[r][w] ^= right[rank][w];
    ++rank;
  }
  if (inverse) {
    if (rank != n) throw Error(ErrorKind::Internal, "linking: the candidate basis is singular");
    // The pivots are in column order: left is the identity, right = A^-1.
    return right;
  }
  return Rows(right.begin() + rank, right.end());
}

struct Chosen {
  LoopKind kind;
  const Candidate* candidate = nullptr;  // or a completion from the basis cycles:
  Bits x;
};

ComponentLoops run_component(const Surface& surface, Index c, const std::string& name,
                             const LinkingOptions& options) {
  const SurfaceComponent& sc = surface.components[c];
  ComponentLoops out;
  out.component = c;
  out.genus = sc.genus;
  out.vertices = static_cast<Index>(sc.vertices.size());
  out.edges = sc.num_edges;
  out.triangles = static_cast<Index>(sc.triangles.size());
  if (sc.genus == 0) return out;
  const std::string cname = name + " (component " + std::to_string(c) + ")";
  auto say = [&](const std::string& s) {
    if (options.progress) options.progress(cname + ": " + s);
  };
  const int g = sc.genus, n = 2 * g;
  const int threads = std::max(1, options.threads);

  auto t0 = Clock::now();
  const ComponentMesh mesh = extract_component(surface, c);
  const SurfaceHomology homology(mesh);
  const SurfaceGraph graph(mesh);
  const int words = homology.words();
  out.seconds["surface"] = since(t0);

  // Candidates: the shortest loop of each class from each root, then over all roots.
  t0 = Clock::now();
  const int k = options.roots > 0 ? options.roots : std::min(64, 8 + 2 * g);
  const std::vector<Index> roots = spread_roots(mesh, k);
  say("candidate loops from " + std::to_string(roots.size()) + " roots (genus " +
      std::to_string(g) + ")");
  std::vector<std::map<Bits, Candidate>> per_root(roots.size());
  parallel_for(threads, roots.size(), [&](size_t r) {
    root_candidates(mesh, graph, homology, roots[r], static_cast<int>(r), per_root[r]);
  });
  std::map<Bits, Candidate> merged;
  for (auto& m : per_root)
    for (auto& [x, cand] : m) {
      auto it = merged.find(x);
      if (it == merged.end())
        merged.emplace(x, cand);
      else if (cand < it->second)
        it->second = cand;
    }
  per_root.clear();
  std::vector<Candidate> candidates;
  candidates.reserve(merged.size());
  for (auto& [x, cand] : merged) candidates.push_back(std::move(cand));
  merged.clear();
  std::sort(candidates.begin(), candidates.end());
  out.linking.used = true;
  out.linking.roots = static_cast<int>(roots.size());
  out.linking.candidate_classes = static_cast<Index>(candidates.size());
  out.seconds["candidates"] = since(t0);

  // Trees of the roots whose candidates are used, computed again when needed.
  std::map<int, PathTree> trees;
  auto walks_of = [&](const std::vector<const Candidate*>& cs) {
    std::vector<int> need;
    for (const Candidate* cand : cs)
      if (!trees.count(cand->root)) need.push_back(cand->root);
    std::sort(need.begin(), need.end());
    need.erase(std::unique(need.begin(), need.end()), need.end());
    std::vector<PathTree> built(need.size());
    parallel_for(threads, need.size(),
                 [&](size_t i) { built[i] = shortest_path_tree(mesh, graph, roots[need[i]]); });
    for (size_t i = 0; i < need.size(); ++i) trees.emplace(need[i], std::move(built[i]));
    std::vector<std::vector<Index>> walks;
    for (const Candidate* cand : cs) walks.push_back(candidate_walk(mesh, trees.at(cand->root), cand->edge));
    return walks;
  };

  // A basis of H1: the shortest independent candidates.
  t0 = Clock::now();
  std::vector<const Candidate*> basis;
  {
    Z2Basis span(words);
    for (const Candidate& cand : candidates) {
      if (span.add(cand.x)) basis.push_back(&cand);
      if (static_cast<int>(basis.size()) == n) break;
    }
  }
  if (static_cast<int>(basis.size()) != n)
    throw Error(ErrorKind::Internal, cname + ": linking: the candidates span " +
                                         std::to_string(basis.size()) + " of 2g = " +
                                         std::to_string(n) + " classes");
  const std::vector<std::vector<Index>> basis_walks = walks_of(basis);
  std::vector<std::vector<Index>> basis_cycles;
  for (const auto& w : basis_walks) basis_cycles.push_back(walk_edges(mesh, w));
  const linking::LinkingForm form = linking::compute_linking_form(mesh, basis_cycles, threads);
  out.seconds["linking-form"] = since(t0);
  out.linking.directions_tried = form.directions_tried;
  out.linking.union_edges = form.union_edges;
  out.linking.far_tests = form.far_tests;
  out.linking.far_crossings = form.far_crossings;
  out.linking.near_tests = form.near_tests;

  // The certificate.
  const int fw = form.words;
  Rows sum = form.V;
  const Rows vt = transpose(form.V, n, fw);
  for (int i = 0; i < n; ++i)
    for (int w = 0; w < fw; ++w) sum[i][w] ^= vt[i][w];
  out.linking.form_matches = sum == form.omega;
  out.linking.rank_omega = linking::z2_rank(form.omega, fw);
  out.linking.rank_v = linking::z2_rank(form.V, fw);
  out.linking.certified = out.linking.form_matches && out.linking.rank_omega == n &&
                          out.linking.rank_v == g;
  if (!out.linking.certified) {
    std::string why = std::string(out.linking.form_matches ? "" : "V + V^T differs from the "
                                                                  "intersection form; ") +
                      "rank of the intersection form " + std::to_string(out.linking.rank_omega) +
                      " (2g = " + std::to_string(n) + "), rank V " +
                      std::to_string(out.linking.rank_v) + " (g = " + std::to_string(g) + ")";
    say("linking certificate failed (" + why + "); computing this component by HanTun");
    ComponentLoops h = compute_component_hantun(surface, c, name, options.hantun);
    h.linking = out.linking;
    h.linking.fallback = why;
    for (const auto& [stage, s] : out.seconds) h.seconds["linking-" + stage] = s;
    return h;
  }

  // Handle and tunnel spaces in the candidates' coordinates: x = alpha Z for the basis
  // classes Z, V(x, y) = alpha V_B beta^T; x is a handle iff x Z^-1 V_B = 0, a tunnel iff
  // x Z^-1 V_B^T = 0.
  t0 = Clock::now();
  Rows z;
  for (const Candidate* b : basis) z.push_back(b->x);
  const Rows z_inv = gauss(z, n, words, /*inverse=*/true);
  const Rows k_handle = product(z_inv, form.V, words);
  const Rows k_tunnel = product(z_inv, vt, words);
  std::vector<Chosen> chosen;
  Z2Basis handles(words), tunnels(words);
  for (const Candidate& cand : candidates) {
    if (handles.size() == g && tunnels.size() == g) break;
    if (handles.size() < g && is_zero(times(cand.x, k_handle, words)) && handles.add(cand.x))
      chosen.push_back({LoopKind::Handle, &cand, cand.x});
    else if (tunnels.size() < g && is_zero(times(cand.x, k_tunnel, words)) && tunnels.add(cand.x))
      chosen.push_back({LoopKind::Tunnel, &cand, cand.x});
  }
  // Classes no candidate gave: from a basis of the space, as sums of basis cycles.
  for (LoopKind kind : {LoopKind::Handle, LoopKind::Tunnel}) {
    Z2Basis& have = kind == LoopKind::Handle ? handles : tunnels;
    if (have.size() == g) continue;
    for (const Bits& x : gauss(kind == LoopKind::Handle ? k_handle : k_tunnel, n, words, false)) {
      if (have.size() == g) break;
      if (have.add(x)) {
        chosen.push_back({kind, nullptr, x});
        ++out.linking.completed;
      }
    }
    if (have.size() != g)
      throw Error(ErrorKind::Internal, cname + ": linking: the " +
                                           std::string(loop_kind_name(kind)) + " space has dimension " +
                                           std::to_string(have.size()) + ", expected " +
                                           std::to_string(g));
  }
  out.seconds["select"] = since(t0);

  // Walks, shortened within their class.
  t0 = Clock::now();
  std::vector<const Candidate*> from_candidates;
  for (const Chosen& ch : chosen)
    if (ch.candidate) from_candidates.push_back(ch.candidate);
  const std::vector<std::vector<Index>> cand_walks = walks_of(from_candidates);
  std::vector<std::vector<Index>> walks;
  size_t next_cand = 0;
  for (const Chosen& ch : chosen) {
    if (ch.candidate) {
      walks.push_back(cand_walks[next_cand++]);
      continue;
    }
    const Bits alpha = times(ch.x, z_inv, words);
    std::vector<char> parity(mesh.num_edges(), 0);
    for (int i = 0; i < n; ++i)
      if (bit(alpha, i))
        for (Index e : basis_cycles[i]) parity[e] ^= 1;
    std::vector<Index> edges;
    for (Index e = 0; e < mesh.num_edges(); ++e)
      if (parity[e]) edges.push_back(e);
    walks.push_back(cycle_to_walk(mesh, homology, edges));
  }
  std::vector<Loop> loops(chosen.size());
  const std::vector<std::uint64_t> fingerprints =
      options.shorten ? homology.edge_fingerprints() : std::vector<std::uint64_t>{};
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    try {
      LoopShortener shortener(mesh, graph, homology, fingerprints);
      for (size_t i; (i = next.fetch_add(1)) < chosen.size();) {
        Loop& loop = loops[i];
        loop.kind = chosen[i].kind;
        loop.component = c;
        std::vector<Index> walk = walks[i];
        loop.unshortened_length = walk_length(mesh, walk);
        loop.death = loop.unshortened_length;
        if (options.shorten) walk = shortener.shorten(std::move(walk));
        loop.length = walk_length(mesh, walk);
        for (Index v : walk) loop.vertices.push_back(mesh.global_vertex[v]);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      error = std::current_exception();
    }
  };
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  // Handles first, then tunnels, each by length (as the candidates were taken).
  std::stable_sort(loops.begin(), loops.end(),
                   [](const Loop& a, const Loop& b) { return a.kind < b.kind; });
  out.loops = std::move(loops);
  out.volume_method = "none (linking form)";
  out.seconds["walks"] = since(t0);
  return out;
}

}  // namespace

LoopSet compute_loops_linking(const Surface& surface, const std::string& name,
                              const LinkingOptions& options) {
  LoopSet set;
  for (Index c = 0; c < static_cast<Index>(surface.components.size()); ++c)
    set.components.push_back(run_component(surface, c, name, options));
  return set;
}

}  // namespace htloops
