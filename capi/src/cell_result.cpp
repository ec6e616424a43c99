// tsep_cell_test and the getters of tsep_cell_result: linear unboundedness testing (Table 4.1,
// Section 4.1.2) with the exactly re-checked certificate.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <string>

#include "capi_internal.hpp"
#include "tsep/cell_io.hpp"

namespace {

using tsep::capi::fail;
using tsep::capi::guard;
using tsep::capi::require;

int32_t verdict_code(tsep::CellVerdict v) {
  switch (v) {
    case tsep::CellVerdict::kUnbounded:
      return TSEP_CELL_UNBOUNDED;
    case tsep::CellVerdict::kBounded:
      return TSEP_CELL_BOUNDED;
    case tsep::CellVerdict::kEmpty:
      return TSEP_CELL_EMPTY;
  }
  return TSEP_CELL_BOUNDED;  // unreachable: every enumerator is handled above
}

bool is_unbounded(const tsep_cell_result* r) {
  return r->result.verdict == tsep::CellVerdict::kUnbounded;
}

}  // namespace

extern "C" {

int32_t tsep_cell_options_init(tsep_cell_options* options, size_t struct_size) {
  return guard([&] {
    require(options != nullptr, "tsep_cell_options_init", "options is NULL");
    if (struct_size < TSEP_FIELD_END(tsep_cell_options, struct_size)) {
      return fail(TSEP_ERROR_STRUCT_SIZE, "tsep_cell_options_init: struct_size is " +
                                              std::to_string(struct_size) +
                                              "; pass sizeof(tsep_cell_options)");
    }
    // Defaults built in full, then copied only as far as the caller's struct reaches.
    tsep_cell_options defaults{};
    defaults.struct_size = struct_size;
    defaults.method = TSEP_METHOD_NEW;
    std::memcpy(options, &defaults, std::min(struct_size, sizeof(tsep_cell_options)));
    return TSEP_OK;
  });
}

int32_t tsep_cell_test(tsep_cell_result** out, const tsep_cell* cell,
                       const tsep_cell_options* options) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_test";
    require(out != nullptr, kFn, "out is NULL");
    *out = nullptr;
    require(cell != nullptr, kFn, "cell is NULL");
    tsep::UnboundedOptions opts;
    opts.exact_check = true;  // every answer of the C ABI carries a re-checked certificate
    if (options != nullptr) {
      if (options->struct_size < TSEP_FIELD_END(tsep_cell_options, method)) {
        return fail(TSEP_ERROR_STRUCT_SIZE, "tsep_cell_test: options->struct_size is " +
                                                std::to_string(options->struct_size) +
                                                "; call tsep_cell_options_init first");
      }
      require(options->method == TSEP_METHOD_NEW || options->method == TSEP_METHOD_SIMPLE, kFn,
              "options->method is neither TSEP_METHOD_NEW nor TSEP_METHOD_SIMPLE");
      opts.method = options->method == TSEP_METHOD_NEW ? tsep::UnboundedMethod::kNew
                                                       : tsep::UnboundedMethod::kSimple;
    }
    auto handle = std::make_unique<tsep_cell_result>();
    handle->method = opts.method;
    handle->result = tsep::test_unboundedness(cell->cell, opts);
    handle->json = tsep::cell_result_json(handle->result, handle->method);
    *out = handle.release();
    return TSEP_OK;
  });
}

void tsep_cell_result_destroy(tsep_cell_result* result) { delete result; }

int32_t tsep_cell_result_verdict(int32_t* out, const tsep_cell_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_result_verdict";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = verdict_code(result->result.verdict);
    return TSEP_OK;
  });
}

int32_t tsep_cell_result_direction(int32_t* count, double* values, int32_t capacity,
                                   const tsep_cell_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_result_direction";
    require(count != nullptr, kFn, "count is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const auto& u = result->result.direction;
    const int32_t n = is_unbounded(result) ? static_cast<int32_t>(u.size()) : 0;
    *count = n;
    if (values == nullptr) return TSEP_OK;
    require(capacity >= 0, kFn, "capacity is negative");
    if (capacity < n) {
      return fail(TSEP_ERROR_BUFFER_TOO_SMALL, std::string(kFn) + ": capacity " +
                                                   std::to_string(capacity) + " is below the " +
                                                   std::to_string(n) + " entries");
    }
    for (int32_t i = 0; i < n; ++i) values[i] = u[static_cast<size_t>(i)];
    return TSEP_OK;
  });
}

int32_t tsep_cell_result_direction_is_exact(int32_t* out, const tsep_cell_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_result_direction_is_exact";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = is_unbounded(result) && result->result.direction_is_exact ? 1 : 0;
    return TSEP_OK;
  });
}

int32_t tsep_cell_result_direction_exact(size_t* length, char* buffer, size_t capacity,
                                         const tsep_cell_result* result, int32_t i) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_result_direction_exact";
    require(length != nullptr, kFn, "length is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const auto& u = result->result.direction_exact;
    const size_t n = is_unbounded(result) ? u.size() : 0;
    require(i >= 0 && static_cast<size_t>(i) < n, kFn,
            "i is outside [0, count) of the direction (is the cell unbounded?)");
    return tsep::capi::copy_text(length, buffer, capacity, u[static_cast<size_t>(i)], kFn);
  });
}

int32_t tsep_cell_result_stats(tsep_cell_stats* out, const tsep_cell_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_result_stats";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    const size_t size = out->struct_size;
    if (size < TSEP_FIELD_END(tsep_cell_stats, lp_solves)) {
      return fail(TSEP_ERROR_STRUCT_SIZE, "tsep_cell_result_stats: out->struct_size is " +
                                              std::to_string(size) +
                                              "; set it to sizeof(tsep_cell_stats)");
    }
    // Only the fields inside the caller's struct are written: an older client's smaller struct
    // stays intact, a newer client's extra fields are left as they are.
    const tsep::UnboundedStats& s = result->result.stats;
    out->lp_solves = s.lp_solves;
    if (size >= TSEP_FIELD_END(tsep_cell_stats, feasibility_tests))
      out->feasibility_tests = s.feasibility_tests;
    if (size >= TSEP_FIELD_END(tsep_cell_stats, decided_by_step))
      out->decided_by_step = s.decided_by_step;
    if (size >= TSEP_FIELD_END(tsep_cell_stats, rank)) out->rank = s.rank;
    if (size >= TSEP_FIELD_END(tsep_cell_stats, seconds)) out->seconds = s.seconds;
    if (size >= TSEP_FIELD_END(tsep_cell_stats, seconds_exact))
      out->seconds_exact = s.seconds_exact;
    return TSEP_OK;
  });
}

int32_t tsep_cell_result_verified(int32_t* out, const tsep_cell_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_result_verified";
    require(out != nullptr, kFn, "out is NULL");
    require(result != nullptr, kFn, "result is NULL");
    *out = result->result.verified ? 1 : 0;
    return TSEP_OK;
  });
}

int32_t tsep_cell_result_json(size_t* length, char* buffer, size_t capacity,
                              const tsep_cell_result* result) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_result_json";
    require(length != nullptr, kFn, "length is NULL");
    require(result != nullptr, kFn, "result is NULL");
    return tsep::capi::copy_text(length, buffer, capacity, result->json, kFn);
  });
}

}  // extern "C"
