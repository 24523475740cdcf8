#include "htloops/complex/skeleton.hpp"

#include <algorithm>
#include <atomic>

#include "htloops/core/errors.hpp"
#include "htloops/util/side_by_side.hpp"
#include "htloops/complex/surface_lookup.hpp"

namespace htloops {

Index Skeleton::find_edge(Index a, Index b) const {
  if (a > b) std::swap(a, b);
  const auto first = edges.begin() + edge_begin[a];
  const auto last = edges.begin() + edge_begin[a + 1];
  auto it = std::lower_bound(first, last, Edge{a, b});
  return it != last && (*it)[1] == b ? static_cast<Index>(it - edges.begin()) : -1;
}

Skeleton build_skeleton(const VolumeComplex& k, const ComponentMesh& mesh, int threads) {
  Skeleton s;
  const Index np = static_cast<Index>(k.points.size());
  // Edges: the six of every tet, bucketed by lower endpoint, then sorted and made unique.
  std::vector<Index> count(np + 1, 0);
  static constexpr int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (const Tet& t : k.tets)
    for (const auto& p : pairs) ++count[std::min(t[p[0]], t[p[1]]) + 1];
  for (Index v = 0; v < np; ++v) count[v + 1] += count[v];
  std::vector<Index> upper(count[np]);
  {
    std::vector<Index> fill(count.begin(), count.end() - 1);
    for (const Tet& t : k.tets)
      for (const auto& p : pairs) {
        const Index a = std::min(t[p[0]], t[p[1]]), b = std::max(t[p[0]], t[p[1]]);
        upper[fill[a]++] = b;
      }
  }
  s.edge_begin.assign(np + 1, 0);
  for (Index a = 0; a < np; ++a) {
    auto first = upper.begin() + count[a], last = upper.begin() + count[a + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    for (auto it = first; it != last; ++it) s.edges.push_back({a, *it});
    s.edge_begin[a + 1] = static_cast<Index>(s.edges.size());
  }
  upper.clear();
  upper.shrink_to_fit();

  const Index ne = static_cast<Index>(s.edges.size());
  s.surface_edge.assign(ne, -1);
  s.edge_side.assign(ne, -1);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index ke = s.find_edge(mesh.edges[e][0], mesh.edges[e][1]);
    if (ke < 0) throw Error(ErrorKind::Internal, "a surface edge is not an edge of the volume");
    s.surface_edge[ke] = e;
    s.edge_side[ke] = kSurface;
  }

  const Index nt = static_cast<Index>(k.tets.size());
  if (k.surface_faces.size() != k.tets.size())
    throw Error(ErrorKind::Internal, "a volume complex without its surface faces (label_sides)");
  // Triangles: each non-surface face once (at its tet of smaller id), per side, in tet
  // order. With two threads each takes half of the tets; the halves are joined in order,
  // so the result is the same. A non-surface edge lies inside I or inside O, so all its
  // triangles give it the same side: the threads may label an edge both, with one value.
  auto faces = [&](Index first, Index last, std::vector<SkeletonTriangle>* out) {
    for (Index t = first; t < last; ++t)
      for (int i = 0; i < 4; ++i) {
        const Index u = k.neighbors[t][i];
        if (u != -1 && u < t) continue;
        if ((k.surface_faces[t] >> i) & 1) continue;
        const Triangle f = face_of_tet(k.tets[t], i);
        const std::int8_t side = k.inside[t];
        SkeletonTriangle tri{{s.find_edge(f[0], f[1]), s.find_edge(f[1], f[2]),
                              s.find_edge(f[0], f[2])},
                             t, u};
        for (Index e : tri.edges) {
          std::atomic_ref<std::int8_t> label(s.edge_side[e]);
          if (label.load(std::memory_order_relaxed) != kSurface)
            label.store(side, std::memory_order_relaxed);
        }
        out[side].push_back(tri);
      }
  };
  if (threads > 1 && nt >= 4096) {
    std::vector<SkeletonTriangle> second[2];
    run_side_by_side([&] { faces(0, nt / 2, s.triangles); }, [&] { faces(nt / 2, nt, second); });
    for (int side : {0, 1})
      s.triangles[side].insert(s.triangles[side].end(), second[side].begin(), second[side].end());
  } else {
    faces(0, nt, s.triangles);
  }
  return s;
}

}  // namespace htloops
