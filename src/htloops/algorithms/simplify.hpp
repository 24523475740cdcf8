// Topology simplification (section 6 of the HanTun paper, section 9 of DLS): remove chosen
// handles and tunnels by surgery along their loops. A handle is cut: the surface is split
// along its loop and both sides are capped with disks inside the solid. A tunnel is filled:
// the same split, with the disks spanning the tunnel outside. Each removal lowers the genus
// of its component by exactly one; the result is checked to be closed, manifold, oriented,
// of the expected genus and free of self-intersections (exact predicates, CGAL) before it
// is accepted. A removal that cannot be done validly is refused and named, never written.
#pragma once

#include <array>
#include <chrono>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/pipeline/loops_options.hpp"
#include "htloops/util/timer.hpp"

namespace htloops {

enum class SimplifyMethod {
  Surgery,  // cut along the loop, cap both sides (default)
  Volume,   // the papers' method: move the feature's tetrahedra to the other side
};

// Between a handle and a tunnel that cross, which goes: the shorter (the cheaper of cut and
// fill), or every handle (cut) or every tunnel (fill) first, each kind shortest first.
enum class SimplifyPrefer { Cheaper, Cut, Fill };

enum class SimplifyKinds { Both, Handles, Tunnels };

struct SimplifyOptions {
  SimplifyMethod method = SimplifyMethod::Surgery;
  double feature_ratio = 1.2;  // Volume: the features' sweep ratio (algorithms/features.hpp)
  // Surgery: when no loop of a round can be removed by surgery (even with the unshortened
  // loops), try the volume method on them before giving up.
  bool volume_fallback = true;
  // Surgery: take every round's loops from the surface alone (simple non-separating cycles,
  // no volume complex, no TetGen) instead of HanTun's. Otherwise they are the last resort.
  bool surface_loops = false;
  // Which kinds may be removed: both, or only handles (cut), or only tunnels (fill): the
  // CLI's --handles and --tunnels, Python's handles=True and tunnels=True.
  SimplifyKinds kinds = SimplifyKinds::Both;
  // Which loops may go, by the convention of LoopsOptions (pipeline/loops_options.hpp): an
  // empty limit is no limit, a given one means itself. Loops up to this length (absolute
  // units of the mesh, >= 0; infinity: any).
  std::optional<double> max_length;
  // And up to this fraction of the input surface's bounding-box diagonal (>= 0).
  std::optional<double> max_relative_length;
  // At most this many loops, the shortest first (>= 0).
  std::optional<int> count;
  // Remove until every component has genus 0; between a handle and a tunnel that cross,
  // the shorter loop is removed (the cheaper of cut and fill).
  bool genus0 = false;
  // The two copies of a loop vertex move this fraction of the way towards the centre of
  // their side's faces; the two caps are as far apart.
  double offset = 0.2;
  int max_rounds = 200;
  // Stop after this many seconds (> 0; empty: no limit): no new round starts, and a round
  // stops planning removals (what it planned is still checked). The surface so far is the
  // result.
  std::optional<double> time_limit;
  // When time_limit counts from (unset: when simplify starts); a volume's simplify sets it
  // to the voxel pass's start, so that the limit is the whole run's.
  std::optional<Clock::time_point> started;
  SimplifyPrefer prefer = SimplifyPrefer::Cheaper;
  // How the loops are found in each round (pipeline/run_engine.hpp): by default the linking
  // engine, as for `htloops loops` (no volume complex, so no TetGen run per round); only the
  // components a round changed are recomputed.
  LoopsOptions loops;
  std::function<void(const std::string&)> progress;
};

struct Removal {
  SimplifyMethod method = SimplifyMethod::Surgery;
  LoopKind kind = LoopKind::Handle;
  // Where the loop came from: "linking" or "hantun" (the engine's loops, shortened),
  // "linking-unshortened" or "hantun-unshortened" (not shortened), or "surface" (a simple
  // non-separating cycle of the surface found without a volume complex; its kind is the
  // side its valid cap lies on).
  std::string loop_source = "linking";
  Index component = 0;        // component of the input surface
  int round = 0;
  double loop_length = 0;
  double cap_area = 0;        // area of one of the two caps (Volume: of all new faces)
  Index loop_vertices = 0;
  Index vertices_added = 0;
  Index faces_added = 0;
  // The cap's geometry in the input's coordinates, for `simplify --write-volume`
  // (grid/label_repair.hpp): surgery, the surface between its two caps (the strip from the
  // loop on the surface to the ring, then the disk); the volume method, the new faces.
  std::vector<std::array<Point, 3>> cap;
};

struct Refusal {
  LoopKind kind = LoopKind::Handle;
  Index component = 0;
  int round = 0;
  double loop_length = 0;
  std::string reason;
};

struct SimplifyResult {
  // Surgery: vertices [0, #input) keep their ids, new ones follow. If the volume method
  // was used: vertices left on no face are dropped, and vertex_map gives each old id's new
  // one (-1: dropped); otherwise vertex_map is empty.
  TriangleMesh mesh;
  std::vector<Index> vertex_map;
  std::vector<int> genus_before;   // per component, in Surface::components order
  std::vector<int> genus_after;
  std::vector<Removal> removed;
  std::vector<Refusal> refused;    // the last refusal of each loop that was never removed
  // Loops of the input that were not removed and that no surgery touched: closed walks on
  // the output with the same vertex ids.
  std::vector<Loop> kept;
  int rounds = 0;
  std::vector<std::string> notes;  // why it stopped early, if it did
  // Whether it stopped before removing what was asked (a limit, or every loop refused), and
  // why; the mesh is still the valid surface of the last completed round.
  bool partial = false;
  std::string partial_reason;
  double seconds_loops = 0, seconds_surgery = 0, seconds_checks = 0;
};

// Removes the loops chosen by `options` in rounds: compute loops, pick the shortest eligible
// ones that are simple and pairwise apart (no edge joins two of them), operate, check, and
// recompute. Stops when no eligible loop is left, when `count` is reached or when every
// eligible loop was refused.
SimplifyResult simplify_topology(const Surface& surface, const std::string& name,
                                 const SimplifyOptions& options = {});

// Error(Usage) unless `options` says what to remove (genus0, count, max_length or
// max_relative_length), without contradicting itself (genus0 with count, or with only one
// kind), and every value is in its range; and validate(options.loops).
// Messages name the options as `spell` does (pipeline/loops_options.hpp).
void validate(const SimplifyOptions& options, const OptionSpeller& spell = {});

// `options` with max_relative_length turned into max_length on `input` (and then left out).
SimplifyOptions with_absolute_lengths(const Surface& input, SimplifyOptions options);

// The loops of `all` that `options` allows to be removed (kind, length; every one with
// genus0), shortest first; with prefer cut or fill, that kind first (each shortest first).
std::vector<size_t> eligible_loops(const std::vector<Loop>& all, const SimplifyOptions& options);

}  // namespace htloops
