// How the DLS engine collapses its Voronoi complexes to core graphs (dls/core_graph.hpp).
#pragma once

#include <string>

#include "htloops/core/errors.hpp"

namespace htloops::dls {

// The order in which free facets are collapsed. Geodesic (the paper's medial geodesic
// function, Dey and Sun 2006): the geodesic distance on the surface's edge graph between
// the surface vertices of the facet's dual Delaunay edge, by one A* per distinct pair
// guided by the larger of the Euclidean and the landmark lower bound. The same values by
// A* guided by the Euclidean distance only (GeodesicEuclideanAStar) or by one Dijkstra per
// source vertex settling all its partners (GeodesicDijkstra) are kept for comparison.
// Euclidean: the length of the dual Delaunay edge (a lower bound of the geodesic one).
enum class CollapseOrder { Geodesic, GeodesicEuclideanAStar, GeodesicDijkstra, Euclidean };

inline const char* collapse_order_name(CollapseOrder order) {
  switch (order) {
    case CollapseOrder::Geodesic: return "geodesic";
    case CollapseOrder::GeodesicEuclideanAStar: return "geodesic-euclidean-astar";
    case CollapseOrder::GeodesicDijkstra: return "geodesic-dijkstra";
    case CollapseOrder::Euclidean: return "euclidean";
  }
  return "?";
}

// "geodesic", "geodesic-euclidean-astar", "geodesic-dijkstra" or "euclidean"; else Error(Usage).
inline CollapseOrder parse_collapse_order(const std::string& name) {
  for (CollapseOrder o : {CollapseOrder::Geodesic, CollapseOrder::GeodesicEuclideanAStar,
                          CollapseOrder::GeodesicDijkstra, CollapseOrder::Euclidean})
    if (name == collapse_order_name(o)) return o;
  throw Error(ErrorKind::Usage, "unknown dls collapse order '" + name + "'");
}

}  // namespace htloops::dls
