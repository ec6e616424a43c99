// bench/oneshot: one-shot separability on extensible 2D families and on assembly files, with and
// without the base-cell reduction (2.2.4), JSON lines out.
//
// Family "chevrons" (no initially separated pair, in the spirit of the dissertation's Fig. 6.2;
// geometry designed for tsep): k nested chevrons ">" whose diagonal arms touch; each chevron's
// convex hull contains all inner ones, so no pair is separated by a line and Table 2.1 applies:
// one unboundedness test in 2k dimensions. The innermost part is held still; the others leave to
// the right (each relative to its inner neighbour within the opening of the V).
//
// Files (--file F, repeatable): every query below on that assembly; the instance is named by
// the file's base name. The oneshot query runs with and without the reduction ("reduction":
// true/false) so that the counts of unboundedness tests can be compared in the same run;
// "naive_cells" is 2^disjunctions, the cells of the full disjunctive normal form.
//
// Usage: tsep_bench_oneshot [--max-k K] [--file F]... [--min-hands] [--out FILE]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "tsep/assembly.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace {

tsep::Assembly chevrons(int k) {
  tsep::Assembly a;
  a.dimension = 2;
  const double h = 2.0 * k + 4.0;  // arm height, the same for every chevron
  for (int i = 0; i < k; ++i) {
    tsep::Part p;
    p.name = "c";
    p.name += std::to_string(i);
    const double c_in = i, c_out = i + 1.0;  // tips of the inner and outer V
    if (i == 0) {
      p.regions.push_back(tsep::Polygon2{{{c_out, 0}, {c_out - h, h}, {c_out - h, -h}}, {}});
    } else {
      p.regions.push_back(tsep::Polygon2{
          {{c_out, 0}, {c_out - h, h}, {c_in - h, h}, {c_in, 0}, {c_in - h, -h}, {c_out - h, -h}},
          {}});
    }
    a.parts.push_back(std::move(p));
  }
  return a;
}

struct Run {
  tsep::Query query;
  bool reduction;
  bool min_hands;
  bool naive = false;  // every cell of the disjunctive normal form instead of branch and bound
};

void measure(std::ostream& out, const std::string& family, const tsep::Assembly& a,
             const Run& run) {
  tsep::QueryOptions o;
  o.query = run.query;
  o.reduction = run.reduction;
  o.min_hands = run.min_hands;
  o.branch_and_bound = !run.naive;
  o.time_limit = 600.0;
  const auto t0 = std::chrono::steady_clock::now();
  const tsep::QueryResult r = tsep::check_assembly(a, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out << "{\"family\":\"" << family << "\",\"k\":" << a.parts.size() << ",\"query\":\""
      << tsep::to_string(run.query) << "\",\"reduction\":" << (run.reduction ? "true" : "false")
      << ",\"min_hands\":" << (run.min_hands ? "true" : "false") << ",\"search\":\""
      << (run.naive ? "naive_dnf" : "branch_and_bound") << "\",\"verdict\":\""
      << tsep::to_string(r.verdict) << "\",\"verified\":" << (r.verified ? "true" : "false")
      << ",\"hands\":" << r.hands << ",\"hands_minimal\":" << r.hands_minimal
      << ",\"disjunctions\":" << r.stats.disjunctions
      << ",\"disjunctions_left\":" << r.stats.disjunctions_left
      << ",\"naive_cells\":" << std::ldexp(1.0, static_cast<int>(r.stats.disjunctions))
      << ",\"unboundedness_tests\":" << r.stats.unboundedness_tests
      << ",\"lp_solves\":" << r.stats.lp_solves << ",\"seconds_query\":" << r.stats.seconds
      << ",\"seconds_wall\":" << wall << "}\n";
  out.flush();
}

std::string base_name(const std::string& path) {
  std::string b = path.substr(path.find_last_of('/') + 1);
  const auto dot = b.rfind(".json");
  return dot == std::string::npos ? b : b.substr(0, dot);
}

}  // namespace

int main(int argc, char** argv) {
  int max_k = 32;
  bool min_hands = false;
  std::string out_path;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--max-k") && i + 1 < argc) {
      max_k = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--file") && i + 1 < argc) {
      files.emplace_back(argv[++i]);
    } else if (!std::strcmp(argv[i], "--min-hands")) {
      min_hands = true;
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out_path = argv[++i];
    } else {
      std::cerr << "usage: tsep_bench_oneshot [--max-k K] [--file F]... [--min-hands] "
                   "[--out FILE]\n";
      return 64;
    }
  }
  std::ofstream file;
  if (!out_path.empty()) file.open(out_path);
  std::ostream& out = out_path.empty() ? std::cout : file;
  std::vector<Run> runs = {{tsep::Query::kSingle, true, false},
                           {tsep::Query::kOneshot, true, false},
                           {tsep::Query::kOneshot, false, false}};
  if (min_hands) runs.push_back({tsep::Query::kOneshot, true, true});
  std::vector<Run> file_runs = runs;
  file_runs.push_back({tsep::Query::kOneshot, false, false, true});
  file_runs.push_back({tsep::Query::kOneshot, true, false, true});
  try {
    for (int k = 2; k <= max_k; k *= 2) {
      const tsep::Assembly a = chevrons(k);
      for (const Run& r : runs) measure(out, "chevrons", a, r);
    }
    for (const std::string& f : files) {
      const tsep::Assembly a = tsep::read_assembly_file(f);
      for (const Run& r : file_runs) measure(out, base_name(f), a, r);
    }
  } catch (const std::exception& e) {
    std::cerr << "tsep_bench_oneshot: " << e.what() << "\n";
    return 65;
  }
  return 0;
}
