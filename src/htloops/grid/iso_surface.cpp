// Marching tetrahedra on the Kuhn subdivision of the padded grid; see iso_surface.hpp.
#include "htloops/grid/iso_surface.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "htloops/core/errors.hpp"
#include "htloops/core/vec.hpp"

namespace htloops {
namespace {

// The 6 Kuhn tets of a cube: monotone paths 0 -> e_a -> e_a + e_b -> (1,1,1), corners as
// bit sets (bit 0 = +x, bit 1 = +y, bit 2 = +z).
constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                             {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

using Vec = Point;

class Extractor {
 public:
  Extractor(const ScalarVolume& v, const IsoOptions& o) : vol_(v), opt_(o) {
    for (int d = 0; d < 3; ++d) p_[d] = v.dims[d] + 2;
    if (p_[0] * p_[1] * p_[2] > std::numeric_limits<std::int64_t>::max() / 8)
      throw Error(ErrorKind::Malformed, "volume too large");
    inside_.assign(static_cast<std::size_t>(p_[0] * p_[1] * p_[2]), 0);
    for (std::int64_t k = 0; k < v.dims[2]; ++k)
      for (std::int64_t j = 0; j < v.dims[1]; ++j)
        for (std::int64_t i = 0; i < v.dims[0]; ++i) {
          const double x = v.values[v.index(i, j, k)];
          const bool in = opt_.inside_above ? x >= opt_.iso : x < opt_.iso;
          inside_[pidx(i + 1, j + 1, k + 1)] = in ? 1 : 0;
          stats_.inside_points += in ? 1 : 0;
        }
    const std::size_t layer = static_cast<std::size_t>(p_[0] * p_[1] * 7);
    ids_[0].assign(layer, -1);
    ids_[1].assign(layer, -1);
    const auto& m = v.direction;
    const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                       m[2] * (m[3] * m[7] - m[4] * m[6]);
    flip_ = det < 0;
  }

  TriangleMesh run() {
    for (std::int64_t k = 0; k + 1 < p_[2]; ++k) {
      std::fill(ids_[(k + 1) & 1].begin(), ids_[(k + 1) & 1].end(), -1);
      for (std::int64_t j = 0; j + 1 < p_[1]; ++j)
        for (std::int64_t i = 0; i + 1 < p_[0]; ++i) cube(i, j, k);
    }
    mesh_.format = "iso";
    mesh_.source_face.resize(mesh_.triangles.size());
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
      mesh_.source_face[t] = static_cast<Index>(t);
    mesh_.source_line.assign(mesh_.triangles.size(), 0);
    if (flip_)
      for (Triangle& t : mesh_.triangles) std::swap(t[1], t[2]);
    return std::move(mesh_);
  }

  IsoStats stats() const { return stats_; }
  std::vector<std::int64_t> take_vertex_edges() { return std::move(vertex_edge_); }

 private:
  std::size_t pidx(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>(i + p_[0] * (j + p_[1] * k));
  }
  bool real(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return i >= 1 && j >= 1 && k >= 1 && i <= vol_.dims[0] && j <= vol_.dims[1] &&
           k <= vol_.dims[2];
  }
  double value(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return vol_.values[vol_.index(i - 1, j - 1, k - 1)];
  }

  // Where the surface crosses the edge from corner u to corner v (u a subset of v) of the
  // cube at (i, j, k), as a fraction of the edge from u.
  double crossing(std::int64_t i, std::int64_t j, std::int64_t k, int u, int v) const {
    const std::int64_t ai = i + (u & 1), aj = j + ((u >> 1) & 1), ak = k + ((u >> 2) & 1);
    const std::int64_t bi = i + (v & 1), bj = j + ((v >> 1) & 1), bk = k + ((v >> 2) & 1);
    if (!real(ai, aj, ak) || !real(bi, bj, bk)) return 0.5;
    const double fa = value(ai, aj, ak), fb = value(bi, bj, bk);
    const double t = (opt_.iso - fa) / (fb - fa);  // fa != fb: they are on different sides
    return std::clamp(t, 0.01, 0.99);
  }

  Index vertex(std::int64_t i, std::int64_t j, std::int64_t k, int u, int v, double t) {
    const int d = v & ~u;
    const std::int64_t bi = i + (u & 1), bj = j + ((u >> 1) & 1), bk = k + ((u >> 2) & 1);
    Index& id = ids_[bk & 1][static_cast<std::size_t>((bi + p_[0] * bj) * 7 + (d - 1))];
    if (id >= 0) return id;
    if (mesh_.vertices.size() >= static_cast<std::size_t>(std::numeric_limits<Index>::max()))
      throw Error(ErrorKind::Malformed, "iso-surface has too many vertices");
    id = static_cast<Index>(mesh_.vertices.size());
    vertex_edge_.push_back(static_cast<std::int64_t>(pidx(bi, bj, bk)) * 7 + (d - 1));
    // Unpadded index coordinates, then world coordinates.
    const Vec x = {static_cast<double>(bi - 1) + t * (d & 1),
                   static_cast<double>(bj - 1) + t * ((d >> 1) & 1),
                   static_cast<double>(bk - 1) + t * ((d >> 2) & 1)};
    Point w = vol_.origin;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) w[r] += vol_.direction[3 * r + c] * x[c] * vol_.spacing[c];
    mesh_.vertices.push_back(w);
    ++stats_.cut_edges;
    if (!real(bi, bj, bk) || !real(bi + (d & 1), bj + ((d >> 1) & 1), bk + ((d >> 2) & 1)))
      ++stats_.boundary_vertices;
    return id;
  }

  static Vec corner(int c) {
    return {static_cast<double>(c & 1), static_cast<double>((c >> 1) & 1),
            static_cast<double>((c >> 2) & 1)};
  }

  struct CutPoint {
    Index id;
    Vec local;  // position in the cube's unit coordinates
  };

  CutPoint cut(std::int64_t i, std::int64_t j, std::int64_t k, int a, int b) {
    const int u = (a & b) == a ? a : b;  // the lower corner: Kuhn edges are monotone
    const int v = u == a ? b : a;
    const double t = crossing(i, j, k, u, v);
    const Vec cu = corner(u), cv = corner(v);
    return {vertex(i, j, k, u, v, t),
            {cu[0] + t * (cv[0] - cu[0]), cu[1] + t * (cv[1] - cu[1]), cu[2] + t * (cv[2] - cu[2])}};
  }

  // Emits triangle (p, q, r) wound so that its normal points towards `outside` (a point
  // strictly on the outside of its plane, in cube coordinates).
  void emit(const CutPoint& p, const CutPoint& q, const CutPoint& r, const Vec& outside) {
    const Vec n = cross(sub(q.local, p.local), sub(r.local, p.local));
    if (dot(n, sub(outside, p.local)) >= 0)
      mesh_.triangles.push_back({p.id, q.id, r.id});
    else
      mesh_.triangles.push_back({p.id, r.id, q.id});
  }

  void cube(std::int64_t i, std::int64_t j, std::int64_t k) {
    int mask = 0;
    for (int c = 0; c < 8; ++c)
      if (inside_[pidx(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))]) mask |= 1 << c;
    if (mask == 0 || mask == 255) return;
    for (const auto& tet : kTets) {
      int in[4], out[4], nin = 0, nout = 0;
      for (int c : tet) ((mask >> c) & 1 ? in[nin++] : out[nout++]) = c;
      if (nin == 0 || nout == 0) continue;
      Vec outside{0, 0, 0};
      for (int o = 0; o < nout; ++o)
        for (int d = 0; d < 3; ++d) outside[d] += corner(out[o])[d] / nout;
      if (nin == 1 || nout == 1) {
        const int lone = nin == 1 ? in[0] : out[0];
        const int* others = nin == 1 ? out : in;
        emit(cut(i, j, k, lone, others[0]), cut(i, j, k, lone, others[1]),
             cut(i, j, k, lone, others[2]), outside);
      } else {
        // Inside A, B, outside C, D: the quad AC, AD, BD, BC, split along the diagonal at its
        // smallest vertex id (the rule grid_volume uses for the faces of its prisms).
        const CutPoint ac = cut(i, j, k, in[0], out[0]), ad = cut(i, j, k, in[0], out[1]),
                       bd = cut(i, j, k, in[1], out[1]), bc = cut(i, j, k, in[1], out[0]);
        if (std::min(ac.id, bd.id) < std::min(ad.id, bc.id)) {
          emit(ac, ad, bd, outside);
          emit(ac, bd, bc, outside);
        } else {
          emit(ad, bd, bc, outside);
          emit(ad, bc, ac, outside);
        }
      }
    }
  }

  const ScalarVolume& vol_;
  IsoOptions opt_;
  std::int64_t p_[3]{};
  std::vector<std::uint8_t> inside_;
  std::vector<Index> ids_[2];
  bool flip_ = false;
  TriangleMesh mesh_;
  IsoStats stats_;
  std::vector<std::int64_t> vertex_edge_;
};

}  // namespace

TriangleMesh extract_iso_surface(const ScalarVolume& volume, const IsoOptions& options,
                                 IsoStats* stats, std::vector<std::int64_t>* vertex_edges) {
  if (volume.values.size() !=
      static_cast<std::size_t>(volume.dims[0] * volume.dims[1] * volume.dims[2]))
    throw Error(ErrorKind::Internal, "volume values do not match its dimensions");
  Extractor e(volume, options);
  TriangleMesh mesh = e.run();
  if (stats) *stats = e.stats();
  if (vertex_edges) *vertex_edges = e.take_vertex_edges();
  return mesh;
}

KuhnEdgeEnds kuhn_edge_ends(const std::array<std::int64_t, 3>& dims, std::int64_t code) {
  const std::int64_t px = dims[0] + 2, py = dims[1] + 2;
  const std::int64_t padded = code / 7, dir = code % 7 + 1;
  KuhnEdgeEnds e;
  e.a = {padded % px - 1, (padded / px) % py - 1, padded / (px * py) - 1};
  e.b = {e.a[0] + (dir & 1), e.a[1] + ((dir >> 1) & 1), e.a[2] + ((dir >> 2) & 1)};
  return e;
}

}  // namespace htloops
