#include "htloops/topology/z2.hpp"

#include <algorithm>
#include <utility>

namespace htloops {

void z2_add(Z2Vec& a, std::span<const std::int32_t> b, Z2Vec& scratch) {
  if (b.empty()) return;
  scratch.clear();
  scratch.reserve(a.size() + b.size());
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i] < b[j])
      scratch.push_back(a[i++]);
    else if (b[j] < a[i])
      scratch.push_back(b[j++]);
    else
      ++i, ++j;
  }
  scratch.insert(scratch.end(), a.begin() + static_cast<std::ptrdiff_t>(i), a.end());
  scratch.insert(scratch.end(), b.begin() + static_cast<std::ptrdiff_t>(j), b.end());
  a.swap(scratch);
}

Z2Echelon::Z2Echelon(int dim, int payloads) : payloads_(payloads), row_of_lead_(dim, -1) {}

bool Z2Echelon::reduce(Z2Vec& v, std::vector<Z2Vec>* images) const {
  if (images) images->resize(payloads_);
  Z2Vec scratch;
  while (!v.empty()) {
    const auto lead = static_cast<size_t>(v.back());
    const std::int32_t r = lead < row_of_lead_.size() ? row_of_lead_[lead] : -1;
    if (r < 0) return false;
    const Row& row = rows_[r];
    z2_add(v, row.v, scratch);
    if (images)
      for (int p = 0; p < payloads_; ++p) z2_add((*images)[p], row.payloads[p], scratch);
  }
  return true;
}

bool Z2Echelon::add(Z2Vec v, std::vector<Z2Vec> payloads, std::vector<Z2Vec>* dependent) {
  payloads.resize(payloads_);
  if (reduce(v, &payloads)) {
    if (dependent) *dependent = std::move(payloads);
    return false;
  }
  const auto lead = static_cast<size_t>(v.back());
  if (lead >= row_of_lead_.size()) row_of_lead_.resize(lead + 1, -1);
  row_of_lead_[lead] = static_cast<std::int32_t>(rows_.size());
  rows_.push_back({std::move(v), std::move(payloads)});
  return true;
}

int z2_rank(const std::vector<Z2Vec>& rows, int dim) {
  Z2Echelon e(dim);
  int rank = 0;
  for (const Z2Vec& r : rows) rank += e.add(r);
  return rank;
}

std::vector<Z2Vec> z2_transpose(const std::vector<Z2Vec>& rows, int columns) {
  std::vector<Z2Vec> out(static_cast<size_t>(columns));
  for (size_t i = 0; i < rows.size(); ++i)
    for (std::int32_t j : rows[i]) out[static_cast<size_t>(j)].push_back(static_cast<std::int32_t>(i));
  return out;
}

}  // namespace htloops
