// Which faces of a volume complex are surface triangles: a CSR table keyed by the smallest
// vertex of each triangle (a handful of entries per vertex), so a lookup is a short scan.
#pragma once

#include <algorithm>
#include <vector>

#include "htloops/core/types.hpp"
#include "htloops/complex/volume_complex.hpp"

namespace htloops {

// The face of tet `t` opposite its vertex i.
inline Triangle face_of_tet(const Tet& t, int i) {
  static constexpr int others[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  return {t[others[i][0]], t[others[i][1]], t[others[i][2]]};
}

inline Triangle sorted(Triangle t) {
  if (t[0] > t[1]) std::swap(t[0], t[1]);
  if (t[1] > t[2]) std::swap(t[1], t[2]);
  if (t[0] > t[1]) std::swap(t[0], t[1]);
  return t;
}

class SurfaceTriangleLookup {
 public:
  // `triangles` use vertex ids below num_vertices.
  SurfaceTriangleLookup(const std::vector<Triangle>& triangles, Index num_vertices)
      : num_vertices_(num_vertices), begin_(num_vertices + 1, 0), entries_(triangles.size()) {
    for (const Triangle& t : triangles) ++begin_[sorted(t)[0] + 1];
    for (Index v = 0; v < num_vertices; ++v) begin_[v + 1] += begin_[v];
    std::vector<Index> fill(begin_.begin(), begin_.end() - 1);
    for (size_t i = 0; i < triangles.size(); ++i) {
      const Triangle s = sorted(triangles[i]);
      entries_[fill[s[0]]++] = {s[1], s[2], static_cast<Index>(i)};
    }
  }
  // Index of the surface triangle with these vertices (any order), or -1.
  Index find(const Triangle& t) const {
    const Triangle s = sorted(t);
    if (s[2] >= num_vertices_) return -1;
    for (Index j = begin_[s[0]]; j < begin_[s[0] + 1]; ++j)
      if (entries_[j][0] == s[1] && entries_[j][1] == s[2]) return entries_[j][2];
    return -1;
  }

 private:
  Index num_vertices_;
  std::vector<Index> begin_;
  std::vector<std::array<Index, 3>> entries_;
};

}  // namespace htloops
