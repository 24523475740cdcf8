#include "htloops/hantun/geodesic_size.hpp"
#include "htloops/core/box.hpp"
#include "htloops/topology/surface_graph.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <thread>

namespace htloops {
namespace {


double dist2(const Point& p, const Point& q) {
  const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

std::vector<Index> closest_surface_vertex(const ComponentMesh& m, const VolumeComplex& k) {
  const Index n = m.num_vertices();
  const Index np = static_cast<Index>(k.points.size());
  std::vector<Index> rep(np);
  for (Index v = 0; v < n; ++v) rep[v] = v;
  if (np == n) return rep;
  // A uniform grid over the surface vertices, searched in growing shells of cells.
  const Box box = bounding_box(m.points);
  const Point& lo = box.lo;
  const int res = std::max(1, static_cast<int>(std::cbrt(static_cast<double>(n) / 4.0)));
  double cell = box.largest_side() / res;
  if (cell <= 0) cell = 1;
  auto cell_of = [&](const Point& p, int d) {
    return std::clamp(static_cast<int>((p[d] - lo[d]) / cell), 0, res - 1);
  };
  const size_t ncell = static_cast<size_t>(res) * res * res;
  std::vector<Index> begin(ncell + 1, 0), items(n);
  auto index = [&](int x, int y, int z) { return (static_cast<size_t>(z) * res + y) * res + x; };
  for (Index v = 0; v < n; ++v)
    ++begin[index(cell_of(m.points[v], 0), cell_of(m.points[v], 1), cell_of(m.points[v], 2)) + 1];
  for (size_t c = 0; c < ncell; ++c) begin[c + 1] += begin[c];
  {
    std::vector<Index> fill(begin.begin(), begin.end() - 1);
    for (Index v = 0; v < n; ++v)
      items[fill[index(cell_of(m.points[v], 0), cell_of(m.points[v], 1),
                       cell_of(m.points[v], 2))]++] = v;
  }
  for (Index p = n; p < np; ++p) {
    const Point& q = k.points[p];
    const int c[3] = {cell_of(q, 0), cell_of(q, 1), cell_of(q, 2)};
    // Distance from q to the grid's box, so that shells start counting from there.
    double outside = 0;
    for (int d = 0; d < 3; ++d) {
      const double e = std::max({lo[d] - q[d], q[d] - (lo[d] + res * cell), 0.0});
      outside += e * e;
    }
    double best = kInfinity;
    Index best_v = 0;
    for (int r = 0; r < res; ++r) {
      // Every point in shell r or beyond is at least (r - 1) cells away, and every point
      // of the grid at least as far as the grid's box.
      const double bound = std::max(std::sqrt(outside), std::max(0, r - 1) * cell);
      if (bound * bound > best) break;
      for (int z = c[2] - r; z <= c[2] + r; ++z)
        for (int y = c[1] - r; y <= c[1] + r; ++y)
          for (int x = c[0] - r; x <= c[0] + r; ++x) {
            if (std::max({std::abs(x - c[0]), std::abs(y - c[1]), std::abs(z - c[2])}) != r)
              continue;
            if (x < 0 || y < 0 || z < 0 || x >= res || y >= res || z >= res) continue;
            const size_t ci = index(x, y, z);
            for (Index j = begin[ci]; j < begin[ci + 1]; ++j) {
              const double d2 = dist2(q, m.points[items[j]]);
              if (d2 < best || (d2 == best && items[j] < best_v)) {
                best = d2;
                best_v = items[j];
              }
            }
          }
    }
    rep[p] = best_v;
  }
  return rep;
}


// The surface graph renumbered in breadth-first order: a search's frontier then lies in a
// few runs of memory, where the input order (e.g. an iso-surface's slices) scatters it
// over the whole surface; at a million vertices the searches are bound by cache misses
// (state, adjacency and two cache lines of landmark distances per vertex reached).
// rank[v] is v's new id, order[i] the vertex with new id i.
SurfaceGraph breadth_first(const SurfaceGraph& g, std::vector<Index>& rank,
                           std::vector<Index>& order) {
  const Index n = static_cast<Index>(g.begin.size()) - 1;
  rank.assign(n, -1);
  order.clear();
  order.reserve(n);
  for (Index root = 0; root < n; ++root) {
    if (rank[root] >= 0) continue;
    rank[root] = static_cast<Index>(order.size());
    order.push_back(root);
    for (size_t q = order.size() - 1; q < order.size(); ++q)
      for (Index k = g.begin[order[q]]; k < g.begin[order[q] + 1]; ++k)
        if (rank[g.to[k]] < 0) {
          rank[g.to[k]] = static_cast<Index>(order.size());
          order.push_back(g.to[k]);
        }
  }
  SurfaceGraph out;
  out.begin.assign(n + 1, 0);
  for (Index i = 0; i < n; ++i) out.begin[i + 1] = out.begin[i] + (g.begin[order[i] + 1] - g.begin[order[i]]);
  out.to.resize(g.to.size());
  out.from.resize(g.to.size());
  out.edge.resize(g.edge.size());
  out.length.resize(g.length.size());
  for (Index i = 0; i < n; ++i) {
    Index slot = out.begin[i];
    for (Index k = g.begin[order[i]]; k < g.begin[order[i] + 1]; ++k, ++slot) {
      out.from[slot] = i;
      out.to[slot] = rank[g.to[k]];
      out.edge[slot] = g.edge[k];
      out.length[slot] = g.length[k];
    }
  }
  return out;
}

struct SurfaceDistances::Impl {
  std::vector<Index> rank, order;  // breadth-first ids (see breadth_first)
  std::vector<Point> points;       // in breadth-first order
  SurfaceGraph graph;              // in breadth-first ids
  // Landmarks (farthest-point samples) and their distances to every vertex: by the
  // triangle inequality |d(L, u) - d(L, v)| <= d(u, v), a lower bound that, unlike the
  // Euclidean one, sees that a pair across a thin gap is far apart on the surface.
  // Stored as floats, interleaved per vertex (two cache lines for 32 landmarks); the
  // bound is shrunk by more than the float rounding so that it stays a lower bound.
  LandmarkTable landmarks;

  Impl(const ComponentMesh& mesh, int count) {
    graph = breadth_first(SurfaceGraph(mesh), rank, order);
    const Index n = mesh.num_vertices();
    points.resize(n);
    for (Index i = 0; i < n; ++i) points[i] = mesh.points[order[i]];
    landmarks = farthest_point_landmarks(graph, count);
  }
};

SurfaceDistances::SurfaceDistances(const ComponentMesh& mesh, int landmarks)
    : impl_(new Impl(mesh, landmarks)) {}

SurfaceDistances::~SurfaceDistances() { delete impl_; }

struct GeodesicSizer::Impl {
  const ComponentMesh& mesh;
  const Skeleton& skeleton;
  int threads;
  std::unique_ptr<SurfaceDistances> own_distances;
  const SurfaceDistances::Impl& distances;
  const SurfaceGraph& graph;
  const LandmarkTable& landmarks;
  const std::vector<Point>& points;           // surface vertices, in breadth-first ids
  std::vector<Index> rep;                     // closest surface vertex of every point (same ids)
  std::vector<std::pair<Index, Index>> pairs;  // distinct (u < v), sorted
  std::vector<Index> pair_of_edge;            // -1: endpoints share a surface vertex
  std::vector<double> answer;                 // exact distance, or +inf
  std::vector<double> searched_to;            // radius up to which the pair was searched
  int calls = 0;

  double landmark_bound(Index u, Index v) const { return landmarks.bound(u, v); }
  // wanted[i]: pair i is of one of `want`'s edges.
  std::vector<char> wanted_pairs(const std::vector<char>& want) const;
  std::vector<Index> todo(const std::vector<char>& wanted, double radius, bool mark);

  Impl(const ComponentMesh& m, const VolumeComplex& k, const Skeleton& sk, int t,
       const SurfaceDistances* given)
      : mesh(m),
        skeleton(sk),
        threads(t),
        own_distances(given ? nullptr : std::make_unique<SurfaceDistances>(m)),
        distances(given ? given->impl() : own_distances->impl()),
        graph(distances.graph),
        landmarks(distances.landmarks),
        points(distances.points),
        rep(closest_surface_vertex(m, k)) {
    for (Index& r : rep) r = distances.rank[r];  // searches run in breadth-first ids
    const Index ne = static_cast<Index>(sk.edges.size());
    for (Index e = 0; e < ne; ++e) {
      if (sk.edge_side[e] == kSurface) continue;
      Index u = rep[sk.edges[e][0]], v = rep[sk.edges[e][1]];
      if (u == v) continue;
      pairs.push_back({std::min(u, v), std::max(u, v)});
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    pair_of_edge.assign(ne, -1);
    for (Index e = 0; e < ne; ++e) {
      if (sk.edge_side[e] == kSurface) continue;
      Index u = rep[sk.edges[e][0]], v = rep[sk.edges[e][1]];
      if (u == v) continue;
      const auto key = std::make_pair(std::min(u, v), std::max(u, v));
      pair_of_edge[e] =
          static_cast<Index>(std::lower_bound(pairs.begin(), pairs.end(), key) - pairs.begin());
    }
    answer.assign(pairs.size(), kInfinity);
    searched_to.assign(pairs.size(), -1.0);
  }
};

GeodesicSizer::GeodesicSizer(const ComponentMesh& mesh, const VolumeComplex& complex,
                             const Skeleton& skeleton, int threads,
                             const SurfaceDistances* distances)
    : impl_(new Impl(mesh, complex, skeleton, threads, distances)) {}

GeodesicSizer::~GeodesicSizer() { delete impl_; }

double GeodesicSizer::lower_bound(Index e) const {
  const Index u = impl_->rep[impl_->skeleton.edges[e][0]];
  const Index v = impl_->rep[impl_->skeleton.edges[e][1]];
  if (u == v) return 0;
  const Index p = impl_->pair_of_edge[e];
  if (p >= 0 && std::isfinite(impl_->answer[p])) return impl_->answer[p];
  return std::max({std::sqrt(dist2(impl_->points[u], impl_->points[v])),
                   impl_->landmark_bound(u, v), p >= 0 ? impl_->searched_to[p] : 0.0});
}

// The pairs of `want`'s edges that a search up to `radius` must look at: not known
// exactly, searched to a smaller radius so far, and with no lower bound beyond the radius.
// Pairs whose lower bound passes the radius are marked as searched to it, if `mark`.
std::vector<char> GeodesicSizer::Impl::wanted_pairs(const std::vector<char>& want) const {
  const Index ne = static_cast<Index>(skeleton.edges.size());
  std::vector<char> wanted(pairs.size(), 0);
  for (Index e = 0; e < ne; ++e)
    if (want[e] && pair_of_edge[e] >= 0) wanted[pair_of_edge[e]] = 1;
  return wanted;
}

std::vector<Index> GeodesicSizer::Impl::todo(const std::vector<char>& wanted, double radius,
                                            bool mark) {
  std::vector<Index> out;
  for (size_t i = 0; i < pairs.size(); ++i) {
    if (!wanted[i] || std::isfinite(answer[i]) || searched_to[i] >= radius) continue;
    const auto [u, v] = pairs[i];
    if (dist2(points[u], points[v]) > radius * radius ||
        landmark_bound(u, v) > radius) {
      if (mark) searched_to[i] = radius;  // geodesic >= a lower bound > radius
      continue;
    }
    out.push_back(static_cast<Index>(i));
  }
  return out;
}

Index GeodesicSizer::pairs_to_search(const std::vector<char>& want, double radius) const {
  return static_cast<Index>(impl_->todo(impl_->wanted_pairs(want), radius, false).size());
}

Index GeodesicSizer::sample_stride(Index sources) {
  return sources < 2 ? 1 : std::clamp<Index>(sources / 256, 2, 16);
}

namespace {
// The landmark bound to one target, with its prefetch hint for AStarSearch.
struct ToTarget {
  const LandmarkTable& landmarks;
  Index target;
  double operator()(Index x) const { return landmarks.bound(x, target); }
  void prefetch(Index x) const { landmarks.prefetch(x); }
};
}  // namespace

bool GeodesicSizer::search(const std::vector<char>& want, double radius, GeodesicSizeStats* stats,
                           const SampleCheck& go_on) {
  Impl& im = *impl_;
  const std::vector<char> wanted = im.wanted_pairs(want);
  const std::vector<Index> todo = im.todo(wanted, radius, true);
  // Group by source (pairs are sorted by u, so todo is too).
  std::vector<Index> source_begin;
  for (size_t i = 0; i < todo.size(); ++i)
    if (i == 0 || im.pairs[todo[i]].first != im.pairs[todo[i - 1]].first)
      source_begin.push_back(static_cast<Index>(i));
  const Index nsources = static_cast<Index>(source_begin.size());
  source_begin.push_back(static_cast<Index>(todo.size()));
  std::vector<Index> targets(todo.size());
  for (size_t i = 0; i < todo.size(); ++i) targets[i] = im.pairs[todo[i]].second;
  std::vector<double> found(todo.size(), kInfinity);

  // The first call answers the many short pairs, where plain Dijkstra is cheapest; later
  // calls are left with pairs that were farther than the last radius.
  const bool goal_directed = im.calls++ > 0;
  // Searches the pairs of the sources in `list` (ids into source_begin) and keeps their
  // sizes; returns the vertices settled.
  auto run = [&](const std::vector<Index>& list) {
    std::atomic<size_t> next{0};
    std::atomic<std::int64_t> settled{0};
    auto worker = [&] {
      BoundedDijkstra dijkstra(im.graph);
      AStarSearch astar(im.graph);
      std::int64_t local = 0;
      for (;;) {
        const size_t first = next.fetch_add(16);
        if (first >= list.size()) break;
        const size_t last = std::min(list.size(), first + 16);
        for (size_t j = first; j < last; ++j) {
          const Index b = source_begin[list[j]], e = source_begin[list[j] + 1];
          const Index source = im.pairs[todo[b]].first;
          if (goal_directed && e - b <= 16) {  // far targets: one A* search each
            for (Index i = b; i < e; ++i) {
              found[i] = astar.run(source, targets[i], ToTarget{im.landmarks, targets[i]}, radius,
                                   &local);
            }
          } else {
            local += dijkstra.run(source, targets.data() + b, static_cast<size_t>(e - b), radius,
                                  found.data() + b);
          }
        }
      }
      settled += local;
    };
    const int nthreads =
        std::max(1, std::min<int>(im.threads, static_cast<int>(list.size() / 16 + 1)));
    std::vector<std::thread> pool;
    for (int t = 1; t < nthreads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    for (Index s : list)
      for (Index i = source_begin[s]; i < source_begin[s + 1]; ++i) {
        im.answer[todo[i]] = found[i];
        im.searched_to[todo[i]] = radius;
      }
    return settled.load();
  };
  auto pairs_of = [&](const std::vector<Index>& list) {
    Index n = 0;
    for (Index s : list) n += source_begin[s + 1] - source_begin[s];
    return n;
  };

  std::vector<Index> first, rest;  // the sample (or all) and the others
  const Index stride = go_on ? sample_stride(nsources) : 1;
  for (Index s = 0; s < nsources; ++s) (s % stride == 0 ? first : rest).push_back(s);
  GeodesicSizeStats done;
  done.settled = run(first);
  done.searched = pairs_of(first);
  done.sources = static_cast<Index>(first.size());
  const bool complete = !go_on || go_on(done, nsources);
  if (complete && !rest.empty()) {
    done.settled += run(rest);
    done.searched += pairs_of(rest);
    done.sources += static_cast<Index>(rest.size());
  }

  if (stats) {
    *stats = done;
    stats->queries = static_cast<Index>(std::count(wanted.begin(), wanted.end(), 1));
    stats->beyond_radius = 0;
    for (size_t i = 0; i < im.pairs.size(); ++i)
      stats->beyond_radius += wanted[i] && !std::isfinite(im.answer[i]);
  }
  return complete;
}

std::vector<double> GeodesicSizer::known_sizes(const std::vector<char>& want) const {
  const Impl& im = *impl_;
  const Index ne = static_cast<Index>(im.skeleton.edges.size());
  std::vector<double> size(ne, 0.0);
  for (Index e = 0; e < ne; ++e)
    if (want[e] && im.pair_of_edge[e] >= 0) size[e] = im.answer[im.pair_of_edge[e]];
  return size;
}

}  // namespace htloops
