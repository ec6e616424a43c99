// The tsep command: parses the command line (CLI11) and runs one subcommand. Written against the
// C ABI only (tsep.h), so it exercises libtsep as any client would.
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "cmd_batch.hpp"
#include "cmd_cell.hpp"
#include "cmd_check.hpp"
#include "exit_codes.hpp"
#include "library.hpp"
#include "tsep/tsep.h"

namespace tsep::cli {
namespace {

std::string version_text() {
  return std::string("tsep ") + tsep_version() + " (C ABI " + std::to_string(tsep_abi_version()) +
         ")";
}

int run(int argc, char** argv) {
  // A libtsep of another ABI major would be misused silently: refuse it up front.
  if (tsep_abi_version() != TSEP_ABI_VERSION) {
    print_error("libtsep has ABI " + std::to_string(tsep_abi_version()) + ", this tsep needs " +
                std::to_string(TSEP_ABI_VERSION));
    return kInternal;
  }

  CLI::App app{"tsep: exact separability of assemblies by translations", "tsep"};
  app.set_version_flag("--version", version_text(), "Print the version and exit");
  // At most one; none is reported below, so that a stray word is named as unexpected instead.
  app.require_subcommand(0, 1);
  app.footer(
      "Exit codes: 0 separable/unbounded, 1 not separable/bounded/empty, 2 undecided,\n"
      "64 usage error or not available yet, 65 bad input, 66 file missing or unreadable,\n"
      "70 internal error.\n");

  CheckCommandOptions check_options;
  CLI::App* check_cmd = setup_check(app, check_options);
  CellCommandOptions cell_options;
  CLI::App* cell = setup_cell(app, cell_options);
  BatchCommandOptions batch_options;
  CLI::App* batch = setup_batch(app, batch_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive as "errors" with exit code 0; CLI11 prints them to stdout.
    if (e.get_exit_code() == 0) return app.exit(e);
    print_error(std::string(e.what()) + " (see 'tsep --help')");
    return kUsage;
  }
  if (check_cmd->parsed()) return run_check(check_options);
  if (cell->parsed()) return run_cell(cell_options);
  if (batch->parsed()) return run_batch(batch_options);
  print_error("a subcommand is required (see 'tsep --help')");
  return kUsage;
}

}  // namespace
}  // namespace tsep::cli

int main(int argc, char** argv) {
  try {
    return tsep::cli::run(argc, argv);
  } catch (const std::bad_alloc&) {
    tsep::cli::print_error("out of memory");
  } catch (const std::exception& e) {
    tsep::cli::print_error(std::string("internal error: ") + e.what());
  } catch (...) {
    tsep::cli::print_error("internal error: unknown exception");
  }
  return tsep::cli::kInternal;
}
