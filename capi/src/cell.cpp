// tsep_cell: a tsep::Cell built row by row or read from a tsep-cell document (Chapter 4).
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "capi_internal.hpp"
#include "tsep/cell_io.hpp"

namespace {

using tsep::capi::guard;
using tsep::capi::require;

// Rows are counted in int32_t (tsep_cell_row_count), so a cell never holds more.
constexpr size_t kMaxRows = static_cast<size_t>(std::numeric_limits<int32_t>::max());

tsep::RowType row_type(int32_t type, const char* function) {
  require(type == TSEP_ROW_GE || type == TSEP_ROW_EQ, function,
          "type is neither TSEP_ROW_GE nor TSEP_ROW_EQ");
  return type == TSEP_ROW_GE ? tsep::RowType::kGreaterEqual : tsep::RowType::kEqual;
}

// Checks the caller's row before it enters the cell, so a cell handle always holds a valid cell
// and the error names the argument (the core would only report it at test time).
void append_row(tsep_cell* cell, std::vector<double> a, tsep::RowType type, double b,
                const char* function) {
  require(std::isfinite(b), function, "b is not finite");
  for (double v : a) require(std::isfinite(v), function, "a coefficient is not finite");
  require(cell->cell.rows.size() < kMaxRows, function, "the cell already has INT32_MAX rows");
  cell->cell.rows.push_back(tsep::CellRow{std::move(a), b, type});
}

int32_t adopt(tsep_cell** out, tsep_context* context, tsep::Cell cell) {
  auto handle = std::make_unique<tsep_cell>();
  handle->context = context;
  handle->cell = std::move(cell);
  *out = handle.release();
  return TSEP_OK;
}

}  // namespace

extern "C" {

int32_t tsep_cell_create(tsep_cell** out, tsep_context* context, int32_t dimension) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_create";
    require(out != nullptr, kFn, "out is NULL");
    *out = nullptr;
    require(context != nullptr, kFn, "context is NULL");
    require(dimension >= 1, kFn, "dimension must be at least 1");
    tsep::Cell cell;
    cell.dimension = dimension;
    return adopt(out, context, std::move(cell));
  });
}

int32_t tsep_cell_load_file(tsep_cell** out, tsep_context* context, const char* path) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_load_file";
    require(out != nullptr, kFn, "out is NULL");
    *out = nullptr;
    require(context != nullptr, kFn, "context is NULL");
    require(path != nullptr, kFn, "path is NULL");
    return adopt(out, context, tsep::read_cell_file(path));
  });
}

int32_t tsep_cell_load_json(tsep_cell** out, tsep_context* context, const char* json) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_load_json";
    require(out != nullptr, kFn, "out is NULL");
    *out = nullptr;
    require(context != nullptr, kFn, "context is NULL");
    require(json != nullptr, kFn, "json is NULL");
    return adopt(out, context, tsep::parse_cell_json(json));
  });
}

void tsep_cell_destroy(tsep_cell* cell) { delete cell; }

int32_t tsep_cell_add_row(tsep_cell* cell, const double* a, int32_t type, double b) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_add_row";
    require(cell != nullptr, kFn, "cell is NULL");
    require(a != nullptr, kFn, "a is NULL");
    const tsep::RowType t = row_type(type, kFn);
    std::vector<double> dense(a, a + cell->cell.dimension);
    append_row(cell, std::move(dense), t, b, kFn);
    return TSEP_OK;
  });
}

int32_t tsep_cell_add_row_sparse(tsep_cell* cell, int32_t count, const int32_t* index,
                                 const double* value, int32_t type, double b) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_add_row_sparse";
    require(cell != nullptr, kFn, "cell is NULL");
    require(count >= 0, kFn, "count is negative");
    // With count == 0 (a zero row) the arrays are not read and may be NULL.
    require(count == 0 || index != nullptr, kFn, "index is NULL");
    require(count == 0 || value != nullptr, kFn, "value is NULL");
    const tsep::RowType t = row_type(type, kFn);
    const int32_t d = cell->cell.dimension;
    std::vector<double> dense(static_cast<size_t>(d), 0.0);
    std::vector<bool> seen(static_cast<size_t>(d), false);
    for (int32_t k = 0; k < count; ++k) {
      const int32_t i = index[k];
      require(i >= 0 && i < d, kFn, "an index is outside [0, dimension)");
      // A repeated index has no single meaning (sum? last wins?): refuse it.
      require(!seen[static_cast<size_t>(i)], kFn, "an index appears twice");
      seen[static_cast<size_t>(i)] = true;
      dense[static_cast<size_t>(i)] = value[k];
    }
    append_row(cell, std::move(dense), t, b, kFn);
    return TSEP_OK;
  });
}

int32_t tsep_cell_dimension(int32_t* out, const tsep_cell* cell) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_dimension";
    require(out != nullptr, kFn, "out is NULL");
    require(cell != nullptr, kFn, "cell is NULL");
    *out = cell->cell.dimension;
    return TSEP_OK;
  });
}

int32_t tsep_cell_row_count(int32_t* out, const tsep_cell* cell) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cell_row_count";
    require(out != nullptr, kFn, "out is NULL");
    require(cell != nullptr, kFn, "cell is NULL");
    require(cell->cell.rows.size() <= kMaxRows, kFn, "the cell has more than INT32_MAX rows");
    *out = static_cast<int32_t>(cell->cell.rows.size());
    return TSEP_OK;
  });
}

}  // extern "C"
