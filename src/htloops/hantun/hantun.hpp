// The HanTun engine (Dey, Li, Sun, Cohen-Steiner 2008): per component of genus g > 0, a
// volume complex, then persistence pairing of the surface against the inside and against
// the outside.
#pragma once

#include <functional>
#include <string>

#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/complex/volume_complex.hpp"

namespace htloops {

struct ComponentMesh;

struct HantunOptions {
  ComplexOptions volume;
  int threads = 2;  // geodesic searches in parallel; the inside and outside pairings side by side
  // Refinement 2: inside and outside simplices enter in increasing geodesic size (else in
  // the order of the tetrahedralization).
  bool geodesic_order = true;
  // Refinement 1: output the first loop met during a reduction that lies on the surface
  // (else the fully reduced one, as in the paper's section 5.1; slower).
  bool first_surface_loop = true;
  // Beyond the paper: shorten every loop within its homology class (topology/shorten.hpp).
  bool shorten = true;
  // Geodesic sizes are computed up to this fraction of the component's bounding-box
  // diagonal (or 8 mean edge lengths, if less) first, and the radius doubled while a
  // pairing needs larger ones.
  double initial_radius = 1.0 / 16;
  // ... up to this fraction at most. Edges beyond it enter after all others, in order of
  // a lower bound of their geodesic size (Euclidean or landmark).
  double max_radius = 1.0 / 4;
  // ... and while the work of the steps after the first (which answers the many short
  // pairs in time linear in the surface) stays under this many settled vertices per
  // surface vertex (a step runs only if its cost, predicted from a sample of its source
  // vertices, fits).
  double geodesic_budget = 100;
  // If set, builds each component's volume complex instead of TetGen (iso-surfaces:
  // complex/grid_complex.hpp). Arguments: the component and its name for messages.
  std::function<VolumeComplex(const ComponentMesh&, const std::string&)> volume_builder;
  // Progress messages for the CLI (the library itself prints nothing).
  std::function<void(const std::string&)> progress;
};

// One component (of genus > 0 or not) by HanTun.
ComponentLoops compute_component_hantun(const Surface& surface, Index component,
                                        const std::string& name, const HantunOptions& options);

LoopSet compute_loops_hantun(const Surface& surface, const std::string& name,
                             const HantunOptions& options = {});

}  // namespace htloops
