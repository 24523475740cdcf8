// Which triangles of a fixed mesh meet a box (CGAL's AABB tree, exact predicates): for
// testing many local changes of one large surface (simplify's caps) against only the
// triangles near each change.
#pragma once

#include <memory>
#include <vector>

#include "htloops/core/box.hpp"
#include "htloops/core/types.hpp"

namespace htloops {

class TriangleIndex {
 public:
  // Indexes `triangles` over `points` (both are copied into the index's own structure; the
  // mesh may change afterwards, the index answers for the mesh as it was).
  TriangleIndex(const std::vector<Point>& points, const std::vector<Triangle>& triangles);
  ~TriangleIndex();
  TriangleIndex(const TriangleIndex&) = delete;
  TriangleIndex& operator=(const TriangleIndex&) = delete;

  // The triangles that meet the closed box `box`, in increasing order: every triangle that
  // meets anything inside the box is among them.
  std::vector<Index> meeting(const Box& box) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace htloops
