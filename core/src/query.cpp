// The query entry point: dispatch by dimension and query, independent verification of every
// plan before it is returned.
#include "tsep/query.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "cspace/pair_space_3d.hpp"
#include "geometry/convex_pieces_3d.hpp"
#include "io/io_util.hpp"
#include "limits.hpp"
#include "oneshot/scene_2d.hpp"
#include "sequence/overlap.hpp"
#include "sequence/scene_3d.hpp"
#include "tsep/error.hpp"

namespace tsep {

namespace {

// The one-shot queries take neither precedence constraints nor (oneshot) a target.
void check_oneshot_options(const QueryOptions& options) {
  if (options.query == Query::kOneshot && options.target >= 0) {
    throw UnsupportedError("a target part is not available yet with the oneshot query");
  }
  if ((options.query == Query::kSingle || options.query == Query::kOneshot) &&
      !options.before.empty()) {
    throw UnsupportedError(std::string("precedence constraints are not available with the ") +
                           to_string(options.query) +
                           " query (available: sequence, disassemble, expand)");
  }
}

// oneshot with --max-groups: the fewest hands decide. Above the bound with the minimum proven:
// not separable within it (exact); a limit before the proof: undecided.
QueryOptions oneshot_options(const QueryOptions& options) {
  QueryOptions o = options;
  if (o.max_groups > 0) o.min_hands = true;
  return o;
}

void bound_oneshot_hands(QueryResult& r, const QueryOptions& options) {
  if (options.max_groups <= 0 || r.verdict != Verdict::kSeparable ||
      r.hands <= options.max_groups) {
    return;
  }
  if (r.hands_minimal == 1) {
    r.verdict = Verdict::kNotSeparable;
  } else {
    // The proof of the minimum stopped at a limit: which one, from the statistics (the
    // limits are time, cell tests, as oneshot counts them, and a cancel, nothing else).
    r.verdict = Verdict::kUndecided;
    const bool timed = options.time_limit > 0.0 && r.stats.seconds >= options.time_limit;
    const bool cells = options.max_cells > 0 && r.stats.unboundedness_tests >= options.max_cells;
    if (r.reason.empty()) {
      r.reason = timed                        ? "time_limit"
                 : cells                      ? "cell_limit"
                 : detail::memory_limit_hit() ? "memory_limit"
                                              : "cancelled";
    }
  }
  r.plan.steps.clear();
  r.groups.clear();
  r.velocities.clear();
  r.hands = -1;
}

QueryResult check_3d_scene(const Assembly& a, const detail::Scene3& scene,
                           const QueryOptions& options);

QueryResult check_3d_limited(const Assembly& a, const QueryOptions& given) {
  // The geometry and the placement are validated first, whatever is asked. The time limit
  // holds for the whole check: the convex pieces of large meshes and the initial overlap test
  // count against it, and the query gets what is left.
  const auto start = std::chrono::steady_clock::now();
  const detail::Scene3 scene = detail::build_scene_3d(a, given);
  const double built =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  QueryOptions options = given;
  if (given.time_limit > 0.0) {
    if (built >= given.time_limit) throw detail::BuildStopped{"time_limit"};
    options.time_limit = given.time_limit - built;
  }
  check_oneshot_options(options);
  QueryResult r = check_3d_scene(a, scene, options);
  r.stats.seconds += built;
  return r;
}

QueryResult check_3d_scene(const Assembly& a, const detail::Scene3& scene,
                           const QueryOptions& options) {
  QueryResult r;
  switch (options.query) {
    case Query::kSingle:
      r = detail::single_3d(a, scene, options);
      if (options.min_hands && r.verdict == Verdict::kSeparable) r.hands_minimal = 1;
      break;
    case Query::kOneshot:
      r = detail::oneshot_3d(a, scene, oneshot_options(options));
      bound_oneshot_hands(r, options);
      break;
    case Query::kSequence:
    case Query::kExpand:
      r = detail::sequence_3d(a, scene, options);
      break;
    case Query::kDisassemble:
      if (options.target >= 0) {
        QueryOptions sequence = options;
        sequence.query = Query::kSequence;
        r = detail::sequence_3d(a, scene, sequence);
      } else {
        r = detail::disassemble_3d(a, scene, options);
      }
      break;
    case Query::kOverlap:
      // Verified inside, with each pair at the overlap the plan needs.
      return detail::overlap_3d(a, scene, options);
    default:
      throw UnsupportedError(std::string("query '") + to_string(options.query) +
                             "' is not available for 3D assemblies yet (available: single, "
                             "oneshot, sequence, disassemble, expand, overlap)");
  }
  if (!r.plan.steps.empty()) {
    const std::string problem = detail::verify_plan_3d(scene, r);
    if (!problem.empty()) {
      throw InternalError("the plan failed its independent verification: " + problem);
    }
    r.verified = true;
  }
  detail::add_axis_blocking_3d(a, scene, options, r);
  return r;
}

// The answer when pieces or pair spaces were not finished within the limits: no verdict, no
// plan, the time spent since `start`.
QueryResult stopped_result(Query query, const detail::BuildStopped& stopped,
                           std::chrono::steady_clock::time_point start) {
  QueryResult r;
  r.query = query;
  r.verdict = Verdict::kUndecided;
  r.reason = stopped.reason;
  r.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

QueryResult check_3d(const Assembly& a, const QueryOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  try {
    return check_3d_limited(a, options);
  } catch (const detail::BuildStopped& stopped) {
    return stopped_result(options.query, stopped, start);
  }
}

}  // namespace

QueryResult check_assembly(const Assembly& input, const QueryOptions& options) {
  if (options.max_memory < 0) throw std::invalid_argument("max_memory is negative");
  detail::reset_memory_limit();
  Assembly a = input;
  normalize_assembly(a);
  if (!(options.tolerance < 0.0) && !(options.tolerance <= kMaxMagnitude)) {
    throw BadInputError("the tolerance must be a finite number >= 0 and at most 1e30 (got " +
                        detail::number_text(options.tolerance) + ")");
  }
  if (a.dimension != 2 && a.dimension != 3) {
    throw std::invalid_argument("assembly dimension must be 2 or 3");
  }
  if (options.max_groups < 0) throw std::invalid_argument("max_groups is negative");
  if (options.target >= static_cast<int>(a.parts.size())) {
    throw std::invalid_argument("target part out of range");
  }
  for (const auto& [first, then] : options.before) {
    const int k = static_cast<int>(a.parts.size());
    if (first < 0 || first >= k || then < 0 || then >= k) {
      throw std::invalid_argument("precedence constraint part out of range");
    }
    if (first == then) throw std::invalid_argument("precedence constraint of a part on itself");
  }
  QueryResult r;
  // A lone 3D part's geometry is still validated (a bad mesh is bad input whatever is asked),
  // but a mesh is not decomposed: nothing moves against it (the decomposition of a mesh of
  // 30,000 triangles takes a minute, outside any time limit).
  if (a.dimension == 3 && a.parts.size() < 2) {
    for (const Part& p : a.parts) {
      if (p.kind == GeometryKind::kMesh) {
        detail::validate_part_3d(p);
      } else {
        detail::convex_pieces_3d(p);  // boxes and convex pieces: each hull must have volume
      }
    }
  }
  if (a.parts.size() < 2) {
    // Nothing to separate: one part (or none) is trivially apart from the rest.
    r.query = options.query;
    r.verdict = Verdict::kSeparable;
    for (int i = 0; i < static_cast<int>(a.parts.size()); ++i) r.groups.push_back({i});
    if (options.query == Query::kSingle || options.query == Query::kOneshot) {
      r.velocities.assign(a.parts.size(), std::vector<double>(a.dimension, 0.0));
      r.hands = 0;
    }
    if (options.query == Query::kDisassemble) {
      DisassemblyNode leaf;
      for (int i = 0; i < static_cast<int>(a.parts.size()); ++i) leaf.parts.push_back(i);
      leaf.verdict = Verdict::kSeparable;
      leaf.groups = r.groups;
      r.disassembly = std::move(leaf);
    }
    if (options.query == Query::kOverlap) {
      OverlapSummary none;
      none.bound =
          options.max_overlap >= 0.0 ? options.max_overlap : detail::default_max_overlap(a);
      none.found = true;
      none.minimal = true;
      r.overlap = none;
    }
    r.verified = true;
    return r;
  }
  if (options.query == Query::kOverlap && !(options.max_overlap < 0.0) &&
      !(options.max_overlap <= kMaxMagnitude)) {
    throw std::invalid_argument("max_overlap must be finite and at most 1e30");
  }
  if (a.dimension == 3) return check_3d(a, options);
  // The placement is validated first, so that a bad file is reported as such whatever is asked.
  // The limits hold for the pair spaces too (500,000 of them for 1,000 parts), and the query
  // gets the time left.
  const auto start = std::chrono::steady_clock::now();
  detail::Scene2 scene;
  try {
    scene = detail::build_scene_2d(a, options);
  } catch (const detail::BuildStopped& stopped) {
    return stopped_result(options.query, stopped, start);
  }
  const double built =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  QueryOptions options_left = options;
  if (options.time_limit > 0.0)
    options_left.time_limit = std::max(options.time_limit - built, 1e-9);
  if (options.query == Query::kOverlap) {
    // Verified inside, with each pair at the overlap the plan needs.
    r = detail::overlap_2d(a, scene, options_left);
    r.stats.seconds += built;
    return r;
  }
  check_oneshot_options(options_left);
  switch (options_left.query) {
    case Query::kSingle:
      r = detail::single_2d(a, scene, options_left);
      break;
    case Query::kOneshot:
      r = detail::oneshot_2d(a, scene, oneshot_options(options_left));
      bound_oneshot_hands(r, options_left);
      break;
    case Query::kDisassemble:
      if (options_left.target >= 0) {
        // With a target the question is that part alone: the sequence query that frees it.
        QueryOptions sequence = options_left;
        sequence.query = Query::kSequence;
        r = detail::sequence_2d(a, scene, sequence);
      } else {
        r = detail::disassemble_2d(a, scene, options_left);
      }
      break;
    default:
      r = detail::sequence_2d(a, scene, options_left);
      break;
  }
  r.stats.seconds += built;
  // A single-handed motion has the fewest hands there are.
  if (options.min_hands && options.query == Query::kSingle && r.verdict == Verdict::kSeparable) {
    r.hands_minimal = 1;
  }
  if (!r.plan.steps.empty()) {
    const std::string problem = detail::verify_plan_2d(scene, r);
    if (!problem.empty()) {
      throw InternalError("the plan failed its independent verification: " + problem);
    }
    r.verified = true;
  }
  return r;
}

}  // namespace tsep
