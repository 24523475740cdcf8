// simplify_topology() (algorithms/simplify.hpp): the driver of its rounds (RoundDriver,
// simplify_round_driver.hpp: the loop over rounds, each round's loops from the engine or
// the surface, which fallback comes next, the result), the choice of eligible loops, and
// the checks and texts the rounds share. The rest is by role: simplify_caps.cpp the
// geometry of one surgery, simplify_surgery_round.cpp and simplify_tets_round.cpp the two
// kinds of round, simplify_surface_loops.cpp the loops found on the surface alone.
#include "htloops/algorithms/simplify.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "htloops/algorithms/simplify_round_driver.hpp"
#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/pipeline/run_engine.hpp"
#include "htloops/util/timer.hpp"

namespace htloops {
namespace detail {

std::vector<int> genus_by_component(const Surface& s) {
  std::vector<int> g;
  for (const SurfaceComponent& c : s.components) g.push_back(c.genus);
  return g;
}

// Whether a validated result kept its winding (so the operation's orientation was
// consistent) and has the `expected` genus per component.
bool as_expected(const Surface& s, const std::vector<int>& expected) {
  return s.reoriented_triangles == 0 && genus_by_component(s) == expected;
}

// "1.25 s"
std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f s", s);
  return buffer;
}

SimplifyResult RoundDriver::run() {
  int round = 1;
  for (; round <= options_.max_rounds; ++round) {
    if (!work_left()) break;
    if (over_time()) {
      stop_early(std::string("--time-limit ") + short_number_text(*options_.time_limit) + " s reached after " +
                 std::to_string(round - 1) + " round(s)");
      break;
    }
    const Step step = run_round(round);
    if (step == Step::Stop) break;
    if (step == Step::Retry) --round;
  }
  if (round > options_.max_rounds && work_left())
    stop_early(std::string("--max-rounds ") + short_number_text(options_.max_rounds) + " reached");
  finish();
  return std::move(result_);
}

// The round's loops: the engine's (or, as a fallback, the surface's), then the eligible
// ones in order. False: stop (the volume method without a volume complex).
bool RoundDriver::find_loops(int round, RoundLoops& rl) {
  const auto t0 = Clock::now();
  LoopsOptions round_loops = options_.loops;
  round_loops.name = name_;
  if (fallback_ == kUnshortened) round_loops.shorten = false;
  // The surface was checked to be embedded when the last round made it: the linking engine
  // skips its own test.
  if (round > 1) round_loops.assume_embedded = true;
  if (fallback_ != kSurface) {
    try {
      rl.loops = engine_loops(round_loops);
    } catch (const Error& e) {
      // A surface made by earlier rounds is valid (checked) but TetGen may fail on it:
      // go on with loops found on the surface alone.
      if (e.kind() != ErrorKind::VolumeFailed || round == 1) throw;
      const bool volume_only = options_.method == SimplifyMethod::Volume;
      result_.notes.push_back("round " + std::to_string(round) +
                              ": the volume complex of the surface so far cannot be built (" +
                              e.what() + (volume_only ? "); stopped" : "); loops from the surface alone"));
      if (volume_only) {  // the volume method needs it
        stop_early(result_.notes.back());
        return false;
      }
      fallback_ = kSurface;
    }
  }
  if (fallback_ == kSurface) {
    // Each loop twice: to be cut (capped inside) or filled (capped outside).
    for (SurfaceCandidate& sc : surface_candidates(current_, kSurfaceBases))
      for (const LoopKind kind : {LoopKind::Handle, LoopKind::Tunnel}) {
        sc.loop.kind = kind;
        rl.all.push_back(sc.loop);
        rl.classes.push_back(sc.coordinates);
      }
  } else {
    rl.all = rl.loops.all_loops();
  }
  result_.seconds_loops += seconds_since(t0);
  if (round == 1 && fallback_ == kNone) first_loops_ = rl.all;
  rl.order = eligible(rl.all);
  return true;
}

// The engine's loops of the surface so far: recomputed on the components that changed since
// they were last computed (with the same shortening), kept on the others. DLS computes
// every component at once.
LoopSet RoundDriver::engine_loops(const LoopsOptions& round_loops) {
  if (round_loops.engine == Engine::Dls) return run_engine(current_, round_loops, nullptr, &result_.notes);
  const bool shortened = round_loops.shorten;
  auto cached = [&](Index c) -> CachedLoops* {
    const auto it = cache_.find({shortened, static_cast<size_t>(c)});
    return it != cache_.end() && it->second.version == version_[c] ? &it->second : nullptr;
  };
  LoopSet set = run_engine_on(current_, round_loops, nullptr, &result_.notes,
                              [&](Index c) { return cached(c) == nullptr; });
  int reused = 0, computed = 0;
  for (ComponentLoops& cl : set.components) {
    const auto c = static_cast<size_t>(cl.component);
    if (CachedLoops* kept = cached(cl.component)) {
      cl = kept->loops;
      ++reused;
    } else if (cl.genus > 0) {
      cache_[{shortened, c}] = {version_[c], cl};
      ++computed;
    }
  }
  if (reused > 0)
    say("loops recomputed on " + std::to_string(computed) + " changed component(s), kept on " +
        std::to_string(reused) + " unchanged");
  return set;
}

// The loops that may be removed, shortest first; with --prefer cut or fill, that kind first
// (each kind still shortest first).
std::vector<size_t> RoundDriver::eligible(const std::vector<Loop>& all) const {
  return eligible_loops(all, options_);
}

RoundDriver::Step RoundDriver::run_round(int round) {
  if (options_.surface_loops && options_.method == SimplifyMethod::Surgery && fallback_ == kNone)
    fallback_ = kSurface;
  RoundLoops rl;
  if (!find_loops(round, rl) || rl.order.empty()) return Step::Stop;
  if (options_.method == SimplifyMethod::Volume || fallback_ == kVolume) return volume_round(round, rl);
  return surgery_round(round, rl);
}

void RoundDriver::finish() {
  result_.partial = !result_.partial_reason.empty();
  result_.mesh = current_.mesh;
  result_.genus_after = genus_;
  // The last round's refusals are the final word (earlier ones were tried again).
  for (const Refusal& r : round_refusals_)
    if (genus_[component_index_.at(r.component)] > 0) result_.refused.push_back(r);
  for (const Loop& l : first_loops_) {
    bool untouched = true;
    for (const Index w : l.vertices) untouched = untouched && !touched_.count(w);
    if (untouched) result_.kept.push_back(l);
  }
  if (!used_volume_) return;
  // Moving tets can leave surface vertices inside the solid (or outside it), on no face:
  // they are dropped, and the remaining ids renumbered in order (TetGen, for one, refuses
  // files with unused vertices). Vertices the input itself left unused stay.
  std::vector<char> used_before(input_.mesh.vertices.size(), 0), used(result_.mesh.vertices.size(), 0);
  for (const Triangle& t : input_.mesh.triangles)
    for (const Index v : t) used_before[v] = 1;
  for (const Triangle& t : result_.mesh.triangles)
    for (const Index v : t) used[v] = 1;
  result_.vertex_map.assign(result_.mesh.vertices.size(), -1);
  std::vector<Point> kept_points;
  for (size_t v = 0; v < result_.mesh.vertices.size(); ++v)
    if (used[v] || (v < used_before.size() && !used_before[v])) {
      result_.vertex_map[v] = static_cast<Index>(kept_points.size());
      kept_points.push_back(result_.mesh.vertices[v]);
    }
  result_.mesh.vertices = std::move(kept_points);
  for (Triangle& t : result_.mesh.triangles)
    for (Index& v : t) v = result_.vertex_map[v];
  for (Loop& l : result_.kept)
    for (Index& v : l.vertices) v = result_.vertex_map[v];
}

}  // namespace detail

std::vector<size_t> eligible_loops(const std::vector<Loop>& all, const SimplifyOptions& options) {
  std::vector<size_t> order;
  for (size_t i = 0; i < all.size(); ++i) {
    const Loop& l = all[i];
    const bool kind_ok = options.kinds == SimplifyKinds::Both ||
                         (options.kinds == SimplifyKinds::Handles) == (l.kind == LoopKind::Handle);
    if (kind_ok && (options.genus0 || !options.max_length || l.length <= *options.max_length))
      order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return all[a].length < all[b].length; });
  if (options.prefer != SimplifyPrefer::Cheaper) {
    const LoopKind first = options.prefer == SimplifyPrefer::Cut ? LoopKind::Handle : LoopKind::Tunnel;
    std::stable_partition(order.begin(), order.end(),
                          [&](size_t i) { return all[i].kind == first; });
  }
  return order;
}

void validate(const SimplifyOptions& options, const OptionSpeller& spell) {
  auto refuse = [](const std::string& what) { throw Error(ErrorKind::Usage, "simplify: " + what); };
  auto word = [&](std::string_view keyword, std::string_view value = "") {
    return spell_option(spell, keyword, value);
  };
  if (!options.genus0 && !options.count && !options.max_length && !options.max_relative_length)
    refuse("say what to remove: " + word("genus0") + ", " + word("count", "K") + ", " +
           word("max_length", "L") + " or " + word("max_relative_length", "F"));
  if (options.genus0 && options.count)
    refuse(word("genus0") + " removes every loop, " + word("count", std::to_string(*options.count)) +
           " only that many; give one of them");
  if (options.genus0 && options.kinds != SimplifyKinds::Both)
    refuse(word("genus0") + " removes both kinds; drop " + word("handles") + "/" + word("tunnels"));
  if (options.loops.engine == Engine::Dls)
    refuse("the dls engine cannot find the loops of simplify's rounds (it answers "
           "graph-retractable surfaces only): use hantun or linking");
  if (options.count && *options.count < 0)
    refuse("count = " + std::to_string(*options.count) + " is negative");
  auto non_negative = [&](const std::optional<double>& x, const char* what) {
    if (x && !(*x >= 0)) refuse(std::string(what) + " = " + short_number_text(*x) + " is not a number >= 0");
  };
  non_negative(options.max_length, "max length");
  non_negative(options.max_relative_length, "max relative length");
  if (options.time_limit && !(*options.time_limit > 0))
    refuse("time limit = " + short_number_text(*options.time_limit) + " s is not more than 0");
  if (!(options.offset > 0 && options.offset < 0.5))
    refuse("offset = " + short_number_text(options.offset) + " is outside (0, 0.5)");
  if (options.max_rounds < 1 || options.max_rounds > 1000000)
    refuse("max rounds = " + std::to_string(options.max_rounds) + " is outside 1..1000000");
  validate(options.loops);
}

SimplifyOptions with_absolute_lengths(const Surface& input, SimplifyOptions options) {
  if (options.max_relative_length)
    options.max_length =
        std::min(options.max_length.value_or(std::numeric_limits<double>::infinity()),
                 *options.max_relative_length * bounding_box(input.mesh).diagonal());
  options.max_relative_length.reset();
  return options;
}

SimplifyResult simplify_topology(const Surface& input, const std::string& name,
                                 const SimplifyOptions& options) {
  validate(options);
  const SimplifyOptions resolved = with_absolute_lengths(input, options);  // the driver keeps a reference
  return detail::RoundDriver(input, name, resolved).run();
}

}  // namespace htloops
