#include "htloops/algorithms/simplify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "htloops/algorithms/features.hpp"
#include "htloops/algorithms/simplify_tets.hpp"
#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/topology/surface_graph.hpp"
#include "htloops/pipeline/run_engine.hpp"
#include "htloops/topology/surface_homology.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/mesh/nesting.hpp"
#include "htloops/mesh/self_intersections.hpp"
#include "htloops/mesh/triangle_index.hpp"
#include "htloops/util/parallel_for.hpp"

namespace htloops {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::uint64_t key(Index a, Index b) {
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

// Faces around v, turning from the face with directed edge v->first until the face whose
// edge into v comes from `last`. Empty if the walk does not close (not a manifold star).
std::vector<Index> fan(const std::vector<Triangle>& triangles, const DirectedEdges& directed,
                       Index v, Index first, Index last) {
  std::vector<Index> faces;
  Index y = first;
  for (int guard = 0; guard < 10000; ++guard) {
    const Index f = directed.face(v, y);
    if (f < 0) return {};
    faces.push_back(f);
    const Triangle& t = triangles[f];
    // t is (v, y, x) up to rotation: x is the vertex after y.
    int at = 0;
    while (t[at] != v) ++at;
    const Index x = t[(at + 2) % 3];
    if (x == last) return faces;
    y = x;
  }
  return {};
}

// Minimum-area triangulation of the polygon q_0..q_{n-1} (no new vertices), avoiding
// triangles without area. O(n^3).
bool triangulate_min_area(const std::vector<Point>& q, double& area,
                          std::vector<std::array<Index, 3>>& out) {
  const size_t n = q.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> best(n * n, inf);
  std::vector<std::int32_t> split(n * n, -1);
  auto at = [n](size_t i, size_t k) { return i * n + k; };
  for (size_t i = 0; i + 1 < n; ++i) best[at(i, i + 1)] = 0;
  for (size_t gap = 2; gap < n; ++gap)
    for (size_t i = 0; i + gap < n; ++i) {
      const size_t k = i + gap;
      const double ik = norm(sub(q[k], q[i]));
      for (size_t j = i + 1; j < k; ++j) {
        const double sub_area = best[at(i, j)] + best[at(j, k)];
        if (!(sub_area < best[at(i, k)])) continue;
        const double a = triangle_area(q[i], q[j], q[k]);
        const double longest = std::max({ik, norm(sub(q[j], q[i])), norm(sub(q[k], q[j]))});
        if (!(a > 1e-9 * longest * longest)) continue;  // (nearly) collinear
        if (sub_area + a < best[at(i, k)]) {
          best[at(i, k)] = sub_area + a;
          split[at(i, k)] = static_cast<std::int32_t>(j);
        }
      }
    }
  if (!(best[at(0, n - 1)] < inf)) return false;
  area = best[at(0, n - 1)];
  std::vector<std::pair<size_t, size_t>> stack = {{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, k] = stack.back();
    stack.pop_back();
    if (k < i + 2) continue;
    const auto j = static_cast<size_t>(split[at(i, k)]);
    out.push_back({static_cast<Index>(i), static_cast<Index>(j), static_cast<Index>(k)});
    stack.emplace_back(i, j);
    stack.emplace_back(j, k);
  }
  return true;
}

constexpr size_t kMaxDynamicProgramVertices = 700;
// Base points per component for loops found on the surface alone (surface_candidates).
constexpr int kSurfaceBases = 24;

// A disk spanning `ring`: `rings` - 1 concentric copies of it shrunk towards its centre,
// relaxed (each interior point moved to the mean of its four neighbours, the ring fixed),
// and the centre; triangles run as the ring does. Appends the interior points to `points`.
void harmonic_disk(const std::vector<Point>& ring, int rings, std::vector<Point>& points,
                   std::vector<std::array<Index, 3>>& triangles) {
  const auto n = static_cast<Index>(ring.size());
  Point centre = {0, 0, 0};
  for (const Point& p : ring)
    for (int k = 0; k < 3; ++k) centre[k] += p[k] / static_cast<double>(n);
  // Point (r, i): ring r (0 = the given ring), position i; the centre comes last.
  auto id = [n](int r, Index i) { return static_cast<Index>(r) * n + (i % n); };
  points.resize(static_cast<size_t>(n) * static_cast<size_t>(rings) + 1);
  for (int r = 1; r < rings; ++r)
    for (Index i = 0; i < n; ++i) {
      const double t = static_cast<double>(r) / rings;
      for (int k = 0; k < 3; ++k) points[id(r, i)][k] = ring[i][k] + t * (centre[k] - ring[i][k]);
    }
  const auto c = static_cast<Index>(points.size() - 1);
  points[c] = centre;
  for (int iteration = 0; iteration < 60 && rings > 1; ++iteration) {
    for (int r = 1; r < rings; ++r)
      for (Index i = 0; i < n; ++i) {
        const Point& inner = r + 1 < rings ? points[id(r + 1, i)] : points[c];
        for (int k = 0; k < 3; ++k)
          points[id(r, i)][k] = 0.25 * (points[id(r - 1, i)][k] + inner[k] +
                                        points[id(r, i + n - 1)][k] + points[id(r, i + 1)][k]);
      }
    Point mean = {0, 0, 0};
    for (Index i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) mean[k] += points[id(rings - 1, i)][k] / static_cast<double>(n);
    points[c] = mean;
  }
  for (int r = 0; r + 1 < rings; ++r)
    for (Index i = 0; i < n; ++i) {
      triangles.push_back({id(r, i), id(r, i + 1), id(r + 1, i + 1)});
      triangles.push_back({id(r, i), id(r + 1, i + 1), id(r + 1, i)});
    }
  for (Index i = 0; i < n; ++i) triangles.push_back({id(rings - 1, i), id(rings - 1, i + 1), c});
}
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

struct Variant {
  Separation separation;
  double offset_factor;
  double depth;
  CapShape shape;
};
Variant variant_of(int v) {
  return {static_cast<Separation>(v % kSeparations), (v / kSeparations) % 2 == 0 ? 1.0 : 0.25,
          kDepths[(v / (2 * kSeparations)) % kNumDepths], static_cast<CapShape>(v / kPerShape)};
}

// What every cap of a loop shares, whatever its variant: the faces on each side at each loop
// vertex, the directions across the loop and off the surface there, and the room (the
// smallest distance from a loop vertex to a neighbour).
struct LoopFrame {
  std::vector<std::vector<Index>> right_fan;  // per loop vertex: faces that take the new copy
  std::vector<Index> left_faces;              // faces that keep the (moved) loop vertices
  std::vector<Point> unit_across, unit_normal;
  double room = std::numeric_limits<double>::infinity();
  std::vector<Index> touched_vertices;        // loop vertices and their neighbours
};

std::optional<LoopFrame> loop_frame(const TriangleMesh& mesh, const DirectedEdges& directed,
                                    const Loop& loop, std::string& reason) {
  const std::vector<Index>& v = loop.vertices;
  const size_t n = v.size();
  if (n < 3) {
    reason = "the loop has fewer than 3 vertices";
    return std::nullopt;
  }
  if (std::set<Index>(v.begin(), v.end()).size() != n) {
    reason = "the loop is not simple (it visits a vertex twice)";
    return std::nullopt;
  }
  LoopFrame frame;
  frame.right_fan.resize(n);
  frame.unit_across.resize(n);
  frame.unit_normal.resize(n);
  std::set<Index> touched;
  for (size_t i = 0; i < n; ++i) {
    const Index prev = v[(i + n - 1) % n], cur = v[i], next = v[(i + 1) % n];
    const std::vector<Index> left = fan(mesh.triangles, directed, cur, next, prev);
    const std::vector<Index> right = fan(mesh.triangles, directed, cur, prev, next);
    if (left.empty() || right.empty()) {
      reason = "the loop does not follow mesh edges at vertex " + std::to_string(cur);
      return std::nullopt;
    }
    // The copies move apart across the loop, within the surface: along n x t (n the vertex
    // normal, t the loop's direction), which points into the left faces, by `offset` times
    // the distance to the nearest neighbour, so that no face folds and the two caps stay
    // parallel.
    const Point& p = mesh.vertices[cur];
    Point normal = {0, 0, 0}, centre_left = {0, 0, 0};
    double nearest = std::numeric_limits<double>::infinity();
    for (const std::vector<Index>* side : {&left, &right})
      for (const Index f : *side) {
        const Triangle& t = mesh.triangles[f];
        normal = add(normal, triangle_normal(mesh.vertices[t[0]], mesh.vertices[t[1]],
                                             mesh.vertices[t[2]]));
        for (const Index x : t) {
          touched.insert(x);
          if (x != cur) nearest = std::min(nearest, norm(sub(mesh.vertices[x], p)));
          if (side == &left)
            for (int k = 0; k < 3; ++k) centre_left[k] += mesh.vertices[x][k];
        }
      }
    const Point tangent = sub(mesh.vertices[next], mesh.vertices[prev]);
    Point across = cross(normal, tangent);
    for (int k = 0; k < 3; ++k) centre_left[k] = centre_left[k] / (3.0 * static_cast<double>(left.size())) - p[k];
    double length = norm(across);
    if (!(length > 0) || !(dot(across, centre_left) > 0)) {  // folded or flat star: towards the left faces
      across = centre_left;
      length = norm(across);
    }
    if (!(length > 0) || !std::isfinite(nearest)) {
      reason = "the surface has no room to cut at vertex " + std::to_string(cur);
      return std::nullopt;
    }
    // Off the surface along the normal (outward for a tunnel's cap, inward for a handle's).
    const double normal_length = norm(normal);
    if (!(normal_length > 0)) {
      reason = "the surface has no normal at vertex " + std::to_string(cur);
      return std::nullopt;
    }
    frame.unit_across[i] = {across[0] / length, across[1] / length, across[2] / length};
    frame.unit_normal[i] = {normal[0] / normal_length, normal[1] / normal_length, normal[2] / normal_length};
    frame.room = std::min(frame.room, nearest);
    frame.right_fan[i] = right;
    frame.left_faces.insert(frame.left_faces.end(), left.begin(), left.end());
  }
  frame.touched_vertices.assign(touched.begin(), touched.end());
  return frame;
}

// One cap of a loop, of one depth and shape, before its two copies move apart: the ring
// just off the surface on the cap's side (inside for a handle, outside for a tunnel), the
// disk inside it, its normals, and the side the left copy goes to.
struct CapDisk {
  std::vector<Point> ring;
  std::vector<Point> points;  // the ring [0, n), then interior points
  std::vector<std::array<Index, 3>> triangles;  // into points, as the right copy runs
  double area = 0;            // strip from the loop to the ring, and the disk
  std::vector<Point> vertex_normal;  // per point, in the right copy's orientation
  Point d = {0, 0, 0};        // their sum
  double sign = 1;            // +1: the left copy lies on the +D side
};

// `outward` is +1 if the winding of the loop's component makes normals point out of the
// solid, -1 if into it.
std::optional<CapDisk> cap_disk(const TriangleMesh& mesh, const LoopFrame& frame, const Loop& loop,
                                double depth_factor, double outward, CapShape shape,
                                std::string& reason) {
  const std::vector<Index>& v = loop.vertices;
  const size_t n = v.size();
  CapDisk disk;
  disk.ring.resize(n);
  const double depth = (loop.kind == LoopKind::Tunnel ? 1.0 : -1.0) * depth_factor * outward * frame.room;
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      disk.ring[i][k] = mesh.vertices[v[i]][k] + depth * frame.unit_normal[i][k];
  for (size_t i = 0; i < n; ++i) {
    const Point& pa = mesh.vertices[v[i]];
    const Point& pb = mesh.vertices[v[(i + 1) % n]];
    disk.area += triangle_area(pa, pb, disk.ring[i]) +
                 triangle_area(pb, disk.ring[(i + 1) % n], disk.ring[i]);
  }
  std::vector<Point>& q = disk.points;
  q = disk.ring;
  if (shape == CapShape::MinimumArea) {
    double area = 0;
    if (n > kMaxDynamicProgramVertices || !triangulate_min_area(disk.ring, area, disk.triangles)) {
      reason = "no minimum-area cap";
      return std::nullopt;
    }
  } else {
    harmonic_disk(disk.ring, shape == CapShape::Cone ? 1 : kHarmonicRings, q, disk.triangles);
  }
  for (const auto& t : disk.triangles) disk.area += triangle_area(q[t[0]], q[t[1]], q[t[2]]);

  disk.vertex_normal.assign(q.size(), Point{0, 0, 0});
  for (const auto& t : disk.triangles) {
    const Point fn = triangle_normal(q[t[0]], q[t[1]], q[t[2]]);
    disk.d = add(disk.d, fn);
    for (const Index c : t) disk.vertex_normal[c] = add(disk.vertex_normal[c], fn);
  }
  const double d_length = norm(disk.d);
  if (!(d_length > 0)) {
    reason = "the loop spans no area";
    return std::nullopt;
  }
  // A handle's caps face each other across the removed slab, so the left cap lies on the
  // +D side; a tunnel's caps face away from the added slab, so it lies on the -D side
  // (for outward winding). Where the surface's `across` directions say clearly otherwise,
  // they decide, so that the strips do not cross.
  disk.sign = (loop.kind == LoopKind::Handle ? 1.0 : -1.0) * outward;
  double agreement = 0;
  for (size_t i = 0; i < n; ++i) agreement += dot(frame.unit_across[i], disk.d) / d_length;
  agreement /= static_cast<double>(n);
  if (std::abs(agreement) > 0.3) disk.sign = agreement > 0 ? 1.0 : -1.0;
  return disk;
}

// The removal of `loop` with the cap `disk`, its two copies `offset` times the frame's room
// apart.
Plan make_plan(const TriangleMesh& mesh, const LoopFrame& frame, const CapDisk& disk,
               const Loop& loop, double offset, Separation separation) {
  const std::vector<Index>& v = loop.vertices;
  const size_t n = v.size();
  Plan plan;
  plan.loop = &loop;
  plan.right_fan = frame.right_fan;
  plan.left_faces = frame.left_faces;
  plan.touched_vertices = frame.touched_vertices;
  plan.ring = disk.ring;
  plan.cap_points = disk.points;
  plan.cap = disk.triangles;
  plan.cap_area = disk.area;
  plan.left_position.resize(n);
  plan.right_position.resize(n);
  // One step for the whole loop, so that the two caps are parallel copies.
  const double step = offset * frame.room;
  for (size_t i = 0; i < n; ++i) {
    const Point& p = mesh.vertices[v[i]];
    for (int k = 0; k < 3; ++k) {
      plan.left_position[i][k] = p[k] + step * frame.unit_across[i][k];
      plan.right_position[i][k] = p[k] - step * frame.unit_across[i][k];
    }
  }
  // The two copies of the cap move apart by `step`: along D (parallel copies; but a strip
  // may cross the other side's where `across` opposes D), along the cap's own normals (an
  // offset surface), across the surface (parallel strips; but caps tangent to the surface
  // would overlap), or a blend. The checks after the operation decide which one works.
  const std::vector<Point>& q = disk.points;
  const double d_length = norm(disk.d);
  const double sign = disk.sign;
  plan.left_cap.resize(q.size());
  plan.right_cap.resize(q.size());
  for (size_t i = 0; i < q.size(); ++i) {
    const double vn = norm(disk.vertex_normal[i]);
    const Point& lateral = i < n ? frame.unit_across[i] : Point{0, 0, 0};
    Point b = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const double mean_normal = sign * disk.d[k] / d_length;
      const double own_normal = vn > 0 ? sign * disk.vertex_normal[i][k] / vn : mean_normal;
      switch (separation) {
        case Separation::CapNormal: b[k] = mean_normal; break;
        case Separation::CapVertexNormal: b[k] = own_normal; break;
        case Separation::Across: b[k] = i < n ? lateral[k] : own_normal; break;
        case Separation::Blend: b[k] = own_normal + lateral[k]; break;
      }
    }
    double b_length = norm(b);
    if (!(b_length > 0)) {
      b = {sign * disk.d[0] / d_length, sign * disk.d[1] / d_length, sign * disk.d[2] / d_length};
      b_length = 1;
    }
    for (int k = 0; k < 3; ++k) {
      plan.left_cap[i][k] = q[i][k] + step * b[k] / b_length;
      plan.right_cap[i][k] = q[i][k] - step * b[k] / b_length;
    }
  }
  return plan;
}

// The mesh with `plans` applied to `base`. owner[t] is the plan that made or changed
// triangle t, or -1.
TriangleMesh apply_plans(const TriangleMesh& base, const std::vector<const Plan*>& plans,
                         std::vector<Index>& owner) {
  TriangleMesh out;
  out.vertices = base.vertices;
  out.triangles = base.triangles;
  out.format = base.format;
  owner.assign(base.triangles.size(), -1);
  for (size_t p = 0; p < plans.size(); ++p) {
    const Plan& plan = *plans[p];
    const std::vector<Index>& v = plan.loop->vertices;
    const size_t n = v.size();
    const auto first_copy = static_cast<Index>(out.vertices.size());
    for (size_t i = 0; i < n; ++i) {
      out.vertices[v[i]] = plan.left_position[i];
      out.vertices.push_back(plan.right_position[i]);
      for (const Index f : plan.right_fan[i]) {
        for (Index& w : out.triangles[f])
          if (w == v[i]) w = first_copy + static_cast<Index>(i);
        owner[f] = static_cast<Index>(p);
      }
    }
    for (const Index f : plan.left_faces) owner[f] = static_cast<Index>(p);
    // The two copies of the cap, interleaved: left copy of cap point c, then its right copy.
    const auto first_cap = static_cast<Index>(out.vertices.size());
    for (size_t c = 0; c < plan.cap_points.size(); ++c) {
      out.vertices.push_back(plan.left_cap[c]);
      out.vertices.push_back(plan.right_cap[c]);
    }
    const auto m = static_cast<Index>(n);
    auto left_id = [&](Index i) { return v[static_cast<size_t>(i % m)]; };
    auto right_id = [&](Index i) { return first_copy + i % m; };
    auto left_cap = [&](Index c) { return first_cap + 2 * c; };
    auto right_cap = [&](Index c) { return first_cap + 2 * c + 1; };
    auto add = [&](Triangle t) {
      out.triangles.push_back(t);
      owner.push_back(static_cast<Index>(p));
    };
    // Left faces hold v_i -> v_i+1, so the left cap runs against the loop; the right faces
    // hold v'_i+1 -> v'_i, so the right cap runs with it. First a strip from the loop to
    // the ring (cap points [0, n)), then the cap.
    for (Index i = 0; i < m; ++i) {
      const Index j = (i + 1) % m;
      add({left_id(i + 1), left_id(i), left_cap(i)});
      add({left_id(i + 1), left_cap(i), left_cap(j)});
      add({right_id(i), right_id(i + 1), right_cap(j)});
      add({right_id(i), right_cap(j), right_cap(i)});
    }
    for (const auto& [i, j, k] : plan.cap) {
      add({left_cap(k), left_cap(j), left_cap(i)});
      add({right_cap(i), right_cap(j), right_cap(k)});
    }
  }
  // Faces are named by their index in the new mesh (messages about it say "face N").
  out.source_face.resize(out.triangles.size());
  for (size_t t = 0; t < out.triangles.size(); ++t) out.source_face[t] = static_cast<Index>(t);
  out.source_line.assign(out.triangles.size(), 0);
  return out;
}

// Whether `plan`, applied alone to `base`, makes one of its triangles meet another triangle
// of the result (other than in a shared edge or vertex). Only the triangles of `base` that
// meet the box of the plan's triangles are tested (`index` is base's): a triangle outside
// the box cannot meet one inside it, so the answer is the whole result's, at the cost of
// the plan's neighbourhood instead of the whole mesh.
bool plan_intersects(const TriangleMesh& base, const TriangleIndex& index, const Plan& plan) {
  Box box;
  for (const std::vector<Point>* points :
       {&plan.left_position, &plan.right_position, &plan.left_cap, &plan.right_cap})
    for (const Point& p : *points) box.add(p);
  auto add_face = [&](Index f) {
    for (const Index w : base.triangles[f]) box.add(base.vertices[w]);
  };
  for (const Index f : plan.left_faces) add_face(f);
  for (const std::vector<Index>& fan_faces : plan.right_fan)
    for (const Index f : fan_faces) add_face(f);
  TriangleMesh local;
  std::unordered_map<Index, Index> local_vertex, local_face;
  auto vertex = [&](Index v) {
    const auto [it, added] = local_vertex.emplace(v, static_cast<Index>(local.vertices.size()));
    if (added) local.vertices.push_back(base.vertices[v]);
    return it->second;
  };
  for (const Index f : index.meeting(box)) {
    local_face.emplace(f, static_cast<Index>(local.triangles.size()));
    const Triangle& t = base.triangles[f];
    local.triangles.push_back({vertex(t[0]), vertex(t[1]), vertex(t[2])});
  }
  Loop loop = *plan.loop;
  for (Index& v : loop.vertices) v = vertex(v);
  Plan moved = plan;
  moved.loop = &loop;
  for (Index& f : moved.left_faces) f = local_face.at(f);  // each meets the box
  for (std::vector<Index>& fan_faces : moved.right_fan)
    for (Index& f : fan_faces) f = local_face.at(f);
  std::vector<Index> owner, focus;
  const TriangleMesh trial = apply_plans(local, {&moved}, owner);
  for (size_t t = 0; t < owner.size(); ++t)
    if (owner[t] >= 0) focus.push_back(static_cast<Index>(t));
  // The rest of the surface is embedded (checked), so one pair settles it.
  try {
    return !self_intersecting_pairs_near(trial.vertices, trial.triangles, focus, 1).empty();
  } catch (const Error&) {
    // The neighbourhood is no surface CGAL can hold (fans of one vertex that share no edge
    // within the box): test the plan on the whole mesh.
  }
  owner.clear();
  focus.clear();
  const TriangleMesh whole = apply_plans(base, {&plan}, owner);
  for (size_t t = 0; t < owner.size(); ++t)
    if (owner[t] >= 0) focus.push_back(static_cast<Index>(t));
  return !self_intersecting_pairs_near(whole.vertices, whole.triangles, focus, 1).empty();
}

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
                              double outward, double offset) {
  VariantSearch out;
  out.from = from;
  const std::optional<LoopFrame> frame = loop_frame(mesh, directed, loop, out.reason);
  std::optional<CapDisk> disk;
  int disk_of = -1;  // the variant / (2 kSeparations) that `disk` was made for
  for (int v = from; frame && v < kVariants;) {
    const Variant var = variant_of(v);
    if (const int depth_and_shape = v / (2 * kSeparations); depth_and_shape != disk_of) {
      disk = cap_disk(mesh, *frame, loop, var.depth, outward, var.shape, out.reason);
      disk_of = depth_and_shape;
    }
    if (!disk) {
      if (var.shape != CapShape::MinimumArea) break;
      v = kPerShape;  // too long for it: the next shape
      continue;
    }
    Plan plan = make_plan(mesh, *frame, *disk, loop, offset * var.offset_factor, var.separation);
    if (!plan_intersects(mesh, index, plan)) {
      out.found = v;
      out.plan = std::move(plan);
      return out;
    }
    out.reason = "every cap tried would intersect the surface or itself";
    ++v;
  }
  return out;
}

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
std::vector<SurfaceCandidate> surface_candidates(const Surface& surface, int bases) {
  std::vector<SurfaceCandidate> out;
  for (Index c = 0; c < static_cast<Index>(surface.components.size()); ++c) {
    if (surface.components[c].genus <= 0) continue;
    const ComponentMesh mesh = extract_component(surface, c);
    const SurfaceHomology homology(mesh);
    const SurfaceGraph graph(mesh);
    const std::vector<std::uint64_t> fp = homology.edge_fingerprints();
    const Index nv = mesh.num_vertices();
    ShortestPaths paths(graph);
    std::vector<double> dist(nv), to_bases(nv, kInfinity);
    std::vector<Index> parent(nv), parent_edge(nv), depth(nv);
    std::vector<std::uint64_t> path_fp(nv);
    std::set<std::vector<Index>> seen;
    Index base = 0;
    for (int b = 0; b < bases; ++b) {
      std::fill(dist.begin(), dist.end(), kInfinity);
      std::fill(parent.begin(), parent.end(), -1);
      std::vector<Index> settled;
      paths.clear();
      paths.add_source(base);
      paths.run(kInfinity, [&](Index v, double d) {
        settled.push_back(v);
        dist[v] = d;
        parent[v] = paths.parent(v);
        parent_edge[v] = paths.parent_edge(v);
        if (parent[v] < 0) {
          depth[v] = 0;
          path_fp[v] = 0;
        } else {
          depth[v] = depth[parent[v]] + 1;
          path_fp[v] = path_fp[parent[v]] ^ fp[parent_edge[v]];
        }
        return true;
      });
      // Off-tree edges whose cycle has a non-zero fingerprint (so a non-zero class), by
      // the length of the cycle through the base point.
      std::vector<std::pair<double, Index>> edges;
      for (Index e = 0; e < mesh.num_edges(); ++e) {
        const Index a = mesh.edges[e][0], z = mesh.edges[e][1];
        if (parent_edge[a] == e && parent[a] == z) continue;
        if (parent_edge[z] == e && parent[z] == a) continue;
        if ((path_fp[a] ^ path_fp[z] ^ fp[e]) == 0) continue;
        edges.push_back({dist[a] + dist[z] + mesh.edge_length(e), e});
      }
      std::sort(edges.begin(), edges.end());
      Z2Echelon basis(homology.rank());
      int found = 0;
      for (const auto& [unused, e] : edges) {
        if (found >= homology.rank()) break;
        // The cycle: a up to the meeting point, down to z, and the edge z-a.
        std::vector<Index> up{mesh.edges[e][0]}, down{mesh.edges[e][1]};
        std::vector<Index> cycle_edges{e};
        while (up.back() != down.back()) {
          std::vector<Index>& deeper = depth[up.back()] >= depth[down.back()] ? up : down;
          cycle_edges.push_back(parent_edge[deeper.back()]);
          deeper.push_back(parent[deeper.back()]);
        }
        Z2Vec coordinates = homology.sparse_coordinates(cycle_edges);
        if (!basis.add(coordinates)) continue;
        ++found;
        std::vector<Index> walk = up;  // a ... meeting point
        for (size_t k = down.size() - 1; k-- > 0;) walk.push_back(down[k]);  // ... z
        std::vector<Index> key = walk;
        std::sort(key.begin(), key.end());
        if (!seen.insert(key).second) continue;
        SurfaceCandidate candidate;
        candidate.loop.component = c;
        candidate.loop.length = 0;
        for (size_t k = 0; k < walk.size(); ++k)
          candidate.loop.length += norm(sub(mesh.points[walk[(k + 1) % walk.size()]], mesh.points[walk[k]]));
        candidate.loop.unshortened_length = candidate.loop.length;
        for (const Index v : walk) candidate.loop.vertices.push_back(mesh.global_vertex[v]);
        candidate.coordinates = std::move(coordinates);
        out.push_back(std::move(candidate));
      }
      // The next base point: the vertex farthest from all so far.
      for (const Index v : settled) to_bases[v] = std::min(to_bases[v], dist[v]);
      base = static_cast<Index>(std::max_element(to_bases.begin(), to_bases.end()) - to_bases.begin());
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const SurfaceCandidate& a, const SurfaceCandidate& b) {
    return a.loop.length < b.loop.length;
  });
  return out;
}

// The surface midway between a plan's two caps, in `mesh`'s coordinates before the plan
// moves anything: the strip from each loop vertex to the ring, then the cap inside the ring.
std::vector<std::array<Point, 3>> middle_cap(const TriangleMesh& mesh, const Plan& plan) {
  const std::vector<Index>& v = plan.loop->vertices;
  const size_t n = v.size();
  const std::vector<Point>& q = plan.cap_points;
  std::vector<std::array<Point, 3>> out;
  out.reserve(2 * n + plan.cap.size());
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    out.push_back({mesh.vertices[v[i]], mesh.vertices[v[j]], q[j]});
    out.push_back({mesh.vertices[v[i]], q[j], q[i]});
  }
  for (const auto& [a, b, c] : plan.cap) out.push_back({q[a], q[b], q[c]});
  return out;
}

// The faces of `after` that are not faces of `before` (same vertex ids), as triangles.
std::vector<std::array<Point, 3>> new_faces(const TriangleMesh& before, const TriangleMesh& after) {
  std::set<std::array<Index, 3>> old;
  for (Triangle t : before.triangles) {
    std::sort(t.begin(), t.end());
    old.insert(t);
  }
  std::vector<std::array<Point, 3>> out;
  for (const Triangle& t : after.triangles) {
    Triangle k = t;
    std::sort(k.begin(), k.end());
    if (!old.count(k))
      out.push_back({after.vertices[t[0]], after.vertices[t[1]], after.vertices[t[2]]});
  }
  return out;
}

std::vector<int> genus_by_component(const Surface& s) {
  std::vector<int> g;
  for (const SurfaceComponent& c : s.components) g.push_back(c.genus);
  return g;
}

// Whether a validated result kept its winding (so the operation's orientation was
// consistent) and has the `expected` genus per component.
bool as_expected(const Surface& s, const std::vector<int>& expected) {
  return s.reoriented_triangles == 0 && genus_by_component(s) == expected;
}

// Whether component c of `before`, changed into `after` (the other components as they
// were, so with the same ids), holds other components inside it that it did not, or no
// longer holds some that it did.
bool encloses_differently(const Surface& before, Index c, const Surface& after) {
  if (before.components.size() < 2) return false;
  std::set<Index> kept;
  for (size_t d = 0; d < before.components.size(); ++d)
    if (static_cast<Index>(d) != c) kept.insert(before.components[d].id);
  Index changed = -1;
  for (size_t d = 0; d < after.components.size(); ++d)
    if (!kept.count(after.components[d].id)) changed = static_cast<Index>(d);
  if (changed < 0) return true;  // not the surface this was asked about
  const std::vector<Point> others = witnesses_except(before, c);
  return inside_component(before, c, others) != inside_component(after, changed, others);
}

// "30", "0.5": a limit as given.
std::string number_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return std::string(buffer);
}

// "1.25 s"
std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f s", s);
  return buffer;
}

// The rounds of simplify_topology(): what carries over from round to round, and one
// method per part of a round.
class RoundDriver {
 public:
  RoundDriver(const Surface& input, const std::string& name, const SimplifyOptions& options)
      : input_(input), name_(name), options_(options), current_(input),
        start_(options.started.value_or(std::chrono::steady_clock::now())) {
    result_.genus_before = genus_by_component(input);
    genus_ = result_.genus_before;
    // Components keep their ids (their smallest vertex never moves to a new id), so the
    // input component of a loop is its component id in any round.
    for (size_t c = 0; c < input.components.size(); ++c)
      component_index_[input.components[c].id] = c;
    source_ = options.loops.engine == Engine::Linking ? kLinkingSource : kHantunSource;
    version_.assign(input.components.size(), 0);
  }

  SimplifyResult run();

 private:
  // When no loop of a round could be removed by surgery, the round is tried again with the
  // paper's loops (not shortened), whose different paths often allow a valid cap; then with
  // loops found on the surface alone (surface_candidates: many more simple cycles, each to
  // be cut or filled); then with the volume method on the shortened loops, which builds a
  // volume complex per loop and is the slowest. When TetGen cannot build the volume complex
  // of a surface made by earlier rounds, the round uses the surface's loops at once.
  enum Fallback { kNone, kUnshortened, kVolume, kSurface };
  static constexpr const char* kHantunSource[] = {"hantun", "hantun-unshortened", "hantun",
                                                  "surface"};
  static constexpr const char* kLinkingSource[] = {"linking", "linking-unshortened", "linking",
                                                   "surface"};
  // After a round: the next one, the same round again (with the next fallback), or stop.
  enum class Step { Next, Retry, Stop };

  struct RoundLoops {
    LoopSet loops;
    std::vector<Loop> all;
    std::vector<Z2Vec> classes;  // surface loops: their classes, to keep a batch independent
    std::vector<size_t> order;  // the eligible ones, in the order they are tried
  };

  // A surgery round's attempts: which variant each candidate is at, and the batch.
  struct Attempt {
    int round = 0;
    const RoundLoops* loops = nullptr;
    std::map<Index, double> outward;  // by component id: +1 if normals point out of the solid
    int room = 0;                     // removals still allowed by --count
    std::map<size_t, int> variant;    // candidate -> next variant to try; kVariants = given up
    std::set<size_t> tried;           // candidates a cap was made for
    std::map<size_t, VariantSearch> searched;  // candidate -> its last variant search
    std::vector<Plan> plans;
    std::vector<char> alive;
    std::vector<size_t> chosen;  // into loops->all, parallel to plans
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_heartbeat = start;
  };
  static constexpr double kHeartbeatSeconds = 5;

  void say(const std::string& s) const {
    if (options_.progress) options_.progress(s);
  }
  // A progress line within a round, at most every kHeartbeatSeconds: what it is doing.
  template <typename Text>
  void heartbeat(Attempt& at, const Text& text) {
    if (!options_.progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - at.last_heartbeat).count() < kHeartbeatSeconds) return;
    at.last_heartbeat = now;
    say("round " + std::to_string(at.round) + ": " + text() + ", " +
        seconds_text(seconds_since(at.start)));
  }
  // "; about 40 s left at this round's pace": the genus left times this round's seconds per
  // removal (rounds with fewer loops to try are usually quicker, so this errs long).
  std::string estimate(double round_seconds, int removed_in_round) const {
    if (removed_in_round <= 0 || genus_left() == 0) return "";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "; about %.0f s left at this round's pace",
                  round_seconds / removed_in_round * genus_left());
    return buffer;
  }
  double elapsed() const { return seconds_since(start_); }
  bool over_time() const { return options_.time_limit > 0 && elapsed() >= options_.time_limit; }
  int genus_left() const {
    int g = 0;
    for (const int x : genus_) g += x;
    return g;
  }
  bool work_left() const {
    return genus_left() > 0 && (options_.count < 0 || removed_ < options_.count);
  }
  void stop_early(const std::string& why) {
    if (result_.partial_reason.empty()) result_.partial_reason = why;
  }

  Step run_round(int round);
  bool find_loops(int round, RoundLoops& rl);
  LoopSet engine_loops(const LoopsOptions& round_loops);
  void changed(size_t component) { ++version_[component]; }
  std::vector<size_t> eligible(const std::vector<Loop>& all) const;
  Step volume_round(int round, const RoundLoops& rl);
  Step surgery_round(int round, const RoundLoops& rl);
  std::optional<Surface> find_valid_batch(Attempt& at);
  void choose_plans(Attempt& at, const DirectedEdges& directed, const TriangleIndex& index);
  std::optional<Surface> check_batch(Attempt& at);
  void give_up(Attempt& at, size_t i, const std::string& reason);
  void record_surgery(const Attempt& at, const char* source);
  void finish();

  const Surface& input_;
  const std::string& name_;
  const SimplifyOptions& options_;
  SimplifyResult result_;
  std::map<Index, size_t> component_index_;
  Surface current_;
  std::vector<int> genus_;
  std::vector<Loop> first_loops_;
  std::unordered_set<Index> touched_;     // vertices any surgery moved or re-linked
  // Per component: how many removals changed it; the engine's loops of a component are
  // kept with the version they were computed at (and whether they were shortened), and
  // reused while it is unchanged, since each component's loops depend on it alone.
  std::vector<int> version_;
  struct CachedLoops {
    int version = -1;
    ComponentLoops loops;
  };
  std::map<std::pair<bool, size_t>, CachedLoops> cache_;
  std::vector<Refusal> round_refusals_;   // of the last round
  int removed_ = 0;
  int fallback_ = kNone;
  bool used_volume_ = false;
  const char* const* source_ = nullptr;
  std::chrono::steady_clock::time_point start_;
};

SimplifyResult RoundDriver::run() {
  int round = 1;
  for (; round <= options_.max_rounds; ++round) {
    if (!work_left()) break;
    if (over_time()) {
      stop_early(std::string("--time-limit ") + number_text(options_.time_limit) + " s reached after " +
                 std::to_string(round - 1) + " round(s)");
      break;
    }
    const Step step = run_round(round);
    if (step == Step::Stop) break;
    if (step == Step::Retry) --round;
  }
  if (round > options_.max_rounds && work_left())
    stop_early(std::string("--max-rounds ") + number_text(options_.max_rounds) + " reached");
  finish();
  return std::move(result_);
}

// The round's loops: the engine's (or, as a fallback, the surface's), then the eligible
// ones in order. False: stop (the volume method without a volume complex).
bool RoundDriver::find_loops(int round, RoundLoops& rl) {
  const auto t0 = std::chrono::steady_clock::now();
  LoopsOptions round_loops = options_.loops;
  round_loops.name = name_;
  if (fallback_ == kUnshortened) round_loops.shorten = false;
  // The surface was checked to be embedded when the last round made it: the linking engine
  // skips its own test.
  if (round > 1) round_loops.assume_embedded = true;
  if (fallback_ != kSurface) {
    try {
      rl.loops = engine_loops(round_loops);
    } catch (const Error& e) {
      // A surface made by earlier rounds is valid (checked) but TetGen may fail on it:
      // go on with loops found on the surface alone.
      if (e.kind() != ErrorKind::VolumeFailed || round == 1) throw;
      const bool volume_only = options_.method == SimplifyMethod::Volume;
      result_.notes.push_back("round " + std::to_string(round) +
                              ": the volume complex of the surface so far cannot be built (" +
                              e.what() + (volume_only ? "); stopped" : "); loops from the surface alone"));
      if (volume_only) {  // the volume method needs it
        stop_early(result_.notes.back());
        return false;
      }
      fallback_ = kSurface;
    }
  }
  if (fallback_ == kSurface) {
    // Each loop twice: to be cut (capped inside) or filled (capped outside).
    for (SurfaceCandidate& sc : surface_candidates(current_, kSurfaceBases))
      for (const LoopKind kind : {LoopKind::Handle, LoopKind::Tunnel}) {
        sc.loop.kind = kind;
        rl.all.push_back(sc.loop);
        rl.classes.push_back(sc.coordinates);
      }
  } else {
    rl.all = rl.loops.all_loops();
  }
  result_.seconds_loops += seconds_since(t0);
  if (round == 1 && fallback_ == kNone) first_loops_ = rl.all;
  rl.order = eligible(rl.all);
  return true;
}

// The engine's loops of the surface so far: recomputed on the components that changed since
// they were last computed (with the same shortening), kept on the others. DLS computes
// every component at once.
LoopSet RoundDriver::engine_loops(const LoopsOptions& round_loops) {
  if (round_loops.engine == Engine::Dls) return run_engine(current_, round_loops, nullptr, &result_.notes);
  const bool shortened = round_loops.shorten;
  auto cached = [&](Index c) -> CachedLoops* {
    const auto it = cache_.find({shortened, static_cast<size_t>(c)});
    return it != cache_.end() && it->second.version == version_[c] ? &it->second : nullptr;
  };
  LoopSet set = run_engine_on(current_, round_loops, nullptr, &result_.notes,
                              [&](Index c) { return cached(c) == nullptr; });
  int reused = 0, computed = 0;
  for (ComponentLoops& cl : set.components) {
    const auto c = static_cast<size_t>(cl.component);
    if (CachedLoops* kept = cached(cl.component)) {
      cl = kept->loops;
      ++reused;
    } else if (cl.genus > 0) {
      cache_[{shortened, c}] = {version_[c], cl};
      ++computed;
    }
  }
  if (reused > 0)
    say("loops recomputed on " + std::to_string(computed) + " changed component(s), kept on " +
        std::to_string(reused) + " unchanged");
  return set;
}

// The loops that may be removed, shortest first; with --prefer cut or fill, that kind first
// (each kind still shortest first).
std::vector<size_t> RoundDriver::eligible(const std::vector<Loop>& all) const {
  return eligible_loops(all, options_);
}

RoundDriver::Step RoundDriver::run_round(int round) {
  if (options_.surface_loops && options_.method == SimplifyMethod::Surgery && fallback_ == kNone)
    fallback_ = kSurface;
  RoundLoops rl;
  if (!find_loops(round, rl) || rl.order.empty()) return Step::Stop;
  if (options_.method == SimplifyMethod::Volume || fallback_ == kVolume) return volume_round(round, rl);
  return surgery_round(round, rl);
}

// One loop per round: the shortest whose feature's tets can move.
RoundDriver::Step RoundDriver::volume_round(int round, const RoundLoops& rl) {
  const auto round_start = std::chrono::steady_clock::now();
  used_volume_ = true;
  if (fallback_ != kVolume) round_refusals_.clear();  // else keep surgery's reasons too
  FeatureOptions fo;
  fo.ratio = options_.feature_ratio;
  const FeatureSet features = compute_features(current_, rl.loops, fo);
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<Surface> next;
  std::map<size_t, std::string> no_complex;  // components whose volume complex failed: why
  for (const size_t i : rl.order) {
    if (over_time()) break;
    const Loop& l = rl.all[i];
    const size_t c = component_index_.at(l.component);
    std::string reason;
    std::optional<TetRemoval> vr;
    if (const auto failed = no_complex.find(c); failed != no_complex.end()) {
      reason = failed->second;
    } else {
      try {
        vr = remove_feature_by_tets(current_, static_cast<Index>(c), features.features[i],
                                    engine_options(options_.loops, nullptr, nullptr).hantun.volume,
                                    name_, reason);
      } catch (const Error& e) {
        // The surface so far is valid (checked), but TetGen may fail on it: a refusal of
        // every loop of the component, not the end of the run.
        if (e.kind() != ErrorKind::VolumeFailed) throw;
        reason = no_complex[c] = std::string("no volume complex: ") + e.what();
      }
    }
    if (vr) {
      try {
        Surface s = validate_surface(vr->mesh, name_);
        std::vector<int> expected = genus_;
        --expected[c];
        if (!as_expected(s, expected))
          reason = "moving the feature's tetrahedra does not lower the genus by one";
        else if (!self_intersecting_pairs(s.mesh.vertices, s.mesh.triangles).empty())
          reason = "moving the feature's tetrahedra gives a self-intersecting surface";
        else if (encloses_differently(current_, static_cast<Index>(c), s))
          reason = "moving the feature's tetrahedra would enclose another component or free one";
        else
          next = std::move(s);
      } catch (const Error& e) {
        reason = std::string("moving the feature's tetrahedra leaves no valid surface: ") + e.what();
      }
    }
    if (!next) {
      round_refusals_.push_back({l.kind, l.component, round, l.length, reason});
      continue;
    }
    Removal r;
    r.method = SimplifyMethod::Volume;
    r.loop_source = source_[kNone];
    r.kind = l.kind;
    r.component = l.component;
    r.round = round;
    r.loop_length = l.length;
    r.cap_area = vr->new_area;
    r.loop_vertices = static_cast<Index>(l.vertices.size());
    r.vertices_added = vr->vertices_added;
    r.faces_added = vr->faces_added;
    r.cap = new_faces(current_.mesh, vr->mesh);
    result_.removed.push_back(r);
    for (const Index f : features.features[i].faces)
      for (const Index w : current_.mesh.triangles[f]) touched_.insert(w);
    --genus_[c];
    changed(c);
    ++removed_;
    break;
  }
  result_.seconds_checks += seconds_since(t0);
  if (!next) {
    // --method volume, or the last fallback: no surgery and no tet move of the round works.
    if (over_time())
      stop_early(std::string("--time-limit ") + number_text(options_.time_limit) +
                 " s reached in round " + std::to_string(round));
    else
      stop_early("round " + std::to_string(round) + ": every eligible loop was refused");
    return Step::Stop;
  }
  fallback_ = kNone;
  say("round " + std::to_string(round) + ": removed 1 loop by moving tetrahedra, genus left " +
      std::to_string(genus_left()) + ", " + seconds_text(seconds_since(round_start)));
  current_ = std::move(*next);
  result_.rounds = round;
  return Step::Next;
}

void RoundDriver::give_up(Attempt& at, size_t i, const std::string& reason) {
  at.variant[i] = kVariants;
  const Loop& l = at.loops->all[i];
  round_refusals_.push_back({l.kind, l.component, at.round, l.length, reason});
}

// Choose the shortest loops that are apart from each other, each with the first variant
// of its cap that passes a local check.
void RoundDriver::choose_plans(Attempt& at, const DirectedEdges& directed, const TriangleIndex& index) {
  const RoundLoops& rl = *at.loops;
  at.plans.clear();
  at.chosen.clear();
  std::unordered_set<Index> blocked;
  std::map<Index, Z2Echelon> batch_classes;  // surface loops: by component
  auto apart = [&](size_t j) {
    for (const Index w : rl.all[j].vertices)
      if (blocked.count(w)) return false;
    return true;
  };
  const int threads = std::max(1, options_.loops.threads);
  size_t looked_at = 0;
  for (size_t k = 0; k < rl.order.size(); ++k) {
    const size_t i = rl.order[k];
    if (static_cast<int>(at.chosen.size()) >= at.room) break;
    if (over_time()) break;  // what is planned so far is still checked and used
    ++looked_at;
    heartbeat(at, [&] {
      return "planning, " + std::to_string(looked_at) + " of " + std::to_string(rl.order.size()) +
             " loops looked at, " + std::to_string(at.plans.size()) + " planned, " +
             std::to_string(round_refusals_.size()) + " refused";
    });
    if (at.variant[i] >= kVariants) continue;
    const Loop& l = rl.all[i];
    if (!apart(i)) continue;  // a later attempt or round
    // Surface loops of a batch must have independent classes (so that together they
    // do not separate); a dependent one waits for a later attempt or round.
    std::optional<Z2Echelon> with_it;
    if (!rl.classes.empty()) {
      const auto it = batch_classes.find(l.component);
      with_it = it != batch_classes.end() ? it->second : Z2Echelon();
      if (!with_it->add(rl.classes[i])) continue;
    }
    // The first variant that passes a local check; the whole batch is checked again below.
    // Searched in parallel with the next candidates (a search reads only the round's
    // surface); their results wait in at.searched for their turn, in this attempt or a later
    // one of the round.
    at.tried.insert(i);
    auto cached = [&](size_t j) {
      const auto it = at.searched.find(j);
      return it != at.searched.end() && it->second.from == at.variant[j];
    };
    if (!cached(i)) {
      std::vector<size_t> batch = {i};
      for (size_t m = k + 1; m < rl.order.size() && static_cast<int>(batch.size()) < threads; ++m) {
        const size_t j = rl.order[m];
        if (at.variant[j] < kVariants && !cached(j) && apart(j)) batch.push_back(j);
      }
      std::vector<VariantSearch> found(batch.size());
      parallel_for(threads, batch.size(), [&](size_t b, int) {
        const Loop& lb = rl.all[batch[b]];
        found[b] = search_variants(current_.mesh, directed, index, lb, at.variant[batch[b]],
                                   at.outward.at(lb.component), options_.offset);
      });
      for (size_t b = 0; b < batch.size(); ++b) at.searched[batch[b]] = std::move(found[b]);
    }
    const VariantSearch& search = at.searched.at(i);
    if (!search.plan) {
      give_up(at, i, search.reason);
      continue;
    }
    at.variant[i] = search.found;
    const std::optional<Plan>& plan = search.plan;
    for (const Index w : plan->touched_vertices) blocked.insert(w);
    if (with_it) batch_classes.insert_or_assign(l.component, std::move(*with_it));
    at.plans.push_back(*plan);
    at.chosen.push_back(i);
  }
}

// Operate on the chosen plans at once, check, and drop the removals that broke something;
// a dropped one goes to its next variant (or is given up for this round).
std::optional<Surface> RoundDriver::check_batch(Attempt& at) {
  at.alive.assign(at.plans.size(), 1);
  while (true) {
    std::vector<const Plan*> batch;
    std::vector<size_t> batch_plan;
    for (size_t p = 0; p < at.plans.size(); ++p)
      if (at.alive[p]) {
        batch.push_back(&at.plans[p]);
        batch_plan.push_back(p);
      }
    if (batch.empty()) return std::nullopt;
    heartbeat(at, [&] {
      return "checking " + std::to_string(batch.size()) + " removal(s) together";
    });
    std::vector<Index> owner;
    TriangleMesh mesh = apply_plans(current_.mesh, batch, owner);
    std::set<size_t> bad;
    std::string why = "its caps or moved faces would intersect the surface";
    for (const auto& [a, b] : self_intersecting_pairs(mesh.vertices, mesh.triangles)) {
      if (owner[a] >= 0) bad.insert(batch_plan[owner[a]]);
      if (owner[b] >= 0) bad.insert(batch_plan[owner[b]]);
      if (owner[a] < 0 && owner[b] < 0)
        throw Error(ErrorKind::SelfIntersection,
                    name_ + ": surface intersects itself at triangles " + std::to_string(a) +
                        " and " + std::to_string(b));
    }
    if (bad.empty()) {
      auto expected_after = [&](const std::vector<const Plan*>& b) {
        std::vector<int> expected = genus_;
        for (const Plan* q : b) --expected[component_index_.at(q->loop->component)];
        return expected;
      };
      try {
        Surface s = validate_surface(mesh, name_);
        if (!as_expected(s, expected_after(batch)))
          throw Error(ErrorKind::Internal, "the genus did not drop by one per removed loop");
        return s;
      } catch (const Error& e) {
        // Not attributable by the checks above: try the removals one at a time.
        why = "the result would not be a valid surface: " + std::string(e.what());
        for (size_t q = 0; q < batch.size(); ++q) {
          std::vector<Index> single_owner;
          try {
            const Surface s =
                validate_surface(apply_plans(current_.mesh, {batch[q]}, single_owner), name_);
            if (!as_expected(s, expected_after({batch[q]}))) bad.insert(batch_plan[q]);
          } catch (const Error&) {
            bad.insert(batch_plan[q]);
          }
        }
        if (bad.empty())  // each is fine alone: keep the first, the rest wait a round
          for (size_t q = 1; q < batch.size(); ++q) at.alive[batch_plan[q]] = 0;
      }
    }
    for (const size_t p : bad) {
      at.alive[p] = 0;
      if (++at.variant[at.chosen[p]] >= kVariants) give_up(at, at.chosen[p], why);
    }
  }
}

// Batches until one passes every check, or no candidate is left.
std::optional<Surface> RoundDriver::find_valid_batch(Attempt& at) {
  auto t0 = std::chrono::steady_clock::now();
  const DirectedEdges directed(current_.mesh.triangles);
  const TriangleIndex index(current_.mesh.vertices, current_.mesh.triangles);
  result_.seconds_surgery += seconds_since(t0);
  while (true) {
    t0 = std::chrono::steady_clock::now();
    choose_plans(at, directed, index);
    result_.seconds_surgery += seconds_since(t0);
    if (at.chosen.empty()) return std::nullopt;
    t0 = std::chrono::steady_clock::now();
    std::optional<Surface> next = check_batch(at);
    result_.seconds_checks += seconds_since(t0);
    if (next) return next;
  }
}

void RoundDriver::record_surgery(const Attempt& at, const char* source) {
  int done = 0;
  for (size_t p = 0; p < at.plans.size(); ++p) {
    if (!at.alive[p]) continue;
    const Plan& plan = at.plans[p];
    const Loop& l = *plan.loop;
    const auto n = static_cast<Index>(l.vertices.size());
    Removal r;
    r.kind = l.kind;
    r.loop_source = source;
    r.component = l.component;
    r.round = at.round;
    r.loop_length = l.length;
    r.cap_area = plan.cap_area;
    r.loop_vertices = n;
    r.vertices_added = n + 2 * static_cast<Index>(plan.cap_points.size());
    r.faces_added = 2 * static_cast<Index>(plan.cap.size()) + 4 * n;
    r.cap = middle_cap(current_.mesh, plan);
    result_.removed.push_back(r);
    for (const Index w : l.vertices) touched_.insert(w);
    --genus_[component_index_.at(l.component)];
    changed(component_index_.at(l.component));
    ++done;
  }
  removed_ += done;
}

RoundDriver::Step RoundDriver::surgery_round(int round, const RoundLoops& rl) {
  const auto round_start = std::chrono::steady_clock::now();
  Attempt at;
  at.round = round;
  at.loops = &rl;
  for (const SurfaceComponent& c : current_.components) {
    double volume = 0;
    for (const Index t : c.triangles) {
      const Triangle& tri = current_.mesh.triangles[t];
      volume += dot(current_.mesh.vertices[tri[0]],
                    cross(current_.mesh.vertices[tri[1]], current_.mesh.vertices[tri[2]]));
    }
    at.outward[c.id] = volume >= 0 ? 1.0 : -1.0;
  }
  at.room = options_.count >= 0 ? options_.count - removed_ : static_cast<int>(rl.order.size());
  // If no surface loop can be removed, the reasons of the loops before stand.
  const std::vector<Refusal> earlier_refusals = round_refusals_;
  round_refusals_.clear();
  std::optional<Surface> next = find_valid_batch(at);
  if (!next) {
    if (over_time()) {
      stop_early(std::string("--time-limit ") + number_text(options_.time_limit) + " s reached in round " +
                 std::to_string(round));
      round_refusals_ = earlier_refusals;
      return Step::Stop;
    }
    if (fallback_ == kNone && options_.loops.shorten) {
      fallback_ = kUnshortened;
    } else if (fallback_ != kSurface) {
      fallback_ = kSurface;
    } else {
      result_.notes.push_back("round " + std::to_string(round) + ": none of " +
                              std::to_string(rl.all.size() / 2) +
                              " loops found on the surface alone can be cut or filled validly");
      if (!options_.volume_fallback) {
        stop_early(result_.notes.back());
        round_refusals_ = earlier_refusals;
        return Step::Stop;
      }
      fallback_ = kVolume;
      round_refusals_ = earlier_refusals;  // the engine's loops' reasons, for the volume round
    }
    return Step::Retry;
  }
  const char* const source = source_[fallback_];
  fallback_ = kNone;
  const int before = removed_;
  record_surgery(at, source);
  say("round " + std::to_string(round) + ": removed " + std::to_string(removed_ - before) +
      " loop(s), refused " + std::to_string(round_refusals_.size()) + ", genus left " +
      std::to_string(genus_left()) + ", " + seconds_text(seconds_since(round_start)) +
      estimate(seconds_since(round_start), removed_ - before) +
      (source == source_[kSurface] ? " (loops from the surface alone: " + std::to_string(at.tried.size()) +
                                         " of " + std::to_string(rl.order.size()) + " tried)"
                                   : std::string()));
  current_ = std::move(*next);
  result_.rounds = round;
  return Step::Next;
}

void RoundDriver::finish() {
  result_.partial = !result_.partial_reason.empty();
  result_.mesh = current_.mesh;
  result_.genus_after = genus_;
  // The last round's refusals are the final word (earlier ones were tried again).
  for (const Refusal& r : round_refusals_)
    if (genus_[component_index_.at(r.component)] > 0) result_.refused.push_back(r);
  for (const Loop& l : first_loops_) {
    bool untouched = true;
    for (const Index w : l.vertices) untouched = untouched && !touched_.count(w);
    if (untouched) result_.kept.push_back(l);
  }
  if (!used_volume_) return;
  // Moving tets can leave surface vertices inside the solid (or outside it), on no face:
  // they are dropped, and the remaining ids renumbered in order (TetGen, for one, refuses
  // files with unused vertices). Vertices the input itself left unused stay.
  std::vector<char> used_before(input_.mesh.vertices.size(), 0), used(result_.mesh.vertices.size(), 0);
  for (const Triangle& t : input_.mesh.triangles)
    for (const Index v : t) used_before[v] = 1;
  for (const Triangle& t : result_.mesh.triangles)
    for (const Index v : t) used[v] = 1;
  result_.vertex_map.assign(result_.mesh.vertices.size(), -1);
  std::vector<Point> kept_points;
  for (size_t v = 0; v < result_.mesh.vertices.size(); ++v)
    if (used[v] || (v < used_before.size() && !used_before[v])) {
      result_.vertex_map[v] = static_cast<Index>(kept_points.size());
      kept_points.push_back(result_.mesh.vertices[v]);
    }
  result_.mesh.vertices = std::move(kept_points);
  for (Triangle& t : result_.mesh.triangles)
    for (Index& v : t) v = result_.vertex_map[v];
  for (Loop& l : result_.kept)
    for (Index& v : l.vertices) v = result_.vertex_map[v];
}

}  // namespace

std::vector<size_t> eligible_loops(const std::vector<Loop>& all, const SimplifyOptions& options) {
  std::vector<size_t> order;
  for (size_t i = 0; i < all.size(); ++i) {
    const Loop& l = all[i];
    const bool kind_ok = options.genus0 || (l.kind == LoopKind::Handle ? options.handles
                                                                       : options.tunnels);
    if (kind_ok && (options.genus0 || l.length <= options.max_length)) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return all[a].length < all[b].length; });
  if (options.prefer != SimplifyPrefer::Cheaper) {
    const LoopKind first = options.prefer == SimplifyPrefer::Cut ? LoopKind::Handle : LoopKind::Tunnel;
    std::stable_partition(order.begin(), order.end(),
                          [&](size_t i) { return all[i].kind == first; });
  }
  return order;
}

SimplifyOptions with_absolute_lengths(const Surface& input, SimplifyOptions options) {
  if (options.max_relative_length >= 0)
    options.max_length = std::min(options.max_length,
                                  options.max_relative_length * bounding_box(input.mesh).diagonal());
  options.max_relative_length = -1;
  return options;
}

SimplifyResult simplify_topology(const Surface& input, const std::string& name,
                                 const SimplifyOptions& options) {
  const SimplifyOptions resolved = with_absolute_lengths(input, options);  // the driver keeps a reference
  return RoundDriver(input, name, resolved).run();
}

}  // namespace htloops
