// The HanTun engine (Dey, Li, Sun, Cohen-Steiner 2008): per component of genus g > 0, a
// volume complex, then persistence pairing of the surface against the inside and against
// the outside.
#pragma once

#include <functional>
#include <string>

#include "htloops/loops/loop_set.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/volume/volume_complex.hpp"

namespace htloops {

struct HantunOptions {
  VolumeOptions volume;
  int threads = 2;  // the inside and outside pairings run side by side
  // Progress messages for the CLI (the library itself prints nothing).
  std::function<void(const std::string&)> progress;
};

LoopSet compute_loops_hantun(const Surface& surface, const std::string& name,
                             const HantunOptions& options = {});

}  // namespace htloops
