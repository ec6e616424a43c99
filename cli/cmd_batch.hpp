// `tsep batch INPUT... [--output RESULTS.jsonl] [--jobs N] [--time-limit S] ...`: `tsep check
// --json` on many files, each in its own process, results as JSON lines (docs/batch.md).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace tsep::cli {

struct BatchCommandOptions {
  std::vector<std::string> inputs;  // files, folders, @list files, quoted globs
  std::string output;               // JSON lines; empty: stdout (then nothing is resumed)
  int jobs = 0;                     // files at once; 0: one per core
  double time_limit = 60.0;         // per file, seconds (passed to check); 0: none
  double max_memory = 0.0;          // per file, MB (passed to check); 0: none
  double kill_after = -1.0;         // seconds before a file's process is killed; < 0: derived
  bool restart = false;             // truncate the output instead of resuming it
  // Passed to every `tsep check` (empty: its default).
  std::string query;
  double tolerance = -1.0;
  long long max_cells = 0;
  int max_groups = 0;
  double deflection = 0.0;  // only for STEP and BREP files (by suffix)
};

// Registers the subcommand on app; the parsed values land in options.
CLI::App* setup_batch(CLI::App& app, BatchCommandOptions& options);

// Runs the batch; returns the exit code: 0 when every file gave a result document (whatever its
// verdict), 1 when some file did not (bad input, timeout, crash), 64 for usage errors, 66 when
// the output cannot be written.
int run_batch(const BatchCommandOptions& options);

}  // namespace tsep::cli
