// Sparse vectors over Z/2 and an incremental echelon form of them.
//
// A class of H1 of a genus-g surface has 2g coordinates, but the class of a short loop on a
// surface with many handles (a lattice, a foam) crosses only the few cocycles near it: as
// sorted index lists these vectors cost their ones, not 2g bits (docs/design.md, "The
// linking engine at high genus").
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace htloops {

// The indices of the ones, strictly increasing.
using Z2Vec = std::vector<std::int32_t>;

// a += b (the symmetric difference); `scratch` is reused storage.
void z2_add(Z2Vec& a, std::span<const std::int32_t> b, Z2Vec& scratch);

// Incremental Gaussian elimination: each stored row has its own leading (largest) index.
// A row may carry `payloads` more vectors, images of it under fixed linear maps given with
// each added vector; reducing a vector by the rows adds their payloads, so a vector that
// reduces to zero gets the images of itself (the maps' values on the span, by linearity).
class Z2Echelon {
 public:
  // `dim`: the dimension expected (entries beyond it are taken too, at the cost of growing
  // the table of leads).
  explicit Z2Echelon(int dim = 0, int payloads = 0);

  int size() const { return static_cast<int>(rows_.size()); }
  // Adds v (with its payloads: `payloads` vectors, or none for zeros) if it is independent
  // of the rows so far; returns whether it was. When it was not, `dependent` (if given)
  // gets the payloads plus those of the rows that reduced v to zero: with identity
  // payloads (e_i for the i-th vector given) that is a combination summing to zero.
  bool add(Z2Vec v, std::vector<Z2Vec> payloads = {}, std::vector<Z2Vec>* dependent = nullptr);
  // Reduces v by the rows as far as they go, adding their payloads into `images` (resized
  // to `payloads` vectors); returns whether v reduced to zero (v is in the span).
  bool reduce(Z2Vec& v, std::vector<Z2Vec>* images = nullptr) const;

 private:
  struct Row {
    Z2Vec v;
    std::vector<Z2Vec> payloads;
  };
  int payloads_;
  std::vector<Row> rows_;
  std::vector<std::int32_t> row_of_lead_;  // per index: the row leading there, or -1
};

// Rank of these vectors (entries below dim).
int z2_rank(const std::vector<Z2Vec>& rows, int dim);

// The transpose of the matrix with these rows and `columns` columns (its rows are sorted
// again, as every Z2Vec is).
std::vector<Z2Vec> z2_transpose(const std::vector<Z2Vec>& rows, int columns);

}  // namespace htloops
