// The goal test of the sequence search beyond "some group gets away": a target part that must
// get away from every other part (--target), and precedence constraints "A leaves before B"
// (--before). Both ask for a direction of the cell's recession cone with a given pattern of
// parts that leave together or apart.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

struct GoalRequest {
  int dim = 2;              // coordinates per part (part p's at dim*p ...)
  std::vector<char> fixed;  // the parts held still (their directions are 0: the base group)
  int target = -1;          // -1, or a part that must leave every other part
  // (A, B): B may leave the base group (the fixed parts) only when A leaves it too, in a group
  // of its own: d_B = 0, or d_A != 0 and d_A != d_B.
  std::vector<std::pair<int, int>> before;
};

// A non-zero direction d of the recession cone of `cell` (a.d >= 0 for every >= row, a.d = 0 for
// every = row) that meets the request: d_target != d_q for every q != target, and every
// precedence constraint. `hint` (a direction of the cone) is tried first. The result is a vector
// of doubles (as exact rationals), checked exactly; nullopt when the cone has no such direction
// (exact) or none in doubles was found. Complete for the search: if some path within the cell
// takes the parts apart as requested, the cone has such a direction (by Hoffman's bound, the
// path's far points lie within bounded distance of the sub-cone that keeps its resting pairs
// together).
std::optional<QVector> goal_direction(const ExactCell& cell, const GoalRequest& request,
                                      const QVector& hint, long& lp_solves);

}  // namespace tsep::detail
