// JSON reading helpers shared by the tsep-cell and tsep-assembly readers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tsep::detail {

// v as a finite double; BadInputError "<what> is not a number" / "... is not a finite number".
double finite_number(const nlohmann::json& v, const std::string& what);

// v for an error message: its JSON text, cut to a few dozen characters.
std::string brief_json(const nlohmann::json& v);

}  // namespace tsep::detail
