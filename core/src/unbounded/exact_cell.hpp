// Cells with exact rational coefficients, the form in which the queries (composite
// configuration spaces, whose constraint normals are sums of vertex coordinates and so not
// always doubles) hand their cells to the unboundedness test.
#pragma once

#include <utility>
#include <vector>

#include "exact/rational.hpp"
#include "tsep/cell.hpp"

namespace tsep::detail {

struct ExactCellRow {
  std::vector<std::pair<int, Q>> entries;  // sparse a; indices in [0, dimension)
  RowType type = RowType::kGreaterEqual;
  Q b = 0;
};

struct ExactCell {
  int dimension = 0;
  std::vector<ExactCellRow> rows;
};

// The exact cell of a double cell (validated first).
ExactCell to_exact_cell(const Cell& cell);

// test_unboundedness on an exact cell: the same algorithms and certificates. The reported
// direction is exact (direction_exact); direction holds its doubles as for double cells.
UnboundedResult test_unboundedness_exact(const ExactCell& cell, const UnboundedOptions& options);

}  // namespace tsep::detail
