// The volume complex from the grid; see grid_volume.hpp.
#include "htloops/complex/grid_complex.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <unordered_map>

#include "htloops/core/errors.hpp"

namespace htloops {
namespace {

constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                             {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

// Appends the 3 tets of the prism with triangles (a0 a1 a2), (b0 b1 b2) and lateral edges
// ai-bi, each quadrilateral face cut along the diagonal at its smallest id (Dompierre et
// al. 1999: always possible with this rule).
void split_prism(std::array<Index, 3> a, std::array<Index, 3> b, std::vector<Tet>& out) {
  Index m = a[0];
  for (Index x : a) m = std::min(m, x);
  for (Index x : b) m = std::min(m, x);
  if (std::find(b.begin(), b.end(), m) != b.end()) std::swap(a, b);
  while (a[0] != m) {
    std::rotate(a.begin(), a.begin() + 1, a.end());
    std::rotate(b.begin(), b.begin() + 1, b.end());
  }
  out.push_back({a[0], b[0], b[1], b[2]});
  if (std::min(a[1], b[2]) < std::min(a[2], b[1])) {
    out.push_back({a[0], a[1], a[2], b[2]});
    out.push_back({a[0], a[1], b[2], b[1]});
  } else {
    out.push_back({a[0], a[1], a[2], b[1]});
    out.push_back({a[0], b[1], a[2], b[2]});
  }
}

// The padded grid points [lo, hi] (inclusive) of the component's box.
void component_box(const IsoGrid& grid, const ComponentMesh& mesh, std::int64_t lo[3],
                   std::int64_t hi[3]) {
  const ScalarVolume& vol = *grid.volume;
  const std::int64_t P[3] = {vol.dims[0] + 2, vol.dims[1] + 2, vol.dims[2] + 2};
  for (int a = 0; a < 3; ++a) lo[a] = P[a], hi[a] = -1;
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    const auto [a_end, b_end] =
        kuhn_edge_ends(vol.dims, grid.vertex_edges.at(static_cast<std::size_t>(mesh.global_vertex[v])));
    for (int a = 0; a < 3; ++a) {  // padded coordinates are one more
      lo[a] = std::min(lo[a], a_end[a] + 1);
      hi[a] = std::max(hi[a], b_end[a] + 1);
    }
  }
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max<std::int64_t>(lo[a] - 1, 0);
    hi[a] = std::min<std::int64_t>(hi[a] + 1, P[a] - 1);
  }
}

}  // namespace

bool prefer_grid_complex(const IsoGrid& grid, const ComponentMesh& mesh) {
  std::int64_t lo[3], hi[3];
  component_box(grid, mesh, lo, hi);
  const std::int64_t points = (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
  return points <= std::max<std::int64_t>(100000, static_cast<std::int64_t>(mesh.triangles.size()));
}

VolumeComplex build_complex_grid(const IsoGrid& grid, const ComponentMesh& mesh,
                                const std::string& name) {
  const ScalarVolume& vol = *grid.volume;
  const std::int64_t P[3] = {vol.dims[0] + 2, vol.dims[1] + 2, vol.dims[2] + 2};
  const Index nsv = mesh.num_vertices();
  auto inside = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    if (i < 1 || j < 1 || k < 1 || i > vol.dims[0] || j > vol.dims[1] || k > vol.dims[2])
      return false;
    const double x = vol.values[vol.index(i - 1, j - 1, k - 1)];
    return grid.options.inside_above ? x >= grid.options.iso : x < grid.options.iso;
  };

  // The component's cut edges and its box of grid points.
  std::unordered_map<std::int64_t, Index> cut_vertex;
  cut_vertex.reserve(static_cast<std::size_t>(nsv) * 2);
  for (Index v = 0; v < nsv; ++v)
    cut_vertex.emplace(grid.vertex_edges.at(static_cast<std::size_t>(mesh.global_vertex[v])), v);
  std::int64_t lo[3], hi[3];
  component_box(grid, mesh, lo, hi);
  const std::int64_t B[3] = {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1};

  VolumeComplex k;
  k.num_surface_vertices = nsv;
  k.method = "grid (Kuhn tets)";
  k.points = mesh.points;
  k.points.reserve(static_cast<std::size_t>(nsv + B[0] * B[1] * B[2]));
  for (std::int64_t z = 0; z < B[2]; ++z)
    for (std::int64_t y = 0; y < B[1]; ++y)
      for (std::int64_t x = 0; x < B[0]; ++x) {
        const double idx[3] = {static_cast<double>(lo[0] + x - 1), static_cast<double>(lo[1] + y - 1),
                               static_cast<double>(lo[2] + z - 1)};
        Point w = vol.origin;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) w[r] += vol.direction[3 * r + c] * idx[c] * vol.spacing[c];
        k.points.push_back(w);
      }
  auto grid_id = [&](std::int64_t i, std::int64_t j, std::int64_t kk) {
    return static_cast<Index>(nsv + (i - lo[0]) + B[0] * ((j - lo[1]) + B[1] * (kk - lo[2])));
  };

  for (std::int64_t z = lo[2]; z < hi[2]; ++z)
    for (std::int64_t y = lo[1]; y < hi[1]; ++y)
      for (std::int64_t x = lo[0]; x < hi[0]; ++x) {
        Index g[8];
        bool in[8];
        int mask = 0;
        for (int c = 0; c < 8; ++c) {
          const std::int64_t i = x + (c & 1), j = y + ((c >> 1) & 1), kk = z + ((c >> 2) & 1);
          g[c] = grid_id(i, j, kk);
          in[c] = inside(i, j, kk);
          mask |= in[c] ? 1 << c : 0;
        }
        const bool mixed = mask != 0 && mask != 255;
        for (const auto& t : kTets) {
          // The cut point of tet edge (a, b), or -1 when it is not a cut edge of this component.
          auto cut = [&](int a, int b) -> Index {
            const int u = (a & b) == a ? a : b, v = u == a ? b : a;
            const std::int64_t p = (x + (u & 1)) + P[0] * ((y + ((u >> 1) & 1)) + P[1] * (z + ((u >> 2) & 1)));
            const auto it = cut_vertex.find(p * 7 + ((v & ~u) - 1));
            return it == cut_vertex.end() ? -1 : it->second;
          };
          int ins[4], outs[4], ni = 0, no = 0;
          if (mixed)
            for (int c : t) (in[c] ? ins[ni++] : outs[no++]) = c;
          if (ni == 0 || no == 0 || cut(ins[0], outs[0]) < 0) {  // uncut, or another component's
            k.tets.push_back({g[t[0]], g[t[1]], g[t[2]], g[t[3]]});
            continue;
          }
          if (ni == 1 || no == 1) {
            const int lone = ni == 1 ? ins[0] : outs[0];
            const int* o = ni == 1 ? outs : ins;
            const std::array<Index, 3> p = {cut(lone, o[0]), cut(lone, o[1]), cut(lone, o[2])};
            if (p[0] < 0 || p[1] < 0 || p[2] < 0)
              throw Error(ErrorKind::Internal, name + ": a grid tet is cut by two components");
            k.tets.push_back({g[lone], p[0], p[1], p[2]});
            split_prism({g[o[0]], g[o[1]], g[o[2]]}, p, k.tets);
          } else {
            const int A = ins[0], Bc = ins[1], C = outs[0], D = outs[1];
            const Index ac = cut(A, C), ad = cut(A, D), bc = cut(Bc, C), bd = cut(Bc, D);
            if (ac < 0 || ad < 0 || bc < 0 || bd < 0)
              throw Error(ErrorKind::Internal, name + ": a grid tet is cut by two components");
            split_prism({g[A], ac, ad}, {g[Bc], bc, bd}, k.tets);
            split_prism({g[C], ac, bc}, {g[D], ad, bd}, k.tets);
          }
        }
      }

  // Neighbours: match the faces (sorted triples) of all tets.
  const std::size_t nt = k.tets.size();
  if (nt * 4 >= static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw Error(ErrorKind::VolumeFailed, name + ": grid volume complex too large");
  std::vector<std::array<Index, 4>> faces;
  faces.reserve(nt * 4);
  for (std::size_t t = 0; t < nt; ++t)
    for (int i = 0; i < 4; ++i) {
      std::array<Index, 3> f;
      for (int j = 0, n = 0; j < 4; ++j)
        if (j != i) f[n++] = k.tets[t][j];
      std::sort(f.begin(), f.end());
      faces.push_back({f[0], f[1], f[2], static_cast<Index>(t * 4 + i)});
    }
  std::sort(faces.begin(), faces.end());
  k.neighbors.assign(nt, Tet{-1, -1, -1, -1});
  for (std::size_t f = 0; f < faces.size();) {
    std::size_t e = f + 1;
    while (e < faces.size() && faces[e][0] == faces[f][0] && faces[e][1] == faces[f][1] &&
           faces[e][2] == faces[f][2])
      ++e;
    if (e - f > 2)
      throw Error(ErrorKind::Internal, name + ": a grid volume face is on more than two tets");
    if (e - f == 2) {
      const Index a = faces[f][3], b = faces[f + 1][3];
      k.neighbors[a / 4][a % 4] = b / 4;
      k.neighbors[b / 4][b % 4] = a / 4;
    }
    f = e;
  }
  label_sides(k, mesh.triangles, name);
  return k;
}

}  // namespace htloops
