// Z/2 homology coordinates of cycles on a closed surface, from a tree-cotree decomposition.
//
// A spanning tree T of the edge graph and a spanning tree C of the dual graph avoiding T
// leave 2g edges L. Each l in L closes a dual cycle d_l (l plus the path in C between its
// two faces); the d_l form a basis of H1, and the intersection pairing is non-degenerate,
// so the 2g numbers z . d_l (mod 2) are coordinates of the class of a cycle z: zero
// exactly for boundaries. Per edge we keep the bit set of the d_l that cross it, so the
// coordinates of z are the XOR over its edges (as sorted index lists: a cocycle crosses
// few edges, so the lists are short even at a genus of thousands). Independence of classes
// is Z2Echelon's (topology/z2.hpp). This stands in for the reduction of the
// surface part of the filtration (see docs/design.md).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "htloops/mesh/component_mesh.hpp"
#include "htloops/topology/z2.hpp"

namespace htloops {

class SurfaceHomology {
 public:
  explicit SurfaceHomology(const ComponentMesh& mesh);

  int rank() const { return rank_; }      // 2g
  // The coordinates of one edge: the d_l that cross it, increasing.
  std::span<const std::int32_t> edge_cocycles(Index e) const {
    return {cocycles_.data() + begin_[e], static_cast<size_t>(begin_[e + 1] - begin_[e])};
  }
  // Coordinates of the mod-2 sum of these edges (local edge ids).
  Z2Vec sparse_coordinates(const std::vector<Index>& edges) const;
  // A 64-bit linear fingerprint of each edge's coordinates (XOR of fixed random words per
  // basis bit): the fingerprint of a cycle is the XOR over its edges, equal fingerprints
  // mean equal classes up to a 2^-64 chance (callers confirm with sparse_coordinates()).
  std::vector<std::uint64_t> edge_fingerprints() const;

 private:
  int rank_ = 0;
  std::vector<std::int64_t> begin_;     // CSR over edges
  std::vector<std::int32_t> cocycles_;  // per edge: edge_cocycles
};

}  // namespace htloops
