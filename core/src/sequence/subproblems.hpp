// Independent subproblems (3.5.3, the desk of 6.4.4): a part whose removal splits the graph of
// the reduced initial D-node (an articulation point, like the desk's container between its two
// cabinets) splits the search into one search per side, each with that part.
#pragma once

#include <chrono>
#include <functional>
#include <vector>

#include "sequence/dgraph_search.hpp"

namespace tsep::detail {

// The geometry's exact checks restricted to the pairs of the parts in `among` (composite
// placements over all parts; the other parts are not there).
struct SubproblemGeometry {
  // The straight motion from one placement to another avoids every obstacle.
  std::function<bool(const QVector& from, const QVector& to, const std::vector<char>& among)>
      segment_free;
  // The ray from a placement along a direction avoids every obstacle forever (so that parts with
  // different velocities get apart without collision).
  std::function<bool(const QVector& from, const QVector& dir, const std::vector<char>& among)>
      ray_free;
};

// The D-graph search of `problem`, decoupled where the reduced initial D-node allows (see the
// header comment), recursively. Exact either way:
// - every side stuck (its free component bounded on its own): the whole is stuck. The sides
//   share the articulation part, so every relative position of the whole stays bounded;
// - a side separable: its plan (the other parts resting) checked exactly on the whole with
//   `geometry`; if it holds, it is the whole's plan; if not, the whole is searched as one.
// A limit gives kLimit. stats sum every search; stats.subproblems counts the searches on parts
// of the assembly. Waypoints and direction are over all parts, as from search_dgraph.
DgraphResult search_decoupled(const DgraphProblem& problem, const SubproblemGeometry& geometry,
                              const QueryOptions& options,
                              std::chrono::steady_clock::time_point start);

// The problem restricted to the parts `parts` (sorted, indices into problem), renumbered in
// that order; when none of them is fixed, `anchor` (one of them) is held still.
DgraphProblem restrict_problem(const DgraphProblem& problem, const std::vector<int>& parts,
                               int anchor);

}  // namespace tsep::detail
