#include "htloops/topology/surface_homology.hpp"

#include <algorithm>

#include "htloops/core/errors.hpp"

namespace htloops {

SurfaceHomology::SurfaceHomology(const ComponentMesh& m) {
  const Index nv = m.num_vertices();
  const Index ne = m.num_edges();
  const Index nf = static_cast<Index>(m.triangles.size());

  // Primal spanning tree by breadth-first search.
  std::vector<Index> vbegin(nv + 1, 0);
  for (const Edge& e : m.edges) {
    ++vbegin[e[0] + 1];
    ++vbegin[e[1] + 1];
  }
  for (Index v = 0; v < nv; ++v) vbegin[v + 1] += vbegin[v];
  std::vector<Index> vadj(vbegin[nv]);
  {
    std::vector<Index> fill(vbegin.begin(), vbegin.end() - 1);
    for (Index e = 0; e < ne; ++e) {
      vadj[fill[m.edges[e][0]]++] = e;
      vadj[fill[m.edges[e][1]]++] = e;
    }
  }
  std::vector<char> in_tree(ne, 0), seen(nv, 0);
  std::vector<Index> queue{0};
  seen[0] = 1;
  for (size_t q = 0; q < queue.size(); ++q) {
    const Index v = queue[q];
    for (Index k = vbegin[v]; k < vbegin[v + 1]; ++k) {
      const Index e = vadj[k];
      const Index w = m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0];
      if (!seen[w]) {
        seen[w] = 1;
        in_tree[e] = 1;
        queue.push_back(w);
      }
    }
  }

  // The two faces of each edge.
  std::vector<std::array<Index, 2>> faces(ne, {-1, -1});
  for (Index f = 0; f < nf; ++f)
    for (Index e : m.triangle_edges[f]) faces[e][faces[e][0] == -1 ? 0 : 1] = f;

  // Dual spanning tree over the edges not in T.
  std::vector<Index> parent_edge(nf, -1), order{0};
  std::vector<char> fseen(nf, 0), in_cotree(ne, 0);
  fseen[0] = 1;
  for (size_t q = 0; q < order.size(); ++q) {
    const Index f = order[q];
    for (Index e : m.triangle_edges[f]) {
      if (in_tree[e]) continue;
      const Index g = faces[e][0] == f ? faces[e][1] : faces[e][0];
      if (!fseen[g]) {
        fseen[g] = 1;
        in_cotree[e] = 1;
        parent_edge[g] = e;
        order.push_back(g);
      }
    }
  }

  std::vector<Index> leftover;
  for (Index e = 0; e < ne; ++e)
    if (!in_tree[e] && !in_cotree[e]) leftover.push_back(e);
  rank_ = static_cast<int>(leftover.size());
  if (rank_ != 2 * m.genus)
    throw Error(ErrorKind::Internal, "tree-cotree decomposition left " +
                                         std::to_string(rank_) + " edges, expected 2g = " +
                                         std::to_string(2 * m.genus));

  // Bit j on the edges of d_j: l_j itself, and the cotree path between its faces, which is
  // the symmetric difference of both faces' paths to the root: the tree edge above face f
  // carries bit j iff exactly one of l_j's faces lies in f's subtree. The sets are sparse
  // (a cocycle crosses few edges), so they are sorted index lists, summed up the cotree.
  std::vector<Z2Vec> acc(nf), mask(ne);
  for (int j = 0; j < rank_; ++j) {
    const Index e = leftover[j];
    mask[e].push_back(j);
    acc[faces[e][0]].push_back(j);  // j increases: the lists stay sorted
    acc[faces[e][1]].push_back(j);
  }
  Z2Vec scratch;
  for (size_t q = order.size(); q-- > 1;) {
    const Index f = order[q];
    const Index e = parent_edge[f];
    const Index p = faces[e][0] == f ? faces[e][1] : faces[e][0];
    z2_add(acc[p], acc[f], scratch);
    mask[e] = std::move(acc[f]);
  }
  begin_.assign(ne + 1, 0);
  for (Index e = 0; e < ne; ++e) begin_[e + 1] = begin_[e] + static_cast<std::int64_t>(mask[e].size());
  cocycles_.resize(begin_[ne]);
  for (Index e = 0; e < ne; ++e) {
    std::copy(mask[e].begin(), mask[e].end(), cocycles_.begin() + begin_[e]);
    Z2Vec().swap(mask[e]);
  }
}

Z2Vec SurfaceHomology::sparse_coordinates(const std::vector<Index>& edges) const {
  // Every edge's cocycles at once, sorted: an index is in the sum iff it occurs an odd number
  // of times (one sort, where adding edge by edge would merge the growing sum each time).
  Z2Vec all;
  for (Index e : edges) {
    const auto c = edge_cocycles(e);
    all.insert(all.end(), c.begin(), c.end());
  }
  std::sort(all.begin(), all.end());
  Z2Vec out;
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    while (j < all.size() && all[j] == all[i]) ++j;
    if ((j - i) % 2 == 1) out.push_back(all[i]);
    i = j;
  }
  return out;
}

std::vector<std::uint64_t> SurfaceHomology::edge_fingerprints() const {
  std::vector<std::uint64_t> random(rank_);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (auto& r : random) {  // splitmix64: fixed, so results are reproducible
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    r = z ^ (z >> 31);
  }
  const Index ne = static_cast<Index>(begin_.size()) - 1;
  std::vector<std::uint64_t> fp(ne, 0);
  for (Index e = 0; e < ne; ++e)
    for (std::int32_t j : edge_cocycles(e)) fp[e] ^= random[j];
  return fp;
}

}  // namespace htloops
