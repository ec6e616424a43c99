// Sequences of C ABI calls (docs/capi.md) chosen by the fuzzer's bytes: an assembly built part by
// part (boxes, polygons, meshes, convex pieces, with coordinates that are mostly small halves and
// sometimes NaN, infinite or huge, names that repeat or are empty), tolerances and pair rules,
// queries with small limits, and every accessor of the result with indices in and out of range.
// Asserted: every call returns TSEP_OK or a documented TSEP_ERROR_* with a one-line message, a
// query never returns TSEP_ERROR_INTERNAL (a plan that failed its verification), a result's
// verdict is one of the three, and nothing crashes, leaks or trips a sanitizer.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "tsep/tsep.h"

namespace {

[[noreturn]] void finding(const char* what, int32_t status) {
  std::fprintf(stderr, "fuzz_capi: %s: status %d (%s): %s\n", what, status,
               tsep_status_string(status), tsep_last_error_message());
  std::abort();
}

// TSEP_FUZZ_TRACE=1: every call and its numbers on stderr (%.17g), to rebuild a finding as a
// test.
bool tracing() {
  static const bool on = std::getenv("TSEP_FUZZ_TRACE") != nullptr;
  return on;
}

void trace(const char* format, ...) {
  if (!tracing()) return;
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
}

void trace_numbers(const char* what, const std::vector<double>& v) {
  trace("  %s:", what);
  for (const double x : v) trace(" %.17g", x);
  trace("\n");
}

// A status of a call that may fail on bad arguments: OK or a documented error with a message.
void expect_status(const char* what, int32_t status) {
  if (status == TSEP_OK) return;
  if (status == TSEP_ERROR_INTERNAL || status < TSEP_ERROR_UNSUPPORTED) finding(what, status);
  const char* m = tsep_last_error_message();
  if (m == nullptr || m[0] == '\0' || std::strchr(m, '\n') != nullptr) finding(what, status);
}

double coordinate(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 17)) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return in.ConsumeBool() ? HUGE_VAL : -HUGE_VAL;
    case 2:
      return in.ConsumeFloatingPoint<double>();  // anything, huge ones included
    case 3:
      return in.ConsumeFloatingPointInRange<double>(-16.0, 16.0);
    case 4:  // up to the largest magnitude accepted (1e30), and a little beyond
      return in.ConsumeFloatingPointInRange<double>(-1.5e30, 1.5e30);
    case 5:  // tiny, subnormals included
      return in.ConsumeFloatingPointInRange<double>(-1e-300, 1e-300);
    default:
      return 0.5 * in.ConsumeIntegralInRange<int>(-16, 16);
  }
}

std::string name(FuzzedDataProvider& in) {
  static const char* const kNames[] = {"a", "b", "c", "frame", "P", "", "a"};
  if (in.ConsumeBool()) return kNames[in.ConsumeIntegralInRange<int>(0, 6)];
  return in.ConsumeRandomLengthString(12);
}

void add_part(FuzzedDataProvider& in, tsep_assembly* a, int32_t dim) {
  const std::string n = name(in);
  const int32_t fixed = in.ConsumeIntegralInRange<int32_t>(0, 2);  // 2: invalid
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: {
      const int32_t boxes = in.ConsumeIntegralInRange<int32_t>(-1, 4);
      std::vector<double> c(static_cast<std::size_t>(std::max(boxes, 0)) * 2 * dim);
      for (double& x : c) x = coordinate(in);
      // A valid box now and then: lo below hi.
      if (boxes > 0 && in.ConsumeBool()) {
        for (int32_t k = 0; k < dim; ++k) c[dim + k] = c[k] + 0.5 * in.ConsumeIntegralInRange(1, 8);
      }
      trace("add_boxes_part \"%s\" fixed %d boxes %d\n", n.c_str(), fixed, boxes);
      trace_numbers("coords", c);
      expect_status("add_boxes_part", tsep_assembly_add_boxes_part(a, n.c_str(), fixed, boxes,
                                                                   c.empty() ? nullptr : c.data()));
      break;
    }
    case 1: {
      const int32_t rings = in.ConsumeIntegralInRange<int32_t>(0, 3);
      std::vector<int32_t> sizes;
      std::size_t total = 0;
      for (int32_t r = 0; r < rings; ++r) {
        sizes.push_back(in.ConsumeIntegralInRange<int32_t>(-1, 8));
        total += static_cast<std::size_t>(std::max(sizes.back(), 0));
      }
      std::vector<double> xy(2 * total);
      for (double& x : xy) x = coordinate(in);
      trace("add_polygon_part \"%s\" fixed %d rings %d sizes", n.c_str(), fixed, rings);
      for (const int32_t z : sizes) trace(" %d", z);
      trace("\n");
      trace_numbers("xy", xy);
      expect_status("add_polygon_part",
                    tsep_assembly_add_polygon_part(a, n.c_str(), fixed, rings,
                                                   sizes.empty() ? nullptr : sizes.data(),
                                                   xy.empty() ? nullptr : xy.data()));
      break;
    }
    case 2: {
      const int32_t nv = in.ConsumeIntegralInRange<int32_t>(0, 10);
      const int32_t nt = in.ConsumeIntegralInRange<int32_t>(0, 16);
      std::vector<double> xyz(3 * static_cast<std::size_t>(nv));
      for (double& x : xyz) x = coordinate(in);
      std::vector<int32_t> tri(3 * static_cast<std::size_t>(nt));
      for (int32_t& t : tri) t = in.ConsumeIntegralInRange<int32_t>(-1, nv);
      trace("add_mesh_part \"%s\" fixed %d vertices %d triangles %d:", n.c_str(), fixed, nv, nt);
      for (const int32_t t : tri) trace(" %d", t);
      trace("\n");
      trace_numbers("xyz", xyz);
      expect_status(
          "add_mesh_part",
          tsep_assembly_add_mesh_part(a, n.c_str(), fixed, nv, xyz.empty() ? nullptr : xyz.data(),
                                      nt, tri.empty() ? nullptr : tri.data()));
      break;
    }
    default: {
      const int32_t pieces = in.ConsumeIntegralInRange<int32_t>(0, 3);
      std::vector<int32_t> counts;
      std::size_t total = 0;
      for (int32_t p = 0; p < pieces; ++p) {
        counts.push_back(in.ConsumeIntegralInRange<int32_t>(-1, 9));
        total += static_cast<std::size_t>(std::max(counts.back(), 0));
      }
      std::vector<double> xyz(3 * total);
      for (double& x : xyz) x = coordinate(in);
      trace("add_convex_part \"%s\" fixed %d pieces %d counts", n.c_str(), fixed, pieces);
      for (const int32_t z : counts) trace(" %d", z);
      trace("\n");
      trace_numbers("xyz", xyz);
      expect_status("add_convex_part",
                    tsep_assembly_add_convex_part(a, n.c_str(), fixed, pieces,
                                                  counts.empty() ? nullptr : counts.data(),
                                                  xyz.empty() ? nullptr : xyz.data()));
      break;
    }
  }
}

// Every accessor of a result, with indices chosen by the input.
void read_result(FuzzedDataProvider& in, const tsep_result* r) {
  int32_t v = 0;
  expect_status("verdict", tsep_result_verdict(&v, r));
  if (v != TSEP_VERDICT_SEPARABLE && v != TSEP_VERDICT_NOT_SEPARABLE &&
      v != TSEP_VERDICT_UNDECIDED) {
    finding("a verdict out of range", v);
  }
  int32_t n = 0;
  expect_status("query", tsep_result_query(&n, r));
  expect_status("verified", tsep_result_verified(&n, r));
  expect_status("part_count", tsep_result_part_count(&n, r));
  expect_status("hands", tsep_result_hands(&n, r));
  std::size_t length = 0;
  std::vector<char> text(64);
  expect_status("reason", tsep_result_reason(&length, text.data(), text.size(), r));
  int32_t parts[64];
  double values[64];
  const int32_t index = in.ConsumeIntegralInRange<int32_t>(-1, 4);
  expect_status("group", tsep_result_group(&n, parts, 64, r, index));
  expect_status("step_move_count", tsep_result_step_move_count(&n, r, index));
  int32_t part = 0;
  expect_status("step_move", tsep_result_step_move(&part, values, 64, r, index,
                                                   in.ConsumeIntegralInRange<int32_t>(-1, 3)));
  expect_status("velocity", tsep_result_velocity(&n, values, 64, r, index));
  expect_status("node_count", tsep_result_node_count(&n, r));
  tsep_node_info node;
  node.struct_size = sizeof node;
  expect_status("node_info", tsep_result_node_info(&node, r, index));
  expect_status("axis_blocking_count", tsep_result_axis_blocking_count(&n, r));
  tsep_overlap_info overlap;
  overlap.struct_size = sizeof overlap;
  expect_status("overlap", tsep_result_overlap(&overlap, r));
  tsep_result_stats stats;
  stats.struct_size = sizeof stats;
  expect_status("stats", tsep_result_get_stats(&stats, r));
  // Count, then fill.
  if (tsep_result_json(&length, nullptr, 0, r) == TSEP_OK) {
    std::vector<char> json(length + 1);
    expect_status("json", tsep_result_json(&length, json.data(), json.size(), r));
  }
  if (tsep_result_svg(&length, nullptr, 0, r) == TSEP_OK) {
    std::vector<char> svg(length + 1);
    expect_status("svg", tsep_result_svg(&length, svg.data(), svg.size(), r));
  }
}

void run_query(FuzzedDataProvider& in, const tsep_assembly* a) {
  tsep_query_options o;
  expect_status("query_options_init", tsep_query_options_init(&o, sizeof o));
  o.query = in.ConsumeIntegralInRange<int32_t>(-1, 6);
  o.time_limit = 0.2;  // and the cells: small searches only
  o.max_cells = 200;
  o.max_memory = int64_t{2} << 30;
  if (in.ConsumeBool()) o.tolerance = in.ConsumeBool() ? 0.125 : coordinate(in);
  o.target = in.ConsumeIntegralInRange<int32_t>(-2, 3);
  o.min_hands = in.ConsumeIntegralInRange<int32_t>(0, 1);
  o.max_groups = in.ConsumeIntegralInRange<int32_t>(-1, 2);
  if (in.ConsumeBool()) o.max_overlap = in.ConsumeBool() ? 0.5 : coordinate(in);
  int32_t before[2] = {in.ConsumeIntegralInRange<int32_t>(-1, 3),
                       in.ConsumeIntegralInRange<int32_t>(-1, 3)};
  if (in.ConsumeBool()) {
    o.before_parts = before;
    o.before_count = 1;
  }
  trace(
      "check query %d tolerance %.17g target %d min_hands %d max_groups %d max_overlap %.17g "
      "before %d (%d < %d)\n",
      o.query, o.tolerance, o.target, o.min_hands, o.max_groups, o.max_overlap, o.before_count,
      before[0], before[1]);
  tsep_result* r = nullptr;
  const int32_t status = tsep_assembly_check(&r, a, &o);
  trace("  -> %d %s\n", status, status == TSEP_OK ? "" : tsep_last_error_message());
  expect_status("check", status);
  if (status != TSEP_OK) {
    if (r != nullptr) finding("a result with an error status", status);
    return;
  }
  if (r == nullptr) finding("no result with TSEP_OK", status);
  read_result(in, r);
  tsep_result_destroy(r);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  tsep_context* context = nullptr;
  if (tsep_context_create(&context) != TSEP_OK) finding("context_create", -1);
  tsep_assembly* a = nullptr;
  const int32_t dim = in.ConsumeIntegralInRange<int32_t>(1, 4);  // 1 and 4: invalid
  const int32_t created = tsep_assembly_create(&a, context, dim);
  trace("assembly_create dimension %d -> %d\n", dim, created);
  expect_status("assembly_create", created);
  if (created == TSEP_OK) {
    for (int step = 0; step < 24 && in.remaining_bytes() > 0; ++step) {
      int32_t k = 0;
      expect_status("part_count", tsep_assembly_part_count(&k, a));
      switch (in.ConsumeIntegralInRange<int>(0, 7)) {
        case 0:
        case 1:
        case 2:
          add_part(in, a, dim);
          break;
        case 3: {
          const double t = coordinate(in);
          trace("set_tolerance %.17g\n", t);
          expect_status("set_tolerance", tsep_assembly_set_tolerance(a, t));
          break;
        }
        case 4: {
          const int32_t i = in.ConsumeIntegralInRange<int32_t>(-1, k);
          const int32_t j = in.ConsumeIntegralInRange<int32_t>(-1, k);
          const double t = coordinate(in);
          const int32_t overlap = in.ConsumeIntegralInRange<int32_t>(0, 2);
          trace("set_pair_rule %d %d tolerance %.17g overlap %d\n", i, j, t, overlap);
          expect_status("set_pair_rule", tsep_assembly_set_pair_rule(a, i, j, t, overlap));
          break;
        }
        case 5: {
          const int32_t i = in.ConsumeIntegralInRange<int32_t>(-1, k);
          const int32_t j = in.ConsumeIntegralInRange<int32_t>(-1, k);
          const double c = coordinate(in);
          trace("set_pair_clearance %d %d %.17g\n", i, j, c);
          expect_status("set_pair_clearance", tsep_assembly_set_pair_clearance(a, i, j, c));
          break;
        }
        case 6: {
          const std::string n = name(in);
          int32_t found = 0;
          expect_status("find_part", tsep_assembly_find_part(&found, a, n.c_str()));
          std::size_t length = 0;
          char buffer[16];
          expect_status("part_name",
                        tsep_assembly_part_name(&length, buffer, sizeof buffer, a,
                                                in.ConsumeIntegralInRange<int32_t>(-1, k)));
          break;
        }
        default:
          run_query(in, a);
          break;
      }
    }
    tsep_assembly_destroy(a);
  }
  tsep_context_destroy(context);
  return 0;
}
