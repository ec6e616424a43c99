// --target with sequences: a direction of a cell's recession cone along which one part gets
// away from every other part (not only some group from the rest).
#pragma once

#include <optional>

#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

// A non-zero direction d of the recession cone of `cell` (a.d >= 0 for every >= row, a.d = 0
// for every = row) in which part `target` moves relative to every other part: d_target != d_q
// for every part q != target (dim coordinates per part, part p's at dim*p ...). `hint` is a
// direction of the cone (the unboundedness test's), tried first. The result is a vector of
// doubles (as exact rationals), checked exactly; nullopt when the cone has no such direction
// (exact: for some q the cone lies in {d_target = d_q}) or none in doubles was found.
// A polyhedral cell with such a direction lets the target leave every other part behind; one
// without it cannot: if the cone lies in {d_target = d_q}, then target and q stay within
// bounded distance inside the cell.
std::optional<QVector> target_direction(const ExactCell& cell, int dim, int target,
                                        const QVector& hint, long& lp_solves);

}  // namespace tsep::detail
