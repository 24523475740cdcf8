// A surgery round of simplify_topology() (RoundDriver, simplify_round_driver.hpp): the
// shortest eligible loops that are apart, each with the first cap variant that passes the
// local check (simplify_caps.cpp, searched in parallel), applied together and checked as a
// whole (embedded, valid, the genus down by one per loop); what fails goes to its next
// variant or is refused, and a round where nothing works moves to the next fallback.
// Separate from the driver (simplify.cpp): the largest part of a round, and the only one
// that plans and checks surgeries.
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "htloops/algorithms/simplify_round_driver.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/mesh/self_intersections.hpp"
#include "htloops/mesh/triangle_index.hpp"
#include "htloops/topology/z2.hpp"
#include "htloops/util/parallel_for.hpp"
#include "htloops/util/timer.hpp"

namespace htloops::detail {

void RoundDriver::give_up(Attempt& at, size_t i, const std::string& reason) {
  at.variant[i] = kVariants;
  const Loop& l = at.loops->all[i];
  round_refusals_.push_back({l.kind, l.component, at.round, l.length, reason});
}

// Choose the shortest loops that are apart from each other, each with the first variant
// of its cap that passes a local check.
void RoundDriver::choose_plans(Attempt& at, const DirectedEdges& directed, const TriangleIndex& index) {
  const RoundLoops& rl = *at.loops;
  at.plans.clear();
  at.chosen.clear();
  std::unordered_set<Index> blocked;
  std::map<Index, Z2Echelon> batch_classes;  // surface loops: by component
  auto apart = [&](size_t j) {
    for (const Index w : rl.all[j].vertices)
      if (blocked.count(w)) return false;
    return true;
  };
  const int threads = std::max(1, options_.loops.threads);
  size_t looked_at = 0;
  for (size_t k = 0; k < rl.order.size(); ++k) {
    const size_t i = rl.order[k];
    if (static_cast<int>(at.chosen.size()) >= at.room) break;
    if (over_time()) break;  // what is planned so far is still checked and used
    ++looked_at;
    heartbeat(at, [&] {
      return "planning, " + std::to_string(looked_at) + " of " + std::to_string(rl.order.size()) +
             " loops looked at, " + std::to_string(at.plans.size()) + " planned, " +
             std::to_string(round_refusals_.size()) + " refused";
    });
    if (at.variant[i] >= kVariants) continue;
    const Loop& l = rl.all[i];
    if (!apart(i)) continue;  // a later attempt or round
    // Surface loops of a batch must have independent classes (so that together they
    // do not separate); a dependent one waits for a later attempt or round.
    std::optional<Z2Echelon> with_it;
    if (!rl.classes.empty()) {
      const auto it = batch_classes.find(l.component);
      with_it = it != batch_classes.end() ? it->second : Z2Echelon();
      if (!with_it->add(rl.classes[i])) continue;
    }
    // The first variant that passes a local check; the whole batch is checked again below.
    // Searched in parallel with the next candidates (a search reads only the round's
    // surface); their results wait in at.searched for their turn, in this attempt or a later
    // one of the round.
    at.tried.insert(i);
    auto cached = [&](size_t j) {
      const auto it = at.searched.find(j);
      return it != at.searched.end() && it->second.from == at.variant[j];
    };
    if (!cached(i)) {
      std::vector<size_t> batch = {i};
      for (size_t m = k + 1; m < rl.order.size() && static_cast<int>(batch.size()) < threads; ++m) {
        const size_t j = rl.order[m];
        if (at.variant[j] < kVariants && !cached(j) && apart(j)) batch.push_back(j);
      }
      std::vector<VariantSearch> found(batch.size());
      parallel_for(threads, batch.size(), [&](size_t b, int) {
        const Loop& lb = rl.all[batch[b]];
        found[b] = search_variants(current_.mesh, directed, index, lb, at.variant[batch[b]],
                                   at.outward.at(lb.component), options_.offset);
      });
      for (size_t b = 0; b < batch.size(); ++b) at.searched[batch[b]] = std::move(found[b]);
    }
    const VariantSearch& search = at.searched.at(i);
    if (!search.plan) {
      give_up(at, i, search.reason);
      continue;
    }
    at.variant[i] = search.found;
    const std::optional<Plan>& plan = search.plan;
    for (const Index w : plan->touched_vertices) blocked.insert(w);
    if (with_it) batch_classes.insert_or_assign(l.component, std::move(*with_it));
    at.plans.push_back(*plan);
    at.chosen.push_back(i);
  }
}

// Operate on the chosen plans at once, check, and drop the removals that broke something;
// a dropped one goes to its next variant (or is given up for this round).
std::optional<Surface> RoundDriver::check_batch(Attempt& at) {
  at.alive.assign(at.plans.size(), 1);
  while (true) {
    std::vector<const Plan*> batch;
    std::vector<size_t> batch_plan;
    for (size_t p = 0; p < at.plans.size(); ++p)
      if (at.alive[p]) {
        batch.push_back(&at.plans[p]);
        batch_plan.push_back(p);
      }
    if (batch.empty()) return std::nullopt;
    heartbeat(at, [&] {
      return "checking " + std::to_string(batch.size()) + " removal(s) together";
    });
    std::vector<Index> owner;
    TriangleMesh mesh = apply_plans(current_.mesh, batch, owner);
    std::set<size_t> bad;
    std::string why = "its caps or moved faces would intersect the surface";
    for (const auto& [a, b] : self_intersecting_pairs(mesh.vertices, mesh.triangles)) {
      if (owner[a] >= 0) bad.insert(batch_plan[owner[a]]);
      if (owner[b] >= 0) bad.insert(batch_plan[owner[b]]);
      if (owner[a] < 0 && owner[b] < 0)
        throw Error(ErrorKind::SelfIntersection,
                    name_ + ": surface intersects itself at triangles " + std::to_string(a) +
                        " and " + std::to_string(b));
    }
    if (bad.empty()) {
      auto expected_after = [&](const std::vector<const Plan*>& b) {
        std::vector<int> expected = genus_;
        for (const Plan* q : b) --expected[component_index_.at(q->loop->component)];
        return expected;
      };
      try {
        Surface s = validate_surface(mesh, name_);
        if (!as_expected(s, expected_after(batch)))
          throw Error(ErrorKind::Internal, "the genus did not drop by one per removed loop");
        return s;
      } catch (const Error& e) {
        // Not attributable by the checks above: try the removals one at a time.
        why = "the result would not be a valid surface: " + std::string(e.what());
        for (size_t q = 0; q < batch.size(); ++q) {
          std::vector<Index> single_owner;
          try {
            const Surface s =
                validate_surface(apply_plans(current_.mesh, {batch[q]}, single_owner), name_);
            if (!as_expected(s, expected_after({batch[q]}))) bad.insert(batch_plan[q]);
          } catch (const Error&) {
            bad.insert(batch_plan[q]);
          }
        }
        if (bad.empty())  // each is fine alone: keep the first, the rest wait a round
          for (size_t q = 1; q < batch.size(); ++q) at.alive[batch_plan[q]] = 0;
      }
    }
    for (const size_t p : bad) {
      at.alive[p] = 0;
      if (++at.variant[at.chosen[p]] >= kVariants) give_up(at, at.chosen[p], why);
    }
  }
}

// Batches until one passes every check, or no candidate is left.
std::optional<Surface> RoundDriver::find_valid_batch(Attempt& at) {
  auto t0 = Clock::now();
  const DirectedEdges directed(current_.mesh.triangles);
  const TriangleIndex index(current_.mesh.vertices, current_.mesh.triangles);
  result_.seconds_surgery += seconds_since(t0);
  while (true) {
    t0 = Clock::now();
    choose_plans(at, directed, index);
    result_.seconds_surgery += seconds_since(t0);
    if (at.chosen.empty()) return std::nullopt;
    t0 = Clock::now();
    std::optional<Surface> next = check_batch(at);
    result_.seconds_checks += seconds_since(t0);
    if (next) return next;
  }
}

void RoundDriver::record_surgery(const Attempt& at, const char* source) {
  int done = 0;
  for (size_t p = 0; p < at.plans.size(); ++p) {
    if (!at.alive[p]) continue;
    const Plan& plan = at.plans[p];
    const Loop& l = *plan.loop;
    const auto n = static_cast<Index>(l.vertices.size());
    Removal r;
    r.kind = l.kind;
    r.loop_source = source;
    r.component = l.component;
    r.round = at.round;
    r.loop_length = l.length;
    r.cap_area = plan.cap_area;
    r.loop_vertices = n;
    r.vertices_added = n + 2 * static_cast<Index>(plan.cap_points.size());
    r.faces_added = 2 * static_cast<Index>(plan.cap.size()) + 4 * n;
    r.cap = middle_cap(current_.mesh, plan);
    result_.removed.push_back(r);
    for (const Index w : l.vertices) touched_.insert(w);
    --genus_[component_index_.at(l.component)];
    changed(component_index_.at(l.component));
    ++done;
  }
  removed_ += done;
}

RoundDriver::Step RoundDriver::surgery_round(int round, const RoundLoops& rl) {
  const auto round_start = Clock::now();
  Attempt at;
  at.round = round;
  at.loops = &rl;
  for (const SurfaceComponent& c : current_.components) {
    double volume = 0;
    for (const Index t : c.triangles) {
      const Triangle& tri = current_.mesh.triangles[t];
      volume += dot(current_.mesh.vertices[tri[0]],
                    cross(current_.mesh.vertices[tri[1]], current_.mesh.vertices[tri[2]]));
    }
    at.outward[c.id] = volume >= 0 ? 1.0 : -1.0;
  }
  at.room = options_.count ? *options_.count - removed_ : static_cast<int>(rl.order.size());
  // If no surface loop can be removed, the reasons of the loops before stand.
  const std::vector<Refusal> earlier_refusals = round_refusals_;
  round_refusals_.clear();
  std::optional<Surface> next = find_valid_batch(at);
  if (!next) {
    if (over_time()) {
      stop_early(std::string("--time-limit ") + short_number_text(*options_.time_limit) + " s reached in round " +
                 std::to_string(round));
      round_refusals_ = earlier_refusals;
      return Step::Stop;
    }
    if (fallback_ == kNone && options_.loops.shorten) {
      fallback_ = kUnshortened;
    } else if (fallback_ != kSurface) {
      fallback_ = kSurface;
    } else {
      result_.notes.push_back("round " + std::to_string(round) + ": none of " +
                              std::to_string(rl.all.size() / 2) +
                              " loops found on the surface alone can be cut or filled validly");
      if (!options_.volume_fallback) {
        stop_early(result_.notes.back());
        round_refusals_ = earlier_refusals;
        return Step::Stop;
      }
      fallback_ = kVolume;
      round_refusals_ = earlier_refusals;  // the engine's loops' reasons, for the volume round
    }
    return Step::Retry;
  }
  const char* const source = source_[fallback_];
  fallback_ = kNone;
  const int before = removed_;
  record_surgery(at, source);
  say("round " + std::to_string(round) + ": removed " + std::to_string(removed_ - before) +
      " loop(s), refused " + std::to_string(round_refusals_.size()) + ", genus left " +
      std::to_string(genus_left()) + ", " + seconds_text(seconds_since(round_start)) +
      estimate(seconds_since(round_start), removed_ - before) +
      (source == source_[kSurface] ? " (loops from the surface alone: " + std::to_string(at.tried.size()) +
                                         " of " + std::to_string(rl.order.size()) + " tried)"
                                   : std::string()));
  current_ = std::move(*next);
  result_.rounds = round;
  return Step::Next;
}

}  // namespace htloops::detail
