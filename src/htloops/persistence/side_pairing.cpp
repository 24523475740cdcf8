#include "htloops/persistence/side_pairing.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <numeric>

#include "htloops/core/errors.hpp"
#include "htloops/util/union_find.hpp"

namespace htloops {
namespace {

// out = a + b over Z/2, for sorted index lists.
void add_columns(const Index* a, size_t na, const Index* b, size_t nb, std::vector<Index>& out) {
  out.clear();
  size_t i = 0, j = 0;
  while (i < na && j < nb) {
    if (a[i] < b[j]) {
      out.push_back(a[i++]);
    } else if (b[j] < a[i]) {
      out.push_back(b[j++]);
    } else {
      ++i;
      ++j;
    }
  }
  out.insert(out.end(), a + i, a + na);
  out.insert(out.end(), b + j, b + nb);
}
void add_columns(const std::vector<Index>& a, const std::vector<Index>& b, std::vector<Index>& out) {
  add_columns(a.data(), a.size(), b.data(), b.size(), out);
}

// Reduced columns by pivot, end to end in one array: a million faces store a million
// columns, mostly of three entries, and one allocation each was a fifth of the pairing.
class ColumnStore {
 public:
  explicit ColumnStore(size_t pivots) : begin_(pivots, -1), size_(pivots, 0) {}
  bool empty(Index pivot) const { return begin_[pivot] < 0; }
  const Index* data(Index pivot) const { return entries_.data() + begin_[pivot]; }
  size_t size(Index pivot) const { return static_cast<size_t>(size_[pivot]); }
  void store(Index pivot, const std::vector<Index>& column) {
    begin_[pivot] = static_cast<std::int64_t>(entries_.size());
    size_[pivot] = static_cast<Index>(column.size());
    entries_.insert(entries_.end(), column.begin(), column.end());
  }

 private:
  std::vector<std::int64_t> begin_;
  std::vector<Index> size_;
  std::vector<Index> entries_;
};

// Sorts ids (given in increasing order) by value, ties by id: a stable LSD radix sort of
// the values' bit patterns, which order as the values do for values >= 0 (sizes are).
// 8 passes of 8 bits, each skipped when all keys share that byte (the exponent's high
// bits mostly do); at a million faces about 4x faster than std::sort of (value, id)
// pairs, which the pairing did twice per side and round.
template <class Value>
void sort_by_value(std::vector<Index>& ids, const Value& value) {
  struct Keyed {
    std::uint64_t key;
    Index id;
  };
  const size_t n = ids.size();
  std::vector<Keyed> a(n), b(n);
  for (size_t i = 0; i < n; ++i) {
    const double v = value(ids[i]);
    if (!(v >= 0)) throw Error(ErrorKind::Internal, "pairing: a negative or NaN size");
    a[i] = {std::bit_cast<std::uint64_t>(v + 0.0), ids[i]};  // + 0.0: -0 becomes +0
  }
  for (int shift = 0; shift < 64; shift += 8) {
    size_t count[257] = {};
    for (const Keyed& k : a) ++count[((k.key >> shift) & 0xff) + 1];
    if (std::find(count + 1, count + 257, n) != count + 257) continue;  // one bucket
    for (int c = 0; c < 256; ++c) count[c + 1] += count[c];
    for (const Keyed& k : a) b[count[(k.key >> shift) & 0xff]++] = k;
    std::swap(a, b);
  }
  for (size_t i = 0; i < n; ++i) ids[i] = a[i].id;
}

}  // namespace

SurfaceReduction reduce_surface(const ComponentMesh& mesh) {
  SurfaceReduction r;
  r.column_of_pivot.assign(mesh.num_edges(), {});
  std::vector<Index> column, scratch;
  for (const auto& te : mesh.triangle_edges) {
    column = {te[0], te[1], te[2]};
    std::sort(column.begin(), column.end());
    while (!column.empty()) {
      std::vector<Index>& reducer = r.column_of_pivot[column.back()];
      if (reducer.empty()) {
        reducer = column;
        break;
      }
      add_columns(column, reducer, scratch);
      std::swap(column, scratch);
      ++r.column_additions;
    }
  }
  return r;
}

SidePairingResult pair_side(const Skeleton& sk, const VolumeComplex& k,
                            const SurfaceHomology& homology, Index num_surface_edges, Side side,
                            int genus, const SidePairingOptions& options) {
  SidePairingResult result;
  const Index ne = static_cast<Index>(sk.edges.size());
  const std::vector<double>* size = options.edge_size;
  auto edge_value = [&](Index e) { return size ? (*size)[e] : 0.0; };

  // Row order: surface edges first (by their surface id), then this side's edges by value.
  std::vector<Index> side_edges;
  for (Index e = 0; e < ne; ++e)
    if (sk.edge_side[e] == side) side_edges.push_back(e);
  if (size) sort_by_value(side_edges, [&](Index e) { return (*size)[e]; });
  result.side_edges = static_cast<Index>(side_edges.size());
  std::vector<Index> row(ne, -1);
  for (Index e = 0; e < ne; ++e)
    if (sk.surface_edge[e] >= 0) row[e] = sk.surface_edge[e];
  for (size_t i = 0; i < side_edges.size(); ++i)
    row[side_edges[i]] = num_surface_edges + static_cast<Index>(i);

  // Column order: triangles by value (the largest of their edges), ties by id.
  const std::vector<SkeletonTriangle>& tris = sk.triangles[side];
  const Index nt = static_cast<Index>(tris.size());
  result.side_triangles = nt;
  std::vector<double> tri_value(nt, 0.0);
  for (Index t = 0; t < nt; ++t)
    for (Index e : tris[t].edges) tri_value[t] = std::max(tri_value[t], edge_value(e));
  std::vector<Index> order(nt);
  std::iota(order.begin(), order.end(), Index{0});
  if (size) sort_by_value(order, [&](Index t) { return tri_value[t]; });

  // Clearing by duality: a triangle creates a 2-cycle iff it splits a region of the
  // complement, i.e. iff, in reverse order, its dual edge joins two regions. The regions
  // are this side's tets, the other side (one region: its triangles are not in the
  // filtration) and, for the outside, the space beyond the box.
  // Regions get dense ids (this side's tets in order, then the other side, then beyond),
  // and every triangle's two regions are listed in one sequential pass: the union-find,
  // which visits the triangles in filtration order (random in memory), then reads 8
  // bytes per triangle and a union-find half the size, both prefetched ahead.
  std::vector<std::array<Index, 2>> regions(nt);
  Index nregions = 0;
  {
    const Index ntet = static_cast<Index>(k.tets.size());
    std::vector<Index> dense(ntet, -1);
    const std::int8_t mine = side == kInside ? 1 : 0;
    for (Index tet = 0; tet < ntet; ++tet)
      if (k.inside[tet] == mine) dense[tet] = nregions++;
    const Index other = nregions, beyond = nregions + 1;
    nregions += 2;
    auto region = [&](Index tet) {
      if (tet < 0) return side == kOutside ? beyond : other;
      return dense[tet] >= 0 ? dense[tet] : other;
    };
    for (Index t = 0; t < nt; ++t) regions[t] = {region(tris[t].tet0), region(tris[t].tet1)};
  }
  std::vector<char> positive(nt, 0);
  {
    constexpr Index kAhead = 16;
    UnionFind dual(nregions);
    for (Index i = nt; i-- > 0;) {
      if (i >= kAhead) __builtin_prefetch(regions.data() + order[i - kAhead]);
      if (i >= kAhead / 2) {
        const auto& ahead = regions[order[i - kAhead / 2]];
        dual.prefetch(ahead[0]);
        dual.prefetch(ahead[1]);
      }
      const auto& r = regions[order[i]];
      if (dual.unite(r[0], r[1])) {
        positive[i] = 1;
        ++result.positive_triangles;
      }
    }
  }

  // Standard column reduction of the negative triangles. A column whose pivot (youngest
  // edge) is a surface edge lies entirely on the surface, since surface edges come first:
  // the first such column met is the loop of Refinement 1. Its class is new (else the
  // triangle would be positive), so it is one of the g classes this side kills.
  ColumnStore stored(side_edges.size());
  std::vector<std::vector<Index>> surface_stored;  // this side's loops by surface pivot
  if (options.full_reduction) surface_stored.resize(num_surface_edges);
  std::vector<Index> column, scratch;
  Z2Echelon basis(homology.rank());
  for (Index i = 0; i < nt && static_cast<int>(result.loops.size()) < genus; ++i) {
    // The triangles come in filtration order, random in memory: ask for the next ones'
    // edges and rows ahead of time.
    constexpr Index kAhead = 16;
    if (i + kAhead < nt && !positive[i + kAhead]) __builtin_prefetch(tris.data() + order[i + kAhead]);
    if (i + kAhead / 2 < nt && !positive[i + kAhead / 2]) {
      const SkeletonTriangle& ahead = tris[order[i + kAhead / 2]];
      for (Index e : ahead.edges) __builtin_prefetch(row.data() + e);
    }
    if (positive[i]) continue;
    const SkeletonTriangle& t = tris[order[i]];
    column = {row[t.edges[0]], row[t.edges[1]], row[t.edges[2]]};
    std::sort(column.begin(), column.end());
    ++result.reduced_triangles;
    for (;;) {
      if (column.empty())
        throw Error(ErrorKind::Internal,
                    "pairing: a triangle classified negative reduced to zero");
      const Index pivot = column.back();
      if (pivot < num_surface_edges) {
        if (!basis.add(homology.sparse_coordinates(column)))
          throw Error(ErrorKind::Internal,
                      "pairing: a surface loop killed twice (dependent class)");
        if (options.full_reduction) {
          // Go on as the paper's Step 2/3: reduce by the surface columns and by this
          // side's earlier loops until the pivot is an unpaired surface edge.
          for (;;) {
            const Index p = column.back();
            const std::vector<Index>& a = options.full_reduction->column_of_pivot[p];
            const std::vector<Index>& b = surface_stored[p];
            const std::vector<Index>& reducer = !a.empty() ? a : b;
            if (reducer.empty()) break;
            add_columns(column, reducer, scratch);
            std::swap(column, scratch);
            ++result.column_additions;
            if (column.empty())
              throw Error(ErrorKind::Internal, "pairing: a killed class reduced to zero");
          }
          surface_stored[column.back()] = column;
        }
        result.loops.push_back({column, tri_value[order[i]]});
        break;
      }
      const Index p = pivot - num_surface_edges;
      if (stored.empty(p)) {
        stored.store(p, column);
        break;
      }
      add_columns(column.data(), column.size(), stored.data(p), stored.size(p), scratch);
      std::swap(column, scratch);
      ++result.column_additions;
    }
  }
  if (static_cast<int>(result.loops.size()) != genus)
    throw Error(ErrorKind::Internal, "pairing: " + std::to_string(result.loops.size()) +
                                         " classes killed on the " +
                                         (side == kInside ? "inside" : "outside") +
                                         ", expected the genus " + std::to_string(genus));
  return result;
}

}  // namespace htloops
