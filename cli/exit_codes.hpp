// The exit codes of the tsep command (CONTRACT.md section 3), in one place. Verdicts are answers,
// not failures: 0 and 1 both mean the question was decided.
#pragma once

namespace tsep::cli {

enum ExitCode : int {
  kSeparable = 0,     // the verdict is "separable"; for `tsep cell`: "unbounded"
  kNotSeparable = 1,  // "not_separable"; for `tsep cell`: "bounded" or "empty"
  kUndecided = 2,     // a limit (time, cells) was hit or the run was cancelled
  kUsage = 64,        // unknown option, missing argument, bad option value, no subcommand
  kBadInput = 65,     // malformed input (JSON, geometry, placement)
  kNoInput = 66,      // the input file is missing or unreadable
  kInternal = 70,     // a bug, or the library could not do its work (out of memory)
};

// The names the cell command speaks of.
inline constexpr ExitCode kUnbounded = kSeparable;
inline constexpr ExitCode kBoundedOrEmpty = kNotSeparable;

}  // namespace tsep::cli
