// JSON reading helpers shared by the tsep-cell and tsep-assembly readers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tsep::detail {

// v as a finite double; BadInputError "<what> is not a number" / "... is not a finite number".
double finite_number(const nlohmann::json& v, const std::string& what);

// The JSON document of text, as json::parse gives it, but strict and located: a key twice in
// one object, a syntax error and a number beyond a double are BadInputError naming the JSON
// path ("malformed JSON at parts[2].boxes: ...").
nlohmann::json parse_document(const std::string& text);

// v for an error message: its JSON text, cut to a few dozen characters.
std::string brief_json(const nlohmann::json& v);

}  // namespace tsep::detail
