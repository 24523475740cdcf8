#include "htloops/algorithms/classify.hpp"

#include <bit>
#include <map>
#include <memory>

#include "htloops/core/errors.hpp"
#include "htloops/topology/surface_homology.hpp"
#include "htloops/mesh/component_mesh.hpp"

namespace htloops {
namespace {

// Solves sum_{i in S} basis[i] = v over Z/2; returns S (sorted) or throws if v is not in
// the span (cannot happen for a basis of H1).
std::vector<int> solve(const std::vector<Bits>& basis, Bits v) {
  const int n = static_cast<int>(basis.size());
  const int words = v.empty() ? 0 : static_cast<int>(v.size());
  // Rows: basis vectors, each tagged with the set of original vectors it sums.
  std::vector<Bits> rows = basis;
  std::vector<std::vector<std::uint64_t>> tags(n, std::vector<std::uint64_t>((n + 63) / 64, 0));
  for (int i = 0; i < n; ++i) tags[i][i / 64] |= std::uint64_t{1} << (i % 64);
  auto lead = [&](const Bits& b) {
    for (int w = words; w-- > 0;)
      if (b[w]) return 64 * w + 63 - std::countl_zero(b[w]);
    return -1;
  };
  std::vector<int> pivot_row;  // rows in echelon form
  std::map<int, int> row_of_lead;
  for (int i = 0; i < n; ++i) {
    for (;;) {
      const int l = lead(rows[i]);
      if (l < 0) throw Error(ErrorKind::Internal, "classify: reference loops are dependent");
      auto it = row_of_lead.find(l);
      if (it == row_of_lead.end()) {
        row_of_lead[l] = i;
        break;
      }
      for (int w = 0; w < words; ++w) rows[i][w] ^= rows[it->second][w];
      for (size_t w = 0; w < tags[i].size(); ++w) tags[i][w] ^= tags[it->second][w];
    }
  }
  std::vector<std::uint64_t> used((n + 63) / 64, 0);
  for (;;) {
    const int l = lead(v);
    if (l < 0) break;
    auto it = row_of_lead.find(l);
    if (it == row_of_lead.end()) throw Error(ErrorKind::Internal, "classify: class outside H1");
    for (int w = 0; w < words; ++w) v[w] ^= rows[it->second][w];
    for (size_t w = 0; w < used.size(); ++w) used[w] ^= tags[it->second][w];
  }
  std::vector<int> set;
  for (int i = 0; i < n; ++i)
    if (used[i / 64] >> (i % 64) & 1) set.push_back(i);
  return set;
}

std::vector<Index> local_edges(const ComponentMesh& m, const std::vector<Index>& local_walk,
                               size_t loop_index) {
  std::vector<Index> edges;
  for (size_t i = 0; i < local_walk.size(); ++i) {
    const Index a = local_walk[i], b = local_walk[(i + 1) % local_walk.size()];
    if (a == b && local_walk.size() > 1 && i + 1 == local_walk.size()) continue;  // repeated end
    const Index e = m.find_edge(a, b);
    if (e < 0)
      throw Error(ErrorKind::Malformed,
                  "loop " + std::to_string(loop_index) + ": step " + std::to_string(i) + " (" +
                      std::to_string(m.global_vertex[a]) + " -> " +
                      std::to_string(m.global_vertex[b]) + ") is not a mesh edge");
    edges.push_back(e);
  }
  return edges;
}

}  // namespace

std::vector<LoopClass> classify_loops(const Surface& s, const LoopSet& reference,
                                      const std::vector<std::vector<Index>>& loops) {
  const Index nv = static_cast<Index>(s.mesh.vertices.size());
  std::vector<Index> component_of_vertex(nv, -1);
  for (const SurfaceComponent& c : s.components)
    for (Index v : c.vertices) component_of_vertex[v] = c.id;

  // Per component (lazily): mesh, homology, and the reference loops' coordinates.
  struct Context {
    ComponentMesh mesh;
    SurfaceHomology homology;
    std::vector<Index> local;  // global -> local vertex id
    std::vector<Bits> basis;   // handles then tunnels
    int handles = 0;
  };
  std::map<Index, std::unique_ptr<Context>> contexts;
  auto context = [&](Index c) -> Context& {
    auto& slot = contexts[c];
    if (!slot) {
      ComponentMesh mesh = extract_component(s, c);
      SurfaceHomology homology(mesh);
      slot.reset(new Context{std::move(mesh), std::move(homology), {}, {}, 0});
      slot->local.assign(nv, -1);
      for (size_t i = 0; i < slot->mesh.global_vertex.size(); ++i)
        slot->local[slot->mesh.global_vertex[i]] = static_cast<Index>(i);
      for (LoopKind kind : {LoopKind::Handle, LoopKind::Tunnel})
        for (const ComponentLoops& cl : reference.components)
          if (cl.component == c)
            for (const Loop& l : cl.loops)
              if (l.kind == kind) {
                std::vector<Index> walk;
                for (Index v : l.vertices) walk.push_back(slot->local[v]);
                slot->basis.push_back(slot->homology.coordinates(local_edges(slot->mesh, walk, 0)));
                if (kind == LoopKind::Handle) ++slot->handles;
              }
    }
    return *slot;
  };

  std::vector<LoopClass> out;
  for (size_t i = 0; i < loops.size(); ++i) {
    const std::vector<Index>& walk = loops[i];
    if (walk.empty()) throw Error(ErrorKind::Malformed, "loop " + std::to_string(i) + " is empty");
    for (Index v : walk)
      if (v < 0 || v >= nv || component_of_vertex[v] < 0)
        throw Error(ErrorKind::Malformed, "loop " + std::to_string(i) + ": vertex " +
                                              std::to_string(v) + " is not a vertex of the surface");
    LoopClass lc;
    lc.component = component_of_vertex[walk[0]];
    for (Index v : walk)
      if (component_of_vertex[v] != lc.component)
        throw Error(ErrorKind::Malformed, "loop " + std::to_string(i) +
                                              " visits two components (vertices " +
                                              std::to_string(walk[0]) + " and " +
                                              std::to_string(v) + ")");
    Context& ctx = context(lc.component);
    std::vector<Index> local;
    for (Index v : walk) local.push_back(ctx.local[v]);
    const Bits c = ctx.homology.coordinates(local_edges(ctx.mesh, local, i));
    const std::vector<int> parts = ctx.basis.empty() ? std::vector<int>{} : solve(ctx.basis, c);
    for (int p : parts) (p < ctx.handles ? lc.handle_part : lc.tunnel_part).push_back(p < ctx.handles ? p : p - ctx.handles);
    lc.trivial = parts.empty();
    lc.kind = lc.trivial                ? LoopClassKind::Neither
              : lc.tunnel_part.empty() ? LoopClassKind::Handle
              : lc.handle_part.empty() ? LoopClassKind::Tunnel
                                       : LoopClassKind::Neither;
    out.push_back(std::move(lc));
  }
  return out;
}

}  // namespace htloops
