#include "htloops/algorithms/simplify_tets.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "htloops/core/errors.hpp"
#include "htloops/core/predicates.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/util/union_find.hpp"

namespace htloops {

namespace {

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// A face between an inside tet and the rest (the new surface), and the inside tet's fourth
// vertex, which lies behind it.
struct BoundaryFace {
  std::array<Index, 3> corners;
  Index apex;
};

std::vector<BoundaryFace> boundary_faces(const VolumeComplex& k) {
  std::vector<BoundaryFace> out;
  for (size_t t = 0; t < k.tets.size(); ++t) {
    if (k.inside[t] != 1) continue;
    for (int i = 0; i < 4; ++i) {
      const Index u = k.neighbors[t][i];
      if (u >= 0 && k.inside[u] == 1) continue;
      out.push_back({{k.tets[t][(i + 1) % 4], k.tets[t][(i + 2) % 4], k.tets[t][(i + 3) % 4]}, k.tets[t][i]});
    }
  }
  return out;
}

// How many pieces the edges of a vertex's link form (one cycle where the surface is
// regular there).
Index link_pieces(const std::vector<std::pair<Index, Index>>& edges) {
  std::vector<Index> ids;
  for (const auto& [x, y] : edges) ids.insert(ids.end(), {x, y});
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  auto local = [&](Index x) {
    return static_cast<Index>(std::lower_bound(ids.begin(), ids.end(), x) - ids.begin());
  };
  UnionFind sets(static_cast<Index>(ids.size()));
  Index pieces = static_cast<Index>(ids.size());
  for (const auto& [x, y] : edges) pieces -= sets.unite(local(x), local(y)) ? 1 : 0;
  return pieces;
}

constexpr int kRegularizeRounds = 64;

// Moving a feature's tets can leave the new surface singular: an edge with four or more
// faces around it (the sides alternate more than twice around the edge), or a vertex where
// two fans of faces meet (two cones touching). Each such place is made regular by moving the
// tets of the `from` side around it as well, so the moved region only grows; after a few
// rounds the caller's checks (manifold, one genus less, embedded) decide. Returns how many
// tets moved.
Index regularize(VolumeComplex& k, std::int8_t from) {
  // The tets that may still move, by edge and by vertex: made when a singular place is first
  // found (most removals have none, and a large complex has millions of edges).
  std::unordered_map<std::uint64_t, std::vector<Index>> tets_at_edge;
  std::vector<std::vector<Index>> tets_at_vertex;
  auto index_tets = [&] {
    if (!tets_at_vertex.empty()) return;
    tets_at_vertex.resize(k.points.size());
    for (size_t t = 0; t < k.tets.size(); ++t) {
      if (k.inside[t] != from) continue;
      const Tet& q = k.tets[t];
      for (int a = 0; a < 4; ++a) {
        tets_at_vertex[q[a]].push_back(static_cast<Index>(t));
        for (int b = a + 1; b < 4; ++b) tets_at_edge[edge_key(q[a], q[b])].push_back(static_cast<Index>(t));
      }
    }
  };
  Index moved = 0;
  for (int round = 0; round < kRegularizeRounds; ++round) {
    const std::vector<BoundaryFace> faces = boundary_faces(k);
    std::unordered_map<std::uint64_t, int> faces_at_edge;
    // Per vertex the edges of its link (the opposite edge of each face at it): one cycle
    // where the surface is regular, several where fans meet.
    std::unordered_map<Index, std::vector<std::pair<Index, Index>>> link;
    for (const auto& [f, unused] : faces)
      for (int i = 0; i < 3; ++i) {
        ++faces_at_edge[edge_key(f[i], f[(i + 1) % 3])];
        link[f[i]].push_back({f[(i + 1) % 3], f[(i + 2) % 3]});
      }
    std::vector<Index> to_move;
    for (const auto& [e, count] : faces_at_edge)
      if (count > 2) {
        index_tets();
        if (const auto it = tets_at_edge.find(e); it != tets_at_edge.end())
          for (const Index t : it->second)
            if (k.inside[t] == from) to_move.push_back(t);
      }
    for (const auto& [v, edges] : link) {
      if (link_pieces(edges) > 1) {
        index_tets();
        for (const Index t : tets_at_vertex[static_cast<size_t>(v)])
          if (k.inside[t] == from) to_move.push_back(t);
      }
    }
    if (to_move.empty()) break;
    for (const Index t : to_move)
      if (k.inside[t] == from) {
        k.inside[t] = static_cast<std::int8_t>(1 - from);
        ++moved;
      }
  }
  return moved;
}

}  // namespace

std::optional<TetRemoval> remove_feature_by_tets(const Surface& surface, Index component,
                                                    const Feature& feature,
                                                    const ComplexOptions& volume,
                                                    const std::string& name,
                                                    std::string& reason) {
  const ComponentMesh mesh = extract_component(surface, component);
  VolumeComplex complex =
      build_complex_tetgen(mesh.points, mesh.triangles, name, volume, &mesh.global_vertex);
  const Index n = complex.num_surface_vertices;

  // Local ids of the feature's vertices.
  std::vector<char> on_feature(complex.points.size(), 0);
  std::vector<Index> local_of(surface.mesh.vertices.size(), -1);
  for (Index v = 0; v < n; ++v) local_of[mesh.global_vertex[v]] = v;
  for (const Index f : feature.faces)
    for (const Index g : surface.mesh.triangles[f])
      if (local_of[g] >= 0) on_feature[local_of[g]] = 1;

  const std::int8_t from = feature.kind == LoopKind::Handle ? 1 : 0;
  TetRemoval result;
  for (size_t t = 0; t < complex.tets.size(); ++t) {
    if (complex.inside[t] != from) continue;
    bool all = true;
    for (const Index v : complex.tets[t]) all = all && v < n && on_feature[v];
    if (!all) continue;
    complex.inside[t] = static_cast<std::int8_t>(1 - from);
    ++result.tets_moved;
  }
  if (result.tets_moved == 0) {
    reason = "no tetrahedron has its four vertices on the feature";
    return std::nullopt;
  }
  result.tets_moved += regularize(complex, from);

  // The new surface: faces of inside tets whose neighbour is outside, turned so that the
  // inside tet's fourth vertex lies behind them (exact orientation).
  std::vector<Index> global_of(complex.points.size(), -1);
  for (Index v = 0; v < n; ++v) global_of[v] = mesh.global_vertex[v];
  TriangleMesh out;
  out.vertices = surface.mesh.vertices;
  out.format = surface.mesh.format;
  for (size_t t = 0; t < surface.mesh.triangles.size(); ++t)
    if (surface.component_of_triangle[t] != surface.components[component].id)
      out.triangles.push_back(surface.mesh.triangles[t]);
  auto global = [&](Index v) {
    if (global_of[v] < 0) {  // a Steiner point becomes a surface vertex
      global_of[v] = static_cast<Index>(out.vertices.size());
      out.vertices.push_back(complex.points[v]);
      ++result.vertices_added;
    }
    return global_of[v];
  };
  for (auto [f, apex] : boundary_faces(complex)) {
    // orient3d(a, b, c, d) > 0 when d lies below the plane of (a, b, c) seen with a, b, c
    // counterclockwise (Shewchuk); the apex must lie behind an outward face.
    if (orient3d_exact(complex.points[f[0]], complex.points[f[1]], complex.points[f[2]],
                       complex.points[apex]) < 0)
      std::swap(f[1], f[2]);
    out.triangles.push_back({global(f[0]), global(f[1]), global(f[2])});
  }
  // New faces and their area: those that are not faces of the input.
  {
    std::vector<std::array<Index, 3>> input;
    for (const Triangle& t : surface.mesh.triangles) {
      std::array<Index, 3> k = t;
      std::sort(k.begin(), k.end());
      input.push_back(k);
    }
    std::sort(input.begin(), input.end());
    for (const Triangle& t : out.triangles) {
      std::array<Index, 3> k = t;
      std::sort(k.begin(), k.end());
      if (std::binary_search(input.begin(), input.end(), k)) continue;
      ++result.faces_added;
      result.new_area += triangle_area(out.vertices[t[0]], out.vertices[t[1]], out.vertices[t[2]]);
    }
  }
  out.source_face.resize(out.triangles.size());
  for (size_t t = 0; t < out.triangles.size(); ++t) out.source_face[t] = static_cast<Index>(t);
  out.source_line.assign(out.triangles.size(), 0);
  result.mesh = std::move(out);
  return result;
}

}  // namespace htloops
