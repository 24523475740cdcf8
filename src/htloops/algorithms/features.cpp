#include "htloops/algorithms/features.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>

#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"

namespace htloops {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double distance(const Point& p, const Point& q) {
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

// Length of the level set {dist = level} inside triangle t (dist linear on it).
double level_length(const std::vector<Point>& p, const Triangle& t, const double* d, double level) {
  Point hits[3];
  int n = 0;
  for (int k = 0; k < 3 && n < 2; ++k) {
    const double a = d[k], b = d[(k + 1) % 3];
    if ((a <= level) == (b <= level) || !std::isfinite(a) || !std::isfinite(b)) continue;
    const double s = (level - a) / (b - a);
    const Point& pa = p[t[k]];
    const Point& pb = p[t[(k + 1) % 3]];
    hits[n++] = {pa[0] + s * (pb[0] - pa[0]), pa[1] + s * (pb[1] - pa[1]), pa[2] + s * (pb[2] - pa[2])};
  }
  return n == 2 ? distance(hits[0], hits[1]) : 0.0;
}

// Compressed rows (CSR): the items of row v are items[begin[v] .. begin[v + 1]).
struct Adjacency {
  std::vector<Index> begin, items;
};

// Vertex -> incident triangles, in triangle order: the triangles a sweep's front crosses.
Adjacency vertex_triangles(const std::vector<Triangle>& T, Index nv) {
  const Index nt = static_cast<Index>(T.size());
  Adjacency a;
  a.begin.assign(nv + 1, 0);
  for (const Triangle& t : T)
    for (Index v : t) ++a.begin[v + 1];
  for (Index v = 0; v < nv; ++v) a.begin[v + 1] += a.begin[v];
  a.items.resize(a.begin[nv]);
  std::vector<Index> fill(a.begin.begin(), a.begin.end() - 1);
  for (Index t = 0; t < nt; ++t)
    for (Index v : T[t]) a.items[fill[v]++] = t;
  return a;
}

// Vertex -> neighbours along the surface's edges, in edge order: the sweep's graph.
Adjacency vertex_neighbours(const std::vector<Edge>& edges, Index nv) {
  Adjacency a;
  a.begin.assign(nv + 1, 0);
  for (const Edge& e : edges) {
    ++a.begin[e[0] + 1];
    ++a.begin[e[1] + 1];
  }
  for (Index v = 0; v < nv; ++v) a.begin[v + 1] += a.begin[v];
  a.items.resize(a.begin[nv]);
  std::vector<Index> fill(a.begin.begin(), a.begin.end() - 1);
  for (const Edge& e : edges) {
    a.items[fill[e[0]]++] = e[1];
    a.items[fill[e[1]]++] = e[0];
  }
  return a;
}

// The per-vertex state of one loop's two-sided sweep, kept across loops so that each loop
// resets only the vertices it touched (no O(V) work or allocation per loop).
struct Sweep {
  std::vector<double> dist;
  std::vector<std::int8_t> side;  // 0 / 1: which side of the loop; 2: on the loop
  std::vector<Index> touched;
  using Item = std::pair<double, Index>;
  using Heap = std::priority_queue<Item, std::vector<Item>, std::greater<>>;

  explicit Sweep(Index nv) : dist(nv, kInf), side(nv, -1) {}

  void reset() {
    for (Index v : touched) {
      dist[v] = kInf;
      side[v] = -1;
    }
    touched.clear();
  }
};

// Puts the loop's vertices at distance 0 and seeds the two sides from the triangles along
// it: the triangle left of a step a -> b (it contains the directed edge a b) is side 0, the
// one right of it side 1.
void seed_sides(const std::vector<Point>& V, const std::vector<Triangle>& T, const Adjacency& vt,
                const Loop& loop, Sweep& sw, Sweep::Heap& heap) {
  for (Index v : loop.vertices) {
    if (sw.side[v] == 2) continue;
    sw.dist[v] = 0;
    sw.side[v] = 2;
    sw.touched.push_back(v);
  }
  const size_t m = loop.vertices.size();
  for (size_t i = 0; i < m; ++i) {
    const Index a = loop.vertices[i], b = loop.vertices[(i + 1) % m];
    for (Index k = vt.begin[a]; k < vt.begin[a + 1]; ++k) {
      const Triangle& t = T[vt.items[k]];
      int ia = t[0] == a ? 0 : t[1] == a ? 1 : 2;
      int which = -1;
      if (t[(ia + 1) % 3] == b) which = 0;
      if (t[(ia + 2) % 3] == b) which = 1;
      if (which < 0) continue;
      const Index c = t[0] != a && t[0] != b ? t[0] : t[1] != a && t[1] != b ? t[1] : t[2];
      if (sw.side[c] == 2) continue;
      const double d = std::min(distance(V[a], V[c]), distance(V[b], V[c]));
      if (d < sw.dist[c]) {
        if (sw.dist[c] == kInf) sw.touched.push_back(c);
        sw.dist[c] = d;
        sw.side[c] = static_cast<std::int8_t>(which);
        heap.push({d, c});
      }
    }
  }
}

// The length of side sd's front: the level set at its radius over the triangles around the
// vertices touched so far (each triangle counted once, from its smallest vertex of the side).
double front_length(const std::vector<Point>& V, const std::vector<Triangle>& T,
                    const Adjacency& vt, const Sweep& sw, int sd, double radius) {
  double front = 0;
  for (Index u : sw.touched) {
    if (sw.side[u] != sd) continue;
    for (Index k = vt.begin[u]; k < vt.begin[u + 1]; ++k) {
      const Triangle& t = T[vt.items[k]];
      Index first = -1;
      for (Index x : t)
        if (sw.side[x] == sd && (first < 0 || x < first)) first = x;
      if (first != u) continue;
      double dd[3];
      for (int q = 0; q < 3; ++q)
        dd[q] = sw.side[t[q]] == sd || sw.side[t[q]] == 2 ? sw.dist[t[q]] : kInf;
      front += level_length(V, t, dd, radius);
    }
  }
  return front;
}

// Sweeps both sides from the seeds by Dijkstra; each side stops when its front is longer
// than `limit`. Returns how far each side went.
std::array<double, 2> sweep_sides(const std::vector<Point>& V, const std::vector<Triangle>& T,
                                  const Adjacency& vt, const Adjacency& adj, double limit,
                                  Sweep& sw, Sweep::Heap& heap) {
  bool stopped[2] = {false, false};
  std::array<double, 2> radius = {0, 0};
  size_t settled = 0;
  while (!heap.empty() && !(stopped[0] && stopped[1])) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > sw.dist[v] || sw.side[v] > 1) continue;
    if (stopped[sw.side[v]]) continue;
    radius[sw.side[v]] = d;
    ++settled;
    for (Index k = adj.begin[v]; k < adj.begin[v + 1]; ++k) {
      const Index w = adj.items[k];
      if (sw.side[w] == 2) continue;
      const double nd = d + distance(V[v], V[w]);
      if (nd < sw.dist[w]) {
        if (sw.dist[w] == kInf) sw.touched.push_back(w);
        sw.dist[w] = nd;
        sw.side[w] = sw.side[v];
        heap.push({nd, w});
      }
    }
    // Every few settled vertices, measure each side's front.
    if (settled % 16 == 0)
      for (int sd = 0; sd < 2; ++sd) {
        if (stopped[sd] || radius[sd] <= 0) continue;
        if (front_length(V, T, vt, sw, sd, radius[sd]) > limit) stopped[sd] = true;
      }
  }
  return radius;
}

// The faces of feature li: all three vertices within their side's radius. Each face goes
// to the feature whose loop is closest to it (best_face_dist), ties to the lower index.
void collect_faces(const std::vector<Point>& V, const std::vector<Triangle>& T,
                   const Adjacency& vt, const Sweep& sw, Index li, std::vector<Index>& face_seen,
                   std::vector<double>& best_face_dist, Feature& f, FeatureSet& out) {
  for (Index u : sw.touched)
    for (Index k = vt.begin[u]; k < vt.begin[u + 1]; ++k) {
      const Index t = vt.items[k];
      if (face_seen[t] == li) continue;
      face_seen[t] = li;
      bool inside = true;
      double far = 0;
      for (Index x : T[t]) {
        if (sw.side[x] == 2) continue;
        if (sw.side[x] < 0 || sw.dist[x] > f.radius[sw.side[x]]) inside = false;
        far = std::max(far, sw.dist[x]);
      }
      if (!inside) continue;
      f.faces.push_back(t);
      if (far < best_face_dist[t]) {
        best_face_dist[t] = far;
        out.face_label[t] = li;
      }
    }
  std::sort(f.faces.begin(), f.faces.end());
  for (Index t : f.faces) f.area += triangle_area(V[T[t][0]], V[T[t][1]], V[T[t][2]]);
}

}  // namespace

FeatureSet compute_features(const Surface& s, const LoopSet& set, const FeatureOptions& o) {
  const auto& V = s.mesh.vertices;
  const auto& T = s.mesh.triangles;
  const Index nv = static_cast<Index>(V.size());
  const Index nt = static_cast<Index>(T.size());
  const Adjacency vt = vertex_triangles(T, nv);
  const Adjacency adj = vertex_neighbours(s.edges, nv);

  FeatureSet out;
  out.face_label.assign(nt, -1);
  std::vector<double> best_face_dist(nt, kInf);
  const std::vector<Loop> loops = set.all_loops();
  Sweep sw(nv);
  std::vector<Index> face_seen(nt, -1);
  for (size_t li = 0; li < loops.size(); ++li) {
    const Loop& loop = loops[li];
    Feature f;
    f.loop = static_cast<Index>(li);
    f.kind = loop.kind;
    f.component = loop.component;
    f.loop_length = loop.length;
    sw.reset();
    Sweep::Heap heap;
    seed_sides(V, T, vt, loop, sw, heap);
    const std::array<double, 2> radius = sweep_sides(V, T, vt, adj, o.ratio * loop.length, sw, heap);
    f.radius[0] = radius[0];
    f.radius[1] = radius[1];
    collect_faces(V, T, vt, sw, static_cast<Index>(li), face_seen, best_face_dist, f, out);
    out.features.push_back(std::move(f));
  }
  return out;
}

}  // namespace htloops
