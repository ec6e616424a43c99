// The tsep-cell file format and the tsep-cell-result document (CONTRACT.md sections 2 and 4).
#pragma once

#include <string>

#include "tsep/cell.hpp"

namespace tsep {

// Parses a tsep-cell JSON document. Throws BadInputError with a one-line message naming the
// problem (malformed JSON, wrong format/version/dimension, rows of the wrong length, NaN or
// infinite coefficients, unknown row type).
Cell parse_cell_json(const std::string& text);

// Reads and parses a file; IoError when it cannot be read.
Cell read_cell_file(const std::string& path);

// The tsep-cell-result document (one line, doubles round-trip with %.17g).
std::string cell_result_json(const UnboundedResult& result, UnboundedMethod method);

}  // namespace tsep
