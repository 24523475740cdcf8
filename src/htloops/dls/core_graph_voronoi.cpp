// The Voronoi complex of each side of the surface (section 5 of the DLS paper): the
// Delaunay cells of the samples numbered in a fixed order, the Voronoi vertices located
// inside or outside the surface, the Voronoi edges (rays routed beyond the surface) with
// their sides, and the Voronoi facets all of whose edges are on one side (optionally
// those the surface misses too). Separate from the collapse (core_graph_collapse.cpp): this
// is the part that asks CGAL, the collapse works on what it returns.
#include <algorithm>
#include <cmath>
#include <vector>

#include "htloops/core/vec.hpp"
#include "htloops/dls/core_graph_cgal.hpp"

namespace htloops::dls::detail {

DelaunayCells number_cells(const Delaunay& dt, Voronoi& vor) {
  DelaunayCells dc;
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    c->info() = static_cast<Index>(dc.cells.size());
    dc.cells.push_back(c);
  }
  dc.vertex.resize(dc.cells.size());
  for (size_t i = 0; i < dc.cells.size(); ++i)
    if (!dt.is_infinite(dc.cells[i])) dc.vertex[i] = vor.finite_cells++;
  for (size_t i = 0; i < dc.cells.size(); ++i)
    if (dt.is_infinite(dc.cells[i])) dc.vertex[i] = vor.finite_cells;
  return dc;
}

// The Voronoi vertices: circumcentres, and the side of the surface each lies on (the
// vertex at infinity is outside), counted in `out`.
void locate_voronoi_vertices(const Delaunay& dt, const DelaunayCells& dc, const SideOf& side_of,
                             Voronoi& vor, CoreGraphs& out) {
  const Index inf = vor.finite_cells;
  vor.centre.resize(inf);
  vor.side.assign(inf + 1, kNone);
  vor.side[inf] = kOutside;
  for (size_t i = 0; i < dc.cells.size(); ++i) {
    if (dc.vertex[i] == inf) continue;
    const KPoint c = dt.dual(dc.cells[i]);
    const Index v = dc.vertex[i];
    vor.centre[v] = to_point(c);
    if (!std::isfinite(c.x()) || !std::isfinite(c.y()) || !std::isfinite(c.z())) continue;
    const CGAL::Bounded_side b = side_of(c);
    vor.side[v] = b == CGAL::ON_BOUNDED_SIDE ? kInside : b == CGAL::ON_UNBOUNDED_SIDE ? kOutside : kNone;
    if (vor.side[v] == kInside) ++out.voronoi_inside;
    else if (vor.side[v] == kOutside) ++out.voronoi_outside;
    else ++out.voronoi_on_surface;
  }
}

namespace {

// The side of a Voronoi edge e (e.a finite), the dual of facet fi of cell fc: an edge
// between two vertices of one side is on it if its segment misses the surface; a ray from
// an outside vertex is outside if it reaches the routing sphere (e.exit) without crossing it.
void classify_voronoi_edge(VEdge& e, Delaunay::Cell_handle fc, int fi, const Voronoi& vor,
                           const std::vector<Point>& samples, const Tree& tree,
                           const Routing& routing) {
  const Index inf = vor.finite_cells;
  for (int k = 0, m = 0; k < 4; ++k)
    if (k != fi) e.tri[m++] = fc->vertex(k)->info();
  const int s = vor.side[e.a];
  if (e.b != inf && s != kNone && vor.side[e.b] == s) {
    const KPoint p(vor.centre[e.a][0], vor.centre[e.a][1], vor.centre[e.a][2]);
    const KPoint q(vor.centre[e.b][0], vor.centre[e.b][1], vor.centre[e.b][2]);
    if (p == q || !tree.do_intersect(KSegment(p, q))) e.side = s;
  } else if (e.b == inf && s == kOutside) {
    // A ray, perpendicular to the hull facet, away from the cell.
    const Point& p0 = samples[e.tri[0]];
    const Point& p1 = samples[e.tri[1]];
    const Point& p2 = samples[e.tri[2]];
    const Point& pi = samples[fc->vertex(fi)->info()];
    double u[3], w[3], d[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = p1[k] - p0[k];
      w[k] = p2[k] - p0[k];
    }
    d[0] = u[1] * w[2] - u[2] * w[1];
    d[1] = u[2] * w[0] - u[0] * w[2];
    d[2] = u[0] * w[1] - u[1] * w[0];
    const double dot = d[0] * (pi[0] - p0[0]) + d[1] * (pi[1] - p0[1]) + d[2] * (pi[2] - p0[2]);
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (len > 0) {
      for (double& x : d) x = (dot > 0 ? -x : x) / len;
      e.exit = routing.exit_point(vor.centre[e.a], d);
      const KPoint p(vor.centre[e.a][0], vor.centre[e.a][1], vor.centre[e.a][2]);
      const KPoint q(e.exit[0], e.exit[1], e.exit[2]);
      if (!tree.do_intersect(KSegment(p, q))) e.side = kOutside;
    }
  }
}

}  // namespace

// The Voronoi edges, one per Delaunay facet (between the Voronoi vertices of its two
// cells, the finite one first), with their sides. Returns the edge of facet i of cell c
// at 4 c + i.
std::vector<Index> voronoi_edges(const DelaunayCells& dc, const std::vector<Point>& samples,
                                 const Tree& tree, const Routing& routing, Voronoi& vor) {
  const Index inf = vor.finite_cells;
  std::vector<Index> edge_of(4 * dc.cells.size(), -1);
  for (size_t ci = 0; ci < dc.cells.size(); ++ci) {
    const auto c = dc.cells[ci];
    for (int i = 0; i < 4; ++i) {
      const auto nb = c->neighbor(i);
      if (static_cast<size_t>(nb->info()) < ci) continue;
      VEdge e;
      e.a = dc.vertex[ci];
      e.b = dc.vertex[nb->info()];
      Delaunay::Cell_handle fc = c;
      int fi = i;
      if (e.a == inf) {
        std::swap(e.a, e.b);
        fc = nb;
        fi = nb->index(c);
      }
      const Index id = static_cast<Index>(vor.edges.size());
      edge_of[4 * ci + i] = id;
      edge_of[4 * nb->info() + nb->index(c)] = id;
      if (e.a != inf) classify_voronoi_edge(e, fc, fi, vor, samples, tree, routing);
      vor.edges.push_back(e);
    }
  }
  return edge_of;
}

  // ring: the facet's Voronoi edges around it; ring_vertex[k]: the Voronoi vertex before
  // ring edge k.
bool FacetPierceTest::misses_surface(const std::vector<Index>& ring, const std::vector<Index>& ring_vertex) {
  const Index inf = vor_.finite_cells;
  const double far_t = far_t_;
  std::vector<Point>& polygon = polygon_;
  polygon.clear();
  const size_t m = ring.size();
  for (size_t k = 0; k < m; ++k) {
    const Index v = ring_vertex[k];
    if (v != inf) {
      polygon.push_back(vor_.centre[v]);
      continue;
    }
    // v is infinity: ring edge k-1 is the ray from a, ring edge k the ray to b.
    const VEdge& ra = vor_.edges[ring[(k + m - 1) % m]];
    const VEdge& rb = vor_.edges[ring[k]];
    if (ra.b != inf || rb.b != inf) return true;  // not a facet through infinity: keep as before
    const Point& a = vor_.centre[ra.a];
    const Point& b = vor_.centre[rb.a];
    Point da = sub(ra.exit, a), db = sub(rb.exit, b);
    const double la = norm(da), lb = norm(db);
    if (!(la > 0) || !(lb > 0)) return true;
    for (int i = 0; i < 3; ++i) {
      da[i] /= la;
      db[i] /= lb;
    }
    polygon.push_back({a[0] + far_t * da[0], a[1] + far_t * da[1], a[2] + far_t * da[2]});
    Point u = {da[0] + db[0], da[1] + db[1], da[2] + db[2]};
    const double lu = norm(u);
    if (lu > 1e-6) {
      polygon.push_back({(a[0] + b[0]) / 2 + far_t * u[0] / lu, (a[1] + b[1]) / 2 + far_t * u[1] / lu,
                         (a[2] + b[2]) / 2 + far_t * u[2] / lu});
    }
    polygon.push_back({b[0] + far_t * db[0], b[1] + far_t * db[1], b[2] + far_t * db[2]});
  }
  auto kp = [](const Point& p) { return KPoint(p[0], p[1], p[2]); };
  const KPoint p0 = kp(polygon[0]);
  for (size_t i = 1; i + 1 < polygon.size(); ++i) {
    const KPoint p1 = kp(polygon[i]), p2 = kp(polygon[i + 1]);
    if (CGAL::collinear(p0, p1, p2)) continue;  // its points are on the other triangles' sides
    if (tree_.do_intersect(KTriangle(p0, p1, p2))) return false;
  }
  return true;
}

namespace {

// The finite Delaunay edges, each as (its incident cell of smallest index, i < j), in
// cell order. Not CGAL's finite_edges iterator: it reports an edge at its incident cell of
// smallest *address* (the cells have no time stamps, so handles compare by pointer), and
// the cells' addresses follow the heap layout (ASLR, malloc tunables, earlier
// allocations). The facets' numbering and their rings' start and direction then did too,
// and the collapse breaks ties of (key, tie) by facet number and takes a facet's first
// free edge: the same input gave different core graphs and loops from run to run.
std::vector<Delaunay::Edge> finite_edges_in_cell_order(const Delaunay& dt,
                                                       const DelaunayCells& dc) {
  std::vector<Delaunay::Edge> finite_edges;
  for (size_t ci = 0; ci < dc.cells.size(); ++ci) {
    const Delaunay::Cell_handle c = dc.cells[ci];
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 4; ++j) {
        if (dt.is_infinite(c->vertex(i)) || dt.is_infinite(c->vertex(j))) continue;
        auto circ = dt.incident_cells(c, i, j);
        const auto done = circ;
        bool smallest = true;
        do {
          if (static_cast<size_t>(circ->info()) < ci) {
            smallest = false;
            break;
          }
        } while (++circ != done);
        if (smallest) finite_edges.emplace_back(c, i, j);
      }
  }
  return finite_edges;
}

}  // namespace

// The Voronoi facets (duals of finite Delaunay edges) of each side: those all of whose
// edges are on the side (and, with check_facets, that the surface misses), with their
// rings of edges, Euclidean ties and dual samples; the pierced ones counted in `out`.
void voronoi_facets(const Delaunay& dt, const DelaunayCells& dc, const std::vector<Index>& edge_of,
                    bool check_facets, FacetPierceTest& pierce, Voronoi& vor, CoreGraphs& out) {
  const Index inf = vor.finite_cells;
  std::vector<Index> ring_vertex;
  for (const Delaunay::Edge& de : finite_edges_in_cell_order(dt, dc)) {
    std::vector<Index> ring;
    ring_vertex.clear();
    int s = -1;
    bool ok = true;
    auto circ = dt.incident_cells(de), done = circ;
    do {
      const Delaunay::Cell_handle c = circ;
      ++circ;
      const Delaunay::Cell_handle c_next = circ;
      const Index e = edge_of[4 * static_cast<size_t>(c->info()) + static_cast<size_t>(c->index(c_next))];
      const VEdge& ve = vor.edges[e];
      if (ve.a == inf && ve.b == inf) continue;  // the two infinite cells of a hull edge
      if (ve.side == kNone || (s >= 0 && ve.side != s)) {
        ok = false;
        break;
      }
      s = ve.side;
      ring.push_back(e);
      ring_vertex.push_back(dc.vertex[static_cast<size_t>(c->info())]);
    } while (circ != done);
    if (!ok || s < 0 || ring.size() < 2) continue;
    if (check_facets && !pierce.misses_surface(ring, ring_vertex)) {
      ++(s == kInside ? out.inside : out.outside).facets_pierced;
      continue;
    }
    auto& F = vor.facets[s];
    F.edges.insert(F.edges.end(), ring.begin(), ring.end());
    F.begin.push_back(static_cast<Index>(F.edges.size()));
    const auto vp = de.first->vertex(de.second), vq = de.first->vertex(de.third);
    F.tie.push_back(std::sqrt(CGAL::to_double(CGAL::squared_distance(vp->point(), vq->point()))));
    F.ends.push_back({vp->info(), vq->info()});
  }
}

}  // namespace htloops::dls::detail
