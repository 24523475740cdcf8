#include "htloops/algorithms/voxel_pass.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "htloops/core/errors.hpp"
#include "htloops/grid/kuhn_labels.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/pipeline/run_engine.hpp"
#include "htloops/util/keep_passing.hpp"
#include "htloops/util/timer.hpp"

namespace htloops {
namespace {

// How many layers of neighbours a loop's points may grow by before it is left to surgery.
constexpr int kGrowLayers = 2;
// How many flips a round rolls back, each found by a bisection of the round's flips, before
// it leaves the rest to the next round.
constexpr int kMaxRollbacks = 8;

// One loop's flips: its grid points and their values before.
struct Flip {
  LoopKind kind = LoopKind::Handle;
  std::vector<std::int64_t> points;
  std::vector<double> before;
};

struct Topology {
  int genus = 0;
  size_t components = 0;
  std::vector<int> per_component;
};

Topology topology_of(const ScalarVolume& v, const IsoOptions& iso, const std::string& name,
                     std::vector<std::int64_t>* edges, Surface* surface) {
  Surface s = validate_surface(extract_iso_surface(v, iso, nullptr, edges), name);
  Topology t;
  t.components = s.components.size();
  for (const SurfaceComponent& c : s.components) {
    t.genus += c.genus;
    t.per_component.push_back(c.genus);
  }
  if (surface) *surface = std::move(s);
  return t;
}

// The loops of each round's iso-surface, kept from the round before on the components no
// flip touched. A flip changes the surface only in the Kuhn simplices at the flipped point,
// and the surface in such a simplex, if any, has a vertex on an edge at the point: so a
// component none of whose vertices lies on an edge at a flipped point is made of simplices
// whose labels and values did not change, and is the same component as in the round before
// (same positions; its vertices renumbered, found again by their Kuhn edges). Its loops
// depend on it alone, so they are the engine's answer again.
class LoopReuse {
 public:
  // Grid points the round flipped (and kept).
  void flipped(const std::vector<std::int64_t>& points) { flipped_.insert(points.begin(), points.end()); }

  std::vector<Loop> loops(const Surface& surface, const std::vector<std::int64_t>& edges,
                          const kuhn::Labels& labels, const LoopsOptions& lo,
                          const std::function<void(const std::string&)>& say) {
    auto at_flip = [&](const std::array<std::int64_t, 3>& p) {
      return labels.in_grid(p[0], p[1], p[2]) && flipped_.count(labels.id(p[0], p[1], p[2])) > 0;
    };
    // Per component: the one of the round before it is, or -1 (changed or new).
    const auto components = static_cast<Index>(surface.components.size());
    std::vector<Index> before(components, -1);
    for (Index c = 0; c < components; ++c) {
      const SurfaceComponent& sc = surface.components[c];
      if (sc.genus == 0) continue;
      const auto found = component_of_edge_.find(edges[static_cast<size_t>(sc.vertices[0])]);
      if (found == component_of_edge_.end()) continue;
      bool same = true;
      for (const Index w : sc.vertices) {
        const auto [a, b] = kuhn_edge_ends(labels.dims(), edges[static_cast<size_t>(w)]);
        if (at_flip(a) || at_flip(b)) {
          same = false;
          break;
        }
      }
      const Kept& k = kept_[static_cast<size_t>(found->second)];
      if (same && k.genus == sc.genus && k.vertices == sc.vertices.size()) before[c] = found->second;
    }
    const LoopSet set = run_engine_on(surface, lo, nullptr, nullptr, [&](Index c) { return before[c] < 0; });
    // The loops by component, kept ones renumbered; then what the next round reuses.
    std::unordered_map<std::int64_t, Index> vertex_of_edge;
    for (Index c = 0; c < components; ++c)
      if (before[c] >= 0)
        for (const Index w : surface.components[c].vertices) vertex_of_edge.emplace(edges[static_cast<size_t>(w)], w);
    std::vector<Loop> out;
    std::vector<Kept> kept;
    std::unordered_map<std::int64_t, Index> component_of_edge;
    int reused = 0;
    for (Index c = 0; c < components; ++c) {
      const SurfaceComponent& sc = surface.components[c];
      if (sc.genus == 0) continue;
      Kept k;
      k.genus = sc.genus;
      k.vertices = sc.vertices.size();
      if (before[c] >= 0) {
        ++reused;
        k.loops = std::move(kept_[static_cast<size_t>(before[c])].loops);
        for (KeptLoop& kl : k.loops) {
          kl.loop.component = c;
          for (size_t n = 0; n < kl.codes.size(); ++n) kl.loop.vertices[n] = vertex_of_edge.at(kl.codes[n]);
          out.push_back(kl.loop);
        }
      } else {
        for (const Loop& l : set.components[static_cast<size_t>(c)].loops) {
          out.push_back(l);
          KeptLoop& kl = k.loops.emplace_back();
          kl.loop = l;
          for (const Index w : l.vertices) kl.codes.push_back(edges[static_cast<size_t>(w)]);
        }
      }
      component_of_edge.emplace(edges[static_cast<size_t>(sc.vertices[0])], static_cast<Index>(kept.size()));
      kept.push_back(std::move(k));
    }
    kept_ = std::move(kept);
    component_of_edge_ = std::move(component_of_edge);
    flipped_.clear();
    if (reused > 0)
      say("loops recomputed on " + std::to_string(kept_.size() - static_cast<size_t>(reused)) +
          " changed component(s), kept on " + std::to_string(reused) + " unchanged");
    return out;
  }

 private:
  // A loop and the Kuhn edges of its vertices, which name them across rounds.
  struct KeptLoop {
    Loop loop;
    std::vector<std::int64_t> codes;
  };
  struct Kept {
    int genus = 0;
    size_t vertices = 0;
    std::vector<KeptLoop> loops;
  };
  std::vector<Kept> kept_;  // the last round's components of positive genus
  std::unordered_map<std::int64_t, Index> component_of_edge_;  // first vertex's edge -> kept_
  std::unordered_set<std::int64_t> flipped_;
};

}  // namespace

VoxelPassResult voxel_pass(const ScalarVolume& volume, const IsoOptions& iso,
                           const SimplifyOptions& options, const std::string& name) {
  const auto start = Clock::now();
  const auto limit_start = options.started.value_or(start);  // what time_limit counts from
  VoxelPassResult out;
  out.volume = volume;
  ScalarVolume& v = out.volume;
  out.outside_value = kuhn::flip_value(v, iso, false, name + ": the voxel pass");
  out.inside_value = kuhn::flip_value(v, iso, true, name + ": the voxel pass");
  kuhn::Labels labels(v, iso);
  const std::array<int, 256>& table = kuhn::chi_table();
  std::vector<int> stamp(labels.size(), 0);
  int mark = 0;
  auto say = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };
  auto over_time = [&] { return options.time_limit && seconds_since(limit_start) >= *options.time_limit; };
  LoopReuse reuse;
  // Grid points (unpadded ids) flipped loops may not reuse in a later round: those of a
  // loop whose flips failed the check of the new surface.
  std::vector<char> never(labels.size(), 0);
  int removed = 0;
  // The iso-surface of the volume as it is, while no kept flip has changed it since.
  std::optional<Surface> current;
  auto flip_to = [&](LoopKind kind) { return kind == LoopKind::Handle ? out.outside_value : out.inside_value; };

  for (int round = 1; round <= options.max_rounds; ++round) {
    if (over_time()) break;
    if (options.count && removed >= *options.count) break;
    const auto round_start = Clock::now();
    std::vector<std::int64_t> edges;
    current.emplace();
    Surface& surface = *current;
    const Topology top = topology_of(v, iso, name, &edges, &surface);
    if (round == 1) out.genus_before = top.per_component;
    if (top.genus == 0) break;
    LoopsOptions lo = options.loops;
    lo.name = name;
    lo.assume_embedded = true;  // an iso-surface is embedded by construction
    const std::vector<Loop> loops = reuse.loops(surface, edges, labels, lo, say);
    const std::vector<size_t> order = eligible_loops(loops, options);

    std::vector<char> blocked(labels.size(), 0);
    std::vector<Flip> flips;
    int refused = 0;
    for (const size_t i : order) {
      if (options.count && removed + static_cast<int>(flips.size()) >= *options.count) break;
      const Loop& l = loops[i];
      const bool cut = l.kind == LoopKind::Handle;
      Flip f;
      f.kind = l.kind;
      bool usable = true;
      for (const Index w : l.vertices) {
        const auto [a, b] = kuhn_edge_ends(labels.dims(), edges[static_cast<size_t>(w)]);
        // The end on the removed side (the edge crosses the surface, so exactly one is).
        const std::array<std::int64_t, 3>& end = labels.inside(a[0], a[1], a[2]) == cut ? a : b;
        if (!labels.in_grid(end[0], end[1], end[2])) {  // the padding cannot flip
          usable = false;
          break;
        }
        const std::int64_t p = labels.id(end[0], end[1], end[2]);
        if (blocked[static_cast<size_t>(p)] || never[static_cast<size_t>(p)]) {
          usable = false;
          break;
        }
        f.points.push_back(p);
      }
      if (!usable) continue;
      std::sort(f.points.begin(), f.points.end());
      f.points.erase(std::unique(f.points.begin(), f.points.end()), f.points.end());
      // The loop's own points, then grown by kGrowLayers layers of Kuhn neighbours on the
      // removed side (a handle two or three points thick): the first set whose flip raises
      // the characteristic by one.
      bool clean = false;
      for (int layer = 0; layer <= kGrowLayers && usable; ++layer) {
        if (layer > 0) {
          std::vector<std::int64_t> grown = f.points;
          for (const std::int64_t p : f.points) {
            const auto [x, y, z] = labels.point(p);
            for (int m = 1; m < 8; ++m)
              for (const int sign : {1, -1}) {
                const std::int64_t q[3] = {x + sign * (m & 1), y + sign * ((m >> 1) & 1), z + sign * ((m >> 2) & 1)};
                if (!labels.in_grid(q[0], q[1], q[2]) || labels.inside(q[0], q[1], q[2]) != cut) continue;
                const std::int64_t id = labels.id(q[0], q[1], q[2]);
                if (blocked[static_cast<size_t>(id)] || never[static_cast<size_t>(id)]) continue;
                grown.push_back(id);
              }
          }
          std::sort(grown.begin(), grown.end());
          grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
          if (grown.size() == f.points.size()) break;
          f.points = std::move(grown);
        }
        const std::vector<std::int64_t> cubes = kuhn::cubes_at(labels, f.points, stamp, ++mark);
        const int chi_before = kuhn::local_chi(labels, cubes, table);
        for (const std::int64_t p : f.points) labels.flip(p);
        if (kuhn::local_chi(labels, cubes, table) - chi_before == 1) {
          clean = true;
          break;
        }
        for (const std::int64_t p : f.points) labels.flip(p);
      }
      if (!clean) {
        ++refused;
        continue;
      }
      // Later loops of the round keep away (their cubes then share no point with these), so
      // the local characteristics add up.
      for (const std::int64_t p : f.points) {
        const auto [x, y, z] = labels.point(p);
        for (std::int64_t dz = -1; dz <= 1; ++dz)
          for (std::int64_t dy = -1; dy <= 1; ++dy)
            for (std::int64_t dx = -1; dx <= 1; ++dx)
              if (labels.in_grid(x + dx, y + dy, z + dz))
                blocked[static_cast<size_t>(labels.id(x + dx, y + dy, z + dz))] = 1;
      }
      for (const std::int64_t p : f.points) {
        f.before.push_back(v.values[static_cast<size_t>(p)]);
        v.values[static_cast<size_t>(p)] = flip_to(l.kind);
      }
      flips.push_back(std::move(f));
    }
    out.refused = refused;
    if (flips.empty()) break;
    // The check of the new surface. If it fails, bisection finds the first flip whose
    // prefix fails; that flip is rolled back (its points barred from later rounds), the
    // ones before it are kept, and the ones after it are checked again the same way, up to
    // kMaxRollbacks times a round (then the rest waits for the next round).
    size_t held_count = flips.size();  // flips the volume holds
    auto set = [&](size_t j, bool want) {
      for (size_t q = 0; q < flips[j].points.size(); ++q) {
        const std::int64_t p = flips[j].points[q];
        v.values[static_cast<size_t>(p)] = want ? flip_to(flips[j].kind) : flips[j].before[q];
        labels.flip(p);
      }
      held_count = want ? held_count + 1 : held_count - 1;
    };
    auto passes = [&] {
      const Topology t = topology_of(v, iso, name, nullptr, nullptr);
      return t.components == top.components && t.genus == top.genus - static_cast<int>(held_count);
    };
    std::vector<size_t> failed;
    const std::vector<char> on = keep_passing(flips.size(), kMaxRollbacks, set, passes, &failed);
    for (const size_t j : failed)
      for (const std::int64_t p : flips[j].points) never[static_cast<size_t>(p)] = 1;
    std::vector<Flip> held;
    for (size_t j = 0; j < flips.size(); ++j)
      if (on[j]) held.push_back(std::move(flips[j]));
    out.rolled_back += static_cast<int>(flips.size() - held.size());
    flips = std::move(held);
    const size_t kept = flips.size();
    if (kept > 0) current.reset();
    for (const Flip& f : flips) {
      reuse.flipped(f.points);
      (f.kind == LoopKind::Handle ? out.cuts : out.fills)++;
      (f.kind == LoopKind::Handle ? out.flipped_to_outside : out.flipped_to_inside) +=
          static_cast<std::int64_t>(f.points.size());
    }
    removed += static_cast<int>(kept);
    out.rounds = round;
    char line[200];
    std::snprintf(line, sizeof line,
                  "voxel pass round %d: removed %zu loop(s) by flipping grid points, %d left to "
                  "surgery, genus left %d, %.2f s",
                  round, kept, refused, top.genus - static_cast<int>(kept), seconds_since(round_start));
    say(line);
    if (kept == 0 && flips.empty() && refused == 0) break;
  }
  // The labels the local checks read must be the volume's, flip for flip (a rollback that
  // toggled flips it did not hold once made every later local check wrong).
  if (kuhn::Labels(v, iso).differs_from(labels))
    throw Error(ErrorKind::Internal, name + ": the voxel pass's labels no longer match its volume");
  if (current) {  // the last round's start: nothing kept changed the volume since
    out.surface = std::move(*current);
    for (const SurfaceComponent& c : out.surface.components) out.genus_after.push_back(c.genus);
  } else {
    out.genus_after = topology_of(v, iso, name, nullptr, &out.surface).per_component;
  }
  if (out.genus_before.empty()) out.genus_before = out.genus_after;  // no round ran
  out.seconds = seconds_since(start);
  return out;
}

}  // namespace htloops
