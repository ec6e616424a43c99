// Breadth-first search over integer placements of integer boxes with unit axis moves of groups
// (the move model of BurrTools): the groups are the closures of single parts under "is blocked
// by" for a unit step along one of the six axis directions, as in the single-handed query.
#include "sequence/grid_search_3d.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace tsep::detail {

namespace {

using I3 = std::array<std::int64_t, 3>;

struct IBox {
  I3 lo, hi;
};

constexpr std::int64_t kLimit = std::int64_t{1} << 28;
// Longest slide tried as one move (a group that slides further leaves: the search finds that
// from the placements on the way).
constexpr std::int64_t kMaxSlide = 1 << 12;

// The piece as an integer box, when it is one (8 vertices, axis normals, integer corners).
std::optional<IBox> integer_box(const ConvexPolyhedron3& p) {
  if (p.vertices.size() != 8 || p.normals.size() != 6) return std::nullopt;
  for (const QPoint3& n : p.normals) {
    if ((sgn(n.x) != 0) + (sgn(n.y) != 0) + (sgn(n.z) != 0) != 1) return std::nullopt;
  }
  IBox b{{kLimit, kLimit, kLimit}, {-kLimit, -kLimit, -kLimit}};
  for (const QPoint3& v : p.vertices) {
    const Q* c[3] = {&v.x, &v.y, &v.z};
    for (int a = 0; a < 3; ++a) {
      if (c[a]->get_den() != 1 || abs(*c[a]) >= kLimit) return std::nullopt;
      const std::int64_t x = c[a]->get_num().get_si();
      b.lo[a] = std::min(b.lo[a], x);
      b.hi[a] = std::max(b.hi[a], x);
    }
  }
  return b;
}

// Relative position x = p_i - p_j of a pair (i < j) and its obstacle as boxes.
struct GridPair {
  std::vector<IBox> obstacle;
};

// Part i (of pair (i, j), relative position x) moving by one unit along axis a with sign s:
// whether the open unit segment from x meets the interior of a box.
bool unit_blocked(const GridPair& pr, const I3& x, int a, int s) {
  for (const IBox& b : pr.obstacle) {
    bool inside = true;
    for (int c = 0; c < 3 && inside; ++c) {
      if (c == a) continue;
      inside = b.lo[c] < x[c] && x[c] < b.hi[c];
    }
    if (!inside) continue;
    const std::int64_t from = s > 0 ? x[a] : x[a] - 1;  // the open interval (from, from + 1)
    if (from < b.hi[a] && from + 1 > b.lo[a]) return true;
  }
  return false;
}

// Whether the ray from x along s e_a avoids the interior of every box.
bool free_for_ever(const GridPair& pr, const I3& x, int a, int s) {
  for (const IBox& b : pr.obstacle) {
    bool inside = true;
    for (int c = 0; c < 3 && inside; ++c) {
      if (c == a) continue;
      inside = b.lo[c] < x[c] && x[c] < b.hi[c];
    }
    if (inside && (s > 0 ? b.hi[a] > x[a] : b.lo[a] < x[a])) return false;
  }
  return true;
}

struct VecHash {
  std::size_t operator()(const std::vector<std::int32_t>& v) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int32_t x : v) {
      h ^= static_cast<std::uint32_t>(x);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

// A group sliding `units` along one axis direction: one move in BurrTools' counting.
struct Move {
  std::vector<int> set;
  int axis = 0, sign = 1;
  std::int64_t units = 1;
};

}  // namespace

std::optional<QueryResult> grid_sequence_3d(const Scene3& sc, const QueryOptions& opt,
                                            long max_states, const std::function<bool()>& stop,
                                            GridSearchStats& stats) {
  stats = {};
  if (!opt.before.empty() || sc.k < 2) return std::nullopt;
  const int k = sc.k;
  std::vector<std::vector<IBox>> boxes(k);
  for (int p = 0; p < k; ++p) {
    for (const ConvexPolyhedron3& piece : sc.pieces[p]) {
      const auto b = integer_box(piece);
      if (!b) return std::nullopt;
      boxes[p].push_back(*b);
    }
  }
  // The grid: the greatest common divisor of all corners (a model of 10 mm cubes moves by
  // 10 mm, not by 1), so that the placements are those of the puzzle's own grid.
  std::int64_t unit = 0;
  for (const auto& list : boxes) {
    for (const IBox& b : list) {
      for (int c = 0; c < 3; ++c) unit = std::gcd(std::gcd(unit, b.lo[c]), b.hi[c]);
    }
  }
  unit = std::max<std::int64_t>(std::abs(unit), 1);
  for (auto& list : boxes) {
    for (IBox& b : list) {
      for (int c = 0; c < 3; ++c) {
        b.lo[c] /= unit;
        b.hi[c] /= unit;
      }
    }
  }
  // CO(i, j) = P_j - P_i: box A of j and B of i give [A.lo - B.hi, A.hi - B.lo].
  std::vector<GridPair> pairs(static_cast<std::size_t>(k) * (k - 1) / 2);
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) {
      GridPair& gp = pairs[sc.pair_index(i, j)];
      for (const IBox& a : boxes[j]) {
        for (const IBox& b : boxes[i]) {
          IBox d;
          for (int c = 0; c < 3; ++c) {
            d.lo[c] = a.lo[c] - b.hi[c];
            d.hi[c] = a.hi[c] - b.lo[c];
          }
          gp.obstacle.push_back(d);
        }
      }
    }
  }
  // Placements take 3k integers each: at most about 80 MB of them, whatever max_states says.
  max_states = std::min(max_states, std::max(1000L, 20000000L / (3L * k)));
  using State = std::vector<std::int32_t>;
  std::vector<State> states{State(3 * k, 0)};
  std::vector<int> parent{-1};
  std::vector<Move> via{Move{}};
  std::unordered_map<State, int, VecHash> seen{{states[0], 0}};
  auto rel = [](const State& st, int i, int j) {
    return I3{st[3 * i] - st[3 * j], st[3 * i + 1] - st[3 * j + 1], st[3 * i + 2] - st[3 * j + 2]};
  };
  // Part `mover` moving along s e_a while `rest` stays, in state st.
  auto blocked = [&](const State& st, int mover, int rest, int a, int s) {
    if (mover < rest)
      return unit_blocked(pairs[sc.pair_index(mover, rest)], rel(st, mover, rest), a, s);
    return unit_blocked(pairs[sc.pair_index(rest, mover)], rel(st, rest, mover), a, -s);
  };
  auto leaves = [&](const State& st, const std::vector<char>& in, int a, int s) {
    for (int i = 0; i < k; ++i) {
      for (int j = i + 1; j < k; ++j) {
        if (in[i] == in[j]) continue;
        // The relative motion of the pair: i moves when it is in the set, else j does.
        const int sign = in[i] ? s : -s;
        if (!free_for_ever(pairs[sc.pair_index(i, j)], rel(st, i, j), a, sign)) return false;
      }
    }
    return true;
  };
  auto target_ok = [&](const std::vector<char>& in) {
    if (opt.target < 0) return true;
    int size = 0;
    for (char c : in) size += c;
    return (in[opt.target] && size == 1) || (!in[opt.target] && size == k - 1);
  };
  std::vector<signed char> memo(static_cast<std::size_t>(k) * k);
  std::optional<std::pair<int, Move>> goal;
  for (std::size_t head = 0; head < states.size() && !goal; ++head) {
    // The limits now and then (every placement when there are many parts: each costs k^2 tests).
    if (((head & 255) == 0 || k > 32) && stop && stop()) return std::nullopt;
    const State cur = states[head];
    for (int a = 0; a < 3 && !goal; ++a) {
      for (int s : {1, -1}) {
        if (goal) break;
        std::fill(memo.begin(), memo.end(), -1);
        auto blk = [&](int i, int j) {
          signed char& m = memo[static_cast<std::size_t>(i) * k + j];
          if (m < 0) m = blocked(cur, i, j, a, s) ? 1 : 0;
          return m == 1;
        };
        std::vector<std::vector<char>> sets;
        for (int seed = 0; seed < k && !goal; ++seed) {
          if (sc.fixed[seed]) continue;
          std::vector<char> in(k, 0);
          std::vector<int> stack{seed};
          in[seed] = 1;
          bool hits_fixed = false;
          int size = 1;
          while (!stack.empty() && !hits_fixed) {
            const int i = stack.back();
            stack.pop_back();
            for (int j = 0; j < k && !hits_fixed; ++j) {
              if (in[j] || !blk(i, j)) continue;
              if (sc.fixed[j]) hits_fixed = true;
              in[j] = 1;
              ++size;
              stack.push_back(j);
            }
          }
          if (hits_fixed || size == k) continue;
          if (std::find(sets.begin(), sets.end(), in) != sets.end()) continue;
          sets.push_back(in);
          Move mv;
          for (int p = 0; p < k; ++p) {
            if (in[p]) mv.set.push_back(p);
          }
          mv.axis = a;
          mv.sign = s;
          if (target_ok(in) && leaves(cur, in, a, s)) {
            goal.emplace(static_cast<int>(head), mv);
            break;
          }
          // The group slides on while no part outside it stops it: every placement on the
          // way is one move from here (so that the search counts moves as BurrTools does).
          State next = cur;
          for (std::int64_t units = 1;; ++units) {
            if (units > 1) {
              bool stopped = false;
              for (int i = 0; i < k && !stopped; ++i) {
                for (int j = 0; j < k && !stopped && in[i]; ++j) {
                  stopped = !in[j] && blocked(next, i, j, a, s);
                }
              }
              if (stopped) break;
            }
            for (int p : mv.set) next[3 * p + a] += s;
            if (seen.count(next)) {
              ++stats.revisits;
              continue;
            }
            if (static_cast<long>(states.size()) >= max_states) {
              stats.states = static_cast<long>(states.size());
              return std::nullopt;
            }
            seen.emplace(next, static_cast<int>(states.size()));
            states.push_back(next);
            parent.push_back(static_cast<int>(head));
            Move slid = mv;
            slid.units = units;
            via.push_back(std::move(slid));
            if (units > kMaxSlide) break;
          }
        }
      }
    }
  }
  stats.states = static_cast<long>(states.size());
  if (!goal) return std::nullopt;  // every reachable placement seen without a way out
  // The moves from the start, runs of the same move merged into one step.
  std::vector<Move> path;
  for (int s = goal->first; s > 0; s = parent[s]) path.push_back(via[s]);
  std::reverse(path.begin(), path.end());
  struct Run {
    Move move;
    std::int64_t count;
  };
  std::vector<Run> runs;
  auto same = [](const Move& x, const Move& y) {
    return x.set == y.set && x.axis == y.axis && x.sign == y.sign;
  };
  for (const Move& m : path) {
    if (!runs.empty() && same(runs.back().move, m)) {
      runs.back().count += m.units;
    } else {
      runs.push_back({m, m.units});
    }
  }
  // The way out: far enough that every pair across the groups is beyond its obstacle along
  // the motion (the smallest power of two T >= 1 with T > hi - x, or x - lo, over its boxes).
  const Move& out = goal->second;
  const State& at = states[goal->first];
  std::vector<QPoint3> vel(k, QPoint3{Q(0), Q(0), Q(0)});
  for (int p : out.set) (out.axis == 0 ? vel[p].x : out.axis == 1 ? vel[p].y : vel[p].z) = out.sign;
  std::vector<char> moving(k, 0);
  for (int p : out.set) moving[p] = 1;
  std::int64_t need = 0;
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) {
      if (moving[i] == moving[j]) continue;
      const int s = moving[i] ? out.sign : -out.sign;  // of x = p_i - p_j
      const std::int64_t x = rel(at, i, j)[out.axis];
      for (const IBox& b : pairs[sc.pair_index(i, j)].obstacle) {
        need = std::max(need, s > 0 ? b.hi[out.axis] - x : x - b.lo[out.axis]);
      }
    }
  }
  double scale = 1.0;
  while (scale <= static_cast<double>(need)) scale *= 2.0;
  QueryResult res;
  res.query = Query::kSequence;
  res.verdict = Verdict::kSeparable;
  auto step_of = [&](const Move& m, double amount) {
    PlanStep step;
    for (int p : m.set) {
      std::vector<double> t(3, 0.0);
      t[m.axis] = static_cast<double>(m.sign) * amount * static_cast<double>(unit);
      step.moves.push_back({p, t});
    }
    return step;
  };
  const bool merge_last = !runs.empty() && same(runs.back().move, out);
  for (std::size_t r = 0; r + (merge_last ? 1 : 0) < runs.size(); ++r) {
    res.plan.steps.push_back(step_of(runs[r].move, static_cast<double>(runs[r].count)));
  }
  res.plan.steps.push_back(
      step_of(out, scale + (merge_last ? static_cast<double>(runs.back().count) : 0.0)));
  res.groups = groups_by_velocity_3d(vel);
  // As the D-graph search counts: cells = placements reached, visited = moves that led to a
  // placement already seen.
  res.stats.cells = stats.states;
  res.stats.visited = stats.revisits;
  return res;
}

}  // namespace tsep::detail
