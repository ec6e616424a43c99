// A small exact rational simplex (phase 1, Bland's rule, dense tableau) for feasibility.
//
// The arbiter when floating point cannot decide: near-degenerate systems whose answer depends
// on digits below double precision. Slow (dense rationals) but exact; used only as a fallback
// after the float simplex and its exactly re-derived certificate disagree.
#pragma once

#include <optional>
#include <vector>

#include "exact/rational.hpp"

namespace tsep::detail {

enum class ExactSense { kGreaterEqual, kEqual, kLessEqual };

struct ExactRow {
  std::vector<std::pair<int, Q>> entries;  // (variable, coefficient)
  ExactSense sense = ExactSense::kGreaterEqual;
  Q rhs;
};

struct ExactBounds {
  std::optional<Q> lower, upper;
};

// A point x with every row and bound satisfied exactly, or nullopt when none exists.
std::optional<QVector> exact_feasible_point(int num_vars, const std::vector<ExactRow>& rows,
                                            const std::vector<ExactBounds>& bounds);

}  // namespace tsep::detail
