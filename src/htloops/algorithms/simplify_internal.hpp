// Internal to simplify_topology() (algorithms/simplify.hpp), not installed: what its source
// files share. simplify_caps.cpp builds and checks the cap of one loop (a Plan) and applies
// plans to a mesh; simplify_surface_loops.cpp finds loops on the surface alone; the round
// driver (simplify_round_driver.hpp) uses both, and the small checks and texts below.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "htloops/algorithms/simplify.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/mesh/triangle_index.hpp"
#include "htloops/topology/loop_set.hpp"
#include "htloops/topology/z2.hpp"
#include "htloops/util/number_text.hpp"

namespace htloops::detail {

inline std::uint64_t key(Index a, Index b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// Directed edge a->b of a triangle -> that triangle (each directed edge is on one triangle
// of an oriented closed manifold).
class DirectedEdges {
 public:
  explicit DirectedEdges(const std::vector<Triangle>& triangles) {
    face_.reserve(3 * triangles.size());
    for (size_t t = 0; t < triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        face_.emplace(key(triangles[t][k], triangles[t][(k + 1) % 3]), static_cast<Index>(t));
  }
  Index face(Index a, Index b) const {
    const auto it = face_.find(key(a, b));
    return it == face_.end() ? -1 : it->second;
  }

 private:
  std::unordered_map<std::uint64_t, Index> face_;
};

// How one loop is removed: the faces on each side at each loop vertex, where the two copies
// of the vertex go, and the triangulation of the caps.
struct Plan {
  const Loop* loop = nullptr;
  std::vector<std::vector<Index>> right_fan;  // per loop vertex: faces that take the new copy
  std::vector<Index> left_faces;              // faces that keep the (moved) loop vertices
  std::vector<Point> left_position, right_position;
  // A ring of points just off the surface on the cap's side (inside for a handle, outside
  // for a tunnel): the caps leave the surface across it. The cap is the ring [0, n) and
  // interior points; it is made in two copies, one per side.
  std::vector<Point> ring;
  std::vector<Point> cap_points, left_cap, right_cap;
  std::vector<std::array<Index, 3>> cap;      // into cap_points, as the right copy runs
  double cap_area = 0;
  std::vector<Index> touched_vertices;        // loop vertices and their neighbours
};

// How the two copies of the cap's ring move apart (see make_plan).
enum class Separation { CapNormal, Across, Blend, CapVertexNormal };
constexpr int kSeparations = 4;
// The cap inside the ring: the minimum-area triangulation of the ring, a smooth disk of
// rings relaxed towards a discrete harmonic surface, or a cone from the ring's centre.
enum class CapShape { MinimumArea, Harmonic, Cone };
constexpr int kCapShapes = 3;
constexpr int kHarmonicRings = 4;
// How deep the ring lies below the surface, times the distance from a loop vertex to its
// nearest neighbour: thin bridges and blades need shallow rings.
constexpr double kDepths[] = {0.5, 0.1, 0.02};
constexpr int kNumDepths = 3;
constexpr int kPerShape = kSeparations * 2 * kNumDepths;
// The variants tried for a loop, in order: for each cap shape and depth, each separation
// with options.offset, then with a quarter of it.
constexpr int kVariants = kPerShape * kCapShapes;

// The first variant of `loop`'s cap, from variant `from` on, that passes the local check
// (plan_intersects): its index and plan, or no plan and why none does. Variants of one
// depth and shape share their cap disk (the minimum-area one costs O(n^3)), made once for
// them. Reads only its arguments, so that loops can be searched in parallel.
struct VariantSearch {
  int from = -1;
  int found = kVariants;
  std::optional<Plan> plan;
  std::string reason;
};

VariantSearch search_variants(const TriangleMesh& mesh, const DirectedEdges& directed,
                              const TriangleIndex& index, const Loop& loop, int from,
                              double outward, double offset);

// The mesh with `plans` applied to `base`. owner[t] is the plan that made or changed
// triangle t, or -1.
TriangleMesh apply_plans(const TriangleMesh& base, const std::vector<const Plan*>& plans,
                         std::vector<Index>& owner);

// The surface midway between a plan's two caps, in `mesh`'s coordinates before the plan
// moves anything: the strip from each loop vertex to the ring, then the cap inside the ring.
std::vector<std::array<Point, 3>> middle_cap(const TriangleMesh& mesh, const Plan& plan);

// Base points per component for loops found on the surface alone (surface_candidates).
constexpr int kSurfaceBases = 24;

// Loops found on the surface alone, without a volume complex (for when TetGen fails on a
// surface made by earlier rounds, or every loop of a round was refused): simple cycles whose
// Z/2 class is not zero, which therefore do not separate their component. A removal along
// such a loop lowers the genus by exactly one whichever side it is capped on; the checks
// decide which side admits an embedded cap (a cap inside the solid shows that the loop
// bounds there, i.e. that it is a handle loop; outside, a tunnel loop).
struct SurfaceCandidate {
  Loop loop;
  Z2Vec coordinates;  // class in H1 of its component, in that component's basis
};

// For `bases` base points per component of positive genus, spread by farthest-point
// sampling (each from the ones before), the shortest-path tree from the point: an edge off
// the tree closes a cycle (the two tree paths to their meeting point and the edge), simple
// by construction. Per base point the shortest such cycles with independent non-zero
// classes are kept, 2g of them (the greedy homology basis through the tree, after
// Erickson and Whittlesey). Distinct cycles only, the shortest first.
std::vector<SurfaceCandidate> surface_candidates(const Surface& surface, int bases);

// Checks and texts of the rounds (simplify.cpp).
std::vector<int> genus_by_component(const Surface& s);
// Whether a validated result kept its winding (so the operation's orientation was
// consistent) and has the `expected` genus per component.
bool as_expected(const Surface& s, const std::vector<int>& expected);
// "1.25 s"
std::string seconds_text(double s);

}  // namespace htloops::detail
