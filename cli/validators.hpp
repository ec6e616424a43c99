// Validators of option values shared by the subcommands.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

#include <CLI/CLI.hpp>

namespace tsep::cli {

// CLI::NonNegativeNumber names its range with DBL_MAX printed in full, and lets "inf" through,
// which the library refuses as an invalid argument (exit 70): these say what is wanted.
// `bounded`: a length (a tolerance, an overlap), at most 1e30 like every magnitude of an
// assembly (docs/assembly-format.md).
inline CLI::Validator finite_number(bool positive, bool bounded = false) {
  return CLI::Validator(
      [positive, bounded](std::string& text) -> std::string {
        // from_chars takes no leading '+', which a person may well type.
        const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
        const char* end = text.data() + text.size();
        double v = 0.0;
        const auto res = std::from_chars(begin, end, v);
        if (begin == end || res.ec != std::errc() || res.ptr != end || !std::isfinite(v) ||
            v < 0.0 || (positive && v == 0.0) || (bounded && v > 1e30)) {
          return std::string("must be a finite number ") + (positive ? "> 0" : ">= 0") +
                 (bounded ? " and at most 1e30" : "") + " (got " + text + ")";
        }
        return std::string();
      },
      "");  // the option's type name says it (SECONDS, T): no second label in --help
}

}  // namespace tsep::cli
