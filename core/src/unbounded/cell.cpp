#include <cmath>
#include <string>

#include "tsep/cell.hpp"
#include "tsep/error.hpp"

namespace tsep {

void validate_cell(const Cell& cell) {
  if (cell.dimension < 1) {
    throw BadInputError("cell dimension must be at least 1 (got " + std::to_string(cell.dimension) +
                        ")");
  }
  for (std::size_t i = 0; i < cell.rows.size(); ++i) {
    const CellRow& r = cell.rows[i];
    if (static_cast<int>(r.a.size()) != cell.dimension) {
      throw BadInputError("row " + std::to_string(i) + " has " + std::to_string(r.a.size()) +
                          " coefficients, dimension is " + std::to_string(cell.dimension));
    }
    for (std::size_t j = 0; j < r.a.size(); ++j) {
      if (!std::isfinite(r.a[j])) {
        throw BadInputError("row " + std::to_string(i) + ": coefficient " + std::to_string(j) +
                            " is not a finite number");
      }
    }
    if (!std::isfinite(r.b)) {
      throw BadInputError("row " + std::to_string(i) + ": b is not a finite number");
    }
  }
}

const char* to_string(CellVerdict v) {
  switch (v) {
    case CellVerdict::kUnbounded:
      return "unbounded";
    case CellVerdict::kBounded:
      return "bounded";
    case CellVerdict::kEmpty:
      return "empty";
  }
  return "unknown";
}

const char* to_string(UnboundedMethod m) { return m == UnboundedMethod::kNew ? "new" : "simple"; }

}  // namespace tsep
