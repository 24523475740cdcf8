#include "htloops/linking/linking_engine.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <unordered_map>
#include <thread>

#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/linking/linking_form.hpp"
#include "htloops/topology/shorten.hpp"
#include "htloops/topology/surface_graph.hpp"
#include "htloops/topology/surface_homology.hpp"
#include "htloops/topology/walk.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/mesh/enclosed_volume.hpp"
#include "htloops/mesh/self_intersections.hpp"
#include "htloops/util/parallel_for.hpp"
#include "htloops/util/timer.hpp"

namespace htloops {
namespace {

struct Candidate {
  double length = 0;  // through the root: d(a) + |ab| + d(b)
  int root = 0;       // index into the roots
  Index edge = -1;
  std::uint64_t key = 0;  // the class's fingerprint (its coordinates are computed when used)
  bool operator<(const Candidate& o) const {
    if (length != o.length) return length < o.length;
    if (root != o.root) return root < o.root;
    return edge < o.edge;
  }
};

// A root of candidate loops: its tree reaches this far.
struct Root {
  Index vertex = 0;
  double radius = kInfinity;  // of a covering root: the distance its adaptive tree reached
  std::int64_t work = 0;      // vertices its tree settled
};

// Keeps c in `best` if it is the shortest candidate of its class so far (candidates are
// totally ordered, so the survivor does not depend on the order they come in).
void keep_shortest(std::unordered_map<std::uint64_t, Candidate>& best, const Candidate& c) {
  auto [it, fresh] = best.try_emplace(c.key, c);
  if (!fresh && c < it->second) it->second = c;
}

// The loop of candidate edge e = (a, b) in a tree given by parent(v) (-1 at the root): a up
// to the lowest common ancestor, down to b (the walk closes with b -> a, which is e). Its
// class is the through-root loop's.
template <class Parent>
std::vector<Index> tree_walk(const ComponentMesh& m, Index e, Parent&& parent) {
  const Index a = m.edges[e][0], b = m.edges[e][1];
  std::vector<Index> up_a{a}, up_b{b};
  for (Index v = a; parent(v) >= 0;) up_a.push_back(v = parent(v));
  for (Index v = b; parent(v) >= 0;) up_b.push_back(v = parent(v));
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

// Shortest-path trees of the surface's edge graph from one root, up to a radius (ties by
// vertex id: deterministic), with per-vertex state reused across roots (stamps instead of
// clearing), and the candidate loops of a tree.
class TreeSearch {
 public:
  TreeSearch(const ComponentMesh& m, const SurfaceGraph& g) : m_(m), g_(g), paths_(g) {}

  // Returns how many vertices it settled.
  std::int64_t run(const Root& root) { return run(&root.vertex, 1, root.radius); }

  // From several sources at once (a forest), up to `radius`.
  std::int64_t run(const Index* sources, size_t count, double radius) {
    order_.clear();
    paths_.clear();
    for (size_t i = 0; i < count; ++i) paths_.add_source(sources[i]);
    return paths_.run(radius, [this](Index v, double) {
      order_.push_back(v);
      return true;
    });
  }

  // The tree from `root` grown until its distance passes `factor` times the shortest loop of
  // a nonzero class through the root, or `cap` vertices are settled. Returns how many it
  // settled; `shortest` gets that loop's length (infinite if none) and `reached` the last
  // distance settled.
  std::int64_t run_adaptive(Index root, double factor, std::int64_t cap,
                            const std::vector<std::uint64_t>& fp, double& shortest, double& reached) {
    order_.clear();
    paths_.clear();
    paths_.add_source(root);
    if (f_.size() < static_cast<size_t>(m_.num_vertices())) f_.resize(m_.num_vertices());
    shortest = kInfinity;
    reached = 0;
    return paths_.run(kInfinity, [&](Index v, double d) {
      order_.push_back(v);
      reached = d;
      const Index pe = paths_.parent_edge(v);
      f_[v] = pe < 0 ? 0 : f_[paths_.parent(v)] ^ fp[pe];
      for (Index k = g_.begin[v]; k < g_.begin[v + 1]; ++k) {
        const Index w = g_.to[k], e = g_.edge[k];
        if (w == v || !settled(w) || e == pe || paths_.parent_edge(w) == e) continue;
        if ((f_[v] ^ f_[w] ^ fp[e]) != 0) shortest = std::min(shortest, d + dist(w) + g_.length[k]);
      }
      return d <= factor * shortest && static_cast<std::int64_t>(order_.size()) < cap;
    });
  }

  bool settled(Index v) const { return paths_.settled(v); }
  double dist(Index v) const { return paths_.distance(v); }  // of a settled vertex
  const std::vector<Index>& order() const { return order_; }  // settled, in order

  // The loop of candidate edge e in this tree (tree_walk).
  std::vector<Index> walk(Index e) const {
    return tree_walk(m_, e, [this](Index v) { return paths_.parent(v); });
  }

  // The tree as each settled vertex's position of its parent among its neighbours (255 for
  // the root and the unsettled), to walk in later without searching again; empty if a
  // vertex has 255 neighbours or more.
  std::vector<std::uint8_t> parents() const {
    std::vector<std::uint8_t> out(m_.num_vertices(), 255);
    for (Index v : order_) {
      const Index p = paths_.parent(v);
      if (p < 0) continue;
      const Index k = g_.begin[v];
      Index j = 0;
      while (g_.to[k + j] != p) ++j;
      if (j >= 255) return {};
      out[v] = static_cast<std::uint8_t>(j);
    }
    return out;
  }

  // The shortest candidate of every nonzero class among the edges of the tree's ball that
  // are not tree edges (both ends settled), into `best`, keyed by the class's fingerprint
  // (loops/surface_homology.hpp): the per-edge work is one word, whatever the genus; the
  // exact class is computed only for a candidate that selection reaches. (Two classes with
  // one fingerprint, a 2^-64 chance per pair, would only lose a candidate: selection uses
  // the exact classes.)
  void candidates(const std::vector<std::uint64_t>& fp, int root_index,
                  std::unordered_map<std::uint64_t, Candidate>& best) {
    if (f_.size() < static_cast<size_t>(m_.num_vertices())) f_.resize(m_.num_vertices());
    for (Index v : order_) {  // parents are settled first
      const Index e = paths_.parent_edge(v);
      f_[v] = e < 0 ? 0 : f_[paths_.parent(v)] ^ fp[e];
    }
    for (Index u : order_)
      for (Index k = g_.begin[u]; k < g_.begin[u + 1]; ++k) {
        const Index v = g_.to[k], e = g_.edge[k];
        if (v > u || !settled(v) || paths_.parent_edge(u) == e || paths_.parent_edge(v) == e) continue;
        const std::uint64_t key = f_[u] ^ f_[v] ^ fp[e];
        if (key == 0) continue;  // a boundary (or, at 2^-64, a lost candidate)
        Candidate c;
        c.length = paths_.distance(u) + paths_.distance(v) + g_.length[k];
        c.root = root_index;
        c.edge = e;
        c.key = key;
        keep_shortest(best, c);
      }
  }

 private:
  const ComponentMesh& m_;
  const SurfaceGraph& g_;
  ShortestPaths paths_;
  std::vector<Index> order_;
  std::vector<std::uint64_t> f_;  // per settled vertex: the fingerprint of its tree path's class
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

struct Chosen {
  LoopKind kind;
  const Candidate* candidate = nullptr;  // or a completion from the basis cycles:
  Z2Vec alpha;                           // the sum of the basis cycles it picks
};

// A root whose tree settled this many vertices gets the classes of all its candidates at
// once (ComponentSolver::compute_classes).
constexpr std::int64_t kSearchOnceWork = 4096;

// One component's candidate pool, linking form and selection.
class ComponentSolver {
 public:
  ComponentSolver(const ComponentMesh& mesh, const LinkingOptions& options, std::string cname)
      : m_(mesh), o_(options), cname_(std::move(cname)), homology_(mesh), graph_(mesh),
        g_(mesh.genus), n_(2 * mesh.genus), threads_(std::max(1, options.threads)),
        fingerprints_(homology_.edge_fingerprints()) {
    for (int t = 0; t < threads_; ++t) search_.push_back(std::make_unique<TreeSearch>(m_, graph_));
    local_.resize(threads_);
  }

  // Whether add_roots keeps the trees of roots without a radius (they are walked in again
  // for every class that selection reaches).
  void keep_whole_trees(bool on) { keep_trees_ = on; }
  // A tree search for the calling thread, outside add_roots and walks.
  TreeSearch& search() { return *search_[0]; }
  int roots() const { return static_cast<int>(roots_.size()); }
  Index classes() const { return static_cast<Index>(best_.size()); }

  // Adds the candidates of these roots to the pool (the shortest per class), in batches
  // while the work (settled vertices) stays within `budget`: deterministic, since each
  // batch is fixed and its work is a count. Returns the work done.
  std::int64_t add_roots(std::vector<Root> fresh,
                         std::int64_t budget = std::numeric_limits<std::int64_t>::max()) {
    // A root whose vertex had a tree at least as large already adds nothing.
    if (reach_.empty()) reach_.assign(m_.num_vertices(), -1);
    std::erase_if(fresh, [&](const Root& r) {
      if (r.radius <= reach_[r.vertex]) return true;
      reach_[r.vertex] = r.radius;
      return false;
    });
    constexpr size_t kBatch = 16;
    std::int64_t spent = 0;
    for (size_t b = 0; b < fresh.size() && spent < budget; b += kBatch) {
      const size_t e = std::min(fresh.size(), b + kBatch);
      const int base = static_cast<int>(roots_.size());
      roots_.insert(roots_.end(), fresh.begin() + b, fresh.begin() + e);
      std::vector<std::int64_t> work(e - b, 0);
      // Each thread keeps its own shortest per class; the shortest of those is the same
      // whichever thread saw which root (candidates are totally ordered).
      kept_.resize(roots_.size());
      parallel_for(threads_, e - b, [&](size_t i, int t) {
        work[i] = search_[t]->run(fresh[b + i]);
        roots_[base + i].work = work[i];
        search_[t]->candidates(fingerprints_, base + static_cast<int>(i), local_[t]);
        if (fresh[b + i].radius == kInfinity && keep_trees_) kept_[base + i] = search_[t]->parents();
      });
      for (std::int64_t w : work) spent += w;
    }
    merge_local();
    return spent;
  }

  // Roots that cover the component, for surfaces with many small handles: the vertices in
  // id order that no earlier root's tree reached within a quarter of its radius, each tree
  // grown to `factor` times the shortest loop of a nonzero class through its root
  // (TreeSearch::run_adaptive) or `cap` vertices. Every vertex is so near a root that the short loops
  // through it are candidates, at the cost of the balls, not of whole trees. Returns the
  // work done.
  std::int64_t add_covering_roots(double factor, std::int64_t cap) {
    // The vertex ids are cut into kCoveringParts ranges, each covered on its own (its roots
    // in it, marking only its own vertices), so that the ranges run in parallel and the
    // roots do not depend on the thread count.
    constexpr int kCoveringParts = 4;
    const Index nv = m_.num_vertices();
    if (reach_.empty()) reach_.assign(nv, -1);
    std::vector<char> covered(nv, 0);
    std::vector<std::vector<Root>> part_roots(kCoveringParts);
    std::vector<std::vector<Candidate>> part_candidates(kCoveringParts);
    std::vector<std::int64_t> work(kCoveringParts, 0);
    parallel_for(threads_, kCoveringParts, [&](size_t p, int t) {
      const Index lo = static_cast<Index>(nv * p / kCoveringParts);
      const Index hi = static_cast<Index>(nv * (p + 1) / kCoveringParts);
      TreeSearch& search = *search_[t];
      std::unordered_map<std::uint64_t, Candidate> best;  // root ids local to the part
      for (Index v = lo; v < hi; ++v) {
        if (covered[v]) continue;
        double shortest = 0, reached = 0;
        const std::int64_t settled = search.run_adaptive(v, factor, cap, fingerprints_, shortest, reached);
        work[p] += settled;
        search.candidates(fingerprints_, static_cast<int>(part_roots[p].size()), best);
        part_roots[p].push_back({v, reached, settled});
        // A tree that stopped on its own covers what lies within a quarter of its radius;
        // one stopped by the cap (handles large for the vertex spacing: its neighbours'
        // trees would be as large) covers the nearest quarter of its vertices, so that the
        // trees overlap about four times whatever the shape of the balls.
        const std::vector<Index>& ball = search.order();
        auto cover = [&](Index w) {
          if (w >= lo && w < hi) covered[w] = 1;
        };
        if (settled >= cap)
          for (size_t i = 0; i < ball.size() / 4; ++i) cover(ball[i]);
        else
          for (Index w : ball)
            if (search.dist(w) <= reached / 4) cover(w);
        covered[v] = 1;
      }
      for (auto& [key, cand] : best) part_candidates[p].push_back(cand);
    });
    std::int64_t spent = 0;
    for (int p = 0; p < kCoveringParts; ++p) {
      const int base = static_cast<int>(roots_.size());
      for (const Root& r : part_roots[p]) {
        roots_.push_back(r);
        reach_[r.vertex] = std::max(reach_[r.vertex], r.radius);
      }
      for (Candidate& c : part_candidates[p]) {
        c.root += base;
        keep_shortest(best_, c);
      }
      spent += work[p];
    }
    kept_.resize(roots_.size());
    merge_local();
    return spent;
  }

  // The threads' candidates into best_, and pool_ sorted again.
  void merge_local() {
    bool any = false;
    for (const auto& m : local_) any |= !m.empty();
    if (!any && pool_.size() == best_.size()) return;
    for (auto& m : local_) {
      for (const auto& [key, cand] : m) keep_shortest(best_, cand);
      m.clear();
    }
    pool_.clear();
    for (auto& [key, cand] : best_) pool_.push_back(cand);
    std::sort(pool_.begin(), pool_.end());
    by_root_.assign(roots_.size(), {});
    for (size_t i = 0; i < pool_.size(); ++i) by_root_[pool_[i].root].push_back(i);
  }

  // The classes of pool_[begin, end) that are not known yet. A root whose tree is not kept
  // must be searched again for its walks; where that tree is large (the covering roots on
  // a surface whose handles are large for its vertex spacing) all of the root's candidates
  // get their classes, a few each, so that its tree is searched once, not once per chunk.
  void compute_classes(size_t begin, size_t end) {
    std::vector<const Candidate*> todo;
    std::vector<char> expanded(roots_.size(), 0);
    for (size_t i = begin; i < end; ++i) {
      const Candidate& c = pool_[i];
      if (classes_.contains(c.key)) continue;
      if (!kept_[c.root].empty() || roots_[c.root].work < kSearchOnceWork) {
        todo.push_back(&c);
      } else if (!expanded[c.root]) {
        expanded[c.root] = 1;
        for (size_t j : by_root_[c.root])
          if (!classes_.contains(pool_[j].key)) todo.push_back(&pool_[j]);
      }
    }
    const std::vector<std::vector<Index>> ws = walks(todo);
    std::vector<Z2Vec> xs(todo.size());
    parallel_for(threads_, todo.size(), [&](size_t i, int) {
      xs[i] = homology_.sparse_coordinates(walk_edges(m_, ws[i]));
    });
    for (size_t i = 0; i < todo.size(); ++i) classes_[todo[i]->key].x = std::move(xs[i]);
  }

  // The closed walks of these candidates (in the kept trees, or trees computed again, once
  // per root).
  std::vector<std::vector<Index>> walks(const std::vector<const Candidate*>& cs) {
    std::vector<size_t> by_root(cs.size());
    for (size_t i = 0; i < cs.size(); ++i) by_root[i] = i;
    std::stable_sort(by_root.begin(), by_root.end(),
                     [&](size_t a, size_t b) { return cs[a]->root < cs[b]->root; });
    std::vector<std::pair<size_t, size_t>> groups;  // ranges of by_root with one root
    for (size_t i = 0; i < by_root.size();) {
      size_t j = i;
      while (j < by_root.size() && cs[by_root[j]]->root == cs[by_root[i]]->root) ++j;
      groups.push_back({i, j});
      i = j;
    }
    std::vector<std::vector<Index>> out(cs.size());
    parallel_for(threads_, groups.size(), [&](size_t gi, int t) {
      const auto [i, j] = groups[gi];
      const std::vector<std::uint8_t>& kept = kept_[cs[by_root[i]]->root];
      if (!kept.empty()) {
        auto parent = [&](Index v) { return kept[v] == 255 ? -1 : graph_.to[graph_.begin[v] + kept[v]]; };
        for (size_t k = i; k < j; ++k) out[by_root[k]] = tree_walk(m_, cs[by_root[k]]->edge, parent);
        return;
      }
      // A tree grown only as far as the candidates' ends (at most their length away) has
      // the same paths to them as the whole tree: Dijkstra settles in the same order.
      Root root = roots_[cs[by_root[i]]->root];
      double reach = 0;
      for (size_t k = i; k < j; ++k) reach = std::max(reach, cs[by_root[k]]->length);
      root.radius = std::min(root.radius, reach);
      search_[t]->run(root);
      for (size_t k = i; k < j; ++k) out[by_root[k]] = search_[t]->walk(cs[by_root[k]]->edge);
    });
    return out;
  }

  // Calls f(candidate, its class) for the pool in order while f returns true. Classes are
  // computed in growing chunks (walks along the trees again, and the sparse sum of their
  // edges' coordinates), kept by fingerprint: selection reaches a small prefix of the pool.
  template <class F>
  void for_each_in_pool(F&& f) {
    size_t chunk = 1024;
    for (size_t begin = 0; begin < pool_.size(); begin += chunk, chunk *= 2) {
      const size_t end = std::min(pool_.size(), begin + chunk);
      compute_classes(begin, end);
      for (size_t i = begin; i < end; ++i)
        if (!f(pool_[i], classes_.at(pool_[i].key))) return;
    }
  }

  // The basis of H1 (the 2g shortest independent candidates) and its linking form; false
  // if the certificate fails.
  bool certify(LinkingSummary& summary) {
    std::vector<const Z2Vec*> basis_classes;
    {
      Z2Echelon span(n_);
      for_each_in_pool([&](const Candidate& cand, ClassInfo& info) {
        if (span.add(info.x)) {
          basis_.push_back(cand);
          basis_classes.push_back(&info.x);
        }
        return static_cast<int>(basis_.size()) < n_;
      });
    }
    if (static_cast<int>(basis_.size()) != n_)
      throw Error(ErrorKind::Internal, cname_ + ": linking: the candidates span " +
                                           std::to_string(basis_.size()) + " of 2g = " +
                                           std::to_string(n_) + " classes");
    std::vector<const Candidate*> bp;
    for (const Candidate& b : basis_) bp.push_back(&b);
    for (const auto& w : walks(bp)) basis_cycles_.push_back(walk_edges(m_, w));
    linking::LinkingForm form = linking::compute_linking_form(m_, basis_cycles_, threads_);
    summary.directions_tried = form.directions_tried;
    summary.union_edges = form.union_edges;
    summary.far_tests = form.far_tests;
    summary.far_crossings = form.far_crossings;
    summary.near_tests = form.near_tests;
    v_ = std::move(form.V);
    vt_ = z2_transpose(v_, n_);
    summary.form_matches = true;
    Z2Vec sum, scratch;
    for (int i = 0; i < n_ && summary.form_matches; ++i) {
      sum = v_[i];
      z2_add(sum, vt_[i], scratch);
      summary.form_matches = sum == form.omega[i];
    }
    summary.rank_omega = z2_rank(form.omega, n_);
    summary.rank_v = z2_rank(v_, n_);
    summary.certified = summary.form_matches && summary.rank_omega == n_ && summary.rank_v == g_;
    if (!summary.certified) return false;
    // A class x = alpha Z (Z: the basis classes) is a handle iff V(x, .) = alpha V_B = 0, a
    // tunnel iff V(., x) = alpha V_B^T = 0: the basis's echelon form carries, per row, its
    // images under V_B and V_B^T, so reducing x to zero sums alpha V_B and alpha V_B^T.
    coordinates_ = Z2Echelon(n_, 2);
    for (int i = 0; i < n_; ++i)
      if (!coordinates_.add(*basis_classes[i], {v_[i], vt_[i]}))
        throw Error(ErrorKind::Internal, cname_ + ": linking: the candidate basis is singular");
    return true;
  }

  // Greedy by length within each space, completed from a basis of the space where no
  // candidate gave a class.
  std::vector<Chosen> select(int& completed) {
    std::vector<Chosen> chosen;
    Z2Echelon handles(n_), tunnels(n_);
    std::vector<Z2Vec> images;
    for_each_in_pool([&](const Candidate& cand, ClassInfo& info) {
      if (handles.size() == g_ && tunnels.size() == g_) return false;
      if (info.spaces < 0) {
        Z2Vec rest = info.x;
        images.assign(2, {});
        if (!coordinates_.reduce(rest, &images))
          throw Error(ErrorKind::Internal, cname_ + ": linking: a class outside the basis's span");
        info.spaces = static_cast<std::int8_t>((images[0].empty() ? 1 : 0) | (images[1].empty() ? 2 : 0));
      }
      if (handles.size() < g_ && (info.spaces & 1) && handles.add(info.x))
        chosen.push_back({LoopKind::Handle, &cand, {}});
      else if (tunnels.size() < g_ && (info.spaces & 2) && tunnels.add(info.x))
        chosen.push_back({LoopKind::Tunnel, &cand, {}});
      return true;
    });
    completed = 0;
    for (LoopKind kind : {LoopKind::Handle, LoopKind::Tunnel}) {
      Z2Echelon& have = kind == LoopKind::Handle ? handles : tunnels;
      if (have.size() == g_) continue;
      // The space is the left kernel of V_B (handles) or of V_B^T (tunnels) in basis
      // coefficients alpha: the combinations of its rows that sum to zero.
      const std::vector<Z2Vec>& form = kind == LoopKind::Handle ? v_ : vt_;
      Z2Echelon rows(n_, 1);
      std::vector<Z2Vec> alpha;
      for (int i = 0; i < n_ && have.size() < g_; ++i) {
        if (rows.add(form[i], {Z2Vec{i}}, &alpha)) continue;
        if (have.add(basis_sum_class(alpha[0]))) {
          chosen.push_back({kind, nullptr, alpha[0]});
          ++completed;
        }
      }
      if (have.size() != g_)
        throw Error(ErrorKind::Internal, cname_ + ": linking: the " +
                                             std::string(loop_kind_name(kind)) +
                                             " space has dimension " + std::to_string(have.size()) +
                                             ", expected " + std::to_string(g_));
    }
    return chosen;
  }

  // The chosen classes as walks (local vertex ids), not yet shortened.
  std::vector<Loop> loops(const std::vector<Chosen>& chosen) {
    std::vector<const Candidate*> from;
    for (const Chosen& ch : chosen)
      if (ch.candidate) from.push_back(ch.candidate);
    const std::vector<std::vector<Index>> cand_walks = walks(from);
    std::vector<Loop> out(chosen.size());
    size_t next_cand = 0;
    for (size_t i = 0; i < chosen.size(); ++i) {
      Loop& loop = out[i];
      loop.kind = chosen[i].kind;
      loop.component = m_.component;
      loop.vertices = chosen[i].candidate ? cand_walks[next_cand++] : basis_sum_walk(chosen[i].alpha);
      loop.length = loop.unshortened_length = loop.death = walk_length(m_, loop.vertices);
    }
    return out;
  }

  // Shortens every loop within its class (in parallel).
  void shorten(std::vector<Loop>& loops) {
    std::vector<std::unique_ptr<LoopShortener>> shorteners(threads_);
    parallel_for(threads_, loops.size(), [&](size_t i, int t) {
      if (!shorteners[t])
        shorteners[t] = std::make_unique<LoopShortener>(m_, graph_, homology_, fingerprints_);
      loops[i].vertices = shorteners[t]->shorten(std::move(loops[i].vertices));
      loops[i].length = walk_length(m_, loops[i].vertices);
    });
  }

 private:
  // The coordinates of the sum of the basis cycles alpha picks.
  Z2Vec basis_sum_class(const Z2Vec& alpha) const {
    Z2Vec x, scratch;
    for (std::int32_t i : alpha) z2_add(x, classes_.at(basis_[i].key).x, scratch);
    return x;
  }
  // A closed walk along the sum of the basis cycles alpha picks.
  std::vector<Index> basis_sum_walk(const Z2Vec& alpha) const {
    std::vector<char> parity(m_.num_edges(), 0);
    for (std::int32_t i : alpha)
      for (Index e : basis_cycles_[i]) parity[e] ^= 1;
    std::vector<Index> edges;
    for (Index e = 0; e < m_.num_edges(); ++e)
      if (parity[e]) edges.push_back(e);
    return cycle_to_walk(m_, homology_, edges);
  }

  const ComponentMesh& m_;
  const LinkingOptions& o_;
  std::string cname_;
  SurfaceHomology homology_;
  SurfaceGraph graph_;
  int g_, n_, threads_;
  std::vector<std::uint64_t> fingerprints_;  // per edge (loops/surface_homology.hpp)
  std::vector<std::unique_ptr<TreeSearch>> search_;  // one per thread
  std::vector<Root> roots_;
  std::vector<double> reach_;  // per vertex: the largest radius of a tree from it so far
  // Per root: its whole tree (TreeSearch::parents) where the spread roots' trees fit in
  // kKeptTreeBytes, so that walks need no search; else empty.
  std::vector<std::vector<std::uint8_t>> kept_;
  bool keep_trees_ = true;
  std::unordered_map<std::uint64_t, Candidate> best_;  // by class fingerprint
  std::vector<std::unordered_map<std::uint64_t, Candidate>> local_;  // per thread, merged into best_
  std::vector<Candidate> pool_;  // best_ by length
  std::vector<std::vector<size_t>> by_root_;  // per root: its candidates' places in pool_
  // A class met by selection: its coordinates, and (once known, after certify) whether it
  // lies in the handle space (bit 0) and the tunnel space (bit 1).
  struct ClassInfo {
    Z2Vec x;
    std::int8_t spaces = -1;
  };
  std::unordered_map<std::uint64_t, ClassInfo> classes_;  // by fingerprint (for_each_in_pool)
  std::vector<Candidate> basis_;
  std::vector<std::vector<Index>> basis_cycles_;
  std::vector<Z2Vec> v_, vt_;  // the basis's linking form V_B and its transpose
  Z2Echelon coordinates_{0, 2};
};

double total_length(const std::vector<Loop>& loops, LoopKind kind) {
  double s = 0;
  for (const Loop& l : loops)
    if (l.kind == kind) s += l.length;
  return s;
}

// Roots on and near the loops found so far, with balls just large enough to see every
// candidate through them that is no longer than the loop: the shortest loop of a class
// passes through its own vertices, and it is near the loop found (a loop around a tube
// slides along it to the tube's thinnest place). `on` evenly spaced vertices of the loop,
// and `near` vertices of the band within a quarter of its length (farthest-point sampled).
std::vector<Root> roots_near(const ComponentMesh& m, TreeSearch& search,
                             const std::vector<Loop>& loops, int on, int near) {
  std::vector<Root> roots;
  std::vector<std::vector<Root>> nearby(loops.size());
  for (size_t li = 0; li < loops.size(); ++li) {
    const Loop& l = loops[li];
    const size_t n = l.vertices.size();
    const size_t k = std::min<size_t>(n, static_cast<size_t>(on));
    for (size_t i = 0; i < k; ++i) roots.push_back({l.vertices[i * n / k], l.length / 2});
    if (near <= 0) continue;
    // The band: the vertices within a quarter of the loop's length of it.
    search.run(l.vertices.data(), l.vertices.size(), l.length / 4);
    const std::vector<Index>& band = search.order();
    // Farthest-point sampling of the band by its distance to the loop and the picks.
    std::vector<double> spread(band.size());
    for (size_t i = 0; i < band.size(); ++i) spread[i] = search.dist(band[i]);
    for (int pick = 0; pick < near && !band.empty(); ++pick) {
      size_t best = 0;
      for (size_t i = 1; i < band.size(); ++i)
        if (spread[i] > spread[best]) best = i;
      if (spread[best] <= 0) break;
      const Point& p = m.points[band[best]];
      nearby[li].push_back({band[best], l.length / 2});
      for (size_t i = 0; i < band.size(); ++i) {
        const Point& q = m.points[band[i]];
        const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
        spread[i] = std::min(spread[i], std::sqrt(dx * dx + dy * dy + dz * dz));
      }
    }
  }
  // Then the band roots, the loops taking turns (a budget may stop the list).
  for (size_t pick = 0;; ++pick) {
    bool any = false;
    for (const auto& list : nearby)
      if (pick < list.size()) roots.push_back(list[pick]), any = true;
    if (!any) break;
  }
  return roots;
}

// Settled vertices of the spread roots' trees, in all (per 64 classes: a candidate's
// class takes a word per 64).
constexpr double kRootBudget = 1.5e6;
// Memory for the spread roots' trees, a byte per vertex each (ComponentSolver::kept_).
constexpr size_t kKeptTreeBytes = size_t{512} << 20;
// From this genus on, covering roots too (ComponentSolver::add_covering_roots).
constexpr int kCoveringGenus = 256;
// ... and then only this many whole trees: they are there for the long classes (one tree's
// candidates span H1), the covering roots give the short ones.
constexpr int kCoveringSpreadRoots = 8;

ComponentLoops run_component(const Surface& surface, Index c, const std::string& name,
                             const LinkingOptions& options) {
  const SurfaceComponent& sc = surface.components[c];
  ComponentLoops out = component_counts(sc, c);
  if (sc.genus == 0) return out;
  const std::string cname = name + " (component " + std::to_string(c) + ")";
  auto say = [&](const std::string& s) {
    if (options.progress) options.progress(cname + ": " + s);
  };
  const int g = sc.genus;

  auto t0 = Clock::now();
  ComponentMesh mesh = extract_component(surface, c);
  // The push-off goes to the side the triangles' normals point to: make that the outside.
  if (!wound_outward(mesh, cname)) {
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
      reverse_winding(mesh.triangles[t], mesh.triangle_edges[t]);
  }
  // The linking form is that of an embedded surface: check it, exactly (CGAL), on a second
  // thread while the loops are found (TetGen finds intersections for HanTun).
  std::vector<std::pair<Index, Index>> crossing;
  double check_seconds = 0;
  auto check_embedded = [&] {
    const auto tc = Clock::now();
    crossing = self_intersecting_pairs(mesh.points, mesh.triangles, 1);
    check_seconds = seconds_since(tc);
  };
  std::thread checker;
  if (!options.assume_embedded) {
    if (options.threads > 1)
      checker = std::thread(check_embedded);
    else
      check_embedded();
  }
  struct Joiner {
    std::thread& t;
    ~Joiner() {
      if (t.joinable()) t.join();
    }
  } joiner{checker};
  auto refuse_if_not_embedded = [&] {
    if (checker.joinable()) checker.join();
    if (!options.assume_embedded) out.seconds["self-intersection-test"] = check_seconds;
    refuse_if_crossing(crossing, mesh.triangles, mesh.global_vertex, cname);
  };
  ComponentSolver solver(mesh, options, cname);
  out.seconds["surface"] = seconds_since(t0);

  // Candidates from spread roots with whole trees.
  t0 = Clock::now();
  // As many whole trees as fit in a budget of settled vertices (small meshes: hundreds of
  // roots, the greedy over nearly all of Erickson-Whittlesey's candidates) and 64 per
  // handle (a genus-1 mesh needs no more), at least 8 + 2g up to 64.
  const Index nv = mesh.num_vertices();
  const bool covering = g >= kCoveringGenus && !options.roots;
  const int k = options.roots ? *options.roots
                    : covering ? kCoveringSpreadRoots
                               : static_cast<int>(std::clamp<double>(
                          std::min<double>(kRootBudget / std::max<Index>(1, nv) / ((2 * g + 63) / 64),
                                           64.0 * (g + 1)),
                          std::min(64, 8 + 2 * g), 1024));
  std::vector<Root> spread;
  for (Index v : spread_roots(mesh, k)) spread.push_back({v, kInfinity});
  say("candidate loops from " + std::to_string(spread.size()) + " roots (genus " +
      std::to_string(g) + ")");
  solver.keep_whole_trees(spread.size() * static_cast<size_t>(nv) <= kKeptTreeBytes);
  solver.add_roots(spread);
  out.seconds["candidates"] = seconds_since(t0);
  if (covering) {
    t0 = Clock::now();
    solver.add_covering_roots(1.5, static_cast<std::int64_t>(8.0 * nv / g) + 1000);
    out.seconds["covering-roots"] = seconds_since(t0);
  }

  t0 = Clock::now();
  out.linking.used = true;
  bool certified = solver.certify(out.linking);
  if (options.fail_certificates) certified = out.linking.certified = false;
  out.seconds["linking-form"] = seconds_since(t0);
  if (!certified) {
    refuse_if_not_embedded();
    const LinkingSummary& ls = out.linking;
    std::string why = std::string(ls.form_matches ? "" : "V + V^T differs from the intersection "
                                                         "form; ") +
                      "rank of the intersection form " + std::to_string(ls.rank_omega) +
                      " (2g = " + std::to_string(2 * g) + "), rank V " + std::to_string(ls.rank_v) +
                      " (g = " + std::to_string(g) + ")";
    say("linking certificate failed (" + why + "); computing this component by HanTun");
    ComponentLoops h = compute_component_hantun(surface, c, name, options.hantun);
    h.linking = out.linking;
    h.linking.fallback = why;
    for (const auto& [stage, s] : out.seconds) h.seconds["linking-" + stage] = s;
    return h;
  }

  t0 = Clock::now();
  int completed = 0;
  std::vector<Loop> loops = solver.loops(solver.select(completed));
  out.linking.completed = completed;
  out.seconds["select"] = seconds_since(t0);

  // Refinement: roots on the loops found, then select again; per kind, the shorter total
  // stands (both are bases of the same space).
  t0 = Clock::now();
  const int per_loop = g <= 16 ? 8 : 4;
  // Work for the refinement's trees: a third of the spread roots' budget, 4 trees of the
  // whole surface, or 20000 settled vertices per loop, whichever is most (a high genus has many
  // short loops, each with small balls).
  std::int64_t refine_budget =
      static_cast<std::int64_t>(std::max({kRootBudget / 3, 4.0 * nv, 2e4 * 2 * g}));
  for (int round = 0; options.refine && round < 8 && refine_budget > 0; ++round) {
    // (vertex ids are still local)
    refine_budget -= solver.add_roots(
        roots_near(mesh, solver.search(), loops, per_loop, g <= 16 ? 24 : 0), refine_budget);
    int completed_again = 0;
    std::vector<Loop> again = solver.loops(solver.select(completed_again));
    bool better = false;
    for (LoopKind kind : {LoopKind::Handle, LoopKind::Tunnel})
      if (total_length(again, kind) < total_length(loops, kind) - 1e-12 * total_length(loops, kind)) {
        std::erase_if(loops, [&](const Loop& l) { return l.kind == kind; });
        for (const Loop& l : again)
          if (l.kind == kind) loops.push_back(l);
        better = true;
      }
    if (!better) break;
  }
  out.seconds["refine"] = seconds_since(t0);
  t0 = Clock::now();
  if (options.shorten) solver.shorten(loops);
  out.seconds["shorten"] = seconds_since(t0);
  out.linking.roots = solver.roots();
  out.linking.candidate_classes = solver.classes();

  // Handles first, then tunnels, each by length.
  std::stable_sort(loops.begin(), loops.end(), [](const Loop& a, const Loop& b) {
    return a.kind != b.kind ? a.kind < b.kind : a.length < b.length;
  });
  refuse_if_not_embedded();
  for (Loop& l : loops)
    for (Index& v : l.vertices) v = mesh.global_vertex[v];
  out.loops = std::move(loops);
  out.volume_method = "none (linking form)";
  return out;
}

}  // namespace

ComponentLoops compute_component_linking(const Surface& surface, Index component,
                                         const std::string& name, const LinkingOptions& options) {
  return run_component(surface, component, name, options);
}

LoopSet compute_loops_linking(const Surface& surface, const std::string& name,
                              const LinkingOptions& options) {
  return each_component(static_cast<Index>(surface.components.size()),
                        [&](Index c) { return run_component(surface, c, name, options); });
}

}  // namespace htloops
