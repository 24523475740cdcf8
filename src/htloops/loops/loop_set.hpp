// What an engine returns: per component, g handle and g tunnel loops as closed walks.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

enum class LoopKind { Handle, Tunnel };
inline const char* loop_kind_name(LoopKind k) { return k == LoopKind::Handle ? "handle" : "tunnel"; }

struct Loop {
  LoopKind kind = LoopKind::Handle;
  Index component = 0;
  std::vector<Index> vertices;  // input vertex ids; consecutive ones share an edge, last joins first
  double length = 0;
  double unshortened_length = 0;  // before shortening (the paper's loop, Refinement 1)
  double death = 0;             // filtration value of the killing triangle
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
  std::vector<Loop> loops;
};

struct LoopSet {
  std::vector<ComponentLoops> components;
  std::vector<Loop> all_loops() const;
};

}  // namespace htloops
