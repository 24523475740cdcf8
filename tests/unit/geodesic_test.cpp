// Geodesic sizes and loop shortening, checked against brute force on small meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "htloops/hantun/geodesic_size.hpp"
#include "htloops/topology/shorten.hpp"
#include "htloops/topology/surface_graph.hpp"
#include "htloops/topology/walk.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/complex/skeleton.hpp"
#include "synthetic.hpp"

namespace htloops {
namespace {

// All-pairs distances on the edge graph by Floyd-Warshall (small meshes only).
std::vector<std::vector<double>> all_pairs(const ComponentMesh& m) {
  const Index n = m.num_vertices();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, kInfinity));
  for (Index v = 0; v < n; ++v) d[v][v] = 0;
  for (Index e = 0; e < m.num_edges(); ++e) {
    const double l = m.edge_length(e);
    d[m.edges[e][0]][m.edges[e][1]] = d[m.edges[e][1]][m.edges[e][0]] = l;
  }
  for (Index k = 0; k < n; ++k)
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

class SmallTorus : public ::testing::Test {
 protected:
  Surface surface = validate_surface(testing::make_torus(20, 8), "torus");
  ComponentMesh mesh = extract_component(surface, 0);
  VolumeComplex k = build_complex_tetgen(mesh.points, mesh.triangles, "torus");
  Skeleton sk = build_skeleton(k, mesh);
};

TEST_F(SmallTorus, SizesMatchAllPairsWithinTheRadius) {
  const auto d = all_pairs(mesh);
  const std::vector<Index> rep = closest_surface_vertex(mesh, k);
  std::vector<char> want(sk.edges.size());
  for (size_t e = 0; e < sk.edges.size(); ++e) want[e] = sk.edge_side[e] != kSurface;
  for (int threads : {1, 2}) {
    GeodesicSizer sizer(mesh, k, sk, threads);
    for (double radius : {0.5, 1.0, 3.0, 100.0}) {  // growing, as the engine calls it
      sizer.search(want, radius);
      const std::vector<double> size = sizer.known_sizes(want);
      for (size_t e = 0; e < sk.edges.size(); ++e) {
        if (!want[e]) continue;
        const double exact = d[rep[sk.edges[e][0]]][rep[sk.edges[e][1]]];
        if (exact <= radius)
          EXPECT_NEAR(size[e], exact, 1e-12);
        else
          EXPECT_TRUE(std::isinf(size[e]));
      }
    }
  }
}

// The engine's budget check searches a sample first (every k-th source vertex), then,
// if the check says go on, the rest: the sample is a strict subset of the step, and
// sample and rest give exactly the sizes of one search, whether the rest comes in the
// same call or in a later one.
TEST_F(SmallTorus, SampledSearchThenTheRestGivesTheSameSizes) {
  std::vector<char> want(sk.edges.size());
  for (size_t e = 0; e < sk.edges.size(); ++e) want[e] = sk.edge_side[e] != kSurface;
  GeodesicSizer whole(mesh, k, sk, 2), same_call(mesh, k, sk, 2), later_call(mesh, k, sk, 2);
  for (GeodesicSizer* s : {&whole, &same_call, &later_call}) s->search(want, 0.3);
  for (double radius : {0.6, 1.2, 100.0}) {
    GeodesicSizeStats all, both, sample, rest;
    const Index pairs = whole.pairs_to_search(want, radius);
    whole.search(want, radius, &all);
    EXPECT_EQ(all.searched, pairs);
    EXPECT_GT(all.sources, 8);  // each step has pairs to search on this torus
    Index seen_sources = -1;
    GeodesicSizeStats seen;
    auto check = [&](bool answer) {
      return [&, answer](const GeodesicSizeStats& st, Index sources) {
        seen = st;
        seen_sources = sources;
        return answer;
      };
    };
    EXPECT_TRUE(same_call.search(want, radius, &both, check(true)));
    EXPECT_EQ(seen_sources, all.sources);
    const Index stride = GeodesicSizer::sample_stride(all.sources);
    EXPECT_GE(stride, 2);
    EXPECT_EQ(seen.sources, (all.sources + stride - 1) / stride);  // sources 0, k, 2k, ...
    EXPECT_LT(seen.searched, pairs);
    EXPECT_EQ(both.searched, pairs);
    EXPECT_EQ(both.settled, all.settled);
    EXPECT_EQ(same_call.known_sizes(want), whole.known_sizes(want));

    EXPECT_FALSE(later_call.search(want, radius, &sample, check(false)));
    EXPECT_EQ(sample.searched, seen.searched);
    EXPECT_EQ(later_call.pairs_to_search(want, radius), pairs - sample.searched);
    EXPECT_TRUE(later_call.search(want, radius, &rest));
    EXPECT_EQ(sample.searched + rest.searched, pairs);
    EXPECT_EQ(rest.beyond_radius, all.beyond_radius);
    EXPECT_EQ(later_call.known_sizes(want), whole.known_sizes(want));
  }
}

TEST_F(SmallTorus, ClosestSurfaceVertexMatchesBruteForce) {
  const std::vector<Index> rep = closest_surface_vertex(mesh, k);
  ASSERT_GT(k.points.size(), mesh.points.size());  // at least the box corners
  for (size_t p = 0; p < k.points.size(); ++p) {
    double best = kInfinity;
    for (const Point& q : mesh.points) {
      const Point& a = k.points[p];
      best = std::min(best, std::hypot(a[0] - q[0], a[1] - q[1], a[2] - q[2]));
    }
    const Point& a = k.points[p];
    const Point& r = mesh.points[rep[p]];
    EXPECT_NEAR(std::hypot(a[0] - r[0], a[1] - r[1], a[2] - r[2]), best, 1e-12);
  }
}

TEST_F(SmallTorus, ShorteningKeepsTheClassAndNeverLengthens) {
  const SurfaceHomology h(mesh);
  const SurfaceGraph g(mesh);
  // A meridian with detours: go around the tube at i = 3 but wander to i = 4 and back.
  std::vector<Index> walk;
  const int nv = 8;
  for (int j = 0; j < nv; ++j) {
    walk.push_back(3 * nv + j);
    if (j % 2 == 1) walk.push_back(4 * nv + j), walk.push_back(3 * nv + j);
  }
  auto edges = [&](const std::vector<Index>& w) {
    std::vector<Index> es;
    for (size_t i = 0; i < w.size(); ++i) es.push_back(mesh.find_edge(w[i], w[(i + 1) % w.size()]));
    return es;
  };
  for (Index e : edges(walk)) ASSERT_GE(e, 0);
  const std::vector<std::uint64_t> fp = h.edge_fingerprints();
  LoopShortener shortener(mesh, g, h, fp);
  const std::vector<Index> shorter = shortener.shorten(walk);
  for (Index e : edges(shorter)) EXPECT_GE(e, 0);
  EXPECT_EQ(h.sparse_coordinates(edges(shorter)), h.sparse_coordinates(edges(walk)));
  EXPECT_LT(walk_length(mesh, shorter), walk_length(mesh, walk) - 1e-9);
  // The meridian polygon itself is the shortest in its class here: no longer than that.
  std::vector<Index> meridian;
  for (int j = 0; j < nv; ++j) meridian.push_back(3 * nv + j);
  EXPECT_LE(walk_length(mesh, shorter), walk_length(mesh, meridian) + 1e-9);
}

}  // namespace
}  // namespace htloops

namespace htloops {
namespace {

// The path graph 0 - 1 - 2 - 3 with unit edges, in SurfaceGraph's CSR form.
SurfaceGraph path_graph() {
  SurfaceGraph g;
  g.begin = {0, 1, 3, 5, 6};
  g.from = {0, 1, 1, 2, 2, 3};
  g.to = {1, 0, 2, 1, 3, 2};
  g.edge = {0, 0, 1, 1, 2, 2};
  g.length = {1, 1, 1, 1, 1, 1};
  return g;
}

// A search on a fresh ShortestPaths (no clear() first) starts from its sources: a fresh
// state was once taken for "reached", so the walk's shortest path found nothing.
TEST(ShortestPaths, FreshSearchAndReuse) {
  const SurfaceGraph g = path_graph();
  ShortestPaths p(g);
  EXPECT_FALSE(p.reached(0));
  p.add_source(0);
  EXPECT_EQ(p.run(), 4);
  EXPECT_EQ(p.distance(3), 3.0);
  EXPECT_EQ(p.path_to(3), (std::vector<Index>{0, 1, 2, 3}));
  EXPECT_EQ(p.parent_edge(2), 1);
  // Again from 3, within radius 1: 2 is reached, 0 and 1 are not.
  p.clear();
  p.add_source(3);
  EXPECT_EQ(p.run(1.0), 2);
  EXPECT_TRUE(p.settled(2));
  EXPECT_FALSE(p.reached(1));
  EXPECT_EQ(p.distance(0), kInfinity);
  // Stopping early: the first settled vertex that is a target ends the search.
  p.clear();
  p.add_source(0);
  p.add_source(3);
  Index first = -1;
  p.run(kInfinity, [&](Index v, double) {
    if (v == 1 || v == 2) first = v;
    return first < 0;
  });
  EXPECT_EQ(first, 1);  // ties (1 and 2 both at 1) break by vertex id
}

}  // namespace
}  // namespace htloops
