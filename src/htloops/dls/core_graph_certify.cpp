// The certificate of the core graphs' knots (section 8.1 of the DLS paper): the cycle
// ranks of both sides against the genus, and the linking matrix of the inside knots with
// the outside ones, from which g knots per side are kept whose g x g minor has
// determinant +-1 exactly (Alexander duality: then they are bases of H1(I) and H1(O)).
// Separate from the construction of the graphs: it reads only their knots and counts.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "htloops/core/errors.hpp"
#include "htloops/dls/core_graph_internal.hpp"
#include "htloops/dls/linking_number.hpp"

namespace htloops::dls::detail {
namespace {

// Bareiss fraction-free determinant; throws on overflow.
std::int64_t determinant(std::vector<std::vector<std::int64_t>> m) {
  const size_t n = m.size();
  if (n == 0) return 1;
  std::int64_t sign = 1, prev = 1;
  for (size_t k = 0; k + 1 < n; ++k) {
    if (m[k][k] == 0) {
      size_t p = k + 1;
      while (p < n && m[p][k] == 0) ++p;
      if (p == n) return 0;
      std::swap(m[p], m[k]);
      sign = -sign;
    }
    for (size_t i = k + 1; i < n; ++i)
      for (size_t j = k + 1; j < n; ++j) {
        std::int64_t a, b;
        if (__builtin_mul_overflow(m[i][j], m[k][k], &a) ||
            __builtin_mul_overflow(m[i][k], m[k][j], &b) || __builtin_sub_overflow(a, b, &a))
          throw Error(ErrorKind::Internal, "linking matrix determinant overflows 64 bits");
        m[i][j] = a / prev;
      }
    prev = m[k][k];
  }
  return sign * m[n - 1][n - 1];
}

// Up to g of the vectors vec(count - 1), ..., vec(0), from the last down, each kept if it
// raises the rank mod a prime; the indices kept, in increasing order.
template <class Vec>
std::vector<size_t> independent_from_last(size_t count, int g, Vec&& vec) {
  constexpr std::int64_t p = 2147483647;
  std::vector<std::vector<std::int64_t>> basis;  // echelon rows mod p
  std::vector<size_t> pivots, kept;
  for (size_t k = count; k-- > 0 && kept.size() < static_cast<size_t>(g);) {
    std::vector<std::int64_t> v = vec(k);
    for (auto& x : v) x = ((x % p) + p) % p;
    for (size_t b = 0; b < basis.size(); ++b) {
      const std::int64_t f = v[pivots[b]];
      if (f == 0) continue;
      for (size_t c = 0; c < v.size(); ++c) v[c] = ((v[c] - f * basis[b][c]) % p + p) % p;
    }
    size_t piv = 0;
    while (piv < v.size() && v[piv] == 0) ++piv;
    if (piv == v.size()) continue;
    // normalise the pivot to 1: multiply by its inverse (Fermat)
    std::int64_t inv = 1, base = v[piv], e = p - 2;
    while (e > 0) {
      if (e & 1) inv = inv * base % p;
      base = base * base % p;
      e >>= 1;
    }
    for (auto& x : v) x = x * inv % p;
    basis.push_back(v);
    pivots.push_back(piv);
    kept.push_back(k);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace

// Why the core graphs cannot stand for the sides (nothing if they can): a complex that
// does not collapse to a graph, or a cycle rank below the genus (strict: other than it).
void check_cycle_ranks(const CoreGraphs& out, bool strict, std::ostringstream& why) {
  for (int s : {kInside, kOutside}) {
    const CoreGraph& g = s == kInside ? out.inside : out.outside;
    const bool bad = g.facets_left > 0 || g.cycle_rank < out.genus ||
                     (strict && g.cycle_rank != out.genus);
    if (bad && !why.str().empty()) why << "; ";
    if (g.facets_left > 0)
      why << "the " << side_name(s) << " Voronoi 2-complex does not collapse to a graph ("
          << g.facets_left << " of " << g.complex_facets
          << " facets left, and no closed pocket to puncture): the surface is not "
             "graph-retractable";
    else if (g.cycle_rank < out.genus || (strict && g.cycle_rank != out.genus))
      why << "the " << side_name(s) << " core graph has cycle rank " << g.cycle_rank
          << ", not the genus " << out.genus;
  }
}

// The linking matrix of all inside knots with all outside knots. Knots are tried from
// the largest geodesic size down: a row (column) is kept if it raises the rank (mod a
// prime); the kept g x g minor must then have determinant +-1 exactly. On success the
// sides keep the g knots chosen; otherwise `why` says what failed.
void certify_by_linking(CoreGraphs& out, std::ostringstream& why) {
  const int g = out.genus;
  const size_t ri = out.inside.knots.size(), ro = out.outside.knots.size();
  std::vector<std::vector<Point>> pi, po;
  for (const Knot& k : out.inside.knots) pi.push_back(k.polyline);
  for (const Knot& k : out.outside.knots) po.push_back(k.polyline);
  const std::vector<std::vector<std::int64_t>> L = linking_matrix(pi, po);
  // knots are sorted by increasing size, so index order is size order
  const std::vector<size_t> rows = independent_from_last(ri, g, [&](size_t i) { return L[i]; });
  const std::vector<size_t> cols = independent_from_last(ro, g, [&](size_t j) {
    std::vector<std::int64_t> c;
    for (size_t i : rows) c.push_back(L[i][j]);
    return c;
  });
  if (rows.size() != static_cast<size_t>(g) || cols.size() != static_cast<size_t>(g)) {
    why << "the core-graph knots do not link with rank " << g << " (rank " << rows.size()
        << " of " << ri << " inside and " << ro << " outside knots)";
    return;
  }
  out.knot_linking.assign(g, std::vector<std::int64_t>(g, 0));
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) out.knot_linking[i][j] = L[rows[i]][cols[j]];
  out.knot_linking_determinant = determinant(out.knot_linking);
  if (std::llabs(out.knot_linking_determinant) != 1) {
    why << "the core-graph knots are not bases of H1(I) and H1(O): their linking matrix "
           "has determinant "
        << out.knot_linking_determinant << ", not +-1";
    return;
  }
  std::vector<Knot> ki, ko;
  for (size_t i : rows) ki.push_back(out.inside.knots[i]);
  for (size_t j : cols) ko.push_back(out.outside.knots[j]);
  out.inside.knots = std::move(ki);
  out.outside.knots = std::move(ko);
}

}  // namespace htloops::dls::detail
