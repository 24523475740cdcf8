#include "htloops/loops/hantun.hpp"

#include <chrono>
#include <thread>

#include "htloops/core/errors.hpp"
#include "htloops/loops/surface_homology.hpp"
#include "htloops/loops/walk.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/persistence/side_pairing.hpp"
#include "htloops/volume/skeleton.hpp"

namespace htloops {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

ComponentLoops run_component(const Surface& surface, Index c, const std::string& name,
                             const HantunOptions& options) {
  const SurfaceComponent& sc = surface.components[c];
  ComponentLoops out;
  out.component = c;
  out.genus = sc.genus;
  out.vertices = static_cast<Index>(sc.vertices.size());
  out.edges = sc.num_edges;
  out.triangles = static_cast<Index>(sc.triangles.size());
  if (sc.genus == 0) return out;
  const std::string cname = name + " (component " + std::to_string(c) + ")";
  auto say = [&](const std::string& s) {
    if (options.progress) options.progress(cname + ": " + s);
  };

  auto t0 = Clock::now();
  const ComponentMesh mesh = extract_component(surface, c);
  const SurfaceHomology homology(mesh);
  out.seconds["surface"] = since(t0);

  t0 = Clock::now();
  say("tetrahedralizing (" + std::to_string(mesh.triangles.size()) + " triangles)");
  VolumeComplex k =
      build_volume_tetgen(mesh.points, mesh.triangles, cname, options.volume, &mesh.global_vertex);
  out.seconds["volume"] = since(t0);
  out.volume_method = k.method;
  out.volume_attempts = k.attempts;
  out.notes = k.notes;
  out.volume_points = static_cast<Index>(k.points.size());
  out.volume_tets = static_cast<Index>(k.tets.size());
  out.steiner_points = out.volume_points - mesh.num_vertices() - 8;
  for (auto s : k.inside) (s ? out.inside_tets : out.outside_tets)++;

  t0 = Clock::now();
  const Skeleton skeleton = build_skeleton(k, mesh);
  out.inside_triangles = static_cast<Index>(skeleton.triangles[kInside].size());
  out.outside_triangles = static_cast<Index>(skeleton.triangles[kOutside].size());
  out.seconds["skeleton"] = since(t0);

  say("pairing (genus " + std::to_string(sc.genus) + ")");
  SidePairingResult sides[2];
  double side_seconds[2] = {0, 0};
  auto run_side = [&](Side side) {
    const auto ts = Clock::now();
    sides[side] = pair_side(skeleton, k, homology, mesh.num_edges(), side, sc.genus);
    side_seconds[side] = since(ts);
  };
  if (options.threads > 1) {
    std::exception_ptr error;
    std::thread worker([&] {
      try {
        run_side(kOutside);
      } catch (...) {
        error = std::current_exception();
      }
    });
    try {
      run_side(kInside);
    } catch (...) {
      worker.join();
      throw;
    }
    worker.join();
    if (error) std::rethrow_exception(error);
  } else {
    run_side(kInside);
    run_side(kOutside);
  }
  out.seconds["pair-inside"] = side_seconds[kInside];
  out.seconds["pair-outside"] = side_seconds[kOutside];
  out.inside_reduced = sides[kInside].reduced_triangles;
  out.outside_reduced = sides[kOutside].reduced_triangles;

  t0 = Clock::now();
  for (Side side : {kInside, kOutside})
    for (const KilledLoop& kl : sides[side].loops) {
      Loop loop;
      loop.kind = side == kInside ? LoopKind::Handle : LoopKind::Tunnel;
      loop.component = c;
      loop.death = kl.death;
      const std::vector<Index> walk = cycle_to_walk(mesh, homology, kl.surface_edges);
      loop.length = walk_length(mesh, walk);
      loop.vertices.reserve(walk.size());
      for (Index v : walk) loop.vertices.push_back(mesh.global_vertex[v]);
      out.loops.push_back(std::move(loop));
    }
  out.seconds["walks"] = since(t0);
  return out;
}

}  // namespace

std::vector<Loop> LoopSet::all_loops() const {
  std::vector<Loop> all;
  for (const ComponentLoops& c : components) all.insert(all.end(), c.loops.begin(), c.loops.end());
  return all;
}

LoopSet compute_loops_hantun(const Surface& surface, const std::string& name,
                             const HantunOptions& options) {
  LoopSet set;
  for (Index c = 0; c < static_cast<Index>(surface.components.size()); ++c)
    set.components.push_back(run_component(surface, c, name, options));
  return set;
}

}  // namespace htloops
