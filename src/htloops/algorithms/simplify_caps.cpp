// The geometry of one surgery (simplify_topology(), algorithms/simplify.hpp): for a loop,
// the faces on each side of it, a cap disk just off the surface (minimum-area, harmonic or
// a cone, at several depths), the two parallel copies of loop and cap (a Plan), the mesh
// with plans applied, and the local self-intersection check that picks the first variant
// that works. Separate from the rounds (simplify.cpp, simplify_surgery_round.cpp): it
// reads only a mesh and a loop, and is searched for several loops in parallel.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>

#include "htloops/algorithms/simplify_internal.hpp"
#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/mesh/self_intersections.hpp"
#include "htloops/mesh/triangle_index.hpp"

namespace htloops::detail {
namespace {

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

}  // namespace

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

namespace {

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

}  // namespace

// The first variant that passes plan_intersects (VariantSearch, simplify_internal.hpp).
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

}  // namespace htloops::detail
