#include "library.hpp"

#include <cstdio>
#include <string>

namespace tsep::cli {

void check(int32_t status) {
  if (status == TSEP_OK) return;
  std::string message = tsep_last_error_message();
  if (message.empty()) message = tsep_status_string(status);
  throw LibraryError{status, std::move(message)};
}

ContextPtr make_context() {
  tsep_context* raw = nullptr;
  check(tsep_context_create(&raw));
  return ContextPtr(raw);
}

ExitCode exit_code_for(int32_t status) {
  switch (status) {
    case TSEP_ERROR_BAD_INPUT:
      return kBadInput;
    case TSEP_ERROR_IO:
      return kNoInput;
    case TSEP_ERROR_UNSUPPORTED:
      return kUsage;
    default:
      return kInternal;
  }
}

void print_error(std::string_view message) {
  // One line: a message with embedded newlines would break "one line per error" for scripts.
  std::string line(message);
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::fprintf(stderr, "tsep: error: %s\n", line.c_str());
}

bool write_stdout(std::string_view text) {
  const bool ok =
      std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0;
  if (!ok) print_error("cannot write to standard output");
  return ok;
}

}  // namespace tsep::cli
