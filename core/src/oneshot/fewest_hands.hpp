// The fewest hands of a one-shot motion (--min-hands), for 2D and 3D alike: the search over
// classes of equal velocity and the loop that lowers the count until it is proven minimal.
#pragma once

#include <algorithm>
#include <functional>
#include <optional>
#include <vector>

#include "plan/motion.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

// What one run of the m-handed search under extra equalities gives: exact velocities (valid),
// or none; limit when a limit stopped it.
template <class P>
struct HandsRun {
  std::optional<std::vector<P>> velocities;
  bool limit = false;
};

// A one-shot motion with at most m hands (m >= 2), or nullopt when there is none (exhaustive,
// exact) or a limit was hit (limit set). Depth first over the assignments of the parts to the
// resting class 0 and the moving classes 1..m (classes opened in order, so that no assignment
// is tried twice under another labelling); parts of one class share one velocity (dim
// coordinates per part, part p's at dim p ... dim p + dim - 1). Every node runs the m-handed
// search with these equalities (`run`): no motion prunes the subtree, a motion with at most m
// hands ends the search. A complete assignment leaves at most m non-zero velocities, so the
// search is complete.
template <class P>
std::optional<std::vector<P>> fewer_hands(
    int k, int dim, const std::vector<char>& fixed, int m,
    const std::function<HandsRun<P>(const std::vector<ExactCellRow>&)>& run,
    const std::function<int(const std::vector<P>&)>& hands_of, bool& limit) {
  std::vector<int> order;
  for (int i = 0; i < k; ++i) {
    if (!fixed[i]) order.push_back(i);
  }
  std::vector<int> cls(k, -1), rep(m + 1, -1);
  for (int i = 0; i < k; ++i) {
    if (fixed[i]) cls[i] = 0;
  }
  std::function<std::optional<std::vector<P>>(std::size_t, int)> dfs =
      [&](std::size_t pos, int used) -> std::optional<std::vector<P>> {
    std::vector<ExactCellRow> rows;
    for (std::size_t q = 0; q < pos; ++q) {
      const int a = order[q];
      if (cls[a] > 0 && rep[cls[a]] == a) continue;  // the class's velocity itself is free
      for (int c = 0; c < dim; ++c) {
        // v_a = 0 (resting) or v_a = v_rep (the first part of its class).
        ExactCellRow r;
        r.type = RowType::kEqual;
        r.entries.emplace_back(dim * a + c, Q(1));
        if (cls[a] > 0) r.entries.emplace_back(dim * rep[cls[a]] + c, Q(-1));
        rows.push_back(std::move(r));
      }
    }
    HandsRun<P> r = run(rows);
    if (r.limit) {
      limit = true;
      return std::nullopt;
    }
    if (!r.velocities) return std::nullopt;
    if (hands_of(*r.velocities) <= m) return r.velocities;
    if (pos == order.size()) {
      throw InternalError("fewest hands: a complete assignment with more than m velocities");
    }
    const int a = order[pos];
    for (int c = 0; c <= std::min(used, m); ++c) {
      cls[a] = c;
      const bool opened = c == used;
      if (opened) rep[c] = a;
      auto found = dfs(pos + 1, opened ? used + 1 : used);
      if (opened) rep[c] = -1;
      cls[a] = -1;
      if (found || limit) return found;
    }
    return std::nullopt;
  };
  return dfs(0, 1);
}

// The motion of a single-handed answer as exact velocities: nullopt unless it is separable;
// limit set when a limit stopped it (the `single` of lower_hands).
template <class P>
std::optional<std::vector<P>> motion_of_single(const QueryResult& one, bool& limit) {
  limit = one.verdict == Verdict::kUndecided;
  if (one.verdict != Verdict::kSeparable) return std::nullopt;
  std::vector<P> v;
  for (const auto& u : one.velocities) v.push_back(PointOps<P>::from_doubles(u));
  return v;
}

// Lowers the hands of `best` (a valid motion) while a motion with fewer exists: with two hands
// the single-handed query decides (`single`: a one-hand motion or none; limit set when a limit
// stopped it), with more fewer_hands (`fewer`). Returns true when the count is proven minimal
// (no motion with fewer hands), false when a limit stopped the proof (best is still valid).
template <class P>
bool lower_hands(std::vector<P>& best, const std::function<int(const std::vector<P>&)>& hands_of,
                 const std::function<std::optional<std::vector<P>>(bool& limit)>& single,
                 const std::function<std::optional<std::vector<P>>(int m, bool& limit)>& fewer) {
  for (bool limit = false; !limit;) {
    const int h = hands_of(best);
    if (h <= 1) return true;
    std::optional<std::vector<P>> found = h == 2 ? single(limit) : fewer(h - 1, limit);
    if (limit) break;
    if (!found) return true;
    best = *found;
  }
  return false;
}

}  // namespace tsep::detail
