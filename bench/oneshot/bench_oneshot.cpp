// bench/oneshot: one-shot separability on extensible 2D families, JSON lines out.
//
// Family "chevrons" (a family with no initially separated pair, in the spirit of the
// dissertation's Fig. 6.2; geometry designed for tsep): k nested chevrons ">" whose diagonal
// arms touch; each chevron's convex hull contains all inner ones, so no pair is separated by a
// line and Table 2.1 applies: one unboundedness test in 2k dimensions. The innermost part is
// held still; the others leave to the right (each relative to its inner neighbour within the
// opening of the V).
//
// Usage: tsep_bench_oneshot [--max-k K] [--out FILE]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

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

}  // namespace

int main(int argc, char** argv) {
  int max_k = 32;
  std::string out_path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--max-k") && i + 1 < argc) {
      max_k = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out_path = argv[++i];
    } else {
      std::cerr << "usage: tsep_bench_oneshot [--max-k K] [--out FILE]\n";
      return 64;
    }
  }
  std::ofstream file;
  if (!out_path.empty()) file.open(out_path);
  std::ostream& out = out_path.empty() ? std::cout : file;
  for (int k = 2; k <= max_k; k *= 2) {
    const tsep::Assembly a = chevrons(k);
    for (tsep::Query q : {tsep::Query::kSingle, tsep::Query::kOneshot}) {
      tsep::QueryOptions o;
      o.query = q;
      const auto t0 = std::chrono::steady_clock::now();
      const tsep::QueryResult r = tsep::check_assembly(a, o);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      out << "{\"family\":\"chevrons\",\"k\":" << k << ",\"query\":\"" << tsep::to_string(q)
          << "\",\"verdict\":\"" << tsep::to_string(r.verdict)
          << "\",\"verified\":" << (r.verified ? "true" : "false") << ",\"hands\":" << r.hands
          << ",\"unboundedness_tests\":" << r.stats.unboundedness_tests
          << ",\"lp_solves\":" << r.stats.lp_solves << ",\"seconds_query\":" << r.stats.seconds
          << ",\"seconds_wall\":" << wall << "}\n";
      out.flush();
    }
  }
  return 0;
}
