// The CLI's thin layer over the C ABI (tsep.h): owning handles, status checks and count-then-fill
// helpers. The CLI uses nothing of the library but tsep.h, like any other client.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "exit_codes.hpp"
#include "tsep/tsep.h"

namespace tsep::cli {

template <class T, void (*Destroy)(T*)>
struct Destroyer {
  void operator()(T* p) const noexcept { Destroy(p); }
};

using ContextPtr = std::unique_ptr<tsep_context, Destroyer<tsep_context, tsep_context_destroy>>;
using CellPtr = std::unique_ptr<tsep_cell, Destroyer<tsep_cell, tsep_cell_destroy>>;
using CellResultPtr =
    std::unique_ptr<tsep_cell_result, Destroyer<tsep_cell_result, tsep_cell_result_destroy>>;
using AssemblyPtr = std::unique_ptr<tsep_assembly, Destroyer<tsep_assembly, tsep_assembly_destroy>>;
using ResultPtr = std::unique_ptr<tsep_result, Destroyer<tsep_result, tsep_result_destroy>>;

// A failed library call: its status and tsep_last_error_message() at the time of the failure.
struct LibraryError {
  int32_t status;
  std::string message;
};

// Throws LibraryError unless status is TSEP_OK.
void check(int32_t status);

// A new library context (throws LibraryError): every subcommand starts with one.
ContextPtr make_context();

// Reads a count-then-fill byte getter: get(length*, buffer, capacity) is called for the length,
// then to fill.
template <class Get>
std::string fetch_text(Get&& get) {
  size_t length = 0;
  check(get(&length, nullptr, 0));
  std::string text(length + 1, '\0');
  check(get(&length, text.data(), text.size()));
  text.resize(length);
  return text;
}

// Reads a count-then-fill array getter: get(count*, values, capacity) is called for the count,
// then to fill.
template <class T, class Get>
std::vector<T> fetch_values(Get&& get) {
  int32_t count = 0;
  check(get(&count, nullptr, 0));
  std::vector<T> values(static_cast<size_t>(count));
  check(get(&count, values.data(), count));
  values.resize(static_cast<size_t>(count));
  return values;
}

// The exit code for a failed library call (TSEP_ERROR_BAD_INPUT -> 65, TSEP_ERROR_IO -> 66,
// TSEP_ERROR_UNSUPPORTED -> 64 since the user asked for what this version lacks; any other
// failure is the tool's fault -> 70).
ExitCode exit_code_for(int32_t status);

// Prints "tsep: error: <message>" as one line on stderr.
void print_error(std::string_view message);

// Writes text to stdout in one go, so that a failure earlier never leaves partial output.
// Returns false (after reporting it) when stdout cannot be written.
bool write_stdout(std::string_view text);

}  // namespace tsep::cli
