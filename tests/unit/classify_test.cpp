// Exact classification of loops: handle, tunnel, neither.
#include <gtest/gtest.h>

#include "htloops/core/errors.hpp"
#include "htloops/algorithms/classify.hpp"
#include "htloops/hantun/hantun.hpp"
#include "htloops/topology/walk.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "synthetic.hpp"

namespace htloops {
namespace {

class ClassifyTorus : public ::testing::Test {
 protected:
  static constexpr int n = 16;  // n x n grid: the diagonal wraps once each way
  Surface surface = validate_surface(testing::make_torus(n, n), "torus");
  LoopSet reference = compute_loops_hantun(surface, "torus");
  static Index id(int i, int j) { return static_cast<Index>(((i + n) % n) * n + (j + n) % n); }
  std::vector<Index> meridian() const {
    std::vector<Index> w;
    for (int j = 0; j < n; ++j) w.push_back(id(2, j));
    return w;
  }
  std::vector<Index> longitude() const {
    std::vector<Index> w;
    for (int i = 0; i < n; ++i) w.push_back(id(i, 5));
    return w;
  }
  std::vector<Index> diagonal() const {
    std::vector<Index> w;
    for (int k = 0; k < n; ++k) w.push_back(id(k, k));
    return w;
  }
};

TEST_F(ClassifyTorus, KindsOfKnownLoops) {
  const std::vector<Index> triangle = {id(0, 0), id(1, 0), id(1, 1)};
  const auto c = classify_loops(surface, reference,
                                {meridian(), longitude(), diagonal(), triangle});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].kind, LoopClassKind::Handle);
  EXPECT_EQ(c[1].kind, LoopClassKind::Tunnel);
  EXPECT_EQ(c[2].kind, LoopClassKind::Neither);
  EXPECT_FALSE(c[2].trivial);
  EXPECT_EQ(c[2].handle_part.size(), 1u);
  EXPECT_EQ(c[2].tunnel_part.size(), 1u);
  EXPECT_EQ(c[3].kind, LoopClassKind::Neither);
  EXPECT_TRUE(c[3].trivial);
}

TEST_F(ClassifyTorus, RejectsAWalkThatLeavesTheEdges) {
  const std::vector<Index> jump = {id(0, 0), id(5, 5), id(0, 1)};
  EXPECT_THROW(classify_loops(surface, reference, {jump}), Error);
}

TEST(Classify, SumsOfEngineLoopsOnAGenusTwoSurface) {
  const Surface two =
      validate_surface(testing::disjoint_union(testing::make_torus(12, 6), testing::make_torus(12, 6, 2, 0.7, {10, 0, 0})),
                       "two");
  const LoopSet ref = compute_loops_hantun(two, "two");
  std::vector<std::vector<Index>> loops;
  for (const Loop& l : ref.all_loops()) loops.push_back(l.vertices);
  const auto c = classify_loops(two, ref, loops);
  for (size_t i = 0; i < loops.size(); ++i)
    EXPECT_STREQ(loop_class_name(c[i].kind), loop_kind_name(ref.all_loops()[i].kind)) << i;
}

}  // namespace
}  // namespace htloops
