// The linking engine: handle and tunnel loops without a volume complex.
//
// Per component of genus g: Erickson-Whittlesey candidate loops (shortest-path tree path +
// one edge + path back) from a few spread-out roots, each with its Z/2 class from the
// tree-cotree coordinates; the exact linking form V on 2g short independent candidates
// (linking/linking_form.hpp), whose left kernel is the handle space and right kernel the
// tunnel space (Alexander duality); then the shortest candidates greedily, independent
// within each space, and the existing shortening within the class. The certificate
// (V + V^T equals the intersection form, which is non-degenerate; rank V = g) is checked on
// every component; a component that fails it is computed by the HanTun engine.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "htloops/hantun/hantun.hpp"
#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

struct LinkingOptions {
  int threads = 2;       // roots and shortening in parallel; the result is the same for any
  bool shorten = true;   // shorten every loop within its class (topology/shorten.hpp)
  // Candidate roots per component with whole trees (>= 1); empty: as a work budget allows
  // (design.md).
  std::optional<int> roots;
  // Roots on and near the loops found, then select again (off: any basis will do, as for
  // classification).
  bool refine = true;
  // Skip the exact self-intersection test of each component: for callers that checked the
  // surface themselves (the linking form is only meaningful for an embedded surface).
  bool assume_embedded = false;
  // For tests of the fallback only: treat every certificate as failed.
  bool fail_certificates = false;
  // For a component whose certificate fails (and --engine linking's fallback).
  HantunOptions hantun;
  std::function<void(const std::string&)> progress;
};

LoopSet compute_loops_linking(const Surface& surface, const std::string& name,
                              const LinkingOptions& options = {});

// One component (an index into surface.components): what compute_loops_linking gives for it.
ComponentLoops compute_component_linking(const Surface& surface, Index component,
                                         const std::string& name, const LinkingOptions& options = {});

}  // namespace htloops
