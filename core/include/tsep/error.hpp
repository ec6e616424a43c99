// Errors of the tsep core. Expected outcomes (verdicts) are values; these are for bad input,
// unreadable files and bugs, and they stop at the C ABI.
#pragma once

#include <stdexcept>
#include <string>

namespace tsep {

// The input is malformed or violates the format (exit code 65 in the CLI).
class BadInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file is missing or cannot be read (exit code 66 in the CLI).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The request is valid but not available in this version (a query or dimension that a later
// release adds): exit code 64 in the CLI, TSEP_ERROR_UNSUPPORTED in the C ABI.
class UnsupportedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An internal invariant failed: a bug, never an answer (exit code 70 in the CLI).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace tsep
