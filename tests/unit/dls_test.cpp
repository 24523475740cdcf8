// The DLS engine: linking numbers, core graphs and their knots, detection by linking
// (Theorem 3), checked against the exact Z/2 classification.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <random>

#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/dls/core_graph.hpp"
#include "htloops/dls/detect.hpp"
#include "htloops/dls/generate.hpp"
#include "htloops/dls/linking_number.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/algorithms/classify.hpp"
#include "htloops/hantun/hantun.hpp"
#include "htloops/topology/surface_graph.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "synthetic.hpp"
#include "../../tools/knotty_solid.hpp"
#include "test_data.hpp"

namespace htloops {
namespace {

std::vector<Point> circle(Point c, int axis, double r, int n, int turns = 1) {
  // Circle around centre c in the plane perpendicular to `axis`.
  std::vector<Point> p;
  const double pi = std::acos(-1.0);
  for (int t = 0; t < turns; ++t)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * pi * i / n, u = r * std::cos(a), v = r * std::sin(a);
      Point q = c;
      q[(axis + 1) % 3] += u;
      q[(axis + 2) % 3] += v;
      p.push_back(q);
    }
  return p;
}

TEST(DlsLinking, HopfLinkAndUnlink) {
  const auto a = circle({0, 0, 0}, 2, 1.0, 24);   // in the xy-plane
  const auto b = circle({1, 0, 0}, 1, 1.0, 17);   // in the zx-plane, through a's disc
  const std::int64_t lk = dls::linking_number(a, b);
  EXPECT_EQ(std::llabs(lk), 1);
  EXPECT_EQ(dls::linking_number(b, a), lk);  // symmetric
  std::vector<Point> rb(b.rbegin(), b.rend());
  EXPECT_EQ(dls::linking_number(a, rb), -lk);  // orientation flips the sign
  EXPECT_EQ(dls::linking_number(a, circle({3.5, 0, 0}, 1, 1.0, 17)), 0);
  EXPECT_EQ(dls::linking_number(a, circle({1, 0, 0}, 1, 1.0, 17, 2)), 2 * lk);  // twice round
}

TEST(DlsLinking, CoplanarGridPointsAndRepeatedPoints) {
  // A square in z = 0 and a square through it whose corners are in the grid's planes.
  const std::vector<Point> a = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 0}};
  const std::vector<Point> b = {{1, 1, -1}, {1, 1, 1}, {1, 3, 1}, {1, 3, 1}, {1, 3, -1}};
  EXPECT_EQ(std::llabs(dls::linking_number(a, b)), 1);
  const std::vector<Point> c = {{1, 3, -1}, {1, 3, 1}, {1, 5, 1}, {1, 5, -1}};
  EXPECT_EQ(dls::linking_number(a, c), 0);
}

TEST(DlsLinking, RefusesIntersectingPolylines) {
  const std::vector<Point> a = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  const std::vector<Point> b = {{1, 0, -1}, {1, 0, 1}, {1, -2, 1}, {1, -2, -1}};  // through a's edge
  EXPECT_THROW(dls::linking_number(a, b), Error);
}

// A circle of radius r around c in the plane spanned by u and v (unit, orthogonal), its
// n vertices jittered by up to `jitter`, `turns` times round.
std::vector<Point> ring(std::mt19937_64& rng, Point c, Point u, Point v, double r, int n,
                        double jitter, int turns = 1) {
  std::uniform_real_distribution<double> j(-jitter, jitter);
  std::vector<Point> p;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n * turns; ++i) {
    const double a = 2 * pi * i / n + 0.01 * (i / n);  // turns do not repeat vertices
    Point q;
    for (int k = 0; k < 3; ++k) q[k] = c[k] + r * (std::cos(a) * u[k] + std::sin(a) * v[k]) + j(rng);
    p.push_back(q);
  }
  return p;
}

// The sweep against the cone method, pair by pair, on random rings: a chain of rings each
// through the next (Hopf-like pairs), some twice round, some far away.
TEST(DlsLinking, SweepMatchesConeOnRandomRings) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<std::vector<Point>> A, B;
  for (int i = 0; i < 12; ++i) {
    const double x = 2.0 * i;
    A.push_back(ring(rng, {x, 0.1 * unit(rng), 0}, {1, 0, 0}, {0, 1, 0}, 1.0, 20 + i, 0.05));
    // through A_i's disc and A_{i+1}'s; every third one twice round
    B.push_back(ring(rng, {x + 1, 0, 0.1 * unit(rng)}, {1, 0, 0}, {0, 0, 1}, 0.9, 15 + i, 0.05,
                     i % 3 == 0 ? 2 : 1));
  }
  B.push_back(ring(rng, {0, 30, 0}, {1, 0, 0}, {0, 1, 0}, 1.0, 9, 0.05));  // links nothing
  const auto sweep = dls::linking_matrix(A, B, dls::LinkingMethod::Sweep);
  const auto pairs = dls::linking_matrix(A, B, dls::LinkingMethod::AllPairs);
  int nonzero = 0, twice = 0;
  for (size_t i = 0; i < A.size(); ++i)
    for (size_t j = 0; j < B.size(); ++j) {
      ASSERT_EQ(sweep[i][j], dls::linking_number_cone(A[i], B[j])) << i << " " << j;
      EXPECT_EQ(pairs[i][j], sweep[i][j]);
      nonzero += sweep[i][j] != 0;
      twice += std::llabs(sweep[i][j]) == 2;
    }
  EXPECT_GE(nonzero, 20);  // the chain links: the comparison is not all zeros
  EXPECT_GE(twice, 4);
  // Reversing a polyline flips its row.
  std::vector<std::vector<Point>> rA = A;
  std::reverse(rA[3].begin(), rA[3].end());
  const auto flipped = dls::linking_matrix(rA, B, dls::LinkingMethod::Sweep);
  for (size_t j = 0; j < B.size(); ++j) EXPECT_EQ(flipped[3][j], -sweep[3][j]);
  // KnotLinker (the cone from an apex near the loop, against a tree of the knots'
  // segments): the same rows, both ways round (A as loops against the knots B, and B as
  // loops against A, where a twice-round loop is twice as large as its ring).
  const dls::KnotLinker knots_b(B), knots_a(A);
  EXPECT_EQ(knots_b.knots(), B.size());
  for (size_t i = 0; i < A.size(); ++i) EXPECT_EQ(knots_b.row(A[i]), sweep[i]) << i;
  EXPECT_EQ(knots_b.row(rA[3]), flipped[3]);
  const auto swept_ba = dls::linking_matrix(B, A, dls::LinkingMethod::Sweep);
  for (size_t j = 0; j < B.size(); ++j) EXPECT_EQ(knots_a.row(B[j]), swept_ba[j]) << j;
}

// Lattice rectangles (subdivided at every integer point: collinear vertices) in
// orthogonal planes, on integer and half-integer offsets: vertices of one in the planes of
// the other's segments and on its lines, segments parallel to each other, vertices on each
// other's segments in axis projections. The sweep must agree with the cone method, or both
// must report that the polylines meet.
std::vector<Point> lattice_rectangle(int axis, double level, int u0, int u1, int v0, int v1,
                                     int start, bool reverse) {
  std::vector<std::array<double, 2>> uv;
  for (int u = u0; u < u1; ++u) uv.push_back({double(u), double(v0)});
  for (int v = v0; v < v1; ++v) uv.push_back({double(u1), double(v)});
  for (int u = u1; u > u0; --u) uv.push_back({double(u), double(v1)});
  for (int v = v1; v > v0; --v) uv.push_back({double(u0), double(v)});
  std::rotate(uv.begin(), uv.begin() + start % static_cast<int>(uv.size()), uv.end());
  if (reverse) std::reverse(uv.begin(), uv.end());
  std::vector<Point> p;
  for (const auto& [u, v] : uv) {
    Point q;
    q[axis] = level;
    q[(axis + 1) % 3] = u;
    q[(axis + 2) % 3] = v;
    p.push_back(q);
  }
  return p;
}

TEST(DlsLinking, SweepMatchesConeOnDegenerateLatticePolylines) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> small(-2, 2), len(1, 3), any(0, 100), half(-4, 4);
  int compared = 0, linked = 0, met = 0, axis_generic = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int axis = trial % 3;
    const int au = small(rng), av = small(rng);
    const std::vector<Point> a = lattice_rectangle(axis, 0, au, au + len(rng), av, av + len(rng),
                                                   any(rng), any(rng) % 2);
    // b in a plane orthogonal to a's, at an integer or half-integer level
    const int baxis = (axis + 1 + any(rng) % 2) % 3;
    const int bu = small(rng) / 2 - 1, bv = small(rng) / 2 - 1;  // near a, often through it
    const std::vector<Point> b = lattice_rectangle(baxis, half(rng) / 2.0, bu, bu + len(rng), bv,
                                                   bv + len(rng), any(rng), any(rng) % 2);
    std::int64_t cone = 0;
    bool cone_threw = false;
    try {
      cone = dls::linking_number_cone(a, b);
    } catch (const Error&) {
      cone_threw = true;
    }
    const dls::KnotLinker knot_b({b});
    if (cone_threw) {
      EXPECT_THROW(dls::linking_matrix({a}, {b}, dls::LinkingMethod::Sweep), Error);
      EXPECT_THROW(knot_b.row(a), Error) << trial;
      ++met;
      continue;
    }
    ASSERT_EQ(dls::linking_matrix({a}, {b}, dls::LinkingMethod::Sweep)[0][0], cone) << trial;
    ASSERT_EQ(knot_b.row(a)[0], cone) << trial;  // the cone from an apex near a
    std::vector<std::vector<std::int64_t>> m;  // along (-1, 0, 1): often not generic
    if (dls::linking_matrix_along({a}, {b}, 1, 0, m)) {
      EXPECT_EQ(m[0][0], cone) << trial;
      ++axis_generic;
    }
    ++compared;
    linked += cone != 0;
  }
  std::printf("lattice: %d compared, %d linked, %d meet, %d generic along (-1,0,1)\n", compared,
              linked, met, axis_generic);
  EXPECT_GE(compared, 300);
  EXPECT_GE(linked, 10);
  EXPECT_GE(met, 10);
  EXPECT_GE(axis_generic, 10);
  EXPECT_LT(axis_generic, compared);  // some axis projections are degenerate and refused
}

// Projecting along z: a vertex of b exactly above a segment of a, and an overlap, are not
// generic; a tilted direction is, and gives the cone's answer.
TEST(DlsLinking, DegenerateProjectionsAreRefused) {
  const std::vector<Point> a = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  // b's vertex (1, 0, 1) is above a's edge (0,0,0)-(2,0,0)
  const std::vector<Point> b = {{1, 1, -1}, {1, 1, 1}, {1, 0, 1}, {1, -1, 1}, {1, -1, -1}};
  std::vector<std::vector<std::int64_t>> m;
  EXPECT_FALSE(dls::linking_matrix_along({a}, {b}, 0, 0, m));
  // c's segment (0,2,1)-(2,2,1) is above a's edge (2,2,0)-(0,2,0): an overlap
  const std::vector<Point> c = {{1, 1, -1}, {1, 1, 1}, {1, 2, 1}, {2, 2, 1}, {1, 3, 1}, {1, 3, -1}};
  EXPECT_FALSE(dls::linking_matrix_along({a}, {c}, 0, 0, m));
  ASSERT_TRUE(dls::linking_matrix_along({a}, {b}, 0.3125, -0.1875, m));
  EXPECT_EQ(m[0][0], dls::linking_number_cone(a, b));
  EXPECT_EQ(std::llabs(m[0][0]), 1);
  ASSERT_TRUE(dls::linking_matrix_along({a}, {c}, 0.3125, -0.1875, m));
  EXPECT_EQ(m[0][0], dls::linking_number_cone(a, c));
  EXPECT_EQ(dls::linking_matrix({a}, {b, c}, dls::LinkingMethod::Sweep)[0],
            (std::vector<std::int64_t>{dls::linking_number_cone(a, b), dls::linking_number_cone(a, c)}));
}

// Closed walk a, then a shortest edge path to b's start, b, and the path back: class a + b.
std::vector<Index> concat(const Surface& s, const std::vector<Index>& a, const std::vector<Index>& b) {
  const Index nv = static_cast<Index>(s.mesh.vertices.size());
  std::vector<std::vector<Index>> adj(nv);
  for (const Edge& e : s.edges) {
    adj[e[0]].push_back(e[1]);
    adj[e[1]].push_back(e[0]);
  }
  std::vector<Index> prev(nv, -2);
  std::deque<Index> q{a[0]};
  prev[a[0]] = -1;
  while (!q.empty()) {
    const Index v = q.front();
    q.pop_front();
    for (Index w : adj[v])
      if (prev[w] == -2) {
        prev[w] = v;
        q.push_back(w);
      }
  }
  std::vector<Index> path;  // from b[0] back to a[0]
  if (prev[b[0]] == -2) throw Error(ErrorKind::Internal, "test: loops on two components");
  for (Index v = b[0]; v != -1; v = prev[v]) path.push_back(v);
  std::vector<Index> out = a;
  out.push_back(a[0]);
  for (auto it = path.rbegin() + 1; it != path.rend(); ++it) out.push_back(*it);  // a0 -> b0
  out.insert(out.end(), b.begin() + 1, b.end());
  for (size_t i = 0; i + 1 < path.size(); ++i) out.push_back(path[i]);            // b0 -> a0
  if (out.back() == out.front()) out.pop_back();
  return out;
}

// Every loop of the HanTun engine, and sums of pairs (handle+handle, tunnel+tunnel,
// handle+tunnel): the DLS kinds must agree with the exact classification.
void expect_agreement(const Surface& surface, const std::string& name) {
  const LoopSet ref = compute_loops_hantun(surface, name);
  std::vector<std::vector<Index>> loops;
  std::vector<Loop> all = ref.all_loops();
  for (const Loop& l : all) loops.push_back(l.vertices);
  std::vector<Index> handles, tunnels;
  for (size_t i = 0; i < all.size(); ++i)  // sums only within the first component
    if (all[i].component == all[0].component)
      (all[i].kind == LoopKind::Handle ? handles : tunnels).push_back(static_cast<Index>(i));
  ASSERT_FALSE(handles.empty());
  ASSERT_FALSE(tunnels.empty());
  const size_t h2 = handles.size() > 1 ? 1 : 0, t2 = tunnels.size() > 1 ? 1 : 0;
  loops.push_back(concat(surface, all[handles[0]].vertices, all[handles[h2]].vertices));
  loops.push_back(concat(surface, all[tunnels[0]].vertices, all[tunnels[t2]].vertices));
  loops.push_back(concat(surface, all[handles[0]].vertices, all[tunnels[0]].vertices));
  loops.push_back(concat(surface, all[tunnels.back()].vertices, all[handles.back()].vertices));
  const auto exact = classify_loops(surface, ref, loops);
  const auto graphs = dls::core_graphs_for(surface, loops, name);
  const auto got = dls::classify_loops_dls(surface, graphs, loops);
  ASSERT_EQ(got.size(), loops.size());
  int kinds[3] = {0, 0, 0};
  for (size_t i = 0; i < loops.size(); ++i) {
    EXPECT_EQ(got[i].kind_mod2, exact[i].kind) << name << " loop " << i;
    if (!exact[i].trivial) {
      EXPECT_EQ(got[i].kind, exact[i].kind) << name << " loop " << i;
    }
    kinds[exact[i].kind == LoopClassKind::Handle ? 0 : exact[i].kind == LoopClassKind::Tunnel ? 1 : 2]++;
  }
  EXPECT_GT(kinds[0], 0);
  EXPECT_GT(kinds[1], 0);
  EXPECT_GT(kinds[2], 0);  // the mixtures
}

// The searches behind the medial geodesic function: A* with the larger of the Euclidean
// and the landmark bound finds the same distances as Dijkstra, settling fewer vertices
// than A* with the Euclidean bound alone. (The skeletons themselves may differ between
// the searches: on a CAD mesh many keys tie, and last-bit differences of equal-length
// paths summed in another order reorder them.)
TEST(DlsCoreGraphs, MedialGeodesicSearchesAgree) {
  const std::string path = testing_data::example("casting.off");
  const Surface s = validate_surface(read_mesh(path), path);
  const ComponentMesh cm = extract_component(s, 0);
  const SurfaceGraph sg(cm);
  const LandmarkTable landmarks = farthest_point_landmarks(sg, 16);
  AStarSearch astar(sg);
  BoundedDijkstra dijkstra(sg);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<Index> vertex(0, cm.num_vertices() - 1);
  std::int64_t settled_alt = 0, settled_euclid = 0;
  int far = 0;
  for (int i = 0; i < 300; ++i) {
    const Index u = vertex(rng), v = vertex(rng);
    const Point& pv = cm.points[v];
    const double alt = astar.run(
        u, v, [&](Index x) { return std::max(norm(sub(cm.points[x], pv)), landmarks.bound(x, v)); },
        kInfinity, &settled_alt);
    const double euclid =
        astar.run(u, v, [&](Index x) { return norm(sub(cm.points[x], pv)); }, kInfinity, &settled_euclid);
    double d = 0;
    dijkstra.run(u, &v, 1, kInfinity, &d);
    EXPECT_NEAR(alt, d, 1e-12 * (1 + d)) << u << " " << v;
    EXPECT_NEAR(euclid, d, 1e-12 * (1 + d)) << u << " " << v;
    far += d > 1.5 * norm(sub(cm.points[u], pv));  // the surface path is not nearly straight
  }
  EXPECT_GE(far, 30);
  EXPECT_LT(settled_alt, settled_euclid);
}

// The collapse order shapes the skeleton but not its homotopy type: the MGF and the
// Euclidean order give the same cycle ranks and both certify their knots.
TEST(DlsCoreGraphs, CollapseOrdersKeepTheHomotopyType) {
  const std::string path = testing_data::example("casting.off");
  const Surface s = validate_surface(read_mesh(path), path);
  const dls::CoreGraphs a = dls::compute_core_graphs(s, 0, 0, false, dls::CollapseOrder::Geodesic);
  const dls::CoreGraphs e = dls::compute_core_graphs(s, 0, 0, false, dls::CollapseOrder::Euclidean);
  ASSERT_TRUE(a.problem.empty()) << a.problem;
  ASSERT_TRUE(e.problem.empty()) << e.problem;
  EXPECT_GT(a.mgf_pairs, 0);
  EXPECT_EQ(e.mgf_pairs, 0);
  EXPECT_EQ(e.inside.cycle_rank, a.inside.cycle_rank);
  EXPECT_EQ(e.outside.cycle_rank, a.outside.cycle_rank);
  EXPECT_TRUE(e.inside.edges != a.inside.edges || e.outside.edges != a.outside.edges);
}

TEST(DlsCoreGraphs, TorusKnotsAreCertifiedAndKnownLoopsClassified) {
  constexpr int n = 48, m = 16;
  const Surface s = validate_surface(testing::make_torus(n, m), "torus");
  const dls::CoreGraphs g = dls::compute_core_graphs(s, 0);
  ASSERT_TRUE(g.problem.empty()) << g.problem;
  EXPECT_EQ(g.inside.facets_left, 0);
  EXPECT_EQ(g.outside.facets_left, 0);
  EXPECT_GE(g.inside.cycle_rank, 1);
  EXPECT_GE(g.outside.cycle_rank, 1);
  ASSERT_EQ(g.inside.knots.size(), 1u);
  ASSERT_EQ(g.outside.knots.size(), 1u);
  EXPECT_EQ(std::llabs(g.knot_linking_determinant), 1);
  // The inside knot runs round the core circle (radius 2): all its points inside the tube.
  for (const Point& p : g.inside.knots[0].polyline) {
    const double rho = std::hypot(p[0], p[1]);
    EXPECT_LT(std::hypot(rho - 2.0, p[2]), 0.7);
  }
  auto id = [&](int i, int j) { return static_cast<Index>(((i + n) % n) * m + (j + m) % m); };
  std::vector<Index> meridian, longitude;
  for (int j = 0; j < m; ++j) meridian.push_back(id(3, j));
  for (int i = 0; i < n; ++i) longitude.push_back(id(i, 5));
  const std::vector<Index> twice = concat(s, meridian, meridian);
  const std::vector<Index> triangle = {id(0, 0), id(1, 0), id(1, 1)};
  const std::vector<std::vector<Index>> loops = {meridian, longitude, concat(s, meridian, longitude),
                                                 twice, triangle};
  const auto c = dls::classify_loops_dls(s, {g}, loops);
  EXPECT_EQ(c[0].kind, LoopClassKind::Handle);
  EXPECT_EQ(std::llabs(c[0].inside_linking[0]), 1);
  EXPECT_EQ(c[0].outside_linking[0], 0);
  EXPECT_EQ(c[1].kind, LoopClassKind::Tunnel);
  EXPECT_EQ(c[2].kind, LoopClassKind::Neither);
  EXPECT_EQ(c[3].kind, LoopClassKind::Handle);  // twice a meridian: a handle class over Z...
  EXPECT_EQ(std::llabs(c[3].inside_linking[0]), 2);
  EXPECT_EQ(c[3].kind_mod2, LoopClassKind::Neither);  // ...but trivial over Z/2
  EXPECT_EQ(c[4].kind, LoopClassKind::Neither);
  // Agreement with the exact classifier (over Z/2).
  const LoopSet ref = compute_loops_hantun(s, "torus");
  const auto exact = classify_loops(s, ref, loops);
  for (size_t i = 0; i < loops.size(); ++i) EXPECT_EQ(c[i].kind_mod2, exact[i].kind) << i;
}

TEST(DlsCoreGraphs, AgreesWithExactClassificationOnTwoTori) {
  const Surface two = validate_surface(
      testing::disjoint_union(testing::make_torus(40, 12),
                              testing::make_torus(36, 12, 2, 0.7, {10, 0, 0})),
      "two");
  expect_agreement(two, "two");
}

class DlsSharedMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(DlsSharedMesh, CertifiedKnotsAndAgreement) {
  const std::string path = std::string(HTLOOPS_SOURCE_DIR) + "/" + GetParam();
  const Surface s = validate_surface(read_mesh(path), path);
  ASSERT_EQ(s.components.size(), 1u);
  const int genus = s.components[0].genus;
  const dls::CoreGraphs g = dls::compute_core_graphs(s, 0);
  ASSERT_TRUE(g.problem.empty()) << g.problem;
  EXPECT_GE(g.inside.cycle_rank, genus);
  EXPECT_GE(g.outside.cycle_rank, genus);
  EXPECT_EQ(static_cast<int>(g.inside.knots.size()), genus);
  EXPECT_EQ(static_cast<int>(g.outside.knots.size()), genus);
  EXPECT_EQ(std::llabs(g.knot_linking_determinant), 1);
  expect_agreement(s, path);
}

INSTANTIATE_TEST_SUITE_P(Meshes, DlsSharedMesh,
                         ::testing::Values("examples/eight.off",
                                           "tests/data/cgal551__double-torus-example.off",
                                           "examples/casting.off"),
                         [](const auto& p) {
                           std::string n = p.param;
                           n = n.substr(n.find_last_of('/') + 1);
                           if (n.find("__") != std::string::npos) n = n.substr(n.find("__") + 2);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// Generated loops: g handles and g tunnels per component, each of its kind by the exact
// classifier, each linking its own knot once and the others not at all.
void expect_generated(const Surface& s, const std::string& name) {
  const LoopSet dls_loops = dls::compute_loops_dls(s, name);
  const LoopSet ref = compute_loops_hantun(s, name);
  std::vector<std::vector<Index>> walks;
  const std::vector<Loop> all = dls_loops.all_loops();
  int expected = 0;
  for (const SurfaceComponent& c : s.components) expected += 2 * c.genus;
  ASSERT_EQ(static_cast<int>(all.size()), expected);
  for (const Loop& l : all) walks.push_back(l.vertices);
  const auto exact = classify_loops(s, ref, walks);
  const auto graphs = dls::core_graphs_for(s, walks, name);
  const auto lk = dls::classify_loops_dls(s, graphs, walks);
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_STREQ(loop_class_name(exact[i].kind), loop_kind_name(all[i].kind)) << name << " loop " << i;
    EXPECT_STREQ(loop_class_name(lk[i].kind), loop_kind_name(all[i].kind)) << name << " loop " << i;
    std::int64_t total = 0;
    for (auto x : lk[i].inside_linking) total += std::llabs(x);
    for (auto x : lk[i].outside_linking) total += std::llabs(x);
    EXPECT_EQ(total, 1) << "minimally linked: " << name << " loop " << i;
  }
}

TEST(DlsGenerate, TwoToriAndEight) {
  expect_generated(validate_surface(testing::disjoint_union(testing::make_torus(40, 12),
                                                            testing::make_torus(36, 12, 2, 0.7, {10, 0, 0})),
                                    "two"),
                   "two");
  const std::string eight = testing_data::example("eight.off");
  expect_generated(validate_surface(read_mesh(eight), eight), eight);
}

TEST(DlsGenerate, RefusesTheKnottedTube) {
  // A tube around a trefoil (as the referee's gen_meshes.py builds it): not graph-retractable.
  const int nu = 180, nv = 12;
  const double pi = std::acos(-1.0), r = 0.25;
  auto curve = [&](double t) {
    return Point{std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -std::sin(3 * t)};
  };
  TriangleMesh m;
  for (int i = 0; i < nu; ++i) {
    const double t = 2 * pi * i / nu, h = 1e-4;
    const Point p = curve(t), q = curve(t + h), o = curve(t - h);
    double T[3], N[3], B[3];
    for (int k = 0; k < 3; ++k) T[k] = q[k] - o[k];
    const double tl = std::sqrt(T[0] * T[0] + T[1] * T[1] + T[2] * T[2]);
    for (double& x : T) x /= tl;
    // N: a fixed axis made perpendicular to T (the curve never runs along z here).
    const double z[3] = {0, 0, 1}, d = T[2];
    for (int k = 0; k < 3; ++k) N[k] = z[k] - d * T[k];
    const double nl = std::sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
    for (double& x : N) x /= nl;
    B[0] = T[1] * N[2] - T[2] * N[1];
    B[1] = T[2] * N[0] - T[0] * N[2];
    B[2] = T[0] * N[1] - T[1] * N[0];
    for (int j = 0; j < nv; ++j) {
      const double a = 2 * pi * j / nv;
      m.vertices.push_back({p[0] + r * (std::cos(a) * N[0] + std::sin(a) * B[0]),
                            p[1] + r * (std::cos(a) * N[1] + std::sin(a) * B[1]),
                            p[2] + r * (std::cos(a) * N[2] + std::sin(a) * B[2])});
    }
  }
  auto id = [&](int i, int j) { return static_cast<Index>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      m.source_face.push_back(static_cast<Index>(m.source_face.size()));
      m.source_face.push_back(static_cast<Index>(m.source_face.size()));
      m.source_line.push_back(0);
      m.source_line.push_back(0);
    }
  m.format = "synthetic";
  const Surface s = validate_surface(m, "trefoil");
  ASSERT_EQ(s.components.size(), 1u);
  ASSERT_EQ(s.components[0].genus, 1);
  try {
    dls::compute_loops_dls(s, "trefoil");
    FAIL() << "a trefoil tube was answered";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::NotGraphRetractable) << e.what();
  }
}

TEST(DlsCoreGraphs, RefusesTheKnottedTunnelAndTheKnottyCup) {
  // Figure 4 of the paper (tools/knotty_solid.hpp, as tests/referee/dls_knotty.sh makes them): a box
  // with a knotted tunnel (genus 1) and the knotty cup (genus 2). The inside is a knot
  // complement (with a handle attached, for the cup), whose Voronoi complex must not
  // collapse to a graph; the engine refuses at the surface vertices, without denser samples.
  for (const bool cup : {false, true}) {
    const std::string name = cup ? "knotty cup" : "knotted tunnel";
    const Surface s = validate_surface(knotty::make_knotty_solid(cup, cup ? 0.22 : 0.2), name);
    ASSERT_EQ(s.components.size(), 1u) << name;
    ASSERT_EQ(s.components[0].genus, cup ? 2 : 1) << name;
    const dls::CoreGraphs g = dls::compute_core_graphs(s, 0);
    EXPECT_EQ(g.sample_level, 0) << name;
    EXPECT_GT(g.inside.facets_left, 0) << name;
    EXPECT_EQ(g.inside.pockets_punctured, 0) << name;
    EXPECT_NE(g.problem.find("the inside Voronoi 2-complex does not collapse to a graph"),
              std::string::npos)
        << name << ": " << g.problem;
    EXPECT_TRUE(g.knot_linking.empty()) << name;
    // Not asserted (a sampling artefact, docs/design.md): at these spacings the cup's outside
    // complex, which should not collapse either, does (cycle rank 23 at h = 0.22).
    std::printf("%s: inside %d of %d facets left; outside %d left, cycle rank %d\n", name.c_str(),
                g.inside.facets_left, g.inside.complex_facets, g.outside.facets_left,
                g.outside.cycle_rank);
  }
}

TEST(DlsCoreGraphs, RefusesBingsHouseWithAHandleAndAnswersTheSlitHouse) {
  // Bing's house with two rooms, thickened (tools/knotty_solid.hpp, as tests/referee/dls_house.sh
  // makes them, h = 0.25). With a solid handle outside (genus 1) the inside's medial axis is
  // the house plus an arc: no free edge, so the inside Voronoi complex must not collapse and
  // the engine refuses at the surface vertices. The same house with a slit in its middle
  // floor (genus 1) collapses to a circle on both sides and is certified: the refusal is the
  // house's doing, not the thin walls' sampling.
  using knotty::House;
  const char* reason = "the inside Voronoi 2-complex does not collapse to a graph";
  for (const House shape : {House::Handle, House::Slit}) {
    const bool slit = shape == House::Slit;
    const std::string name = slit ? "slit house" : "house with a handle";
    const Surface s = validate_surface(knotty::make_house(shape, 0.25), name);
    ASSERT_EQ(s.components.size(), 1u) << name;
    ASSERT_EQ(s.components[0].genus, 1) << name;
    const dls::CoreGraphs g = dls::compute_core_graphs(s, 0);
    EXPECT_EQ(g.sample_level, 0) << name;
    std::printf("%s: inside %d of %d facets left, cycle rank %d; outside %d of %d left, "
                "cycle rank %d\n",
                name.c_str(), g.inside.facets_left, g.inside.complex_facets, g.inside.cycle_rank,
                g.outside.facets_left, g.outside.complex_facets, g.outside.cycle_rank);
    if (slit) {
      EXPECT_TRUE(g.problem.empty()) << name << ": " << g.problem;
      EXPECT_EQ(g.inside.facets_left, 0) << name;
      EXPECT_EQ(g.outside.facets_left, 0) << name;
      EXPECT_EQ(std::llabs(g.knot_linking_determinant), 1) << name;
    } else {
      EXPECT_GT(g.inside.facets_left, 0) << name;
      EXPECT_EQ(g.inside.pockets_punctured, 0) << name;
      EXPECT_NE(g.problem.find(reason), std::string::npos) << name << ": " << g.problem;
      EXPECT_TRUE(g.knot_linking.empty()) << name;
      // Collapsing a 2-complex by free edges is confluent (removing a facet takes no free
      // edge from another), so the facets left do not depend on the order.
      const dls::CoreGraphs e =
          dls::compute_core_graphs(s, 0, 0, false, dls::CollapseOrder::Euclidean);
      EXPECT_EQ(e.inside.facets_left, g.inside.facets_left) << name;
    }
  }
  // The plain house is a 3-ball (genus 0): the CLI answers "no loops" without core graphs,
  // but its inside complex is the house all the same.
  const Surface p = validate_surface(knotty::make_house(House::Plain, 0.25), "house");
  ASSERT_EQ(p.components[0].genus, 0);
  const dls::CoreGraphs g = dls::compute_core_graphs(p, 0, 0);
  EXPECT_GT(g.inside.facets_left, 0);
  EXPECT_NE(g.problem.find(reason), std::string::npos) << g.problem;
  EXPECT_EQ(g.outside.facets_left, 0);
  EXPECT_EQ(g.outside.cycle_rank, 0);
}

TEST(DlsCoreGraphs, StrictModeRefusesExtraCyclesTheCertificateAccepts) {
  const std::string path = testing_data::example("casting.off");
  const Surface s = validate_surface(read_mesh(path), path);
  const dls::CoreGraphs relaxed = dls::compute_core_graphs(s, 0, 0, false);
  ASSERT_TRUE(relaxed.problem.empty()) << relaxed.problem;
  const int g = s.components[0].genus;
  ASSERT_TRUE(relaxed.inside.cycle_rank != g || relaxed.outside.cycle_rank != g)
      << "casting's vertices no longer give extra cycles: pick another mesh for this test";
  const dls::CoreGraphs strict = dls::compute_core_graphs(s, 0, 0, true);
  EXPECT_NE(strict.problem.find("cycle rank"), std::string::npos) << strict.problem;
  // On eight the paper's condition holds as it is.
  const std::string eight = testing_data::example("eight.off");
  const Surface e = validate_surface(read_mesh(eight), eight);
  const dls::CoreGraphs es = dls::compute_core_graphs(e, 0, 0, true);
  EXPECT_TRUE(es.problem.empty()) << es.problem;
  EXPECT_EQ(es.inside.cycle_rank, e.components[0].genus);
  EXPECT_EQ(es.outside.cycle_rank, e.components[0].genus);
}

TEST(DlsCoreGraphs, SphereNeedsNoKnots) {
  const Surface s = validate_surface(testing::make_tetrahedron(), "tet");
  const std::vector<std::vector<Index>> loops = {{0, 1, 2}};
  const auto graphs = dls::core_graphs_for(s, loops, "tet");
  const auto c = dls::classify_loops_dls(s, graphs, loops);
  EXPECT_EQ(c[0].kind, LoopClassKind::Neither);
  EXPECT_TRUE(c[0].inside_linking.empty());
}

TEST(DlsDetect, RejectsAWalkThatLeavesTheEdges) {
  const Surface s = validate_surface(testing::make_torus(12, 6), "torus");
  EXPECT_THROW(dls::core_graphs_for(s, {{0, 14, 1}}, "torus"), Error);
}

}  // namespace
}  // namespace htloops
