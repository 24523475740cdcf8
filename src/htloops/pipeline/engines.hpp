// The engines that find loops on a closed surface, and the one call that runs either of the
// two that work on any surface (HanTun, linking) per component. The DLS engine needs the
// whole surface and a graph-retractable one; run_engine (pipeline/run_engine.hpp) runs all
// three.
#pragma once

#include <string>

#include "htloops/hantun/hantun.hpp"
#include "htloops/linking/linking_engine.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/topology/loop_set.hpp"

namespace htloops {

// The engines that find loops: Hantun and Linking on any closed surface (behind
// compute_loops below), Dls on graph-retractable ones (dls/generate.hpp; the facade,
// pipeline/run_engine.hpp, runs all three).
enum class Engine { Hantun, Linking, Dls };
// The library's default for `htloops loops` and `features` (docs/design.md, "The linking
// engine": it passes the referee on every shared mesh, its loops are no longer, it is faster).
constexpr Engine kDefaultEngine = Engine::Linking;
const char* engine_name(Engine e);
Engine parse_engine(const std::string& name);  // "hantun", "linking" or "dls"; else Error(Usage)

struct EngineOptions {
  Engine engine = kDefaultEngine;
  HantunOptions hantun;    // also the linking engine's fallback
  LinkingOptions linking;  // its `hantun` is taken from above
};

// Hantun or Linking (Error(Usage) for Dls, which is not below this layer).
// Components whose triangles cross each other bound no solid together, and each engine sees
// one component at a time: every pair whose bounding boxes meet (a sweep along x) and one of
// which has a genus above 0 (two spheres get no loops either way) is tested
// for crossing triangles near the smaller one (exact); the first crossing is refused,
// Error(SelfIntersection) "<name> (components a and b): surface intersects itself: ...".
// compute_loops calls it (unless the options assume an embedded surface), and run_engine for dls.
void refuse_crossing_components(const Surface& surface, const std::string& name);

LoopSet compute_loops(const Surface& surface, const std::string& name,
                      const EngineOptions& options);
// The same for one component (an index into surface.components): what compute_loops gives
// for it, since every engine treats each component on its own.
ComponentLoops compute_component(const Surface& surface, Index component, const std::string& name,
                                 const EngineOptions& options);

}  // namespace htloops
