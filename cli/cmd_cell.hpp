// `tsep cell FILE [--method new|simple] [--json]`: linear unboundedness test of one cell
// (Chapter 4).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace tsep::cli {

struct CellCommandOptions {
  std::string file;
  std::string method = "new";
  bool json = false;
};

// Registers the subcommand on app; the parsed values land in options.
CLI::App* setup_cell(CLI::App& app, CellCommandOptions& options);

// Runs the test and prints the answer; returns the exit code (exit_codes.hpp).
int run_cell(const CellCommandOptions& options);

}  // namespace tsep::cli
