// Which of n changes, all applied together, to keep when the whole fails a check that only
// the whole can be given (the voxel pass's re-extraction of the iso-surface): bisection over
// prefixes finds the first change whose prefix fails, it is rolled back, the ones before it
// are kept and the ones after it are checked again the same way.
#pragma once

#include <cstddef>
#include <vector>

namespace htloops {

// `set(j, on)` applies (on) or undoes change j; it is called only when j's state changes,
// so it may toggle. `passes()` checks the state as it is. Changes 0 .. n-1 are applied when
// this is called. A prefix of changes that passed stays passing when later ones are undone
// (the check of the state with none applied is not asked: it is the start). At most
// `max_rollbacks` changes are rolled back; then the unchecked rest is undone too. Returns,
// per change, whether it is kept (applied at return); `rolled_back` gets the changes
// rolled back as failing (not those undone for want of checks).
template <class Set, class Passes>
std::vector<char> keep_passing(size_t n, int max_rollbacks, Set&& set, Passes&& passes,
                               std::vector<size_t>* rolled_back = nullptr) {
  std::vector<char> on(n, 1);
  auto to = [&](size_t j, bool want) {
    if (static_cast<bool>(on[j]) == want) return;
    on[j] = want ? 1 : 0;
    set(j, want);
  };
  // Changes [0, from) are settled (applied if kept); [from, n) are applied while checked.
  size_t from = 0;
  for (int rollbacks = 0; from < n && !passes(); ++rollbacks) {
    if (rollbacks == max_rollbacks) {
      for (size_t j = from; j < n; ++j) to(j, false);
      break;
    }
    // The settled ones alone pass; with all of [from, n) they fail.
    size_t good = 0, failing = n - from;  // prefix lengths of [from, n)
    while (failing - good > 1) {
      const size_t mid = (good + failing) / 2;
      for (size_t j = from; j < n; ++j) to(j, j < from + mid);
      (passes() ? good : failing) = mid;
    }
    const size_t bad = from + good;
    for (size_t j = from; j < n; ++j) to(j, j != bad);
    if (rolled_back) rolled_back->push_back(bad);
    from = bad + 1;
  }
  return on;
}

}  // namespace htloops
