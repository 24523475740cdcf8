#include "htloops/algorithms/classify.hpp"

#include <map>
#include <memory>

#include "htloops/core/errors.hpp"
#include "htloops/topology/surface_homology.hpp"
#include "htloops/topology/z2.hpp"
#include "htloops/mesh/component_mesh.hpp"

namespace htloops {
namespace {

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
    // The reference loops' classes, handles then tunnels, each row carrying e_i (the set of
    // reference loops it sums), so that reducing a class gives its parts.
    Z2Echelon basis{0, 1};
    int handles = 0;
  };
  std::map<Index, std::unique_ptr<Context>> contexts;
  auto context = [&](Index c) -> Context& {
    auto& slot = contexts[c];
    if (!slot) {
      ComponentMesh mesh = extract_component(s, c);
      SurfaceHomology homology(mesh);
      slot.reset(new Context{std::move(mesh), std::move(homology), {}, Z2Echelon(0, 1), 0});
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
                const std::int32_t i = slot->basis.size();
                if (!slot->basis.add(slot->homology.sparse_coordinates(local_edges(slot->mesh, walk, 0)),
                                     {Z2Vec{i}}))
                  throw Error(ErrorKind::Internal, "classify: reference loops are dependent");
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
    Z2Vec c = ctx.homology.sparse_coordinates(local_edges(ctx.mesh, local, i));
    std::vector<Z2Vec> images;
    if (!ctx.basis.reduce(c, &images)) throw Error(ErrorKind::Internal, "classify: class outside H1");
    const Z2Vec& parts = images[0];  // sum of these reference loops = the loop's class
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
