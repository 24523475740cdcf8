#include "htloops/topology/surface_homology.hpp"

#include <bit>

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
  words_ = std::max(1, (rank_ + 63) / 64);
  mask_.assign(static_cast<size_t>(ne) * words_, 0);

  // Bit j on the edges of d_j: l_j itself, and the cotree path between its faces, which is
  // the symmetric difference of both faces' paths to the root: the tree edge above face f
  // carries bit j iff exactly one of l_j's faces lies in f's subtree.
  std::vector<std::uint64_t> acc(static_cast<size_t>(nf) * words_, 0);
  for (int j = 0; j < rank_; ++j) {
    const Index e = leftover[j];
    const std::uint64_t bit = std::uint64_t{1} << (j % 64);
    mask_[static_cast<size_t>(e) * words_ + j / 64] ^= bit;
    acc[static_cast<size_t>(faces[e][0]) * words_ + j / 64] ^= bit;
    acc[static_cast<size_t>(faces[e][1]) * words_ + j / 64] ^= bit;
  }
  for (size_t q = order.size(); q-- > 1;) {
    const Index f = order[q];
    const Index e = parent_edge[f];
    const Index p = faces[e][0] == f ? faces[e][1] : faces[e][0];
    for (int w = 0; w < words_; ++w) {
      const std::uint64_t a = acc[static_cast<size_t>(f) * words_ + w];
      mask_[static_cast<size_t>(e) * words_ + w] = a;
      acc[static_cast<size_t>(p) * words_ + w] ^= a;
    }
  }
}

Bits SurfaceHomology::coordinates(const std::vector<Index>& edges) const {
  Bits out(words_, 0);
  for (Index e : edges)
    for (int w = 0; w < words_; ++w) out[w] ^= mask_[static_cast<size_t>(e) * words_ + w];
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
  const size_t ne = mask_.size() / words_;
  std::vector<std::uint64_t> fp(ne, 0);
  for (size_t e = 0; e < ne; ++e)
    for (int j = 0; j < rank_; ++j)
      if (mask_[e * words_ + j / 64] >> (j % 64) & 1) fp[e] ^= random[j];
  return fp;
}

bool Z2Basis::add(Bits v) {
  auto lead = [&](const Bits& b) {
    for (int w = words_; w-- > 0;)
      if (b[w]) return 64 * w + 63 - std::countl_zero(b[w]);
    return -1;
  };
  for (;;) {
    const int l = lead(v);
    if (l < 0) return false;
    bool reduced = false;
    for (size_t r = 0; r < rows_.size(); ++r)
      if (leads_[r] == l) {
        for (int w = 0; w < words_; ++w) v[w] ^= rows_[r][w];
        reduced = true;
        break;
      }
    if (!reduced) {
      leads_.push_back(l);
      rows_.push_back(std::move(v));
      return true;
    }
  }
}

}  // namespace htloops
