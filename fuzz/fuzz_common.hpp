// What every fuzz target of tsep asserts (docs/fuzzing.md): a reader given any bytes returns a
// value or throws one of the library's documented input errors (BadInputError, UnsupportedError,
// IoError), whose message is one non-empty line. Anything else (another exception, a crash, a
// sanitizer report, a hang past libFuzzer's -timeout) is a finding.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "tsep/error.hpp"

namespace tsep_fuzz {

inline void check_message(const char* what) {
  const std::string m = what == nullptr ? std::string() : std::string(what);
  if (m.empty() || m.find('\n') != std::string::npos) {
    std::fprintf(stderr, "fuzz: an error message that is not one non-empty line: \"%s\"\n",
                 m.c_str());
    std::abort();
  }
}

// Runs f; returns normally when it returns or throws a documented input error.
template <class F>
void guarded(F&& f) {
  try {
    f();
  } catch (const tsep::BadInputError& e) {
    check_message(e.what());
  } catch (const tsep::UnsupportedError& e) {
    check_message(e.what());
  } catch (const tsep::IoError& e) {
    check_message(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: undocumented exception: %s\n", e.what());
    std::abort();
  }
}

}  // namespace tsep_fuzz
