#include "cmd_cell.hpp"

#include <cstdio>
#include <new>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "library.hpp"
#include "tsep/tsep.h"

namespace tsep::cli {
namespace {

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

std::string verdict_line(const tsep_cell_result* result, int32_t verdict) {
  if (verdict == TSEP_CELL_BOUNDED) return "bounded";
  if (verdict == TSEP_CELL_EMPTY) return "empty";
  // The exact primitive integer vector: the doubles may be a rounded, rescaled copy of it.
  int32_t count = 0;
  check(tsep_cell_result_direction(&count, nullptr, 0, result));
  std::string line = "unbounded: direction (";
  for (int32_t i = 0; i < count; ++i) {
    if (i > 0) line += ", ";
    line += fetch_text([&](size_t* length, char* buffer, size_t capacity) {
      return tsep_cell_result_direction_exact(length, buffer, capacity, result, i);
    });
  }
  return line + ")";
}

std::string human_report(const tsep_cell_result* result, const std::string& method) {
  int32_t verdict = 0;
  check(tsep_cell_result_verdict(&verdict, result));
  tsep_cell_stats stats{};
  stats.struct_size = sizeof stats;
  check(tsep_cell_result_stats(&stats, result));
  int32_t verified = 0;
  check(tsep_cell_result_verified(&verified, result));

  std::string out = verdict_line(result, verdict) + "\n";
  out += "method: " + method;
  // Steps and rank belong to Table 4.1 (the new method); the simple method has no steps.
  if (stats.decided_by_step > 0) {
    out += ", decided by step " + std::to_string(stats.decided_by_step);
    if (stats.rank >= 0) out += " (rank " + std::to_string(stats.rank) + ")";
  }
  out += "\n";
  out += "lp solves: " + std::to_string(stats.lp_solves) +
         ", feasibility tests: " + std::to_string(stats.feasibility_tests) + "\n";
  out += "time: " + format("%.3f", stats.seconds * 1e3) + " ms (exact check " +
         format("%.3f", stats.seconds_exact * 1e3) + " ms)\n";
  out += verified ? "certificate re-checked exactly\n" : "certificate NOT re-checked\n";
  return out;
}

}  // namespace

CLI::App* setup_cell(CLI::App& app, CellCommandOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "cell", "Decide whether a convex cell (tsep-cell JSON) is empty, bounded or unbounded");
  // No ExistingFile check: a missing file is exit 66 (no input), not a usage error.
  cmd->add_option("FILE", options.file, "tsep-cell JSON file")->required();
  cmd->add_option("--method", options.method,
                  "new: Table 4.1 (rank, then one feasibility test); simple: Section 4.1.2 "
                  "(up to 2d feasibility tests)")
      ->check(CLI::IsMember({"new", "simple"}))
      ->capture_default_str();
  cmd->add_flag("--json", options.json,
                "Print the tsep-cell-result JSON document on stdout (diagnostics on stderr)");
  return cmd;
}

int run_cell(const CellCommandOptions& options) {
  try {
    ContextPtr context = make_context();

    tsep_cell* raw_cell = nullptr;
    check(tsep_cell_load_file(&raw_cell, context.get(), options.file.c_str()));
    CellPtr cell(raw_cell);

    tsep_cell_options test_options;
    check(tsep_cell_options_init(&test_options, sizeof test_options));
    test_options.method = options.method == "simple" ? TSEP_METHOD_SIMPLE : TSEP_METHOD_NEW;
    tsep_cell_result* raw_result = nullptr;
    check(tsep_cell_test(&raw_result, cell.get(), &test_options));
    CellResultPtr result(raw_result);

    int32_t verdict = 0;
    check(tsep_cell_result_verdict(&verdict, result.get()));
    std::string out;
    if (options.json) {
      out = fetch_text([&](size_t* length, char* buffer, size_t capacity) {
        return tsep_cell_result_json(length, buffer, capacity, result.get());
      });
      out += "\n";
    } else {
      out = human_report(result.get(), options.method);
    }
    if (!write_stdout(out)) return kInternal;
    return verdict == TSEP_CELL_UNBOUNDED ? kUnbounded : kBoundedOrEmpty;
  } catch (const LibraryError& e) {
    print_error(e.message);
    return exit_code_for(e.status);
  }
}

}  // namespace tsep::cli
