// Helpers shared by the readers and writers of io/ and by the geometry checks that name parts in
// their messages. No nlohmann here, so that geometry/ can name parts without parsing JSON.
#pragma once

#include <cstddef>
#include <string>

namespace tsep::detail {

// The whole file as bytes, or its first `limit` bytes. IoError when it is a directory, cannot
// be opened (with the errno text) or cannot be read.
std::string read_text_file(const std::string& path, std::size_t limit = std::string::npos);

// s as a JSON string literal: in double quotes, escaped, always one line; invalid UTF-8 (names
// from CAD files need not be UTF-8) is replaced instead of throwing.
std::string quote(const std::string& s);

// How messages name a part: `part "frame"`, or `part 3` (its index, from 0) when it has no
// usable name.
std::string part_label(const std::string& name, std::size_t index);

// The shortest decimal text that reads back as exactly v (what JSON output uses).
std::string number_text(double v);

}  // namespace tsep::detail
