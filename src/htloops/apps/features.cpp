#include "htloops/apps/features.hpp"

#include <algorithm>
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

}  // namespace

FeatureSet compute_features(const Surface& s, const LoopSet& set, const FeatureOptions& o) {
  const auto& V = s.mesh.vertices;
  const auto& T = s.mesh.triangles;
  const Index nv = static_cast<Index>(V.size());
  const Index nt = static_cast<Index>(T.size());
  // Vertex -> incident triangles, and vertex adjacency with lengths.
  std::vector<Index> vt_begin(nv + 1, 0), vt;
  for (const Triangle& t : T)
    for (Index v : t) ++vt_begin[v + 1];
  for (Index v = 0; v < nv; ++v) vt_begin[v + 1] += vt_begin[v];
  vt.resize(vt_begin[nv]);
  {
    std::vector<Index> fill(vt_begin.begin(), vt_begin.end() - 1);
    for (Index t = 0; t < nt; ++t)
      for (Index v : T[t]) vt[fill[v]++] = t;
  }
  std::vector<Index> adj_begin(nv + 1, 0), adj;
  for (const Edge& e : s.edges) {
    ++adj_begin[e[0] + 1];
    ++adj_begin[e[1] + 1];
  }
  for (Index v = 0; v < nv; ++v) adj_begin[v + 1] += adj_begin[v];
  adj.resize(adj_begin[nv]);
  {
    std::vector<Index> fill(adj_begin.begin(), adj_begin.end() - 1);
    for (const Edge& e : s.edges) {
      adj[fill[e[0]]++] = e[1];
      adj[fill[e[1]]++] = e[0];
    }
  }

  FeatureSet out;
  out.face_label.assign(nt, -1);
  std::vector<double> best_face_dist(nt, kInf);
  const std::vector<Loop> loops = set.all_loops();
  std::vector<double> dist(nv, kInf);
  std::vector<std::int8_t> side(nv, -1);  // 0 / 1: which side of the loop; 2: on the loop
  std::vector<Index> touched;
  std::vector<Index> face_seen(nt, -1);
  for (size_t li = 0; li < loops.size(); ++li) {
    const Loop& loop = loops[li];
    Feature f;
    f.loop = static_cast<Index>(li);
    f.kind = loop.kind;
    f.component = loop.component;
    f.loop_length = loop.length;
    for (Index v : touched) {
      dist[v] = kInf;
      side[v] = -1;
    }
    touched.clear();
    using Item = std::pair<double, Index>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    for (Index v : loop.vertices) {
      if (side[v] == 2) continue;
      dist[v] = 0;
      side[v] = 2;
      touched.push_back(v);
    }
    // Seed the two sides from the triangles along the loop: the triangle left of a step
    // a -> b (it contains the directed edge a b) is side 0, the one right of it side 1.
    const size_t m = loop.vertices.size();
    for (size_t i = 0; i < m; ++i) {
      const Index a = loop.vertices[i], b = loop.vertices[(i + 1) % m];
      for (Index k = vt_begin[a]; k < vt_begin[a + 1]; ++k) {
        const Triangle& t = T[vt[k]];
        int ia = t[0] == a ? 0 : t[1] == a ? 1 : 2;
        int which = -1;
        if (t[(ia + 1) % 3] == b) which = 0;
        if (t[(ia + 2) % 3] == b) which = 1;
        if (which < 0) continue;
        const Index c = t[0] != a && t[0] != b ? t[0] : t[1] != a && t[1] != b ? t[1] : t[2];
        if (side[c] == 2) continue;
        const double d = std::min(distance(V[a], V[c]), distance(V[b], V[c]));
        if (d < dist[c]) {
          if (dist[c] == kInf) touched.push_back(c);
          dist[c] = d;
          side[c] = static_cast<std::int8_t>(which);
          heap.push({d, c});
        }
      }
    }
    // Sweep both sides; each stops when its front is longer than ratio x loop length.
    bool stopped[2] = {false, false};
    double radius[2] = {0, 0};
    std::vector<Index> settled_since_check;
    size_t settled = 0;
    const double limit = o.ratio * loop.length;
    while (!heap.empty() && !(stopped[0] && stopped[1])) {
      const auto [d, v] = heap.top();
      heap.pop();
      if (d > dist[v] || side[v] > 1) continue;
      if (stopped[side[v]]) continue;
      radius[side[v]] = d;
      ++settled;
      for (Index k = adj_begin[v]; k < adj_begin[v + 1]; ++k) {
        const Index w = adj[k];
        if (side[w] == 2) continue;
        const double nd = d + distance(V[v], V[w]);
        if (nd < dist[w]) {
          if (dist[w] == kInf) touched.push_back(w);
          dist[w] = nd;
          side[w] = side[v];
          heap.push({nd, w});
        }
      }
      // Every few settled vertices, measure each side's front: the level set at its
      // current radius over the triangles around recently touched vertices.
      if (settled % 16 == 0) {
        for (int sd = 0; sd < 2; ++sd) {
          if (stopped[sd] || radius[sd] <= 0) continue;
          double front = 0;
          for (Index u : touched) {
            if (side[u] != sd) continue;
            for (Index k = vt_begin[u]; k < vt_begin[u + 1]; ++k) {
              const Triangle& t = T[vt[k]];
              // Count each triangle once: from its smallest vertex of this side.
              Index first = -1;
              for (Index x : t)
                if (side[x] == sd && (first < 0 || x < first)) first = x;
              if (first != u) continue;
              double dd[3];
              for (int q = 0; q < 3; ++q) dd[q] = side[t[q]] == sd || side[t[q]] == 2 ? dist[t[q]] : kInf;
              front += level_length(V, t, dd, radius[sd]);
            }
          }
          if (front > limit) stopped[sd] = true;
        }
      }
    }
    f.radius[0] = radius[0];
    f.radius[1] = radius[1];
    // Faces of the feature: all three vertices within their side's radius.
    for (Index u : touched)
      for (Index k = vt_begin[u]; k < vt_begin[u + 1]; ++k) {
        const Index t = vt[k];
        if (face_seen[t] == static_cast<Index>(li)) continue;
        face_seen[t] = static_cast<Index>(li);
        bool inside = true;
        double far = 0;
        for (Index x : T[t]) {
          if (side[x] == 2) continue;
          if (side[x] < 0 || dist[x] > radius[side[x]]) inside = false;
          far = std::max(far, dist[x]);
        }
        if (!inside) continue;
        f.faces.push_back(t);
        if (far < best_face_dist[t]) {
          best_face_dist[t] = far;
          out.face_label[t] = static_cast<Index>(li);
        }
      }
    std::sort(f.faces.begin(), f.faces.end());
    for (Index t : f.faces) f.area += triangle_area(V[T[t][0]], V[T[t][1]], V[T[t][2]]);
    out.features.push_back(std::move(f));
  }
  return out;
}

}  // namespace htloops
