#include "htloops/hantun/hantun.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/hantun/geodesic_size.hpp"
#include "htloops/topology/shorten.hpp"
#include "htloops/topology/surface_graph.hpp"
#include "htloops/topology/surface_homology.hpp"
#include "htloops/topology/walk.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/mesh/enclosed_volume.hpp"
#include "htloops/persistence/side_pairing.hpp"
#include "htloops/util/parallel_for.hpp"
#include "htloops/util/side_by_side.hpp"
#include "htloops/complex/skeleton.hpp"
#include "htloops/util/timer.hpp"

namespace htloops {
namespace {

// Progress messages, "NAME (component C): what", when the caller asked for them.
struct Progress {
  const HantunOptions& options;
  std::string cname;
  void operator()(const std::string& s) const {
    if (options.progress) options.progress(cname + ": " + s);
  }
};

// The surface's distance fields (landmark bounds for geodesic sizes). They need no volume
// complex: with a second thread they are computed while the complex is built (TetGen runs
// in a child process and one core); without one, when first asked for.
class DistanceFields {
 public:
  DistanceFields(const ComponentMesh& mesh, bool in_background) : mesh_(mesh) {
    // At nice 5: TetGen's thread is the critical path, and at a million faces its child
    // also pre-faults its heap on a second thread (tetgen_volume.cpp); with three threads
    // on two cores at equal priority TetGen shared its core. The fields have time to
    // spare (7-9 s against TetGen's 16-18 s at 1M faces), and the results are the same.
    if (in_background)
      worker_ = std::thread([this] {
        ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 5);
        build();
      });
  }
  DistanceFields(const DistanceFields&) = delete;
  DistanceFields& operator=(const DistanceFields&) = delete;
  ~DistanceFields() {
    if (worker_.joinable()) worker_.join();
  }

  // The fields, once built (waiting for the thread, timed as "landmarks-wait"); their own
  // time goes to "landmarks".
  const SurfaceDistances* get(ComponentLoops& out) {
    if (worker_.joinable()) {
      const auto tw = Clock::now();
      worker_.join();
      out.seconds["landmarks-wait"] = seconds_since(tw);
    } else {
      build();
    }
    out.seconds["landmarks"] = seconds_;
    return distances_.get();
  }

 private:
  void build() {
    const auto td = Clock::now();
    distances_ = std::make_unique<SurfaceDistances>(mesh_);
    seconds_ = seconds_since(td);
  }

  const ComponentMesh& mesh_;
  std::unique_ptr<SurfaceDistances> distances_;
  double seconds_ = 0;
  std::thread worker_;
};

// The component's volume complex (the caller's builder, or TetGen), its size and telemetry
// recorded in `out`.
VolumeComplex build_volume(const ComponentMesh& mesh, const std::string& cname,
                           const HantunOptions& options, const Progress& say, ComponentLoops& out) {
  const auto t0 = Clock::now();
  say("tetrahedralizing (" + std::to_string(mesh.triangles.size()) + " triangles)");
  const ComplexOptions volume_options = with_threads(options.volume, options.threads);
  VolumeComplex k =
      options.volume_builder
          ? options.volume_builder(mesh, cname)
          : build_complex_tetgen(mesh.points, mesh.triangles, cname, volume_options, &mesh.global_vertex);
  out.seconds["volume"] = seconds_since(t0);
  if (k.delaunay_seconds > 0) out.seconds["volume-delaunay-test"] = k.delaunay_seconds;
  if (k.tetgen_seconds > 0) out.seconds["volume-tetgen"] = k.tetgen_seconds;
  out.volume_method = k.method;
  out.volume_attempts = k.attempts;
  out.volume_prefaulted_mb = static_cast<double>(k.prefaulted_bytes) / (1 << 20);
  out.notes = k.notes;
  out.delaunay_fallback = k.delaunay_fallback;
  out.volume_points = static_cast<Index>(k.points.size());
  out.volume_tets = static_cast<Index>(k.tets.size());
  out.steiner_points = out.volume_points - mesh.num_vertices() - 8;
  for (auto s : k.inside) (s ? out.inside_tets : out.outside_tets)++;
  return k;
}

// The persistence pairing of the inside and the outside of one component, each side timed;
// with two threads both sides at once.
struct SidePairing {
  const Skeleton& skeleton;
  const VolumeComplex& k;
  const SurfaceHomology& homology;
  const ComponentMesh& mesh;
  int genus;
  const SurfaceReduction* full_reduction;  // Refinement 1 off: the surface's full reduction
  int threads;
  SidePairingResult sides[2] = {};
  double seconds[2] = {0, 0};

  void run_side(Side side, const std::vector<double>* sizes) {
    const auto ts = Clock::now();
    SidePairingOptions po;
    po.edge_size = sizes;
    if (full_reduction) po.full_reduction = full_reduction;
    sides[side] = pair_side(skeleton, k, homology, mesh.num_edges(), side, genus, po);
    seconds[side] += seconds_since(ts);
  }
  void run_both(bool inside, bool outside, const std::vector<double>* sizes) {
    if (threads > 1 && inside && outside) {
      run_side_by_side([&] { run_side(kInside, sizes); }, [&] { run_side(kOutside, sizes); });
    } else {
      if (inside) run_side(kInside, sizes);
      if (outside) run_side(kOutside, sizes);
    }
  }
};

// The state of Refinement 2's rounds: sizes up to a radius, exact; the others after all of
// them, in the order of their lower bounds. A side whose g-th class died at a size within
// the radius saw only exact sizes, so it is done. Otherwise its death, read on the lower
// bounds, predicts the radius it needs: the next round goes there at once (at least
// doubling), so the pairing runs two or three times rather than once per doubling.
struct GeodesicRounds {
  const Skeleton& skeleton;
  GeodesicSizer& sizer;
  const Progress& say;
  double budget;  // work in settled vertices: deterministic (counts, not seconds)
  double max_radius;
  std::int64_t spent = 0, first_step = 0;
  double searched = 0;  // sizes are exact up to here
  bool need[2] = {true, true}, over_budget = false;
  // Each side has its own target radius: the handles' classes often die far earlier than
  // the tunnels' (the chain of tori at 1M faces: 0.85 and 2.6), and the inside's long pairs
  // past its death need no search.
  double target[2] = {0, 0}, reached[2] = {0, 0};  // target: the first radius, set by the caller

  // The edges of the sides in `mask` (bit kInside, bit kOutside).
  std::vector<char> edges_of_sides(int mask) const {
    std::vector<char> want(skeleton.edges.size(), 0);
    for (size_t e = 0; e < skeleton.edges.size(); ++e) {
      const auto side = skeleton.edge_side[e];
      want[e] = side != kSurface && ((mask >> side) & 1);
    }
    return want;
  }

  // What one doubling step did: vertices settled, whether a search call completed, and
  // the pairs found beyond its radius.
  struct Step {
    std::int64_t settled = 0;
    bool ran = false;
    Index beyond = 0;
  };

  // One search call of a step: the sizes of the sides in `mask` up to radius rs. Returns
  // false when the step is to stop here (over the budget).
  bool search_call(double rs, int mask, GeodesicSizeStats& gs, Step& step) {
    const std::vector<char> want = edges_of_sides(mask);
    // A later step runs only if it fits the budget, as predicted by a sample: the
    // pairs of every k-th source vertex (GeodesicSizer::sample_stride), whose settled
    // vertices per source stand for the others'. The sample's sizes are kept either
    // way (exact, or known to be beyond this radius).
    auto fits = [&](const GeodesicSizeStats& sample, Index sources) {
      if (sample.sources == sources) return true;  // the sample was the whole step
      const double rest = static_cast<double>(sample.settled) *
                          static_cast<double>(sources - sample.sources) /
                          static_cast<double>(std::max<Index>(1, sample.sources));
      return static_cast<double>(spent + step.settled + sample.settled - first_step) + rest <=
             budget;
    };
    const bool complete =
        sizer.search(want, rs, &gs, searched > 0 ? GeodesicSizer::SampleCheck(fits)
                                                 : GeodesicSizer::SampleCheck());
    step.settled += gs.settled;
    if (!complete) {
      over_budget = true;
      return false;
    }
    step.ran = true;
    step.beyond += gs.beyond_radius;
    for (Side side : {kInside, kOutside})
      if ((mask >> side) & 1) reached[side] = gs.beyond_radius == 0 ? kInfinity : rs;
    say("geodesic sizes up to " + std::to_string(rs) + " (" +
        (mask == 3 ? "both sides" : mask == 1 << kInside ? "inside" : "outside") +
        "): " + std::to_string(gs.searched) + " of " + std::to_string(gs.queries) +
        " vertex pairs searched from " + std::to_string(gs.sources) + " sources, " +
        std::to_string(gs.beyond_radius) + " beyond, " + std::to_string(gs.settled) +
        " vertices settled");
    // A step that went past the budget (too small to sample, or its sample was
    // low) is the last one.
    if (searched > 0 && static_cast<double>(spent + step.settled - first_step) > budget) {
      over_budget = true;
      return false;
    }
    return true;
  }

  // Up to each side's target by doubling from the radius searched so far: each step
  // settles the pairs it can with balls no larger than needed (one jump would search
  // every pair beyond the last radius with balls of the new one). If a step's work,
  // predicted from a sample of it, would pass the budget, stop there. Returns whether a
  // step ran in this round.
  bool search_round() {
    double round_radius = 0;
    for (Side side : {kInside, kOutside})
      if (need[side]) round_radius = std::max(round_radius, target[side]);
    GeodesicSizeStats gs;
    bool searched_this_round = false;
    for (double r = searched > 0 ? std::min(round_radius, 2 * searched) : round_radius;;
         r = std::min(round_radius, 2 * r)) {
      // One search call per distinct radius: a side stops at its target.
      std::vector<std::pair<double, int>> calls;  // (radius, side mask)
      for (Side side : {kInside, kOutside}) {
        if (!need[side] || reached[side] >= target[side]) continue;
        const double rs = std::min(r, target[side]);
        if (!calls.empty() && calls.back().first == rs)
          calls.back().second |= 1 << side;
        else
          calls.push_back({rs, 1 << side});
      }
      if (calls.empty()) break;
      // Smaller radius first, each call within the budget on its own: a side that is
      // nearly done (the inside, with few long pairs left) goes on when the other side's
      // next step would pass the budget.
      std::sort(calls.begin(), calls.end());
      Step step;
      for (const auto& [rs, mask] : calls)
        if (!search_call(rs, mask, gs, step)) break;
      if (!step.ran) break;
      spent += step.settled;
      if (searched == 0) first_step = step.settled;
      searched = r;
      searched_this_round = true;
      if (over_budget || r >= round_radius || step.beyond == 0) break;
    }
    return searched_this_round;
  }

  // The sizes of both sides as searched up to their side's radius; past it, edges
  // enter after all of those, in the order of their best lower bound (exact for the
  // pairs a sample searched further).
  std::vector<double> filtration() const {
    std::vector<double> sizes = sizer.known_sizes(
        edges_of_sides((need[kInside] ? 1 << kInside : 0) | (need[kOutside] ? 1 << kOutside : 0)));
    for (size_t e = 0; e < sizes.size(); ++e)
      if (skeleton.edge_side[e] != kSurface && !(sizes[e] <= reached[skeleton.edge_side[e]]))
        sizes[e] = reached[skeleton.edge_side[e]] + sizer.lower_bound(static_cast<Index>(e));
    return sizes;
  }

  // After a pairing: a side whose last class died within its exact radius is done; the
  // others get a new target. Returns whether another round is worth running.
  bool retarget(const SidePairingResult (&sides)[2]) {
    bool more = false;
    for (Side side : {kInside, kOutside}) {
      if (!need[side]) continue;
      const double death = sides[side].loops.back().death;
      if (death <= reached[side]) {
        need[side] = false;
      } else if (reached[side] < max_radius) {
        // Past the radius, edges enter by lower bound, so the death read there is about
        // (not at most) the true one: aim a quarter beyond it.
        target[side] = std::min(max_radius, std::max(2 * reached[side], 1.25 * death));
        more = true;
      }
    }
    return more;
  }
};

// Refinement 2: pairs both sides with the skeleton's edges in order of geodesic size, in
// rounds of growing radius (GeodesicRounds).
void pair_by_geodesic_size(const ComponentMesh& mesh, const VolumeComplex& k,
                           const Skeleton& skeleton, const HantunOptions& options,
                           DistanceFields& distances, const Progress& say, SidePairing& pairing,
                           ComponentLoops& out) {
  const double diagonal = bounding_box(mesh.points).diagonal();
  double mean_edge = 0;
  for (Index e = 0; e < mesh.num_edges(); ++e) mean_edge += mesh.edge_length(e);
  mean_edge /= std::max<Index>(1, mesh.num_edges());
  // Start small where the mesh is fine (the first round answers the many short pairs).
  const double radius = std::min(options.initial_radius * diagonal, 8 * mean_edge);
  double geodesic_seconds = 0;
  const SurfaceDistances* fields = distances.get(out);
  const auto tz = Clock::now();
  GeodesicSizer sizer(mesh, k, skeleton, options.threads, fields);
  geodesic_seconds += seconds_since(tz);
  GeodesicRounds g{skeleton, sizer, say, options.geodesic_budget * mesh.num_vertices(),
                   std::max(radius, options.max_radius * diagonal)};
  g.target[kInside] = g.target[kOutside] = radius;
  for (int round = 0;; ++round) {
    const auto tg = Clock::now();
    const bool searched_this_round = g.search_round();
    if (g.over_budget && !searched_this_round) break;  // the last round's pairing stands
    if (g.over_budget) {
      auto upto = [&](Side side) {
        return std::isfinite(g.reached[side]) ? "up to " + std::to_string(g.reached[side]) : "all";
      };
      say("geodesic work budget reached: sizes exact " + upto(kInside) + " inside, " +
          upto(kOutside) + " outside");
    }
    const std::vector<double> sizes = g.filtration();
    geodesic_seconds += seconds_since(tg);
    pairing.run_both(g.need[kInside], g.need[kOutside], &sizes);
    out.geodesic_rounds = round + 1;
    for (Side side : {kInside, kOutside})
      if (std::isfinite(g.reached[side]))
        out.geodesic_radius = std::max(out.geodesic_radius, g.reached[side]);
    const bool more = g.retarget(pairing.sides);
    if (!g.need[kInside] && !g.need[kOutside]) break;
    if (g.over_budget || !more) break;
  }
  out.seconds["geodesic"] = geodesic_seconds;
}

// The loops on the surface: each killed class's surface cycle as a closed walk, shortened
// within its homology class unless asked not to, in input vertex ids.
std::vector<Loop> surface_loops(const ComponentMesh& mesh, const SurfaceHomology& homology,
                                const SidePairingResult (&sides)[2], Index c,
                                const HantunOptions& options) {
  std::vector<std::pair<LoopKind, const KilledLoop*>> killed;
  for (Side side : {kInside, kOutside})
    for (const KilledLoop& kl : sides[side].loops)
      killed.push_back({side == kInside ? LoopKind::Handle : LoopKind::Tunnel, &kl});
  std::vector<Loop> loops(killed.size());
  const SurfaceGraph graph(mesh);
  const std::vector<std::uint64_t> fingerprints =
      options.shorten ? homology.edge_fingerprints() : std::vector<std::uint64_t>{};
  std::vector<std::unique_ptr<LoopShortener>> shorteners(std::max(1, options.threads));
  parallel_for(options.threads, killed.size(), [&](size_t i, int t) {
    if (!shorteners[t])
      shorteners[t] = std::make_unique<LoopShortener>(mesh, graph, homology, fingerprints);
    Loop& loop = loops[i];
    loop.kind = killed[i].first;
    loop.component = c;
    loop.death = killed[i].second->death;
    std::vector<Index> walk = cycle_to_walk(mesh, homology, killed[i].second->surface_edges);
    loop.unshortened_length = walk_length(mesh, walk);
    if (options.shorten) walk = shorteners[t]->shorten(std::move(walk));
    loop.length = walk_length(mesh, walk);
    loop.vertices.reserve(walk.size());
    for (Index v : walk) loop.vertices.push_back(mesh.global_vertex[v]);
  });
  return loops;
}

ComponentLoops run_component(const Surface& surface, Index c, const std::string& name,
                             const HantunOptions& options) {
  const SurfaceComponent& sc = surface.components[c];
  ComponentLoops out = component_counts(sc, c);
  if (sc.genus == 0) return out;
  const std::string cname = name + " (component " + std::to_string(c) + ")";
  const Progress say{options, cname};

  auto t0 = Clock::now();
  const ComponentMesh mesh = extract_component(surface, c);
  // A flat component is refused before TetGen, which crashes or runs for minutes on one.
  wound_outward(mesh, cname);
  const SurfaceHomology homology(mesh);
  out.seconds["surface"] = seconds_since(t0);

  DistanceFields distances(mesh, options.geodesic_order && options.threads > 1);
  const VolumeComplex k = build_volume(mesh, cname, options, say, out);

  t0 = Clock::now();
  const Skeleton skeleton = build_skeleton(k, mesh, options.threads);
  out.inside_triangles = static_cast<Index>(skeleton.triangles[kInside].size());
  out.outside_triangles = static_cast<Index>(skeleton.triangles[kOutside].size());
  out.seconds["skeleton"] = seconds_since(t0);

  say("pairing (genus " + std::to_string(sc.genus) + ")");
  SurfaceReduction full_reduction;
  if (!options.first_surface_loop) {
    const auto ts = Clock::now();
    full_reduction = reduce_surface(mesh);
    out.seconds["surface-reduction"] = seconds_since(ts);
  }
  SidePairing pairing{skeleton, k, homology, mesh, sc.genus,
                      options.first_surface_loop ? nullptr : &full_reduction, options.threads};
  if (!options.geodesic_order)
    pairing.run_both(true, true, nullptr);
  else
    pair_by_geodesic_size(mesh, k, skeleton, options, distances, say, pairing, out);
  out.seconds["pair-inside"] = pairing.seconds[kInside];
  out.seconds["pair-outside"] = pairing.seconds[kOutside];
  out.inside_reduced = pairing.sides[kInside].reduced_triangles;
  out.outside_reduced = pairing.sides[kOutside].reduced_triangles;

  t0 = Clock::now();
  out.loops = surface_loops(mesh, homology, pairing.sides, c, options);
  out.seconds["walks"] = seconds_since(t0);
  return out;
}

}  // namespace

ComponentLoops compute_component_hantun(const Surface& surface, Index component,
                                        const std::string& name, const HantunOptions& options) {
  return run_component(surface, component, name, options);
}

LoopSet compute_loops_hantun(const Surface& surface, const std::string& name,
                             const HantunOptions& options) {
  return each_component(static_cast<Index>(surface.components.size()),
                        [&](Index c) { return run_component(surface, c, name, options); });
}

}  // namespace htloops
