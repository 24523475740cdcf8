// What an engine returns: per component, g handle and g tunnel loops as closed walks.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

enum class LoopKind { Handle, Tunnel };
inline const char* loop_kind_name(LoopKind k) { return k == LoopKind::Handle ? "handle" : "tunnel"; }

// What a given loop is found to be (classify): a handle loop, a tunnel loop or neither.
enum class LoopClassKind { Handle, Tunnel, Neither };
inline const char* loop_class_name(LoopClassKind k) {
  return k == LoopClassKind::Handle ? "handle" : k == LoopClassKind::Tunnel ? "tunnel" : "neither";
}

struct Loop {
  LoopKind kind = LoopKind::Handle;
  Index component = 0;
  std::vector<Index> vertices;  // input vertex ids; consecutive ones share an edge, last joins first
  double length = 0;
  double unshortened_length = 0;  // before shortening (the paper's loop, Refinement 1)
  double death = 0;             // filtration value of the killing triangle
};

// What the linking engine did on a component (linking/linking_engine.hpp): its certificate and
// the sizes of its work.
struct LinkingSummary {
  bool used = false;            // the component went through the linking engine
  bool certified = false;       // every check below passed
  bool form_matches = false;    // V + V^T equals the intersection form on the basis
  int rank_omega = 0;           // rank of the intersection form (must be 2g)
  int rank_v = 0;               // rank of V (must be g)
  int roots = 0;                // candidate roots
  Index candidate_classes = 0;  // distinct nonzero classes among the candidates
  int completed = 0;            // loops that no candidate gave, made from basis cycles
  int directions_tried = 0;     // projection directions (the others were degenerate)
  std::int64_t union_edges = 0, far_tests = 0, far_crossings = 0, near_tests = 0;
  std::string fallback;         // why the component was computed by HanTun instead, or empty
};

struct ComponentLoops {
  Index component = 0;
  int genus = 0;
  Index vertices = 0, edges = 0, triangles = 0;
  // Volume complex (empty for genus 0, which needs none).
  std::string volume_method;
  int volume_attempts = 0;
  double volume_prefaulted_mb = 0;  // VolumeComplex::prefaulted_bytes
  Index volume_points = 0, volume_tets = 0, steiner_points = 0;
  Index inside_tets = 0, outside_tets = 0;
  Index inside_triangles = 0, outside_triangles = 0;
  Index inside_reduced = 0, outside_reduced = 0;
  int geodesic_rounds = 0;      // 0: no geodesic order
  double geodesic_radius = 0;   // the last radius up to which sizes were computed
  std::vector<std::string> notes;
  std::string delaunay_fallback;  // why the Delaunay path was tried and not taken, or empty
  std::map<std::string, double> seconds;  // per stage
  LinkingSummary linking;
  std::vector<Loop> loops;
};

// The counts of component c of a validated surface, with no loops yet (every engine's start).
struct SurfaceComponent;
ComponentLoops component_counts(const SurfaceComponent& sc, Index c);

struct LoopSet {
  std::vector<ComponentLoops> components;
  std::vector<Loop> all_loops() const;
};

// The loops of components 0 .. count-1, each by `one` (an engine's per-component run).
LoopSet each_component(Index count, const std::function<ComponentLoops(Index)>& one);

}  // namespace htloops
