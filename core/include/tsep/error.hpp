// Errors of the tsep core. Expected outcomes (verdicts) are values; these are for bad input,
// unreadable files and bugs, and they stop at the C ABI.
#pragma once

#include <stdexcept>
#include <string>

namespace tsep {

// A message as one line: control characters (a newline in a part name or in the excerpt of a
// malformed file) written as escapes (\n, \r, \t, \xNN), so that every error the library
// reports is one line, as the CLI and the C ABI promise.
inline std::string one_line(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  static const char kHex[] = "0123456789abcdef";
  for (const char ch : message) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

// The input is malformed or violates the format (exit code 65 in the CLI).
class BadInputError : public std::runtime_error {
 public:
  explicit BadInputError(const std::string& message) : std::runtime_error(one_line(message)) {}
  explicit BadInputError(const char* message) : BadInputError(std::string(message)) {}
};

// A file is missing or cannot be read (exit code 66 in the CLI).
class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& message) : std::runtime_error(one_line(message)) {}
  explicit IoError(const char* message) : IoError(std::string(message)) {}
};

// The request is valid but not available in this version (a query or dimension that a later
// release adds): exit code 64 in the CLI, TSEP_ERROR_UNSUPPORTED in the C ABI.
class UnsupportedError : public std::runtime_error {
 public:
  explicit UnsupportedError(const std::string& message) : std::runtime_error(one_line(message)) {}
  explicit UnsupportedError(const char* message) : UnsupportedError(std::string(message)) {}
};

// An internal invariant failed: a bug, never an answer (exit code 70 in the CLI).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace tsep
