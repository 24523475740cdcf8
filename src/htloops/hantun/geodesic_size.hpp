// Geodesic sizes of the edges of a volume complex (section 5.2 of the HanTun paper): the
// shortest-path distance, along the surface's edge graph, between the endpoints' closest
// surface vertices (a surface vertex is its own; for a box corner or Steiner point the
// closest surface vertex by Euclidean distance stands in for the closest surface point).
//
// Only sizes up to `radius` are computed exactly; larger ones come back as +infinity.
// The pairing only looks at a prefix of the filtration, so a run whose g-th killing
// triangle has a finite size is exactly the run with all sizes known (see docs/design.md).
#pragma once

#include <functional>
#include <vector>

#include "htloops/mesh/component_mesh.hpp"
#include "htloops/complex/skeleton.hpp"

namespace htloops {

struct GeodesicSizeStats {
  Index queries = 0;          // distinct surface vertex pairs asked for in this call
  Index searched = 0;         // of them, searched in this call (the others were known)
  Index sources = 0;          // Dijkstra runs in this call
  std::int64_t settled = 0;   // vertices settled over these runs
  Index beyond_radius = 0;    // wanted pairs whose distance exceeds the radius
};

// What geodesic sizes need from the surface alone: its edge graph and landmark distance
// fields (32 full Dijkstra runs from farthest-point samples). It needs no volume complex,
// so it can be built while the complex is (the pipeline does so while TetGen runs).
class SurfaceDistances {
 public:
  explicit SurfaceDistances(const ComponentMesh& mesh, int landmarks = 32);
  ~SurfaceDistances();
  SurfaceDistances(const SurfaceDistances&) = delete;
  SurfaceDistances& operator=(const SurfaceDistances&) = delete;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  Impl* impl_;
};

// Computes geodesic sizes of skeleton edges incrementally: each call with a larger radius
// searches only the vertex pairs that were beyond the previous radius, and skips pairs
// whose lower bound (Euclidean, or from 32 landmark distance fields) exceeds the radius.
class GeodesicSizer {
 public:
  // `distances`, if given, must be of `mesh` and outlive the sizer; else it is built here.
  GeodesicSizer(const ComponentMesh& mesh, const VolumeComplex& complex,
                const Skeleton& skeleton, int threads,
                const SurfaceDistances* distances = nullptr);
  ~GeodesicSizer();
  // Searches the sizes of the skeleton edges with want[e] != 0 up to `radius`: afterwards
  // known_sizes has them exact up to it. Deterministic for any number of threads.
  // With `go_on`, a sample is searched first: the pairs of every k-th source vertex among
  // those with pairs to search (k = sample_stride(sources)). go_on(what the sample did,
  // sources in all) says whether the others are searched too. Returns false if it said
  // no; the sample's sizes are kept either way, and `stats` says what was searched.
  using SampleCheck = std::function<bool(const GeodesicSizeStats& sample, Index sources)>;
  bool search(const std::vector<char>& want, double radius, GeodesicSizeStats* stats = nullptr,
              const SampleCheck& go_on = {});
  // k for a step with `sources` source vertices: sources / 256, from 2 to 16 (1 for one).
  static Index sample_stride(Index sources);
  // The sizes known so far of `want`'s edges (others 0), +infinity where not known.
  std::vector<double> known_sizes(const std::vector<char>& want) const;
  // How many vertex pairs a call search(want, radius) would search (no search is done).
  Index pairs_to_search(const std::vector<char>& want, double radius) const;
  // The best known lower bound of the edge's size: exact if known, else the largest of the
  // Euclidean distance, the landmark bound and the radius searched so far.
  double lower_bound(Index edge) const;

 private:
  struct Impl;
  Impl* impl_;
};

// For every point of the complex, its closest surface vertex (itself for surface vertices).
std::vector<Index> closest_surface_vertex(const ComponentMesh& mesh, const VolumeComplex& complex);

}  // namespace htloops
