#include "htloops/mesh/repair.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <map>
#include <optional>
#include <unordered_map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include "htloops/core/errors.hpp"
#include "htloops/core/predicates.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/mesh/edge_pairs.hpp"
#include "htloops/util/union_find.hpp"

namespace htloops {

std::vector<std::pair<std::string, Index>> RepairReport::counts() const {
  return {{"welded_vertices", welded_vertices},
          {"repeated_vertex_faces", repeated_vertex_faces},
          {"duplicate_faces", duplicate_faces},
          {"internal_wall_faces", internal_wall_faces},
          {"non_manifold_edges", non_manifold_edges},
          {"small_components", small_components},
          {"small_component_faces", small_component_faces},
          {"reoriented_faces", reoriented_faces},
          {"non_manifold_vertices", non_manifold_vertices},
          {"split_vertex_copies", split_vertex_copies},
          {"zero_area_faces", zero_area_faces},
          {"holes_filled", holes_filled},
          {"hole_faces_added", hole_faces_added},
          {"hole_vertices_added", hole_vertices_added},
          {"holes_left_open", holes_left_open},
          {"largest_hole_left_open", largest_hole_left_open},
          {"lone_triangles_left", lone_triangles_left},
          {"unreferenced_vertices_dropped", unreferenced_vertices_dropped}};
}

bool RepairReport::changed() const {
  for (const auto& [what, n] : counts())
    if (n != 0 && what != "holes_left_open" && what != "largest_hole_left_open" &&
        what != "lone_triangles_left")
      return true;
  return false;
}

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;

Index size_of(const std::vector<Triangle>& v) { return static_cast<Index>(v.size()); }

// Keeps the triangles t with keep[t] (and their source records), in order.
void keep_triangles(TriangleMesh& m, const std::vector<char>& keep) {
  size_t out = 0;
  for (size_t t = 0; t < m.triangles.size(); ++t)
    if (keep[t]) {
      m.triangles[out] = m.triangles[t];
      m.source_face[out] = m.source_face[t];
      m.source_line[out] = m.source_line[t];
      ++out;
    }
  m.triangles.resize(out);
  m.source_face.resize(out);
  m.source_line.resize(out);
}

std::vector<Index> referenced_vertices(const TriangleMesh& m) {
  std::vector<char> used(m.vertices.size(), 0);
  for (const Triangle& f : m.triangles)
    for (const Index v : f) used[v] = 1;
  std::vector<Index> ids;
  for (Index v = 0; v < static_cast<Index>(used.size()); ++v)
    if (used[v]) ids.push_back(v);
  return ids;
}

// Merges referenced vertices at most `tolerance` apart (identical ones for 0) into the
// smallest id of their cluster (clusters are transitive: a chain of close vertices is one).
Index weld_vertices(TriangleMesh& m, double tolerance) {
  const std::vector<Index> ids = referenced_vertices(m);
  UnionFind clusters(static_cast<Index>(m.vertices.size()));
  if (tolerance <= 0) {
    std::vector<Index> order = ids;
    std::sort(order.begin(), order.end(), [&](Index a, Index b) {
      return m.vertices[a] != m.vertices[b] ? m.vertices[a] < m.vertices[b] : a < b;
    });
    for (size_t i = 1; i < order.size(); ++i)
      if (m.vertices[order[i]] == m.vertices[order[i - 1]]) clusters.unite(order[i], order[i - 1]);
  } else {
    // Cells of side `tolerance`: close vertices are in the same or a neighbouring cell.
    // Cell coordinates are clamped, which only puts more vertices in a cell; the distance
    // test decides.
    using Key = std::array<std::int64_t, 3>;
    struct KeyHash {
      size_t operator()(const Key& k) const {
        return static_cast<size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
      }
    };
    auto cell_of = [&](const Point& p) {
      Key k;
      for (int d = 0; d < 3; ++d)
        k[d] = static_cast<std::int64_t>(std::clamp(std::floor(p[d] / tolerance), -1e15, 1e15));
      return k;
    };
    std::unordered_map<Key, std::vector<Index>, KeyHash> cells;
    const double t2 = tolerance * tolerance;
    for (const Index v : ids) {
      const Point& p = m.vertices[v];
      const Key c = cell_of(p);
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == cells.end()) continue;
            for (const Index u : it->second) {
              const Point& q = m.vertices[u];
              const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                (p[2] - q[2]) * (p[2] - q[2]);
              if (d2 <= t2) clusters.unite(u, v);
            }
          }
      cells[c].push_back(v);
    }
  }
  // ids ascend, so the first of a cluster met is its smallest id.
  std::unordered_map<Index, Index> smallest;
  std::vector<Index> target(m.vertices.size());
  Index welded = 0;
  for (const Index v : ids) {
    const auto [it, first] = smallest.emplace(clusters.find(v), v);
    target[v] = it->second;
    if (!first) ++welded;
  }
  if (welded > 0)
    for (Triangle& f : m.triangles)
      for (Index& v : f) v = target[v];
  return welded;
}

Index drop_repeated_vertex_faces(TriangleMesh& m) {
  std::vector<char> keep(m.triangles.size(), 1);
  Index dropped = 0;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const Triangle& f = m.triangles[t];
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) {
      keep[t] = 0;
      ++dropped;
    }
  }
  if (dropped > 0) keep_triangles(m, keep);
  return dropped;
}

// Whether triangle f runs through its vertices in the order of `key` (its sorted vertices)
// up to a rotation: the same winding as every other face of that key that does.
bool winds_as_key(const Triangle& f, const Triangle& key) {
  for (int r = 0; r < 3; ++r)
    if (f[r] == key[0]) return f[(r + 1) % 3] == key[1];
  return false;
}

std::uint64_t edge_key(Index a, Index b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

// Faces on the same three vertices. With one winding they are copies: the earlier stays.
// With both, each pair of opposite windings whose three edges are on four faces or more is
// a wall between two bodies (each body has its side of it and its own faces beyond), and
// both go: the bodies merge into their union. Otherwise (a stray reversed copy on a closed
// surface: its edges are on three faces) the earlier face stays.
void drop_duplicate_faces(TriangleMesh& m, RepairReport& report) {
  const Index n = size_of(m.triangles);
  const std::vector<std::pair<Triangle, Index>> keys = mesh_detail::sorted_face_keys(m.triangles);
  std::vector<char> keep(n, 1);
  std::unordered_map<std::uint64_t, Index> faces_on_edge;  // only when some key has both windings
  for (Index i = 0; i < n;) {
    Index j = i + 1;
    while (j < n && keys[j].first == keys[i].first) ++j;
    if (j - i > 1) {
      std::vector<Index> forward, backward;  // in face order, as sorted_face_keys gives them
      for (Index k = i; k < j; ++k)
        (winds_as_key(m.triangles[keys[k].second], keys[k].first) ? forward : backward).push_back(keys[k].second);
      bool wall = !forward.empty() && !backward.empty();
      if (wall) {
        if (faces_on_edge.empty())
          for (const Triangle& f : m.triangles)
            for (int c = 0; c < 3; ++c) ++faces_on_edge[edge_key(f[c], f[(c + 1) % 3])];
        const Triangle& k = keys[i].first;
        // Counting this key's faces once per winding: its own edges' other faces.
        const Index copies = static_cast<Index>(forward.size() + backward.size()) - 2;
        for (int c = 0; c < 3; ++c)
          wall = wall && faces_on_edge[edge_key(k[c], k[(c + 1) % 3])] - copies >= 4;
      }
      const size_t walls = wall ? std::min(forward.size(), backward.size()) : 0;
      report.internal_wall_faces += static_cast<Index>(2 * walls);
      // What stays: without a wall the earliest face; with walls, the earliest face of the
      // winding left over, if any.
      Index stays = -1;
      if (!wall) stays = std::min(forward.empty() ? n : forward[0], backward.empty() ? n : backward[0]);
      else if (forward.size() > backward.size()) stays = forward[0];
      else if (backward.size() > forward.size()) stays = backward[0];
      for (Index k = i; k < j; ++k) {
        const Index t = keys[k].second;
        if (t == stays) continue;
        keep[t] = 0;
      }
      report.duplicate_faces += (j - i) - static_cast<Index>(2 * walls) - (stays >= 0 ? 1 : 0);
    }
    i = j;
  }
  if (report.duplicate_faces + report.internal_wall_faces > 0) keep_triangles(m, keep);
}

// Components through shared vertices with fewer than `min_faces` faces.
void drop_small_components(TriangleMesh& m, Index min_faces, RepairReport& report) {
  if (min_faces <= 1) return;
  UnionFind comps(static_cast<Index>(m.vertices.size()));
  for (const Triangle& f : m.triangles) {
    comps.unite(f[0], f[1]);
    comps.unite(f[1], f[2]);
  }
  std::unordered_map<Index, Index> faces_of;
  for (const Triangle& f : m.triangles) ++faces_of[comps.find(f[0])];
  std::vector<char> keep(m.triangles.size(), 1);
  for (size_t t = 0; t < m.triangles.size(); ++t)
    if (faces_of[comps.find(m.triangles[t][0])] < min_faces) {
      keep[t] = 0;
      ++report.small_component_faces;
    }
  for (const auto& [root, faces] : faces_of)
    if (faces < min_faces) ++report.small_components;
  if (report.small_component_faces > 0) keep_triangles(m, keep);
}

// Six times the signed volume the triangles enclose (positive when they are wound outward).
double signed_volume6(const TriangleMesh& m) {
  double v = 0;
  for (const Triangle& f : m.triangles) v += dot(m.vertices[f[0]], cross(m.vertices[f[1]], m.vertices[f[2]]));
  return v;
}

// The faces of one edge on more than two faces, paired into sheets (repair_mesh's comment):
// sorted by their angle about the edge a -> b, a face that runs a -> b has its outward normal
// towards growing angles, so its body lies towards smaller ones and its partner is its
// neighbour there, which must run b -> a (the other way round when `inward`). False when the
// windings do not alternate so.
bool pair_sheets(const TriangleMesh& m, const std::vector<mesh_detail::HalfEdgeRecord>& group,
                 bool inward, std::vector<mesh_detail::AdjacentPair>& out) {
  const Point& a = m.vertices[group[0].a];
  const double len = norm(sub(m.vertices[group[0].b], a));
  if (!(len > 0)) return false;
  const Point d = scale(sub(m.vertices[group[0].b], a), 1 / len);
  // e1, e2: an orthonormal basis of the plane across the edge.
  Point e1{0, 0, 0};
  e1[std::fabs(d[0]) < 0.6 ? 0 : (std::fabs(d[1]) < 0.6 ? 1 : 2)] = 1;
  e1 = sub(e1, scale(d, dot(e1, d)));
  e1 = scale(e1, 1 / norm(e1));
  const Point e2 = cross(d, e1);
  struct Sheet {
    double angle;
    bool forward;  // the face runs a -> b
    Index tri;
    std::int8_t corner;
  };
  std::vector<Sheet> sheets;
  for (const mesh_detail::HalfEdgeRecord& r : group) {
    const Triangle& f = m.triangles[r.tri];
    const Point u = sub(m.vertices[f[(r.corner + 2) % 3]], a);
    sheets.push_back({std::atan2(dot(u, e2), dot(u, e1)), (f[r.corner] == r.a) != inward, r.tri, r.corner});
  }
  std::sort(sheets.begin(), sheets.end(),
            [](const Sheet& p, const Sheet& q) { return p.angle != q.angle ? p.angle < q.angle : p.tri < q.tri; });
  const size_t k = sheets.size();
  if (k % 2 != 0) return false;
  for (size_t i = 0; i < k; ++i) {
    if (!sheets[i].forward) continue;
    const Sheet& partner = sheets[(i + k - 1) % k];
    if (partner.forward || sheets[(i + 1) % k].forward) return false;  // windings must alternate
    const Sheet& p = sheets[i].tri < partner.tri ? sheets[i] : partner;
    const Sheet& q = sheets[i].tri < partner.tri ? partner : sheets[i];
    out.push_back({p.tri, p.corner, q.tri, q.corner});
  }
  return true;
}

// The pairs of triangles across each edge: (t1, corner1, t2, corner2), those of edges on more
// than two faces paired into sheets (pair_sheets; Error(NonManifold) where that fails); sets
// `boundary` when some edge is on one face.
std::vector<mesh_detail::AdjacentPair> adjacent_pairs(const TriangleMesh& m, const std::string& name,
                                                      bool& boundary, RepairReport& report) {
  mesh_detail::EdgePairing p = mesh_detail::pair_edges(m.triangles, /*edge_ids=*/false);
  boundary = p.boundary_edges > 0;
  if (p.nonmanifold.empty()) return std::move(p.adjacent);
  const bool inward = signed_volume6(m) < 0;
  // Bodies through the edges on two faces, for edges whose windings do not alternate (a body
  // wound inside out among others): there each body's two faces are paired with each other.
  std::optional<UnionFind> bodies;
  auto pair_within_bodies = [&](const std::vector<mesh_detail::HalfEdgeRecord>& group) {
    if (!bodies) {
      bodies.emplace(size_of(m.triangles));
      for (const mesh_detail::AdjacentPair& a : p.adjacent) bodies->unite(a[0], a[2]);
    }
    std::map<Index, std::vector<const mesh_detail::HalfEdgeRecord*>> by_body;
    for (const mesh_detail::HalfEdgeRecord& r : group) by_body[bodies->find(r.tri)].push_back(&r);
    for (const auto& [body, faces] : by_body)
      if (faces.size() != 2) return false;
    for (const auto& [body, faces] : by_body)
      p.adjacent.push_back({faces[0]->tri, faces[0]->corner, faces[1]->tri, faces[1]->corner});
    return true;
  };
  for (const std::vector<mesh_detail::HalfEdgeRecord>& group : p.nonmanifold) {
    if (pair_sheets(m, group, inward, p.adjacent) || pair_within_bodies(group)) continue;
    const std::string why =
        group.size() % 2 != 0
            ? " faces, an odd number, so no pairing of them into sheets closes every body"
            : " faces whose windings do not alternate around it and that are not two faces of "
              "each body, so repair cannot tell the bodies that meet there apart";
    throw Error(ErrorKind::NonManifold,
                name + ": mesh is not manifold: edge " + std::to_string(group[0].a) + "-" +
                    std::to_string(group[0].b) + " is on " + std::to_string(group.size()) + why +
                    " (" + std::to_string(p.nonmanifold_edges) + " edge(s) on more than two faces)");
  }
  report.non_manifold_edges = p.nonmanifold_edges;
  return std::move(p.adjacent);
}

// Orients every component (through edges on two faces) consistently, keeping the winding
// of the majority of its faces, and moves the corners of `pairs` with the re-winding (so
// that they are what adjacent_pairs() would give now). Throws NonOrientable.
Index orient_components(TriangleMesh& m, std::vector<mesh_detail::AdjacentPair>& pairs,
                        const std::string& name) {
  const mesh_detail::Orientation o = mesh_detail::orient_components(m.triangles, pairs);
  if (o.conflict_seed >= 0)
    throw Error(ErrorKind::NonOrientable,
                name + ": surface is not orientable: no consistent winding exists for "
                       "the component containing face " +
                    std::to_string(m.source_face[o.conflict_seed]) +
                    " (repair cannot orient it)");
  if (o.rewound == 0) return 0;
  // (v0, v1, v2) becomes (v0, v2, v1): side 0 (v0v1) is now side 2, side 2 is side 0.
  for (Index t = 0; t < size_of(m.triangles); ++t)
    if (o.rewind[t]) std::swap(m.triangles[t][1], m.triangles[t][2]);
  for (mesh_detail::AdjacentPair& p : pairs) {
    if (o.rewind[p[0]]) p[1] = 2 - p[1];
    if (o.rewind[p[2]]) p[3] = 2 - p[3];
  }
  return o.rewound;
}

// Gives each fan of a pinched vertex but the first its own copy of the vertex (what
// CGAL's duplicate_non_manifold_vertices does on a halfedge mesh, which a soup with
// pinched vertices cannot be built into). The soup is oriented, so `pairs` still holds.
void split_pinched_vertices(TriangleMesh& m, const std::vector<mesh_detail::AdjacentPair>& pairs,
                            RepairReport& report) {
  const Index nt = size_of(m.triangles);
  UnionFind corners = mesh_detail::fan_corners(m.triangles, pairs);
  std::vector<Index> first_fan(m.vertices.size(), -1);
  std::unordered_map<Index, Index> copy_of_fan;  // fan root -> its new vertex
  std::vector<char> counted(m.vertices.size(), 0);
  for (Index t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      Index& v = m.triangles[t][i];
      const Index fan = corners.find(3 * t + i);
      if (first_fan[v] == -1) first_fan[v] = fan;
      if (first_fan[v] == fan) continue;
      if (!counted[v]) {
        counted[v] = 1;
        ++report.non_manifold_vertices;
      }
      const auto [it, added] = copy_of_fan.emplace(fan, static_cast<Index>(m.vertices.size()));
      if (added) {
        const Point p = m.vertices[v];
        m.vertices.push_back(p);
        ++report.split_vertex_copies;
      }
      v = it->second;
    }
  if (report.non_manifold_vertices == 0) return;
  // The copies start at one position, which validation (and any volume complex) refuses:
  // each copy, the original too, moves 1% of the way to the centroid of its fan's other
  // corners, into its own fan.
  std::vector<char> affected(m.vertices.size(), 0);
  for (Index v = 0; v < static_cast<Index>(counted.size()); ++v) affected[v] = counted[v];
  for (const auto& [fan, copy] : copy_of_fan) affected[copy] = 1;
  std::vector<Point> sum(m.vertices.size(), Point{0, 0, 0});
  std::vector<Index> corners_of(m.vertices.size(), 0);
  for (const Triangle& f : m.triangles)
    for (int i = 0; i < 3; ++i) {
      if (!affected[f[i]]) continue;
      for (int k = 1; k <= 2; ++k)
        for (int d = 0; d < 3; ++d) sum[f[i]][d] += m.vertices[f[(i + k) % 3]][d];
      corners_of[f[i]] += 2;
    }
  for (Index v = 0; v < static_cast<Index>(m.vertices.size()); ++v)
    if (affected[v] && corners_of[v] > 0)
      for (int d = 0; d < 3; ++d)
        m.vertices[v][d] += 0.01 * (sum[v][d] / corners_of[v] - m.vertices[v][d]);
}

bool zero_area(const Point& a, const Point& b, const Point& c) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                       u[0] * w[1] - u[1] * w[0]};
  const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const double ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  if (nn > 1e-20 * uu * ww) return false;  // clearly not degenerate in floating point
  return collinear_exact(a, b, c);
}

// Zero-area faces and holes, on a CGAL halfedge mesh: the soup is oriented and manifold.
void repair_on_halfedge_mesh(TriangleMesh& m, const RepairOptions& options,
                             const std::string& name, RepairReport& report) {
  CgalMesh cm;
  cm.reserve(static_cast<CgalMesh::size_type>(m.vertices.size()),
             static_cast<CgalMesh::size_type>(3 * m.triangles.size() / 2 + 3),
             static_cast<CgalMesh::size_type>(m.triangles.size()));
  std::vector<CgalMesh::Vertex_index> vertex(m.vertices.size());
  for (size_t v = 0; v < m.vertices.size(); ++v)
    vertex[v] = cm.add_vertex(Kernel::Point_3(m.vertices[v][0], m.vertices[v][1], m.vertices[v][2]));
  auto [source, created] = cm.add_property_map<CgalMesh::Face_index, Index>("f:source", -1);
  for (Index t = 0; t < size_of(m.triangles); ++t) {
    const Triangle& f = m.triangles[t];
    const CgalMesh::Face_index face = cm.add_face(vertex[f[0]], vertex[f[1]], vertex[f[2]]);
    if (face == CgalMesh::null_face())
      throw Error(ErrorKind::NonManifold, name + ": face " + std::to_string(m.source_face[t]) +
                                              " does not fit a manifold surface after repair");
    source[face] = t;
  }
  for (const CgalMesh::Face_index f : cm.faces())
    if (PMP::is_degenerate_triangle_face(f, cm)) ++report.zero_area_faces;
  if (report.zero_area_faces > 0 && !PMP::remove_degenerate_faces(cm))
    throw Error(ErrorKind::DegenerateFaces,
                name + ": repair could not remove every zero-area face (" +
                    std::to_string(report.zero_area_faces) + " found)");

  std::vector<CgalMesh::Halfedge_index> holes;
  PMP::extract_boundary_cycles(cm, std::back_inserter(holes));
  for (const CgalMesh::Halfedge_index h : holes) {
    Index edges = 0;
    for (const auto he : CGAL::halfedges_around_face(h, cm)) {
      (void)he;
      ++edges;
    }
    // A lone triangle's boundary: filling it would add the same triangle reversed.
    const bool lone_triangle =
        edges == 3 && cm.face(cm.opposite(h)) == cm.face(cm.opposite(cm.next(h))) &&
        cm.face(cm.opposite(h)) == cm.face(cm.opposite(cm.next(cm.next(h))));
    if (lone_triangle) {
      ++report.lone_triangles_left;
      continue;
    }
    if (edges > options.max_hole_edges) {
      ++report.holes_left_open;
      report.largest_hole_left_open = std::max(report.largest_hole_left_open, edges);
      continue;
    }
    std::vector<CgalMesh::Face_index> faces;
    std::vector<CgalMesh::Vertex_index> vertices;
    PMP::triangulate_refine_and_fair_hole(cm, h, std::back_inserter(faces),
                                          std::back_inserter(vertices));
    if (faces.empty()) {
      ++report.holes_left_open;
      report.largest_hole_left_open = std::max(report.largest_hole_left_open, edges);
      continue;
    }
    ++report.holes_filled;
    report.hole_faces_added += static_cast<Index>(faces.size());
    report.hole_vertices_added += static_cast<Index>(vertices.size());
  }

  // Back to the soup: surviving vertices in order, then the added ones (Surface_mesh
  // appends; removed elements are skipped by vertices() and faces()).
  std::vector<Index> new_id(cm.number_of_vertices() + cm.number_of_removed_vertices(), -1);
  TriangleMesh out;
  out.format = m.format;
  out.welded_corners = m.welded_corners;
  out.vertices.reserve(cm.number_of_vertices());
  out.triangles.reserve(cm.number_of_faces());
  out.source_face.reserve(cm.number_of_faces());
  out.source_line.reserve(cm.number_of_faces());
  for (const CgalMesh::Vertex_index v : cm.vertices()) {
    new_id[v.idx()] = static_cast<Index>(out.vertices.size());
    const Kernel::Point_3& p = cm.point(v);
    out.vertices.push_back({p.x(), p.y(), p.z()});
  }
  for (const CgalMesh::Face_index f : cm.faces()) {
    Triangle tri{};
    int k = 0;
    for (const CgalMesh::Vertex_index v : CGAL::vertices_around_face(cm.halfedge(f), cm))
      tri[k++] = new_id[v.idx()];
    out.triangles.push_back(tri);
    const Index t = source[f];
    out.source_face.push_back(t >= 0 ? m.source_face[t] : -1);
    out.source_line.push_back(t >= 0 ? m.source_line[t] : 0);
  }
  m = std::move(out);
}

void drop_unreferenced_vertices(TriangleMesh& m, RepairReport& report) {
  const std::vector<Index> ids = referenced_vertices(m);
  if (ids.size() == m.vertices.size()) return;
  report.unreferenced_vertices_dropped = static_cast<Index>(m.vertices.size() - ids.size());
  std::vector<Index> new_id(m.vertices.size(), -1);
  std::vector<Point> kept;
  kept.reserve(ids.size());
  for (const Index v : ids) {
    new_id[v] = static_cast<Index>(kept.size());
    kept.push_back(m.vertices[v]);
  }
  m.vertices = std::move(kept);
  for (Triangle& f : m.triangles)
    for (Index& v : f) v = new_id[v];
}

}  // namespace

RepairReport repair_mesh(TriangleMesh& m, const RepairOptions& options, const std::string& name) {
  RepairReport report;
  const Index nv = static_cast<Index>(m.vertices.size());
  for (const Triangle& f : m.triangles)
    for (const Index v : f)
      if (v < 0 || v >= nv)
        throw Error(ErrorKind::IndexOutOfRange,
                    name + ": face refers to vertex " + std::to_string(v) + " of " + std::to_string(nv));
  if (m.source_face.size() != m.triangles.size() || m.source_line.size() != m.triangles.size()) {
    m.source_face.resize(m.triangles.size());
    for (size_t t = 0; t < m.triangles.size(); ++t) m.source_face[t] = static_cast<Index>(t);
    m.source_line.assign(m.triangles.size(), 0);
  }
  report.welded_vertices = weld_vertices(m, options.weld_tolerance);
  report.repeated_vertex_faces = drop_repeated_vertex_faces(m);
  drop_duplicate_faces(m, report);
  drop_small_components(m, options.min_faces, report);
  if (m.triangles.empty())
    throw Error(ErrorKind::Empty,
                name + ": no faces left after repair (welding merged " +
                    std::to_string(report.welded_vertices) + " vertices; dropped " +
                    std::to_string(report.repeated_vertex_faces) + " faces using a vertex twice, " +
                    std::to_string(report.duplicate_faces) + " duplicates, " +
                    std::to_string(report.small_component_faces) + " in small components)");
  bool boundary = false;
  std::vector<mesh_detail::AdjacentPair> pairs = adjacent_pairs(m, name, boundary, report);
  report.reoriented_faces = orient_components(m, pairs, name);
  split_pinched_vertices(m, pairs, report);
  bool degenerate = false;
  for (const Triangle& f : m.triangles)
    if (zero_area(m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]])) {
      degenerate = true;
      break;
    }
  // A closed mesh without zero-area faces needs no halfedge mesh (nor its memory).
  if (degenerate || boundary)
    repair_on_halfedge_mesh(m, options, name, report);
  drop_unreferenced_vertices(m, report);
  if (m.triangles.empty())
    throw Error(ErrorKind::Empty, name + ": no faces left after repair");
  return report;
}

}  // namespace htloops
