#include "htloops/algorithms/simplify_iso.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <vector>

namespace htloops {

namespace {
int sum(const std::vector<int>& g) {
  int total = 0;
  for (const int x : g) total += x;
  return total;
}
}  // namespace

int IsoSimplifyResult::genus_before() const {
  return sum(pass ? pass->genus_before : surgery.genus_before);
}
int IsoSimplifyResult::genus_after() const { return sum(surgery.genus_after); }
int IsoSimplifyResult::removed() const {
  return (pass ? pass->cuts + pass->fills : 0) + static_cast<int>(surgery.removed.size());
}

IsoSimplifyResult simplify_iso(const ScalarVolume& volume, const IsoOptions& iso, Surface surface,
                               SimplifyOptions options, const IsoSimplifyOptions& what,
                               const std::string& name) {
  validate(options);
  IsoSimplifyResult out;
  options = with_absolute_lengths(surface, options);  // on the input's iso-surface
  const ScalarVolume* grid = &volume;  // the volume surgery's surface is the iso-surface of
  if (!options.started) options.started = Clock::now();
  if (what.voxel_pass && options.method == SimplifyMethod::Surgery) {
    out.pass = voxel_pass(volume, iso, options, name);
    surface = std::move(out.pass->surface);
    grid = &out.pass->volume;
    if (options.count) options.count = std::max(0, *options.count - out.pass->cuts - out.pass->fills);
  }
  out.surface = std::move(surface);
  out.surgery = simplify_topology(out.surface, name, options);
  if (what.label_map) {
    std::map<Index, Index> component_index;  // removals name components by id
    for (size_t c = 0; c < out.surface.components.size(); ++c)
      component_index[out.surface.components[c].id] = static_cast<Index>(c);
    std::vector<LabelCap> caps;
    for (const Removal& r : out.surgery.removed)
      caps.push_back({r.kind == LoopKind::Handle, &r.cap, component_index.at(r.component)});
    // A removal the grid cannot carry is left out of the label map (which keeps that
    // handle or tunnel, and says so), rather than losing the whole run's result.
    LabelRepairOptions lo;
    lo.drop_failing = true;
    out.label_map = repair_labels(*grid, iso, caps, out.surgery.genus_before, name, lo);
  }
  return out;
}

}  // namespace htloops
