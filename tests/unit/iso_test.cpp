// Volumes and iso-surfaces: ITK readers and writers, marching tetrahedra on synthetic
// implicit volumes of known genus (the CLI on volumes: tests/cli/iso_cli_test.cpp).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "htloops/core/errors.hpp"
#include "htloops/complex/grid_complex.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/mesh/surface.hpp"
#include "scalar_fields.hpp"

namespace {

namespace fs = std::filesystem;
using namespace htloops;
using namespace htloops::testing_fields;

fs::path scratch() {
  const fs::path d = fs::path(HTLOOPS_TEST_OUTPUT_DIR) / ("iso_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// Genus of each component, sorted.
std::multiset<int> genera(const Surface& s) {
  std::multiset<int> g;
  for (const SurfaceComponent& c : s.components) g.insert(c.genus);
  return g;
}

// Every directed edge appears exactly once and its reverse exactly once: closed, manifold
// along edges, consistently oriented (before any re-winding by validate_surface).
void expect_consistent(const TriangleMesh& m) {
  std::map<std::pair<Index, Index>, int> directed;
  for (const Triangle& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    ASSERT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " used twice in one direction";
    ASSERT_EQ(directed.count({e.second, e.first}), 1u) << "boundary edge";
  }
}

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const Triangle& t : m.triangles) {
    const Point &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
          a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
  }
  return v;
}

Surface extract(const ScalarVolume& v, double iso, bool above, TriangleMesh* raw = nullptr) {
  IsoOptions o;
  o.iso = iso;
  o.inside_above = above;
  TriangleMesh m = extract_iso_surface(v, o);
  expect_consistent(m);
  if (raw) *raw = m;
  return validate_surface(std::move(m), "iso");
}

TEST(IsoSurface, TorusHasGenusOneAndPointsOutwards) {
  const ScalarVolume v = sample({40, 40, 20}, 0.1, {-2, -2, -1}, torus(1.2, 0.45));
  TriangleMesh m;
  const Surface s = extract(v, 0, true, &m);
  EXPECT_EQ(genera(s), (std::multiset<int>{1}));
  EXPECT_EQ(s.reoriented_triangles, 0);
  // The enclosed volume is close to the torus's 2 pi^2 R r^2, and positive (outward normals).
  const double exact = 2 * M_PI * M_PI * 1.2 * 0.45 * 0.45;
  EXPECT_NEAR(signed_volume(m), exact, 0.05 * exact);
}

TEST(IsoSurface, InsideBelowIsTheComplementClosedAtTheBoundary) {
  // Inside = values < 0: the box minus the solid torus, bounded by the box and the torus.
  const ScalarVolume v = sample({40, 40, 20}, 0.1, {-2, -2, -1}, torus(1.2, 0.45));
  TriangleMesh m;
  const Surface s = extract(v, 0, false, &m);
  EXPECT_EQ(genera(s), (std::multiset<int>{0, 1}));
  EXPECT_GT(signed_volume(m), 0);  // box minus torus: outward overall
}

TEST(IsoSurface, SlabWithSixHolesHasGenusSix) {
  const ScalarVolume v =
      sample({70, 50, 16}, 0.05, {-1.75, -1.25, -0.4}, holey_slab(1.5, 1.0, 0.2, 3, 2, 0.2));
  EXPECT_EQ(genera(extract(v, 0, true)), (std::multiset<int>{6}));
}

TEST(IsoSurface, ManySmallAndNestedComponentsAreKept) {
  // A hollow ball (two spheres), a ball in its cavity, 27 tiny balls of about 1.5 voxels and
  // single voxels: every component is a sphere.
  std::vector<Field> parts;
  parts.push_back([](double x, double y, double z) {
    const double r = std::sqrt(x * x + y * y + z * z);
    return std::min(1.0 - r, r - 0.7);
  });
  parts.push_back(ball(0.3, {0, 0, 0}));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) parts.push_back(ball(0.08, {1.3 + 0.25 * i, -0.6 + 0.3 * j, -0.6 + 0.3 * k}));
  ScalarVolume v = sample({60, 30, 30}, 0.05, {-1.2, -0.75, -0.75}, unite(parts));
  v.values[v.index(2, 2, 2)] = 1;  // a lone voxel inside: an octahedron-like sphere
  v.values[v.index(2, 27, 27)] = 1;
  const Surface s = extract(v, 0, true);
  const std::vector<int> zeros(2 + 1 + 27 + 2, 0);
  EXPECT_EQ(genera(s), (std::multiset<int>(zeros.begin(), zeros.end())));
}

TEST(IsoSurface, OneInsidePointGivesItsKuhnLink) {
  ScalarVolume v = sample({3, 3, 3}, 1, {0, 0, 0}, [](double, double, double) { return 0.0; });
  v.values[v.index(1, 1, 1)] = 1;
  TriangleMesh m;
  const Surface s = extract(v, 0.5, true, &m);
  EXPECT_EQ(m.vertices.size(), 14u);  // the 14 Kuhn edges at a grid point
  EXPECT_EQ(m.triangles.size(), 24u);  // the 24 tets around it
  EXPECT_EQ(genera(s), (std::multiset<int>{0}));
}

TEST(IsoSurface, OneVoxelThickRingIsClosedOnBothSides) {
  // 4 x 4 x 1 voxels, the border inside: only the padding closes it, above and below.
  ScalarVolume v = sample({4, 4, 1}, 1, {0, 0, 0}, [](double x, double y, double) {
    return (x == 0 || y == 0 || x == 3 || y == 3) ? 1.0 : 0.0;
  });
  EXPECT_EQ(genera(extract(v, 1, true)), (std::multiset<int>{1}));
}

TEST(IsoSurface, ShapesCutByTheVolumeBoundaryAreClosed) {
  // The grid stops at z = 0, the torus's equator: half a solid torus, still genus 1; the
  // slab is wider than the grid: still one hole per hole.
  const ScalarVolume half = sample({40, 40, 10}, 0.1, {-2, -2, 0}, torus(1.2, 0.45));
  EXPECT_EQ(genera(extract(half, 0, true)), (std::multiset<int>{1}));
  const ScalarVolume cut =
      sample({50, 40, 16}, 0.05, {-1.25, -1.0, -0.4}, holey_slab(1.5, 1.2, 0.2, 3, 2, 0.2));
  EXPECT_EQ(genera(extract(cut, 0, true)), (std::multiset<int>{6}));
}

TEST(IsoSurface, ValuesExactlyAtTheIsoValueCountAsAbove) {
  // A binary torus mask (0/1) at iso 1: every inside value equals the iso-value.
  ScalarVolume v = sample({40, 40, 20}, 0.1, {-2, -2, -1}, torus(1.2, 0.45));
  for (double& x : v.values) x = x >= 0 ? 1 : 0;
  TriangleMesh above_mesh, below_mesh;
  const Surface above = extract(v, 1, true, &above_mesh);
  EXPECT_EQ(genera(above), (std::multiset<int>{1}));
  const Surface below = extract(v, 1, false, &below_mesh);
  EXPECT_EQ(genera(below), (std::multiset<int>{0, 1}));
  // A checkerboard of values all equal to the iso-value but one: the rule decides, no
  // degenerate triangle (validate_surface checks zero area and coincident vertices).
  ScalarVolume flat = sample({6, 6, 6}, 1, {0, 0, 0}, [](double, double, double) { return 2.0; });
  flat.values[flat.index(3, 3, 3)] = 1;
  EXPECT_EQ(genera(extract(flat, 2, false)), (std::multiset<int>{0}));
  EXPECT_EQ(genera(extract(flat, 2, true)), (std::multiset<int>{0, 0}));  // box and the hole
}

TEST(IsoSurface, DirectionWithNegativeDeterminantKeepsNormalsOutwards) {
  ScalarVolume v = sample({40, 40, 20}, 0.1, {-2, -2, -1}, torus(1.2, 0.45));
  v.direction = {-1, 0, 0, 0, 1, 0, 0, 0, 1};
  TriangleMesh m;
  extract(v, 0, true, &m);
  EXPECT_GT(signed_volume(m), 0);
}

// K from the grid is a triangulated ball (Euler characteristic 1) in which the surface is a
// subcomplex (label_sides checks each triangle is a face of two tets on opposite sides); its
// inside tets form a solid of the component's genus g (chi = 1 - g).
TEST(GridVolume, IsATriangulatedBallAroundEachComponent) {
  ScalarVolume v = sample({70, 50, 16}, 0.05, {-1.75, -1.25, -0.4},
                          unite({holey_slab(1.3, 1.0, 0.2, 3, 1, 0.2), ball(0.1, {1.55, 0, 0})}));
  IsoGrid grid;
  grid.volume = &v;
  grid.options.iso = 0;
  Surface s = validate_surface(extract_iso_surface(v, grid.options, nullptr, &grid.vertex_edges), "iso");
  ASSERT_EQ(genera(s), (std::multiset<int>{0, 3}));
  for (const SurfaceComponent& c : s.components) {
    const ComponentMesh m = extract_component(s, c.id);
    const VolumeComplex k = build_complex_grid(grid, m, "iso");
    auto euler = [&](bool only_inside) {
      std::set<std::array<Index, 2>> edges;
      std::set<std::array<Index, 3>> faces;
      std::set<Index> points;
      std::int64_t tets = 0;
      for (std::size_t t = 0; t < k.tets.size(); ++t) {
        if (only_inside && !k.inside[t]) continue;
        ++tets;
        Tet q = k.tets[t];
        std::sort(q.begin(), q.end());
        for (int a = 0; a < 4; ++a) {
          points.insert(q[a]);
          for (int b = a + 1; b < 4; ++b) {
            edges.insert({q[a], q[b]});
            for (int d = b + 1; d < 4; ++d) faces.insert({q[a], q[b], q[d]});
          }
        }
      }
      return static_cast<std::int64_t>(points.size()) - static_cast<std::int64_t>(edges.size()) +
             static_cast<std::int64_t>(faces.size()) - tets;
    };
    EXPECT_EQ(euler(false), 1) << "component " << c.id;
    EXPECT_EQ(euler(true), 1 - c.genus) << "component " << c.id;
  }
}

TEST(GridVolume, AutoPrefersTheGridUnlessItsBoxIsLargeForTheSurface) {
  // A torus: small box (true). A big ball in a 64^3 box: 250k grid points for some 30k
  // triangles (false).
  const ScalarVolume small = sample({40, 40, 20}, 0.1, {-2, -2, -1}, torus(1.2, 0.45));
  const ScalarVolume big = sample({64, 64, 64}, 1, {-32, -32, -32}, ball(30, {0, 0, 0}));
  for (const ScalarVolume* v : {&small, &big}) {
    IsoGrid grid;
    grid.volume = v;
    grid.options.iso = 0;
    const Surface s = validate_surface(extract_iso_surface(*v, grid.options, nullptr, &grid.vertex_edges), "iso");
    ASSERT_EQ(s.components.size(), 1u);
    const ComponentMesh m = extract_component(s, 0);
    EXPECT_EQ(prefer_grid_complex(grid, m), v == &small) << m.triangles.size() << " triangles";
  }
}

// ---- files -------------------------------------------------------------------------

TEST(VolumeIo, RoundTripThroughEveryWriter) {
  ScalarVolume v = sample({7, 5, 4}, 1, {0, 0, 0}, [](double x, double y, double z) {
    return x + 10 * y + 100 * z;
  });
  v.spacing = {0.5, 0.25, 2};
  v.origin = {1, -2, 3};
  const fs::path d = scratch();
  for (const char* name : {"a.nrrd", "a.nhdr", "a.mha", "a.mhd", "a.nii", "a.nii.gz", "a.hdr", "a.vtk"}) {
    SCOPED_TRACE(name);
    const std::string p = (d / name).string();
    write_volume(v, p, VoxelType::Int16, std::string(name) == "a.nrrd");
    const ScalarVolume r = read_volume(p);
    EXPECT_EQ(r.dims, v.dims);
    EXPECT_EQ(r.file_type, VoxelType::Int16);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(r.spacing[i], v.spacing[i], 1e-6);
      EXPECT_NEAR(r.origin[i], v.origin[i], 1e-5);
    }
    EXPECT_EQ(r.values, v.values);
  }
}

TEST(VolumeIo, RawNeedsTheRightSize) {
  const fs::path d = scratch();
  const std::string p = (d / "v.raw").string();
  {
    std::ofstream f(p, std::ios::binary);
    for (int i = 0; i < 2 * 3 * 4; ++i) {
      const std::uint16_t x = static_cast<std::uint16_t>(256 * i + 1);
      f.write(reinterpret_cast<const char*>(&x), 2);
    }
  }
  RawVolumeSpec spec;
  spec.dims = {2, 3, 4};
  spec.type = VoxelType::UInt16;
  ScalarVolume v = read_volume(p, &spec);
  EXPECT_EQ(v.values[2], 513);  // 0x0201, written little-endian
  spec.big_endian = true;
  v = read_volume(p, &spec);
  EXPECT_EQ(v.values[2], 258);  // the same bytes read big-endian: 0x0102
  spec.dims = {2, 3, 5};
  try {
    read_volume(p, &spec);
    FAIL() << "wrong size accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Malformed);
    EXPECT_NE(std::string(e.what()).find("48 bytes"), std::string::npos) << e.what();
  }
}

}  // namespace
