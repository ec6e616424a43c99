// The overlap query (3.5.2, docs/overlap.md): the smallest overlap that makes an assembly
// separable by a sequence of translations, the plan that needs it, and the pairs and features
// that carry it.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "exact/rational.hpp"
#include "oneshot/scene_2d.hpp"
#include "sequence/scene_3d.hpp"
#include "tsep/query.hpp"

namespace tsep::detail {

// Every contact (a facet of a pair's convex obstacle piece) of a pair that may overlap
// (pair_overlap_allowed) is relaxed by max(t, e) for the pair's own tolerance t; the sequence
// query decides each e exactly, 2D with the pieces relaxed one by one (Scene2::per_piece).
// Separable is monotone in e, so doubling and halving over a grid of the bound find the least
// e that separates (least_contact_max, with a search at one grid step less that finds no plan);
// then the fewest overlapping pairs, and the smallest total among that plan and each overlapping
// pair searched alone; the answer's pairs, contacts and features are those of that plan
// (docs/overlap.md). Verdict separable when e = 0 does, not_separable otherwise (with the plan
// when one is within the bound), undecided when a limit stopped the search before any plan.
QueryResult overlap_2d(const Assembly& assembly, const Scene2& scene, const QueryOptions& options);
QueryResult overlap_3d(const Assembly& assembly, const Scene3& scene, const QueryOptions& options);

// The default bound of QueryOptions::max_overlap: 5 % of the largest extent of the assembly's
// bounding box (1 when it has no extent).
double default_max_overlap(const Assembly& assembly);

// max over tau in [0, 1] of min_k (alpha_k + beta_k tau) for lines (alpha_k, beta_k), exactly,
// a tau where it is reached and a line that is lowest there (the concave function's walk from
// tau = 0). lines not empty.
struct MaxMin {
  Q value;
  Q tau;
  std::size_t line = 0;
};
MaxMin max_min_on_unit(const std::vector<std::pair<Q, Q>>& lines);

}  // namespace tsep::detail
