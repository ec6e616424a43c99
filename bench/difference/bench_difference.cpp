// tsep_bench_difference: the difference-constraint engine (5.3) against the LP facade on the same
// random difference systems shaped like the D-graph search's: a D-node of `parts` parts in `dim`
// axes (part 0 fixed, one floorgraph-like cell of 1-4 rows per pair, all through a hidden
// placement, so the D-node is feasible), then `doors` door tests, each the rows of one new cell
// of a random pair (some through the placement, some cutting it off: open and closed doors).
//
// Door tests run as dgraph_search.cpp runs them: LP: checkpoint, add_row_q, solve,
// confirm_feasible (exact witness) or exact_farkas, the exact simplex as arbiter, rollback;
// difference: checkpoint, add, feasible(), rollback on one DifferenceSystem built once per
// D-node (as the LP is). The unboundedness test of the D-node: test_unboundedness_exact
// (Table 4.1) against test_unboundedness_difference. Every verdict of the two is compared; a
// disagreement aborts the run.
//
// JSON lines, one per (parts, dim) and kind ("door" / "unbounded"), with both times (CPU seconds
// of the process around the loop, std::clock) and ratio = lp / difference:
//
//   tsep_bench_difference [--parts 3,6,10,20] [--dim 2] [--nodes N] [--doors K] [--seed S]
//                         [--out FILE]
#include <cstdint>
#include <ctime>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lp/linear_program.hpp"
#include "sequence/difference_constraints.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::bench {
namespace {

using detail::DifferenceSystem;
using detail::ExactCell;
using detail::ExactCellRow;
using detail::LinearProgram;
using detail::LpSense;
using detail::LpStatus;
using detail::Q;
using detail::QVector;
using tsep::CellVerdict;

struct Options {
  std::vector<int> parts = {3, 6, 10, 20};
  int dim = 2;
  int nodes = 20;  // D-nodes per size
  int doors = 40;  // door tests per D-node
  std::uint64_t seed = 1;
  std::string out;
};

using Rng = std::mt19937_64;
int uni(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

// x_j - x_i >= c * side on one axis, scaled by a random positive integer (as cells come).
ExactCellRow diff_row(int i, int j, int dim, int axis, const Q& c, Rng& rng) {
  const Q s(uni(rng, 1, 5));
  return {{{dim * j + axis, s}, {dim * i + axis, -s}}, RowType::kGreaterEqual, c * s};
}

// A cell of one pair (i, j) through (slack >= 0) or past (slack < 0) the placement p: one side
// of a separating axis, sometimes with a slab on the other axis (an axis-parallel contact).
std::vector<ExactCellRow> pair_cell(const QVector& p, int i, int j, int dim, bool cut, Rng& rng) {
  std::vector<ExactCellRow> rows;
  const int axis = uni(rng, 0, dim - 1);
  const int side = uni(rng, 0, 1) ? 1 : -1;
  const int a = side > 0 ? i : j;
  const int b = side > 0 ? j : i;
  auto gap = [&](int lo, int hi, int ax) {
    return p[dim * hi + ax] - p[dim * lo + ax];  // x_hi - x_lo at p
  };
  Q slack = cut ? Q(-uni(rng, 1, 8)) : Q(uni(rng, 0, 4));
  rows.push_back(diff_row(a, b, dim, axis, gap(a, b, axis) - slack, rng));
  if (dim > 1 && uni(rng, 0, 1)) {
    const int other = (axis + 1) % dim;
    rows.push_back(diff_row(i, j, dim, other, gap(i, j, other) - Q(uni(rng, 0, 6)), rng));
    rows.push_back(diff_row(j, i, dim, other, gap(j, i, other) - Q(uni(rng, 0, 6)), rng));
  }
  return rows;
}

struct Node {
  int parts, dim;
  std::vector<ExactCellRow> rows;
  std::vector<std::vector<ExactCellRow>> doors;
};

Node random_node(int parts, int dim, int doors, Rng& rng) {
  Node nd{parts, dim, {}, {}};
  QVector p(parts * dim);
  for (int k = 0; k < parts * dim; ++k) p[k] = k < dim ? Q(0) : Q(uni(rng, -40, 40));
  for (int a = 0; a < dim; ++a) nd.rows.push_back({{{a, Q(1)}}, RowType::kEqual, Q(0)});
  for (int i = 0; i < parts; ++i) {
    for (int j = i + 1; j < parts; ++j) {
      auto c = pair_cell(p, i, j, dim, false, rng);
      nd.rows.insert(nd.rows.end(), c.begin(), c.end());
    }
  }
  for (int d = 0; d < doors; ++d) {
    const int i = uni(rng, 0, parts - 2);
    const int j = uni(rng, i + 1, parts - 1);
    nd.doors.push_back(pair_cell(p, i, j, dim, uni(rng, 0, 2) == 0, rng));
  }
  return nd;
}

LpSense sense_of(RowType t) {
  return t == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual;
}

// dgraph_search.cpp's door_open.
bool lp_door(LinearProgram& lp, const std::vector<ExactCellRow>& cell) {
  const int mark = lp.checkpoint();
  for (const ExactCellRow& r : cell) lp.add_row_q(r.entries, sense_of(r.type), r.b);
  std::optional<QVector> witness;
  LpStatus st = lp.confirm_feasible(lp.solve(), witness);
  bool open;
  if (st == LpStatus::kOptimal) {
    open = true;
  } else if (st == LpStatus::kInfeasible && lp.exact_farkas()) {
    open = false;
  } else {
    open = lp.solve_exact() == LpStatus::kOptimal;
  }
  lp.rollback(mark);
  return open;
}

bool diff_door(DifferenceSystem& sys, const std::vector<ExactCellRow>& cell) {
  const int mark = sys.checkpoint();
  sys.add_rows(cell);
  const bool open = sys.feasible();
  sys.rollback(mark);
  return open;
}

double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stoi(item));
  return v;
}

int run(const Options& o, std::ostream& out) {
  for (int parts : o.parts) {
    Rng rng(o.seed * 1000003 + static_cast<std::uint64_t>(parts));
    std::vector<Node> nodes;
    for (int k = 0; k < o.nodes; ++k) nodes.push_back(random_node(parts, o.dim, o.doors, rng));
    const int n = parts * o.dim;
    // Door tests.
    std::vector<char> lp_open, diff_open;
    double t0 = cpu();
    for (const Node& nd : nodes) {
      LinearProgram lp(n);
      for (const ExactCellRow& r : nd.rows) lp.add_row_q(r.entries, sense_of(r.type), r.b);
      for (const auto& door : nd.doors) lp_open.push_back(lp_door(lp, door));
    }
    const double lp_seconds = cpu() - t0;
    t0 = cpu();
    for (const Node& nd : nodes) {
      DifferenceSystem sys(n, o.dim);
      sys.add_rows(nd.rows);
      for (const auto& door : nd.doors) diff_open.push_back(diff_door(sys, door));
    }
    const double diff_seconds = cpu() - t0;
    if (lp_open != diff_open) {
      std::cerr << "door verdicts disagree at parts=" << parts << "\n";
      return 2;
    }
    int open = 0;
    for (char c : diff_open) open += c;
    const int tests = static_cast<int>(diff_open.size());
    out << nlohmann::json{{"bench", "difference"},
                          {"kind", "door"},
                          {"parts", parts},
                          {"dim", o.dim},
                          {"node_rows", nodes.front().rows.size()},
                          {"tests", tests},
                          {"open", open},
                          {"lp_seconds", lp_seconds},
                          {"difference_seconds", diff_seconds},
                          {"lp_us_per_test", 1e6 * lp_seconds / tests},
                          {"difference_us_per_test", 1e6 * diff_seconds / tests},
                          {"ratio", diff_seconds > 0 ? lp_seconds / diff_seconds : 0.0}}
               .dump()
        << "\n";
    // Unboundedness test of each D-node, and of the D-node with each of its first 3 doors' rows
    // (successor-like cells, some empty).
    std::vector<ExactCell> cells;
    for (const Node& nd : nodes) {
      cells.push_back({n, nd.rows});
      for (std::size_t d = 0; d < nd.doors.size() && d < 3; ++d) {
        ExactCell c{n, nd.rows};
        c.rows.insert(c.rows.end(), nd.doors[d].begin(), nd.doors[d].end());
        cells.push_back(std::move(c));
      }
    }
    std::vector<CellVerdict> lp_v, diff_v;
    t0 = cpu();
    for (const ExactCell& c : cells)
      lp_v.push_back(detail::test_unboundedness_exact(c, {}).verdict);
    const double lp_u = cpu() - t0;
    t0 = cpu();
    for (const ExactCell& c : cells) {
      diff_v.push_back(detail::test_unboundedness_difference(c, o.dim)->verdict);
    }
    const double diff_u = cpu() - t0;
    if (lp_v != diff_v) {
      std::cerr << "unboundedness verdicts disagree at parts=" << parts << "\n";
      return 2;
    }
    int unb = 0, empty = 0;
    for (CellVerdict v : diff_v) {
      unb += v == CellVerdict::kUnbounded;
      empty += v == CellVerdict::kEmpty;
    }
    const int cn = static_cast<int>(cells.size());
    out << nlohmann::json{{"bench", "difference"},
                          {"kind", "unbounded"},
                          {"parts", parts},
                          {"dim", o.dim},
                          {"tests", cn},
                          {"unbounded", unb},
                          {"empty", empty},
                          {"lp_seconds", lp_u},
                          {"difference_seconds", diff_u},
                          {"lp_us_per_test", 1e6 * lp_u / cn},
                          {"difference_us_per_test", 1e6 * diff_u / cn},
                          {"ratio", diff_u > 0 ? lp_u / diff_u : 0.0}}
               .dump()
        << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace tsep::bench

int main(int argc, char** argv) {
  tsep::bench::Options o;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
        return argv[++i];
      };
      if (arg == "--parts") {
        o.parts = tsep::bench::parse_list(value());
      } else if (arg == "--dim") {
        o.dim = std::stoi(value());
      } else if (arg == "--nodes") {
        o.nodes = std::stoi(value());
      } else if (arg == "--doors") {
        o.doors = std::stoi(value());
      } else if (arg == "--seed") {
        o.seed = std::stoull(value());
      } else if (arg == "--out") {
        o.out = value();
      } else {
        std::cerr << "usage: tsep_bench_difference [--parts 3,6,10,20] [--dim 2] [--nodes N] "
                     "[--doors K] [--seed S] [--out FILE]\n";
        return arg == "--help" || arg == "-h" ? 0 : 1;
      }
    }
    for (int p : o.parts) {
      if (p < 2) throw std::invalid_argument("--parts: at least 2 parts");
    }
    if (o.dim < 1 || o.nodes < 1 || o.doors < 1) throw std::invalid_argument("bad option value");
    if (!o.out.empty()) {
      std::ofstream f(o.out);
      return tsep::bench::run(o, f);
    }
    return tsep::bench::run(o, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "tsep_bench_difference: " << e.what() << "\n";
    return 1;
  }
}
