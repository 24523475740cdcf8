// htloops: handle and tunnel loops of closed triangle surfaces in R^3.
//
// The library's entry points. A mesh is given as plain arrays (vertex coordinates, faces as
// vertex ids) or as a TriangleMesh; it is validated (closed, manifold, oriented, embedded:
// htloops::Error names the first problem and where, its kind() is the CLI's exit code),
// and every connected component of genus g gets g handle and g tunnel loops.
//
//   #include <htloops/htloops.hpp>
//   htloops::LoopsResult r = htloops::compute_loops(V, F);   // V: 3n doubles, F: 3m ids
//   for (const htloops::Loop& l : r.loops) ... l.kind, l.component, l.vertices, l.length
//
// Every default is the library's (LoopsOptions and the others below); `htloops` the command
// only parses its options into these structs and prints what comes back, so the same
// options give the same loops from the CLI, from C++ and from Python.
//
// Results hold the answer; Diagnostics (optional) what it took: timings, warnings, each
// component's engine telemetry (volume complex, linking-form certificate) and the validated
// surface the loops walk on.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "htloops/algorithms/features.hpp"
#include "htloops/algorithms/simplify.hpp"
#include "htloops/algorithms/simplify_iso.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/core/types.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/read_mesh.hpp"  // read_mesh(path): OFF, OBJ, PLY, STL
#include "htloops/io/scalar_volume.hpp"
#include "htloops/algorithms/classify.hpp"
#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/pipeline/loops_options.hpp"

namespace htloops {

// The version of the library (CMake's project version), e.g. "0.2.0".
const char* version();

// A mesh from plain row-major arrays: `vertices` holds 3 coordinates per vertex, `faces` 3
// vertex ids per triangle. Error(Malformed) if a length is not a multiple of 3,
// Error(IndexOutOfRange) for an id outside [0, #vertices), Error(NonFinite) for NaN or inf.
TriangleMesh make_mesh(std::span<const double> vertices, std::span<const std::int64_t> faces,
                       const std::string& name = "mesh");

struct ComponentInfo {
  Index id = 0;  // components are numbered by their smallest vertex id
  int genus = 0;
  Index vertices = 0, edges = 0, triangles = 0;
};

struct LoopsResult {
  std::vector<ComponentInfo> components;
  // Per component its g handle loops, then its g tunnel loops; components in order.
  // Loop::vertices are input vertex ids (a closed walk: the last joins the first).
  std::vector<Loop> loops;
};

struct Diagnostics {
  std::string engine;                      // the engine that ran: "linking", "hantun", "dls"
  std::vector<std::string> warnings;       // also given to LoopsOptions::warning as they happen
  std::map<std::string, double> seconds;   // per stage ("iso_surface", "validate", "loops")
  Surface surface;  // the validated surface (triangles possibly re-wound; loops walk on it)
  LoopSet detail;   // per component: the engine's telemetry and its loops
  IsoStats iso;     // iso-surface inputs only
};

// The handle and tunnel loops of every component.
LoopsResult compute_loops(TriangleMesh mesh, const LoopsOptions& options = {},
                          Diagnostics* diagnostics = nullptr);
LoopsResult compute_loops(std::span<const double> vertices, std::span<const std::int64_t> faces,
                          const LoopsOptions& options = {}, Diagnostics* diagnostics = nullptr);
// ... of a surface validated already (validate_surface; after repair_mesh, say).
LoopsResult compute_loops(Surface surface, const LoopsOptions& options = {},
                          Diagnostics* diagnostics = nullptr);
// ... of the iso-surface of a scalar volume (grid/iso_surface.hpp); the loops' vertex ids
// index Diagnostics::surface.mesh.vertices (so ask for diagnostics to use them).
// Error(Empty) when no voxel is on the other side of iso.
LoopsResult compute_loops_iso(const ScalarVolume& volume, const IsoOptions& iso,
                              const LoopsOptions& options = {},
                              Diagnostics* diagnostics = nullptr);

struct ClassifyOptions {
  // The subspaces a loop is classified against: HanTun's or the linking form's (both exact;
  // any basis of them will do, so they are computed with their fastest settings).
  Engine engine = Engine::Hantun;
  int threads = 2;
  std::string name = "mesh";
  std::function<void(const std::string&)> progress;
};
// Each of `loops` (closed walks of input vertex ids along mesh edges) as handle, tunnel or
// neither (over Z/2). Error(Malformed) names a loop that is not a closed walk on one component.
std::vector<LoopClass> classify_loops(TriangleMesh mesh, const std::vector<std::vector<Index>>& loops,
                                      const ClassifyOptions& options = {},
                                      Diagnostics* diagnostics = nullptr);
// ... on a surface validated already (after repair_mesh, say; so the overloads below).
std::vector<LoopClass> classify_loops(Surface surface, const std::vector<std::vector<Index>>& loops,
                                      const ClassifyOptions& options = {},
                                      Diagnostics* diagnostics = nullptr);

struct FeaturesResult {
  LoopsResult loops;
  FeatureSet features;  // one per loop, in LoopsResult::loops order
};
// The handle and tunnel features (the region around each loop, algorithms/features.hpp).
FeaturesResult compute_features(TriangleMesh mesh, const FeatureOptions& features = {},
                                const LoopsOptions& loops = {},
                                Diagnostics* diagnostics = nullptr);
FeaturesResult compute_features(Surface surface, const FeatureOptions& features = {},
                                const LoopsOptions& loops = {},
                                Diagnostics* diagnostics = nullptr);
// ... of loops found already (as LoopsResult::loops; a component < 0 is that of the loop's
// first vertex, a length <= 0 the walk's own). Error(Malformed) names a loop that is not a
// closed walk along edges of its component.
FeaturesResult compute_features(Surface surface, const std::vector<Loop>& loops,
                                const FeatureOptions& features = {},
                                Diagnostics* diagnostics = nullptr);

// Removes handles and tunnels as SimplifyOptions says (algorithms/simplify.hpp); SimplifyResult
// holds the new mesh.
SimplifyResult simplify_topology(TriangleMesh mesh, const SimplifyOptions& options = {},
                                 Diagnostics* diagnostics = nullptr);
SimplifyResult simplify_topology(Surface surface, const SimplifyOptions& options = {},
                                 Diagnostics* diagnostics = nullptr);

// ... of the iso-surface of a scalar volume, as `htloops simplify VOLUME --iso T` does: the
// voxel pass first, then surgery on what it leaves, and with what.label_map the volume whose
// iso-surface has the simplified topology (algorithms/simplify_iso.hpp). IsoSimplifyResult::surface
// is the surface surgery started from (Diagnostics::surface stays empty). Error(Empty) when
// no voxel is on the other side of iso.
IsoSimplifyResult simplify_topology_iso(const ScalarVolume& volume, const IsoOptions& iso,
                                        const SimplifyOptions& options = {},
                                        const IsoSimplifyOptions& what = {},
                                        Diagnostics* diagnostics = nullptr);

}  // namespace htloops
