// Internals of libtsep: the handle types behind tsep.h and the one guard every extern "C" body
// runs in (Embree's RTC_CATCH_BEGIN/END): no exception crosses the C boundary.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tsep/assembly.hpp"
#include "tsep/cell.hpp"
#include "tsep/query.hpp"
#include "tsep/tsep.h"

// The end of a field in its struct: a struct_size below it means the caller's struct (an older
// or uninitialised one) does not contain the field.
#define TSEP_FIELD_END(type, field) (offsetof(type, field) + sizeof(type::field))

struct tsep_context {
  // Shared settings and caches arrive with the assembly queries; a context is already required
  // so that clients are written against the final ownership rules.
  int32_t reserved = 0;
};

struct tsep_cell {
  tsep_context* context = nullptr;
  tsep::Cell cell;
};

struct tsep_cell_result {
  tsep::UnboundedResult result;
  tsep::UnboundedMethod method = tsep::UnboundedMethod::kNew;
  // Built once by tsep_cell_test, so the const getter only copies bytes and cannot fail.
  std::string json;
};

struct tsep_assembly {
  tsep_context* context = nullptr;
  tsep::Assembly assembly;
  int32_t file_format = TSEP_FILE_FORMAT_NONE;  // what it was read from (TSEP_FILE_FORMAT_*)
};

struct tsep_result {
  // One node of the disassembly tree in preorder (tsep_result_node_*): the node lives in
  // result.disassembly, which never moves once the handle is built.
  struct Node {
    const tsep::DisassemblyNode* node = nullptr;
    int32_t parent = -1;
    std::vector<int32_t> children;  // node indices
  };

  tsep::QueryResult result;
  // What the getters need of the assembly, copied so that the result outlives it.
  int32_t dimension = 2;
  int32_t part_count = 0;
  // Built once by tsep_assembly_check (it needs the part names), so the getter only copies.
  std::string json;
  // The assembly as checked, for drawings (tsep_result_svg).
  tsep::Assembly assembly;
  // The disassembly tree in preorder; empty without one.
  std::vector<Node> nodes;
};

namespace tsep::capi {

// Records the message of a failing call for tsep_last_error_message (thread-local). Never throws:
// without memory for the text a static message is kept instead.
void set_last_error(std::string_view message) noexcept;

// Records message and returns status, for failures detected without an exception.
int32_t fail(int32_t status, std::string_view message) noexcept;

// Maps the exception in flight to a status code and records its message. Call only inside a
// catch block (the "Lippincott function": the one place that knows the exception types).
int32_t status_from_current_exception() noexcept;

// Runs body (returning int32_t) and turns any exception into a status code.
template <class Body>
int32_t guard(Body&& body) noexcept {
  try {
    return body();
  } catch (...) {
    return status_from_current_exception();
  }
}

// Argument checks inside a guard: throws std::invalid_argument ("<function>: <what>"), which the
// guard maps to TSEP_ERROR_INVALID_ARGUMENT.
void require(bool condition, const char* function, const char* what);

// Count-then-fill on bytes (tsep_cell_result_json, tsep_cell_result_direction_exact): stores the
// length, and copies text plus NUL when buffer is not NULL and capacity suffices.
int32_t copy_text(size_t* length, char* buffer, size_t capacity, std::string_view text,
                  const char* function);

// Count-then-fill on an array (tsep_result_group, tsep_result_velocity): stores the count, and
// copies the values when values is not NULL and capacity suffices.
template <class T, class Source>
int32_t copy_values(int32_t* count, T* values, int32_t capacity, const std::vector<Source>& source,
                    const char* function) {
  require(count != nullptr, function, "count is NULL");
  require(source.size() <= static_cast<size_t>(INT32_MAX), function, "more than INT32_MAX values");
  const auto n = static_cast<int32_t>(source.size());
  *count = n;
  if (values == nullptr) return TSEP_OK;
  require(capacity >= 0, function, "capacity is negative");
  if (capacity < n) {
    return fail(TSEP_ERROR_BUFFER_TOO_SMALL, std::string(function) + ": capacity " +
                                                 std::to_string(capacity) + " is below the " +
                                                 std::to_string(n) + " entries");
  }
  for (int32_t i = 0; i < n; ++i) values[i] = static_cast<T>(source[static_cast<size_t>(i)]);
  return TSEP_OK;
}

}  // namespace tsep::capi
