#include "tsep/cell_io.hpp"

#include <nlohmann/json.hpp>

#include "io/io_util.hpp"
#include "io/json_util.hpp"
#include "tsep/error.hpp"

namespace tsep {

namespace {

using detail::finite_number;
using nlohmann::json;

std::vector<double> parse_coefficients(const json& a, int d, const std::string& where) {
  std::vector<double> out(d, 0.0);
  if (a.is_array()) {
    if (static_cast<int>(a.size()) != d) {
      throw BadInputError(where + ": \"a\" has " + std::to_string(a.size()) +
                          " coefficients, dimension is " + std::to_string(d));
    }
    for (int j = 0; j < d; ++j)
      out[j] = finite_number(a[j], where + ": a[" + std::to_string(j) + "]");
    return out;
  }
  if (a.is_object()) {
    if (!a.contains("index") || !a.contains("value") || !a["index"].is_array() ||
        !a["value"].is_array()) {
      throw BadInputError(where + ": sparse \"a\" needs arrays \"index\" and \"value\"");
    }
    const json& idx = a["index"];
    const json& val = a["value"];
    if (idx.size() != val.size()) {
      throw BadInputError(where + ": sparse \"a\" has " + std::to_string(idx.size()) +
                          " indices but " + std::to_string(val.size()) + " values");
    }
    std::vector<char> seen(d, 0);
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (!idx[k].is_number_integer()) throw BadInputError(where + ": index is not an integer");
      const long long j = idx[k].get<long long>();
      if (j < 0 || j >= d) {
        throw BadInputError(where + ": index " + std::to_string(j) + " outside [0, " +
                            std::to_string(d) + ")");
      }
      if (seen[j]) throw BadInputError(where + ": index " + std::to_string(j) + " repeated");
      seen[j] = 1;
      out[j] = finite_number(val[k], where + ": value[" + std::to_string(k) + "]");
    }
    return out;
  }
  throw BadInputError(where + ": \"a\" must be an array or a sparse object");
}

}  // namespace

Cell parse_cell_json(const std::string& text) {
  // Strict: a key twice in one object is an error (json::parse would keep the last one, and a
  // row's second "b" would silently change the cell).
  const json doc = detail::parse_document(text);
  if (!doc.is_object()) throw BadInputError("a tsep-cell document must be a JSON object");
  if (!doc.contains("format") || doc["format"] != "tsep-cell") {
    throw BadInputError("not a tsep-cell document (\"format\" must be \"tsep-cell\")");
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"] != 1) {
    throw BadInputError(
        "unsupported tsep-cell version " +
        (doc.contains("version") ? detail::brief_json(doc["version"]) : std::string("(none)")) +
        " (expected 1)");
  }
  if (!doc.contains("dimension") || !doc["dimension"].is_number_integer()) {
    throw BadInputError("\"dimension\" must be an integer");
  }
  const long long d = doc["dimension"].get<long long>();
  if (d < 1 || d > 1000000) {
    throw BadInputError("\"dimension\" must be between 1 and 1000000 (got " + std::to_string(d) +
                        ")");
  }
  if (!doc.contains("rows") || !doc["rows"].is_array()) {
    throw BadInputError("\"rows\" must be an array");
  }
  Cell cell;
  cell.dimension = static_cast<int>(d);
  const json& rows = doc["rows"];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string where = "row " + std::to_string(i);
    const json& r = rows[i];
    if (!r.is_object()) throw BadInputError(where + " is not an object");
    if (!r.contains("a")) throw BadInputError(where + " has no \"a\"");
    if (!r.contains("b")) throw BadInputError(where + " has no \"b\"");
    CellRow row;
    row.a = parse_coefficients(r["a"], cell.dimension, where);
    row.b = finite_number(r["b"], where + ": b");
    std::string type = ">=";
    if (r.contains("type")) {
      if (!r["type"].is_string()) throw BadInputError(where + ": \"type\" must be a string");
      type = r["type"].get<std::string>();
    }
    if (type == ">=") {
      row.type = RowType::kGreaterEqual;
    } else if (type == "=" || type == "==") {
      row.type = RowType::kEqual;
    } else if (type == "<=") {
      // a.x <= b is -a.x >= -b: negation is exact in binary floating point.
      for (double& v : row.a) v = -v;
      row.b = -row.b;
      row.type = RowType::kGreaterEqual;
    } else {
      throw BadInputError(where + ": unknown type \"" + type +
                          "\" (expected \">=\", \"<=\" or \"=\")");
    }
    cell.rows.push_back(std::move(row));
  }
  return cell;
}

Cell read_cell_file(const std::string& path) {
  const std::string text = detail::read_text_file(path);
  try {
    return parse_cell_json(text);
  } catch (const BadInputError& e) {
    throw BadInputError(path + ": " + e.what());
  }
}

std::string cell_result_json(const UnboundedResult& r, UnboundedMethod method) {
  nlohmann::ordered_json j;
  j["schema"] = "tsep-cell-result";
  j["schema_version"] = 1;
  j["method"] = to_string(method);
  j["verdict"] = to_string(r.verdict);
  if (r.verdict == CellVerdict::kUnbounded) {
    j["direction"] = r.direction;
    if (r.direction_exact.empty()) {
      j["direction_exact"] = nullptr;
    } else {
      j["direction_exact"] = r.direction_exact;
    }
  } else {
    j["direction"] = nullptr;
    j["direction_exact"] = nullptr;
  }
  j["direction_is_exact"] = r.verdict == CellVerdict::kUnbounded && r.direction_is_exact;
  if (r.verdict == CellVerdict::kEmpty) {
    j["point"] = nullptr;
  } else {
    j["point"] = r.point;
  }
  j["verified"] = r.verified;
  nlohmann::ordered_json s;
  s["lp_solves"] = r.stats.lp_solves;
  s["feasibility_tests"] = r.stats.feasibility_tests;
  s["decided_by_step"] = r.stats.decided_by_step;
  if (r.stats.rank >= 0) {
    s["rank"] = r.stats.rank;
  } else {
    s["rank"] = nullptr;
  }
  s["seconds"] = r.stats.seconds;
  s["seconds_exact"] = r.stats.seconds_exact;
  j["stats"] = s;
  return j.dump();
}

}  // namespace tsep
