// tsep_bench_floorgraph_3d FILE [--stages all|partition|both] [--pairs touching|all]
//
// Builds the floorgraph of every pair of a 3D assembly (tsep-assembly JSON or a puzzle file) and
// prints per pair: obstacle pieces, their facets, cells (unbounded, lower-dimensional), edges and
// milliseconds; then the totals. --stages both (default) also builds the bare partition (no
// growing, no pruning) of every pair, the baseline the stages are measured against in the same
// run. --pairs touching lists only pairs whose initial placement touches the obstacle.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "cspace/floorgraph_3d.hpp"
#include "sequence/scene_3d.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Totals {
  long cells = 0, unbounded = 0, lower = 0, edges = 0;
  double ms = 0.0;
};

Totals build_all(const tsep::Assembly& a, const tsep::detail::Scene3& sc,
                 const tsep::detail::Floorgraph3Options& o, bool print, bool only_touching) {
  using namespace tsep::detail;
  Totals t;
  for (const PairSpace3& pr : sc.pairs) {
    const auto t0 = Clock::now();
    const Floorgraph3 g = build_floorgraph_3d(pr, o);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    long facets = 0;
    for (const ObstaclePiece3& p : pr.obstacle) facets += static_cast<long>(p.normals.size());
    long unbounded = 0, lower = 0, edges = 0;
    for (const FloorCell3& c : g.cells) {
      unbounded += !c.bounded;
      lower += !c.eq.empty();
    }
    for (const auto& nb : g.neighbors) edges += static_cast<long>(nb.size());
    edges /= 2;
    // Touching: the origin lies on the boundary of some piece (every offset >= 0, one = 0).
    bool touching = false;
    for (const ObstaclePiece3& p : pr.obstacle) {
      bool inside = true, on = false;
      for (const Q& c : p.offsets) {
        inside = inside && sgn(c) >= 0;
        on = on || sgn(c) == 0;
      }
      touching = touching || (inside && on);
    }
    if (print && (!only_touching || touching)) {
      std::printf("%-24s %-24s %6zu %7ld %6zu %6ld %6ld %7ld %9.1f\n", a.parts[pr.i].name.c_str(),
                  a.parts[pr.j].name.c_str(), pr.obstacle.size(), facets, g.cells.size(), unbounded,
                  lower, edges, ms);
    }
    t.cells += static_cast<long>(g.cells.size());
    t.unbounded += unbounded;
    t.lower += lower;
    t.edges += edges;
    t.ms += ms;
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: tsep_bench_floorgraph_3d FILE [--stages all|partition|both] "
                 "[--pairs touching|all]\n");
    return 64;
  }
  std::string stages = "both";
  bool only_touching = false;
  for (int k = 2; k + 1 < argc; k += 2) {
    if (std::strcmp(argv[k], "--stages") == 0) stages = argv[k + 1];
    if (std::strcmp(argv[k], "--pairs") == 0)
      only_touching = std::strcmp(argv[k + 1], "touching") == 0;
  }
  try {
    tsep::Assembly a = tsep::read_assembly_file(argv[1]);
    tsep::normalize_assembly(a);
    if (a.dimension != 3) {
      std::fprintf(stderr, "not a 3D assembly\n");
      return 65;
    }
    const auto s0 = Clock::now();
    const tsep::detail::Scene3 sc = tsep::detail::build_scene_3d(a, tsep::QueryOptions{});
    tsep::detail::ensure_pair_spaces_3d(sc);  // parts of boxes leave them for later
    const double scene_ms = std::chrono::duration<double, std::milli>(Clock::now() - s0).count();
    std::printf("%s: %d parts, %zu pairs, scene (pieces, Minkowski sums) %.1f ms\n", argv[1], sc.k,
                sc.pairs.size(), scene_ms);
    auto report = [&](const char* name, const tsep::detail::Floorgraph3Options& o, bool print) {
      if (print) {
        std::printf("%-24s %-24s %6s %7s %6s %6s %6s %7s %9s\n", "part i", "part j", "pieces",
                    "facets", "cells", "unbnd", "lower", "edges", "ms");
      }
      const Totals t = build_all(a, sc, o, print, only_touching);
      std::printf(
          "%-10s total: cells %ld (unbounded %ld, lower-dimensional %ld), edges %ld, "
          "%.1f ms\n",
          name, t.cells, t.unbounded, t.lower, t.edges, t.ms);
    };
    if (stages == "all" || stages == "both")
      report("stages", tsep::detail::Floorgraph3Options{}, true);
    if (stages == "partition" || stages == "both") {
      tsep::detail::Floorgraph3Options bare;
      bare.grow = false;
      bare.prune = false;
      report("partition", bare, stages == "partition");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 65;
  }
  return 0;
}
