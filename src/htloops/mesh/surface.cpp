#include "htloops/mesh/surface.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "htloops/core/errors.hpp"
#include "htloops/core/predicates.hpp"
#include "htloops/mesh/edge_pairs.hpp"
#include "htloops/util/union_find.hpp"

namespace htloops {
namespace {

// "face 12 (line 40)", "face 12" for binary files, or "triangle 12" for a mesh built in
// memory without source records.
std::string where_face(const TriangleMesh& m, Index t) {
  std::ostringstream s;
  if (static_cast<size_t>(t) >= m.source_face.size()) {
    s << "triangle " << t;
    return s.str();
  }
  if (m.source_face[t] < 0) return "a face added by repair";
  s << "face " << m.source_face[t];
  if (static_cast<size_t>(t) < m.source_line.size() && m.source_line[t] > 0)
    s << " (line " << m.source_line[t] << ")";
  return s.str();
}

[[noreturn]] void fail(ErrorKind kind, const std::string& name, const std::string& what) {
  throw Error(kind, name + ": " + what);
}

void check_repeated_vertices(const TriangleMesh& m, const std::string& name) {
  for (Index t = 0; t < static_cast<Index>(m.triangles.size()); ++t) {
    const Triangle& f = m.triangles[t];
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) {
      fail(ErrorKind::DegenerateFaces, name,
           where_face(m, t) + " uses a vertex twice (" + std::to_string(f[0]) + " " +
               std::to_string(f[1]) + " " + std::to_string(f[2]) + ")");
    }
  }
}

void check_duplicate_faces(const TriangleMesh& m, const std::string& name) {
  const Index n = static_cast<Index>(m.triangles.size());
  const std::vector<std::pair<Triangle, Index>> keys = mesh_detail::sorted_face_keys(m.triangles);
  Index duplicates = 0, first = -1;
  for (Index i = 1; i < n; ++i) {
    if (keys[i].first == keys[i - 1].first) {
      if (duplicates++ == 0) first = i;
    }
  }
  if (duplicates > 0) {
    const Triangle& k = keys[first].first;
    fail(ErrorKind::DegenerateFaces, name,
         std::to_string(duplicates) + " duplicate face(s): " +
             where_face(m, keys[first - 1].second) + " and " +
             where_face(m, keys[first].second) + " both have vertices " +
             std::to_string(k[0]) + " " + std::to_string(k[1]) + " " + std::to_string(k[2]));
  }
}

// The unique edges of `mesh` and the triangles on each into s.edges and s.triangle_edges;
// Error(NonManifold) for an edge on more than two faces, Error(Boundary) for one on a single
// face. Returns the pairs of triangles across each edge: (t1, corner1, t2, corner2).
// `repair_hint` ends the message of edges on more than two faces when each is on an even
// number (repair pairs those into sheets; an odd one it cannot).
std::vector<mesh_detail::AdjacentPair> build_edges(const TriangleMesh& mesh, const std::string& name,
                                                   Surface& s, const std::string& repair_hint) {
  mesh_detail::EdgePairing p = mesh_detail::pair_edges(mesh.triangles, /*edge_ids=*/true);
  s.edges = std::move(p.edges);
  s.triangle_edges = std::move(p.triangle_edges);
  if (p.nonmanifold_edges > 0) {
    const mesh_detail::HalfEdgeRecord& r = p.first_nonmanifold;
    bool even = true;
    for (const std::vector<mesh_detail::HalfEdgeRecord>& g : p.nonmanifold) even = even && g.size() % 2 == 0;
    fail(ErrorKind::NonManifold, name,
         "mesh is not manifold: " + std::to_string(p.nonmanifold_edges) +
             " edge(s) on more than two faces, first at vertices " + std::to_string(r.a) + "-" +
             std::to_string(r.b) + " (" + std::to_string(p.first_nonmanifold_faces) +
             " faces, among them " + where_face(mesh, r.tri) + ")" + (even ? repair_hint : ""));
  }
  if (p.boundary_edges > 0) {
    const mesh_detail::HalfEdgeRecord& r = p.first_boundary;
    fail(ErrorKind::Boundary, name,
         "mesh is not closed: " + std::to_string(p.boundary_edges) +
             " boundary edge(s), first at vertices " + std::to_string(r.a) + "-" +
             std::to_string(r.b) + " of " + where_face(mesh, r.tri));
  }
  return std::move(p.adjacent);
}

// Pinched vertices: the corners around a vertex must form a single fan (Error(NonManifold)).
// Counts the vertices on no face into s.unreferenced_vertices.
void check_fans(const TriangleMesh& mesh, const std::vector<mesh_detail::AdjacentPair>& adjacent,
                const std::string& name, Surface& s) {
  const Index nt = static_cast<Index>(mesh.triangles.size());
  const Index nv = static_cast<Index>(mesh.vertices.size());
  UnionFind corners = mesh_detail::fan_corners(mesh.triangles, adjacent);
  std::vector<Index> fan_of_vertex(nv, -1);
  for (Index t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      const Index v = mesh.triangles[t][i];
      const Index root = corners.find(3 * t + i);
      if (fan_of_vertex[v] == -1) {
        fan_of_vertex[v] = root;
      } else if (fan_of_vertex[v] != root) {
        fail(ErrorKind::NonManifold, name,
             "mesh is not manifold: vertex " + std::to_string(v) +
                 " is pinched (its faces form more than one fan; see " + where_face(mesh, t) +
                 ")");
      }
    }
  for (Index v = 0; v < nv; ++v)
    if (fan_of_vertex[v] == -1) ++s.unreferenced_vertices;
}

// Components by breadth-first search over adjacency, and a consistent winding: the
// majority's in each component, the other faces re-wound (Error(NonOrientable) if none
// exists). Fills s.component_of_triangle (numbered in the order found) and returns each
// component's triangles.
std::vector<std::vector<Index>> orient_components(
    TriangleMesh& mesh, const std::vector<mesh_detail::AdjacentPair>& adjacent,
    const std::string& name, Surface& s) {
  mesh_detail::Orientation o = mesh_detail::orient_components(mesh.triangles, adjacent);
  if (o.conflict_seed >= 0)
    fail(ErrorKind::NonOrientable, name,
         "surface is not orientable: no consistent winding exists for the component "
         "containing " + where_face(mesh, o.conflict_seed) + " (conflict between " +
             where_face(mesh, o.conflict_a) + " and " + where_face(mesh, o.conflict_b) + ")");
  s.component_of_triangle = std::move(o.component_of_triangle);
  for (Index t = 0; t < static_cast<Index>(mesh.triangles.size()); ++t)
    if (o.rewind[t]) reverse_winding(mesh.triangles[t], s.triangle_edges[t]);
  s.reoriented_triangles += o.rewound;
  if (s.reoriented_triangles > 0) {
    s.warnings.push_back(name + ": faces are wound inconsistently (" +
                         std::to_string(o.inconsistent_edges) +
                         " edges join faces of opposite winding); re-wound " +
                         std::to_string(s.reoriented_triangles) +
                         " face(s) to orient every component consistently");
  }
  return std::move(o.components);
}

// Vertices at identical positions (Error(CoincidentVertices)), which no volume complex can
// separate.
void check_coincident_vertices(const TriangleMesh& mesh, const std::string& name) {
  const Index nv = static_cast<Index>(mesh.vertices.size());
  std::vector<Index> order;
  order.reserve(nv);
  std::vector<char> used(nv, 0);
  for (const Triangle& f : mesh.triangles)
    for (Index v : f) used[v] = 1;
  for (Index v = 0; v < nv; ++v)
    if (used[v]) order.push_back(v);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    return mesh.vertices[a] != mesh.vertices[b] ? mesh.vertices[a] < mesh.vertices[b] : a < b;
  });
  Index pairs = 0;
  Index fa = -1, fb = -1;
  for (size_t i = 1; i < order.size(); ++i)
    if (mesh.vertices[order[i]] == mesh.vertices[order[i - 1]]) {
      if (pairs++ == 0) {
        fa = std::min(order[i - 1], order[i]);
        fb = std::max(order[i - 1], order[i]);
      }
    }
  if (pairs > 0) {
    const Point& p = mesh.vertices[fa];
    std::ostringstream msg;
    msg << pairs << " pair(s) of vertices at the same position, first vertices " << fa
        << " and " << fb << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    fail(ErrorKind::CoincidentVertices, name, msg.str());
  }
}

// Faces of zero area (collinear corners, exactly): Error(DegenerateFaces).
void check_zero_area(const TriangleMesh& mesh, const std::string& name) {
  const Index nt = static_cast<Index>(mesh.triangles.size());
  Index degenerate = 0, first = -1;
  for (Index t = 0; t < nt; ++t) {
    const Point& a = mesh.vertices[mesh.triangles[t][0]];
    const Point& b = mesh.vertices[mesh.triangles[t][1]];
    const Point& c = mesh.vertices[mesh.triangles[t][2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                         u[0] * w[1] - u[1] * w[0]};
    const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    const double ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    // Clearly non-degenerate in floating point: skip the exact test.
    if (nn > 1e-20 * uu * ww) continue;
    if (collinear_exact(a, b, c)) {
      if (degenerate++ == 0) first = t;
    }
  }
  if (degenerate > 0)
    fail(ErrorKind::DegenerateFaces, name,
         std::to_string(degenerate) + " face(s) with zero area (collinear vertices), first " +
             where_face(mesh, first));
}

// The component records, numbered by smallest vertex id as the referee does, with their
// Euler characteristic and genus; s.component_of_triangle renumbered to match.
void number_components(const TriangleMesh& mesh, std::vector<std::vector<Index>>& comp_tris,
                       const std::string& name, Surface& s) {
  const Index nv = static_cast<Index>(mesh.vertices.size());
  std::vector<Index> vertex_mark(nv, -1);
  std::vector<SurfaceComponent> comps(comp_tris.size());
  for (size_t c = 0; c < comp_tris.size(); ++c) {
    SurfaceComponent& sc = comps[c];
    std::sort(comp_tris[c].begin(), comp_tris[c].end());
    sc.triangles = std::move(comp_tris[c]);
    for (Index t : sc.triangles)
      for (Index v : mesh.triangles[t])
        if (vertex_mark[v] != static_cast<Index>(c)) {
          vertex_mark[v] = static_cast<Index>(c);
          sc.vertices.push_back(v);
        }
    std::sort(sc.vertices.begin(), sc.vertices.end());
    sc.min_vertex = sc.vertices.front();
    sc.num_edges = static_cast<Index>(3 * sc.triangles.size() / 2);
    sc.euler = static_cast<int>(sc.vertices.size()) - sc.num_edges +
               static_cast<int>(sc.triangles.size());
    if (sc.euler % 2 != 0 || sc.euler > 2)
      throw Error(ErrorKind::Internal, name + ": internal error: odd Euler characteristic");
    sc.genus = (2 - sc.euler) / 2;
  }
  std::vector<Index> order(comps.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(),
            [&](Index a, Index b) { return comps[a].min_vertex < comps[b].min_vertex; });
  std::vector<Index> new_id(comps.size());
  for (size_t i = 0; i < order.size(); ++i) {
    new_id[order[i]] = static_cast<Index>(i);
    s.components.push_back(std::move(comps[order[i]]));
    s.components.back().id = static_cast<Index>(i);
  }
  for (Index& c : s.component_of_triangle) c = new_id[c];
}

}  // namespace

Index find_edge(const Surface& s, Index a, Index b) {
  if (a > b) std::swap(a, b);
  const Edge key{a, b};
  auto it = std::lower_bound(s.edges.begin(), s.edges.end(), key);
  if (it == s.edges.end() || *it != key) return -1;
  return static_cast<Index>(it - s.edges.begin());
}

Surface validate_surface(TriangleMesh mesh, const std::string& name,
                         const ValidateOptions& options) {
  Surface s;
  const Index nv = static_cast<Index>(mesh.vertices.size());
  if (mesh.triangles.empty()) fail(ErrorKind::Empty, name, "no faces (mesh is empty)");
  for (const Triangle& f : mesh.triangles)
    for (Index v : f)
      if (v < 0 || v >= nv)
        throw Error(ErrorKind::IndexOutOfRange,
                    name + ": face refers to vertex " + std::to_string(v) + " of " +
                        std::to_string(nv));
  // A problem repair_mesh() can fix (all but a non-orientable component and an edge on an
  // odd number of faces) ends in options.repair_hint: `check`'s errors of kind `fixable` do.
  auto repairable = [&](ErrorKind fixable, auto&& check) {
    try {
      return check();
    } catch (const Error& e) {
      if (options.repair_hint.empty() || e.kind() != fixable) throw;
      throw Error(e.kind(), std::string(e.what()) + options.repair_hint);
    }
  };
  repairable(ErrorKind::DegenerateFaces, [&] { check_repeated_vertices(mesh, name); });
  repairable(ErrorKind::DegenerateFaces, [&] { check_duplicate_faces(mesh, name); });
  std::vector<std::vector<Index>> comp_tris;
  {
    const std::vector<mesh_detail::AdjacentPair> adjacent =
        repairable(ErrorKind::Boundary, [&] { return build_edges(mesh, name, s, options.repair_hint); });
    repairable(ErrorKind::NonManifold, [&] { check_fans(mesh, adjacent, name, s); });  // pinched
    comp_tris = orient_components(mesh, adjacent, name, s);
  }
  // Geometry: finite coordinates are the reader's job; here coincident vertices and
  // zero-area faces, which no volume complex can accommodate.
  if (options.check_coincident_vertices)
    repairable(ErrorKind::CoincidentVertices, [&] { check_coincident_vertices(mesh, name); });
  if (options.check_zero_area)
    repairable(ErrorKind::DegenerateFaces, [&] { check_zero_area(mesh, name); });
  number_components(mesh, comp_tris, name, s);
  s.mesh = std::move(mesh);
  return s;
}

}  // namespace htloops
