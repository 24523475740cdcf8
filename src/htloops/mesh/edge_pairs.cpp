#include "htloops/mesh/edge_pairs.hpp"

#include <algorithm>
#include <utility>

namespace htloops::mesh_detail {

EdgePairing pair_edges(const std::vector<Triangle>& triangles, bool edge_ids) {
  const Index nt = static_cast<Index>(triangles.size());
  // The order of std::sort on (a, b, tri), in linear time but for high-valence vertices: a
  // counting sort on a, then each a's few records by b (records are placed in tri order,
  // and a stable sort keeps it).
  Index nv = 0;
  for (const Triangle& f : triangles)
    for (const Index v : f) nv = std::max(nv, v + 1);
  std::vector<Index> bucket(static_cast<size_t>(nv) + 1, 0);
  for (const Triangle& f : triangles)
    for (int i = 0; i < 3; ++i) ++bucket[std::min(f[i], f[(i + 1) % 3]) + 1];
  for (Index v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
  std::vector<HalfEdgeRecord> rec(3 * static_cast<size_t>(nt));
  {
    std::vector<Index> fill(bucket.begin(), bucket.end() - 1);
    for (Index t = 0; t < nt; ++t)
      for (std::int8_t i = 0; i < 3; ++i) {
        const Index a = triangles[t][i], b = triangles[t][(i + 1) % 3];
        rec[fill[std::min(a, b)]++] = {std::min(a, b), std::max(a, b), t, i};
      }
  }
  for (Index v = 0; v < nv; ++v) {
    const auto first = rec.begin() + bucket[v], last = rec.begin() + bucket[v + 1];
    if (last - first > 32) {
      std::sort(first, last);
      continue;
    }
    for (auto it = first + (first != last ? 1 : 0); it < last; ++it)  // insertion sort on b
      for (auto j = it; j > first && j->b < (j - 1)->b; --j) std::iter_swap(j, j - 1);
  }
  EdgePairing p;
  if (edge_ids) {
    p.triangle_edges.assign(nt, {-1, -1, -1});
    p.edges.reserve(rec.size() / 2);
  }
  p.adjacent.reserve(rec.size() / 2);
  for (size_t i = 0; i < rec.size();) {
    size_t j = i;
    while (j < rec.size() && rec[j].a == rec[i].a && rec[j].b == rec[i].b) ++j;
    if (edge_ids) {
      const Index e = static_cast<Index>(p.edges.size());
      p.edges.push_back({rec[i].a, rec[i].b});
      for (size_t k = i; k < j; ++k) p.triangle_edges[rec[k].tri][rec[k].corner] = e;
    }
    if (j - i == 1) {
      if (p.boundary_edges++ == 0) p.first_boundary = rec[i];
    } else if (j - i > 2) {
      if (p.nonmanifold_edges++ == 0) {
        p.first_nonmanifold = rec[i];
        p.first_nonmanifold_faces = static_cast<Index>(j - i);
      }
      p.nonmanifold.emplace_back(rec.begin() + static_cast<std::ptrdiff_t>(i),
                                 rec.begin() + static_cast<std::ptrdiff_t>(j));
    } else {
      p.adjacent.push_back({rec[i].tri, rec[i].corner, rec[i + 1].tri, rec[i + 1].corner});
    }
    i = j;
  }
  return p;
}

UnionFind fan_corners(const std::vector<Triangle>& triangles,
                      const std::vector<AdjacentPair>& adjacent) {
  UnionFind corners(3 * static_cast<Index>(triangles.size()));
  for (const AdjacentPair& p : adjacent) {
    const Triangle& f1 = triangles[p[0]];
    const Triangle& f2 = triangles[p[2]];
    for (int k = 0; k < 2; ++k) {  // both endpoints of the shared edge
      const Index v = f1[(p[1] + k) % 3];
      const int c2 = f2[0] == v ? 0 : (f2[1] == v ? 1 : 2);
      corners.unite(3 * p[0] + (p[1] + k) % 3, 3 * p[2] + c2);
    }
  }
  return corners;
}

Orientation orient_components(const std::vector<Triangle>& triangles,
                              const std::vector<AdjacentPair>& adjacent) {
  const Index nt = static_cast<Index>(triangles.size());
  Orientation o;
  std::vector<Index> begin(nt + 1, 0);
  for (const AdjacentPair& p : adjacent) {
    ++begin[p[0] + 1];
    ++begin[p[2] + 1];
  }
  for (Index t = 0; t < nt; ++t) begin[t + 1] += begin[t];
  // Neighbour triangle and whether the shared edge runs the same way in both (=> flip).
  std::vector<std::pair<Index, bool>> next(begin[nt]);
  {
    std::vector<Index> fill(begin.begin(), begin.end() - 1);
    for (const AdjacentPair& p : adjacent) {
      const bool same = triangles[p[0]][p[1]] == triangles[p[2]][p[3]];
      o.inconsistent_edges += same ? 1 : 0;
      next[fill[p[0]]++] = {p[2], same};
      next[fill[p[2]]++] = {p[0], same};
    }
  }

  o.component_of_triangle.assign(nt, -1);
  std::vector<std::int8_t> flip(nt, 0);
  for (Index seed = 0; seed < nt; ++seed) {
    if (o.component_of_triangle[seed] != -1) continue;
    const Index c = static_cast<Index>(o.components.size());
    o.components.emplace_back(1, seed);
    std::vector<Index>& queue = o.components.back();
    o.component_of_triangle[seed] = c;
    for (size_t q = 0; q < queue.size(); ++q) {
      const Index t = queue[q];
      for (Index k = begin[t]; k < begin[t + 1]; ++k) {
        const auto [u, same] = next[k];
        const std::int8_t want = static_cast<std::int8_t>(flip[t] ^ (same ? 1 : 0));
        if (o.component_of_triangle[u] == -1) {
          o.component_of_triangle[u] = c;
          flip[u] = want;
          queue.push_back(u);
        } else if (flip[u] != want) {
          o.conflict_seed = seed;
          o.conflict_a = t;
          o.conflict_b = u;
          return o;
        }
      }
    }
  }

  // Keep the winding of the majority of each component; re-wind the others.
  o.rewind.assign(nt, 0);
  for (const std::vector<Index>& tris : o.components) {
    Index flipped = 0;
    for (const Index t : tris) flipped += flip[t];
    const bool invert = 2 * flipped > static_cast<Index>(tris.size());
    for (const Index t : tris)
      if ((flip[t] != 0) != invert) {
        o.rewind[t] = 1;
        ++o.rewound;
      }
  }
  return o;
}

std::vector<std::pair<Triangle, Index>> sorted_face_keys(const std::vector<Triangle>& triangles) {
  std::vector<std::pair<Triangle, Index>> keys(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    Triangle k = triangles[t];
    std::sort(k.begin(), k.end());
    keys[t] = {k, static_cast<Index>(t)};
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace htloops::mesh_detail
