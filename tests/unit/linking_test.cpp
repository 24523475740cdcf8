// The linking engine: the exact crossing predicate against an independent linking number,
// the linking form of constructed surfaces, and the engine against HanTun.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "htloops/dls/linking_number.hpp"
#include "htloops/pipeline/engines.hpp"
#include "htloops/linking/linking_form.hpp"
#include "htloops/linking/symbolic.hpp"
#include "htloops/hantun/hantun.hpp"
#include "htloops/topology/surface_homology.hpp"
#include "htloops/topology/walk.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/mesh/surface.hpp"
#include "synthetic.hpp"

namespace htloops {
namespace {

using linking::CrossingTest;
using linking::Projection;

// lk(a, b) mod 2 by the projected crossings where a passes above b (cross_edges).
int crossing_parity(const std::vector<Point>& a, const std::vector<Point>& b, const Point& d) {
  std::vector<Point> pts = a;
  pts.insert(pts.end(), b.begin(), b.end());
  Projection pr;
  pr.d = d;
  pr.points = &pts;
  const Index na = static_cast<Index>(a.size()), nb = static_cast<Index>(b.size());
  int parity = 0;
  for (Index i = 0; i < na; ++i)
    for (Index j = 0; j < nb; ++j) {
      const CrossingTest t = linking::cross_edges(pr, i, (i + 1) % na, na + j, na + (j + 1) % nb);
      EXPECT_FALSE(t.degenerate);
      if (t.crosses && t.first_above) parity ^= 1;
    }
  return parity;
}

std::vector<Point> circle(Point c, Point u, Point v, double r, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  std::vector<Point> out;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::acos(-1.0) * k / n;
    const double rr = r * (1 + jitter(rng));
    Point p;
    for (int i = 0; i < 3; ++i) p[i] = c[i] + rr * (std::cos(t) * u[i] + std::sin(t) * v[i]) + jitter(rng) * 0.1;
    out.push_back(p);
  }
  return out;
}

TEST(LinkingPrimitive, ParityOfCrossingsIsTheLinkingNumberModTwo) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> shift(-0.4, 2.4);
  const Point d{0.3826834323650898, 0.5720614028176843, 0.7253743710122876};
  int linked = 0, unlinked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<Point> a = circle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1.0, 9 + trial % 7, rng);
    const std::vector<Point> b =
        circle({shift(rng), 0.1 * shift(rng), 0.05}, {1, 0, 0}, {0, 0.2, 1}, 0.8, 7 + trial % 5, rng);
    const std::int64_t lk = dls::linking_number(a, b);
    const int parity = crossing_parity(a, b, d);
    EXPECT_EQ(parity, static_cast<int>(std::abs(lk) % 2)) << "trial " << trial;
    // lk is symmetric: so is its parity, seen with the roles swapped.
    EXPECT_EQ(crossing_parity(b, a, d), parity) << "trial " << trial;
    (lk % 2 ? linked : unlinked)++;
  }
  EXPECT_GT(linked, 20);  // both cases were tried
  EXPECT_GT(unlinked, 20);
}

TEST(LinkingPrimitive, HopfLinkAndUnlink) {
  const std::vector<Point> a{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  const std::vector<Point> hopf{{1, 1, -1}, {3, 1, -1}, {3, 1, 1}, {1, 1, 1}};
  const std::vector<Point> apart{{5, 1, -1}, {7, 1, -1}, {7, 1, 1}, {5, 1, 1}};
  for (const Point& d : {Point{0.38, 0.57, 0.72}, Point{-0.62, 0.43, 0.65}}) {
    EXPECT_EQ(crossing_parity(a, hopf, d), 1);
    EXPECT_EQ(crossing_parity(a, apart, d), 0);
  }
}

// Local edge ids of the closed walk through these vertices of a component.
std::vector<Index> walk_of(const ComponentMesh& m, const std::vector<Index>& vertices) {
  return walk_edges(m, vertices);
}

struct TorusCycles {
  Surface surface;
  ComponentMesh mesh;
  std::vector<Index> meridian, longitude, inner_longitude;
};

TorusCycles torus_cycles(int nu, int nv, double R, double r) {
  TorusCycles t;
  t.surface = validate_surface(testing::make_torus(nu, nv, R, r), "torus");
  t.mesh = extract_component(t.surface, 0);
  std::vector<Index> m, l, li;
  for (int j = 0; j < nv; ++j) m.push_back(j);                     // i = 0: around the tube
  for (int i = 0; i < nu; ++i) l.push_back(i * nv);                // j = 0: outer equator
  for (int i = 0; i < nu; ++i) li.push_back(i * nv + nv / 2);      // inner equator
  t.meridian = walk_of(t.mesh, m);
  t.longitude = walk_of(t.mesh, l);
  t.inner_longitude = walk_of(t.mesh, li);
  for (Index e : t.meridian) EXPECT_GE(e, 0);
  for (Index e : t.longitude) EXPECT_GE(e, 0);
  for (Index e : t.inner_longitude) EXPECT_GE(e, 0);
  return t;
}

bool has(const Z2Vec& row, int j) { return std::binary_search(row.begin(), row.end(), j); }
bool at(const linking::LinkingForm& f, int i, int j) { return has(f.V[i], j); }

// On a torus, lk(meridian, longitude+) = 0 (the pushed longitude misses the meridian's disk)
// and lk(longitude, meridian+) = 1 (the longitude runs through the pushed meridian's disk):
// the meridian spans the handle space (left kernel), the longitude the tunnel space.
TEST(LinkingForm, TorusMeridianIsHandleLongitudeIsTunnel) {
  for (double r : {0.7, 0.004}) {  // 0.004: a thin tube, the walls 0.008 apart
    const TorusCycles t = torus_cycles(32, 12, 2.0, r);
    std::vector<Index> sum = t.meridian;  // shares a vertex with the longitude
    sum.insert(sum.end(), t.longitude.begin(), t.longitude.end());
    const auto f = linking::compute_linking_form(
        t.mesh, {t.meridian, t.longitude, t.inner_longitude, sum}, 2);
    EXPECT_FALSE(at(f, 0, 0));
    EXPECT_FALSE(at(f, 0, 1));
    EXPECT_FALSE(at(f, 0, 2));
    EXPECT_TRUE(at(f, 1, 0)) << "r " << r;
    EXPECT_FALSE(at(f, 1, 1));
    EXPECT_FALSE(at(f, 1, 2));  // two longitudes share no vertex: unlinked
    EXPECT_TRUE(at(f, 2, 0));
    EXPECT_FALSE(at(f, 2, 2));
    // Linear on chains: the sum's row and column are the sums of the rows and columns.
    for (int j = 0; j < 4; ++j) EXPECT_EQ(at(f, 3, j), at(f, 0, j) != at(f, 1, j)) << j;
    for (int i = 0; i < 4; ++i) EXPECT_EQ(at(f, i, 3), at(f, i, 0) != at(f, i, 1)) << i;
    // V + V^T is the intersection form: meridian . longitude = 1.
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const bool o = has(f.omega[i], j);
        EXPECT_EQ(o, at(f, i, j) != at(f, j, i)) << i << " " << j;
      }
    EXPECT_TRUE(has(f.omega[0], 1));
  }
}

// A ring of eight unit cubes around an empty one: every face coplanar with its neighbours,
// vertices on a lattice (exact degeneracies everywhere but for the projection direction).
TriangleMesh cube_ring() {
  std::map<std::array<int, 3>, Index> ids;
  TriangleMesh m;
  auto vid = [&](int x, int y, int z) {
    auto [it, fresh] = ids.emplace(std::array<int, 3>{x, y, z}, static_cast<Index>(m.vertices.size()));
    if (fresh) m.vertices.push_back({double(x), double(y), double(z)});
    return it->second;
  };
  auto filled = [](int x, int y, int z) {
    return z == 0 && x >= 0 && x < 3 && y >= 0 && y < 3 && !(x == 1 && y == 1);
  };
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) {
      if (!filled(x, y, 0)) continue;
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          int n[3] = {x, y, 0};
          n[axis] += side ? 1 : -1;
          if (filled(n[0], n[1], n[2])) continue;
          // The face's four corners, counterclockwise seen from outside.
          const int a = (axis + 1) % 3, b = (axis + 2) % 3;
          int c[4][3];
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            c[k][0] = x, c[k][1] = y, c[k][2] = 0;
            c[k][axis] += side;
            c[k][a] += du[k];
            c[k][b] += dv[k];
          }
          Index q[4];
          for (int k = 0; k < 4; ++k) q[k] = vid(c[k][0], c[k][1], c[k][2]);
          if (side)
            m.triangles.push_back({q[0], q[1], q[2]}), m.triangles.push_back({q[0], q[2], q[3]});
          else
            m.triangles.push_back({q[0], q[2], q[1]}), m.triangles.push_back({q[0], q[3], q[2]});
        }
    }
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    m.source_face.push_back(static_cast<Index>(t));
    m.source_line.push_back(0);
  }
  m.format = "synthetic";
  return m;
}

// Each loop of `a` has its class in the span of `b`'s loops of the same kind, and both have
// g of each kind per component.
void expect_same_spaces(const Surface& s, const LoopSet& a, const LoopSet& b) {
  ASSERT_EQ(a.components.size(), b.components.size());
  for (size_t c = 0; c < a.components.size(); ++c) {
    const ComponentMesh m = extract_component(s, static_cast<Index>(c));
    const SurfaceHomology h(m);
    std::vector<Index> local(s.mesh.vertices.size(), -1);
    for (Index v = 0; v < m.num_vertices(); ++v) local[m.global_vertex[v]] = v;
    auto coords = [&](const Loop& l) {
      std::vector<Index> w;
      for (Index v : l.vertices) w.push_back(local[v]);
      return h.sparse_coordinates(walk_edges(m, w));
    };
    for (LoopKind kind : {LoopKind::Handle, LoopKind::Tunnel}) {
      Z2Echelon span(h.rank());
      int nb = 0, na = 0;
      for (const Loop& l : b.components[c].loops)
        if (l.kind == kind) {
          EXPECT_TRUE(span.add(coords(l)));
          ++nb;
        }
      for (const Loop& l : a.components[c].loops)
        if (l.kind == kind) {
          EXPECT_FALSE(span.add(coords(l))) << loop_kind_name(kind);
          ++na;
        }
      EXPECT_EQ(na, m.genus);
      EXPECT_EQ(nb, m.genus);
    }
  }
}

TriangleMesh wound_inward(TriangleMesh m) {
  for (Triangle& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

TEST(LinkingEngine, SameHandleAndTunnelSpacesAsHantun) {
  const std::vector<std::pair<std::string, TriangleMesh>> meshes{
      // Wound inward: the push-off must still go to the outside, not to the normals' side.
      {"inward torus", wound_inward(testing::make_torus(24, 10))},
      {"inward cube ring", wound_inward(cube_ring())},
      {"torus", testing::make_torus(24, 10)},
      {"thin torus", testing::make_torus(40, 8, 2.0, 0.01)},
      {"two tori", testing::disjoint_union(testing::make_torus(20, 8),
                                           testing::make_torus(16, 8, 1.0, 0.3, {7, 0, 0}))},
      {"cube ring", cube_ring()}};
  for (const auto& [name, mesh] : meshes) {
    SCOPED_TRACE(name);
    const Surface s = validate_surface(mesh, name);
    const LoopSet lk = compute_loops_linking(s, name);
    const LoopSet ht = compute_loops_hantun(s, name);
    for (const ComponentLoops& c : lk.components) {
      EXPECT_TRUE(c.linking.certified);
      EXPECT_TRUE(c.linking.fallback.empty());
    }
    expect_same_spaces(s, lk, ht);
    expect_same_spaces(s, ht, lk);
  }
}

// A component whose certificate fails is computed by HanTun, and the summary says why.
TEST(LinkingEngine, FailedCertificateFallsBackToHantun) {
  const Surface s = validate_surface(testing::make_torus(24, 10), "torus");
  LinkingOptions o;
  o.fail_certificates = true;
  const LoopSet lk = compute_loops_linking(s, "torus", o);
  ASSERT_EQ(lk.components.size(), 1u);
  const ComponentLoops& c = lk.components[0];
  EXPECT_TRUE(c.linking.used);
  EXPECT_FALSE(c.linking.certified);
  EXPECT_FALSE(c.linking.fallback.empty());
  EXPECT_FALSE(c.volume_method.empty());  // HanTun built a volume complex
  EXPECT_NE(c.volume_method, "none (linking form)");
  expect_same_spaces(s, lk, compute_loops_hantun(s, "torus"));
}

TEST(LinkingEngine, SameLoopsForAnyThreadCount) {
  const Surface s = validate_surface(cube_ring(), "ring");
  LinkingOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const LoopSet a = compute_loops_linking(s, "ring", one), b = compute_loops_linking(s, "ring", two);
  ASSERT_EQ(a.all_loops().size(), b.all_loops().size());
  for (size_t i = 0; i < a.all_loops().size(); ++i)
    EXPECT_EQ(a.all_loops()[i].vertices, b.all_loops()[i].vertices);
}

}  // namespace
}  // namespace htloops
