#include "htloops/mesh/triangle_index.hpp"

#include <algorithm>
#include <iterator>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace htloops {

// CGAL's AABB tree over the triangles. A query reports the triangles that meet the box
// (exact predicates), a subset of those whose bounding boxes meet it; any triangle that
// meets a triangle inside the box is among them.
struct TriangleIndex::Tree {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Triangles = std::vector<K::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
  using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Triangles triangles;
  AabbTree tree;
};

TriangleIndex::TriangleIndex(const std::vector<Point>& points, const std::vector<Triangle>& triangles)
    : tree_(std::make_unique<Tree>()) {
  auto point = [&](Index v) { return Tree::K::Point_3(points[v][0], points[v][1], points[v][2]); };
  tree_->triangles.reserve(triangles.size());
  for (const Triangle& t : triangles) tree_->triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.build();
}

TriangleIndex::~TriangleIndex() = default;

std::vector<Index> TriangleIndex::meeting(const Box& box) const {
  std::vector<Tree::Triangles::const_iterator> hits;
  const CGAL::Bbox_3 query(box.lo[0], box.lo[1], box.lo[2], box.hi[0], box.hi[1], box.hi[2]);
  tree_->tree.all_intersected_primitives(query, std::back_inserter(hits));
  std::vector<Index> out;
  out.reserve(hits.size());
  for (const auto& it : hits) out.push_back(static_cast<Index>(it - tree_->triangles.cbegin()));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace htloops
