// Handle and tunnel features (section 6 of the HanTun paper, section 9 of DLS): the region
// of the surface around each loop, swept from the loop on both sides by multi-source
// Dijkstra until the wave front grows longer than `ratio` times the loop.
#pragma once

#include <vector>

#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

struct FeatureOptions {
  double ratio = 1.2;  // as both papers
};

struct Feature {
  Index loop = 0;                 // index into LoopSet::all_loops()
  LoopKind kind = LoopKind::Handle;
  Index component = 0;
  std::vector<Index> faces;       // input triangle ids
  double area = 0;
  double loop_length = 0;
  double radius[2] = {0, 0};      // how far the sweep went on each side
};

struct FeatureSet {
  std::vector<Feature> features;
  std::vector<Index> face_label;  // per input triangle: feature index, or -1
};

// One feature per loop. Where features overlap, a face keeps the feature whose loop is
// closest to it (ties: the lower index).
FeatureSet compute_features(const Surface& surface, const LoopSet& loops,
                            const FeatureOptions& options = {});

}  // namespace htloops
