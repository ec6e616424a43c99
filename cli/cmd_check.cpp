#include "cmd_check.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "exit_codes.hpp"
#include "library.hpp"
#include "tsep/tsep.h"
#include "validators.hpp"

namespace tsep::cli {
namespace {

// The query names of CONTRACT.md section 3, in its order.
constexpr std::array<std::pair<const char*, int32_t>, 6> kQueries = {{
    {"single", TSEP_QUERY_SINGLE},
    {"oneshot", TSEP_QUERY_ONESHOT},
    {"sequence", TSEP_QUERY_SEQUENCE},
    {"disassemble", TSEP_QUERY_DISASSEMBLE},
    {"expand", TSEP_QUERY_EXPAND},
    {"overlap", TSEP_QUERY_OVERLAP},
}};

// The --order names, at the index of their TSEP_ORDER_* code.
const std::vector<std::string> kOrders{"depth_first", "h", "h0", "counters", "active"};

// The parser admits only the names above, so the lookup always succeeds.
int32_t query_code(const std::string& name) {
  for (const auto& [n, code] : kQueries) {
    if (name == n) return code;
  }
  return TSEP_QUERY_DISASSEMBLE;
}

const CLI::Validator kFiniteNonNegative = finite_number(false);
const CLI::Validator kFinitePositive = finite_number(true);  // --deflection
const CLI::Validator kLength = finite_number(false, true);   // --tolerance, --max-overlap

// --problem, --solution: a whole number >= 0 that fits the C ABI's int32_t.
const CLI::Validator kIndex(
    [](std::string& text) -> std::string {
      const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
      const char* end = text.data() + text.size();
      int32_t v = 0;
      const auto res = std::from_chars(begin, end, v);
      if (res.ec == std::errc::result_out_of_range && res.ptr == end && text[0] != '-') {
        return "must be at most " + std::to_string(INT32_MAX) + " (got " + text + ")";
      }
      if (begin == end || res.ec != std::errc() || res.ptr != end || v < 0) {
        return "must be a whole number >= 0 (got " + text + ")";
      }
      return std::string();
    },
    "");

// A failure that is the user's: exit 64, with a message naming the option.
struct UsageError {
  std::string message;
};

// Shortest text that reads back as the same double, so the report shows what the plan holds.
std::string number(double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

std::string vector_text(const std::vector<double>& v) {
  std::string s = "(";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s += ", ";
    s += number(v[i]);
  }
  return s + ")";
}

// Four significant digits: a measured or derived figure, not a value of the plan.
std::string short_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string secs(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f s", seconds);
  return buf;
}

std::string ms(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f ms", seconds * 1e3);
  return buf;
}

int32_t resolve_part(const tsep_assembly* assembly, const std::string& name, const char* option,
                     const std::string& file) {
  int32_t index = -1;
  check(tsep_assembly_find_part(&index, assembly, name.c_str()));
  if (index < 0) {
    throw UsageError{std::string(option) + ": no part named \"" + name + "\" in " + file};
  }
  return index;
}

// --before A:B: the colon that splits the text into two part names of the file (names may hold
// colons themselves; exactly one split must name two parts).
std::pair<int32_t, int32_t> resolve_pair(const tsep_assembly* assembly, const std::string& text,
                                         const std::string& file, const char* option = "--before") {
  std::vector<std::pair<int32_t, int32_t>> found;
  for (std::size_t at = text.find(':'); at != std::string::npos; at = text.find(':', at + 1)) {
    int32_t a = -1, b = -1;
    check(tsep_assembly_find_part(&a, assembly, text.substr(0, at).c_str()));
    check(tsep_assembly_find_part(&b, assembly, text.substr(at + 1).c_str()));
    if (a >= 0 && b >= 0) found.emplace_back(a, b);
  }
  // Appended piece by piece (GCC 12 warns falsely on the chained operator+ here).
  std::string message = std::string(option) + ": \"";
  message += text;
  if (found.size() != 1) {
    message += "\" is not A:B with two part names of ";
    message += file;
    throw UsageError{message};
  }
  if (found.front().first == found.front().second) {
    message += "\" names the same part twice";
    throw UsageError{message};
  }
  return found.front();
}

std::vector<std::string> part_names(const tsep_assembly* assembly) {
  int32_t count = 0;
  check(tsep_assembly_part_count(&count, assembly));
  std::vector<std::string> names;
  for (int32_t i = 0; i < count; ++i) {
    names.push_back(fetch_text([&](size_t* length, char* buffer, size_t capacity) {
      return tsep_assembly_part_name(length, buffer, capacity, assembly, i);
    }));
  }
  return names;
}

// What is being separated, in the words of the verdict: the whole assembly, or --target alone.
std::string subject(const CheckCommandOptions& options) {
  return options.has_target ? "\"" + options.target + "\" from the other parts" : "the assembly";
}

std::string not_separable_sentence(const std::string& query, const CheckCommandOptions& options) {
  const std::string bound =
      options.max_groups > 0 && query != "oneshot" && query != "single"
          ? " with at most " + std::to_string(options.max_groups) +
                (options.max_groups == 1 ? " moving group" : " moving groups") +
                " per step (--max-groups)"
          : "";
  const std::string what =
      subject(options) + (options.before.empty() ? "" : " in the order --before asks") + bound;
  if (query == "single") return "no single-handed translation separates " + what;
  if (query == "oneshot" && options.max_groups > 0) {
    return "no one-shot translation with at most " + std::to_string(options.max_groups) +
           " hands (--max-groups) separates " + what;
  }
  if (query == "oneshot") return "no one-shot m-handed translation separates " + what;
  if (query == "disassemble") {
    return "the assembly cannot be taken apart into single parts" + bound;
  }
  if (query == "overlap")
    return "no sequence of translations separates " + what + " without overlap";
  return "no sequence of translations separates " + what;
}

std::string reason_sentence(const std::string& reason) {
  if (reason == "time_limit") return "the time limit (--time-limit) was reached";
  if (reason == "cell_limit") return "the cell budget (--max-cells) was used up";
  if (reason == "memory_limit") return "the memory limit (--max-memory) was reached";
  if (reason == "cancelled") return "the run was cancelled (Ctrl-C)";
  if (reason == "group_bound") {
    return "the parts come apart, but no plan with at most --max-groups moving groups per step "
           "was found";
  }
  return reason;
}

std::string result_reason(const tsep_result* result) {
  return fetch_text([&](size_t* length, char* buffer, size_t capacity) {
    return tsep_result_reason(length, buffer, capacity, result);
  });
}

std::string names_text(const std::vector<int32_t>& parts, const std::vector<std::string>& names) {
  // Large groups by their size: their members show in the lines below them.
  if (parts.size() > 8) return "{" + std::to_string(parts.size()) + " parts}";
  std::string s = "{";
  for (size_t k = 0; k < parts.size(); ++k) {
    if (k > 0) s += ", ";
    s += names.at(static_cast<size_t>(parts[k]));
  }
  return s + "}";
}

std::string stats_line(const tsep_result* result) {
  tsep_result_stats stats{};
  stats.struct_size = sizeof stats;
  check(tsep_result_get_stats(&stats, result));
  return "stats: cells " + std::to_string(stats.cells) + ", door tests " +
         std::to_string(stats.door_tests) + ", visited " + std::to_string(stats.visited) +
         ", unboundedness tests " + std::to_string(stats.unboundedness_tests) + ", lp solves " +
         std::to_string(stats.lp_solves) + ", time " + ms(stats.seconds) + "\n" +
         (stats.subproblems > 0 ? "independent subproblems searched apart: " +
                                      std::to_string(stats.subproblems) + "\n"
                                : "");
}

// The moves of one step in BurrTools' counting: BurrTools moves a group of pieces along one axis
// at a time, so a step counts one move per axis along which some group slides, for each distinct
// non-zero translation vector among the step's moving parts (parts with the same vector move as
// one group). Steps that move nothing are not counted.
struct MoveCount {
  int64_t steps = 0;
  int64_t axis_moves = 0;

  void add_step(const std::vector<std::vector<double>>& translations) {
    std::vector<std::vector<double>> distinct;
    for (const std::vector<double>& t : translations) {
      const bool moves = std::any_of(t.begin(), t.end(), [](double x) { return x != 0.0; });
      if (moves && std::find(distinct.begin(), distinct.end(), t) == distinct.end()) {
        distinct.push_back(t);
      }
    }
    if (distinct.empty()) return;
    ++steps;
    for (const std::vector<double>& t : distinct) {
      axis_moves += std::count_if(t.begin(), t.end(), [](double x) { return x != 0.0; });
    }
  }
};

std::string count_text(int64_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// "moves: ..." for 3D plans (the issue: compare with BurrTools' move counts); for disassemble
// summed over every plan of the tree. Empty for 2D and when no plan moves anything.
std::string moves_line(const tsep_result* result) {
  int32_t dimension = 0;
  check(tsep_result_dimension(&dimension, result));
  if (dimension != 3) return "";
  MoveCount count;
  auto step_translations = [&](int32_t moves, auto&& get) {
    std::vector<std::vector<double>> translations;
    for (int32_t m = 0; m < moves; ++m) {
      std::vector<double> t(static_cast<size_t>(dimension));
      int32_t part = -1;
      check(get(&part, t.data(), m));
      translations.push_back(std::move(t));
    }
    count.add_step(translations);
  };
  int32_t nodes = 0;
  check(tsep_result_node_count(&nodes, result));
  if (nodes > 0) {
    for (int32_t node = 0; node < nodes; ++node) {
      tsep_node_info info{};
      info.struct_size = sizeof info;
      check(tsep_result_node_info(&info, result, node));
      for (int32_t s = 0; s < info.step_count; ++s) {
        int32_t moves = 0;
        check(tsep_result_node_step_move_count(&moves, result, node, s));
        step_translations(moves, [&](int32_t* part, double* t, int32_t m) {
          return tsep_result_node_step_move(part, t, dimension, result, node, s, m);
        });
      }
    }
  } else {
    int32_t steps = 0;
    check(tsep_result_step_count(&steps, result));
    for (int32_t s = 0; s < steps; ++s) {
      int32_t moves = 0;
      check(tsep_result_step_move_count(&moves, result, s));
      step_translations(moves, [&](int32_t* part, double* t, int32_t m) {
        return tsep_result_step_move(part, t, dimension, result, s, m);
      });
    }
  }
  if (count.steps == 0) return "";
  return "moves: " + count_text(count.steps, "step") + "; " +
         count_text(count.axis_moves, "axis move") +
         " (BurrTools counting: a group sliding along one axis)\n";
}

// One node of the disassembly tree and, indented below it, its plan and its children (preorder).
void node_report(const tsep_result* result, int32_t node, const std::vector<std::string>& names,
                 int depth, std::string& out, std::vector<std::string>& stuck) {
  tsep_node_info info{};
  info.struct_size = sizeof info;
  check(tsep_result_node_info(&info, result, node));
  const auto parts = fetch_values<int32_t>([&](int32_t* count, int32_t* p, int32_t cap) {
    return tsep_result_node_parts(count, p, cap, result, node);
  });
  const std::string indent(static_cast<size_t>(2 * depth + 2), ' ');
  out += indent + names_text(parts, names) + ": ";
  if (info.verdict == TSEP_VERDICT_SEPARABLE && info.part_count == 1) {
    out += "single part\n";
    return;
  }
  if (info.verdict == TSEP_VERDICT_NOT_SEPARABLE) {
    out += "not separable (stuck)\n";
    stuck.push_back(names_text(parts, names));
    return;
  }
  if (info.verdict == TSEP_VERDICT_UNDECIDED) {
    const std::string reason = fetch_text([&](size_t* length, char* buffer, size_t capacity) {
      return tsep_result_node_reason(length, buffer, capacity, result, node);
    });
    out += "undecided: " + reason_sentence(reason) + "\n";
    return;
  }
  out += "separable into ";
  for (int32_t g = 0; g < info.group_count; ++g) {
    const auto group = fetch_values<int32_t>([&](int32_t* count, int32_t* p, int32_t cap) {
      return tsep_result_node_group(count, p, cap, result, node, g);
    });
    out += (g > 0 ? ", " : "") + names_text(group, names);
  }
  out += "\n";
  int32_t dimension = 0;
  check(tsep_result_dimension(&dimension, result));
  if (info.step_count == 0) out += indent + "  (apart already: no motion needed)\n";
  for (int32_t s = 0; s < info.step_count; ++s) {
    int32_t moves = 0;
    check(tsep_result_node_step_move_count(&moves, result, node, s));
    out += indent + "  step " + std::to_string(s + 1) + ":";
    std::vector<int32_t> moved;
    std::vector<std::vector<double>> by;
    for (int32_t m = 0; m < moves; ++m) {
      int32_t part = -1;
      std::vector<double> translation(static_cast<size_t>(dimension));
      check(tsep_result_node_step_move(&part, translation.data(), dimension, result, node, s, m));
      moved.push_back(part);
      by.push_back(translation);
    }
    // A group's first part is held still (CONTRACT.md); when it is the one that comes off,
    // the plan moves all the others alike. Said the way a person sees it, once the others are
    // many (a few parts moving together read well as they are).
    const bool all_but_first =
        moved.size() >= 4 && moved.size() + 1 == parts.size() &&
        std::find(moved.begin(), moved.end(), parts[0]) == moved.end() &&
        std::all_of(by.begin(), by.end(), [&](const std::vector<double>& t) { return t == by[0]; });
    if (all_but_first) {
      std::vector<double> back = by[0];
      for (double& c : back) c = c == 0.0 ? 0.0 : -c;
      out += " " + names.at(static_cast<size_t>(parts[0])) + " leaves by " + vector_text(back) +
             " (held as the group's first part: the other " + std::to_string(moved.size()) +
             " parts move by " + vector_text(by[0]) + ")";
    } else {
      for (size_t m = 0; m < moved.size(); ++m) {
        out += (m > 0 ? ", " : " ") + names.at(static_cast<size_t>(moved[m])) + " by " +
               vector_text(by[m]);
      }
    }
    out += "\n";
  }
  for (int32_t c = 0; c < info.child_count; ++c) {
    int32_t child = -1;
    check(tsep_result_node_child(&child, result, node, c));
    node_report(result, child, names, depth + 1, out, stuck);
  }
}

// What blocks what along the axes (3D answers that are not separable): a line per part of the
// group that stayed together, with the parts in its way along each axis direction.
std::string blocking_report(const tsep_result* result, const std::vector<std::string>& names) {
  int32_t rows = 0;
  check(tsep_result_axis_blocking_count(&rows, result));
  if (rows == 0) return {};
  static const char* const kDirections[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  std::string out =
      "what blocks what (each part moved straight out along an axis, the rest of "
      "its group resting):\n";
  for (int32_t r = 0; r < rows; ++r) {
    int32_t part = -1;
    check(tsep_result_axis_blocking_part(&part, result, r));
    out += "  " + names.at(static_cast<size_t>(part)) + ":";
    for (int32_t d = 0; d < 6; ++d) {
      const auto by = fetch_values<int32_t>([&](int32_t* count, int32_t* p, int32_t cap) {
        return tsep_result_axis_blockers(count, p, cap, result, r, d);
      });
      out += std::string(d > 0 ? ";" : "") + " " + kDirections[d] + " ";
      if (by.empty()) out += "free";
      for (size_t k = 0; k < by.size(); ++k) {
        out += (k > 0 ? ", " : "") + names.at(static_cast<size_t>(by[k]));
      }
    }
    out += "\n";
  }
  return out;
}

// The report of --query disassemble: the tree, the statistics, and the verdict as the last line.
std::string disassembly_report(const tsep_result* result, const std::vector<std::string>& names,
                               int32_t max_groups) {
  int32_t verdict = 0;
  check(tsep_result_verdict(&verdict, result));
  int32_t nodes = 0;
  check(tsep_result_node_count(&nodes, result));
  std::string out = "disassembly (each group of parts, its plan, then the groups it falls into):\n";
  std::vector<std::string> stuck;
  if (nodes > 0) node_report(result, 0, names, 0, out, stuck);
  int32_t verified = 0;
  check(tsep_result_verified(&verified, result));
  if (verified) out += "plans verified exactly\n";
  out += moves_line(result);
  out += blocking_report(result, names);
  out += stats_line(result);
  if (verdict == TSEP_VERDICT_SEPARABLE) {
    out += "separable: the assembly comes apart into single parts (query disassemble)\n";
  } else if (verdict == TSEP_VERDICT_NOT_SEPARABLE) {
    std::string which;
    for (size_t k = 0; k < stuck.size(); ++k) which += (k > 0 ? ", " : "") + stuck[k];
    out += "not separable: the assembly cannot be taken apart into single parts" +
           (max_groups > 0 ? " with at most " + std::to_string(max_groups) +
                                 (max_groups == 1 ? " moving group" : " moving groups") +
                                 " per step (--max-groups)"
                           : std::string()) +
           "; stuck: " + which + " (query disassemble)\n";
  } else {
    out += "undecided: " + reason_sentence(result_reason(result)) + " (query disassemble)\n";
  }
  return out;
}

// The overlap query's answer: how much overlap the plan needs, where, and what is proven.
std::string overlap_report(const tsep_result* result, const std::vector<std::string>& names) {
  tsep_overlap_info info{};
  info.struct_size = sizeof info;
  check(tsep_result_overlap(&info, result));
  if (info.available == 0) return "";
  std::string out;
  if (info.found == 0) {
    out += "no plan within the overlap bound " + short_number(info.bound);
    if (info.lower >= info.bound) out += " (proven: none needs at most it)";
    return out + "\n";
  }
  if (info.pair_count == 0) return "no overlap needed\n";
  out += "overlap needed: total " + short_number(info.total) + " in " +
         std::to_string(info.pair_count) + (info.pair_count == 1 ? " pair" : " pairs") +
         ", deepest contact " + short_number(info.contact_max) + " (bound " +
         short_number(info.bound) + ")\n";
  out += "every contact can be kept within " + short_number(info.least_contact_max) +
         (info.minimal != 0 ? ", and no less (proven to " + short_number(info.resolution) + ")\n"
                            : "; no less is not proven (a limit was hit), only more than " +
                                  short_number(info.lower) + "\n");
  for (int32_t p = 0; p < info.pair_count; ++p) {
    int32_t a = -1, b = -1, step = -1, contacts = 0, features = 0;
    double amount = 0.0;
    check(tsep_result_overlap_pair(&a, &b, &amount, &step, &contacts, &features, result, p));
    out += "  " + names.at(static_cast<size_t>(a)) + " / " + names.at(static_cast<size_t>(b)) +
           ": " + short_number(amount);
    if (step >= 0) out += ", deepest in step " + std::to_string(step + 1);
    for (int32_t c = 0; c < contacts; ++c) {
      double depth = 0.0;
      int32_t at = -1;
      double direction[3] = {0.0, 0.0, 0.0};
      check(tsep_result_overlap_contact(&depth, &at, direction, 3, result, p, c));
      out += (c == 0 ? "; contacts: " : ", ") + short_number(depth);
    }
    out += "\n";
    std::map<int32_t, std::vector<std::string>> by_part;
    for (int32_t f = 0; f < features; ++f) {
      int32_t part = -1, kind = 0, index = 0, face = -1;
      check(tsep_result_overlap_feature(&part, &kind, &index, &face, result, p, f));
      static const char* const kKinds[] = {"edge", "triangle", "box face", "piece"};
      std::string text = std::string(kKinds[std::clamp(kind, 0, 3)]) + " " + std::to_string(index);
      if (face >= 1) text += " (face " + std::to_string(face) + ")";
      by_part[part].push_back(std::move(text));
    }
    for (const auto& [part, list] : by_part) {
      out += "    " + names.at(static_cast<size_t>(part)) + ":";
      for (std::size_t k = 0; k < list.size(); ++k) out += (k == 0 ? " " : ", ") + list[k];
      out += "\n";
    }
  }
  return out;
}

std::string human_report(const tsep_result* result, const std::vector<std::string>& names,
                         const std::string& query, const CheckCommandOptions& options) {
  int32_t verdict = 0;
  check(tsep_result_verdict(&verdict, result));
  std::string out;
  if (verdict == TSEP_VERDICT_SEPARABLE) {
    out += "separable (query " + query + ")\n";
  } else if (verdict == TSEP_VERDICT_NOT_SEPARABLE) {
    out += "not separable: " + not_separable_sentence(query, options) + " (query " + query + ")\n";
  } else {
    out += "undecided: " + reason_sentence(result_reason(result)) + " (query " + query + ")\n";
  }

  int32_t dimension = 0;
  check(tsep_result_dimension(&dimension, result));
  int32_t steps = 0;
  check(tsep_result_step_count(&steps, result));
  for (int32_t s = 0; s < steps; ++s) {
    int32_t moves = 0;
    check(tsep_result_step_move_count(&moves, result, s));
    out += steps == 1 ? "moving parts:\n" : "step " + std::to_string(s + 1) + ":\n";
    if (moves == 0) out += "  none (the parts are apart already)\n";
    for (int32_t m = 0; m < moves; ++m) {
      int32_t part = -1;
      std::vector<double> translation(static_cast<size_t>(dimension));
      check(tsep_result_step_move(&part, translation.data(), dimension, result, s, m));
      out +=
          "  " + names.at(static_cast<size_t>(part)) + ": translation " + vector_text(translation);
      const auto velocity = fetch_values<double>([&](int32_t* count, double* v, int32_t cap) {
        return tsep_result_velocity(count, v, cap, result, part);
      });
      if (!velocity.empty()) out += ", velocity " + vector_text(velocity);
      out += "\n";
    }
  }
  int32_t hands = -1;
  check(tsep_result_hands(&hands, result));
  int32_t minimal = -1;
  check(tsep_result_hands_minimal(&minimal, result));
  if (verdict == TSEP_VERDICT_SEPARABLE && hands >= 0) {
    out += "hands: " + std::to_string(hands);
    if (minimal == 1) out += " (the fewest possible: proven)";
    if (minimal == 0) out += " (the fewest not proven: a limit was hit)";
    out += "\n";
  }
  int32_t group_count = 0;
  check(tsep_result_group_count(&group_count, result));
  if (group_count > 0) {
    out += "groups:";
    for (int32_t g = 0; g < group_count; ++g) {
      const auto parts = fetch_values<int32_t>([&](int32_t* count, int32_t* p, int32_t cap) {
        return tsep_result_group(count, p, cap, result, g);
      });
      out += g == 0 ? " {" : ", {";
      for (size_t k = 0; k < parts.size(); ++k) {
        if (k > 0) out += ", ";
        out += names.at(static_cast<size_t>(parts[k]));
      }
      out += "}";
    }
    out += "\n";
  }
  int32_t verified = 0;
  check(tsep_result_verified(&verified, result));
  if (steps > 0) out += verified ? "plan verified exactly\n" : "plan NOT verified\n";
  if (verdict == TSEP_VERDICT_SEPARABLE) out += moves_line(result);
  out += overlap_report(result, names);
  out += blocking_report(result, names);

  tsep_result_stats stats{};
  stats.struct_size = sizeof stats;
  check(tsep_result_get_stats(&stats, result));
  if (query == "expand") {
    out += "expanded the whole reachable component: cells " + std::to_string(stats.cells) +
           ", door tests " + std::to_string(stats.door_tests) + "\n";
  }
  out += stats_line(result);
  if (query == "oneshot") {
    out += "separated pairs (disjunctions): " + std::to_string(stats.disjunctions) +
           ", left after the base-cell reduction: " + std::to_string(stats.disjunctions_left) +
           "\n";
  }
  return out;
}

// Set by the SIGINT handler, read by the progress callback, which then cancels the search.
volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void on_interrupt(int /*signal*/) { g_interrupted = 1; }

// While a search runs: Ctrl-C cancels it through the progress callback (the answer is then
// undecided, reason "cancelled", and still reported). The handler is SA_RESETHAND, so a second
// Ctrl-C, while a long step runs between two callbacks, ends the process as usual.
class InterruptScope {
 public:
  InterruptScope() {
    g_interrupted = 0;
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    installed_ = sigaction(SIGINT, &action, &previous_) == 0;
  }
  ~InterruptScope() {
    if (installed_) sigaction(SIGINT, &previous_, nullptr);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  struct sigaction previous_ {};
  bool installed_ = false;
};

// The progress line on stderr (only when it is a terminal): one line, overwritten in place and
// cleared at the end, so that neither the report nor the JSON on stdout is touched.
struct ProgressLine {
  bool show = false;
  size_t width = 0;  // of the longest line written, for clearing

  void clear() {
    if (width == 0) return;
    std::fprintf(stderr, "\r%*s\r", static_cast<int>(width), "");
    std::fflush(stderr);
    width = 0;
  }
};

// tsep_progress_callback: never throws (it runs inside the library's search).
int32_t on_progress(const tsep_progress* progress, void* user_data) {
  auto* line = static_cast<ProgressLine*>(user_data);
  if (line->show) {
    char text[128];
    const int n = std::snprintf(text, sizeof text, "  cells %lld, door tests %lld, %.1f s",
                                static_cast<long long>(progress->cells),
                                static_cast<long long>(progress->door_tests), progress->seconds);
    if (n > 0) {
      const auto len = static_cast<size_t>(n);
      // Padded to the longest line so far: no rest of an earlier, longer line stays visible.
      std::fprintf(stderr, "\r%s%*s", text, static_cast<int>(std::max(len, line->width) - len), "");
      std::fflush(stderr);
      line->width = std::max(line->width, len);
    }
  }
  return g_interrupted ? 1 : 0;
}

// Writes the whole document or reports why not; a half-written plan is removed so that no
// script mistakes it for an answer.
bool write_file(const char* option, const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    print_error(std::string(option) + ": cannot create " + path);
    return false;
  }
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = std::fclose(f) == 0 && ok;
  if (!ok) {
    std::remove(path.c_str());
    print_error(std::string(option) + ": cannot write " + path);
  }
  return ok;
}

// The first lines of the report on a STEP or BREP file: what was read, at which tessellation
// and tolerance, and the time of each phase before the query.
std::string cad_report(const tsep_assembly* assembly, int32_t file_format) {
  tsep_cad_info info{};
  info.struct_size = sizeof info;
  check(tsep_assembly_cad_info(&info, assembly));
  int32_t parts = 0;
  check(tsep_assembly_part_count(&parts, assembly));
  const std::string units = fetch_text([&](size_t* length, char* buffer, size_t capacity) {
    return tsep_assembly_file_units(length, buffer, capacity, assembly);
  });
  std::ostringstream o;
  o << (file_format == TSEP_FILE_FORMAT_STEP ? "STEP" : "BREP") << " file: " << parts
    << (parts == 1 ? " part" : " parts")
    << (info.rigid_subassemblies != 0 ? " (top-level sub-assemblies rigid)" : "");
  if (!units.empty() && units != "mm") o << ", file units " << units << " (converted to mm)";
  o << "\n"
    << "tessellation: deflection " << short_number(info.deflection) << " mm; contact tolerance "
    << short_number(info.tolerance) << " mm (read " << secs(info.seconds_read) << ", tessellate "
    << secs(info.seconds_tessellate) << ", overlap check " << secs(info.seconds_overlaps) << ")\n";
  return o.str();
}

}  // namespace

CLI::App* setup_check(CLI::App& app, CheckCommandOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Decide whether the parts of an assembly (tsep-assembly JSON, STEP, BREP, STL, OBJ or a "
      "voxel puzzle) can be separated");
  // No ExistingFile check: a missing file is exit 66 (no input), not a usage error.
  cmd->add_option("FILE", options.file,
                  "tsep-assembly JSON file, STEP (.step/.stp) or OpenCASCADE BREP file, STL or OBJ "
                  "mesh, BurrTools .xmpuzzle or DESIA .puz voxel puzzle (chosen by content)")
      ->required()
      ->type_name("FILE");
  std::vector<std::string> names;
  for (const auto& entry : kQueries) names.emplace_back(entry.first);
  cmd->add_option("--query", options.query,
                  "disassemble (default): sequence, then again on every group, down to single "
                  "parts or stuck groups; single: one subset along one direction; oneshot: every "
                  "part its own velocity; sequence: any sequence of translations until two groups "
                  "are apart; expand: the whole reachable component, then the cell tests; "
                  "overlap: sequence allowing the smallest overlap that separates, with the pairs "
                  "and features that carry it")
      ->check(CLI::IsMember(names))
      ->type_name("QUERY")
      ->capture_default_str();
  cmd->add_flag("--json", options.json,
                "Print the tsep-result JSON document on stdout (diagnostics on stderr)");
  cmd->add_option("--tolerance", options.tolerance,
                  "Contact tolerance >= 0 in the file's units (default: the file's)")
      ->check(kLength)
      ->type_name("T");
  cmd->add_option("--time-limit", options.time_limit,
                  "Give up (undecided, exit 2) after SECONDS (0: no limit)")
      ->check(kFiniteNonNegative)
      ->type_name("SECONDS")
      ->capture_default_str();
  cmd->add_option("--max-cells", options.max_cells,
                  "Give up (undecided, exit 2) after N search cells; oneshot: cell tests "
                  "(0: no limit)")
      ->check(kFiniteNonNegative)
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--max-memory", options.max_memory,
                  "Give up (undecided, exit 2) once the process holds more than MB megabytes "
                  "of resident memory, checked where the time limit is (0: no limit)")
      ->check(kFiniteNonNegative)
      ->type_name("MB")
      ->capture_default_str();
  cmd->add_option_function<std::string>(
         "--target",
         [&options](const std::string& name) {
           options.target = name;
           options.has_target = true;
         },
         "Only PART must come free of all the others (single, sequence, expand; with "
         "disassemble: the sequence that frees it)")
      ->type_name("PART");
  // One name per --fixed (and per --before): "--fixed a b" would swallow FILE otherwise.
  cmd->add_option("--fixed", options.fixed, "Hold PART still as well (repeatable)")
      ->allow_extra_args(false)
      ->type_name("PART");
  cmd->add_option("--before", options.before,
                  "Part A must be separated before B moves out: B leaves the fixed parts' group "
                  "only with A leaving alone (sequence, disassemble, expand; repeatable)")
      ->allow_extra_args(false)
      ->type_name("A:B");
  cmd->add_option("--plan-out", options.plan_out,
                  "Also write the tsep-result JSON document to PLAN.json")
      ->type_name("PLAN.json");
  cmd->add_option("--svg", options.svg,
                  "Draw the assembly, the velocities and the parts along the plan into OUT.svg (2D "
                  "assemblies only)")
      ->type_name("OUT.svg");
  cmd->add_flag("--min-hands", options.min_hands,
                "oneshot: the motion with the fewest distinct velocities, with the proof");
  cmd->add_flag("--no-reduction", options.no_reduction,
                "oneshot: skip the base-cell reduction of the disjunctions (for comparison)");
  cmd->add_option("--order", options.order,
                  "Sequence search: expansion order (depth_first, h, h0, counters, active); "
                  "never changes the verdict")
      ->check(CLI::IsMember(kOrders))
      ->type_name("ORDER")
      ->capture_default_str();
  cmd->add_option("--dnode-reduction", options.dnode_reduction,
                  "Sequence search: D-node reduction (auto, none, triples, construct)")
      ->check(CLI::IsMember({"auto", "none", "triples", "construct"}))
      ->type_name("MODE")
      ->capture_default_str();
  cmd->add_option_function<int32_t>(
         "--problem",
         [&options](int32_t n) {
           options.problem = n;
           options.has_problem = true;
         },
         "BurrTools puzzle: read problem N, counting from 0 (default 0)")
      ->check(kIndex)
      ->type_name("N");
  cmd->add_option_function<int32_t>(
         "--solution",
         [&options](int32_t n) {
           options.solution = n;
           options.has_solution = true;
         },
         "BurrTools puzzle: the assembled placement of its stored solution N, counting from 0 "
         "(default 0)")
      ->check(kIndex)
      ->type_name("N");
  cmd->add_flag("--no-decouple", options.no_decouple,
                "Sequence search: one search over all parts, no independent subproblems (for "
                "comparison)");
  cmd->add_flag("--no-grid-search", options.no_grid_search,
                "Sequence search on 3D integer boxes (voxel puzzles): the exact search only, "
                "without the search over unit axis moves of groups first (for comparison)");
  cmd->add_option_function<double>(
         "--deflection",
         [&options](double d) {
           options.deflection = d;
           options.has_deflection = true;
         },
         "STEP/BREP: linear deflection of the tessellation in mm, > 0 (default: 0.001 x the "
         "model's diagonal, within [1e-6, 1] mm); the contact tolerance is twice it plus twice "
         "the vertex grid (2^-10 mm, finer below a deflection of 1/16 mm)")
      ->check(kFinitePositive)
      ->type_name("MM");
  cmd->add_flag("--rigid-subassemblies", options.rigid_subassemblies,
                "STEP: every top-level sub-assembly is one rigid part (default: every solid is a "
                "part)");
  cmd->add_option("--explode", options.explode,
                  "STEP/BREP: also write the assembly as STEP with every part moved where the "
                  "plan takes it (disassemble: the whole tree), an exploded view")
      ->type_name("OUT.step");
  cmd->add_option("--max-groups", options.max_groups,
                  "At most N groups move in any plan step, each with its own translation "
                  "(sequence, disassemble, expand, oneshot; 1: one group at a time)")
      ->check(CLI::Range(1, 1 << 30))
      ->type_name("N");
  cmd->add_option("--max-overlap", options.max_overlap,
                  "overlap: the largest overlap (penetration depth, file units) a pair may be "
                  "given (default: 5% of the assembly's largest extent)")
      ->check(kLength)
      ->type_name("X");
  cmd->add_option("--pair-tolerance", options.pair_tolerance,
                  "The pair's own contact tolerance T >= 0 (a press fit), replacing the file's "
                  "rule for it (repeatable)")
      ->allow_extra_args(false)
      ->type_name("A:B=T");
  cmd->add_option("--no-overlap", options.no_overlap,
                  "overlap: the pair must stay within its contact tolerance (repeatable)")
      ->allow_extra_args(false)
      ->type_name("A:B");
  cmd->add_option("--clearance", options.clearance,
                  "The pair must keep clearance C > 0: B grown by C along every axis may not "
                  "overlap A, at the start and all along the plan (repeatable)")
      ->allow_extra_args(false)
      ->type_name("A:B=C");
  return cmd;
}

namespace {

// "A:B=X" split into the pair's text and the number X, which must be finite and >= 0 (> 0 when
// `positive`); a usage error naming `option` otherwise.
std::pair<std::string, double> pair_and_number(const std::string& text, const char* option,
                                               const char* form, bool positive) {
  const std::size_t eq = text.rfind('=');
  double x = -1.0;
  bool ok = eq != std::string::npos;
  if (ok) {
    const std::string number = text.substr(eq + 1);
    char* end = nullptr;
    x = std::strtod(number.c_str(), &end);
    ok = !number.empty() && end == number.c_str() + number.size() && std::isfinite(x) &&
         (positive ? x > 0 : x >= 0) && x <= 1e30;
  }
  if (!ok) {
    throw UsageError{std::string(option) + ": \"" + text + "\" is not " + form + " with a number " +
                     (positive ? "> 0" : ">= 0") + " and at most 1e30"};
  }
  return {text.substr(0, eq), x};
}

// --pair-tolerance, --no-overlap and --clearance as pair rules (one per pair; they replace the
// file's).
void apply_pair_rules(tsep_assembly* assembly, const CheckCommandOptions& options) {
  std::map<std::pair<int32_t, int32_t>, std::pair<double, int32_t>> rules;
  for (const std::string& text : options.pair_tolerance) {
    const auto [pair, t] = pair_and_number(text, "--pair-tolerance", "A:B=T", false);
    auto [a, b] = resolve_pair(assembly, pair, options.file, "--pair-tolerance");
    auto& rule = rules.try_emplace({std::min(a, b), std::max(a, b)}, -1.0, 1).first->second;
    rule.first = t;
  }
  for (const std::string& text : options.no_overlap) {
    auto [a, b] = resolve_pair(assembly, text, options.file, "--no-overlap");
    rules.try_emplace({std::min(a, b), std::max(a, b)}, -1.0, 1).first->second.second = 0;
  }
  std::map<std::pair<int32_t, int32_t>, double> clearances;
  for (const std::string& text : options.clearance) {
    const auto [pair, c] = pair_and_number(text, "--clearance", "A:B=C", true);
    auto [a, b] = resolve_pair(assembly, pair, options.file, "--clearance");
    const std::pair<int32_t, int32_t> key{std::min(a, b), std::max(a, b)};
    if (rules.count(key) != 0) {
      throw UsageError{"--clearance: \"" + pair +
                       "\" also has --pair-tolerance or --no-overlap; a clearance allows no "
                       "contact"};
    }
    clearances[key] = c;
  }
  for (const auto& [pair, rule] : rules) {
    check(tsep_assembly_set_pair_rule(assembly, pair.first, pair.second, rule.first, rule.second));
  }
  for (const auto& [pair, c] : clearances) {
    check(tsep_assembly_set_pair_clearance(assembly, pair.first, pair.second, c));
  }
}

}  // namespace

int run_check(const CheckCommandOptions& options) {
  try {
    ContextPtr context = make_context();

    tsep_load_options load;
    check(tsep_load_options_init(&load, sizeof load));
    load.problem = options.problem;
    load.solution = options.solution;
    load.deflection = options.deflection;
    load.rigid_subassemblies = options.rigid_subassemblies ? 1 : 0;
    tsep_assembly* raw_assembly = nullptr;
    check(tsep_assembly_load_file_v2(&raw_assembly, context.get(), options.file.c_str(), &load));
    AssemblyPtr assembly(raw_assembly);
    // Only BurrTools files hold several configurations; the library ignores the selection for
    // the others, and a user who gave one would not learn that it meant nothing.
    if (options.has_problem || options.has_solution) {
      int32_t format = TSEP_FILE_FORMAT_NONE;
      check(tsep_assembly_file_format(&format, assembly.get()));
      if (format != TSEP_FILE_FORMAT_BURRTOOLS) {
        throw UsageError{"--problem/--solution apply to BurrTools puzzle files only; " +
                         options.file +
                         (format == TSEP_FILE_FORMAT_DESIA ? " is a DESIA .puz grid"
                                                           : " is a tsep-assembly document")};
      }
    }
    int32_t file_format = TSEP_FILE_FORMAT_NONE;
    check(tsep_assembly_file_format(&file_format, assembly.get()));
    const bool cad = file_format == TSEP_FILE_FORMAT_STEP || file_format == TSEP_FILE_FORMAT_BREP;
    // The CAD options mean nothing for other files; a user who gave one should learn that.
    if (!cad &&
        (options.has_deflection || options.rigid_subassemblies || !options.explode.empty())) {
      throw UsageError{
          "--deflection, --rigid-subassemblies and --explode apply to STEP and BREP "
          "files only; " +
          options.file + " is not one"};
    }
    // Refused before the query runs, which may take long.
    int32_t dimension = 0;
    check(tsep_assembly_dimension(&dimension, assembly.get()));
    if (!options.svg.empty() && dimension != 2) {
      throw UsageError{"--svg: drawings are 2D only; " + options.file + " is a " +
                       std::to_string(dimension) + "D assembly (use --json or --plan-out)"};
    }

    apply_pair_rules(assembly.get(), options);
    if (options.max_overlap >= 0.0 && options.query != "overlap") {
      throw UsageError{"--max-overlap applies to --query overlap only"};
    }
    if (!options.no_overlap.empty() && options.query != "overlap") {
      throw UsageError{"--no-overlap applies to --query overlap only"};
    }

    tsep_query_options query;
    check(tsep_query_options_init(&query, sizeof query));
    query.query = query_code(options.query);
    query.max_overlap = options.max_overlap;
    query.tolerance = options.tolerance;
    query.time_limit = options.time_limit;
    query.max_cells = options.max_cells;
    query.max_memory = static_cast<int64_t>(options.max_memory * 1024.0 * 1024.0);
    query.min_hands = options.min_hands ? 1 : 0;
    query.reduction = options.no_reduction ? 0 : 1;
    // The parser admits only the names of kOrders.
    query.order = static_cast<int32_t>(std::find(kOrders.begin(), kOrders.end(), options.order) -
                                       kOrders.begin());
    query.dnode_reduction = options.dnode_reduction == "none"      ? TSEP_DNODE_REDUCTION_NONE
                            : options.dnode_reduction == "triples" ? TSEP_DNODE_REDUCTION_TRIPLES
                            : options.dnode_reduction == "construct"
                                ? TSEP_DNODE_REDUCTION_CONSTRUCTION
                                : TSEP_DNODE_REDUCTION_AUTO;
    query.decouple = options.no_decouple ? 0 : 1;
    query.grid_search = options.no_grid_search ? 0 : 1;
    query.max_groups = options.max_groups;
    if (options.has_target) {
      query.target = resolve_part(assembly.get(), options.target, "--target", options.file);
    }
    std::vector<int32_t> fixed;
    for (const std::string& name : options.fixed) {
      fixed.push_back(resolve_part(assembly.get(), name, "--fixed", options.file));
    }
    query.fixed_parts = fixed.data();
    query.fixed_count = static_cast<int32_t>(fixed.size());
    std::vector<int32_t> before;
    for (const std::string& pair : options.before) {
      const auto [a, b] = resolve_pair(assembly.get(), pair, options.file);
      before.push_back(a);
      before.push_back(b);
    }
    query.before_parts = before.data();
    query.before_count = static_cast<int32_t>(before.size() / 2);

    // Only the searches (sequence, disassemble, expand) call the progress callback, so only
    // they take over Ctrl-C; single and oneshot end on it as any program does.
    const bool searches = query.query == TSEP_QUERY_SEQUENCE ||
                          query.query == TSEP_QUERY_DISASSEMBLE ||
                          query.query == TSEP_QUERY_EXPAND || query.query == TSEP_QUERY_OVERLAP;
    ProgressLine progress;
    progress.show = isatty(STDERR_FILENO) == 1;
    if (searches) {
      query.progress = on_progress;
      query.progress_user_data = &progress;
    }
    tsep_result* raw_result = nullptr;
    int32_t status = TSEP_OK;
    if (searches) {
      const InterruptScope interrupts;
      status = tsep_assembly_check(&raw_result, assembly.get(), &query);
    } else {
      status = tsep_assembly_check(&raw_result, assembly.get(), &query);
    }
    progress.clear();
    ResultPtr result(raw_result);
    if (status == TSEP_ERROR_BAD_INPUT) {
      // Geometry and placement are checked here, not while loading: name the file as the
      // loader's messages do.
      throw LibraryError{status, options.file + ": " + tsep_last_error_message()};
    }
    check(status);

    int32_t verdict = 0;
    check(tsep_result_verdict(&verdict, result.get()));
    const std::string document = fetch_text([&](size_t* length, char* buffer, size_t capacity) {
                                   return tsep_result_json(length, buffer, capacity, result.get());
                                 }) +
                                 "\n";
    // With --target, disassemble asks for the sequence that frees the target.
    const std::string asked =
        options.has_target && options.query == "disassemble" ? "sequence" : options.query;
    const std::string report =
        asked == "disassemble"
            ? disassembly_report(result.get(), part_names(assembly.get()), options.max_groups)
            : human_report(result.get(), part_names(assembly.get()), asked, options);
    const std::string out =
        options.json ? document : (cad ? cad_report(assembly.get(), file_format) : "") + report;
    // The files first: when one fails, stdout is still empty, as after any other error.
    if (!options.plan_out.empty() && !write_file("--plan-out", options.plan_out, document)) {
      return kNoInput;
    }
    if (!options.explode.empty()) {
      const int32_t written =
          tsep_result_write_exploded_step(result.get(), options.explode.c_str());
      if (written == TSEP_ERROR_IO) {
        print_error("--explode: " + std::string(tsep_last_error_message()));
        return kNoInput;
      }
      check(written);
    }
    if (!options.svg.empty()) {
      const std::string svg = fetch_text([&](size_t* length, char* buffer, size_t capacity) {
        return tsep_result_svg(length, buffer, capacity, result.get());
      });
      if (!write_file("--svg", options.svg, svg)) return kNoInput;
    }
    if (!write_stdout(out)) return kInternal;
    switch (verdict) {
      case TSEP_VERDICT_SEPARABLE:
        return kSeparable;
      case TSEP_VERDICT_NOT_SEPARABLE:
        return kNotSeparable;
      default:
        return kUndecided;
    }
  } catch (const UsageError& e) {
    print_error(e.message + " (see 'tsep check --help')");
    return kUsage;
  } catch (const LibraryError& e) {
    print_error(e.message);
    return exit_code_for(e.status);
  }
}

}  // namespace tsep::cli
