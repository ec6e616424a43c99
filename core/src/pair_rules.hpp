// Per-pair tolerance models (Assembly::pair_rules, docs/overlap.md): the contact tolerance of
// every pair of parts and whether the overlap query may relax it.
#pragma once

#include <vector>

#include "tsep/assembly.hpp"

namespace tsep::detail {

// Index of pair (i, j), i < j, among the k (k - 1) / 2 pairs of k parts, row by row.
inline int upper_pair_index(int k, int i, int j) { return i * k - i * (i + 1) / 2 + (j - i - 1); }

// The contact tolerance of every pair (i < j, upper_pair_index order): a rule's own, else
// `global` (the query's tolerance when it sets one, else the assembly's); 0 for a pair with a
// clearance. BadInputError for a rule naming a part out of range or a negative or non-finite
// tolerance.
std::vector<double> pair_tolerances(const Assembly& assembly, double global);

// Whether the overlap query may let each pair (upper_pair_index order) overlap beyond its
// tolerance: true unless a rule says "overlap": false or sets a clearance.
std::vector<char> pair_overlap_allowed(const Assembly& assembly);

// The clearance every pair (upper_pair_index order) must keep (PairRule::clearance), 0 for
// none; empty when no rule sets one. BadInputError for a negative or non-finite clearance and
// for a rule that sets both a clearance and a tolerance.
std::vector<double> pair_clearances(const Assembly& assembly);

}  // namespace tsep::detail
