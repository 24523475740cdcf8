// The sparse Z/2 vectors and echelon form against a dense elimination written out here
// (topology/z2.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "htloops/topology/z2.hpp"

namespace htloops {
namespace {

Z2Vec random_vec(std::mt19937& rng, int dim, double density) {
  std::bernoulli_distribution one(density);
  Z2Vec v;
  for (int i = 0; i < dim; ++i)
    if (one(rng)) v.push_back(i);
  return v;
}

// The rank of these vectors by Gauss-Jordan elimination on dense rows of bools.
int dense_rank(const std::vector<Z2Vec>& vectors, int dim) {
  std::vector<std::vector<bool>> rows;
  for (const Z2Vec& v : vectors) {
    std::vector<bool> row(dim, false);
    for (int i : v) row[i] = true;
    rows.push_back(row);
  }
  int rank = 0;
  for (int col = 0; col < dim && rank < static_cast<int>(rows.size()); ++col) {
    int pivot = rank;
    while (pivot < static_cast<int>(rows.size()) && !rows[pivot][col]) ++pivot;
    if (pivot == static_cast<int>(rows.size())) continue;
    std::swap(rows[rank], rows[pivot]);
    for (size_t r = 0; r < rows.size(); ++r)
      if (static_cast<int>(r) != rank && rows[r][col])
        for (int c = 0; c < dim; ++c) rows[r][c] = rows[r][c] != rows[rank][c];
    ++rank;
  }
  return rank;
}

TEST(Z2Sparse, AddIsTheSymmetricDifference) {
  Z2Vec a{1, 3, 5, 9}, scratch;
  z2_add(a, Z2Vec{0, 3, 9, 12}, scratch);
  EXPECT_EQ(a, (Z2Vec{0, 1, 5, 12}));
  z2_add(a, a, scratch);  // b may be a itself: the sum goes to scratch first
  EXPECT_TRUE(a.empty());
}

// Ranks agree with the dense elimination on random sparse and dense families, including
// families with more vectors than the dimension.
TEST(Z2Sparse, RankAgreesWithDenseElimination) {
  std::mt19937 rng(7);
  for (int dim : {1, 5, 64, 65, 200})
    for (double density : {0.02, 0.1, 0.5})
      for (int count : {dim / 2 + 1, dim, dim + 7}) {
        std::vector<Z2Vec> rows;
        for (int k = 0; k < count; ++k) rows.push_back(random_vec(rng, dim, density));
        EXPECT_EQ(z2_rank(rows, dim), dense_rank(rows, dim)) << dim << " " << density << " " << count;
        // Entries past the dimension given make the table of leads grow.
        EXPECT_EQ(z2_rank(rows, 1), dense_rank(rows, dim));
      }
}

// The transpose has entry (j, i) exactly where the matrix has (i, j), sorted rows, and
// transposing twice gives the matrix back (also when it is not square).
TEST(Z2Sparse, TransposeSwapsRowsAndColumns) {
  std::mt19937 rng(11);
  for (int columns : {1, 7, 40})
    for (int count : {1, 5, 40}) {
      std::vector<Z2Vec> rows;
      for (int k = 0; k < count; ++k) rows.push_back(random_vec(rng, columns, 0.3));
      const std::vector<Z2Vec> t = z2_transpose(rows, columns);
      ASSERT_EQ(static_cast<int>(t.size()), columns);
      for (int j = 0; j < columns; ++j) {
        EXPECT_TRUE(std::is_sorted(t[j].begin(), t[j].end()));
        for (int i = 0; i < count; ++i) {
          const bool in_row = std::binary_search(rows[i].begin(), rows[i].end(), j);
          const bool in_t = std::binary_search(t[j].begin(), t[j].end(), i);
          EXPECT_EQ(in_row, in_t) << i << " " << j;
        }
      }
      EXPECT_EQ(z2_transpose(t, count), rows);
    }
}

// A vector that reduces to zero gets the images of itself: with payloads f(v) for a linear
// f given on the added vectors (here: f(v) = v A for a random matrix A), any sum of the
// added vectors reduces with image f(sum); and a dependent vector with identity payloads
// gets a combination of the added vectors that sums to it.
TEST(Z2Sparse, PayloadsAreTheImagesOfTheReducedVector) {
  std::mt19937 rng(11);
  const int dim = 90, n = 60;
  std::vector<Z2Vec> a(dim);  // rows of A: dim x 40
  for (auto& row : a) row = random_vec(rng, 40, 0.2);
  auto image = [&](const Z2Vec& v) {
    Z2Vec out, scratch;
    for (int i : v) z2_add(out, a[i], scratch);
    return out;
  };
  Z2Echelon e(dim, 2);
  std::vector<Z2Vec> added;
  for (int k = 0; k < n; ++k) {
    Z2Vec v = random_vec(rng, dim, 0.05);
    if (e.add(v, {image(v), Z2Vec{k}})) added.push_back(v);
  }
  ASSERT_GT(added.size(), 20u);
  for (int trial = 0; trial < 50; ++trial) {
    Z2Vec sum, scratch;
    for (const Z2Vec& v : added)
      if (rng() % 2) z2_add(sum, v, scratch);
    Z2Vec rest = sum;
    std::vector<Z2Vec> images;
    ASSERT_TRUE(e.reduce(rest, &images));
    EXPECT_TRUE(rest.empty());
    EXPECT_EQ(images[0], image(sum));
  }
  // Not in the span: a vector with a lead no row has.
  Z2Echelon small(dim);
  small.add({3, 10});
  Z2Vec outside{2, 11};
  EXPECT_FALSE(small.reduce(outside));
  // Identity payloads of a dependent vector: the combination that reduced it to zero.
  Z2Echelon ident(dim, 1);
  const std::vector<Z2Vec> family{{0, 4}, {4, 7}, {1, 2}};
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(ident.add(family[k], {Z2Vec{k}}));
  std::vector<Z2Vec> combination;
  EXPECT_FALSE(ident.add({0, 7}, {Z2Vec{3}}, &combination));
  EXPECT_EQ(combination[0], (Z2Vec{0, 1, 3}));  // {0,4} + {4,7} + {0,7} = 0
}

}  // namespace
}  // namespace htloops
