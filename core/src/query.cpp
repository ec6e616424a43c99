// The query entry point: dispatch by dimension and query, independent verification of every
// plan before it is returned.
#include "tsep/query.hpp"

#include <stdexcept>

#include "cspace/pair_space_3d.hpp"
#include "oneshot/scene_2d.hpp"
#include "tsep/error.hpp"

namespace tsep {

QueryResult check_assembly(const Assembly& input, const QueryOptions& options) {
  Assembly a = input;
  normalize_assembly(a);
  if (a.dimension != 2) {
    // A bad 3D file is reported as such (bad geometry, an overlapping placement) before the
    // answer that its queries are still to come.
    detail::check_assembly_3d(a);
    throw UnsupportedError(
        "queries on 3D assemblies are not available yet (only dimension 2); the 3D geometry and "
        "its initial placement are valid");
  }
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
  if (a.parts.size() < 2 && options.query != Query::kOverlap) {
    // Nothing to separate: one part (or none) is trivially apart from the rest.
    r.query = options.query;
    r.verdict = Verdict::kSeparable;
    for (int i = 0; i < static_cast<int>(a.parts.size()); ++i) r.groups.push_back({i});
    if (options.query == Query::kSingle || options.query == Query::kOneshot) {
      r.velocities.assign(a.parts.size(), std::vector<double>(2, 0.0));
      r.hands = 0;
    }
    if (options.query == Query::kDisassemble) {
      DisassemblyNode leaf;
      for (int i = 0; i < static_cast<int>(a.parts.size()); ++i) leaf.parts.push_back(i);
      leaf.verdict = Verdict::kSeparable;
      leaf.groups = r.groups;
      r.disassembly = std::move(leaf);
    }
    r.verified = true;
    return r;
  }
  // The placement is validated first, so that a bad file is reported as such whatever is asked.
  detail::Scene2 scene = detail::build_scene_2d(a, options);
  if (options.query == Query::kOverlap) {
    throw UnsupportedError(std::string("query '") + to_string(options.query) +
                           "' is not available yet (available: single, oneshot, sequence, "
                           "disassemble, expand)");
  }
  if (options.query == Query::kOneshot && options.target >= 0) {
    throw UnsupportedError("a target part is not available yet with the oneshot query");
  }
  if ((options.query == Query::kSingle || options.query == Query::kOneshot) &&
      !options.before.empty()) {
    throw UnsupportedError(std::string("precedence constraints are not available with the ") +
                           to_string(options.query) +
                           " query (available: sequence, disassemble, expand)");
  }
  switch (options.query) {
    case Query::kSingle:
      r = detail::single_2d(a, scene, options);
      break;
    case Query::kOneshot:
      r = detail::oneshot_2d(a, scene, options);
      break;
    case Query::kDisassemble:
      if (options.target >= 0) {
        // With a target the question is that part alone: the sequence query that frees it.
        QueryOptions sequence = options;
        sequence.query = Query::kSequence;
        r = detail::sequence_2d(a, scene, sequence);
      } else {
        r = detail::disassemble_2d(a, scene, options);
      }
      break;
    default:
      r = detail::sequence_2d(a, scene, options);
      break;
  }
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
