// Z/2 homology coordinates of cycles on a closed surface, from a tree-cotree decomposition.
//
// A spanning tree T of the edge graph and a spanning tree C of the dual graph avoiding T
// leave 2g edges L. Each l in L closes a dual cycle d_l (l plus the path in C between its
// two faces); the d_l form a basis of H1, and the intersection pairing is non-degenerate,
// so the 2g numbers z . d_l (mod 2) are coordinates of the class of a cycle z: zero
// exactly for boundaries. Per edge we keep the bit set of the d_l that cross it, so the
// coordinates of z are the XOR over its edges. This stands in for the reduction of the
// surface part of the filtration (see docs/design.md).
#pragma once

#include <cstdint>
#include <vector>

#include "htloops/mesh/component_mesh.hpp"

namespace htloops {

using Bits = std::vector<std::uint64_t>;

class SurfaceHomology {
 public:
  explicit SurfaceHomology(const ComponentMesh& mesh);

  int rank() const { return rank_; }      // 2g
  int words() const { return words_; }    // 64-bit words per coordinate vector
  // The coordinates of one edge (words() words): the d_l that cross it.
  const std::uint64_t* edge_mask(Index e) const { return &mask_[static_cast<size_t>(e) * words_]; }
  // Coordinates of the mod-2 sum of these edges (local edge ids).
  Bits coordinates(const std::vector<Index>& edges) const;
  // A 64-bit linear fingerprint of each edge's coordinates (XOR of fixed random words per
  // basis bit): the fingerprint of a cycle is the XOR over its edges, equal fingerprints
  // mean equal classes up to a 2^-64 chance (callers confirm with coordinates()).
  std::vector<std::uint64_t> edge_fingerprints() const;

 private:
  int rank_ = 0;
  int words_ = 1;
  std::vector<std::uint64_t> mask_;  // words_ per edge
};

// Incremental Gaussian elimination over Z/2 on coordinate vectors.
class Z2Basis {
 public:
  explicit Z2Basis(int words) : words_(words) {}
  // Adds v if it is independent of the vectors so far; returns whether it was.
  bool add(Bits v);
  int size() const { return static_cast<int>(rows_.size()); }

 private:
  int words_;
  std::vector<Bits> rows_;   // each with a distinct leading bit
  std::vector<int> leads_;
};

}  // namespace htloops
