// A fast path of the 3D sequence query for parts made of boxes with integer coordinates (voxel
// puzzles, BurrTools' move model): breadth-first search over integer placements, a move being a
// group of parts translated by one unit along an axis, until some group can leave along an axis
// for ever. A plan found this way proves separability (it is verified exactly, like every plan);
// running out of placements proves nothing (a diagonal escape or a fractional shift may exist),
// and the exact search of Chapter 3 runs instead.
//
// A contact tolerance is not modelled here: the search moves the unrelaxed boxes. That is sound
// with a tolerance too, since every relaxed obstacle piece lies inside its unrelaxed one: a
// motion that avoids the unrelaxed interiors avoids the relaxed ones, and a group beyond the
// unrelaxed obstacle is beyond the relaxed one. Pairs that overlap within the tolerance at the
// start are blocked in every direction here, so they stay in one group; plans the tolerance
// would allow beyond that are left to the exact search.
#pragma once

#include <functional>
#include <optional>

#include "sequence/scene_3d.hpp"

namespace tsep::detail {

struct GridSearchStats {
  long states = 0;    // placements reached
  long revisits = 0;  // moves that led to a placement already seen
};

// The plan (one step per run of equal moves, the last one out along its axis, scaled so that the
// groups end apart) and groups of a separation, or nullopt: not applicable (some piece is not an
// integer box, or options the search does not model: precedence constraints), no way out within
// max_states placements (at most 2 * 10^7 / 3k of them, for memory), or `stop` said so (checked
// now and then).
std::optional<QueryResult> grid_sequence_3d(const Scene3& scene, const QueryOptions& options,
                                            long max_states, const std::function<bool()>& stop,
                                            GridSearchStats& stats);

}  // namespace tsep::detail
