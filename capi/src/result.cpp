// tsep_assembly_check and the getters of tsep_result: the queries of CONTRACT.md section 3 and
// their answers (section 4).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "capi_internal.hpp"
#include "tsep/cad.hpp"

namespace {

using tsep::capi::fail;
using tsep::capi::guard;
using tsep::capi::require;

// The order of TSEP_QUERY_* is the order of tsep::Query; the table keeps them in step.
constexpr tsep::Query kQueries[] = {tsep::Query::kSingle,   tsep::Query::kOneshot,
                                    tsep::Query::kSequence, tsep::Query::kDisassemble,
                                    tsep::Query::kExpand,   tsep::Query::kOverlap};
static_assert(TSEP_QUERY_SINGLE == 0 && TSEP_QUERY_ONESHOT == 1 && TSEP_QUERY_SEQUENCE == 2 &&
              TSEP_QUERY_DISASSEMBLE == 3 && TSEP_QUERY_EXPAND == 4 && TSEP_QUERY_OVERLAP == 5);

int32_t query_code(tsep::Query q) {
  for (int32_t c = 0; c < static_cast<int32_t>(std::size(kQueries)); ++c) {
    if (kQueries[c] == q) return c;
  }
  return TSEP_QUERY_DISASSEMBLE;  // unreachable: every enumerator is in the table
}

int32_t verdict_code(tsep::Verdict v) {
  switch (v) {
    case tsep::Verdict::kSeparable:
      return TSEP_VERDICT_SEPARABLE;
    case tsep::Verdict::kNotSeparable:
      return TSEP_VERDICT_NOT_SEPARABLE;
    case tsep::Verdict::kUndecided:
      return TSEP_VERDICT_UNDECIDED;
  }
  return TSEP_VERDICT_UNDECIDED;  // unreachable: every enumerator is handled above
}

// The caller's options, checked field by field so the message names the field (the core would
// only say "out of range", or silently read a NaN as "no limit").
tsep::QueryOptions query_options(const tsep_query_options& o, int32_t part_count,
                                 const char* function) {
  tsep::QueryOptions q;
  require(o.query >= 0 && o.query < static_cast<int32_t>(std::size(kQueries)), function,
          "options->query is not a TSEP_QUERY_* value");
  q.query = kQueries[o.query];
  require(!std::isnan(o.tolerance) && !(o.tolerance > tsep::kMaxMagnitude), function,
          "options->tolerance is NaN, infinite or beyond 1e30");
  q.tolerance = o.tolerance < 0.0 ? -1.0 : o.tolerance;
  // An infinite time limit is no limit, which the core's comparison already does right.
  require(!std::isnan(o.time_limit) && o.time_limit >= 0.0, function,
          "options->time_limit is NaN or negative");
  q.time_limit = o.time_limit;
  require(o.max_cells >= 0, function, "options->max_cells is negative");
  q.max_cells = static_cast<long>(o.max_cells);
  require(o.target >= -1 && o.target < part_count, function,
          "options->target is neither -1 nor a part index");
  q.target = o.target;
  require(o.min_hands == 0 || o.min_hands == 1, function, "options->min_hands is neither 0 nor 1");
  q.min_hands = o.min_hands == 1;
  require(o.reduction == 0 || o.reduction == 1, function, "options->reduction is neither 0 nor 1");
  q.reduction = o.reduction == 1;
  constexpr tsep::SearchOrder kOrders[] = {
      tsep::SearchOrder::kDepthFirst, tsep::SearchOrder::kNearCurrent,
      tsep::SearchOrder::kNearInitial, tsep::SearchOrder::kCounters,
      tsep::SearchOrder::kActiveParts};
  require(o.order >= 0 && o.order < static_cast<int32_t>(std::size(kOrders)), function,
          "options->order is not a TSEP_ORDER_* value");
  q.order = kOrders[o.order];
  constexpr tsep::DnodeReduction kReductions[] = {
      tsep::DnodeReduction::kAuto, tsep::DnodeReduction::kNone, tsep::DnodeReduction::kTriples,
      tsep::DnodeReduction::kConstruction};
  require(
      o.dnode_reduction >= 0 && o.dnode_reduction < static_cast<int32_t>(std::size(kReductions)),
      function, "options->dnode_reduction is not a TSEP_DNODE_REDUCTION_* value");
  q.dnode_reduction = kReductions[o.dnode_reduction];
  require(o.decouple == 0 || o.decouple == 1, function, "options->decouple is neither 0 nor 1");
  q.decouple = o.decouple == 1;
  require(o.difference_constraints == 0 || o.difference_constraints == 1, function,
          "options->difference_constraints is neither 0 nor 1");
  q.difference_constraints = o.difference_constraints == 1;
  require(o.grid_search == 0 || o.grid_search == 1, function,
          "options->grid_search is neither 0 nor 1");
  q.grid_search = o.grid_search == 1;
  require(o.max_groups >= 0, function, "options->max_groups is negative");
  q.max_groups = o.max_groups;
  require(o.max_memory >= 0, function, "options->max_memory is negative");
  q.max_memory = static_cast<long long>(o.max_memory);
  require(std::isfinite(o.max_overlap) && o.max_overlap <= tsep::kMaxMagnitude, function,
          "options->max_overlap is not finite or beyond 1e30");
  q.max_overlap = o.max_overlap;
  require(o.before_count >= 0, function, "options->before_count is negative");
  require(o.before_count == 0 || o.before_parts != nullptr, function,
          "options->before_parts is NULL");
  for (int32_t k = 0; k < o.before_count; ++k) {
    const int32_t a = o.before_parts[2 * k], b = o.before_parts[2 * k + 1];
    require(a >= 0 && a < part_count && b >= 0 && b < part_count, function,
            "options->before_parts holds an index outside [0, part count)");
    require(a != b, function, "options->before_parts holds a pair of one part with itself");
    q.before.emplace_back(a, b);
  }
  require(o.fixed_count >= 0, function, "options->fixed_count is negative");
  require(o.fixed_count == 0 || o.fixed_parts != nullptr, function, "options->fixed_parts is NULL");
  for (int32_t k = 0; k < o.fixed_count; ++k) {
    require(o.fixed_parts[k] >= 0 && o.fixed_parts[k] < part_count, function,
            "options->fixed_parts holds an index outside [0, part count)");
    q.extra_fixed.push_back(o.fixed_parts[k]);
  }
  return q;
}

const tsep::PlanStep& step_at(const tsep_result* r, int32_t step, const char* function) {
  const auto& steps = r->result.plan.steps;
  require(step >= 0 && static_cast<size_t>(step) < steps.size(), function,
          "step is outside [0, step count)");
  return steps[static_cast<size_t>(step)];
}

int32_t size32(size_t n, const char* function) {
  require(n <= static_cast<size_t>(INT32_MAX), function, "more than INT32_MAX entries");
  return static_cast<int32_t>(n);
}

// The tree of a disassemble result in preorder: a node, then its children's subtrees in order.
void flatten(const tsep::DisassemblyNode& n, int32_t parent, std::vector<tsep_result::Node>& out) {
  const auto index = static_cast<int32_t>(out.size());
  out.push_back({&n, parent, {}});
  for (const tsep::DisassemblyNode& c : n.children) {
    const auto child = static_cast<int32_t>(out.size());
    out[static_cast<size_t>(index)].children.push_back(child);
    flatten(c, index, out);
  }
}

const tsep_result::Node& node_at(const tsep_result* r, int32_t node, const char* function) {
  require(node >= 0 && static_cast<size_t>(node) < r->nodes.size(), function,
          "node is outside [0, node count)");
  return r->nodes[static_cast<size_t>(node)];
}

const tsep::PlanStep& node_step_at(const tsep_result* r, int32_t node, int32_t step,
                                   const char* function) {
  const auto& steps = node_at(r, node, function).node->plan.steps;
  require(step >= 0 && static_cast<size_t>(step) < steps.size(), function,
          "step is outside [0, step count of the node)");
  return steps[static_cast<size_t>(step)];
}

// Move `move` of a step (tsep_result_step_move and tsep_result_node_step_move): nothing is
// written on failure, the part index included.
int32_t read_move(int32_t* part, double* translation, int32_t capacity, const tsep::PlanStep& step,
                  int32_t move, const char* function) {
  const auto& moves = step.moves;
  require(move >= 0 && static_cast<size_t>(move) < moves.size(), function,
          "move is outside [0, move count of the step)");
  const tsep::Move& m = moves[static_cast<size_t>(move)];
  if (translation != nullptr) {
    require(capacity >= 0, function, "capacity is negative");
    int32_t n = 0;
    const int32_t status =
        tsep::capi::copy_values(&n, translation, capacity, m.translation, function);
    if (status != TSEP_OK) return status;
  }
  *part = m.part;
  return TSEP_OK;
}

// The C callback behind QueryOptions::progress. A C++ exception from the client's callback is
// kept here (never thrown through the core's search) and rethrown once the query has returned,
// where the guard turns it into a status.
struct ProgressBridge {
  tsep_progress_callback callback = nullptr;
  void* user_data = nullptr;
  std::exception_ptr error;

  bool operator()(const tsep::QueryStats& s) {
    if (error) return false;
    tsep_progress p{};
    p.struct_size = sizeof p;
    p.cells = s.cells;
    p.door_tests = s.door_tests;
    p.visited = s.visited;
    p.seconds = s.seconds;
    try {
      return callback(&p, user_data) == 0;
    } catch (...) {
      error = std::current_exception();
      return false;
    }
  }
};

}  // namespace

extern "C" {

int32_t tsep_query_options_init(tsep_query_options* options, size_t struct_size) {
  return guard([&] {
    require(options != nullptr, "tsep_query_options_init", "options is NULL");
    if (struct_size < TSEP_FIELD_END(tsep_query_options, struct_size)) {
      return fail(TSEP_ERROR_STRUCT_SIZE, "tsep_query_options_init: struct_size is " +
                                              std::to_string(struct_size) +
                                              "; pass sizeof(tsep_query_options)");
    }
    // Defaults built in full, then copied only as far as the caller's struct reaches.
    tsep_query_options defaults{};
    defaults.struct_size = struct_size;
    defaults.query = TSEP_QUERY_DISASSEMBLE;  // CONTRACT.md section 3: the default query
    defaults.tolerance = -1.0;
    defaults.time_limit = 0.0;
    defaults.max_cells = 0;
    defaults.target = -1;
    defaults.min_hands = 0;
    defaults.fixed_parts = nullptr;
    defaults.fixed_count = 0;
    defaults.reduction = 1;
    defaults.progress = nullptr;
    defaults.progress_user_data = nullptr;
    defaults.order = TSEP_ORDER_DEPTH_FIRST;
    defaults.dnode_reduction = TSEP_DNODE_REDUCTION_AUTO;
    defaults.decouple = 1;
    defaults.difference_constraints = 1;
    defaults.before_parts = nullptr;
    defaults.before_count = 0;
    defaults.grid_search = 1;
    defaults.max_groups = 0;
    defaults.max_memory = 0;
    defaults.max_overlap = -1.0;
    std::memcpy(options, &defaults, std::min(struct_size, sizeof(tsep_query_options)));
    return TSEP_OK;
  });
}

int32_t tsep_assembly_check(tsep_result** out, const tsep_assembly* assembly,
                            const tsep_query_options* options) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_check";
    require(out != nullptr, kFn, "out is NULL");
    *out = nullptr;
    require(assembly != nullptr, kFn, "assembly is NULL");
    const tsep::Assembly& a = assembly->assembly;
    const int32_t part_count = size32(a.parts.size(), kFn);
    tsep_query_options given;
    if (options != nullptr) {
      // Every field of the first version is read, so the struct must reach the last of them.
      if (options->struct_size < TSEP_FIELD_END(tsep_query_options, fixed_count)) {
        return fail(TSEP_ERROR_STRUCT_SIZE, "tsep_assembly_check: options->struct_size is " +
                                                std::to_string(options->struct_size) +
                                                "; call tsep_query_options_init first");
      }
    }
    // Defaults first, then the caller's fields as far as its struct reaches (an older caller's
    // struct ends before the fields added later).
    tsep_query_options_init(&given, sizeof given);
    if (options != nullptr) {
      const tsep_query_options defaults = given;
      std::memcpy(&given, options, std::min(options->struct_size, sizeof given));
      given.struct_size = sizeof given;
      // A struct that ends inside a later field: that field keeps its default (a partly copied
      // pointer would be garbage).
      const size_t size = options->struct_size;
      if (size < TSEP_FIELD_END(tsep_query_options, reduction))
        given.reduction = defaults.reduction;
      if (size < TSEP_FIELD_END(tsep_query_options, progress)) given.progress = nullptr;
      if (size < TSEP_FIELD_END(tsep_query_options, progress_user_data)) {
        given.progress_user_data = nullptr;
      }
      if (size < TSEP_FIELD_END(tsep_query_options, order)) given.order = defaults.order;
      if (size < TSEP_FIELD_END(tsep_query_options, dnode_reduction)) {
        given.dnode_reduction = defaults.dnode_reduction;
      }
      if (size < TSEP_FIELD_END(tsep_query_options, decouple)) given.decouple = defaults.decouple;
      if (size < TSEP_FIELD_END(tsep_query_options, difference_constraints)) {
        given.difference_constraints = defaults.difference_constraints;
      }
      if (size < TSEP_FIELD_END(tsep_query_options, before_count)) {
        given.before_parts = nullptr;
        given.before_count = 0;
      }
      if (size < TSEP_FIELD_END(tsep_query_options, grid_search)) {
        given.grid_search = defaults.grid_search;
      }
      if (size < TSEP_FIELD_END(tsep_query_options, max_groups)) {
        given.max_groups = defaults.max_groups;
      }
      if (size < TSEP_FIELD_END(tsep_query_options, max_memory)) {
        given.max_memory = defaults.max_memory;
      }
      if (size < TSEP_FIELD_END(tsep_query_options, max_overlap)) {
        given.max_overlap = defaults.max_overlap;
      }
    }
    tsep::QueryOptions q = query_options(given, part_count, kFn);
    // Shared with the std::function (which copies its target): the exception is read back below.
    auto bridge = std::make_shared<ProgressBridge>();
    if (given.progress != nullptr) {
      bridge->callback = given.progress;
      bridge->user_data = given.progress_user_data;
      q.progress = [bridge](const tsep::QueryStats& s) { return (*bridge)(s); };
    }
    auto handle = std::make_unique<tsep_result>();
    // check_assembly normalizes (a copy of) the assembly itself and throws BadInputError for
    // invalid geometry or placement, UnsupportedError for what this version lacks.
    handle->result = tsep::check_assembly(a, q);
    if (bridge->error) {
      try {
        std::rethrow_exception(bridge->error);
      } catch (const std::exception& e) {
        return fail(TSEP_ERROR_INTERNAL,
                    std::string(kFn) + ": the progress callback threw an exception: " + e.what());
      } catch (...) {
        return fail(TSEP_ERROR_INTERNAL,
                    std::string(kFn) + ": the progress callback threw an exception");
      }
    }
    if (handle->result.disassembly) flatten(*handle->result.disassembly, -1, handle->nodes);
    handle->dimension = a.dimension;
    handle->part_count = part_count;
    handle->json = tsep::result_json(a, handle->result);
    handle->assembly = a;
    *out = handle.release();
    return TSEP_OK;
  });
}

void tsep_result_destroy(tsep_result* result) { delete result; }

int32_t tsep_result_query(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_query";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = query_code(result->result.query);
    return TSEP_OK;
  });
}

int32_t tsep_result_verdict(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_verdict";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = verdict_code(result->result.verdict);
    return TSEP_OK;
  });
}

int32_t tsep_result_reason(size_t* length, char* buffer, size_t capacity,
                           const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_reason";
    require(length != nullptr, kFn, "length is NULL");
    require(result != nullptr, kFn, "result is NULL");
    return tsep::capi::copy_text(length, buffer, capacity, result->result.reason, kFn);
  });
}

int32_t tsep_result_verified(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_verified";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = result->result.verified ? 1 : 0;
    return TSEP_OK;
  });
}

int32_t tsep_result_dimension(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_dimension";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = result->dimension;
    return TSEP_OK;
  });
}

int32_t tsep_result_part_count(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_part_count";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = result->part_count;
    return TSEP_OK;
  });
}

int32_t tsep_result_hands(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_hands";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = result->result.hands < 0 ? -1 : result->result.hands;
    return TSEP_OK;
  });
}

int32_t tsep_result_hands_minimal(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_hands_minimal";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = result->result.hands < 0 ? -1 : result->result.hands_minimal;
    return TSEP_OK;
  });
}

int32_t tsep_result_group_count(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_group_count";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = size32(result->result.groups.size(), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_result_group(int32_t* count, int32_t* parts, int32_t capacity,
                          const tsep_result* result, int32_t g) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_group";
    require(count != nullptr, kFn, "count is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const auto& groups = result->result.groups;
    require(g >= 0 && static_cast<size_t>(g) < groups.size(), kFn, "g is outside [0, group count)");
    return tsep::capi::copy_values(count, parts, capacity, groups[static_cast<size_t>(g)], kFn);
  });
}

int32_t tsep_result_step_count(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_step_count";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = size32(result->result.plan.steps.size(), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_result_step_move_count(int32_t* out, const tsep_result* result, int32_t step) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_step_move_count";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = size32(step_at(result, step, kFn).moves.size(), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_result_step_move(int32_t* part, double* translation, int32_t capacity,
                              const tsep_result* result, int32_t step, int32_t move) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_step_move";
    require(part != nullptr, kFn, "part is NULL");
    require(result != nullptr, kFn, "result is NULL");
    return read_move(part, translation, capacity, step_at(result, step, kFn), move, kFn);
  });
}

int32_t tsep_result_node_count(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_node_count";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = size32(result->nodes.size(), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_result_node_info(tsep_node_info* out, const tsep_result* result, int32_t node) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_node_info";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const size_t size = out->struct_size;
    if (size < TSEP_FIELD_END(tsep_node_info, parent)) {
      return fail(TSEP_ERROR_STRUCT_SIZE, "tsep_result_node_info: out->struct_size is " +
                                              std::to_string(size) +
                                              "; set it to sizeof(tsep_node_info)");
    }
    const tsep_result::Node& e = node_at(result, node, kFn);
    const tsep::DisassemblyNode& n = *e.node;
    // Only the fields inside the caller's struct are written (see tsep_result_get_stats).
    out->parent = e.parent;
    if (size >= TSEP_FIELD_END(tsep_node_info, verdict)) out->verdict = verdict_code(n.verdict);
    if (size >= TSEP_FIELD_END(tsep_node_info, part_count))
      out->part_count = size32(n.parts.size(), kFn);
    if (size >= TSEP_FIELD_END(tsep_node_info, group_count))
      out->group_count = size32(n.groups.size(), kFn);
    if (size >= TSEP_FIELD_END(tsep_node_info, child_count))
      out->child_count = size32(e.children.size(), kFn);
    if (size >= TSEP_FIELD_END(tsep_node_info, step_count))
      out->step_count = size32(n.plan.steps.size(), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_result_node_child(int32_t* out, const tsep_result* result, int32_t node, int32_t c) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_node_child";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const auto& children = node_at(result, node, kFn).children;
    require(c >= 0 && static_cast<size_t>(c) < children.size(), kFn,
            "c is outside [0, child count of the node)");
    *out = children[static_cast<size_t>(c)];
    return TSEP_OK;
  });
}

int32_t tsep_result_node_parts(int32_t* count, int32_t* parts, int32_t capacity,
                               const tsep_result* result, int32_t node) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_node_parts";
    require(count != nullptr, kFn, "count is NULL");
    require(result != nullptr, kFn, "result is NULL");
    return tsep::capi::copy_values(count, parts, capacity, node_at(result, node, kFn).node->parts,
                                   kFn);
  });
}

int32_t tsep_result_node_group(int32_t* count, int32_t* parts, int32_t capacity,
                               const tsep_result* result, int32_t node, int32_t g) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_node_group";
    require(count != nullptr, kFn, "count is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const auto& groups = node_at(result, node, kFn).node->groups;
    require(g >= 0 && static_cast<size_t>(g) < groups.size(), kFn,
            "g is outside [0, group count of the node)");
    return tsep::capi::copy_values(count, parts, capacity, groups[static_cast<size_t>(g)], kFn);
  });
}

int32_t tsep_result_node_reason(size_t* length, char* buffer, size_t capacity,
                                const tsep_result* result, int32_t node) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_node_reason";
    require(length != nullptr, kFn, "length is NULL");
    require(result != nullptr, kFn, "result is NULL");
    return tsep::capi::copy_text(length, buffer, capacity, node_at(result, node, kFn).node->reason,
                                 kFn);
  });
}

int32_t tsep_result_node_step_move_count(int32_t* out, const tsep_result* result, int32_t node,
                                         int32_t step) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_node_step_move_count";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = size32(node_step_at(result, node, step, kFn).moves.size(), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_result_node_step_move(int32_t* part, double* translation, int32_t capacity,
                                   const tsep_result* result, int32_t node, int32_t step,
                                   int32_t move) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_node_step_move";
    require(part != nullptr, kFn, "part is NULL");
    require(result != nullptr, kFn, "result is NULL");
    return read_move(part, translation, capacity, node_step_at(result, node, step, kFn), move, kFn);
  });
}

int32_t tsep_result_velocity(int32_t* count, double* values, int32_t capacity,
                             const tsep_result* result, int32_t i) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_velocity";
    require(count != nullptr, kFn, "count is NULL");
    require(result != nullptr, kFn, "result is NULL");
    require(i >= 0 && i < result->part_count, kFn, "i is outside [0, part count)");
    const auto& velocities = result->result.velocities;
    // Queries without velocities (sequence, ...) answer count 0 for every part.
    static const std::vector<double> kNone;
    const std::vector<double>& v =
        velocities.empty() ? kNone : velocities.at(static_cast<size_t>(i));
    return tsep::capi::copy_values(count, values, capacity, v, kFn);
  });
}

int32_t tsep_result_get_stats(tsep_result_stats* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_get_stats";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const size_t size = out->struct_size;
    if (size < TSEP_FIELD_END(tsep_result_stats, cells)) {
      return fail(TSEP_ERROR_STRUCT_SIZE, "tsep_result_get_stats: out->struct_size is " +
                                              std::to_string(size) +
                                              "; set it to sizeof(tsep_result_stats)");
    }
    // Only the fields inside the caller's struct are written (see tsep_cell_result_stats).
    const tsep::QueryStats& s = result->result.stats;
    out->cells = s.cells;
    if (size >= TSEP_FIELD_END(tsep_result_stats, door_tests)) out->door_tests = s.door_tests;
    if (size >= TSEP_FIELD_END(tsep_result_stats, visited)) out->visited = s.visited;
    if (size >= TSEP_FIELD_END(tsep_result_stats, unboundedness_tests))
      out->unboundedness_tests = s.unboundedness_tests;
    if (size >= TSEP_FIELD_END(tsep_result_stats, lp_solves)) out->lp_solves = s.lp_solves;
    if (size >= TSEP_FIELD_END(tsep_result_stats, seconds)) out->seconds = s.seconds;
    if (size >= TSEP_FIELD_END(tsep_result_stats, disjunctions)) out->disjunctions = s.disjunctions;
    if (size >= TSEP_FIELD_END(tsep_result_stats, disjunctions_left))
      out->disjunctions_left = s.disjunctions_left;
    if (size >= TSEP_FIELD_END(tsep_result_stats, subproblems)) out->subproblems = s.subproblems;
    return TSEP_OK;
  });
}

int32_t tsep_result_json(size_t* length, char* buffer, size_t capacity, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_json";
    require(length != nullptr, kFn, "length is NULL");
    require(result != nullptr, kFn, "result is NULL");
    return tsep::capi::copy_text(length, buffer, capacity, result->json, kFn);
  });
}

int32_t tsep_result_svg(size_t* length, char* buffer, size_t capacity, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_svg";
    require(length != nullptr, kFn, "length is NULL");
    require(result != nullptr, kFn, "result is NULL");
    if (result->dimension != 2) {
      return fail(TSEP_ERROR_UNSUPPORTED, "tsep_result_svg: drawings are 2D only");
    }
    const std::string svg = tsep::plan_svg_2d(result->assembly, result->result);
    return tsep::capi::copy_text(length, buffer, capacity, svg, kFn);
  });
}

int32_t tsep_result_write_exploded_step(const tsep_result* result, const char* path) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_write_exploded_step";
    require(result != nullptr, kFn, "result is NULL");
    require(path != nullptr, kFn, "path is NULL");
    if (!result->assembly.cad) {
      return fail(TSEP_ERROR_UNSUPPORTED, std::string(kFn) +
                                              ": the assembly was not read from a STEP or BREP "
                                              "file, so there is no CAD model to write");
    }
    const std::vector<tsep::Vec3> offsets = tsep::plan_offsets(result->result, result->part_count);
    tsep::write_exploded_cad(result->assembly, offsets, path);
    return TSEP_OK;
  });
}

}  // extern "C"

int32_t tsep_result_overlap(tsep_overlap_info* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_overlap";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    require(out->struct_size >= TSEP_FIELD_END(tsep_overlap_info, available), kFn,
            "out->struct_size is too small");
    tsep_overlap_info info{};
    info.struct_size = out->struct_size;
    if (const auto& o = result->result.overlap) {
      info.available = 1;
      info.found = o->found ? 1 : 0;
      info.total = o->total;
      info.max = o->max;
      info.contact_max = o->contact_max;
      info.least_contact_max = o->least_contact_max;
      info.bound = o->bound;
      info.lower = o->lower;
      info.resolution = o->resolution;
      info.minimal = o->minimal ? 1 : 0;
      info.pair_count = size32(o->pairs.size(), kFn);
      info.searches = o->searches;
    }
    std::memcpy(out, &info, std::min(out->struct_size, sizeof info));
    return TSEP_OK;
  });
}

namespace {

const tsep::PairOverlap& overlap_pair_at(const tsep_result* r, int32_t index,
                                         const char* function) {
  require(r->result.overlap.has_value(), function, "the result is not of the overlap query");
  const auto& pairs = r->result.overlap->pairs;
  require(index >= 0 && static_cast<size_t>(index) < pairs.size(), function,
          "index is outside [0, pair_count)");
  return pairs[static_cast<size_t>(index)];
}

}  // namespace

int32_t tsep_result_overlap_pair(int32_t* a, int32_t* b, double* amount, int32_t* step,
                                 int32_t* contact_count, int32_t* feature_count,
                                 const tsep_result* result, int32_t index) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_overlap_pair";
    require(a != nullptr && b != nullptr && amount != nullptr && step != nullptr &&
                contact_count != nullptr && feature_count != nullptr,
            kFn, "an output pointer is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const tsep::PairOverlap& p = overlap_pair_at(result, index, kFn);
    *a = p.a;
    *b = p.b;
    *amount = p.amount;
    *step = p.step;
    *contact_count = size32(p.contacts.size(), kFn);
    *feature_count = size32(p.features.size(), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_result_overlap_contact(double* depth, int32_t* step, double* direction,
                                    int32_t capacity, const tsep_result* result, int32_t index,
                                    int32_t contact) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_overlap_contact";
    require(depth != nullptr && step != nullptr && direction != nullptr, kFn,
            "an output pointer is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const tsep::PairOverlap& p = overlap_pair_at(result, index, kFn);
    require(contact >= 0 && static_cast<size_t>(contact) < p.contacts.size(), kFn,
            "contact is outside [0, contact_count)");
    require(capacity >= result->dimension, kFn, "capacity is smaller than the dimension");
    const tsep::OverlapContact& c = p.contacts[static_cast<size_t>(contact)];
    *depth = c.depth;
    *step = c.step;
    for (size_t d = 0; d < c.direction.size(); ++d) direction[d] = c.direction[d];
    return TSEP_OK;
  });
}

int32_t tsep_result_overlap_feature(int32_t* part, int32_t* kind, int32_t* feature_index,
                                    int32_t* face, const tsep_result* result, int32_t index,
                                    int32_t feature) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_overlap_feature";
    require(part != nullptr && kind != nullptr && feature_index != nullptr && face != nullptr, kFn,
            "an output pointer is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const tsep::PairOverlap& p = overlap_pair_at(result, index, kFn);
    require(feature >= 0 && static_cast<size_t>(feature) < p.features.size(), kFn,
            "feature is outside [0, feature_count)");
    const tsep::OverlapFeature& f = p.features[static_cast<size_t>(feature)];
    *part = f.part;
    *kind = f.kind == "edge"       ? TSEP_FEATURE_EDGE
            : f.kind == "triangle" ? TSEP_FEATURE_TRIANGLE
            : f.kind == "box_face" ? TSEP_FEATURE_BOX_FACE
                                   : TSEP_FEATURE_PIECE;
    *feature_index = f.index;
    *face = f.face >= 1 ? f.face : -1;
    return TSEP_OK;
  });
}

int32_t tsep_result_axis_blocking_count(int32_t* out, const tsep_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_axis_blocking_count";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = size32(result->result.axis_blocking.size(), kFn);
    return TSEP_OK;
  });
}

namespace {

const tsep::AxisBlocking& blocking_at(const tsep_result* r, int32_t index, const char* function) {
  const auto& rows = r->result.axis_blocking;
  require(index >= 0 && static_cast<size_t>(index) < rows.size(), function,
          "index is outside [0, tsep_result_axis_blocking_count)");
  return rows[static_cast<size_t>(index)];
}

}  // namespace

int32_t tsep_result_axis_blocking_part(int32_t* part, const tsep_result* result, int32_t index) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_axis_blocking_part";
    require(part != nullptr, kFn, "part is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *part = blocking_at(result, index, kFn).part;
    return TSEP_OK;
  });
}

int32_t tsep_result_axis_blockers(int32_t* count, int32_t* parts, int32_t capacity,
                                  const tsep_result* result, int32_t index, int32_t direction) {
  return guard([&] {
    constexpr const char* kFn = "tsep_result_axis_blockers";
    require(count != nullptr, kFn, "count is NULL");
    require(result != nullptr, kFn, "result is NULL");
    require(direction >= 0 && direction < 6, kFn, "direction is outside [0, 6)");
    const tsep::AxisBlocking& row = blocking_at(result, index, kFn);
    return tsep::capi::copy_values(count, parts, capacity,
                                   row.blockers[static_cast<size_t>(direction)], kFn);
  });
}
