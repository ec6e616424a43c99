// tsep_bench_unboundedness: Table 6.1 again. For each row a-h (d, n>=, n=, known answer) it
// draws K random homogeneous cells whose answer is known by construction (random_cells.hpp),
// runs the new test (Table 4.1) and the simple test (Section 4.1.2) on the same cells, and
// prints JSON lines: one per cell and method, then one summary per row.
//
//   tsep_bench_unboundedness [--rows a,b,...] [--reps K] [--seed S] [--exact on|off]
//                            [--out FILE]
//
// "seconds" is the float algorithm (stats.seconds - stats.seconds_exact), "seconds_exact" the
// exact re-check of the certificate, "seconds_total" both (stats.seconds). The two methods run
// in alternating order (new first on even repetitions, simple first on odd ones) so that
// neither always profits from warm caches. "seconds_*" are wall-clock times measured by the core
// (stats); "cpu_seconds_total" is the process CPU time around the call (std::clock), which is
// what to compare when the machine is shared (the test is single threaded).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "random_cells.hpp"
#include "tsep/cell.hpp"

namespace tsep::bench {
namespace {

struct TableRow {
  char name;
  int d;
  int n_ge;
  int n_eq;
  bool unbounded;
  // Table 6.1 (SUN Ultra-60, 300 MHz): simple t, f, T; new t_h, unb_h, t_f, unb_f.
  double paper_t;
  int paper_f;
  double paper_T;
  double paper_th;
  bool paper_unb_h;
  double paper_tf;
  bool paper_unb_f;
};

constexpr TableRow kTable[] = {
    {'a', 40, 0, 39, true, 0.1, 1, 0.1, 0.2, true, 0.1, false},
    {'b', 40, 0, 40, false, 7.8, 80, 7.8, 0.2, false, 0.1, false},
    {'c', 200, 0, 199, true, 10, 1, 10, 20, true, 7.6, false},
    {'d', 200, 0, 200, false, 60, 8, 3000, 20, false, 8.1, false},
    {'e', 200, 100, 0, true, 1.1, 1, 1.1, 6.6, true, 0.8, true},
    {'f', 200, 500, 0, false, 976, 8, 48800, 54, false, 119, false},
    {'g', 500, 0, 499, true, 171, 1, 171, 399, true, 135, false},
    {'h', 500, 200, 400, false, 1233, 4, 308250, 841, false, 275, false},
};

struct Options {
  std::string rows = "abcdefgh";
  int reps = 3;
  std::uint64_t seed = 1;
  bool exact = true;
  std::string out;
};

void usage(std::ostream& os) {
  os << "usage: tsep_bench_unboundedness [--rows a,b,...] [--reps K] [--seed S] "
        "[--exact on|off] [--out FILE]\n"
        "  Table 6.1: random homogeneous cells, new (Table 4.1) and simple (4.1.2) test.\n"
        "  --rows   rows of Table 6.1 to run (default a,b,c,d,e,f,g,h)\n"
        "  --reps   cells per row (default 3)\n"
        "  --seed   base seed (default 1); each cell's own seed is printed\n"
        "  --exact  exact re-check of the certificate (default on)\n"
        "  --out    write the JSON lines to FILE (default stdout)\n";
}

std::optional<Options> parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      usage(std::cout);
      return std::nullopt;
    } else if (arg == "--rows") {
      o.rows.clear();
      for (char c : value()) {
        if (c == ',') continue;
        if (c < 'a' || c > 'h')
          throw std::invalid_argument("--rows: unknown row '" + std::string(1, c) + "'");
        o.rows.push_back(c);
      }
    } else if (arg == "--reps") {
      o.reps = std::stoi(value());
      if (o.reps < 1) throw std::invalid_argument("--reps must be >= 1");
    } else if (arg == "--seed") {
      o.seed = std::stoull(value());
    } else if (arg == "--exact") {
      const std::string v = value();
      if (v != "on" && v != "off") throw std::invalid_argument("--exact takes on or off");
      o.exact = v == "on";
    } else if (arg == "--out") {
      o.out = value();
    } else {
      throw std::invalid_argument("unknown option " + arg);
    }
  }
  return o;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double ratio(double num, double den) { return den > 0.0 ? num / den : 0.0; }

struct MethodTimes {
  std::vector<double> seconds, exact, total, cpu;
  int agree = 0;
  int errors = 0;
};

int run(const Options& o) {
  std::ofstream file;
  if (!o.out.empty()) {
    file.open(o.out);
    if (!file) {
      std::cerr << "cannot open " << o.out << "\n";
      return 1;
    }
  }
  std::ostream& out = o.out.empty() ? std::cout : file;
  const UnboundedMethod methods[] = {UnboundedMethod::kNew, UnboundedMethod::kSimple};

  // Warm-up, untimed: the first call pays for page faults and solver set-up.
  {
    Rng rng(o.seed);
    CellParams p;
    p.dimension = 10;
    p.n_ge = 30;
    const GeneratedCell warm = make_bounded_cell(p, rng);
    for (UnboundedMethod m : methods) test_unboundedness(warm.cell, UnboundedOptions{m, o.exact});
  }

  for (char name : o.rows) {
    const TableRow& t = kTable[name - 'a'];
    const char* expected = to_string(t.unbounded ? CellVerdict::kUnbounded : CellVerdict::kBounded);
    MethodTimes times[2];
    bool methods_agree = true;
    for (int rep = 0; rep < o.reps; ++rep) {
      const std::uint64_t seed = mix_seed(o.seed, static_cast<std::uint64_t>(name) * 1000 + rep);
      Rng rng(seed);
      CellParams p;
      p.dimension = t.d;
      p.n_ge = t.n_ge;
      p.n_eq = t.n_eq;
      const auto g0 = std::chrono::steady_clock::now();
      const GeneratedCell g = t.unbounded ? make_unbounded_cell(p, rng) : make_bounded_cell(p, rng);
      const double gen_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
      std::string verdicts[2];
      for (int k = 0; k < 2; ++k) {
        const int m = (rep % 2 == 0) ? k : 1 - k;
        std::cerr << "row " << name << " rep " << rep << " " << to_string(methods[m]) << " ...\n";
        nlohmann::ordered_json line = {{"row", std::string(1, name)},
                                       {"d", t.d},
                                       {"n_ge", t.n_ge},
                                       {"n_eq", t.n_eq},
                                       {"seed", seed},
                                       {"rep", rep},
                                       {"method", to_string(methods[m])},
                                       {"exact_check", o.exact},
                                       {"expected", expected},
                                       {"gen_seconds", gen_seconds}};
        UnboundedOptions uo;
        uo.method = methods[m];
        uo.exact_check = o.exact;
        const auto w0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        try {
          const UnboundedResult r = test_unboundedness(g.cell, uo);
          const double wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
          const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
          const UnboundedStats& s = r.stats;
          const bool agree = r.verdict == g.truth;
          verdicts[m] = to_string(r.verdict);
          line["verdict"] = verdicts[m];
          line["agree"] = agree;
          line["verified"] = r.verified;
          line["lp_solves"] = s.lp_solves;
          line["feasibility_tests"] = s.feasibility_tests;
          line["decided_by_step"] = s.decided_by_step;
          line["rank"] = s.rank;
          line["seconds"] = s.seconds - s.seconds_exact;
          line["seconds_rank"] = s.seconds_rank;
          line["seconds_lp"] = s.seconds_lp;
          line["seconds_exact"] = s.seconds_exact;
          line["seconds_total"] = s.seconds;
          line["seconds_wall"] = wall;
          line["cpu_seconds_total"] = cpu;
          times[m].seconds.push_back(s.seconds - s.seconds_exact);
          times[m].exact.push_back(s.seconds_exact);
          times[m].total.push_back(s.seconds);
          times[m].cpu.push_back(cpu);
          if (agree) ++times[m].agree;
        } catch (const std::exception& e) {
          verdicts[m] = "error";
          line["verdict"] = "error";
          line["agree"] = false;
          line["error"] = e.what();
          ++times[m].errors;
        }
        out << line.dump() << "\n" << std::flush;
      }
      if (verdicts[0] != verdicts[1]) methods_agree = false;
    }
    const double new_s = median(times[0].seconds), simple_s = median(times[1].seconds);
    const double new_t = median(times[0].total), simple_t = median(times[1].total);
    nlohmann::ordered_json summary = {
        {"summary", true},
        {"row", std::string(1, name)},
        {"d", t.d},
        {"n_ge", t.n_ge},
        {"n_eq", t.n_eq},
        {"expected", expected},
        {"reps", o.reps},
        {"exact_check", o.exact},
        {"median_seconds_new", new_s},
        {"median_seconds_simple", simple_s},
        {"median_seconds_exact_new", median(times[0].exact)},
        {"median_seconds_exact_simple", median(times[1].exact)},
        {"median_seconds_total_new", new_t},
        {"median_seconds_total_simple", simple_t},
        {"ratio_simple_over_new", ratio(simple_s, new_s)},
        {"ratio_simple_over_new_total", ratio(simple_t, new_t)},
        {"median_cpu_seconds_total_new", median(times[0].cpu)},
        {"median_cpu_seconds_total_simple", median(times[1].cpu)},
        {"ratio_simple_over_new_cpu", ratio(median(times[1].cpu), median(times[0].cpu))},
        {"agree_new", times[0].agree},
        {"agree_simple", times[1].agree},
        {"errors", times[0].errors + times[1].errors},
        {"all_agree", times[0].agree == o.reps && times[1].agree == o.reps},
        {"methods_agree", methods_agree},
        {"paper_simple_T", t.paper_T},
        {"paper_new", t.paper_th + t.paper_tf},
        {"paper_ratio", t.paper_T / (t.paper_th + t.paper_tf)},
    };
    out << summary.dump() << "\n" << std::flush;
  }
  return 0;
}

}  // namespace
}  // namespace tsep::bench

int main(int argc, char** argv) {
  try {
    const auto options = tsep::bench::parse(argc, argv);
    if (!options) return 0;
    return tsep::bench::run(*options);
  } catch (const std::exception& e) {
    std::cerr << "tsep_bench_unboundedness: " << e.what() << "\n";
    tsep::bench::usage(std::cerr);
    return 2;
  }
}
