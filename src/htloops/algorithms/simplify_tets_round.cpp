// A round of the volume method in simplify_topology() (RoundDriver::volume_round,
// simplify_round_driver.hpp): the papers' way of removing a loop, moving its feature's
// tetrahedra to the other side (algorithms/simplify_tets.hpp), for SimplifyMethod::Volume
// and as the surgery's last fallback; one loop per round, checked like a surgery and also
// for a change of which components enclose which. Separate from the surgery round: it
// shares only the driver's state with it.
#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "htloops/algorithms/features.hpp"
#include "htloops/algorithms/simplify_round_driver.hpp"
#include "htloops/algorithms/simplify_tets.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/mesh/nesting.hpp"
#include "htloops/mesh/self_intersections.hpp"
#include "htloops/pipeline/run_engine.hpp"
#include "htloops/util/timer.hpp"

namespace htloops::detail {
namespace {

// The faces of `after` that are not faces of `before` (same vertex ids), as triangles.
std::vector<std::array<Point, 3>> new_faces(const TriangleMesh& before, const TriangleMesh& after) {
  std::set<std::array<Index, 3>> old;
  for (Triangle t : before.triangles) {
    std::sort(t.begin(), t.end());
    old.insert(t);
  }
  std::vector<std::array<Point, 3>> out;
  for (const Triangle& t : after.triangles) {
    Triangle k = t;
    std::sort(k.begin(), k.end());
    if (!old.count(k))
      out.push_back({after.vertices[t[0]], after.vertices[t[1]], after.vertices[t[2]]});
  }
  return out;
}

// Whether component c of `before`, changed into `after` (the other components as they
// were, so with the same ids), holds other components inside it that it did not, or no
// longer holds some that it did.
bool encloses_differently(const Surface& before, Index c, const Surface& after) {
  if (before.components.size() < 2) return false;
  std::set<Index> kept;
  for (size_t d = 0; d < before.components.size(); ++d)
    if (static_cast<Index>(d) != c) kept.insert(before.components[d].id);
  Index changed = -1;
  for (size_t d = 0; d < after.components.size(); ++d)
    if (!kept.count(after.components[d].id)) changed = static_cast<Index>(d);
  if (changed < 0) return true;  // not the surface this was asked about
  const std::vector<Point> others = witnesses_except(before, c);
  return inside_component(before, c, others) != inside_component(after, changed, others);
}

}  // namespace

// One loop per round: the shortest whose feature's tets can move.
RoundDriver::Step RoundDriver::volume_round(int round, const RoundLoops& rl) {
  const auto round_start = Clock::now();
  used_volume_ = true;
  if (fallback_ != kVolume) round_refusals_.clear();  // else keep surgery's reasons too
  FeatureOptions fo;
  fo.ratio = options_.feature_ratio;
  const FeatureSet features = compute_features(current_, rl.loops, fo);
  const auto t0 = Clock::now();
  std::optional<Surface> next;
  std::map<size_t, std::string> no_complex;  // components whose volume complex failed: why
  for (const size_t i : rl.order) {
    if (over_time()) break;
    const Loop& l = rl.all[i];
    const size_t c = component_index_.at(l.component);
    std::string reason;
    std::optional<TetRemoval> vr;
    if (const auto failed = no_complex.find(c); failed != no_complex.end()) {
      reason = failed->second;
    } else {
      try {
        vr = remove_feature_by_tets(current_, static_cast<Index>(c), features.features[i],
                                    engine_options(options_.loops, nullptr, nullptr).hantun.volume,
                                    name_, reason);
      } catch (const Error& e) {
        // The surface so far is valid (checked), but TetGen may fail on it: a refusal of
        // every loop of the component, not the end of the run.
        if (e.kind() != ErrorKind::VolumeFailed) throw;
        reason = no_complex[c] = std::string("no volume complex: ") + e.what();
      }
    }
    if (vr) {
      try {
        Surface s = validate_surface(vr->mesh, name_);
        std::vector<int> expected = genus_;
        --expected[c];
        if (!as_expected(s, expected))
          reason = "moving the feature's tetrahedra does not lower the genus by one";
        else if (!self_intersecting_pairs(s.mesh.vertices, s.mesh.triangles).empty())
          reason = "moving the feature's tetrahedra gives a self-intersecting surface";
        else if (encloses_differently(current_, static_cast<Index>(c), s))
          reason = "moving the feature's tetrahedra would enclose another component or free one";
        else
          next = std::move(s);
      } catch (const Error& e) {
        reason = std::string("moving the feature's tetrahedra leaves no valid surface: ") + e.what();
      }
    }
    if (!next) {
      round_refusals_.push_back({l.kind, l.component, round, l.length, reason});
      continue;
    }
    Removal r;
    r.method = SimplifyMethod::Volume;
    r.loop_source = source_[kNone];
    r.kind = l.kind;
    r.component = l.component;
    r.round = round;
    r.loop_length = l.length;
    r.cap_area = vr->new_area;
    r.loop_vertices = static_cast<Index>(l.vertices.size());
    r.vertices_added = vr->vertices_added;
    r.faces_added = vr->faces_added;
    r.cap = new_faces(current_.mesh, vr->mesh);
    result_.removed.push_back(r);
    for (const Index f : features.features[i].faces)
      for (const Index w : current_.mesh.triangles[f]) touched_.insert(w);
    --genus_[c];
    changed(c);
    ++removed_;
    break;
  }
  result_.seconds_checks += seconds_since(t0);
  if (!next) {
    // --method volume, or the last fallback: no surgery and no tet move of the round works.
    if (over_time())
      stop_early(std::string("--time-limit ") + short_number_text(*options_.time_limit) +
                 " s reached in round " + std::to_string(round));
    else
      stop_early("round " + std::to_string(round) + ": every eligible loop was refused");
    return Step::Stop;
  }
  fallback_ = kNone;
  say("round " + std::to_string(round) + ": removed 1 loop by moving tetrahedra, genus left " +
      std::to_string(genus_left()) + ", " + seconds_text(seconds_since(round_start)));
  current_ = std::move(*next);
  result_.rounds = round;
  return Step::Next;
}

}  // namespace htloops::detail
