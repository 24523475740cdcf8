// The library's policy for finding loops on a validated surface: which engine, which
// volume complex for HanTun (the Delaunay path first for meshes, the grid or TetGen for
// iso-surfaces), the engines' own options from LoopsOptions. Every caller that needs loops
// (the facade, classify, features, simplify's rounds) goes through here, so they behave as
// `htloops loops` does.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/pipeline/loops_options.hpp"

namespace htloops {

struct IsoGrid;

// The engine options that `options` stands for. `grid` (may be null) is the grid of an
// iso-surface input, for its volume complexes. Warnings go to options.warning and, if
// given, to `warnings`.
EngineOptions engine_options(const LoopsOptions& options, const IsoGrid* grid,
                             std::vector<std::string>* warnings);

// The loops of every component of `surface` by options.engine. Error(Usage) for a choice
// that cannot apply (the grid complex without a grid; DLS in a build without it).
LoopSet run_engine(const Surface& surface, const LoopsOptions& options, const IsoGrid* grid,
                   std::vector<std::string>* warnings);

// As run_engine, but only the components c with wanted(c) get loops; the others get their
// counts and no loops (for callers that keep the loops of components that did not change,
// as simplify's rounds do). Not for Dls, which computes every component at once
// (Error(Usage)).
LoopSet run_engine_on(const Surface& surface, const LoopsOptions& options, const IsoGrid* grid,
                      std::vector<std::string>* warnings,
                      const std::function<bool(Index)>& wanted);

// Loops that span the handle and the tunnel spaces of every component, by `engine`
// (Hantun or Linking) with its fastest settings: any basis will do for classification.
LoopSet reference_loops(const Surface& surface, const std::string& name, Engine engine,
                        int threads, const std::function<void(const std::string&)>& progress);

}  // namespace htloops
