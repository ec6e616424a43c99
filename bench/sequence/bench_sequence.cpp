// bench/sequence: the sequence query (Chapter 3) on assembly files, basic (Table 3.1) against
// improved (D-node reduction by triples, Table 3.3) in the same run, with the columns of Tables
// 6.2 and 6.3: T (D-nodes), D (door tests), V (candidates already visited), seconds; per search
// order (3.5.1 A) and visited store (5.2) when asked, with the bytes held by the store and the
// peak resident set size (VmHWM). JSON lines out, one per file, variant, order and store, and a
// text table on stderr.
//
// Usage: tsep_bench_sequence [--time-limit S] [--max-cells N] [--query sequence|expand]
//                            [--only basic|improved|construct|all|auto] [--order NAME|all]
//                            [--visited hash|trie|both] [--decouple on|off|both] [--isolate]
//                            [--simplex] [--no-cover] [--out FILE] FILE...
// --decouple: independent subproblems searched apart (on, the library's default), or one search
// over all parts (off; the variant's name gets "-1"), or both.
// --max-cells: stop after N D-nodes (equal work for comparing stores on searches that a time
// limit would cut at different points). --only construct: D-node construction (3.4.4.2) instead
// of triples; all: basic, improved and construct. --only auto: the library's default reduction
// (DnodeReduction::kAuto) instead of basic and improved. --order: depth_first (default), h, h0,
// counters, active, or all of them. --visited: the library's default store unless given. --isolate:
// each run in a child process (fork), so that its peak RSS is its own (VmHWM only grows in one
// process). The store's lookups and insertions are timed (two clock reads each, included in
// seconds). --no-cover: the improved search counts only equal tuples as visited, not those whose
// cell a stored reduced D-node contains (QueryOptions::cover). --simplex: door and cell tests
// always by the simplex (no difference-constraint engine),
// to compare on axis-parallel examples.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "sequence/dgraph_search.hpp"  // the visited store's report (internal)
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

// VmHWM of this process in kB (0 if /proc is not there).
long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

struct Run {
  std::string variant;
  tsep::DnodeReduction reduction;
  tsep::SearchOrder order;
  tsep::VisitedStore store;
  bool decouple;
};

const char* usage =
    "usage: tsep_bench_sequence [--time-limit S] [--max-cells N] [--query sequence|expand] "
    "[--only basic|improved|construct|all|auto] [--order depth_first|h|h0|counters|active|all] "
    "[--visited hash|trie|both] [--decouple on|off|both] [--isolate] [--simplex] [--no-cover] "
    "[--out FILE] "
    "FILE...\n";

}  // namespace

int main(int argc, char** argv) {
  double time_limit = 60.0;
  long max_cells = 0;
  std::string out_path, only;
  tsep::Query query = tsep::Query::kSequence;
  bool simplex = false;  // --simplex: no difference-constraint engine (5.3)
  bool cover = true;     // --no-cover: equal tuples only count as visited
  bool isolate = false;
  std::vector<tsep::SearchOrder> orders{tsep::SearchOrder::kDepthFirst};
  std::vector<tsep::VisitedStore> stores{tsep::QueryOptions{}.visited};
  std::vector<bool> decouples{true};  // --decouple: independent subproblems (3.5.3)
  std::vector<std::string> files;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--time-limit" && a + 1 < argc) {
      time_limit = std::stod(argv[++a]);
    } else if (arg == "--max-cells" && a + 1 < argc) {
      max_cells = std::stol(argv[++a]);
    } else if (arg == "--out" && a + 1 < argc) {
      out_path = argv[++a];
    } else if (arg == "--simplex") {
      simplex = true;
    } else if (arg == "--no-cover") {
      cover = false;
    } else if (arg == "--isolate") {
      isolate = true;
    } else if (arg == "--only" && a + 1 < argc) {
      only = argv[++a];
    } else if (arg == "--query" && a + 1 < argc) {
      const std::string q = argv[++a];
      query = q == "expand" ? tsep::Query::kExpand : tsep::Query::kSequence;
    } else if (arg == "--order" && a + 1 < argc) {
      const std::string o = argv[++a];
      if (o == "all") {
        orders = {tsep::SearchOrder::kDepthFirst, tsep::SearchOrder::kNearCurrent,
                  tsep::SearchOrder::kNearInitial, tsep::SearchOrder::kCounters,
                  tsep::SearchOrder::kActiveParts};
      } else if (auto parsed = tsep::search_order_from_string(o)) {
        orders = {*parsed};
      } else {
        std::cerr << usage;
        return 64;
      }
    } else if (arg == "--decouple" && a + 1 < argc) {
      const std::string d = argv[++a];
      if (d == "both") {
        decouples = {true, false};
      } else if (d == "on" || d == "off") {
        decouples = {d == "on"};
      } else {
        std::cerr << usage;
        return 64;
      }
    } else if (arg == "--visited" && a + 1 < argc) {
      const std::string v = argv[++a];
      if (v == "both") {
        stores = {tsep::VisitedStore::kHash, tsep::VisitedStore::kTrie};
      } else if (auto parsed = tsep::visited_store_from_string(v)) {
        stores = {*parsed};
      } else {
        std::cerr << usage;
        return 64;
      }
    } else if (!arg.empty() && arg[0] != '-') {
      files.push_back(arg);
    } else {
      std::cerr << usage;
      return 64;
    }
  }
  std::vector<std::pair<std::string, tsep::DnodeReduction>> variants;
  if (only == "auto") {
    variants = {{"auto", tsep::DnodeReduction::kAuto}};
  } else if (only == "construct") {
    variants = {{"construct", tsep::DnodeReduction::kConstruction}};
  } else if (only == "all") {
    variants = {{"basic", tsep::DnodeReduction::kNone},
                {"improved", tsep::DnodeReduction::kTriples},
                {"construct", tsep::DnodeReduction::kConstruction}};
  } else {
    if (only != "improved") variants.emplace_back("basic", tsep::DnodeReduction::kNone);
    if (only != "basic") variants.emplace_back("improved", tsep::DnodeReduction::kTriples);
  }
  std::vector<Run> runs;
  for (const auto& [name, reduction] : variants) {
    for (tsep::SearchOrder o : orders) {
      for (tsep::VisitedStore s : stores) {
        for (bool d : decouples) runs.push_back({d ? name : name + "-1", reduction, o, s, d});
      }
    }
  }
  std::ofstream file_out;
  if (!out_path.empty()) file_out.open(out_path);
  std::ostream& out = out_path.empty() ? std::cout : file_out;
  std::fprintf(stderr, "%-24s %-8s %-11s %-5s %-13s %8s %9s %8s %9s %6s %9s %8s %9s\n", "example",
               "variant", "order", "store", "verdict", "T", "D", "V", "seconds", "entr", "store_kB",
               "store_ms", "rss_kB");
  for (const std::string& path : files) {
    tsep::Assembly assembly;
    try {
      assembly = tsep::read_assembly_file(path);
    } catch (const std::exception& e) {
      std::cerr << path << ": " << e.what() << "\n";
      return 65;
    }
    for (const Run& run : runs) {
      pid_t child = -1;
      if (isolate) {
        out.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        child = fork();
        if (child < 0) {
          std::perror("fork");
          return 71;
        }
        if (child > 0) {
          int status = 0;
          waitpid(child, &status, 0);
          if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            std::cerr << path << ": the run in a child process failed\n";
            return WIFEXITED(status) ? WEXITSTATUS(status) : 70;
          }
          continue;
        }
      }
      tsep::QueryOptions opt;
      opt.query = query;
      opt.time_limit = time_limit;
      opt.max_cells = max_cells;
      opt.difference_constraints = !simplex;
      opt.dnode_reduction = run.reduction;
      opt.order = run.order;
      opt.visited = run.store;
      opt.decouple = run.decouple;
      opt.cover = cover;
      tsep::detail::time_visited_store(true);
      tsep::detail::take_visited_store_report();
      const auto t0 = std::chrono::steady_clock::now();
      tsep::QueryResult r;
      try {
        r = tsep::check_assembly(assembly, opt);
      } catch (const std::exception& e) {
        std::cerr << path << ": " << e.what() << "\n";
        if (isolate) _exit(70);
        return 70;
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const tsep::detail::VisitedStoreReport store = tsep::detail::take_visited_store_report();
      const std::size_t store_bytes = store.bytes;
      const long rss = peak_rss_kb();
      const double entries =
          r.stats.cells > 0 ? static_cast<double>(r.stats.dnode_entries) / r.stats.cells : 0.0;
      std::fprintf(
          stderr, "%-24s %-8s %-11s %-5s %-13s %8ld %9ld %8ld %9.3f %6.1f %9.0f %8.1f %9ld\n",
          base_name(path).c_str(), run.variant.c_str(), tsep::to_string(run.order),
          tsep::to_string(run.store), tsep::to_string(r.verdict), r.stats.cells, r.stats.door_tests,
          r.stats.visited, seconds, entries, store_bytes / 1024.0, store.seconds * 1000.0, rss);
      out << "{\"example\": \"" << base_name(path) << "\", \"parts\": " << assembly.parts.size()
          << ", \"query\": \"" << tsep::to_string(query) << "\", \"variant\": \"" << run.variant
          << "\", \"order\": \"" << tsep::to_string(run.order) << "\", \"visited\": \""
          << tsep::to_string(run.store) << "\", \"engine\": \"" << (simplex ? "simplex" : "auto")
          << "\", \"decouple\": " << (run.decouple ? "true" : "false")
          << ", \"subproblems\": " << r.stats.subproblems << ", \"verdict\": \""
          << tsep::to_string(r.verdict) << "\", \"reason\": \"" << r.reason
          << "\", \"steps\": " << r.plan.steps.size() << ", \"T\": " << r.stats.cells
          << ", \"D\": " << r.stats.door_tests << ", \"V\": " << r.stats.visited
          << ", \"unboundedness_tests\": " << r.stats.unboundedness_tests
          << ", \"lp_solves\": " << r.stats.lp_solves << ", \"mean_entries\": " << entries
          << ", \"guard_tests\": " << r.stats.guard_tests << ", \"readded\": " << r.stats.readded
          << ", \"covered\": " << r.stats.covered << ", \"cover\": " << (cover ? "true" : "false")
          << ", \"store_bytes\": " << store_bytes << ", \"store_seconds\": " << store.seconds
          << ", \"store_operations\": " << store.operations << ", \"peak_rss_kb\": " << rss
          << ", \"isolated\": " << (isolate ? "true" : "false") << ", \"seconds\": " << seconds
          << "}\n";
      if (isolate) {
        out.flush();
        std::cerr.flush();
        _exit(0);
      }
    }
  }
  return 0;
}
