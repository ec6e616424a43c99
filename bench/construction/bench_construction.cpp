// tsep_bench_construction: D-node reduction by construction (3.4.4.2) on random overlap-free
// placements of k equal convex parts, as in 6.3.4: the number of constraints of the cell built
// around each placement with the orders CH, CF and RH (Table 6.5: mean and empirical standard
// deviation over the placements), the least-squares fit a k^2 + b k + c of the means per order
// and shape (Table 6.6), the complete D-node size k(k-1)/2 beside it, and the time per placement.
//
// Shapes (examples/2d/gen_random_boxes.py): box, the 2 x 2 square; triangle, the right triangle
// with legs 3; octagon, the simple octagon of width 4. Placements: every part at a random
// position, a multiple of 1/64, in the square [0, L - w]^2 (w the shape's width), rejecting
// positions whose part overlaps an earlier one (exact, touching allowed), with
// L = sqrt(k * area / density): the parts cover the fraction `density` of the square, the same
// for every k (default 0.3, cluttered: every part has neighbours on most sides; sequential
// placement restarts when it jams). The dissertation does not give its density; CF and RH
// match its Table 6.6 at every density tried, CH only at sparse ones (--density 0.02 or less,
// docs/bench-construction.md). No part is fixed (the scene holds the first one still). Every
// safety verdict is exact (--float: the float simplex's verdict alone, to see what exactness
// costs). The RH seed of each construction and each placement derive from --seed.
//
// --layout regular (boxes only): the boxes "arranged with some clearance between them to form a
// regular square" of 6.3.4, where CF is said to beat CH. ceil(sqrt(k)) boxes per row, row by
// row, --clearance C between neighbours (a multiple of 1/64, default 1/2), each box moved by an
// independent multiple of 1/64 in [0, J] in x and in y (--jitter J <= C, default 0). Without
// jitter there is one placement (--placements is ignored), and CH's many exact ties are broken
// by the pair index.
//
//   tsep_bench_construction [--shapes box,triangle,octagon] [--k 3,4,5,10,15,...,50]
//       [--placements N] [--seed S] [--density D] [--layout random|regular] [--clearance C]
//       [--jitter J] [--orders CH,CF,RH] [--floorgraph] [--float] [--out FILE]
//
// --floorgraph adds the floorgraph-node mode (whole floorgraph cells, pairs in CH order): the
// number of pairs needed and of rows. JSON lines out (one per shape, k and order, then one per
// fit), the tables as text on stdout.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cspace/floorgraph_2d.hpp"
#include "oneshot/scene_2d.hpp"
#include "sequence/dnode_construction.hpp"
#include "tsep/assembly.hpp"
#include "tsep/query.hpp"

namespace tsep::bench {
namespace {

using detail::ConstructionOptions;
using detail::ConstructionOrder;
using Clock = std::chrono::steady_clock;

struct Shape {
  std::string name;
  std::vector<std::pair<int, int>> vertices;  // counterclockwise, integers
  int width = 0;
  double area = 0.0;
};

std::vector<Shape> all_shapes() {
  std::vector<Shape> s = {
      {"box", {{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 2, 4.0},
      {"triangle", {{0, 0}, {3, 0}, {0, 3}}, 3, 4.5},
      {"octagon", {{1, 0}, {3, 0}, {4, 1}, {4, 3}, {3, 4}, {1, 4}, {0, 3}, {0, 1}}, 4, 14.0},
  };
  return s;
}

constexpr int kGrid = 64;  // positions are multiples of 1/64

using IPoly = std::vector<std::pair<std::int64_t, std::int64_t>>;  // in units of 1/64

// Whether the interiors of two convex polygons meet (separating axes, exact integers).
bool interiors_meet(const IPoly& p, const IPoly& q) {
  for (const IPoly* poly : {&p, &q}) {
    const std::size_t n = poly->size();
    for (std::size_t e = 0; e < n; ++e) {
      const auto [x0, y0] = (*poly)[e];
      const auto [x1, y1] = (*poly)[(e + 1) % n];
      const std::int64_t ax = y1 - y0, ay = x0 - x1;
      std::int64_t pmin = INT64_MAX, pmax = INT64_MIN, qmin = INT64_MAX, qmax = INT64_MIN;
      for (const auto& [x, y] : p)
        pmin = std::min(pmin, ax * x + ay * y), pmax = std::max(pmax, ax * x + ay * y);
      for (const auto& [x, y] : q)
        qmin = std::min(qmin, ax * x + ay * y), qmax = std::max(qmax, ax * x + ay * y);
      if (pmax <= qmin || qmax <= pmin) return false;
    }
  }
  return true;
}

// The assembly of the placed parts (vertices in units of 1/64).
Assembly assembly_of(const std::vector<IPoly>& placed) {
  Assembly a;
  a.dimension = 2;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    Part p;
    p.name = "P" + std::to_string(i + 1);
    Polygon2 g;
    for (const auto& [x, y] : placed[i]) {
      g.outer.push_back({static_cast<double>(x) / kGrid, static_cast<double>(y) / kGrid});
    }
    p.regions.push_back(std::move(g));
    a.parts.push_back(std::move(p));
  }
  return a;
}

// A random overlap-free placement of k copies of the shape (see the file comment).
Assembly random_placement(const Shape& shape, int k, double density, std::mt19937_64& rng) {
  const double side = std::sqrt(k * shape.area / density);
  const std::int64_t range = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::floor((side - shape.width) * kGrid)));
  std::uniform_int_distribution<std::int64_t> pos(0, range);
  std::vector<IPoly> placed;
  long tries = 0, restarts = 0;
  while (static_cast<int>(placed.size()) < k) {
    // Sequential placement can jam: start afresh after 100000 rejections in a row.
    if (++tries > 100000) {
      if (++restarts > 1000) throw std::runtime_error("cannot place the parts: density too high");
      placed.clear();
      tries = 0;
    }
    const std::int64_t dx = pos(rng), dy = pos(rng);
    IPoly poly;
    for (const auto& [x, y] : shape.vertices) poly.emplace_back(x * kGrid + dx, y * kGrid + dy);
    if (std::any_of(placed.begin(), placed.end(),
                    [&](const IPoly& q) { return interiors_meet(poly, q); })) {
      continue;
    }
    placed.push_back(std::move(poly));
    tries = 0;
  }
  return assembly_of(placed);
}

// The regular square of 6.3.4 (see the file comment): clearance and jitter in units of 1/64.
// Neighbours stay at least clearance - jitter >= 0 apart, so the placement is overlap-free.
Assembly regular_placement(const Shape& shape, int k, std::int64_t clearance, std::int64_t jitter,
                           std::mt19937_64& rng) {
  int columns = 1;
  while (columns * columns < k) ++columns;
  const std::int64_t pitch = shape.width * kGrid + clearance;
  std::uniform_int_distribution<std::int64_t> shift(0, jitter);
  std::vector<IPoly> placed;
  for (int i = 0; i < k; ++i) {
    const std::int64_t dx = (i % columns) * pitch + (jitter > 0 ? shift(rng) : 0);
    const std::int64_t dy = (i / columns) * pitch + (jitter > 0 ? shift(rng) : 0);
    IPoly poly;
    for (const auto& [x, y] : shape.vertices) poly.emplace_back(x * kGrid + dx, y * kGrid + dy);
    placed.push_back(std::move(poly));
  }
  return assembly_of(placed);
}

// A length given on the command line as a count of 1/64 units; -1 when it is negative or not a
// multiple of 1/64 (exact coordinates stay multiples of 1/64).
std::int64_t grid_units(double value) {
  const double u = value * kGrid;
  if (!(u >= 0.0) || std::abs(u - std::round(u)) > 1e-9) return -1;
  return static_cast<std::int64_t>(std::round(u));
}

struct Stat {
  std::vector<double> v;
  double mean() const {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  }
  double sd() const {  // empirical (n - 1)
    if (v.size() < 2) return 0.0;
    const double m = mean();
    double s = 0.0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
  }
};

// Least squares a k^2 + b k + c through (k, y): the 3 x 3 normal equations, Gaussian elimination.
std::array<double, 3> fit_quadratic(const std::vector<double>& ks, const std::vector<double>& ys) {
  double m[3][4] = {};
  for (std::size_t i = 0; i < ks.size(); ++i) {
    const double f[3] = {ks[i] * ks[i], ks[i], 1.0};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] += f[r] * f[c];
      m[r][3] += f[r] * ys[i];
    }
  }
  for (int p = 0; p < 3; ++p) {
    int best = p;
    for (int r = p + 1; r < 3; ++r) {
      if (std::abs(m[r][p]) > std::abs(m[best][p])) best = r;
    }
    for (int c = 0; c < 4; ++c) std::swap(m[p][c], m[best][c]);
    if (m[p][p] == 0.0) return {0.0, 0.0, 0.0};
    for (int r = 0; r < 3; ++r) {
      if (r == p) continue;
      const double f = m[r][p] / m[p][p];
      for (int c = 0; c < 4; ++c) m[r][c] -= f * m[p][c];
    }
  }
  return {m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]};
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

struct Variant {
  std::string name;  // CH, CF, RH, FG (floorgraph nodes in CH order)
  ConstructionOrder order;
  bool floorgraph = false;
};

struct Cell {  // one (shape, k, variant): per placement
  Stat rows, pairs, seconds, tests, chain_proofs, lp_tests;
  long fallbacks = 0;
};

int usage() {
  std::cerr << "usage: tsep_bench_construction [--shapes box,triangle,octagon] [--k 3,4,5,10,...]"
               " [--placements N] [--seed S] [--density D] [--layout random|regular]"
               " [--clearance C] [--jitter J] [--orders CH,CF,RH] [--floorgraph] [--float]"
               " [--out FILE]\n";
  return 64;
}

int run(int argc, char** argv) {
  std::vector<std::string> shape_names = {"box", "triangle", "octagon"};
  std::vector<int> ks = {3, 4, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50};
  std::vector<std::string> order_names = {"CH", "CF", "RH"};
  int placements = 100;
  std::uint64_t seed = 1;
  double density = 0.3;
  std::string layout = "random";
  double clearance = 0.5, jitter = 0.0;
  bool floorgraph = false, exact = true;
  std::string out_path;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    const bool has = a + 1 < argc;
    if (arg == "--shapes" && has) {
      shape_names = split(argv[++a]);
    } else if (arg == "--k" && has) {
      ks.clear();
      for (const std::string& s : split(argv[++a])) ks.push_back(std::stoi(s));
    } else if (arg == "--orders" && has) {
      order_names = split(argv[++a]);
    } else if (arg == "--placements" && has) {
      placements = std::stoi(argv[++a]);
    } else if (arg == "--seed" && has) {
      seed = std::stoull(argv[++a]);
    } else if (arg == "--density" && has) {
      density = std::stod(argv[++a]);
    } else if (arg == "--layout" && has) {
      layout = argv[++a];
    } else if (arg == "--clearance" && has) {
      clearance = std::stod(argv[++a]);
    } else if (arg == "--jitter" && has) {
      jitter = std::stod(argv[++a]);
    } else if (arg == "--out" && has) {
      out_path = argv[++a];
    } else if (arg == "--floorgraph") {
      floorgraph = true;
    } else if (arg == "--float") {
      exact = false;
    } else {
      return usage();
    }
  }
  std::vector<Variant> variants;
  for (const std::string& o : order_names) {
    if (o == "CH")
      variants.push_back({o, ConstructionOrder::kClosestHyperplane});
    else if (o == "CF")
      variants.push_back({o, ConstructionOrder::kClosestFace});
    else if (o == "RH")
      variants.push_back({o, ConstructionOrder::kRandom});
    else
      return usage();
  }
  if (floorgraph) variants.push_back({"FG", ConstructionOrder::kClosestHyperplane, true});
  std::vector<Shape> shapes;
  for (const std::string& n : shape_names) {
    bool found = false;
    for (const Shape& s : all_shapes()) {
      if (s.name == n) shapes.push_back(s), found = true;
    }
    if (!found) return usage();
  }
  const bool regular = layout == "regular";
  if (!regular && layout != "random") return usage();
  const std::int64_t clearance_units = grid_units(clearance), jitter_units = grid_units(jitter);
  if (regular) {
    if (std::any_of(shapes.begin(), shapes.end(), [](const Shape& s) { return s.name != "box"; })) {
      std::cerr << "tsep_bench_construction: --layout regular is for boxes only (--shapes box)\n";
      return 64;
    }
    if (clearance_units < 0 || jitter_units < 0 || jitter_units > clearance_units) {
      std::cerr << "tsep_bench_construction: --clearance and --jitter must be multiples of 1/64"
                   " with 0 <= jitter <= clearance\n";
      return 64;
    }
    if (jitter_units == 0 && placements != 1) {
      std::printf(
          "regular layout without jitter: one deterministic placement, --placements %d"
          " ignored\n",
          placements);
      placements = 1;
    }
  }
  std::ofstream file_out;
  if (!out_path.empty()) file_out.open(out_path);
  auto emit = [&](const nlohmann::ordered_json& j) {
    if (!out_path.empty()) file_out << j.dump() << "\n" << std::flush;
  };
  const auto t_start = Clock::now();
  // results[shape][variant] = (k, mean) for the fit
  std::map<std::string, std::map<std::string, std::pair<std::vector<double>, std::vector<double>>>>
      means;
  for (const Shape& shape : shapes) {
    if (regular) {
      std::printf(
          "\n%s (regular square, clearance %.6g, jitter %.6g, %d placements, %s verdicts)\n",
          shape.name.c_str(), clearance, jitter, placements, exact ? "exact" : "float");
    } else {
      std::printf("\n%s (density %.3g, %d placements, %s verdicts)\n", shape.name.c_str(), density,
                  placements, exact ? "exact" : "float");
    }
    std::printf("%4s %7s", "k", "k(k-1)/2");
    for (const Variant& v : variants) std::printf(" %18s %9s", v.name.c_str(), "ms/place");
    std::printf(" %9s\n", "scene ms");
    for (int k : ks) {
      std::vector<Cell> cells(variants.size());
      Stat scene_seconds, fg_seconds;
      for (int p = 0; p < placements; ++p) {
        // One generator per (shape, k, placement): any subset of the runs gives the same data.
        std::seed_seq sq{seed, static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(p),
                         static_cast<std::uint64_t>(shape.vertices.size())};
        std::mt19937_64 rng(sq);
        Assembly a = regular ? regular_placement(shape, k, clearance_units, jitter_units, rng)
                             : random_placement(shape, k, density, rng);
        normalize_assembly(a);
        const auto t0 = Clock::now();
        const detail::Scene2 scene = detail::build_scene_2d(a, QueryOptions{});
        scene_seconds.v.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        const detail::QVector zero(2 * k, detail::Q(0));
        std::vector<detail::Floorgraph2> fgs;
        for (std::size_t vi = 0; vi < variants.size(); ++vi) {
          ConstructionOptions opt;
          opt.order = variants[vi].order;
          opt.seed = static_cast<unsigned>(rng());
          opt.exact = exact;
          if (variants[vi].floorgraph && fgs.empty()) {
            const auto tf = Clock::now();
            for (const auto& pr : scene.pairs) fgs.push_back(detail::build_floorgraph_2d(pr));
            fg_seconds.v.push_back(std::chrono::duration<double>(Clock::now() - tf).count());
          }
          const auto t1 = Clock::now();
          const detail::ConstructedCell c =
              variants[vi].floorgraph ? detail::construct_floorgraph_node_2d(scene, fgs, zero, opt)
                                      : detail::construct_cell_2d(scene, zero, opt);
          Cell& r = cells[vi];
          r.seconds.v.push_back(std::chrono::duration<double>(Clock::now() - t1).count());
          r.rows.v.push_back(static_cast<double>(c.rows.size()));
          r.pairs.v.push_back(static_cast<double>(c.needed_pairs.size()));
          r.tests.v.push_back(static_cast<double>(c.stats.safety_tests));
          r.chain_proofs.v.push_back(static_cast<double>(c.stats.chain_proofs));
          r.lp_tests.v.push_back(static_cast<double>(c.stats.lp_tests));
          r.fallbacks += c.stats.exact_fallbacks;
        }
      }
      std::printf("%4d %7d", k, k * (k - 1) / 2);
      for (std::size_t vi = 0; vi < variants.size(); ++vi) {
        const Cell& r = cells[vi];
        const Stat& shown = variants[vi].floorgraph ? r.pairs : r.rows;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3g (%.3g)", shown.mean(), shown.sd());
        std::printf(" %18s %9.2f", buf, 1e3 * r.seconds.mean());
        means[shape.name][variants[vi].name].first.push_back(k);
        means[shape.name][variants[vi].name].second.push_back(shown.mean());
        nlohmann::ordered_json j = {
            {"bench", "construction"},
            {"shape", shape.name},
            {"k", k},
            {"order", variants[vi].name},
            {"mode", variants[vi].floorgraph ? "floorgraph" : "hyperplane"},
            {"placements", placements},
            {"layout", layout},
            {"density", density},
            {"exact", exact},
            {"complete", k * (k - 1) / 2},
            {"rows_mean", r.rows.mean()},
            {"rows_sd", r.rows.sd()},
            {"pairs_mean", r.pairs.mean()},
            {"pairs_sd", r.pairs.sd()},
            {"safety_tests_mean", r.tests.mean()},
            {"chain_proofs_mean", r.chain_proofs.mean()},
            {"lp_tests_mean", r.lp_tests.mean()},
            {"exact_fallbacks", r.fallbacks},
            {"seconds_mean", r.seconds.mean()},
            {"seconds_max", *std::max_element(r.seconds.v.begin(), r.seconds.v.end())},
            {"scene_seconds_mean", scene_seconds.mean()},
            {"floorgraph_seconds_mean", fg_seconds.mean()},
            {"seed", seed}};
        if (regular) {
          // Density means nothing for the regular square: its spacing is the clearance.
          j.erase("density");
          j["clearance"] = clearance;
          j["jitter"] = jitter;
        }
        emit(j);
      }
      std::printf(" %9.2f\n", 1e3 * scene_seconds.mean());
      std::fflush(stdout);
    }
  }
  std::printf("\nFit a k^2 + b k + c to the means (Table 6.6; FG: pairs needed)\n");
  for (const Shape& shape : shapes) {
    for (const Variant& v : variants) {
      const auto& [x, y] = means[shape.name][v.name];
      if (x.size() < 3) continue;
      const auto f = fit_quadratic(x, y);
      std::printf("%-9s %s  %.2e k^2 %+.3f k %+.2f\n", shape.name.c_str(), v.name.c_str(), f[0],
                  f[1], f[2]);
      emit({{"bench", "construction"},
            {"fit", "a k^2 + b k + c"},
            {"shape", shape.name},
            {"order", v.name},
            {"layout", layout},
            {"a", f[0]},
            {"b", f[1]},
            {"c", f[2]},
            {"ks", x}});
    }
  }
  std::printf("\ntotal %.1f s\n", std::chrono::duration<double>(Clock::now() - t_start).count());
  return 0;
}

}  // namespace
}  // namespace tsep::bench

int main(int argc, char** argv) {
  try {
    return tsep::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "tsep_bench_construction: " << e.what() << "\n";
    return 70;
  }
}
