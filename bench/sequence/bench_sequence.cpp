// bench/sequence: the sequence query (Chapter 3) on assembly files, basic (Table 3.1) against
// improved (D-node reduction by triples, Table 3.3) in the same run, with the columns of Tables
// 6.2 and 6.3: T (D-nodes), D (door tests), V (candidates already visited), seconds. JSON lines
// out, one per file and variant, and a text table on stderr.
//
// Usage: tsep_bench_sequence [--time-limit S] [--query sequence|expand] [--only basic|improved]
//                            [--simplex] [--out FILE] FILE...
// --simplex: door and cell tests always by the simplex (no difference-constraint engine), to
// compare on axis-parallel examples.
#include <chrono>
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

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string b = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = b.rfind('.');
  return dot == std::string::npos ? b : b.substr(0, dot);
}

}  // namespace

int main(int argc, char** argv) {
  double time_limit = 60.0;
  std::string out_path, only;
  tsep::Query query = tsep::Query::kSequence;
  bool simplex = false;  // --simplex: no difference-constraint engine (5.3)
  std::vector<std::string> files;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--time-limit" && a + 1 < argc) {
      time_limit = std::stod(argv[++a]);
    } else if (arg == "--out" && a + 1 < argc) {
      out_path = argv[++a];
    } else if (arg == "--simplex") {
      simplex = true;
    } else if (arg == "--only" && a + 1 < argc) {
      only = argv[++a];
    } else if (arg == "--query" && a + 1 < argc) {
      const std::string q = argv[++a];
      query = q == "expand" ? tsep::Query::kExpand : tsep::Query::kSequence;
    } else if (!arg.empty() && arg[0] != '-') {
      files.push_back(arg);
    } else {
      std::cerr << "usage: tsep_bench_sequence [--time-limit S] [--query sequence|expand] "
                   "[--only basic|improved] [--simplex] [--out FILE] FILE...\n";
      return 64;
    }
  }
  std::ofstream file_out;
  if (!out_path.empty()) file_out.open(out_path);
  std::ostream& out = out_path.empty() ? std::cout : file_out;
  std::fprintf(stderr, "%-28s %-9s %-14s %9s %9s %9s %10s %7s\n", "example", "variant", "verdict",
               "T", "D", "V", "seconds", "entries");
  for (const std::string& path : files) {
    tsep::Assembly assembly;
    try {
      assembly = tsep::read_assembly_file(path);
    } catch (const std::exception& e) {
      std::cerr << path << ": " << e.what() << "\n";
      return 65;
    }
    for (const bool improved : {false, true}) {
      if ((only == "basic" && improved) || (only == "improved" && !improved)) continue;
      tsep::QueryOptions opt;
      opt.query = query;
      opt.time_limit = time_limit;
      opt.difference_constraints = !simplex;
      opt.dnode_reduction = improved ? tsep::DnodeReduction::kTriples : tsep::DnodeReduction::kNone;
      const auto t0 = std::chrono::steady_clock::now();
      tsep::QueryResult r;
      try {
        r = tsep::check_assembly(assembly, opt);
      } catch (const std::exception& e) {
        std::cerr << path << ": " << e.what() << "\n";
        return 70;
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const char* variant = improved ? "improved" : "basic";
      const double entries =
          r.stats.cells > 0 ? static_cast<double>(r.stats.dnode_entries) / r.stats.cells : 0.0;
      std::fprintf(stderr, "%-28s %-9s %-14s %9ld %9ld %9ld %10.3f %7.1f\n",
                   base_name(path).c_str(), variant, tsep::to_string(r.verdict), r.stats.cells,
                   r.stats.door_tests, r.stats.visited, seconds, entries);
      out << "{\"example\": \"" << base_name(path) << "\", \"parts\": " << assembly.parts.size()
          << ", \"query\": \"" << tsep::to_string(query) << "\", \"variant\": \"" << variant
          << "\", \"engine\": \"" << (simplex ? "simplex" : "auto") << "\", \"verdict\": \""
          << tsep::to_string(r.verdict) << "\", \"steps\": " << r.plan.steps.size()
          << ", \"T\": " << r.stats.cells << ", \"D\": " << r.stats.door_tests
          << ", \"V\": " << r.stats.visited
          << ", \"unboundedness_tests\": " << r.stats.unboundedness_tests
          << ", \"lp_solves\": " << r.stats.lp_solves << ", \"mean_entries\": " << entries
          << ", \"guard_tests\": " << r.stats.guard_tests << ", \"readded\": " << r.stats.readded
          << ", \"seconds\": " << seconds << "}\n";
    }
  }
  return 0;
}
