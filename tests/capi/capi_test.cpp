// Tests of the C ABI (tsep.h) through the shared library only: what a C client sees.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tsep/tsep.h"

namespace {

template <class T, void (*Destroy)(T*)>
struct Destroyer {
  void operator()(T* p) const noexcept { Destroy(p); }
};
using ContextPtr = std::unique_ptr<tsep_context, Destroyer<tsep_context, tsep_context_destroy>>;
using CellPtr = std::unique_ptr<tsep_cell, Destroyer<tsep_cell, tsep_cell_destroy>>;
using ResultPtr =
    std::unique_ptr<tsep_cell_result, Destroyer<tsep_cell_result, tsep_cell_result_destroy>>;

ContextPtr make_context() {
  tsep_context* c = nullptr;
  EXPECT_EQ(tsep_context_create(&c), TSEP_OK);
  return ContextPtr(c);
}

CellPtr make_cell(tsep_context* context, int32_t d) {
  tsep_cell* c = nullptr;
  EXPECT_EQ(tsep_cell_create(&c, context, d), TSEP_OK);
  return CellPtr(c);
}

ResultPtr run_test(const tsep_cell* cell, int32_t method) {
  tsep_cell_options options;
  EXPECT_EQ(tsep_cell_options_init(&options, sizeof options), TSEP_OK);
  options.method = method;
  tsep_cell_result* r = nullptr;
  EXPECT_EQ(tsep_cell_test(&r, cell, &options), TSEP_OK) << tsep_last_error_message();
  return ResultPtr(r);
}

int32_t verdict_of(const tsep_cell_result* r) {
  int32_t v = -1;
  EXPECT_EQ(tsep_cell_result_verdict(&v, r), TSEP_OK);
  return v;
}

std::vector<double> direction_of(const tsep_cell_result* r) {
  int32_t n = -1;
  EXPECT_EQ(tsep_cell_result_direction(&n, nullptr, 0, r), TSEP_OK);
  std::vector<double> u(static_cast<size_t>(n));
  EXPECT_EQ(tsep_cell_result_direction(&n, u.data(), n, r), TSEP_OK);
  return u;
}

std::string exact_entry(const tsep_cell_result* r, int32_t i) {
  size_t len = 0;
  EXPECT_EQ(tsep_cell_result_direction_exact(&len, nullptr, 0, r, i), TSEP_OK);
  std::string s(len + 1, '\0');
  EXPECT_EQ(tsep_cell_result_direction_exact(&len, s.data(), s.size(), r, i), TSEP_OK);
  s.resize(len);
  return s;
}

std::string json_of(const tsep_cell_result* r) {
  size_t len = 0;
  EXPECT_EQ(tsep_cell_result_json(&len, nullptr, 0, r), TSEP_OK);
  std::string s(len + 1, '\0');
  EXPECT_EQ(tsep_cell_result_json(&len, s.data(), s.size(), r), TSEP_OK);
  s.resize(len);
  return s;
}

struct Row {
  std::vector<double> a;
  int32_t type;
  double b;
};

// The certificate a caller can check alone: a.u >= 0 (>= rows), a.u = 0 (= rows), u != 0. The
// cells here have small integer data, so the doubles are exact and the sums are exact too.
void expect_recession_direction(const std::vector<Row>& rows, const std::vector<double>& u) {
  bool nonzero = false;
  for (double v : u) nonzero = nonzero || v != 0.0;
  EXPECT_TRUE(nonzero);
  for (const Row& row : rows) {
    ASSERT_EQ(row.a.size(), u.size());
    double dot = 0.0;
    for (size_t j = 0; j < u.size(); ++j) dot += row.a[j] * u[j];
    if (row.type == TSEP_ROW_EQ) {
      EXPECT_EQ(dot, 0.0);
    } else {
      EXPECT_GE(dot, 0.0);
    }
  }
}

CellPtr dense_cell(tsep_context* context, int32_t d, const std::vector<Row>& rows) {
  CellPtr cell = make_cell(context, d);
  for (const Row& row : rows) {
    EXPECT_EQ(tsep_cell_add_row(cell.get(), row.a.data(), row.type, row.b), TSEP_OK)
        << tsep_last_error_message();
  }
  return cell;
}

// Same rows, each given sparsely (non-zeros only, in reverse order to show order is free).
CellPtr sparse_cell(tsep_context* context, int32_t d, const std::vector<Row>& rows) {
  CellPtr cell = make_cell(context, d);
  for (const Row& row : rows) {
    std::vector<int32_t> index;
    std::vector<double> value;
    for (int32_t j = d - 1; j >= 0; --j) {
      if (row.a[static_cast<size_t>(j)] != 0.0) {
        index.push_back(j);
        value.push_back(row.a[static_cast<size_t>(j)]);
      }
    }
    EXPECT_EQ(tsep_cell_add_row_sparse(cell.get(), static_cast<int32_t>(index.size()), index.data(),
                                       value.data(), row.type, row.b),
              TSEP_OK)
        << tsep_last_error_message();
  }
  return cell;
}

// Section 4.1.3: -x >= -2, 2x >= 2 is the strip 1 <= x <= 2, unbounded along (0, +-1).
const std::vector<Row> kLemma10 = {{{-1, 0}, TSEP_ROW_GE, -2}, {{2, 0}, TSEP_ROW_GE, 2}};
// x >= 0, y >= 0, -x - y >= -1: a triangle.
const std::vector<Row> kTriangle = {
    {{1, 0}, TSEP_ROW_GE, 0}, {{0, 1}, TSEP_ROW_GE, 0}, {{-1, -1}, TSEP_ROW_GE, -1}};
// x >= 1, -x >= 0: empty.
const std::vector<Row> kEmpty = {{{1, 0}, TSEP_ROW_GE, 1}, {{-1, 0}, TSEP_ROW_GE, 0}};
// z - x >= -1, z + x >= -1, z - y >= -1, z + y >= -1: a cone opening upwards, full rank and
// a_sum = (0, 0, 4) != 0, so the new method needs its feasibility step (step 3).
const std::vector<Row> kCone3 = {{{-1, 0, 1}, TSEP_ROW_GE, -1},
                                 {{1, 0, 1}, TSEP_ROW_GE, -1},
                                 {{0, -1, 1}, TSEP_ROW_GE, -1},
                                 {{0, 1, 1}, TSEP_ROW_GE, -1}};
// x + y + z = 1, x - y = 0: a line along (1, 1, -2).
const std::vector<Row> kLine3 = {{{1, 1, 1}, TSEP_ROW_EQ, 1}, {{1, -1, 0}, TSEP_ROW_EQ, 0}};
// x + y = 1, x - y = 0: one point.
const std::vector<Row> kPoint2 = {{{1, 1}, TSEP_ROW_EQ, 1}, {{1, -1}, TSEP_ROW_EQ, 0}};

const int32_t kMethods[] = {TSEP_METHOD_NEW, TSEP_METHOD_SIMPLE};

// ---- Versions and status ----------------------------------------------------------------

TEST(Version, RunTimeMatchesCompileTime) {
  const std::string expected = std::to_string(TSEP_VERSION_MAJOR) + "." +
                               std::to_string(TSEP_VERSION_MINOR) + "." +
                               std::to_string(TSEP_VERSION_PATCH);
  ASSERT_NE(tsep_version(), nullptr);
  EXPECT_EQ(std::string(tsep_version()), expected);
  EXPECT_EQ(std::string(tsep_version()), "0.1.0");
  EXPECT_EQ(tsep_abi_version(), TSEP_ABI_VERSION);
}

TEST(Status, EveryCodeHasItsOwnString) {
  const int32_t codes[] = {TSEP_OK,
                           TSEP_ERROR_INVALID_ARGUMENT,
                           TSEP_ERROR_STRUCT_SIZE,
                           TSEP_ERROR_OUT_OF_MEMORY,
                           TSEP_ERROR_BAD_INPUT,
                           TSEP_ERROR_IO,
                           TSEP_ERROR_BUFFER_TOO_SMALL,
                           TSEP_ERROR_INTERNAL,
                           TSEP_ERROR_UNSUPPORTED};
  std::set<std::string> seen;
  for (int32_t c : codes) {
    const char* s = tsep_status_string(c);
    ASSERT_NE(s, nullptr) << c;
    EXPECT_GT(std::strlen(s), 0u) << c;
    seen.insert(s);
  }
  EXPECT_EQ(seen.size(), std::size(codes));
  ASSERT_NE(tsep_status_string(12345), nullptr);
  EXPECT_EQ(seen.count(tsep_status_string(12345)), 0u);
  EXPECT_EQ(seen.count(tsep_status_string(-9)), 0u);
}

TEST(Status, ErrorCodesAreNegativeAndDistinct) {
  EXPECT_EQ(TSEP_OK, 0);
  EXPECT_EQ(TSEP_ERROR_UNSUPPORTED, -8);  // frozen: clients compare against the number
  const int32_t errors[] = {
      TSEP_ERROR_INVALID_ARGUMENT, TSEP_ERROR_STRUCT_SIZE, TSEP_ERROR_OUT_OF_MEMORY,
      TSEP_ERROR_BAD_INPUT,        TSEP_ERROR_IO,          TSEP_ERROR_BUFFER_TOO_SMALL,
      TSEP_ERROR_INTERNAL,         TSEP_ERROR_UNSUPPORTED};
  std::set<int32_t> seen(std::begin(errors), std::end(errors));
  EXPECT_EQ(seen.size(), std::size(errors));
  for (int32_t e : errors) EXPECT_LT(e, 0);
}

// ---- Argument checks ---------------------------------------------------------------------

// A failing call returns the status and leaves a message on this thread that names the function
// (so the check would fail if the message were stale from an earlier call).
#define EXPECT_INVALID(call)                                                                  \
  do {                                                                                        \
    EXPECT_EQ((call), TSEP_ERROR_INVALID_ARGUMENT) << #call;                                  \
    const std::string function_ = std::string(#call).substr(0, std::string(#call).find('(')); \
    EXPECT_EQ(std::string(tsep_last_error_message()).rfind(function_ + ": ", 0), 0u)          \
        << #call << " -> " << tsep_last_error_message();                                      \
  } while (0)

TEST(Arguments, NullEverywhereIsInvalidArgument) {
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, kLemma10);
  ResultPtr result = run_test(cell.get(), TSEP_METHOD_NEW);
  tsep_context* out_context = nullptr;
  tsep_cell* out_cell = reinterpret_cast<tsep_cell*>(&out_context);  // must become NULL
  tsep_cell_result* out_result = nullptr;
  const double a[2] = {1, 0};
  const int32_t index[1] = {0};
  const double value[1] = {1};
  int32_t i32 = 0;
  size_t len = 0;
  char buf[8];
  double dbuf[2];
  tsep_cell_options options;
  ASSERT_EQ(tsep_cell_options_init(&options, sizeof options), TSEP_OK);
  tsep_cell_stats stats{};
  stats.struct_size = sizeof stats;

  EXPECT_INVALID(tsep_context_create(nullptr));

  EXPECT_INVALID(tsep_cell_create(nullptr, context.get(), 2));
  EXPECT_INVALID(tsep_cell_create(&out_cell, nullptr, 2));
  EXPECT_EQ(out_cell, nullptr);  // outputs are cleared on failure
  EXPECT_INVALID(tsep_cell_load_file(nullptr, context.get(), "x.json"));
  EXPECT_INVALID(tsep_cell_load_file(&out_cell, nullptr, "x.json"));
  EXPECT_INVALID(tsep_cell_load_file(&out_cell, context.get(), nullptr));
  EXPECT_INVALID(tsep_cell_load_json(nullptr, context.get(), "{}"));
  EXPECT_INVALID(tsep_cell_load_json(&out_cell, nullptr, "{}"));
  EXPECT_INVALID(tsep_cell_load_json(&out_cell, context.get(), nullptr));
  EXPECT_EQ(out_cell, nullptr);

  EXPECT_INVALID(tsep_cell_add_row(nullptr, a, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row(cell.get(), nullptr, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row_sparse(nullptr, 1, index, value, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row_sparse(cell.get(), 1, nullptr, value, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row_sparse(cell.get(), 1, index, nullptr, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_dimension(nullptr, cell.get()));
  EXPECT_INVALID(tsep_cell_dimension(&i32, nullptr));
  EXPECT_INVALID(tsep_cell_row_count(nullptr, cell.get()));
  EXPECT_INVALID(tsep_cell_row_count(&i32, nullptr));

  EXPECT_INVALID(tsep_cell_options_init(nullptr, sizeof(tsep_cell_options)));
  EXPECT_INVALID(tsep_cell_test(nullptr, cell.get(), &options));
  EXPECT_INVALID(tsep_cell_test(&out_result, nullptr, &options));
  EXPECT_EQ(out_result, nullptr);

  EXPECT_INVALID(tsep_cell_result_verdict(nullptr, result.get()));
  EXPECT_INVALID(tsep_cell_result_verdict(&i32, nullptr));
  EXPECT_INVALID(tsep_cell_result_direction(nullptr, dbuf, 2, result.get()));
  EXPECT_INVALID(tsep_cell_result_direction(&i32, dbuf, 2, nullptr));
  EXPECT_INVALID(tsep_cell_result_direction_is_exact(nullptr, result.get()));
  EXPECT_INVALID(tsep_cell_result_direction_is_exact(&i32, nullptr));
  EXPECT_INVALID(tsep_cell_result_direction_exact(nullptr, buf, sizeof buf, result.get(), 0));
  EXPECT_INVALID(tsep_cell_result_direction_exact(&len, buf, sizeof buf, nullptr, 0));
  EXPECT_INVALID(tsep_cell_result_stats(nullptr, result.get()));
  EXPECT_INVALID(tsep_cell_result_stats(&stats, nullptr));
  EXPECT_INVALID(tsep_cell_result_verified(nullptr, result.get()));
  EXPECT_INVALID(tsep_cell_result_verified(&i32, nullptr));
  EXPECT_INVALID(tsep_cell_result_json(nullptr, buf, sizeof buf, result.get()));
  EXPECT_INVALID(tsep_cell_result_json(&len, buf, sizeof buf, nullptr));

  // The rejected rows left the cell as it was.
  ASSERT_EQ(tsep_cell_row_count(&i32, cell.get()), TSEP_OK);
  EXPECT_EQ(i32, 2);
}

TEST(Arguments, DestroyNullIsANoOp) {
  tsep_context_destroy(nullptr);
  tsep_cell_destroy(nullptr);
  tsep_cell_result_destroy(nullptr);
  SUCCEED();  // reaching this line without a crash is the behaviour under test
}

TEST(Arguments, BadValuesAreInvalidArgument) {
  ContextPtr context = make_context();
  tsep_cell* raw = reinterpret_cast<tsep_cell*>(context.get());
  EXPECT_INVALID(tsep_cell_create(&raw, context.get(), 0));
  EXPECT_EQ(raw, nullptr);
  EXPECT_INVALID(tsep_cell_create(&raw, context.get(), -3));

  CellPtr cell = make_cell(context.get(), 3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double good[3] = {1, 2, 3};
  const double with_nan[3] = {1, nan, 3};
  const double with_inf[3] = {-inf, 0, 0};
  EXPECT_INVALID(tsep_cell_add_row(cell.get(), good, 2, 0));
  EXPECT_INVALID(tsep_cell_add_row(cell.get(), good, -1, 0));
  EXPECT_INVALID(tsep_cell_add_row(cell.get(), with_nan, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row(cell.get(), with_inf, TSEP_ROW_EQ, 0));
  EXPECT_INVALID(tsep_cell_add_row(cell.get(), good, TSEP_ROW_GE, nan));
  EXPECT_INVALID(tsep_cell_add_row(cell.get(), good, TSEP_ROW_GE, inf));

  const int32_t out_of_range[2] = {0, 3};
  const int32_t negative[1] = {-1};
  const int32_t repeated[2] = {1, 1};
  const double values[2] = {1, 2};
  const double nan_value[1] = {nan};
  const int32_t zero[1] = {0};
  EXPECT_INVALID(tsep_cell_add_row_sparse(cell.get(), 2, out_of_range, values, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row_sparse(cell.get(), 1, negative, values, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row_sparse(cell.get(), 2, repeated, values, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row_sparse(cell.get(), -1, zero, values, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row_sparse(cell.get(), 1, zero, nan_value, TSEP_ROW_GE, 0));
  EXPECT_INVALID(tsep_cell_add_row_sparse(cell.get(), 1, zero, values, 7, 0));

  int32_t rows = -1;
  ASSERT_EQ(tsep_cell_row_count(&rows, cell.get()), TSEP_OK);
  EXPECT_EQ(rows, 0);

  // A zero row (count 0) needs no arrays.
  EXPECT_EQ(tsep_cell_add_row_sparse(cell.get(), 0, nullptr, nullptr, TSEP_ROW_GE, -1), TSEP_OK);
  ASSERT_EQ(tsep_cell_row_count(&rows, cell.get()), TSEP_OK);
  EXPECT_EQ(rows, 1);

  tsep_cell_options options;
  ASSERT_EQ(tsep_cell_options_init(&options, sizeof options), TSEP_OK);
  options.method = 2;
  tsep_cell_result* result = nullptr;
  EXPECT_INVALID(tsep_cell_test(&result, cell.get(), &options));
  EXPECT_EQ(result, nullptr);
}

TEST(Arguments, OptionsInitSetsSizeAndDefaults) {
  tsep_cell_options options;
  std::memset(&options, 0xab, sizeof options);
  ASSERT_EQ(tsep_cell_options_init(&options, sizeof options), TSEP_OK);
  EXPECT_EQ(options.struct_size, sizeof(tsep_cell_options));
  EXPECT_EQ(options.method, TSEP_METHOD_NEW);
}

TEST(Arguments, OptionsInitWritesOnlyTheCallersStruct) {
  // An older client whose struct ends after struct_size: the library must not write past it.
  struct {
    size_t struct_size;
    unsigned char guard[sizeof(tsep_cell_options)];
  } old_client;
  std::memset(&old_client, 0xab, sizeof old_client);
  auto* as_options = reinterpret_cast<tsep_cell_options*>(&old_client);
  ASSERT_EQ(tsep_cell_options_init(as_options, sizeof(size_t)), TSEP_OK);
  EXPECT_EQ(old_client.struct_size, sizeof(size_t));
  for (unsigned char b : old_client.guard) ASSERT_EQ(b, 0xab);
  // Smaller than the struct_size field itself: refused.
  tsep_cell_options options;
  EXPECT_EQ(tsep_cell_options_init(&options, 1), TSEP_ERROR_STRUCT_SIZE);
}

TEST(Arguments, OptionsStructSizeIsChecked) {
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, kTriangle);
  tsep_cell_options options;
  ASSERT_EQ(tsep_cell_options_init(&options, sizeof options), TSEP_OK);
  tsep_cell_result* result = nullptr;

  options.struct_size = 0;  // never initialised
  EXPECT_EQ(tsep_cell_test(&result, cell.get(), &options), TSEP_ERROR_STRUCT_SIZE);
  EXPECT_GT(std::strlen(tsep_last_error_message()), 0u);
  EXPECT_EQ(result, nullptr);
  options.struct_size = sizeof(size_t) + 1;  // ends inside method
  EXPECT_EQ(tsep_cell_test(&result, cell.get(), &options), TSEP_ERROR_STRUCT_SIZE);

  // A larger struct (a newer client's) is accepted; the unknown tail is ignored.
  options.struct_size = sizeof(options) + 64;
  ASSERT_EQ(tsep_cell_test(&result, cell.get(), &options), TSEP_OK);
  ResultPtr owned(result);
  EXPECT_EQ(verdict_of(result), TSEP_CELL_BOUNDED);

  // NULL options mean the defaults.
  tsep_cell_result* defaults = nullptr;
  ASSERT_EQ(tsep_cell_test(&defaults, cell.get(), nullptr), TSEP_OK);
  ResultPtr owned_defaults(defaults);
  EXPECT_EQ(verdict_of(defaults), TSEP_CELL_BOUNDED);
}

TEST(Arguments, StatsFillOnlyWhatFits) {
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, kLemma10);
  ResultPtr result = run_test(cell.get(), TSEP_METHOD_NEW);

  tsep_cell_stats stats;
  std::memset(&stats, 0, sizeof stats);
  EXPECT_EQ(tsep_cell_result_stats(&stats, result.get()), TSEP_ERROR_STRUCT_SIZE);
  EXPECT_GT(std::strlen(tsep_last_error_message()), 0u);

  // An older client's struct that ends after lp_solves: the fields beyond stay untouched.
  stats.struct_size = offsetof(tsep_cell_stats, lp_solves) + sizeof stats.lp_solves;
  stats.lp_solves = -99;
  stats.feasibility_tests = -99;
  stats.rank = -99;
  stats.seconds = -99.0;
  ASSERT_EQ(tsep_cell_result_stats(&stats, result.get()), TSEP_OK);
  EXPECT_GE(stats.lp_solves, 0);
  EXPECT_EQ(stats.feasibility_tests, -99);
  EXPECT_EQ(stats.rank, -99);
  EXPECT_EQ(stats.seconds, -99.0);

  stats.struct_size = sizeof stats;
  ASSERT_EQ(tsep_cell_result_stats(&stats, result.get()), TSEP_OK);
  EXPECT_GE(stats.feasibility_tests, 0);
  EXPECT_GE(stats.seconds, 0.0);
  EXPECT_GE(stats.seconds_exact, 0.0);
  EXPECT_LE(stats.seconds_exact, stats.seconds);
}

// ---- Count-then-fill ----------------------------------------------------------------------

TEST(CountThenFill, DirectionDoubles) {
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, kLemma10);
  ResultPtr result = run_test(cell.get(), TSEP_METHOD_NEW);
  int32_t count = -1;
  ASSERT_EQ(tsep_cell_result_direction(&count, nullptr, 0, result.get()), TSEP_OK);
  EXPECT_EQ(count, 2);

  double one[1] = {42.0};
  count = -1;
  EXPECT_EQ(tsep_cell_result_direction(&count, one, 1, result.get()), TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(count, 2);  // the count is reported even when the buffer is too small
  EXPECT_EQ(one[0], 42.0);
  EXPECT_GT(std::strlen(tsep_last_error_message()), 0u);
  EXPECT_INVALID(tsep_cell_result_direction(&count, one, -1, result.get()));

  double three[3] = {7.0, 7.0, 7.0};
  ASSERT_EQ(tsep_cell_result_direction(&count, three, 3, result.get()), TSEP_OK);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(three[2], 7.0);  // nothing written past the count
}

TEST(CountThenFill, DirectionOfABoundedCellIsEmpty) {
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, kTriangle);
  ResultPtr result = run_test(cell.get(), TSEP_METHOD_NEW);
  int32_t count = -1;
  ASSERT_EQ(tsep_cell_result_direction(&count, nullptr, 0, result.get()), TSEP_OK);
  EXPECT_EQ(count, 0);
  double none[1] = {5.0};
  EXPECT_EQ(tsep_cell_result_direction(&count, none, 0, result.get()), TSEP_OK);
  EXPECT_EQ(none[0], 5.0);
  size_t len = 0;
  EXPECT_INVALID(tsep_cell_result_direction_exact(&len, nullptr, 0, result.get(), 0));
  int32_t exact = -1;
  ASSERT_EQ(tsep_cell_result_direction_is_exact(&exact, result.get()), TSEP_OK);
  EXPECT_EQ(exact, 0);
}

TEST(CountThenFill, TextGetters) {
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, kLemma10);
  ResultPtr result = run_test(cell.get(), TSEP_METHOD_NEW);

  size_t len = 0;
  ASSERT_EQ(tsep_cell_result_json(&len, nullptr, 0, result.get()), TSEP_OK);
  ASSERT_GT(len, 0u);
  std::string buf(len, 'x');  // no room for the NUL
  size_t len2 = 0;
  EXPECT_EQ(tsep_cell_result_json(&len2, buf.data(), buf.size(), result.get()),
            TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(len2, len);
  EXPECT_EQ(buf, std::string(len, 'x'));
  buf.assign(len + 1, 'x');
  ASSERT_EQ(tsep_cell_result_json(&len2, buf.data(), buf.size(), result.get()), TSEP_OK);
  EXPECT_EQ(buf[len], '\0');
  EXPECT_EQ(std::strlen(buf.c_str()), len);

  // Entry 1 is the y component: "1" or "-1".
  ASSERT_EQ(tsep_cell_result_direction_exact(&len, nullptr, 0, result.get(), 1), TSEP_OK);
  std::string entry(len, 'x');
  EXPECT_EQ(tsep_cell_result_direction_exact(&len2, entry.data(), entry.size(), result.get(), 1),
            TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(len2, len);
  EXPECT_INVALID(tsep_cell_result_direction_exact(&len, nullptr, 0, result.get(), 2));
  EXPECT_INVALID(tsep_cell_result_direction_exact(&len, nullptr, 0, result.get(), -1));
}

// ---- Verdicts ------------------------------------------------------------------------------

TEST(CellTest, Lemma10IsUnboundedAlongY) {
  ContextPtr context = make_context();
  for (bool sparse : {false, true}) {
    CellPtr cell =
        sparse ? sparse_cell(context.get(), 2, kLemma10) : dense_cell(context.get(), 2, kLemma10);
    for (int32_t method : kMethods) {
      SCOPED_TRACE(std::string(sparse ? "sparse" : "dense") + " method " + std::to_string(method));
      ResultPtr result = run_test(cell.get(), method);
      EXPECT_EQ(verdict_of(result.get()), TSEP_CELL_UNBOUNDED);
      int32_t exact = -1;
      ASSERT_EQ(tsep_cell_result_direction_is_exact(&exact, result.get()), TSEP_OK);
      ASSERT_EQ(exact, 1);
      const std::vector<double> u = direction_of(result.get());
      ASSERT_EQ(u.size(), 2u);
      // Both rows are parallel to y: the direction is (0, +-1), primitive.
      EXPECT_EQ(u[0], 0.0);
      EXPECT_EQ(std::abs(u[1]), 1.0);
      expect_recession_direction(kLemma10, u);
      EXPECT_EQ(exact_entry(result.get(), 0), "0");
      EXPECT_EQ(exact_entry(result.get(), 1), u[1] > 0 ? "1" : "-1");
      int32_t verified = 0;
      ASSERT_EQ(tsep_cell_result_verified(&verified, result.get()), TSEP_OK);
      EXPECT_EQ(verified, 1);
    }
  }
}

TEST(CellTest, NewMethodDecidesLemma10ByRank) {
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, kLemma10);
  ResultPtr result = run_test(cell.get(), TSEP_METHOD_NEW);
  tsep_cell_stats stats{};
  stats.struct_size = sizeof stats;
  ASSERT_EQ(tsep_cell_result_stats(&stats, result.get()), TSEP_OK);
  // Table 4.1 step 1: the rows span only one dimension (rank 1 < d = 2).
  EXPECT_EQ(stats.decided_by_step, 1);
  EXPECT_EQ(stats.rank, 1);
}

TEST(CellTest, ConeIsUnboundedByTheFeasibilityStep) {
  ContextPtr context = make_context();
  for (bool sparse : {false, true}) {
    CellPtr cell =
        sparse ? sparse_cell(context.get(), 3, kCone3) : dense_cell(context.get(), 3, kCone3);
    for (int32_t method : kMethods) {
      SCOPED_TRACE(method);
      ResultPtr result = run_test(cell.get(), method);
      ASSERT_EQ(verdict_of(result.get()), TSEP_CELL_UNBOUNDED);
      const std::vector<double> u = direction_of(result.get());
      expect_recession_direction(kCone3, u);
      EXPECT_GT(u[2], 0.0);  // every recession direction of this cone points up
      tsep_cell_stats stats{};
      stats.struct_size = sizeof stats;
      ASSERT_EQ(tsep_cell_result_stats(&stats, result.get()), TSEP_OK);
      if (method == TSEP_METHOD_NEW) {
        EXPECT_EQ(stats.decided_by_step, 3);
        EXPECT_EQ(stats.rank, 3);
      }
      EXPECT_GE(stats.lp_solves, 1);
    }
  }
}

TEST(CellTest, TriangleIsBounded) {
  ContextPtr context = make_context();
  for (bool sparse : {false, true}) {
    CellPtr cell =
        sparse ? sparse_cell(context.get(), 2, kTriangle) : dense_cell(context.get(), 2, kTriangle);
    for (int32_t method : kMethods) {
      ResultPtr result = run_test(cell.get(), method);
      EXPECT_EQ(verdict_of(result.get()), TSEP_CELL_BOUNDED);
      EXPECT_TRUE(direction_of(result.get()).empty());
      int32_t verified = 0;
      ASSERT_EQ(tsep_cell_result_verified(&verified, result.get()), TSEP_OK);
      EXPECT_EQ(verified, 1);
    }
  }
}

TEST(CellTest, ContradictoryRowsAreEmpty) {
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, kEmpty);
  for (int32_t method : kMethods) {
    ResultPtr result = run_test(cell.get(), method);
    EXPECT_EQ(verdict_of(result.get()), TSEP_CELL_EMPTY);
    EXPECT_TRUE(direction_of(result.get()).empty());
  }
}

TEST(CellTest, EqualitySystems) {
  ContextPtr context = make_context();
  CellPtr line = dense_cell(context.get(), 3, kLine3);
  CellPtr point = sparse_cell(context.get(), 2, kPoint2);
  for (int32_t method : kMethods) {
    ResultPtr r = run_test(line.get(), method);
    ASSERT_EQ(verdict_of(r.get()), TSEP_CELL_UNBOUNDED);
    const std::vector<double> u = direction_of(r.get());
    expect_recession_direction(kLine3, u);
    // The line's direction is +-(1, 1, -2), primitive.
    EXPECT_EQ(std::abs(u[0]), 1.0);
    EXPECT_EQ(u[1], u[0]);
    EXPECT_EQ(u[2], -2 * u[0]);
    EXPECT_EQ(verdict_of(run_test(point.get(), method).get()), TSEP_CELL_BOUNDED);
  }
}

TEST(CellTest, DirectionBeyond2To53IsGivenExactlyAsText) {
  // 0.1 x + 0.7 y = 1 with 0.1 = 3602879701896397 / 2^55 and 0.7 = 25220157913274776 / 2^55 as
  // binary doubles: the line's primitive integer direction +-(-25220157913274776,
  // 3602879701896397) does not fit in a double's 53 bits.
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, {{{0.1, 0.7}, TSEP_ROW_EQ, 1}});
  for (int32_t method : kMethods) {
    ResultPtr r = run_test(cell.get(), method);
    ASSERT_EQ(verdict_of(r.get()), TSEP_CELL_UNBOUNDED);
    int32_t exact = -1;
    ASSERT_EQ(tsep_cell_result_direction_is_exact(&exact, r.get()), TSEP_OK);
    EXPECT_EQ(exact, 0);
    const std::string x = exact_entry(r.get(), 0);
    const std::string y = exact_entry(r.get(), 1);
    const bool negative_x = x == "-25220157913274776" && y == "3602879701896397";
    const bool positive_x = x == "25220157913274776" && y == "-3602879701896397";
    EXPECT_TRUE(negative_x || positive_x) << x << ", " << y;
    // The doubles are that vector scaled to a largest entry of +-1.
    const std::vector<double> u = direction_of(r.get());
    ASSERT_EQ(u.size(), 2u);
    EXPECT_EQ(u[0], positive_x ? 1.0 : -1.0);
    EXPECT_NEAR(u[1], -u[0] * 3602879701896397.0 / 25220157913274776.0, 1e-16);
  }
}

TEST(CellTest, NoRowsIsTheWholeSpace) {
  ContextPtr context = make_context();
  CellPtr cell = make_cell(context.get(), 4);
  for (int32_t method : kMethods) {
    ResultPtr r = run_test(cell.get(), method);
    ASSERT_EQ(verdict_of(r.get()), TSEP_CELL_UNBOUNDED);
    const std::vector<double> u = direction_of(r.get());
    ASSERT_EQ(u.size(), 4u);
    expect_recession_direction({}, u);
  }
}

TEST(CellTest, ZeroRowDecidesEmptinessAlone) {
  ContextPtr context = make_context();
  // 0.x >= -1 always holds; 0.x >= 1 never does.
  CellPtr harmless = dense_cell(context.get(), 2, kTriangle);
  ASSERT_EQ(tsep_cell_add_row_sparse(harmless.get(), 0, nullptr, nullptr, TSEP_ROW_GE, -1),
            TSEP_OK);
  CellPtr impossible = dense_cell(context.get(), 2, kLemma10);
  ASSERT_EQ(tsep_cell_add_row_sparse(impossible.get(), 0, nullptr, nullptr, TSEP_ROW_GE, 1),
            TSEP_OK);
  for (int32_t method : kMethods) {
    EXPECT_EQ(verdict_of(run_test(harmless.get(), method).get()), TSEP_CELL_BOUNDED);
    EXPECT_EQ(verdict_of(run_test(impossible.get(), method).get()), TSEP_CELL_EMPTY);
  }
}

TEST(CellTest, JsonDocumentCarriesTheAnswer) {
  ContextPtr context = make_context();
  CellPtr cell = dense_cell(context.get(), 2, kLemma10);
  ResultPtr result = run_test(cell.get(), TSEP_METHOD_SIMPLE);
  const std::string json = json_of(result.get());
  EXPECT_NE(json.find("\"schema\":\"tsep-cell-result\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"schema_version\":1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"method\":\"simple\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"verdict\":\"unbounded\""), std::string::npos) << json;
  EXPECT_EQ(json.find('\n'), std::string::npos) << "one line";
}

// ---- Loading ------------------------------------------------------------------------------

TEST(Load, JsonText) {
  ContextPtr context = make_context();
  const char* text = R"({"format": "tsep-cell", "version": 1, "dimension": 3, "rows": [
      {"a": [-1, 0, 1], "b": -1}, {"a": [1, 0, 1], "b": -1, "type": ">="},
      {"a": {"index": [2, 1], "value": [1, -1]}, "b": -1},
      {"a": {"index": [1, 2], "value": [1, 1]}, "b": -1, "type": ">="}]})";
  tsep_cell* raw = nullptr;
  ASSERT_EQ(tsep_cell_load_json(&raw, context.get(), text), TSEP_OK) << tsep_last_error_message();
  CellPtr cell(raw);
  int32_t d = 0;
  int32_t rows = 0;
  ASSERT_EQ(tsep_cell_dimension(&d, cell.get()), TSEP_OK);
  ASSERT_EQ(tsep_cell_row_count(&rows, cell.get()), TSEP_OK);
  EXPECT_EQ(d, 3);
  EXPECT_EQ(rows, 4);
  // The same cone as kCone3, so the same certificate must hold.
  ResultPtr result = run_test(cell.get(), TSEP_METHOD_NEW);
  ASSERT_EQ(verdict_of(result.get()), TSEP_CELL_UNBOUNDED);
  expect_recession_direction(kCone3, direction_of(result.get()));
  // Rows can be appended to a loaded cell.
  const double cap[3] = {0, 0, -1};
  ASSERT_EQ(tsep_cell_add_row(cell.get(), cap, TSEP_ROW_GE, -5), TSEP_OK);
  EXPECT_EQ(verdict_of(run_test(cell.get(), TSEP_METHOD_NEW).get()), TSEP_CELL_BOUNDED);
}

TEST(Load, MalformedJsonIsBadInput) {
  ContextPtr context = make_context();
  const char* bad[] = {
      "{\"format\": \"tsep-cell\", ",  // truncated
      "[1, 2, 3]",
      R"({"format": "tsep-cell", "version": 1, "dimension": 2, "rows": [{"a": [1], "b": 0}]})",
      R"({"format": "tsep-cell", "version": 1, "dimension": 2, "rows": [{"a": [1, "x"], "b": 0}]})",
      R"({"format": "tsep-cell", "version": 1, "dimension": 2, "rows": [{"a": [1e400, 0], "b": 0}]})",
      R"({"format": "tsep-cell", "version": 1, "dimension": 0, "rows": []})",
      R"({"format": "tsep-assembly", "version": 1, "dimension": 2, "rows": []})",
  };
  for (const char* text : bad) {
    SCOPED_TRACE(text);
    tsep_cell* raw = reinterpret_cast<tsep_cell*>(context.get());
    EXPECT_EQ(tsep_cell_load_json(&raw, context.get(), text), TSEP_ERROR_BAD_INPUT);
    EXPECT_EQ(raw, nullptr);
    EXPECT_GT(std::strlen(tsep_last_error_message()), 0u);
  }
}

TEST(Load, MissingFileIsIo) {
  ContextPtr context = make_context();
  const std::string path = "/nonexistent/tsep/no_such_cell.json";
  tsep_cell* raw = nullptr;
  EXPECT_EQ(tsep_cell_load_file(&raw, context.get(), path.c_str()), TSEP_ERROR_IO);
  EXPECT_EQ(raw, nullptr);
  EXPECT_NE(std::string(tsep_last_error_message()).find(path), std::string::npos)
      << tsep_last_error_message();
}

TEST(Load, ExampleFile) {
  ContextPtr context = make_context();
  const std::string path = std::string(TSEP_EXAMPLES_DIR) + "/cells/lemma10_step1.json";
  tsep_cell* raw = nullptr;
  ASSERT_EQ(tsep_cell_load_file(&raw, context.get(), path.c_str()), TSEP_OK)
      << tsep_last_error_message();
  CellPtr cell(raw);
  ResultPtr result = run_test(cell.get(), TSEP_METHOD_NEW);
  ASSERT_EQ(verdict_of(result.get()), TSEP_CELL_UNBOUNDED);
  expect_recession_direction(kLemma10, direction_of(result.get()));
}

// ---- Errors and threads -------------------------------------------------------------------

TEST(LastError, KeptAfterSuccessAndPerThread) {
  ContextPtr context = make_context();
  tsep_cell* raw = nullptr;
  ASSERT_EQ(tsep_cell_create(&raw, context.get(), 0), TSEP_ERROR_INVALID_ARGUMENT);
  const std::string message = tsep_last_error_message();
  EXPECT_NE(message.find("tsep_cell_create"), std::string::npos) << message;
  // A successful call keeps the last failure's message (documented in docs/capi.md).
  CellPtr cell = make_cell(context.get(), 2);
  EXPECT_EQ(std::string(tsep_last_error_message()), message);
  // Another thread has its own, still empty, message.
  std::string other = "not run";
  std::thread([&] { other = tsep_last_error_message(); }).join();
  EXPECT_EQ(other, "");
}

TEST(Threads, TwoContextsAtOnce) {
  // Each thread owns its context and objects (tsep.h: separate contexts may run concurrently).
  auto worker = [](int32_t method, int* failures) {
    tsep_context* context = nullptr;
    if (tsep_context_create(&context) != TSEP_OK) {
      ++*failures;
      return;
    }
    struct Case {
      const std::vector<Row>* rows;
      int32_t d;
      int32_t verdict;
    };
    const Case cases[] = {{&kLemma10, 2, TSEP_CELL_UNBOUNDED}, {&kTriangle, 2, TSEP_CELL_BOUNDED},
                          {&kEmpty, 2, TSEP_CELL_EMPTY},       {&kCone3, 3, TSEP_CELL_UNBOUNDED},
                          {&kLine3, 3, TSEP_CELL_UNBOUNDED},   {&kPoint2, 2, TSEP_CELL_BOUNDED}};
    for (int round = 0; round < 40; ++round) {
      for (const Case& c : cases) {
        tsep_cell* cell = nullptr;
        tsep_cell_result* result = nullptr;
        int32_t verdict = -1;
        bool ok = tsep_cell_create(&cell, context, c.d) == TSEP_OK;
        for (const Row& row : *c.rows) {
          ok = ok && tsep_cell_add_row(cell, row.a.data(), row.type, row.b) == TSEP_OK;
        }
        tsep_cell_options options;
        ok = ok && tsep_cell_options_init(&options, sizeof options) == TSEP_OK;
        options.method = method;
        ok = ok && tsep_cell_test(&result, cell, &options) == TSEP_OK;
        ok = ok && tsep_cell_result_verdict(&verdict, result) == TSEP_OK;
        if (ok && verdict == TSEP_CELL_UNBOUNDED) {
          int32_t n = 0;
          double u[3] = {0, 0, 0};
          ok = tsep_cell_result_direction(&n, u, 3, result) == TSEP_OK && n == c.d;
          for (const Row& row : *c.rows) {
            double dot = 0;
            for (int32_t j = 0; j < c.d; ++j) dot += row.a[static_cast<size_t>(j)] * u[j];
            ok = ok && (row.type == TSEP_ROW_EQ ? dot == 0.0 : dot >= 0.0);
          }
        }
        if (!ok || verdict != c.verdict) ++*failures;
        tsep_cell_result_destroy(result);
        tsep_cell_destroy(cell);
      }
    }
    tsep_context_destroy(context);
  };
  int failures_new = 0;
  int failures_simple = 0;
  std::thread a(worker, TSEP_METHOD_NEW, &failures_new);
  std::thread b(worker, TSEP_METHOD_SIMPLE, &failures_simple);
  a.join();
  b.join();
  EXPECT_EQ(failures_new, 0);
  EXPECT_EQ(failures_simple, 0);
}

// ---- Assemblies and queries -----------------------------------------------------------------

using AssemblyPtr = std::unique_ptr<tsep_assembly, Destroyer<tsep_assembly, tsep_assembly_destroy>>;
using QueryResultPtr = std::unique_ptr<tsep_result, Destroyer<tsep_result, tsep_result_destroy>>;

// The CONTRACT.md section 1 example: a block inside the closed cavity of a fixed frame.
const char* const kContractExample = R"({
  "format": "tsep-assembly",
  "version": 1,
  "dimension": 2,
  "units": "mm",
  "tolerance": 0.0,
  "parts": [
    { "name": "frame", "fixed": true,
      "polygon": { "outer": [[0,0],[10,0],[10,6],[0,6]],
                   "holes": [[[1,1],[1,5],[9,5],[9,1]]] } },
    { "name": "block", "boxes": [[1,1,4,2]] }
  ]
})";

AssemblyPtr make_assembly(tsep_context* context, int32_t dimension) {
  tsep_assembly* a = nullptr;
  EXPECT_EQ(tsep_assembly_create(&a, context, dimension), TSEP_OK) << tsep_last_error_message();
  return AssemblyPtr(a);
}

// An axis-parallel rectangle as a one-ring polygon part (clockwise, to show orientation is free).
int32_t add_rectangle(tsep_assembly* a, const char* name, int32_t fixed, double x0, double y0,
                      double x1, double y1) {
  const int32_t sizes[1] = {4};
  const double xy[8] = {x0, y0, x0, y1, x1, y1, x1, y0};
  return tsep_assembly_add_polygon_part(a, name, fixed, 1, sizes, xy);
}

// A fixed table [0,10]x[0,1] and a block [2,4]x[1,3] resting on it.
AssemblyPtr block_on_table(tsep_context* context) {
  AssemblyPtr a = make_assembly(context, 2);
  EXPECT_EQ(add_rectangle(a.get(), "table", 1, 0, 0, 10, 1), TSEP_OK) << tsep_last_error_message();
  EXPECT_EQ(add_rectangle(a.get(), "block", 0, 2, 1, 4, 3), TSEP_OK) << tsep_last_error_message();
  return a;
}

// The fixed square [0,10]^2 with the hole [1,9]^2 (ring 1), and a block in the hole.
AssemblyPtr block_in_frame(tsep_context* context) {
  AssemblyPtr a = make_assembly(context, 2);
  const int32_t sizes[2] = {4, 4};
  const double xy[16] = {0, 0, 10, 0, 10, 10, 0, 10, 1, 1, 9, 1, 9, 9, 1, 9};
  EXPECT_EQ(tsep_assembly_add_polygon_part(a.get(), "frame", 1, 2, sizes, xy), TSEP_OK)
      << tsep_last_error_message();
  EXPECT_EQ(add_rectangle(a.get(), "block", 0, 3, 3, 5, 5), TSEP_OK) << tsep_last_error_message();
  return a;
}

tsep_query_options query_options(int32_t query) {
  tsep_query_options o;
  EXPECT_EQ(tsep_query_options_init(&o, sizeof o), TSEP_OK);
  o.query = query;
  return o;
}

QueryResultPtr run_query(const tsep_assembly* a, const tsep_query_options& options) {
  tsep_result* r = nullptr;
  EXPECT_EQ(tsep_assembly_check(&r, a, &options), TSEP_OK) << tsep_last_error_message();
  return QueryResultPtr(r);
}

QueryResultPtr run_query(const tsep_assembly* a, int32_t query) {
  return run_query(a, query_options(query));
}

int32_t int_of(int32_t (*get)(int32_t*, const tsep_result*), const tsep_result* r) {
  int32_t v = -12345;
  EXPECT_EQ(get(&v, r), TSEP_OK) << tsep_last_error_message();
  return v;
}

std::vector<int32_t> group_of(const tsep_result* r, int32_t g) {
  int32_t n = -1;
  EXPECT_EQ(tsep_result_group(&n, nullptr, 0, r, g), TSEP_OK);
  std::vector<int32_t> parts(static_cast<size_t>(n));
  EXPECT_EQ(tsep_result_group(&n, parts.data(), n, r, g), TSEP_OK);
  return parts;
}

std::vector<double> velocity_of(const tsep_result* r, int32_t i) {
  int32_t n = -1;
  EXPECT_EQ(tsep_result_velocity(&n, nullptr, 0, r, i), TSEP_OK);
  std::vector<double> v(static_cast<size_t>(n));
  EXPECT_EQ(tsep_result_velocity(&n, v.data(), n, r, i), TSEP_OK);
  return v;
}

template <class Get>
std::string text_of(Get&& get) {
  size_t len = 0;
  EXPECT_EQ(get(&len, nullptr, 0), TSEP_OK);
  std::string s(len + 1, '\0');
  EXPECT_EQ(get(&len, s.data(), s.size()), TSEP_OK);
  s.resize(len);
  return s;
}

std::string result_json_of(const tsep_result* r) {
  return text_of([&](size_t* l, char* b, size_t c) { return tsep_result_json(l, b, c, r); });
}

std::string part_name_of(const tsep_assembly* a, int32_t i) {
  return text_of(
      [&](size_t* l, char* b, size_t c) { return tsep_assembly_part_name(l, b, c, a, i); });
}

int32_t part_count_of(const tsep_assembly* a) {
  int32_t n = -1;
  EXPECT_EQ(tsep_assembly_part_count(&n, a), TSEP_OK);
  return n;
}

// What a caller can check alone of a one-step plan: each moving part translates by a positive
// multiple of its velocity (the same multiple for all, one straight simultaneous motion), the
// resting parts have zero velocity, every part is in exactly one group.
void expect_one_step_plan(const tsep_result* r, int32_t part_count) {
  ASSERT_EQ(int_of(tsep_result_verdict, r), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_verified, r), 1);
  ASSERT_EQ(int_of(tsep_result_step_count, r), 1);
  int32_t moves = -1;
  ASSERT_EQ(tsep_result_step_move_count(&moves, r, 0), TSEP_OK);
  ASSERT_GE(moves, 1);
  std::vector<char> moving(static_cast<size_t>(part_count), 0);
  double scale = 0.0;
  for (int32_t m = 0; m < moves; ++m) {
    int32_t part = -1;
    double t[2] = {0, 0};
    ASSERT_EQ(tsep_result_step_move(&part, t, 2, r, 0, m), TSEP_OK);
    ASSERT_GE(part, 0);
    ASSERT_LT(part, part_count);
    moving[static_cast<size_t>(part)] = 1;
    const std::vector<double> v = velocity_of(r, part);
    ASSERT_EQ(v.size(), 2u);
    ASSERT_TRUE(v[0] != 0.0 || v[1] != 0.0);
    const double s = v[0] != 0.0 ? t[0] / v[0] : t[1] / v[1];
    EXPECT_GT(s, 0.0);
    // The core scales velocities by a power of two: the products are exact.
    EXPECT_EQ(t[0], s * v[0]);
    EXPECT_EQ(t[1], s * v[1]);
    if (m == 0) scale = s;
    EXPECT_EQ(s, scale);
  }
  for (int32_t i = 0; i < part_count; ++i) {
    if (moving[static_cast<size_t>(i)]) continue;
    EXPECT_EQ(velocity_of(r, i), (std::vector<double>{0.0, 0.0})) << "part " << i;
  }
  std::vector<int> seen(static_cast<size_t>(part_count), 0);
  const int32_t groups = int_of(tsep_result_group_count, r);
  EXPECT_GE(groups, 2);
  for (int32_t g = 0; g < groups; ++g) {
    for (int32_t p : group_of(r, g)) ++seen.at(static_cast<size_t>(p));
  }
  for (int n : seen) EXPECT_EQ(n, 1);
}

TEST(AssemblyArguments, NullEverywhereIsInvalidArgument) {
  ContextPtr context = make_context();
  AssemblyPtr assembly = block_on_table(context.get());
  QueryResultPtr result = run_query(assembly.get(), TSEP_QUERY_SINGLE);
  tsep_assembly* out_assembly = reinterpret_cast<tsep_assembly*>(&context);  // must become NULL
  tsep_result* out_result = reinterpret_cast<tsep_result*>(&context);
  const int32_t sizes[1] = {4};
  const double xy[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  int32_t i32 = 0;
  size_t len = 0;
  char buf[8];
  double dbuf[2];
  int32_t ibuf[2];
  tsep_query_options options = query_options(TSEP_QUERY_SINGLE);
  tsep_result_stats stats{};
  stats.struct_size = sizeof stats;

  EXPECT_INVALID(tsep_assembly_load_file(nullptr, context.get(), "x.json"));
  EXPECT_INVALID(tsep_assembly_load_file(&out_assembly, nullptr, "x.json"));
  EXPECT_EQ(out_assembly, nullptr);  // outputs are cleared on failure
  EXPECT_INVALID(tsep_assembly_load_file(&out_assembly, context.get(), nullptr));
  EXPECT_INVALID(tsep_assembly_load_json(nullptr, context.get(), "{}"));
  EXPECT_INVALID(tsep_assembly_load_json(&out_assembly, nullptr, "{}"));
  EXPECT_INVALID(tsep_assembly_load_json(&out_assembly, context.get(), nullptr));
  EXPECT_INVALID(tsep_assembly_create(nullptr, context.get(), 2));
  EXPECT_INVALID(tsep_assembly_create(&out_assembly, nullptr, 2));
  EXPECT_EQ(out_assembly, nullptr);

  EXPECT_INVALID(tsep_assembly_add_polygon_part(nullptr, "p", 0, 1, sizes, xy));
  EXPECT_INVALID(tsep_assembly_add_polygon_part(assembly.get(), nullptr, 0, 1, sizes, xy));
  EXPECT_INVALID(tsep_assembly_add_polygon_part(assembly.get(), "p", 0, 1, nullptr, xy));
  EXPECT_INVALID(tsep_assembly_add_polygon_part(assembly.get(), "p", 0, 1, sizes, nullptr));
  EXPECT_INVALID(tsep_assembly_add_boxes_part(nullptr, "p", 0, 1, xy));
  EXPECT_INVALID(tsep_assembly_add_boxes_part(assembly.get(), nullptr, 0, 1, xy));
  EXPECT_INVALID(tsep_assembly_add_boxes_part(assembly.get(), "p", 0, 1, nullptr));
  EXPECT_INVALID(tsep_assembly_set_tolerance(nullptr, 0.0));
  EXPECT_INVALID(tsep_assembly_dimension(nullptr, assembly.get()));
  EXPECT_INVALID(tsep_assembly_dimension(&i32, nullptr));
  EXPECT_INVALID(tsep_assembly_part_count(nullptr, assembly.get()));
  EXPECT_INVALID(tsep_assembly_part_count(&i32, nullptr));
  EXPECT_INVALID(tsep_assembly_part_name(nullptr, buf, sizeof buf, assembly.get(), 0));
  EXPECT_INVALID(tsep_assembly_part_name(&len, buf, sizeof buf, nullptr, 0));
  EXPECT_INVALID(tsep_assembly_find_part(nullptr, assembly.get(), "block"));
  EXPECT_INVALID(tsep_assembly_find_part(&i32, nullptr, "block"));
  EXPECT_INVALID(tsep_assembly_find_part(&i32, assembly.get(), nullptr));

  EXPECT_INVALID(tsep_query_options_init(nullptr, sizeof(tsep_query_options)));
  EXPECT_INVALID(tsep_assembly_check(nullptr, assembly.get(), &options));
  EXPECT_INVALID(tsep_assembly_check(&out_result, nullptr, &options));
  EXPECT_EQ(out_result, nullptr);

  EXPECT_INVALID(tsep_result_query(nullptr, result.get()));
  EXPECT_INVALID(tsep_result_query(&i32, nullptr));
  EXPECT_INVALID(tsep_result_verdict(nullptr, result.get()));
  EXPECT_INVALID(tsep_result_verdict(&i32, nullptr));
  EXPECT_INVALID(tsep_result_reason(nullptr, buf, sizeof buf, result.get()));
  EXPECT_INVALID(tsep_result_reason(&len, buf, sizeof buf, nullptr));
  EXPECT_INVALID(tsep_result_verified(nullptr, result.get()));
  EXPECT_INVALID(tsep_result_verified(&i32, nullptr));
  EXPECT_INVALID(tsep_result_dimension(nullptr, result.get()));
  EXPECT_INVALID(tsep_result_dimension(&i32, nullptr));
  EXPECT_INVALID(tsep_result_part_count(nullptr, result.get()));
  EXPECT_INVALID(tsep_result_part_count(&i32, nullptr));
  EXPECT_INVALID(tsep_result_hands(nullptr, result.get()));
  EXPECT_INVALID(tsep_result_hands(&i32, nullptr));
  EXPECT_INVALID(tsep_result_group_count(nullptr, result.get()));
  EXPECT_INVALID(tsep_result_group_count(&i32, nullptr));
  EXPECT_INVALID(tsep_result_group(nullptr, ibuf, 2, result.get(), 0));
  EXPECT_INVALID(tsep_result_group(&i32, ibuf, 2, nullptr, 0));
  EXPECT_INVALID(tsep_result_step_count(nullptr, result.get()));
  EXPECT_INVALID(tsep_result_step_count(&i32, nullptr));
  EXPECT_INVALID(tsep_result_step_move_count(nullptr, result.get(), 0));
  EXPECT_INVALID(tsep_result_step_move_count(&i32, nullptr, 0));
  EXPECT_INVALID(tsep_result_step_move(nullptr, dbuf, 2, result.get(), 0, 0));
  EXPECT_INVALID(tsep_result_step_move(&i32, dbuf, 2, nullptr, 0, 0));
  EXPECT_INVALID(tsep_result_velocity(nullptr, dbuf, 2, result.get(), 0));
  EXPECT_INVALID(tsep_result_velocity(&i32, dbuf, 2, nullptr, 0));
  EXPECT_INVALID(tsep_result_get_stats(nullptr, result.get()));
  EXPECT_INVALID(tsep_result_get_stats(&stats, nullptr));
  EXPECT_INVALID(tsep_result_json(nullptr, buf, sizeof buf, result.get()));
  EXPECT_INVALID(tsep_result_json(&len, buf, sizeof buf, nullptr));

  // The rejected parts left the assembly as it was.
  EXPECT_EQ(part_count_of(assembly.get()), 2);
}

TEST(AssemblyArguments, DestroyNullIsANoOp) {
  tsep_assembly_destroy(nullptr);
  tsep_result_destroy(nullptr);
  SUCCEED();  // reaching this line without a crash is the behaviour under test
}

TEST(AssemblyArguments, BadValuesAreInvalidArgument) {
  ContextPtr context = make_context();
  tsep_assembly* raw = reinterpret_cast<tsep_assembly*>(context.get());
  EXPECT_INVALID(tsep_assembly_create(&raw, context.get(), 1));
  EXPECT_EQ(raw, nullptr);
  EXPECT_INVALID(tsep_assembly_create(&raw, context.get(), 4));

  AssemblyPtr a2 = make_assembly(context.get(), 2);
  AssemblyPtr a3 = make_assembly(context.get(), 3);
  const int32_t sizes[2] = {4, -1};
  const double xy[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  EXPECT_INVALID(tsep_assembly_add_polygon_part(a3.get(), "p", 0, 1, sizes, xy));  // not 2D
  EXPECT_INVALID(tsep_assembly_add_polygon_part(a2.get(), "p", 0, 0, sizes, xy));
  EXPECT_INVALID(tsep_assembly_add_polygon_part(a2.get(), "p", 0, 2, sizes, xy));  // size -1
  EXPECT_INVALID(tsep_assembly_add_polygon_part(a2.get(), "p", 2, 1, sizes, xy));  // fixed 2
  EXPECT_INVALID(tsep_assembly_add_boxes_part(a2.get(), "p", 0, -1, xy));
  EXPECT_INVALID(tsep_assembly_add_boxes_part(a2.get(), "p", -1, 1, xy));
  EXPECT_INVALID(tsep_assembly_set_tolerance(a2.get(), -0.5));
  EXPECT_INVALID(tsep_assembly_set_tolerance(a2.get(), std::numeric_limits<double>::infinity()));
  EXPECT_INVALID(tsep_assembly_set_tolerance(a2.get(), std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(part_count_of(a2.get()), 0);
  EXPECT_EQ(part_count_of(a3.get()), 0);

  AssemblyPtr a = block_on_table(context.get());
  size_t len = 0;
  EXPECT_INVALID(tsep_assembly_part_name(&len, nullptr, 0, a.get(), 2));
  EXPECT_INVALID(tsep_assembly_part_name(&len, nullptr, 0, a.get(), -1));

  // Every options field is checked and named.
  const int32_t bad_part[1] = {2};
  const int32_t good_part[1] = {1};
  std::vector<tsep_query_options> bad(17, query_options(TSEP_QUERY_SINGLE));
  bad[0].query = 6;
  bad[1].query = -1;
  bad[2].tolerance = std::numeric_limits<double>::quiet_NaN();
  bad[3].tolerance = std::numeric_limits<double>::infinity();
  bad[4].time_limit = -1.0;
  bad[5].max_cells = -1;
  bad[6].target = 2;
  bad[7].min_hands = 2;
  bad[8].fixed_parts = bad_part;
  bad[8].fixed_count = 1;
  bad[9].fixed_parts = nullptr;
  bad[9].fixed_count = 1;
  bad[10].reduction = 2;
  bad[11].order = 5;
  bad[12].order = -1;
  bad[13].dnode_reduction = 4;
  bad[14].decouple = 2;
  bad[15].difference_constraints = -1;
  bad[16].dnode_reduction = -1;
  const int32_t same_twice[2] = {1, 1};
  const int32_t out_of_range[2] = {0, 2};
  bad.resize(20, query_options(TSEP_QUERY_SEQUENCE));
  bad[17].before_parts = same_twice;
  bad[17].before_count = 1;
  bad[18].before_parts = out_of_range;
  bad[18].before_count = 1;
  bad[19].before_parts = nullptr;
  bad[19].before_count = 1;
  bad.push_back(query_options(TSEP_QUERY_SEQUENCE));
  bad.back().grid_search = 2;
  bad.push_back(query_options(TSEP_QUERY_SEQUENCE));
  bad.back().max_groups = -1;
  for (size_t k = 0; k < bad.size(); ++k) {
    SCOPED_TRACE(k);
    tsep_result* r = reinterpret_cast<tsep_result*>(context.get());
    EXPECT_INVALID(tsep_assembly_check(&r, a.get(), &bad[k]));
    EXPECT_EQ(r, nullptr);
  }
  tsep_query_options negative_count = query_options(TSEP_QUERY_SINGLE);
  negative_count.fixed_parts = good_part;
  negative_count.fixed_count = -1;
  tsep_result* r = nullptr;
  EXPECT_INVALID(tsep_assembly_check(&r, a.get(), &negative_count));

  QueryResultPtr result = run_query(a.get(), TSEP_QUERY_SINGLE);
  double t[2];
  int32_t part = -1;
  int32_t n = 0;
  EXPECT_INVALID(tsep_result_step_move(&part, t, 2, result.get(), 1, 0));
  EXPECT_INVALID(tsep_result_step_move(&part, t, 2, result.get(), 0, 1));
  EXPECT_INVALID(tsep_result_step_move(&part, t, -1, result.get(), 0, 0));
  EXPECT_INVALID(tsep_result_step_move_count(&n, result.get(), -1));
  EXPECT_INVALID(tsep_result_group(&n, nullptr, 0, result.get(), 2));
  EXPECT_INVALID(tsep_result_velocity(&n, nullptr, 0, result.get(), 2));
  EXPECT_INVALID(tsep_result_velocity(&n, t, -1, result.get(), 0));
  EXPECT_EQ(part, -1);  // nothing written by a failing call
}

TEST(AssemblyArguments, QueryOptionsInitSetsSizeAndDefaults) {
  tsep_query_options options;
  std::memset(&options, 0xab, sizeof options);
  ASSERT_EQ(tsep_query_options_init(&options, sizeof options), TSEP_OK);
  EXPECT_EQ(options.struct_size, sizeof(tsep_query_options));
  EXPECT_EQ(options.query, TSEP_QUERY_DISASSEMBLE);  // CONTRACT.md section 3
  EXPECT_LT(options.tolerance, 0.0);
  EXPECT_EQ(options.time_limit, 0.0);
  EXPECT_EQ(options.max_cells, 0);
  EXPECT_EQ(options.target, -1);
  EXPECT_EQ(options.min_hands, 0);
  EXPECT_EQ(options.fixed_parts, nullptr);
  EXPECT_EQ(options.fixed_count, 0);
  EXPECT_EQ(options.reduction, 1);
  EXPECT_EQ(options.progress, nullptr);
  EXPECT_EQ(options.progress_user_data, nullptr);
  EXPECT_EQ(options.order, TSEP_ORDER_DEPTH_FIRST);
  EXPECT_EQ(options.dnode_reduction, TSEP_DNODE_REDUCTION_AUTO);
  EXPECT_EQ(options.decouple, 1);
  EXPECT_EQ(options.difference_constraints, 1);
  EXPECT_EQ(options.before_parts, nullptr);
  EXPECT_EQ(options.before_count, 0);
  EXPECT_EQ(options.grid_search, 1);
  EXPECT_EQ(options.max_groups, 0);

  // An older client's struct that ends after struct_size: nothing past it is written.
  struct {
    size_t struct_size;
    unsigned char guard[sizeof(tsep_query_options)];
  } old_client;
  std::memset(&old_client, 0xab, sizeof old_client);
  auto* as_options = reinterpret_cast<tsep_query_options*>(&old_client);
  ASSERT_EQ(tsep_query_options_init(as_options, sizeof(size_t)), TSEP_OK);
  EXPECT_EQ(old_client.struct_size, sizeof(size_t));
  for (unsigned char b : old_client.guard) ASSERT_EQ(b, 0xab);
  EXPECT_EQ(tsep_query_options_init(&options, 1), TSEP_ERROR_STRUCT_SIZE);
}

TEST(AssemblyArguments, QueryOptionsStructSizeIsChecked) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  tsep_query_options options = query_options(TSEP_QUERY_SINGLE);
  tsep_result* result = nullptr;
  options.struct_size = 0;
  EXPECT_EQ(tsep_assembly_check(&result, a.get(), &options), TSEP_ERROR_STRUCT_SIZE);
  EXPECT_EQ(result, nullptr);
  options.struct_size = offsetof(tsep_query_options, fixed_count);  // ends before the last field
  EXPECT_EQ(tsep_assembly_check(&result, a.get(), &options), TSEP_ERROR_STRUCT_SIZE);
  EXPECT_NE(std::string(tsep_last_error_message()).find("tsep_query_options_init"),
            std::string::npos);
  // A client of the first version: its struct ends after fixed_count, so the later fields
  // (reduction) are not read but take their defaults, whatever lies beyond the struct.
  options.struct_size = offsetof(tsep_query_options, fixed_count) + sizeof options.fixed_count;
  options.reduction = 7;
  options.order = 99;  // beyond a first-version struct: never read
  options.decouple = 99;
  ASSERT_EQ(tsep_assembly_check(&result, a.get(), &options), TSEP_OK);
  QueryResultPtr first_version(result);
  EXPECT_EQ(int_of(tsep_result_verdict, result), TSEP_VERDICT_SEPARABLE);
  options.reduction = 1;
  options.order = TSEP_ORDER_DEPTH_FIRST;
  options.decouple = 1;
  // A newer client's larger struct is accepted.
  options.struct_size = sizeof options + 64;
  ASSERT_EQ(tsep_assembly_check(&result, a.get(), &options), TSEP_OK);
  QueryResultPtr owned(result);
  EXPECT_EQ(int_of(tsep_result_verdict, result), TSEP_VERDICT_SEPARABLE);
}

TEST(AssemblyArguments, ResultStatsFillOnlyWhatFits) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_in_frame(context.get());
  QueryResultPtr result = run_query(a.get(), TSEP_QUERY_ONESHOT);
  tsep_result_stats stats;
  std::memset(&stats, 0, sizeof stats);
  EXPECT_EQ(tsep_result_get_stats(&stats, result.get()), TSEP_ERROR_STRUCT_SIZE);

  // An older client's struct that ends after cells: the fields beyond stay untouched.
  stats.struct_size = offsetof(tsep_result_stats, cells) + sizeof stats.cells;
  stats.cells = -99;
  stats.unboundedness_tests = -99;
  stats.seconds = -99.0;
  ASSERT_EQ(tsep_result_get_stats(&stats, result.get()), TSEP_OK);
  EXPECT_GE(stats.cells, 0);
  EXPECT_EQ(stats.unboundedness_tests, -99);
  EXPECT_EQ(stats.seconds, -99.0);

  stats.struct_size = sizeof stats;
  ASSERT_EQ(tsep_result_get_stats(&stats, result.get()), TSEP_OK);
  // Oneshot decides by cell tests in composite space (Table 2.1): at least one was made.
  EXPECT_GE(stats.unboundedness_tests, 1);
  EXPECT_GE(stats.door_tests, 0);
  EXPECT_GE(stats.visited, 0);
  EXPECT_GE(stats.lp_solves, 0);
  EXPECT_GE(stats.seconds, 0.0);
  EXPECT_EQ(stats.disjunctions, 0);  // the block and the frame are not separated
  EXPECT_EQ(stats.disjunctions_left, 0);
}

TEST(AssemblyQuery, FewestHandsAreReportedAsProven) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  QueryResultPtr plain = run_query(a.get(), TSEP_QUERY_ONESHOT);
  EXPECT_EQ(int_of(tsep_result_hands_minimal, plain.get()), -1);  // not asked
  tsep_query_options options = query_options(TSEP_QUERY_ONESHOT);
  options.min_hands = 1;
  tsep_result* raw = nullptr;
  ASSERT_EQ(tsep_assembly_check(&raw, a.get(), &options), TSEP_OK);
  QueryResultPtr fewest(raw);
  EXPECT_EQ(int_of(tsep_result_hands, fewest.get()), 1);
  EXPECT_EQ(int_of(tsep_result_hands_minimal, fewest.get()), 1);
  int32_t i32 = 0;
  EXPECT_INVALID(tsep_result_hands_minimal(nullptr, fewest.get()));
  EXPECT_INVALID(tsep_result_hands_minimal(&i32, nullptr));
  // Not separable: no hands, nothing to be minimal.
  AssemblyPtr stuck = block_in_frame(context.get());
  ASSERT_EQ(tsep_assembly_check(&raw, stuck.get(), &options), TSEP_OK);
  QueryResultPtr none(raw);
  EXPECT_EQ(int_of(tsep_result_hands, none.get()), -1);
  EXPECT_EQ(int_of(tsep_result_hands_minimal, none.get()), -1);
}

TEST(AssemblyCountThenFill, NamesGroupsVelocitiesAndText) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  size_t len = 0;
  ASSERT_EQ(tsep_assembly_part_name(&len, nullptr, 0, a.get(), 1), TSEP_OK);
  EXPECT_EQ(len, 5u);
  char small[5];
  std::memset(small, 'x', sizeof small);
  EXPECT_EQ(tsep_assembly_part_name(&len, small, sizeof small, a.get(), 1),
            TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(len, 5u);
  EXPECT_EQ(small[0], 'x');
  EXPECT_EQ(part_name_of(a.get(), 0), "table");
  EXPECT_EQ(part_name_of(a.get(), 1), "block");

  QueryResultPtr r = run_query(a.get(), TSEP_QUERY_SINGLE);
  // The group with the block has one member: a capacity of 0 is too small, a NULL array asks.
  int32_t g_block = -1;
  for (int32_t g = 0; g < int_of(tsep_result_group_count, r.get()); ++g) {
    if (group_of(r.get(), g) == std::vector<int32_t>{1}) g_block = g;
  }
  ASSERT_GE(g_block, 0);
  int32_t n = -1;
  int32_t none[1] = {77};
  EXPECT_EQ(tsep_result_group(&n, none, 0, r.get(), g_block), TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(n, 1);
  EXPECT_EQ(none[0], 77);

  double one[1] = {42.0};
  EXPECT_EQ(tsep_result_velocity(&n, one, 1, r.get(), 1), TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(n, 2);
  EXPECT_EQ(one[0], 42.0);

  double t1[1] = {42.0};
  int32_t part = -1;
  EXPECT_EQ(tsep_result_step_move(&part, t1, 1, r.get(), 0, 0), TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(part, -1);
  EXPECT_EQ(t1[0], 42.0);
  ASSERT_EQ(tsep_result_step_move(&part, nullptr, 0, r.get(), 0, 0), TSEP_OK);  // the part only
  EXPECT_EQ(part, 1);

  ASSERT_EQ(tsep_result_json(&len, nullptr, 0, r.get()), TSEP_OK);
  std::string buf(len, 'x');
  size_t len2 = 0;
  EXPECT_EQ(tsep_result_json(&len2, buf.data(), buf.size(), r.get()), TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(len2, len);
  EXPECT_EQ(buf, std::string(len, 'x'));

  EXPECT_EQ(
      text_of([&](size_t* l, char* b, size_t c) { return tsep_result_reason(l, b, c, r.get()); }),
      "");
}

TEST(AssemblyQuery, SequenceThroughTheCApi) {
  // The block on the table leaves along an unbounded direction of the initial D-node: a
  // one-step plan, no velocities or hands (sequence plans are not one-shot motions).
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  QueryResultPtr r = run_query(a.get(), TSEP_QUERY_SEQUENCE);
  EXPECT_EQ(int_of(tsep_result_query, r.get()), TSEP_QUERY_SEQUENCE);
  EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_verified, r.get()), 1);
  EXPECT_EQ(int_of(tsep_result_hands, r.get()), -1);
  EXPECT_GE(int_of(tsep_result_step_count, r.get()), 1);
  tsep_result_stats stats{};
  stats.struct_size = sizeof stats;
  ASSERT_EQ(tsep_result_get_stats(&stats, r.get()), TSEP_OK);
  EXPECT_GE(stats.cells, 1);  // D-nodes
  EXPECT_GE(stats.unboundedness_tests, 1);
}

TEST(AssemblyQuery, BlockOnTableIsSeparable) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  int32_t d = 0;
  ASSERT_EQ(tsep_assembly_dimension(&d, a.get()), TSEP_OK);
  EXPECT_EQ(d, 2);
  for (int32_t q : {TSEP_QUERY_SINGLE, TSEP_QUERY_ONESHOT}) {
    SCOPED_TRACE(q);
    QueryResultPtr r = run_query(a.get(), q);
    EXPECT_EQ(int_of(tsep_result_query, r.get()), q);
    EXPECT_EQ(int_of(tsep_result_dimension, r.get()), 2);
    EXPECT_EQ(int_of(tsep_result_part_count, r.get()), 2);
    expect_one_step_plan(r.get(), 2);
    EXPECT_EQ(int_of(tsep_result_hands, r.get()), 1);
    int32_t moves = 0;
    ASSERT_EQ(tsep_result_step_move_count(&moves, r.get(), 0), TSEP_OK);
    ASSERT_EQ(moves, 1);
    int32_t part = -1;
    double t[2] = {0, 0};
    ASSERT_EQ(tsep_result_step_move(&part, t, 2, r.get(), 0, 0), TSEP_OK);
    EXPECT_EQ(part, 1);  // the block; the table is fixed
    const std::vector<double> v = velocity_of(r.get(), 1);
    EXPECT_GE(v[1], 0.0);  // up or along the table, never into it
    // After the move the block is apart from the table: above it or beside it.
    EXPECT_TRUE(1 + t[1] > 1 || 2 + t[0] >= 10 || 4 + t[0] <= 0) << t[0] << ", " << t[1];
    EXPECT_EQ(group_of(r.get(), 0), std::vector<int32_t>{0});  // the resting group first
    EXPECT_EQ(group_of(r.get(), 1), std::vector<int32_t>{1});
    const std::string json = result_json_of(r.get());
    EXPECT_NE(json.find("\"schema\":\"tsep-result\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"verdict\":\"separable\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"part\":\"block\""), std::string::npos) << json;
    EXPECT_NE(json.find(q == TSEP_QUERY_SINGLE ? "\"query\":\"single\"" : "\"query\":\"oneshot\""),
              std::string::npos)
        << json;
    EXPECT_EQ(json.find('\n'), std::string::npos) << "one line";
  }
}

TEST(AssemblyQuery, BlockInClosedFrameIsNotSeparable) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_in_frame(context.get());
  for (int32_t q : {TSEP_QUERY_SINGLE, TSEP_QUERY_ONESHOT}) {
    SCOPED_TRACE(q);
    QueryResultPtr r = run_query(a.get(), q);
    EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_NOT_SEPARABLE);
    EXPECT_EQ(int_of(tsep_result_verified, r.get()), 0);  // no plan, nothing verified
    EXPECT_EQ(int_of(tsep_result_step_count, r.get()), 0);
    EXPECT_EQ(int_of(tsep_result_group_count, r.get()), 0);
    EXPECT_TRUE(velocity_of(r.get(), 1).empty());
    const std::string json = result_json_of(r.get());
    EXPECT_NE(json.find("\"verdict\":\"not_separable\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"plan\":null"), std::string::npos) << json;
  }
}

TEST(AssemblyQuery, ExtraFixedPartAndTarget) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  // Holding the block still as well leaves nothing that may move.
  const int32_t block[1] = {1};
  tsep_query_options o = query_options(TSEP_QUERY_SINGLE);
  o.fixed_parts = block;
  o.fixed_count = 1;
  QueryResultPtr stuck = run_query(a.get(), o);
  EXPECT_EQ(int_of(tsep_result_verdict, stuck.get()), TSEP_VERDICT_NOT_SEPARABLE);

  // Target the block: it is the part that moves.
  o = query_options(TSEP_QUERY_SINGLE);
  o.target = 1;
  QueryResultPtr freed = run_query(a.get(), o);
  expect_one_step_plan(freed.get(), 2);
  int32_t part = -1;
  ASSERT_EQ(tsep_result_step_move(&part, nullptr, 0, freed.get(), 0, 0), TSEP_OK);
  EXPECT_EQ(part, 1);
  // A target with the oneshot query is not available yet: refused, not ignored.
  o = query_options(TSEP_QUERY_ONESHOT);
  o.target = 1;
  tsep_result* r = nullptr;
  EXPECT_EQ(tsep_assembly_check(&r, a.get(), &o), TSEP_ERROR_UNSUPPORTED);
  EXPECT_EQ(r, nullptr);
}

TEST(AssemblyQuery, SvgDrawingCountThenFill) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  QueryResultPtr r = run_query(a.get(), query_options(TSEP_QUERY_SINGLE));
  size_t length = 0;
  ASSERT_EQ(tsep_result_svg(&length, nullptr, 0, r.get()), TSEP_OK);
  ASSERT_GT(length, 100u);
  std::string svg(length + 1, '\0');
  char tiny[4];
  EXPECT_EQ(tsep_result_svg(&length, tiny, sizeof tiny, r.get()), TSEP_ERROR_BUFFER_TOO_SMALL);
  ASSERT_EQ(tsep_result_svg(&length, svg.data(), svg.size(), r.get()), TSEP_OK);
  svg.resize(length);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("block"), std::string::npos);
  EXPECT_NE(svg.find("table"), std::string::npos);
  EXPECT_EQ(tsep_result_svg(nullptr, nullptr, 0, r.get()), TSEP_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(tsep_result_svg(&length, nullptr, 0, nullptr), TSEP_ERROR_INVALID_ARGUMENT);
}

// Numbers beyond 1e30 in magnitude are bad input (docs/assembly-format.md): fuzz_capi found
// coordinates near 1e308 that overflowed the doubles of the pair spaces and the apart scale
// (fuzz/seeds/capi/finding_*.bin). Up to 1e30 is valid input with verified plans.
TEST(AssemblyQuery, MagnitudesBeyond1e30AreBadInput) {
  ContextPtr context = make_context();
  {
    AssemblyPtr a = make_assembly(context.get(), 2);
    EXPECT_EQ(add_rectangle(a.get(), "far", 0, 0, 0, 1e31, 1), TSEP_ERROR_BAD_INPUT);
    const std::string m = tsep_last_error_message();
    EXPECT_NE(m.find("1e30"), std::string::npos) << m;
    EXPECT_NE(m.find("\"far\""), std::string::npos) << m;
    EXPECT_EQ(add_rectangle(a.get(), "far", 0, 0, 0, 1e308, 1), TSEP_ERROR_BAD_INPUT);
  }
  {
    AssemblyPtr a = make_assembly(context.get(), 3);
    const double box[6] = {-1e300, 0, 0, 1, 1, 1};
    EXPECT_EQ(tsep_assembly_add_boxes_part(a.get(), "deep", 0, 1, box), TSEP_ERROR_BAD_INPUT);
  }
  // A block 1e30 wide on a table as wide: it leaves upwards, by a plan the exact check passed.
  AssemblyPtr a = make_assembly(context.get(), 2);
  ASSERT_EQ(add_rectangle(a.get(), "table", 1, -1e30, 0, 1e30, 1), TSEP_OK);
  ASSERT_EQ(add_rectangle(a.get(), "block", 0, -1e30, 1, 1e30, 2), TSEP_OK);
  for (const int32_t q : {TSEP_QUERY_SINGLE, TSEP_QUERY_SEQUENCE, TSEP_QUERY_DISASSEMBLE}) {
    QueryResultPtr r = run_query(a.get(), q);
    ASSERT_NE(r, nullptr) << q;
    EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_SEPARABLE) << q;
    EXPECT_EQ(int_of(tsep_result_verified, r.get()), 1) << q;  // its plan passed the exact check
    if (q == TSEP_QUERY_SINGLE) {
      const std::vector<double> v = velocity_of(r.get(), 1);
      ASSERT_EQ(v.size(), 2u);
      EXPECT_EQ(v[0], 0.0);
      EXPECT_GT(v[1], 0.0);
    }
  }
  // The same limit holds for the tolerances, the clearance and the overlap bound: the setters
  // and the options refuse them as arguments out of range.
  EXPECT_EQ(tsep_assembly_set_tolerance(a.get(), 2e30), TSEP_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(tsep_last_error_message()).find("1e30"), std::string::npos);
  EXPECT_EQ(tsep_assembly_set_pair_rule(a.get(), 0, 1, 2e30, 1), TSEP_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(tsep_assembly_set_pair_clearance(a.get(), 0, 1, 2e30), TSEP_ERROR_INVALID_ARGUMENT);
  tsep_result* r = nullptr;
  tsep_query_options o = query_options(TSEP_QUERY_SINGLE);
  o.tolerance = 2e30;
  EXPECT_EQ(tsep_assembly_check(&r, a.get(), &o), TSEP_ERROR_INVALID_ARGUMENT);
  o = query_options(TSEP_QUERY_OVERLAP);
  o.max_overlap = 2e30;
  EXPECT_EQ(tsep_assembly_check(&r, a.get(), &o), TSEP_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(r, nullptr);
  // At the limit they are accepted: a tolerance of 1e30 makes the block's contact a contact.
  ASSERT_EQ(tsep_assembly_set_tolerance(a.get(), 1e30), TSEP_OK);
  QueryResultPtr wide = run_query(a.get(), TSEP_QUERY_SINGLE);
  ASSERT_NE(wide, nullptr);
  EXPECT_EQ(int_of(tsep_result_verdict, wide.get()), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_verified, wide.get()), 1);
}

TEST(AssemblyQuery, TinyAndUnitCoordinatesInOnePiece) {
  ContextPtr context = make_context();
  const double tiny = 4.6872437000274667e-301;
  {
    AssemblyPtr a = make_assembly(context.get(), 3);
    const int32_t counts[1] = {7};
    const double first[21] = {1.5,  15.999987419037712,
                              -5,   1,
                              1,    -1.5,
                              -4.5, tiny,
                              1,    -5,
                              -5,   1,
                              -5,   -5,
                              -5,   -5,
                              -5,   -5,
                              -5,   -5,
                              -5};
    const double second[21] = {1.5,  15.999987419037712,
                               -5,   1,
                               1,    -1.5,
                               -4.5, tiny,
                               1,    -1,
                               -5,   -7,
                               1,    -1.5,
                               -1.5, -1.5,
                               -1.5, -1.5,
                               -1.5, -1.5,
                               -1.5};
    ASSERT_EQ(tsep_assembly_add_convex_part(a.get(), "first", 0, 1, counts, first), TSEP_OK);
    ASSERT_EQ(tsep_assembly_add_convex_part(a.get(), "second", 0, 1, counts, second), TSEP_OK);
    tsep_query_options o = query_options(TSEP_QUERY_SINGLE);
    o.tolerance = 0.125;
    tsep_result* r = nullptr;
    EXPECT_EQ(tsep_assembly_check(&r, a.get(), &o), TSEP_ERROR_BAD_INPUT);
    const std::string m = tsep_last_error_message();
    EXPECT_NE(m.find("\"first\" and \"second\""), std::string::npos) << m;
  }
  // A wedge on a table with one vertex 1e-301 above it: within the tolerance, it leaves upwards.
  AssemblyPtr a = make_assembly(context.get(), 3);
  const double table[6] = {-10, -10, -1, 10, 10, 0};
  ASSERT_EQ(tsep_assembly_add_boxes_part(a.get(), "table", 1, 1, table), TSEP_OK);
  const int32_t counts[1] = {4};
  const double wedge[12] = {0, 0, 0, 1, 0, 0, 0, 1, tiny, 0, 0, 1};
  ASSERT_EQ(tsep_assembly_add_convex_part(a.get(), "wedge", 0, 1, counts, wedge), TSEP_OK);
  for (const int32_t q : {TSEP_QUERY_SINGLE, TSEP_QUERY_SEQUENCE, TSEP_QUERY_OVERLAP}) {
    tsep_query_options o = query_options(q);
    o.tolerance = 0.125;
    QueryResultPtr r = run_query(a.get(), o);
    ASSERT_NE(r, nullptr) << q;
    EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_SEPARABLE) << q;
    EXPECT_EQ(int_of(tsep_result_verified, r.get()), 1) << q;
    // The wedge moves, and never down into the table.
    int32_t steps = 0, part = -1;
    ASSERT_EQ(tsep_result_step_count(&steps, r.get()), TSEP_OK);
    ASSERT_GE(steps, 1) << q;
    double t[3] = {0, 0, 0};
    ASSERT_EQ(tsep_result_step_move(&part, t, 3, r.get(), 0, 0), TSEP_OK);
    EXPECT_EQ(part, 1) << q;
    EXPECT_GE(t[2], 0.0) << q;
  }
}

TEST(AssemblyQuery, OverlapIsBadInputNamingBothParts) {
  ContextPtr context = make_context();
  AssemblyPtr a = make_assembly(context.get(), 2);
  ASSERT_EQ(add_rectangle(a.get(), "left", 1, 0, 0, 2, 2), TSEP_OK);
  ASSERT_EQ(add_rectangle(a.get(), "right", 0, 1, 1, 3, 3), TSEP_OK);  // overlaps by 1 x 1
  tsep_result* r = reinterpret_cast<tsep_result*>(context.get());
  tsep_query_options o = query_options(TSEP_QUERY_SINGLE);
  EXPECT_EQ(tsep_assembly_check(&r, a.get(), &o), TSEP_ERROR_BAD_INPUT);
  EXPECT_EQ(r, nullptr);
  const std::string m = tsep_last_error_message();
  EXPECT_NE(m.find("\"left\""), std::string::npos) << m;
  EXPECT_NE(m.find("\"right\""), std::string::npos) << m;
  // Within a tolerance of the assembly, or of the query, the same placement is a contact.
  o.tolerance = 1.5;
  QueryResultPtr with_option = run_query(a.get(), o);
  EXPECT_NE(with_option, nullptr);
  ASSERT_EQ(tsep_assembly_set_tolerance(a.get(), 1.5), TSEP_OK);
  QueryResultPtr with_assembly = run_query(a.get(), TSEP_QUERY_SINGLE);
  EXPECT_NE(with_assembly, nullptr);
}

TEST(AssemblyQuery, NullOptionsAreTheDefaultQuery) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  tsep_result* r = nullptr;
  // NULL options are the defaults, whose query is disassemble.
  ASSERT_EQ(tsep_assembly_check(&r, a.get(), nullptr), TSEP_OK) << tsep_last_error_message();
  QueryResultPtr by_default(r);
  EXPECT_EQ(int_of(tsep_result_query, r), TSEP_QUERY_DISASSEMBLE);
  EXPECT_EQ(int_of(tsep_result_verdict, r), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_node_count, r), 3);  // the root and two single parts
}

// The peg and cover of examples/2d/gen_overlap.py, the peg 1/4 too long for the gap.
AssemblyPtr peg_and_cover(tsep_context* context) {
  AssemblyPtr a = make_assembly(context, 2);
  const double frame[12] = {-10, -5, -1, 0, 1, -5, 10, 0, -1, -5, 1, -2};
  const double cover[4] = {-6, 2.75, 6, 4};
  const double plate[8] = {-4, 0, 4, 1, -1, -2, 1, 0};
  EXPECT_EQ(tsep_assembly_add_boxes_part(a.get(), "frame", 1, 3, frame), TSEP_OK);
  EXPECT_EQ(tsep_assembly_add_boxes_part(a.get(), "cover", 1, 1, cover), TSEP_OK);
  EXPECT_EQ(tsep_assembly_add_boxes_part(a.get(), "P", 0, 2, plate), TSEP_OK);
  return a;
}

tsep_overlap_info overlap_of(const tsep_result* r) {
  tsep_overlap_info info{};
  info.struct_size = sizeof info;
  EXPECT_EQ(tsep_result_overlap(&info, r), TSEP_OK) << tsep_last_error_message();
  return info;
}

TEST(AssemblyOverlap, PegTooLongByAQuarter) {
  ContextPtr context = make_context();
  AssemblyPtr a = peg_and_cover(context.get());
  tsep_query_options o = query_options(TSEP_QUERY_OVERLAP);
  EXPECT_EQ(o.max_overlap, -1.0);  // the default bound
  QueryResultPtr r = run_query(a.get(), o);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_NOT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_verified, r.get()), 1);
  EXPECT_GE(int_of(tsep_result_step_count, r.get()), 2);
  const tsep_overlap_info info = overlap_of(r.get());
  EXPECT_EQ(info.available, 1);
  EXPECT_EQ(info.found, 1);
  EXPECT_EQ(info.minimal, 1);
  EXPECT_EQ(info.total, 0.25);
  EXPECT_EQ(info.least_contact_max, 0.125);
  EXPECT_EQ(info.contact_max, 0.125);
  EXPECT_EQ(info.bound, 1.0);  // 5 % of the extent 20
  EXPECT_LT(info.lower, 0.125);
  EXPECT_GE(info.lower, 0.125 - info.resolution);
  EXPECT_GT(info.searches, 2);
  ASSERT_EQ(info.pair_count, 2);
  double sum = 0.0;
  for (int32_t p = 0; p < info.pair_count; ++p) {
    int32_t i = -1, j = -1, step = -1, contacts = 0, features = 0;
    double amount = 0.0;
    ASSERT_EQ(tsep_result_overlap_pair(&i, &j, &amount, &step, &contacts, &features, r.get(), p),
              TSEP_OK);
    EXPECT_EQ(j, 2);  // frame / P and cover / P
    EXPECT_EQ(i, p);
    EXPECT_EQ(amount, 0.125);
    ASSERT_EQ(contacts, 1);
    double depth = 0.0, dir[3] = {9, 9, 9};
    int32_t at = -1;
    ASSERT_EQ(tsep_result_overlap_contact(&depth, &at, dir, 2, r.get(), p, 0), TSEP_OK);
    EXPECT_EQ(depth, 0.125);
    // x = p_frame - p_P (p_cover - p_P): P backs out of the floor upwards, of the cover down.
    EXPECT_EQ(dir[0], 0.0);
    EXPECT_EQ(dir[1], p == 0 ? -1.0 : 1.0);
    EXPECT_EQ(dir[2], 9.0);  // only the dimension's entries are written
    EXPECT_INVALID(tsep_result_overlap_contact(&depth, &at, dir, 1, r.get(), p, 0));
    EXPECT_INVALID(tsep_result_overlap_contact(&depth, &at, dir, 2, r.get(), p, 1));
    ASSERT_GT(features, 0);
    for (int32_t f = 0; f < features; ++f) {
      int32_t part = -1, kind = -1, index = -1, face = 0;
      ASSERT_EQ(tsep_result_overlap_feature(&part, &kind, &index, &face, r.get(), p, f), TSEP_OK);
      EXPECT_TRUE(part == i || part == j);
      EXPECT_EQ(kind, TSEP_FEATURE_EDGE);
      EXPECT_GE(index, 0);
      EXPECT_EQ(face, -1);  // not a CAD file's triangle
    }
    sum += amount;
  }
  EXPECT_EQ(sum, info.total);
  int32_t i = 0, j = 0, step = 0, contacts = 0, features = 0;
  double amount = 0.0;
  EXPECT_INVALID(
      tsep_result_overlap_pair(&i, &j, &amount, &step, &contacts, &features, r.get(), 2));
  // A bound below what it needs: not separable within it, no plan.
  o.max_overlap = 0.1;
  QueryResultPtr small = run_query(a.get(), o);
  EXPECT_EQ(int_of(tsep_result_verdict, small.get()), TSEP_VERDICT_NOT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_step_count, small.get()), 0);
  const tsep_overlap_info none = overlap_of(small.get());
  EXPECT_EQ(none.found, 0);
  EXPECT_EQ(none.pair_count, 0);
  EXPECT_EQ(none.bound, 0.1);
  o.max_overlap = std::numeric_limits<double>::infinity();
  tsep_result* bad = nullptr;
  EXPECT_INVALID(tsep_assembly_check(&bad, a.get(), &o));
  // Other queries have no overlap answer.
  QueryResultPtr seq = run_query(a.get(), query_options(TSEP_QUERY_SEQUENCE));
  EXPECT_EQ(overlap_of(seq.get()).available, 0);
  EXPECT_INVALID(
      tsep_result_overlap_pair(&i, &j, &amount, &step, &contacts, &features, seq.get(), 0));
}

TEST(AssemblyOverlap, PairRules) {
  ContextPtr context = make_context();
  AssemblyPtr a = peg_and_cover(context.get());
  // The frame and P may not overlap: the cover gives way alone, by the whole 1/4.
  ASSERT_EQ(tsep_assembly_set_pair_rule(a.get(), 2, 0, -1.0, 0), TSEP_OK);
  QueryResultPtr r = run_query(a.get(), query_options(TSEP_QUERY_OVERLAP));
  tsep_overlap_info info = overlap_of(r.get());
  EXPECT_EQ(info.total, 0.25);
  EXPECT_EQ(info.least_contact_max, 0.25);
  ASSERT_EQ(info.pair_count, 1);
  int32_t i = 0, j = 0, step = 0, contacts = 0, features = 0;
  double amount = 0.0;
  ASSERT_EQ(tsep_result_overlap_pair(&i, &j, &amount, &step, &contacts, &features, r.get(), 0),
            TSEP_OK);
  EXPECT_EQ(i, 1);
  EXPECT_EQ(j, 2);
  // A press fit of 1/4 between the cover and P: separable outright, no overlap needed (the
  // rule replaces the one before for the same pair, in either order of the parts).
  ASSERT_EQ(tsep_assembly_set_pair_rule(a.get(), 1, 2, 0.25, 1), TSEP_OK);
  QueryResultPtr seq = run_query(a.get(), query_options(TSEP_QUERY_SEQUENCE));
  EXPECT_EQ(int_of(tsep_result_verdict, seq.get()), TSEP_VERDICT_SEPARABLE);
  ASSERT_EQ(tsep_assembly_set_pair_rule(a.get(), 2, 1, -1.0, 1), TSEP_OK);
  seq = run_query(a.get(), query_options(TSEP_QUERY_SEQUENCE));
  EXPECT_EQ(int_of(tsep_result_verdict, seq.get()), TSEP_VERDICT_NOT_SEPARABLE);
  EXPECT_INVALID(tsep_assembly_set_pair_rule(a.get(), 1, 1, 0.0, 1));
  EXPECT_INVALID(tsep_assembly_set_pair_rule(a.get(), 1, 3, 0.0, 1));
  EXPECT_INVALID(tsep_assembly_set_pair_rule(a.get(), 0, 1, std::nan(""), 1));
  EXPECT_INVALID(tsep_assembly_set_pair_rule(a.get(), 0, 1, 0.0, 2));
  EXPECT_INVALID(tsep_assembly_set_pair_rule(nullptr, 0, 1, 0.0, 1));
}

TEST(AssemblyClearance, NeckDecidesExactly) {
  // A fixed frame with a chamber 4 wide and a neck 2.5 wide; the peg (2 wide) has 1/4 on each
  // side in the neck (examples/2d/clearance_neck.json).
  ContextPtr context = make_context();
  AssemblyPtr a = make_assembly(context.get(), 2);
  const double frame[20] = {-4, -1, 4, 0, -4, 0, -2, 4, 2, 0, 4, 4, -4, 4, -1.25, 6, 1.25, 4, 4, 6};
  const double peg[4] = {-1, 1, 1, 3};
  ASSERT_EQ(tsep_assembly_add_boxes_part(a.get(), "frame", 1, 5, frame), TSEP_OK);
  ASSERT_EQ(tsep_assembly_add_boxes_part(a.get(), "P", 0, 1, peg), TSEP_OK);
  auto verdict = [&](int32_t q) {
    QueryResultPtr r = run_query(a.get(), q);
    return r ? int_of(tsep_result_verdict, r.get()) : -1;
  };
  ASSERT_EQ(tsep_assembly_set_pair_clearance(a.get(), 1, 0, 0.25), TSEP_OK);
  EXPECT_EQ(verdict(TSEP_QUERY_SEQUENCE), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(verdict(TSEP_QUERY_SINGLE), TSEP_VERDICT_SEPARABLE);
  ASSERT_EQ(tsep_assembly_set_pair_clearance(a.get(), 0, 1, 0.25 + std::ldexp(1.0, -20)), TSEP_OK);
  EXPECT_EQ(verdict(TSEP_QUERY_SEQUENCE), TSEP_VERDICT_NOT_SEPARABLE);
  // Closer than the clearance at the start: bad input, named.
  ASSERT_EQ(tsep_assembly_set_pair_clearance(a.get(), 0, 1, 1.5), TSEP_OK);
  tsep_result* raw = nullptr;
  const tsep_query_options o = query_options(TSEP_QUERY_SEQUENCE);
  EXPECT_EQ(tsep_assembly_check(&raw, a.get(), &o), TSEP_ERROR_BAD_INPUT);
  EXPECT_EQ(raw, nullptr);
  EXPECT_NE(std::string(tsep_last_error_message()).find("closer than their clearance"),
            std::string::npos)
      << tsep_last_error_message();
  // 0 removes the rule: the peg leaves with contact allowed. A pair rule replaces a clearance.
  ASSERT_EQ(tsep_assembly_set_pair_clearance(a.get(), 0, 1, 0.0), TSEP_OK);
  EXPECT_EQ(verdict(TSEP_QUERY_SEQUENCE), TSEP_VERDICT_SEPARABLE);
  ASSERT_EQ(tsep_assembly_set_pair_clearance(a.get(), 0, 1, 1.5), TSEP_OK);
  ASSERT_EQ(tsep_assembly_set_pair_rule(a.get(), 0, 1, -1.0, 1), TSEP_OK);
  EXPECT_EQ(verdict(TSEP_QUERY_SEQUENCE), TSEP_VERDICT_SEPARABLE);
  EXPECT_INVALID(tsep_assembly_set_pair_clearance(a.get(), 0, 0, 1.0));
  EXPECT_INVALID(tsep_assembly_set_pair_clearance(a.get(), 0, 2, 1.0));
  EXPECT_INVALID(tsep_assembly_set_pair_clearance(a.get(), 0, 1, -1.0));
  EXPECT_INVALID(tsep_assembly_set_pair_clearance(a.get(), 0, 1, std::nan("")));
  EXPECT_INVALID(tsep_assembly_set_pair_clearance(a.get(), 0, 1, HUGE_VAL));
  EXPECT_INVALID(tsep_assembly_set_pair_clearance(nullptr, 0, 1, 1.0));
}

TEST(AssemblyQuery, ThreeDimensionalBoxesAnswerEveryQuery) {
  ContextPtr context = make_context();
  AssemblyPtr a = make_assembly(context.get(), 3);
  const double table[6] = {0, 0, 0, 10, 10, 1};
  const double blocks[12] = {2, 2, 1, 4, 4, 3, 2, 2, 3, 3, 3, 4};  // two boxes, one part
  ASSERT_EQ(tsep_assembly_add_boxes_part(a.get(), "table", 1, 1, table), TSEP_OK);
  ASSERT_EQ(tsep_assembly_add_boxes_part(a.get(), "tower", 0, 2, blocks), TSEP_OK);
  EXPECT_EQ(part_count_of(a.get()), 2);
  int32_t d = 0;
  ASSERT_EQ(tsep_assembly_dimension(&d, a.get()), TSEP_OK);
  EXPECT_EQ(d, 3);
  const double flat[6] = {0, 0, 5, 1, 1, 5};  // zmin = zmax
  EXPECT_EQ(tsep_assembly_add_boxes_part(a.get(), "flat", 0, 1, flat), TSEP_ERROR_BAD_INPUT);
  EXPECT_NE(std::string(tsep_last_error_message()).find("\"flat\""), std::string::npos)
      << tsep_last_error_message();
  for (int32_t q : {TSEP_QUERY_SINGLE, TSEP_QUERY_ONESHOT, TSEP_QUERY_SEQUENCE}) {
    SCOPED_TRACE(q);
    QueryResultPtr result = run_query(a.get(), q);
    ASSERT_NE(result, nullptr);
    int32_t verdict = -1;
    ASSERT_EQ(tsep_result_verdict(&verdict, result.get()), TSEP_OK);
    EXPECT_EQ(verdict, TSEP_VERDICT_SEPARABLE);  // the tower lifts off the table
  }
  // And overlap: nothing to overlap, separable.
  QueryResultPtr r = run_query(a.get(), TSEP_QUERY_OVERLAP);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_SEPARABLE);
}

TEST(AssemblyBuild, ErrorMessagesAreOneLine) {
  // A name with a newline, used twice (found by fuzz_capi): the message escapes it.
  ContextPtr context = make_context();
  AssemblyPtr a = make_assembly(context.get(), 2);
  const double box[4] = {0, 0, 1, 1};
  ASSERT_EQ(tsep_assembly_add_boxes_part(a.get(), "a\nb", 0, 1, box), TSEP_OK);
  EXPECT_EQ(tsep_assembly_add_boxes_part(a.get(), "a\nb", 0, 1, box), TSEP_ERROR_BAD_INPUT);
  const std::string m = tsep_last_error_message();
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_NE(m.find("a\\nb"), std::string::npos) << m;
}

TEST(AssemblyBuild, NamesMustBeUniqueAndNonEmpty) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  EXPECT_EQ(add_rectangle(a.get(), "block", 0, 5, 1, 6, 2), TSEP_ERROR_BAD_INPUT);
  EXPECT_NE(std::string(tsep_last_error_message()).find("\"block\""), std::string::npos)
      << tsep_last_error_message();
  EXPECT_EQ(add_rectangle(a.get(), "", 0, 5, 1, 6, 2), TSEP_ERROR_BAD_INPUT);
  const double box[4] = {5, 1, 6, 2};
  EXPECT_EQ(tsep_assembly_add_boxes_part(a.get(), "table", 0, 1, box), TSEP_ERROR_BAD_INPUT);
  EXPECT_EQ(part_count_of(a.get()), 2);
  int32_t index = -7;
  ASSERT_EQ(tsep_assembly_find_part(&index, a.get(), "block"), TSEP_OK);
  EXPECT_EQ(index, 1);
  ASSERT_EQ(tsep_assembly_find_part(&index, a.get(), "table"), TSEP_OK);
  EXPECT_EQ(index, 0);
  ASSERT_EQ(tsep_assembly_find_part(&index, a.get(), "Block"), TSEP_OK);  // names are exact
  EXPECT_EQ(index, -1);
  ASSERT_EQ(tsep_assembly_find_part(&index, a.get(), ""), TSEP_OK);
  EXPECT_EQ(index, -1);
}

TEST(AssemblyBuild, InvalidGeometryIsBadInputNamingThePart) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  const int32_t four[1] = {4};
  const double bowtie[8] = {5, 1, 7, 3, 7, 1, 5, 3};  // edges 0 and 2 cross
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double with_nan[8] = {5, 1, 7, 1, 7, nan, 5, 3};
  const int32_t two[1] = {2};
  const double segment[4] = {5, 1, 7, 1};
  const int32_t outer_and_hole[2] = {4, 4};
  const double hole_outside[16] = {5, 1, 7, 1, 7, 3, 5, 3, 8, 1, 9, 1, 9, 2, 8, 2};
  const double empty_box[4] = {5, 1, 5, 2};  // xmin = xmax
  struct Case {
    const char* name;
    const char* needle;
    std::function<int32_t(const char*)> add;
  };
  tsep_assembly* p = a.get();
  const Case cases[] = {
      {"bowtie", "self-intersects",
       [&](const char* n) { return tsep_assembly_add_polygon_part(p, n, 0, 1, four, bowtie); }},
      {"nan", "not finite",
       [&](const char* n) { return tsep_assembly_add_polygon_part(p, n, 0, 1, four, with_nan); }},
      {"segment", "3",
       [&](const char* n) { return tsep_assembly_add_polygon_part(p, n, 0, 1, two, segment); }},
      {"holed", "hole",
       [&](const char* n) {
         return tsep_assembly_add_polygon_part(p, n, 0, 2, outer_and_hole, hole_outside);
       }},
      {"empty_box", "xmin",
       [&](const char* n) { return tsep_assembly_add_boxes_part(p, n, 0, 1, empty_box); }},
      {"no_boxes", "geometry",
       [&](const char* n) { return tsep_assembly_add_boxes_part(p, n, 0, 0, nullptr); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(c.add(c.name), TSEP_ERROR_BAD_INPUT);
    const std::string m = tsep_last_error_message();
    EXPECT_NE(m.find(std::string("\"") + c.name + "\""), std::string::npos) << m;
    EXPECT_NE(m.find(c.needle), std::string::npos) << m;
  }
  EXPECT_EQ(part_count_of(a.get()), 2);
  // The assembly is still whole and answers as before.
  expect_one_step_plan(run_query(a.get(), TSEP_QUERY_SINGLE).get(), 2);
}

TEST(AssemblyLoad, ContractExampleFromJson) {
  ContextPtr context = make_context();
  tsep_assembly* raw = nullptr;
  ASSERT_EQ(tsep_assembly_load_json(&raw, context.get(), kContractExample), TSEP_OK)
      << tsep_last_error_message();
  AssemblyPtr a(raw);
  int32_t d = 0;
  ASSERT_EQ(tsep_assembly_dimension(&d, a.get()), TSEP_OK);
  EXPECT_EQ(d, 2);
  ASSERT_EQ(part_count_of(a.get()), 2);
  EXPECT_EQ(part_name_of(a.get(), 0), "frame");
  EXPECT_EQ(part_name_of(a.get(), 1), "block");
  int32_t index = -1;
  ASSERT_EQ(tsep_assembly_find_part(&index, a.get(), "block"), TSEP_OK);
  EXPECT_EQ(index, 1);
  // The block lies in the closed cavity of the fixed frame: no translation frees it.
  for (int32_t q : {TSEP_QUERY_SINGLE, TSEP_QUERY_ONESHOT}) {
    QueryResultPtr r = run_query(a.get(), q);
    EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_NOT_SEPARABLE);
  }
  // Parts can be added to a loaded assembly: a free block beside the frame comes out alone.
  ASSERT_EQ(add_rectangle(a.get(), "outside", 0, 12, 0, 13, 1), TSEP_OK);
  QueryResultPtr r = run_query(a.get(), TSEP_QUERY_ONESHOT);
  EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_SEPARABLE);
}

TEST(AssemblyLoad, MalformedJsonIsBadInput) {
  ContextPtr context = make_context();
  const char* bad[] = {
      "{\"format\": \"tsep-assembly\", ",  // truncated
      R"({"format": "tsep-cell", "version": 1, "dimension": 2, "parts": []})",
      R"({"format": "tsep-assembly", "version": 1, "dimension": 2, "parts": [{"name": "a"}]})",
      R"({"format": "tsep-assembly", "version": 1, "dimension": 2,
          "parts": [{"name": "a", "boxes": [[0,0,1,1]]}, {"name": "a", "boxes": [[2,0,3,1]]}]})",
  };
  for (const char* text : bad) {
    SCOPED_TRACE(text);
    tsep_assembly* raw = reinterpret_cast<tsep_assembly*>(context.get());
    EXPECT_EQ(tsep_assembly_load_json(&raw, context.get(), text), TSEP_ERROR_BAD_INPUT);
    EXPECT_EQ(raw, nullptr);
    EXPECT_GT(std::strlen(tsep_last_error_message()), 0u);
  }
}

TEST(AssemblyLoad, FilesAndMissingFiles) {
  ContextPtr context = make_context();
  const std::string missing = "/nonexistent/tsep/no_such_assembly.json";
  tsep_assembly* raw = nullptr;
  EXPECT_EQ(tsep_assembly_load_file(&raw, context.get(), missing.c_str()), TSEP_ERROR_IO);
  EXPECT_EQ(raw, nullptr);
  EXPECT_NE(std::string(tsep_last_error_message()).find(missing), std::string::npos);

  const std::string path = std::string(TSEP_EXAMPLES_DIR) + "/2d/block_on_table.json";
  ASSERT_EQ(tsep_assembly_load_file(&raw, context.get(), path.c_str()), TSEP_OK)
      << tsep_last_error_message();
  AssemblyPtr a(raw);
  QueryResultPtr r = run_query(a.get(), TSEP_QUERY_SINGLE);
  expect_one_step_plan(r.get(), 2);
  // The result keeps what it needs: it outlives its assembly.
  a.reset();
  const std::string json = result_json_of(r.get());
  EXPECT_NE(json.find("\"parts\":[\"table\",\"block\"]"), std::string::npos) << json;
}

TEST(AssemblyQuery, CellLimitGivesUndecided) {
  ContextPtr context = make_context();
  tsep_assembly* raw = nullptr;
  const std::string path = std::string(TSEP_EXAMPLES_DIR) + "/2d/two_wedges.json";
  ASSERT_EQ(tsep_assembly_load_file(&raw, context.get(), path.c_str()), TSEP_OK);
  AssemblyPtr a(raw);
  // With a contact tolerance the one-shot search needs more than one cell test (a branch of
  // 2.2.5); a budget of one cannot finish it.
  tsep_query_options o = query_options(TSEP_QUERY_ONESHOT);
  o.tolerance = 0.01;
  o.max_cells = 1;
  QueryResultPtr r = run_query(a.get(), o);
  ASSERT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_UNDECIDED);
  EXPECT_EQ(
      text_of([&](size_t* l, char* b, size_t c) { return tsep_result_reason(l, b, c, r.get()); }),
      "cell_limit");
  EXPECT_EQ(int_of(tsep_result_step_count, r.get()), 0);
  EXPECT_EQ(int_of(tsep_result_hands, r.get()), -1);
  o.max_cells = 0;
  expect_one_step_plan(run_query(a.get(), o).get(), 3);
}

// ---- Disassembly trees, expand, progress (added in 0.2) -------------------------------------

AssemblyPtr load_example(tsep_context* context, const char* name) {
  const std::string path = std::string(TSEP_EXAMPLES_DIR) + "/2d/" + name + ".json";
  tsep_assembly* raw = nullptr;
  EXPECT_EQ(tsep_assembly_load_file(&raw, context, path.c_str()), TSEP_OK)
      << tsep_last_error_message();
  return AssemblyPtr(raw);
}

tsep_node_info node_info_of(const tsep_result* r, int32_t node) {
  tsep_node_info info;
  std::memset(&info, 0xab, sizeof info);
  info.struct_size = sizeof info;
  EXPECT_EQ(tsep_result_node_info(&info, r, node), TSEP_OK) << tsep_last_error_message();
  return info;
}

std::vector<int32_t> node_parts_of(const tsep_result* r, int32_t node) {
  int32_t n = -1;
  EXPECT_EQ(tsep_result_node_parts(&n, nullptr, 0, r, node), TSEP_OK);
  std::vector<int32_t> parts(static_cast<size_t>(n));
  EXPECT_EQ(tsep_result_node_parts(&n, parts.data(), n, r, node), TSEP_OK);
  return parts;
}

std::vector<int32_t> node_group_of(const tsep_result* r, int32_t node, int32_t g) {
  int32_t n = -1;
  EXPECT_EQ(tsep_result_node_group(&n, nullptr, 0, r, node, g), TSEP_OK);
  std::vector<int32_t> parts(static_cast<size_t>(n));
  EXPECT_EQ(tsep_result_node_group(&n, parts.data(), n, r, node, g), TSEP_OK);
  return parts;
}

std::string node_reason_of(const tsep_result* r, int32_t node) {
  return text_of(
      [&](size_t* l, char* b, size_t c) { return tsep_result_node_reason(l, b, c, r, node); });
}

struct MoveRead {
  int32_t part;
  double t[2];
  bool operator==(const MoveRead& o) const {
    return part == o.part && t[0] == o.t[0] && t[1] == o.t[1];
  }
};

// The plan of a node (node >= 0) or of the result itself (node -1), step by step.
std::vector<std::vector<MoveRead>> plan_of(const tsep_result* r, int32_t node) {
  const int32_t steps =
      node < 0 ? int_of(tsep_result_step_count, r) : node_info_of(r, node).step_count;
  std::vector<std::vector<MoveRead>> plan;
  for (int32_t s = 0; s < steps; ++s) {
    int32_t moves = -1;
    EXPECT_EQ(node < 0 ? tsep_result_step_move_count(&moves, r, s)
                       : tsep_result_node_step_move_count(&moves, r, node, s),
              TSEP_OK);
    std::vector<MoveRead> step;
    for (int32_t m = 0; m < moves; ++m) {
      MoveRead mv{-1, {0, 0}};
      EXPECT_EQ(node < 0 ? tsep_result_step_move(&mv.part, mv.t, 2, r, s, m)
                         : tsep_result_node_step_move(&mv.part, mv.t, 2, r, node, s, m),
                TSEP_OK)
          << tsep_last_error_message();
      step.push_back(mv);
    }
    plan.push_back(step);
  }
  return plan;
}

std::vector<int32_t> sorted(std::vector<int32_t> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// What a caller can check alone of a disassembly tree, node by node: preorder numbering, every
// node's parts split exactly into its groups, the children's parts are the groups in order,
// plans move only the node's parts, leaves are single parts or stuck/undecided groups without a
// plan. Returns the indices of the nodes that are not single-part leaves and have no children.
std::vector<int32_t> expect_tree(const tsep_result* r, int32_t part_count) {
  const int32_t n = int_of(tsep_result_node_count, r);
  EXPECT_GE(n, 1);
  if (n < 1) return {};
  std::vector<tsep_node_info> info;
  std::vector<std::vector<int32_t>> children(static_cast<size_t>(n));
  for (int32_t i = 0; i < n; ++i) {
    info.push_back(node_info_of(r, i));
    for (int32_t c = 0; c < info.back().child_count; ++c) {
      int32_t child = -1;
      EXPECT_EQ(tsep_result_node_child(&child, r, i, c), TSEP_OK);
      children[static_cast<size_t>(i)].push_back(child);
    }
  }
  // Subtree sizes, children after their parent: one pass backwards.
  std::vector<int32_t> size(static_cast<size_t>(n), 1);
  for (int32_t i = n - 1; i >= 0; --i) {
    for (int32_t c : children[static_cast<size_t>(i)]) {
      if (c > i && c < n) size[static_cast<size_t>(i)] += size[static_cast<size_t>(c)];
    }
  }
  EXPECT_EQ(size[0], n) << "every node is in the root's subtree";
  EXPECT_EQ(info[0].parent, -1);
  std::vector<int32_t> all(static_cast<size_t>(part_count));
  for (int32_t p = 0; p < part_count; ++p) all[static_cast<size_t>(p)] = p;
  EXPECT_EQ(sorted(node_parts_of(r, 0)), all);
  std::vector<int32_t> open_leaves;
  for (int32_t i = 0; i < n; ++i) {
    SCOPED_TRACE("node " + std::to_string(i));
    const tsep_node_info& e = info[static_cast<size_t>(i)];
    const std::vector<int32_t> parts = node_parts_of(r, i);
    EXPECT_EQ(e.part_count, static_cast<int32_t>(parts.size()));
    // Preorder: the first child follows its parent, each next child its predecessor's subtree.
    const auto& kids = children[static_cast<size_t>(i)];
    for (size_t c = 0; c < kids.size(); ++c) {
      const int32_t want = c == 0 ? i + 1 : kids[c - 1] + size[static_cast<size_t>(kids[c - 1])];
      EXPECT_EQ(kids[c], want);
      if (kids[c] > 0 && kids[c] < n) {
        EXPECT_EQ(info[static_cast<size_t>(kids[c])].parent, i);
      }
    }
    if (i > 0) {
      EXPECT_LT(e.parent, i);
    }
    if (e.verdict == TSEP_VERDICT_SEPARABLE) {
      EXPECT_EQ(node_reason_of(r, i), "");
      EXPECT_GE(e.group_count, 1);
      std::vector<int32_t> flat;
      for (int32_t g = 0; g < e.group_count; ++g) {
        const std::vector<int32_t> group = node_group_of(r, i, g);
        EXPECT_FALSE(group.empty());
        flat.insert(flat.end(), group.begin(), group.end());
        if (e.child_count > 0) {
          EXPECT_EQ(node_parts_of(r, kids.at(static_cast<size_t>(g))), group) << "group " << g;
        }
      }
      EXPECT_EQ(sorted(flat), sorted(parts)) << "the groups partition the node's parts";
      if (e.part_count == 1) {
        EXPECT_EQ(e.child_count, 0);
        EXPECT_EQ(e.step_count, 0);
        EXPECT_EQ(e.group_count, 1);
      } else {
        EXPECT_GE(e.group_count, 2);
        EXPECT_EQ(e.child_count, e.group_count);
      }
    } else {
      EXPECT_EQ(e.child_count, 0);
      EXPECT_EQ(e.step_count, 0);
      EXPECT_EQ(e.group_count, 0);
      EXPECT_GE(e.part_count, 2) << "a single part is always separable";
      EXPECT_EQ(node_reason_of(r, i) == "", e.verdict == TSEP_VERDICT_NOT_SEPARABLE);
      open_leaves.push_back(i);
    }
    for (const auto& step : plan_of(r, i)) {
      EXPECT_FALSE(step.empty());
      std::set<int32_t> seen;
      for (const MoveRead& m : step) {
        EXPECT_TRUE(std::find(parts.begin(), parts.end(), m.part) != parts.end())
            << "part " << m.part << " moves but is not in the node";
        EXPECT_TRUE(seen.insert(m.part).second) << "part " << m.part << " moves twice";
        EXPECT_TRUE(m.t[0] != 0.0 || m.t[1] != 0.0);
      }
    }
  }
  // The root's groups and plan are the result's.
  const int32_t groups = int_of(tsep_result_group_count, r);
  EXPECT_EQ(groups, info[0].group_count);
  for (int32_t g = 0; g < std::min(groups, info[0].group_count); ++g) {
    EXPECT_EQ(group_of(r, g), node_group_of(r, 0, g));
  }
  EXPECT_EQ(plan_of(r, -1), plan_of(r, 0));
  return open_leaves;
}

TEST(AssemblyDisassemble, ThreePartTreeNodeByNode) {
  // open_frame_stack: the U-shaped fixed frame holds low and high stacked; only "up" is free.
  ContextPtr context = make_context();
  AssemblyPtr a = load_example(context.get(), "open_frame_stack");
  QueryResultPtr r = run_query(a.get(), TSEP_QUERY_DISASSEMBLE);
  EXPECT_EQ(int_of(tsep_result_query, r.get()), TSEP_QUERY_DISASSEMBLE);
  EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_verified, r.get()), 1);
  EXPECT_TRUE(expect_tree(r.get(), 3).empty()) << "every leaf is a single part";
  // Three single parts from two splits: root, the group of two, and three leaves.
  ASSERT_EQ(int_of(tsep_result_node_count, r.get()), 5);
  int32_t leaves = 0;
  for (int32_t i = 0; i < 5; ++i) {
    const tsep_node_info e = node_info_of(r.get(), i);
    if (e.child_count == 0) {
      ++leaves;
      EXPECT_EQ(e.part_count, 1);
      continue;
    }
    // Every group of two or more parts is in contact: its plan has steps. Inside the frame the
    // walls let the blocks leave only straight up (the root's plan); the fixed frame never moves.
    EXPECT_GE(e.step_count, 1);
    for (const auto& step : plan_of(r.get(), i)) {
      for (const MoveRead& m : step) {
        EXPECT_NE(m.part, 0) << "the fixed frame moves";
        if (i == 0) {
          EXPECT_EQ(m.t[0], 0.0);
          EXPECT_GT(m.t[1], 0.0);
        }
      }
    }
  }
  EXPECT_EQ(leaves, 3);
  const std::string json = result_json_of(r.get());
  EXPECT_NE(json.find("\"query\":\"disassemble\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"disassembly\":{\"parts\":[\"frame\",\"low\",\"high\"]"), std::string::npos)
      << json;
  // Other queries have no tree.
  QueryResultPtr seq = run_query(a.get(), TSEP_QUERY_SEQUENCE);
  EXPECT_EQ(int_of(tsep_result_node_count, seq.get()), 0);
}

// A fixed table; on it a ring (a square with a square hole) with a bolt lying in the hole, and a
// free block beside them. Ring and bolt can leave the table together, but never each other.
AssemblyPtr ring_bolt_and_block(tsep_context* context) {
  AssemblyPtr a = make_assembly(context, 2);
  EXPECT_EQ(add_rectangle(a.get(), "table", 1, 0, 0, 20, 1), TSEP_OK);
  const int32_t sizes[2] = {4, 4};
  const double ring[16] = {2, 1, 8, 1, 8, 7, 2, 7, 3, 2, 7, 2, 7, 6, 3, 6};
  EXPECT_EQ(tsep_assembly_add_polygon_part(a.get(), "ring", 0, 2, sizes, ring), TSEP_OK)
      << tsep_last_error_message();
  EXPECT_EQ(add_rectangle(a.get(), "bolt", 0, 4, 2, 6, 4), TSEP_OK);  // on the hole's floor
  EXPECT_EQ(add_rectangle(a.get(), "block", 0, 12, 1, 14, 3), TSEP_OK);
  return a;
}

TEST(AssemblyDisassemble, StuckSubgroupMakesItNotSeparable) {
  ContextPtr context = make_context();
  AssemblyPtr a = ring_bolt_and_block(context.get());
  // The root does come apart: the sequence query says separable.
  QueryResultPtr seq = run_query(a.get(), TSEP_QUERY_SEQUENCE);
  EXPECT_EQ(int_of(tsep_result_verdict, seq.get()), TSEP_VERDICT_SEPARABLE);

  QueryResultPtr r = run_query(a.get(), TSEP_QUERY_DISASSEMBLE);
  EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_NOT_SEPARABLE);
  EXPECT_EQ(
      text_of([&](size_t* l, char* b, size_t c) { return tsep_result_reason(l, b, c, r.get()); }),
      "");
  const tsep_node_info root = node_info_of(r.get(), 0);
  EXPECT_EQ(root.verdict, TSEP_VERDICT_SEPARABLE);
  EXPECT_GE(root.child_count, 2);
  EXPECT_EQ(int_of(tsep_result_verified, r.get()), 1);  // the root's plan, checked
  const std::vector<int32_t> stuck = expect_tree(r.get(), 4);
  ASSERT_EQ(stuck.size(), 1u);
  const tsep_node_info e = node_info_of(r.get(), stuck[0]);
  EXPECT_EQ(e.verdict, TSEP_VERDICT_NOT_SEPARABLE);
  EXPECT_EQ(sorted(node_parts_of(r.get(), stuck[0])), (std::vector<int32_t>{1, 2}));  // ring, bolt
  EXPECT_EQ(node_reason_of(r.get(), stuck[0]), "");
  // table and block end as single parts.
  std::set<int32_t> singles;
  for (int32_t i = 0; i < int_of(tsep_result_node_count, r.get()); ++i) {
    const tsep_node_info n = node_info_of(r.get(), i);
    if (n.child_count == 0 && n.part_count == 1) singles.insert(node_parts_of(r.get(), i)[0]);
  }
  EXPECT_EQ(singles, (std::set<int32_t>{0, 3}));
}

TEST(AssemblyExpand, SameVerdictAsSequenceOverTheWholeComponent) {
  ContextPtr context = make_context();
  for (const char* name : {"l_channel", "open_frame_stack", "l_pocket_closed", "block_in_frame"}) {
    SCOPED_TRACE(name);
    AssemblyPtr a = load_example(context.get(), name);
    QueryResultPtr seq = run_query(a.get(), TSEP_QUERY_SEQUENCE);
    QueryResultPtr ex = run_query(a.get(), TSEP_QUERY_EXPAND);
    EXPECT_EQ(int_of(tsep_result_query, ex.get()), TSEP_QUERY_EXPAND);
    const int32_t verdict = int_of(tsep_result_verdict, seq.get());
    EXPECT_NE(verdict, TSEP_VERDICT_UNDECIDED);
    EXPECT_EQ(int_of(tsep_result_verdict, ex.get()), verdict);
    EXPECT_EQ(int_of(tsep_result_node_count, ex.get()), 0);
    tsep_result_stats s{};
    s.struct_size = sizeof s;
    tsep_result_stats e{};
    e.struct_size = sizeof e;
    ASSERT_EQ(tsep_result_get_stats(&s, seq.get()), TSEP_OK);
    ASSERT_EQ(tsep_result_get_stats(&e, ex.get()), TSEP_OK);
    EXPECT_GE(e.cells, s.cells) << "expand visits the whole component";
    if (verdict == TSEP_VERDICT_SEPARABLE) {
      EXPECT_EQ(int_of(tsep_result_verified, ex.get()), 1);
      EXPECT_GE(int_of(tsep_result_step_count, ex.get()), 1);
      EXPECT_GE(int_of(tsep_result_group_count, ex.get()), 2);
    } else {
      EXPECT_EQ(int_of(tsep_result_step_count, ex.get()), 0);
    }
    const std::string json = result_json_of(ex.get());
    EXPECT_NE(json.find("\"query\":\"expand\""), std::string::npos) << json;
  }
  // l_channel: the sequence search stops at the first unbounded D-node; expand goes on.
  AssemblyPtr a = load_example(context.get(), "l_channel");
  tsep_result_stats s{};
  s.struct_size = sizeof s;
  tsep_result_stats e{};
  e.struct_size = sizeof e;
  ASSERT_EQ(tsep_result_get_stats(&s, run_query(a.get(), TSEP_QUERY_SEQUENCE).get()), TSEP_OK);
  ASSERT_EQ(tsep_result_get_stats(&e, run_query(a.get(), TSEP_QUERY_EXPAND).get()), TSEP_OK);
  EXPECT_GT(e.cells, s.cells);
}

// Records every call; cancels (returns non-zero) at call number cancel_at (0: never), or throws.
struct ProgressLog {
  int cancel_at = 0;
  bool throw_instead = false;
  std::vector<tsep_progress> calls;
};

int32_t log_progress(const tsep_progress* progress, void* user_data) {
  auto* log = static_cast<ProgressLog*>(user_data);
  log->calls.push_back(*progress);
  if (log->cancel_at > 0 && static_cast<int>(log->calls.size()) >= log->cancel_at) {
    if (log->throw_instead) throw std::runtime_error("boom from the callback");
    return 1;
  }
  return 0;
}

// partition_22266: a sequence search of several seconds (thousands of D-nodes).
const char* const kLongSearch = "partition_22266";

void expect_calls_in_order(const ProgressLog& log) {
  for (size_t k = 0; k < log.calls.size(); ++k) {
    const tsep_progress& p = log.calls[k];
    EXPECT_EQ(p.struct_size, sizeof(tsep_progress));
    EXPECT_GE(p.cells, 0);
    EXPECT_GE(p.door_tests, 0);
    EXPECT_GE(p.visited, 0);
    EXPECT_GT(p.seconds, 0.0);
    if (k > 0) {
      EXPECT_GE(p.cells, log.calls[k - 1].cells);
      EXPECT_GT(p.seconds, log.calls[k - 1].seconds);
    }
  }
}

TEST(AssemblyLimits, MemoryLimitGivesUndecidedMemoryLimit) {
  // 1 byte: far below what the process holds, so the first check of the search stops it.
  ContextPtr context = make_context();
  AssemblyPtr a = load_example(context.get(), kLongSearch);
  tsep_query_options defaults = query_options(TSEP_QUERY_SEQUENCE);
  EXPECT_EQ(defaults.max_memory, 0);
  for (int32_t q : {TSEP_QUERY_SEQUENCE, TSEP_QUERY_DISASSEMBLE, TSEP_QUERY_EXPAND}) {
    SCOPED_TRACE(q);
    tsep_query_options o = query_options(q);
    o.max_memory = 1;
    QueryResultPtr r = run_query(a.get(), o);
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_UNDECIDED);
    EXPECT_EQ(
        text_of([&](size_t* l, char* b, size_t c) { return tsep_result_reason(l, b, c, r.get()); }),
        "memory_limit");
    EXPECT_EQ(int_of(tsep_result_step_count, r.get()), 0);
  }
  // A generous limit (1 TiB) changes nothing; a negative one is an invalid argument.
  tsep_query_options o = query_options(TSEP_QUERY_SEQUENCE);
  o.max_cells = 50;
  QueryResultPtr plain = run_query(a.get(), o);
  o.max_memory = int64_t{1} << 40;
  QueryResultPtr limited = run_query(a.get(), o);
  EXPECT_EQ(text_of([&](size_t* l, char* b, size_t c) {
              return tsep_result_reason(l, b, c, limited.get());
            }),
            text_of([&](size_t* l, char* b, size_t c) {
              return tsep_result_reason(l, b, c, plain.get());
            }));
  o.max_memory = -1;
  tsep_result* bad = nullptr;
  EXPECT_INVALID(tsep_assembly_check(&bad, a.get(), &o));
  EXPECT_NE(std::string(tsep_last_error_message()).find("max_memory"), std::string::npos);
}

TEST(AssemblyProgress, CallbackThatCancelsGivesUndecidedCancelled) {
  ContextPtr context = make_context();
  AssemblyPtr a = load_example(context.get(), kLongSearch);
  for (int32_t q : {TSEP_QUERY_SEQUENCE, TSEP_QUERY_DISASSEMBLE, TSEP_QUERY_EXPAND}) {
    SCOPED_TRACE(q);
    ProgressLog log;
    log.cancel_at = 2;
    tsep_query_options o = query_options(q);
    o.progress = log_progress;
    o.progress_user_data = &log;
    QueryResultPtr r = run_query(a.get(), o);
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(log.calls.size(), 2u) << "no call after the one that cancelled";
    expect_calls_in_order(log);
    EXPECT_GT(log.calls.back().cells, 0);
    EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_UNDECIDED);
    EXPECT_EQ(
        text_of([&](size_t* l, char* b, size_t c) { return tsep_result_reason(l, b, c, r.get()); }),
        "cancelled");
    EXPECT_EQ(int_of(tsep_result_step_count, r.get()), 0);
    EXPECT_EQ(int_of(tsep_result_verified, r.get()), 0);
    if (q == TSEP_QUERY_DISASSEMBLE) {
      // The root's own search was cancelled: a tree of one undecided node.
      ASSERT_EQ(int_of(tsep_result_node_count, r.get()), 1);
      EXPECT_EQ(node_info_of(r.get(), 0).verdict, TSEP_VERDICT_UNDECIDED);
      EXPECT_EQ(node_reason_of(r.get(), 0), "cancelled");
    }
    const std::string json = result_json_of(r.get());
    EXPECT_NE(json.find("\"reason\":\"cancelled\""), std::string::npos) << json;
  }
}

TEST(AssemblyProgress, CallbackThatGoesOnIsCalledUntilTheLimit) {
  ContextPtr context = make_context();
  AssemblyPtr a = load_example(context.get(), kLongSearch);
  ProgressLog log;
  tsep_query_options o = query_options(TSEP_QUERY_SEQUENCE);
  o.time_limit = 0.7;
  o.progress = log_progress;
  o.progress_user_data = &log;
  QueryResultPtr r = run_query(a.get(), o);
  EXPECT_GE(log.calls.size(), 1u);  // about every 0.2 s: three on an idle machine
  expect_calls_in_order(log);
  EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_UNDECIDED);
  EXPECT_EQ(
      text_of([&](size_t* l, char* b, size_t c) { return tsep_result_reason(l, b, c, r.get()); }),
      "time_limit");
  tsep_result_stats s{};
  s.struct_size = sizeof s;
  ASSERT_EQ(tsep_result_get_stats(&s, r.get()), TSEP_OK);
  EXPECT_GE(s.cells, log.calls.back().cells);
}

TEST(AssemblyProgress, ThrowingCallbackIsAnErrorNotACrash) {
  ContextPtr context = make_context();
  AssemblyPtr a = load_example(context.get(), kLongSearch);
  ProgressLog log;
  log.cancel_at = 1;
  log.throw_instead = true;
  tsep_query_options o = query_options(TSEP_QUERY_SEQUENCE);
  o.progress = log_progress;
  o.progress_user_data = &log;
  tsep_result* r = reinterpret_cast<tsep_result*>(context.get());
  EXPECT_EQ(tsep_assembly_check(&r, a.get(), &o), TSEP_ERROR_INTERNAL);
  EXPECT_EQ(r, nullptr);
  EXPECT_EQ(log.calls.size(), 1u);
  const std::string m = tsep_last_error_message();
  EXPECT_NE(m.find("progress callback"), std::string::npos) << m;
  EXPECT_NE(m.find("boom from the callback"), std::string::npos) << m;
}

TEST(AssemblyProgress, OlderStructsNeverReadTheCallback) {
  ContextPtr context = make_context();
  AssemblyPtr a = load_example(context.get(), kLongSearch);
  ProgressLog log;
  log.cancel_at = 1;
  // A 0.2 client's struct ends after reduction; one that ends inside the pointer is no better.
  for (size_t size : {offsetof(tsep_query_options, reduction) + sizeof(int32_t),
                      offsetof(tsep_query_options, progress) + 1}) {
    SCOPED_TRACE(size);
    tsep_query_options o = query_options(TSEP_QUERY_SEQUENCE);
    o.time_limit = 0.5;
    o.progress = log_progress;
    o.progress_user_data = &log;
    o.struct_size = size;
    QueryResultPtr r = run_query(a.get(), o);
    EXPECT_EQ(
        text_of([&](size_t* l, char* b, size_t c) { return tsep_result_reason(l, b, c, r.get()); }),
        "time_limit");
  }
  EXPECT_TRUE(log.calls.empty());
}

TEST(AssemblyArguments, NodeAccessorsCheckTheirArguments) {
  ContextPtr context = make_context();
  AssemblyPtr a = block_on_table(context.get());
  QueryResultPtr r = run_query(a.get(), TSEP_QUERY_DISASSEMBLE);
  ASSERT_EQ(int_of(tsep_result_node_count, r.get()), 3);
  int32_t i32 = -7;
  size_t len = 0;
  char buf[8];
  int32_t ibuf[2];
  double dbuf[2];
  tsep_node_info info{};
  info.struct_size = sizeof info;

  EXPECT_INVALID(tsep_result_node_count(nullptr, r.get()));
  EXPECT_INVALID(tsep_result_node_count(&i32, nullptr));
  EXPECT_INVALID(tsep_result_node_info(nullptr, r.get(), 0));
  EXPECT_INVALID(tsep_result_node_info(&info, nullptr, 0));
  EXPECT_INVALID(tsep_result_node_info(&info, r.get(), -1));
  EXPECT_INVALID(tsep_result_node_info(&info, r.get(), 3));
  EXPECT_INVALID(tsep_result_node_child(nullptr, r.get(), 0, 0));
  EXPECT_INVALID(tsep_result_node_child(&i32, nullptr, 0, 0));
  EXPECT_INVALID(tsep_result_node_child(&i32, r.get(), 3, 0));
  EXPECT_INVALID(tsep_result_node_child(&i32, r.get(), 0, 2));
  EXPECT_INVALID(tsep_result_node_child(&i32, r.get(), 1, 0));  // a leaf
  // (count-then-fill stores the count before it checks the capacity: a separate variable.)
  int32_t count = -1;
  EXPECT_INVALID(tsep_result_node_parts(nullptr, ibuf, 2, r.get(), 0));
  EXPECT_INVALID(tsep_result_node_parts(&count, ibuf, 2, nullptr, 0));
  EXPECT_INVALID(tsep_result_node_parts(&count, ibuf, 2, r.get(), 3));
  EXPECT_INVALID(tsep_result_node_parts(&count, ibuf, -1, r.get(), 0));
  EXPECT_INVALID(tsep_result_node_group(nullptr, ibuf, 2, r.get(), 0, 0));
  EXPECT_INVALID(tsep_result_node_group(&count, ibuf, 2, nullptr, 0, 0));
  EXPECT_INVALID(tsep_result_node_group(&count, ibuf, 2, r.get(), -1, 0));
  EXPECT_INVALID(tsep_result_node_group(&count, ibuf, 2, r.get(), 0, 2));
  EXPECT_INVALID(tsep_result_node_reason(nullptr, buf, sizeof buf, r.get(), 0));
  EXPECT_INVALID(tsep_result_node_reason(&len, buf, sizeof buf, nullptr, 0));
  EXPECT_INVALID(tsep_result_node_reason(&len, buf, sizeof buf, r.get(), 3));
  EXPECT_INVALID(tsep_result_node_step_move_count(nullptr, r.get(), 0, 0));
  EXPECT_INVALID(tsep_result_node_step_move_count(&i32, nullptr, 0, 0));
  EXPECT_INVALID(tsep_result_node_step_move_count(&i32, r.get(), 3, 0));
  EXPECT_INVALID(tsep_result_node_step_move_count(&i32, r.get(), 1, 0));  // a leaf: no steps
  EXPECT_INVALID(tsep_result_node_step_move(nullptr, dbuf, 2, r.get(), 0, 0, 0));
  EXPECT_INVALID(tsep_result_node_step_move(&i32, dbuf, 2, nullptr, 0, 0, 0));
  EXPECT_INVALID(tsep_result_node_step_move(&i32, dbuf, 2, r.get(), 3, 0, 0));
  EXPECT_INVALID(tsep_result_node_step_move(&i32, dbuf, 2, r.get(), 0, 1, 0));
  EXPECT_INVALID(tsep_result_node_step_move(&i32, dbuf, 2, r.get(), 0, 0, 1));
  EXPECT_INVALID(tsep_result_node_step_move(&i32, dbuf, -1, r.get(), 0, 0, 0));
  EXPECT_EQ(i32, -7) << "nothing written by a failing call";

  // Count-then-fill: too small a buffer writes nothing.
  int32_t n = -1;
  int32_t one[1] = {77};
  EXPECT_EQ(tsep_result_node_parts(&n, one, 1, r.get(), 0), TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(n, 2);
  EXPECT_EQ(one[0], 77);
  double t1[1] = {42.0};
  EXPECT_EQ(tsep_result_node_step_move(&i32, t1, 1, r.get(), 0, 0, 0), TSEP_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(i32, -7);
  EXPECT_EQ(t1[0], 42.0);
  ASSERT_EQ(tsep_result_node_step_move(&i32, nullptr, 0, r.get(), 0, 0, 0), TSEP_OK);
  EXPECT_EQ(i32, 1);  // the block; the table is fixed

  // struct_size: too small is an error; an older, shorter struct gets only its own fields.
  info.struct_size = 0;
  EXPECT_EQ(tsep_result_node_info(&info, r.get(), 0), TSEP_ERROR_STRUCT_SIZE);
  std::memset(&info, 0xab, sizeof info);
  info.struct_size = offsetof(tsep_node_info, verdict) + sizeof info.verdict;
  ASSERT_EQ(tsep_result_node_info(&info, r.get(), 2), TSEP_OK);
  EXPECT_EQ(info.parent, 0);
  EXPECT_EQ(info.verdict, TSEP_VERDICT_SEPARABLE);
  tsep_node_info untouched;
  std::memset(&untouched, 0xab, sizeof untouched);
  EXPECT_EQ(info.part_count, untouched.part_count);
  EXPECT_EQ(info.step_count, untouched.step_count);

  // A result without a tree: no nodes, and node 0 does not exist.
  QueryResultPtr single = run_query(a.get(), TSEP_QUERY_SINGLE);
  EXPECT_EQ(int_of(tsep_result_node_count, single.get()), 0);
  info.struct_size = sizeof info;
  EXPECT_INVALID(tsep_result_node_info(&info, single.get(), 0));
}

// The search options reach the search: decoupling proves the 8 holes stuck in a few cells,
// one search over all parts runs into the cell budget; every order, reduction and engine gives
// the same verdict, with a verified plan.
TEST(AssemblySearchOptions, ChangeTheWorkNotTheVerdict) {
  ContextPtr context = make_context();
  AssemblyPtr holes = load_example(context.get(), "boxes_in_slots_8_holes");
  tsep_query_options o = query_options(TSEP_QUERY_SEQUENCE);
  o.max_cells = 2000;
  QueryResultPtr split = run_query(holes.get(), o);
  EXPECT_EQ(int_of(tsep_result_verdict, split.get()), TSEP_VERDICT_NOT_SEPARABLE);
  tsep_result_stats stats{};
  stats.struct_size = sizeof stats;
  ASSERT_EQ(tsep_result_get_stats(&stats, split.get()), TSEP_OK);
  EXPECT_LT(stats.cells, 100);
  EXPECT_EQ(stats.subproblems, 8);  // one per hole: {container, box}
  o.decouple = 0;
  QueryResultPtr whole = run_query(holes.get(), o);
  EXPECT_EQ(int_of(tsep_result_verdict, whole.get()), TSEP_VERDICT_UNDECIDED);
  ASSERT_EQ(tsep_result_get_stats(&stats, whole.get()), TSEP_OK);
  EXPECT_EQ(stats.subproblems, 0);

  AssemblyPtr lock = load_example(context.get(), "lock_bolt_removable");
  for (int32_t order = TSEP_ORDER_DEPTH_FIRST; order <= TSEP_ORDER_ACTIVE; ++order) {
    for (int32_t reduction :
         {TSEP_DNODE_REDUCTION_AUTO, TSEP_DNODE_REDUCTION_NONE, TSEP_DNODE_REDUCTION_TRIPLES}) {
      for (int32_t difference : {0, 1}) {
        SCOPED_TRACE(std::to_string(order) + " " + std::to_string(reduction) + " " +
                     std::to_string(difference));
        tsep_query_options p = query_options(TSEP_QUERY_SEQUENCE);
        p.order = order;
        p.dnode_reduction = reduction;
        p.difference_constraints = difference;
        QueryResultPtr r = run_query(lock.get(), p);
        EXPECT_EQ(int_of(tsep_result_verdict, r.get()), TSEP_VERDICT_SEPARABLE);
        EXPECT_EQ(int_of(tsep_result_verified, r.get()), 1);
      }
    }
  }
}

// Precedence: the lock can never leave, so "lock before bolt" keeps the bolt in; "bolt before
// lock" lets the bolt leave alone; single refuses constraints it could not honour.
TEST(AssemblySearchOptions, BeforeConstrainsTheOrder) {
  ContextPtr context = make_context();
  AssemblyPtr lock = load_example(context.get(), "lock_bolt_removable");  // container, lock, bolt
  const int32_t lock_first[2] = {1, 2};
  const int32_t bolt_first[2] = {2, 1};
  tsep_query_options o = query_options(TSEP_QUERY_SEQUENCE);
  o.before_parts = lock_first;
  o.before_count = 1;
  QueryResultPtr stuck = run_query(lock.get(), o);
  EXPECT_EQ(int_of(tsep_result_verdict, stuck.get()), TSEP_VERDICT_NOT_SEPARABLE);
  o.before_parts = bolt_first;
  QueryResultPtr free = run_query(lock.get(), o);
  EXPECT_EQ(int_of(tsep_result_verdict, free.get()), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_verified, free.get()), 1);
  o.query = TSEP_QUERY_SINGLE;
  tsep_result* r = nullptr;
  EXPECT_EQ(tsep_assembly_check(&r, lock.get(), &o), TSEP_ERROR_UNSUPPORTED);
  EXPECT_EQ(r, nullptr);
}

TEST(AssemblySearchOptions, MaxGroupsBoundsEveryStep) {
  ContextPtr context = make_context();
  // two_hands: A and B must move at once; with one group per step no motion can even start
  // (not separable within the bound), with two groups per step they come apart.
  AssemblyPtr a = load_example(context.get(), "two_hands");
  tsep_query_options o = query_options(TSEP_QUERY_SEQUENCE);
  o.max_groups = 1;
  QueryResultPtr one = run_query(a.get(), o);
  EXPECT_EQ(int_of(tsep_result_verdict, one.get()), TSEP_VERDICT_NOT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_step_count, one.get()), 0);
  o.max_groups = 2;
  QueryResultPtr two = run_query(a.get(), o);
  EXPECT_EQ(int_of(tsep_result_verdict, two.get()), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_verified, two.get()), 1);
  // oneshot: the fewest hands of fig2_2_three_hands are 3 (proven), so 2 is not enough.
  AssemblyPtr three = load_example(context.get(), "fig2_2_three_hands");
  o = query_options(TSEP_QUERY_ONESHOT);
  o.max_groups = 2;
  EXPECT_EQ(int_of(tsep_result_verdict, run_query(three.get(), o).get()),
            TSEP_VERDICT_NOT_SEPARABLE);
}

// ---- Load options: problem and solution of a BurrTools puzzle (added in 0.2) -----------------

const std::string kPuzzles = TSEP_PUZZLES_DIR;
const std::string kSixBurrs = kPuzzles + "/SolidSixPieceBurrs.xmpuzzle";

std::vector<std::string> part_names_of(const tsep_assembly* a) {
  std::vector<std::string> names;
  for (int32_t i = 0; i < part_count_of(a); ++i) names.push_back(part_name_of(a, i));
  return names;
}

int32_t file_format_of(const tsep_assembly* a) {
  int32_t f = -12345;
  EXPECT_EQ(tsep_assembly_file_format(&f, a), TSEP_OK) << tsep_last_error_message();
  return f;
}

tsep_load_options load_options(int32_t problem, int32_t solution) {
  tsep_load_options o;
  EXPECT_EQ(tsep_load_options_init(&o, sizeof o), TSEP_OK);
  o.problem = problem;
  o.solution = solution;
  return o;
}

AssemblyPtr load_v2(tsep_context* context, const std::string& path,
                    const tsep_load_options* options) {
  tsep_assembly* raw = nullptr;
  EXPECT_EQ(tsep_assembly_load_file_v2(&raw, context, path.c_str(), options), TSEP_OK)
      << tsep_last_error_message();
  return AssemblyPtr(raw);
}

TEST(AssemblyLoadOptions, InitSetsSizeAndDefaults) {
  tsep_load_options options;
  std::memset(&options, 0xab, sizeof options);
  ASSERT_EQ(tsep_load_options_init(&options, sizeof options), TSEP_OK);
  EXPECT_EQ(options.struct_size, sizeof(tsep_load_options));
  EXPECT_EQ(options.problem, 0);
  EXPECT_EQ(options.solution, 0);

  // An older client's struct that ends after struct_size: nothing past it is written.
  struct {
    size_t struct_size;
    unsigned char guard[sizeof(tsep_load_options)];
  } old_client;
  std::memset(&old_client, 0xab, sizeof old_client);
  auto* as_options = reinterpret_cast<tsep_load_options*>(&old_client);
  ASSERT_EQ(tsep_load_options_init(as_options, sizeof(size_t)), TSEP_OK);
  EXPECT_EQ(old_client.struct_size, sizeof(size_t));
  for (unsigned char b : old_client.guard) ASSERT_EQ(b, 0xab);
  EXPECT_EQ(tsep_load_options_init(&options, 1), TSEP_ERROR_STRUCT_SIZE);
  EXPECT_NE(std::string(tsep_last_error_message()).find("tsep_load_options_init"),
            std::string::npos);
  EXPECT_INVALID(tsep_load_options_init(nullptr, sizeof(tsep_load_options)));
}

TEST(AssemblyLoadOptions, ArgumentsAreChecked) {
  ContextPtr context = make_context();
  tsep_load_options options = load_options(0, 0);
  tsep_assembly* out = reinterpret_cast<tsep_assembly*>(&context);  // must become NULL
  const char* path = kSixBurrs.c_str();

  EXPECT_INVALID(tsep_assembly_load_file_v2(nullptr, context.get(), path, &options));
  EXPECT_INVALID(tsep_assembly_load_file_v2(&out, nullptr, path, &options));
  EXPECT_EQ(out, nullptr);  // outputs are cleared on failure
  EXPECT_INVALID(tsep_assembly_load_file_v2(&out, context.get(), nullptr, &options));
  int32_t format = -1;
  EXPECT_INVALID(tsep_assembly_file_format(nullptr, nullptr));
  EXPECT_INVALID(tsep_assembly_file_format(&format, nullptr));
  EXPECT_EQ(format, -1);

  // Negative indices are a misuse of the call, whatever the file holds; the message names the
  // field.
  for (const tsep_load_options& bad :
       {load_options(-1, 0), load_options(0, -1), load_options(INT32_MIN, INT32_MIN)}) {
    out = reinterpret_cast<tsep_assembly*>(&context);
    EXPECT_INVALID(tsep_assembly_load_file_v2(&out, context.get(), path, &bad));
    EXPECT_EQ(out, nullptr);
    EXPECT_NE(std::string(tsep_last_error_message()).find(bad.problem < 0 ? "problem" : "solution"),
              std::string::npos)
        << tsep_last_error_message();
  }

  // struct_size: 0 (not initialised) and a struct that ends before solution are refused; a
  // newer client's larger struct is accepted.
  options.struct_size = 0;
  EXPECT_EQ(tsep_assembly_load_file_v2(&out, context.get(), path, &options),
            TSEP_ERROR_STRUCT_SIZE);
  EXPECT_EQ(out, nullptr);
  EXPECT_NE(std::string(tsep_last_error_message()).find("tsep_load_options_init"),
            std::string::npos);
  options.struct_size = offsetof(tsep_load_options, solution);
  EXPECT_EQ(tsep_assembly_load_file_v2(&out, context.get(), path, &options),
            TSEP_ERROR_STRUCT_SIZE);
  options = load_options(0, 7);
  options.struct_size = sizeof options + 64;
  AssemblyPtr larger = load_v2(context.get(), kSixBurrs, &options);
  const tsep_load_options seven = load_options(0, 7);
  EXPECT_EQ(part_names_of(larger.get()),
            part_names_of(load_v2(context.get(), kSixBurrs, &seven).get()));
}

// SolidSixPieceBurrs has one problem with 314 stored solutions; its piece ranges make solutions
// use different shapes, so the part names tell the solutions apart (tests/core/puzzle_io_test.cpp
// checks the voxels).
TEST(AssemblyLoadOptions, ProblemAndSolutionOfABurrToolsPuzzle) {
  ContextPtr context = make_context();
  const std::vector<std::string> solution0{"S13", "S14", "S14#2", "S18", "S22", "S22#2"};
  const std::vector<std::string> solution7{"S4", "S6", "S17", "S19", "S21", "S22"};

  // NULL options and the defaults are problem 0, solution 0: what tsep_assembly_load_file reads.
  AssemblyPtr by_null = load_v2(context.get(), kSixBurrs, nullptr);
  const tsep_load_options first = load_options(0, 0);
  AssemblyPtr by_default = load_v2(context.get(), kSixBurrs, &first);
  tsep_assembly* raw = nullptr;
  ASSERT_EQ(tsep_assembly_load_file(&raw, context.get(), kSixBurrs.c_str()), TSEP_OK);
  AssemblyPtr by_v1(raw);
  EXPECT_EQ(part_names_of(by_null.get()), solution0);
  EXPECT_EQ(part_names_of(by_default.get()), solution0);
  EXPECT_EQ(part_names_of(by_v1.get()), solution0);

  const tsep_load_options seventh = load_options(0, 7);
  AssemblyPtr s7 = load_v2(context.get(), kSixBurrs, &seventh);
  int32_t d = 0;
  ASSERT_EQ(tsep_assembly_dimension(&d, s7.get()), TSEP_OK);
  EXPECT_EQ(d, 3);
  EXPECT_EQ(part_names_of(s7.get()), solution7);
  int32_t index = -1;
  ASSERT_EQ(tsep_assembly_find_part(&index, s7.get(), "S17"), TSEP_OK);
  EXPECT_EQ(index, 2);
  ASSERT_EQ(tsep_assembly_find_part(&index, s7.get(), "S13"), TSEP_OK);
  EXPECT_EQ(index, -1);  // solution 7 does not use shape 13
  EXPECT_EQ(file_format_of(s7.get()), TSEP_FILE_FORMAT_BURRTOOLS);

  // The last stored solution is there; one beyond is bad input whose message says how many
  // there are (the reader's, naming the file).
  const tsep_load_options last = load_options(0, 313);
  EXPECT_EQ(part_count_of(load_v2(context.get(), kSixBurrs, &last).get()), 6);
  struct Case {
    tsep_load_options options;
    const char* needle;
  };
  const Case out_of_range[] = {
      {load_options(0, 314), "solution 314 does not exist: problem 0 has 314 stored solutions"},
      {load_options(1, 0), "problem 1 does not exist"},
      {load_options(0, INT32_MAX), "does not exist"},
  };
  for (const Case& c : out_of_range) {
    SCOPED_TRACE(c.needle);
    raw = reinterpret_cast<tsep_assembly*>(context.get());
    EXPECT_EQ(tsep_assembly_load_file_v2(&raw, context.get(), kSixBurrs.c_str(), &c.options),
              TSEP_ERROR_BAD_INPUT);
    EXPECT_EQ(raw, nullptr);
    const std::string m = tsep_last_error_message();
    EXPECT_EQ(m.rfind(kSixBurrs + ": ", 0), 0u) << m;
    EXPECT_NE(m.find(c.needle), std::string::npos) << m;
  }
  // A missing file is still an I/O error, with options too.
  raw = nullptr;
  EXPECT_EQ(
      tsep_assembly_load_file_v2(&raw, context.get(), "/nonexistent/tsep/x.xmpuzzle", &seventh),
      TSEP_ERROR_IO);
  EXPECT_EQ(raw, nullptr);
}

// Formats with one configuration ignore the selection, as the C++ reader does; the format getter
// tells a client (the tsep command) whether its selection meant anything.
TEST(AssemblyLoadOptions, OtherFormatsHaveOneConfiguration) {
  ContextPtr context = make_context();
  const tsep_load_options seventh = load_options(2, 7);
  const std::string json = std::string(TSEP_EXAMPLES_DIR) + "/2d/block_on_table.json";
  AssemblyPtr a = load_v2(context.get(), json, &seventh);
  EXPECT_EQ(part_names_of(a.get()), (std::vector<std::string>{"table", "block"}));
  EXPECT_EQ(file_format_of(a.get()), TSEP_FILE_FORMAT_TSEP_ASSEMBLY);

  AssemblyPtr desia = load_v2(context.get(), kPuzzles + "/result_puz__Cube_4x4x4_K9.puz", &seventh);
  EXPECT_EQ(file_format_of(desia.get()), TSEP_FILE_FORMAT_DESIA);
  EXPECT_EQ(part_count_of(desia.get()), 9);
  EXPECT_EQ(part_name_of(desia.get(), 0).rfind("piece ", 0), 0u);

  tsep_assembly* raw = nullptr;
  ASSERT_EQ(tsep_assembly_load_json(&raw, context.get(), kContractExample), TSEP_OK);
  AssemblyPtr text(raw);
  EXPECT_EQ(file_format_of(text.get()), TSEP_FILE_FORMAT_TSEP_ASSEMBLY);
  EXPECT_EQ(file_format_of(make_assembly(context.get(), 3).get()), TSEP_FILE_FORMAT_NONE);
}

}  // namespace

// ---- STEP and BREP files through libtsep_occt (docs/step.md) ------------------------------

#ifdef TSEP_CAD_DATA_DIR
std::string part_path_of(const tsep_assembly* a, int32_t i) {
  return text_of(
      [&](size_t* l, char* b, size_t c) { return tsep_assembly_part_path(l, b, c, a, i); });
}

TEST(CadFiles, As1ThroughTheAdapter) {
  int32_t available = -1;
  const std::string text =
      text_of([&](size_t* l, char* b, size_t c) { return tsep_cad_support(&available, l, b, c); });
  ASSERT_EQ(available, 1) << text;
  EXPECT_EQ(text.rfind("OpenCASCADE ", 0), 0U) << text;

  ContextPtr context = make_context();
  tsep_load_options options = load_options(0, 0);
  EXPECT_EQ(options.deflection, 0.0);
  EXPECT_EQ(options.rigid_subassemblies, 0);
  const std::string path = std::string(TSEP_CAD_DATA_DIR) + "/as1-tu-203.stp";
  AssemblyPtr a = load_v2(context.get(), path, &options);
  ASSERT_TRUE(a);
  EXPECT_EQ(file_format_of(a.get()), TSEP_FILE_FORMAT_STEP);
  int32_t parts = 0, dimension = 0;
  ASSERT_EQ(tsep_assembly_part_count(&parts, a.get()), TSEP_OK);
  ASSERT_EQ(tsep_assembly_dimension(&dimension, a.get()), TSEP_OK);
  EXPECT_EQ(parts, 18);
  EXPECT_EQ(dimension, 3);
  tsep_cad_info info{};
  info.struct_size = sizeof info;
  ASSERT_EQ(tsep_assembly_cad_info(&info, a.get()), TSEP_OK) << tsep_last_error_message();
  EXPECT_GT(info.deflection, 0.0);
  EXPECT_EQ(info.tolerance, 2.0 * info.deflection + std::ldexp(1.0, -9));
  EXPECT_EQ(info.rigid_subassemblies, 0);
  // Every part has an instance path through the tree; its last component ends the name.
  for (int32_t i = 0; i < parts; ++i) {
    const std::string p = part_path_of(a.get(), i);
    EXPECT_NE(p.find('/'), std::string::npos) << p;
  }
  EXPECT_EQ(text_of([&](size_t* l, char* b, size_t c) {
              return tsep_assembly_file_units(l, b, c, a.get());
            }),
            "mm");

  // Rigid sub-assemblies: fewer parts, and the flag is reported.
  options.rigid_subassemblies = 1;
  AssemblyPtr rigid = load_v2(context.get(), path, &options);
  ASSERT_TRUE(rigid);
  int32_t rigid_parts = 0;
  ASSERT_EQ(tsep_assembly_part_count(&rigid_parts, rigid.get()), TSEP_OK);
  EXPECT_LT(rigid_parts, parts);
  ASSERT_EQ(tsep_assembly_cad_info(&info, rigid.get()), TSEP_OK);
  EXPECT_EQ(info.rigid_subassemblies, 1);

  // Misuse.
  tsep_assembly* raw = nullptr;
  options.rigid_subassemblies = 2;
  EXPECT_INVALID(tsep_assembly_load_file_v2(&raw, context.get(), path.c_str(), &options));
  options.rigid_subassemblies = 0;
  options.deflection = std::nan("");
  EXPECT_INVALID(tsep_assembly_load_file_v2(&raw, context.get(), path.c_str(), &options));
  info.struct_size = 1;
  EXPECT_EQ(tsep_assembly_cad_info(&info, a.get()), TSEP_ERROR_STRUCT_SIZE);
}

// Small models are meshed at their own scale (docs/step.md): the vertex grid is 2^-6 of the
// deflection when that is finer than 2^-10 mm, and the automatic deflection goes down to 1e-6 mm.
// Both files were refused before, for zero-area triangles and a self-intersection the coarse
// grid made, and for a solid it snapped flat.
TEST(CadFiles, SmallModelsAreMeshedAtTheirScale) {
  ContextPtr context = make_context();
  struct Case {
    const char* file;
    double deflection;      // asked for; 0: automatic
    double max_deflection;  // of the one used
    const char* moving;
  };
  // The capacitor at 0.02 mm (its automatic 0.008 mm meshes the same way, slower): with the
  // grid of 2^-10 mm it intersected itself there.
  for (const Case& c : {Case{"C_Elec_3x5.4.step", 0.02, 0.021, "C_Elec_3x54#2"},
                        Case{"brl-cad_test.brep", 0.0, 1e-5, "solid2"}}) {
    const std::string path = std::string(TSEP_CAD_DATA_DIR) + "/" + c.file;
    tsep_load_options options = load_options(0, 0);
    options.deflection = c.deflection;
    AssemblyPtr a = load_v2(context.get(), path, &options);
    ASSERT_TRUE(a) << c.file;
    int32_t parts = 0;
    ASSERT_EQ(tsep_assembly_part_count(&parts, a.get()), TSEP_OK);
    EXPECT_EQ(parts, 2) << c.file;
    tsep_cad_info info{};
    info.struct_size = sizeof info;
    ASSERT_EQ(tsep_assembly_cad_info(&info, a.get()), TSEP_OK) << tsep_last_error_message();
    EXPECT_GT(info.deflection, 0.0) << c.file;
    EXPECT_LT(info.deflection, c.max_deflection) << c.file;
    const int bits = std::clamp(6 - std::ilogb(info.deflection), 10, 60);
    EXPECT_GT(bits, 10) << c.file;
    EXPECT_EQ(info.tolerance, 2.0 * info.deflection + std::ldexp(2.0, -bits)) << c.file;
    const QueryResultPtr result = run_query(a.get(), TSEP_QUERY_SINGLE);
    ASSERT_TRUE(result) << c.file;
    int32_t verdict = -1, verified = 0, moves = 0, part = -1;
    ASSERT_EQ(tsep_result_verdict(&verdict, result.get()), TSEP_OK);
    ASSERT_EQ(tsep_result_verified(&verified, result.get()), TSEP_OK);
    EXPECT_EQ(verdict, TSEP_VERDICT_SEPARABLE) << c.file;
    EXPECT_EQ(verified, 1) << c.file;
    ASSERT_EQ(tsep_result_step_move_count(&moves, result.get(), 0), TSEP_OK);
    ASSERT_EQ(moves, 1) << c.file;
    ASSERT_EQ(tsep_result_step_move(&part, nullptr, 0, result.get(), 0, 0), TSEP_OK);
    EXPECT_EQ(part, 1) << c.file;
    EXPECT_EQ(text_of([&](size_t* l, char* b, size_t n) {
                return tsep_assembly_part_name(l, b, n, a.get(), part);
              }),
              c.moving);
  }
}

TEST(CadFiles, OverlapsAreBadInputAndOtherAssembliesHaveNoCadModel) {
  ContextPtr context = make_context();
  tsep_assembly* raw = nullptr;
  const std::string motor = std::string(TSEP_CAD_DATA_DIR) + "/Motor-c.brep";
  EXPECT_EQ(tsep_assembly_load_file(&raw, context.get(), motor.c_str()), TSEP_ERROR_BAD_INPUT);
  EXPECT_EQ(raw, nullptr);
  const std::string message = tsep_last_error_message();
  EXPECT_NE(message.find("\"solid5\" and \"solid14\""), std::string::npos) << message;

  const std::string json = std::string(TSEP_EXAMPLES_DIR) + "/2d/block_on_table.json";
  AssemblyPtr a = load_v2(context.get(), json, nullptr);
  tsep_cad_info info{};
  info.struct_size = sizeof info;
  EXPECT_INVALID(tsep_assembly_cad_info(&info, a.get()));
  EXPECT_EQ(part_path_of(a.get(), 0), "table");
  const QueryResultPtr result = run_query(a.get(), TSEP_QUERY_SINGLE);
  ASSERT_TRUE(result);
  EXPECT_EQ(tsep_result_write_exploded_step(result.get(), "/tmp/never.step"),
            TSEP_ERROR_UNSUPPORTED);
  EXPECT_INVALID(tsep_result_write_exploded_step(nullptr, "/tmp/never.step"));
  EXPECT_INVALID(tsep_result_write_exploded_step(result.get(), nullptr));
}
#endif

// ---- 3D mesh parts built through the C ABI ---------------------------------------------------

// The 8 corners and 12 outward triangles of the box [x0, x0 + 1] x [0, 1] x [0, 1].
void add_cube(tsep_assembly* a, const char* name, double x0, int32_t expect = TSEP_OK) {
  std::vector<double> xyz;
  for (int v = 0; v < 8; ++v) {
    xyz.push_back(x0 + (v & 1));
    xyz.push_back((v >> 1) & 1);
    xyz.push_back((v >> 2) & 1);
  }
  const std::vector<int32_t> tri = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                    2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  EXPECT_EQ(tsep_assembly_add_mesh_part(a, name, 0, 8, xyz.data(), 12, tri.data()), expect)
      << tsep_last_error_message();
}

TEST(MeshParts, TwoTouchingCubesComeApartAwayFromTheirCommonFace) {
  ContextPtr context = make_context();
  tsep_assembly* raw = nullptr;
  ASSERT_EQ(tsep_assembly_create(&raw, context.get(), 3), TSEP_OK);
  AssemblyPtr a(raw);
  add_cube(a.get(), "left", 0.0);
  add_cube(a.get(), "right", 1.0);
  const QueryResultPtr result = run_query(a.get(), TSEP_QUERY_SINGLE);
  ASSERT_TRUE(result);
  const tsep_result* r = result.get();
  int32_t verdict = -1, verified = 0, moves = 0;
  ASSERT_EQ(tsep_result_verdict(&verdict, r), TSEP_OK);
  ASSERT_EQ(tsep_result_verified(&verified, r), TSEP_OK);
  EXPECT_EQ(verdict, TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(verified, 1);
  ASSERT_EQ(tsep_result_step_move_count(&moves, r, 0), TSEP_OK);
  ASSERT_EQ(moves, 1);
  int32_t part = -1;
  double t[3] = {0, 0, 0};
  ASSERT_EQ(tsep_result_step_move(&part, t, 3, r, 0, 0), TSEP_OK);
  // The first part is held still; the other leaves without entering it: x never decreases.
  EXPECT_EQ(part, 1);
  EXPECT_GE(t[0], 0.0);
  EXPECT_GT(t[0] * t[0] + t[1] * t[1] + t[2] * t[2], 0.0);
}

TEST(MeshParts, ArgumentsAndGeometryAreChecked) {
  ContextPtr context = make_context();
  tsep_assembly* raw = nullptr;
  ASSERT_EQ(tsep_assembly_create(&raw, context.get(), 3), TSEP_OK);
  AssemblyPtr a(raw);
  const double xyz[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const int32_t tri[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  const int32_t bad[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 4};
  EXPECT_INVALID(tsep_assembly_add_mesh_part(a.get(), "t", 0, 4, nullptr, 4, tri));
  EXPECT_INVALID(tsep_assembly_add_mesh_part(a.get(), "t", 0, 4, xyz, 4, nullptr));
  EXPECT_INVALID(tsep_assembly_add_mesh_part(a.get(), "t", 0, -1, xyz, 4, tri));
  EXPECT_INVALID(tsep_assembly_add_mesh_part(a.get(), "t", 2, 4, xyz, 4, tri));
  EXPECT_EQ(tsep_assembly_add_mesh_part(a.get(), "t", 0, 4, xyz, 4, bad), TSEP_ERROR_BAD_INPUT);
  EXPECT_NE(std::string(tsep_last_error_message()).find("\"t\""), std::string::npos)
      << tsep_last_error_message();
  const double nan_xyz[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, std::nan("")};
  EXPECT_EQ(tsep_assembly_add_mesh_part(a.get(), "t", 0, 4, nan_xyz, 4, tri), TSEP_ERROR_BAD_INPUT);
  int32_t parts = -1;
  ASSERT_EQ(tsep_assembly_part_count(&parts, a.get()), TSEP_OK);
  EXPECT_EQ(parts, 0);  // rejected parts leave the assembly as it was
  EXPECT_EQ(tsep_assembly_add_mesh_part(a.get(), "t", 0, 4, xyz, 4, tri), TSEP_OK)
      << tsep_last_error_message();
  tsep_assembly* flat = nullptr;
  ASSERT_EQ(tsep_assembly_create(&flat, context.get(), 2), TSEP_OK);
  AssemblyPtr plane(flat);
  EXPECT_INVALID(tsep_assembly_add_mesh_part(plane.get(), "t", 0, 4, xyz, 4, tri));
}

// ---- 3D convex-piece parts built through the C ABI -------------------------------------------

TEST(ConvexParts, WedgeOnASlopeSlidesOnlyAlongOrAwayFromIt) {
  // A fixed ramp (one convex piece: the prism under the plane z = x over [0,2] x [0,1]) and a
  // block resting on its slope made of two convex pieces (an upper box and a wedge filling the
  // gap down to the slope). The block leaves the ramp along a direction that does not go into
  // the slope: n . t >= 0 for the slope's outward normal n = (-1, 0, 1).
  ContextPtr context = make_context();
  tsep_assembly* raw = nullptr;
  ASSERT_EQ(tsep_assembly_create(&raw, context.get(), 3), TSEP_OK);
  AssemblyPtr a(raw);
  const int32_t ramp_counts[1] = {6};
  const double ramp[18] = {0, 0, 0, 2, 0, 0, 2, 0, 2, 0, 1, 0, 2, 1, 0, 2, 1, 2};
  ASSERT_EQ(tsep_assembly_add_convex_part(a.get(), "ramp", 1, 1, ramp_counts, ramp), TSEP_OK)
      << tsep_last_error_message();
  // Wedge: between z = x and z = 1.5 over x in [0.5, 1.5]; box above it up to z = 2.
  const int32_t block_counts[2] = {6, 8};
  const double block[42] = {0.5, 0, 0.5, 0.5, 0, 1.5, 1.5, 0, 1.5,               // wedge at y = 0
                            0.5, 1, 0.5, 0.5, 1, 1.5, 1.5, 1, 1.5,               // and at y = 1
                            0.5, 0, 1.5, 1.5, 0, 1.5, 0.5, 1, 1.5, 1.5, 1, 1.5,  // box bottom
                            0.5, 0, 2,   1.5, 0, 2,   0.5, 1, 2,   1.5, 1, 2};   // box top
  ASSERT_EQ(tsep_assembly_add_convex_part(a.get(), "block", 0, 2, block_counts, block), TSEP_OK)
      << tsep_last_error_message();
  const QueryResultPtr result = run_query(a.get(), TSEP_QUERY_SINGLE);
  ASSERT_TRUE(result) << tsep_last_error_message();
  const tsep_result* r = result.get();
  EXPECT_EQ(int_of(tsep_result_verdict, r), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_verified, r), 1);
  int32_t part = -1;
  double t[3] = {0, 0, 0};
  ASSERT_EQ(tsep_result_step_move(&part, t, 3, r, 0, 0), TSEP_OK);
  EXPECT_EQ(part, 1);
  EXPECT_GE(-t[0] + t[2], 0.0) << "into the slope";
  EXPECT_GT(t[0] * t[0] + t[1] * t[1] + t[2] * t[2], 0.0);
  // The same block pushed 0.25 into the ramp overlaps it: bad input naming both.
  tsep_assembly* raw2 = nullptr;
  ASSERT_EQ(tsep_assembly_create(&raw2, context.get(), 3), TSEP_OK);
  AssemblyPtr sunk(raw2);
  ASSERT_EQ(tsep_assembly_add_convex_part(sunk.get(), "ramp", 1, 1, ramp_counts, ramp), TSEP_OK);
  double lower[42];
  for (int k = 0; k < 42; ++k) lower[k] = block[k] - (k % 3 == 2 ? 0.25 : 0.0);
  ASSERT_EQ(tsep_assembly_add_convex_part(sunk.get(), "block", 0, 2, block_counts, lower), TSEP_OK);
  tsep_query_options o = query_options(TSEP_QUERY_SINGLE);
  tsep_result* bad = nullptr;
  EXPECT_EQ(tsep_assembly_check(&bad, sunk.get(), &o), TSEP_ERROR_BAD_INPUT);
  EXPECT_EQ(bad, nullptr);
  const std::string message = tsep_last_error_message();
  EXPECT_NE(message.find("ramp"), std::string::npos) << message;
  EXPECT_NE(message.find("block"), std::string::npos) << message;
}

TEST(ConvexParts, ArgumentsAndGeometryAreChecked) {
  ContextPtr context = make_context();
  tsep_assembly* raw = nullptr;
  ASSERT_EQ(tsep_assembly_create(&raw, context.get(), 3), TSEP_OK);
  AssemblyPtr a(raw);
  const int32_t four[1] = {4}, three[1] = {3}, negative[1] = {-1};
  const double tet[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double nan_tet[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, std::nan("")};
  EXPECT_INVALID(tsep_assembly_add_convex_part(nullptr, "t", 0, 1, four, tet));
  EXPECT_INVALID(tsep_assembly_add_convex_part(a.get(), nullptr, 0, 1, four, tet));
  EXPECT_INVALID(tsep_assembly_add_convex_part(a.get(), "t", 0, 0, four, tet));
  EXPECT_INVALID(tsep_assembly_add_convex_part(a.get(), "t", 0, 1, nullptr, tet));
  EXPECT_INVALID(tsep_assembly_add_convex_part(a.get(), "t", 0, 1, four, nullptr));
  EXPECT_INVALID(tsep_assembly_add_convex_part(a.get(), "t", 0, 1, negative, tet));
  EXPECT_INVALID(tsep_assembly_add_convex_part(a.get(), "t", 2, 1, four, tet));
  EXPECT_EQ(tsep_assembly_add_convex_part(a.get(), "t", 0, 1, three, tet), TSEP_ERROR_BAD_INPUT);
  EXPECT_NE(std::string(tsep_last_error_message()).find("at least 4"), std::string::npos)
      << tsep_last_error_message();
  EXPECT_EQ(tsep_assembly_add_convex_part(a.get(), "t", 0, 1, four, nan_tet), TSEP_ERROR_BAD_INPUT);
  int32_t parts = -1;
  ASSERT_EQ(tsep_assembly_part_count(&parts, a.get()), TSEP_OK);
  EXPECT_EQ(parts, 0);  // rejected parts leave no trace
  EXPECT_EQ(tsep_assembly_add_convex_part(a.get(), "t", 0, 1, four, tet), TSEP_OK)
      << tsep_last_error_message();
  EXPECT_EQ(tsep_assembly_add_convex_part(a.get(), "t", 0, 1, four, tet), TSEP_ERROR_BAD_INPUT);
  tsep_assembly* flat = nullptr;
  ASSERT_EQ(tsep_assembly_create(&flat, context.get(), 2), TSEP_OK);
  AssemblyPtr plane(flat);
  EXPECT_INVALID(tsep_assembly_add_convex_part(plane.get(), "t", 0, 1, four, tet));
}

namespace {

std::vector<int32_t> blockers_of(const tsep_result* r, int32_t index, int32_t direction) {
  int32_t n = -1;
  EXPECT_EQ(tsep_result_axis_blockers(&n, nullptr, 0, r, index, direction), TSEP_OK)
      << tsep_last_error_message();
  std::vector<int32_t> parts(static_cast<size_t>(n));
  EXPECT_EQ(tsep_result_axis_blockers(&n, parts.data(), n, r, index, direction), TSEP_OK);
  return parts;
}

}  // namespace

TEST(AxisBlocking, TwoCubesStackedInAClosedTube) {
  // A tube closed at both ends (part 0) around two cubes stacked along z: nothing comes out, and
  // along each axis every part meets what the geometry puts in its way.
  ContextPtr context = make_context();
  tsep_assembly* raw = nullptr;
  ASSERT_EQ(tsep_assembly_create(&raw, context.get(), 3), TSEP_OK);
  AssemblyPtr a(raw);
  const double tube[36] = {0, 0, 0, 3, 3, 1, 0, 0, 5, 3, 3, 6, 0, 0, 1, 1, 3, 5,
                           2, 0, 1, 3, 3, 5, 1, 0, 1, 2, 1, 5, 1, 2, 1, 2, 3, 5};
  const double low[6] = {1, 1, 1, 2, 2, 3}, high[6] = {1, 1, 3, 2, 2, 5};
  ASSERT_EQ(tsep_assembly_add_boxes_part(a.get(), "tube", 0, 6, tube), TSEP_OK);
  ASSERT_EQ(tsep_assembly_add_boxes_part(a.get(), "low", 0, 1, low), TSEP_OK);
  ASSERT_EQ(tsep_assembly_add_boxes_part(a.get(), "high", 0, 1, high), TSEP_OK);
  const QueryResultPtr result = run_query(a.get(), TSEP_QUERY_SINGLE);
  ASSERT_TRUE(result);
  const tsep_result* r = result.get();
  EXPECT_EQ(int_of(tsep_result_verdict, r), TSEP_VERDICT_NOT_SEPARABLE);
  ASSERT_EQ(int_of(tsep_result_axis_blocking_count, r), 3);
  using V = std::vector<int32_t>;
  for (int32_t i = 0; i < 3; ++i) {
    int32_t part = -1;
    ASSERT_EQ(tsep_result_axis_blocking_part(&part, r, i), TSEP_OK);
    EXPECT_EQ(part, i);
  }
  for (int32_t d = 0; d < 6; ++d) {
    EXPECT_EQ(blockers_of(r, 0, d), (V{1, 2})) << "tube, direction " << d;
    // Sideways only the tube is in the way.
    if (d < 4) {
      EXPECT_EQ(blockers_of(r, 1, d), V{0}) << "low, direction " << d;
      EXPECT_EQ(blockers_of(r, 2, d), V{0}) << "high, direction " << d;
    }
  }
  EXPECT_EQ(blockers_of(r, 1, 4), (V{0, 2}));  // low upwards: high, then the tube's top
  EXPECT_EQ(blockers_of(r, 1, 5), V{0});
  EXPECT_EQ(blockers_of(r, 2, 4), V{0});
  EXPECT_EQ(blockers_of(r, 2, 5), (V{0, 1}));
  // Arguments.
  int32_t n = 0, part = 0;
  EXPECT_INVALID(tsep_result_axis_blocking_count(nullptr, r));
  EXPECT_INVALID(tsep_result_axis_blocking_count(&n, nullptr));
  EXPECT_INVALID(tsep_result_axis_blocking_part(&part, r, 3));
  EXPECT_INVALID(tsep_result_axis_blocking_part(nullptr, r, 0));
  EXPECT_INVALID(tsep_result_axis_blockers(&n, nullptr, 0, r, -1, 0));
  EXPECT_INVALID(tsep_result_axis_blockers(&n, nullptr, 0, r, 0, 6));
  EXPECT_INVALID(tsep_result_axis_blockers(nullptr, nullptr, 0, r, 0, 0));
  // A separable answer describes nothing.
  tsep_assembly* open_raw = nullptr;
  ASSERT_EQ(tsep_assembly_create(&open_raw, context.get(), 3), TSEP_OK);
  AssemblyPtr open(open_raw);
  ASSERT_EQ(tsep_assembly_add_boxes_part(open.get(), "low", 0, 1, low), TSEP_OK);
  ASSERT_EQ(tsep_assembly_add_boxes_part(open.get(), "high", 0, 1, high), TSEP_OK);
  const QueryResultPtr apart = run_query(open.get(), TSEP_QUERY_SINGLE);
  ASSERT_TRUE(apart);
  EXPECT_EQ(int_of(tsep_result_verdict, apart.get()), TSEP_VERDICT_SEPARABLE);
  EXPECT_EQ(int_of(tsep_result_axis_blocking_count, apart.get()), 0);
}
