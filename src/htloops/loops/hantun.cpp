#include "htloops/loops/hantun.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <chrono>
#include <cmath>
#include <thread>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/loops/geodesic_size.hpp"
#include "htloops/loops/shorten.hpp"
#include "htloops/loops/surface_graph.hpp"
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
  VolumeOptions volume_options = options.volume;
  volume_options.parallel_runs = std::max(volume_options.parallel_runs, std::min(options.threads, 2));
  VolumeComplex k =
      options.volume_builder
          ? options.volume_builder(mesh, cname)
          : build_volume_tetgen(mesh.points, mesh.triangles, cname, volume_options, &mesh.global_vertex);
  out.seconds["volume"] = since(t0);
  if (k.delaunay_seconds > 0) out.seconds["volume-delaunay-test"] = k.delaunay_seconds;
  out.volume_method = k.method;
  out.volume_attempts = k.attempts;
  out.notes = k.notes;
  out.delaunay_fallback = k.delaunay_fallback;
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
  SurfaceReduction full_reduction;
  if (!options.first_surface_loop) {
    const auto ts = Clock::now();
    full_reduction = reduce_surface(mesh);
    out.seconds["surface-reduction"] = since(ts);
  }
  auto run_side = [&](Side side, const std::vector<double>* sizes) {
    const auto ts = Clock::now();
    SidePairingOptions po;
    po.edge_size = sizes;
    if (!options.first_surface_loop) po.full_reduction = &full_reduction;
    sides[side] = pair_side(skeleton, k, homology, mesh.num_edges(), side, sc.genus, po);
    side_seconds[side] += since(ts);
  };
  auto run_both = [&](bool inside, bool outside, const std::vector<double>* sizes) {
    if (options.threads > 1 && inside && outside) {
      std::exception_ptr error;
      std::thread worker([&] {
        try {
          run_side(kOutside, sizes);
        } catch (...) {
          error = std::current_exception();
        }
      });
      try {
        run_side(kInside, sizes);
      } catch (...) {
        worker.join();
        throw;
      }
      worker.join();
      if (error) std::rethrow_exception(error);
    } else {
      if (inside) run_side(kInside, sizes);
      if (outside) run_side(kOutside, sizes);
    }
  };
  if (!options.geodesic_order) {
    run_both(true, true, nullptr);
  } else {
    // Sizes up to a radius; a side whose g-th class died at a finite size saw only exact
    // sizes (everything beyond the radius sorts after), else the radius doubles.
    const double diagonal = bounding_box(mesh.points).diagonal();
    double mean_edge = 0;
    for (Index e = 0; e < mesh.num_edges(); ++e) mean_edge += mesh.edge_length(e);
    mean_edge /= std::max<Index>(1, mesh.num_edges());
    // Start small where the mesh is fine (the first round answers the many short pairs).
    double radius = std::min(options.initial_radius * diagonal, 8 * mean_edge);
    const double max_radius = std::max(radius, options.max_radius * diagonal);
    // Work budget in settled vertices: deterministic (counts, not seconds).
    const double budget = options.geodesic_budget * mesh.num_vertices();
    std::int64_t spent = 0, last_cost = 0;
    bool need[2] = {true, true};
    double geodesic_seconds = 0;
    GeodesicSizer sizer(mesh, k, skeleton, options.threads);
    for (int round = 0; need[kInside] || need[kOutside]; ++round) {
      const auto tg = Clock::now();
      // A round costs about 4x the last (balls grow with the radius squared): if that
      // would pass the budget, finish with the sizes known so far.
      const bool over_budget = round > 0 && static_cast<double>(spent + 4 * last_cost) > budget;
      if (over_budget) radius /= 2;
      std::vector<char> want(skeleton.edges.size(), 0);
      for (size_t e = 0; e < skeleton.edges.size(); ++e) {
        const auto side = skeleton.edge_side[e];
        want[e] = side != kSurface && need[side];
      }
      GeodesicSizeStats gs;
      std::vector<double> sizes = sizer.sizes(want, radius, &gs);
      spent += gs.settled;
      last_cost = gs.settled;
      const bool last = over_budget || radius >= max_radius || gs.beyond_radius == 0;
      if (last) {
        // Beyond the largest radius: after every exact size, by their lower bounds.
        for (size_t e = 0; e < sizes.size(); ++e)
          if (!std::isfinite(sizes[e])) sizes[e] = radius + sizer.lower_bound(static_cast<Index>(e));
      }
      geodesic_seconds += since(tg);
      say("geodesic sizes up to " + std::to_string(radius) + ": " + std::to_string(gs.searched) +
          " of " + std::to_string(gs.queries) + " vertex pairs searched from " +
          std::to_string(gs.sources) + " sources, " + std::to_string(gs.beyond_radius) +
          " beyond, " + std::to_string(gs.settled) + " vertices settled, " +
          std::to_string(since(tg)) + " s" + (over_budget ? " (work budget reached)" : ""));
      run_both(need[kInside], need[kOutside], &sizes);
      out.geodesic_rounds = round + 1;
      out.geodesic_radius = radius;
      for (Side side : {kInside, kOutside})
        if (need[side] && (last || sides[side].loops.back().death <= radius)) need[side] = false;
      radius *= 2;
    }
    out.seconds["geodesic"] = geodesic_seconds;
  }
  out.seconds["pair-inside"] = side_seconds[kInside];
  out.seconds["pair-outside"] = side_seconds[kOutside];
  out.inside_reduced = sides[kInside].reduced_triangles;
  out.outside_reduced = sides[kOutside].reduced_triangles;

  t0 = Clock::now();
  std::vector<std::pair<LoopKind, const KilledLoop*>> killed;
  for (Side side : {kInside, kOutside})
    for (const KilledLoop& kl : sides[side].loops)
      killed.push_back({side == kInside ? LoopKind::Handle : LoopKind::Tunnel, &kl});
  std::vector<Loop> loops(killed.size());
  const SurfaceGraph graph(mesh);
  const std::vector<std::uint64_t> fingerprints =
      options.shorten ? homology.edge_fingerprints() : std::vector<std::uint64_t>{};
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    try {
      LoopShortener shortener(mesh, graph, homology, fingerprints);
      for (size_t i; (i = next.fetch_add(1)) < killed.size();) {
        Loop& loop = loops[i];
        loop.kind = killed[i].first;
        loop.component = c;
        loop.death = killed[i].second->death;
        std::vector<Index> walk = cycle_to_walk(mesh, homology, killed[i].second->surface_edges);
        loop.unshortened_length = walk_length(mesh, walk);
        if (options.shorten) walk = shortener.shorten(std::move(walk));
        loop.length = walk_length(mesh, walk);
        loop.vertices.reserve(walk.size());
        for (Index v : walk) loop.vertices.push_back(mesh.global_vertex[v]);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      error = std::current_exception();
    }
  };
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < options.threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  out.loops = std::move(loops);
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
