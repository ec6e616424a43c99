// Tests of the C ABI (tsep.h) through the shared library only: what a C client sees.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <set>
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
                           TSEP_ERROR_INTERNAL};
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
  EXPECT_EQ(seen.count(tsep_status_string(-8)), 0u);
}

TEST(Status, ErrorCodesAreNegativeAndDistinct) {
  EXPECT_EQ(TSEP_OK, 0);
  const int32_t errors[] = {
      TSEP_ERROR_INVALID_ARGUMENT, TSEP_ERROR_STRUCT_SIZE, TSEP_ERROR_OUT_OF_MEMORY,
      TSEP_ERROR_BAD_INPUT,        TSEP_ERROR_IO,          TSEP_ERROR_BUFFER_TOO_SMALL,
      TSEP_ERROR_INTERNAL};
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

}  // namespace
