// Internal to simplify_topology() (algorithms/simplify.hpp), not installed: the class that
// runs its rounds. Its methods are split by the kind of round: simplify.cpp holds the
// driver itself (the loop over rounds, finding each round's loops, the fallbacks' order,
// the result), simplify_surgery_round.cpp a round of surgeries (plans chosen, applied and
// checked in batches), simplify_tets_round.cpp a round of the volume method.
#pragma once

#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "htloops/algorithms/simplify.hpp"
#include "htloops/algorithms/simplify_internal.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/mesh/triangle_index.hpp"
#include "htloops/pipeline/engines.hpp"
#include "htloops/pipeline/loops_options.hpp"
#include "htloops/topology/loop_set.hpp"
#include "htloops/topology/z2.hpp"
#include "htloops/util/timer.hpp"

namespace htloops::detail {

// The rounds of simplify_topology(): what carries over from round to round, and one
// method per part of a round.
class RoundDriver {
 public:
  RoundDriver(const Surface& input, const std::string& name, const SimplifyOptions& options)
      : input_(input), name_(name), options_(options), current_(input),
        start_(options.started.value_or(Clock::now())) {
    result_.genus_before = genus_by_component(input);
    genus_ = result_.genus_before;
    // Components keep their ids (their smallest vertex never moves to a new id), so the
    // input component of a loop is its component id in any round.
    for (size_t c = 0; c < input.components.size(); ++c)
      component_index_[input.components[c].id] = c;
    source_ = options.loops.engine == Engine::Linking ? kLinkingSource : kHantunSource;
    version_.assign(input.components.size(), 0);
  }

  SimplifyResult run();

 private:
  // When no loop of a round could be removed by surgery, the round is tried again with the
  // paper's loops (not shortened), whose different paths often allow a valid cap; then with
  // loops found on the surface alone (surface_candidates: many more simple cycles, each to
  // be cut or filled); then with the volume method on the shortened loops, which builds a
  // volume complex per loop and is the slowest. When TetGen cannot build the volume complex
  // of a surface made by earlier rounds, the round uses the surface's loops at once.
  enum Fallback { kNone, kUnshortened, kVolume, kSurface };
  static constexpr const char* kHantunSource[] = {"hantun", "hantun-unshortened", "hantun",
                                                  "surface"};
  static constexpr const char* kLinkingSource[] = {"linking", "linking-unshortened", "linking",
                                                   "surface"};
  // After a round: the next one, the same round again (with the next fallback), or stop.
  enum class Step { Next, Retry, Stop };

  struct RoundLoops {
    LoopSet loops;
    std::vector<Loop> all;
    std::vector<Z2Vec> classes;  // surface loops: their classes, to keep a batch independent
    std::vector<size_t> order;  // the eligible ones, in the order they are tried
  };

  // A surgery round's attempts: which variant each candidate is at, and the batch.
  struct Attempt {
    int round = 0;
    const RoundLoops* loops = nullptr;
    std::map<Index, double> outward;  // by component id: +1 if normals point out of the solid
    int room = 0;                     // removals still allowed by --count
    std::map<size_t, int> variant;    // candidate -> next variant to try; kVariants = given up
    std::set<size_t> tried;           // candidates a cap was made for
    std::map<size_t, VariantSearch> searched;  // candidate -> its last variant search
    std::vector<Plan> plans;
    std::vector<char> alive;
    std::vector<size_t> chosen;  // into loops->all, parallel to plans
    Clock::time_point start = Clock::now();
    Clock::time_point last_heartbeat = start;
  };
  static constexpr double kHeartbeatSeconds = 5;

  void say(const std::string& s) const {
    if (options_.progress) options_.progress(s);
  }
  // A progress line within a round, at most every kHeartbeatSeconds: what it is doing.
  template <typename Text>
  void heartbeat(Attempt& at, const Text& text) {
    if (!options_.progress) return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - at.last_heartbeat).count() < kHeartbeatSeconds) return;
    at.last_heartbeat = now;
    say("round " + std::to_string(at.round) + ": " + text() + ", " +
        seconds_text(seconds_since(at.start)));
  }
  // "; about 40 s left at this round's pace": the genus left times this round's seconds per
  // removal (rounds with fewer loops to try are usually quicker, so this errs long).
  std::string estimate(double round_seconds, int removed_in_round) const {
    if (removed_in_round <= 0 || genus_left() == 0) return "";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "; about %.0f s left at this round's pace",
                  round_seconds / removed_in_round * genus_left());
    return buffer;
  }
  double elapsed() const { return seconds_since(start_); }
  bool over_time() const { return options_.time_limit && elapsed() >= *options_.time_limit; }
  int genus_left() const {
    int g = 0;
    for (const int x : genus_) g += x;
    return g;
  }
  bool work_left() const {
    return genus_left() > 0 && (!options_.count || removed_ < *options_.count);
  }
  void stop_early(const std::string& why) {
    if (result_.partial_reason.empty()) result_.partial_reason = why;
  }

  Step run_round(int round);
  bool find_loops(int round, RoundLoops& rl);
  LoopSet engine_loops(const LoopsOptions& round_loops);
  void changed(size_t component) { ++version_[component]; }
  std::vector<size_t> eligible(const std::vector<Loop>& all) const;
  Step volume_round(int round, const RoundLoops& rl);
  Step surgery_round(int round, const RoundLoops& rl);
  std::optional<Surface> find_valid_batch(Attempt& at);
  void choose_plans(Attempt& at, const DirectedEdges& directed, const TriangleIndex& index);
  std::optional<Surface> check_batch(Attempt& at);
  void give_up(Attempt& at, size_t i, const std::string& reason);
  void record_surgery(const Attempt& at, const char* source);
  void finish();

  const Surface& input_;
  const std::string& name_;
  const SimplifyOptions& options_;
  SimplifyResult result_;
  std::map<Index, size_t> component_index_;
  Surface current_;
  std::vector<int> genus_;
  std::vector<Loop> first_loops_;
  std::unordered_set<Index> touched_;     // vertices any surgery moved or re-linked
  // Per component: how many removals changed it; the engine's loops of a component are
  // kept with the version they were computed at (and whether they were shortened), and
  // reused while it is unchanged, since each component's loops depend on it alone.
  std::vector<int> version_;
  struct CachedLoops {
    int version = -1;
    ComponentLoops loops;
  };
  std::map<std::pair<bool, size_t>, CachedLoops> cache_;
  std::vector<Refusal> round_refusals_;   // of the last round
  int removed_ = 0;
  int fallback_ = kNone;
  bool used_volume_ = false;
  const char* const* source_ = nullptr;
  Clock::time_point start_;
};

}  // namespace htloops::detail
