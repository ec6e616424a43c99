// The bound on moving groups per step: plans rewritten as staircases of chunks of groups.
#include "plan/group_bound.hpp"

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

namespace tsep::detail {

namespace {

// Per part, its translation in one step (zeros for the resting parts).
using Displacement = std::vector<std::vector<double>>;

bool is_zero(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double c) { return c == 0.0; });
}

// The groups of a step: parts with equal non-zero translations (doubles are exact values, so
// == is exact), each group in part order, the groups by their first part.
std::vector<std::vector<int>> groups_of(const Displacement& d) {
  std::vector<std::vector<int>> groups;
  std::vector<char> done(d.size(), 0);
  for (std::size_t p = 0; p < d.size(); ++p) {
    if (done[p] || is_zero(d[p])) continue;
    std::vector<int> g;
    for (std::size_t q = p; q < d.size(); ++q) {
      if (!done[q] && d[q] == d[p]) {
        g.push_back(static_cast<int>(q));
        done[q] = 1;
      }
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

Displacement displacement_of(const PlanStep& step, int parts, int dim) {
  Displacement d(parts, std::vector<double>(dim, 0.0));
  for (const Move& m : step.moves) d[m.part] = m.translation;
  return d;
}

// One candidate staircase for a step: its sub-steps, each a displacement of one or more groups.
using Staircase = std::vector<Displacement>;

Displacement restricted(const Displacement& d, const std::vector<int>& parts) {
  Displacement r(d.size(), std::vector<double>(d.front().size(), 0.0));
  for (int p : parts) r[p] = d[p];
  return r;
}

class Rewriter {
 public:
  Rewriter(const GroupBoundGeometry& g, int max_groups) : g_(g), m_(max_groups) {}

  bool stopped() const { return stopped_; }

  // Appends to `steps` a staircase from x along d (every part by d[p]) with at most m_ groups per
  // step, and moves x to its end; false when none was found.
  bool finite(QVector& x, const Displacement& d, int depth, std::vector<PlanStep>& steps) {
    if (static_cast<int>(groups_of(d).size()) <= m_) {
      steps.push_back(step_of(d, 1.0));
      x = moved(x, d, 1.0);
      return true;
    }
    for (const Staircase& stairs : staircases(d)) {
      QVector y = x;
      bool ok = true;
      for (const Displacement& sub : stairs) {
        QVector z = moved(y, sub, 1.0);
        if (!free(y, z)) {
          ok = false;
          break;
        }
        y = std::move(z);
      }
      if (stopped_) return false;
      if (ok) {
        for (const Displacement& sub : stairs) steps.push_back(step_of(sub, 1.0));
        x = std::move(y);
        return true;
      }
    }
    if (depth >= kMaxDepth) return false;
    Displacement half = d;
    for (auto& v : half) {
      for (double& c : v) c /= 2.0;  // exact: the translations are far from the subnormals
    }
    QVector y = x;
    std::vector<PlanStep> tried;
    if (!finite(y, half, depth + 1, tried) || !finite(y, half, depth + 1, tried)) return false;
    steps.insert(steps.end(), tried.begin(), tried.end());
    x = std::move(y);
    return true;
  }

  // The last step from x along d: a staircase whose last sub-step leaves along its own
  // displacement, scaled anew to be apart; every candidate plan (`prefix` and these steps)
  // judged by the verification. True with `result` rewritten.
  bool last(const QVector& x, const Displacement& d, const std::vector<PlanStep>& prefix,
            QueryResult& result) {
    // From x, or from the end of the whole step taken as a staircase first (the groups apart).
    for (int attempt = 0; attempt < 2; ++attempt) {
      QVector start = x;
      std::vector<PlanStep> lead = prefix;
      if (attempt == 1 && !finite(start, d, 0, lead)) return false;
      for (const Staircase& stairs : staircases(d)) {
        QVector y = start;
        std::vector<PlanStep> steps = lead;
        bool ok = true;
        for (std::size_t c = 0; c + 1 < stairs.size() && ok; ++c) {
          QVector z = moved(y, stairs[c], 1.0);
          ok = free(y, z);
          if (ok) {
            steps.push_back(step_of(stairs[c], 1.0));
            y = std::move(z);
          }
        }
        if (stopped_) return false;
        if (!ok) continue;
        const Displacement& leaving = stairs.back();
        QVector vel(y.size(), Q(0));
        for (int p = 0; p < g_.parts; ++p) {
          for (int c = 0; c < g_.dim; ++c) vel[g_.dim * p + c] = to_rational(leaving[p][c]);
        }
        const double scale = g_.apart_scale(y, vel);
        const QVector z = moved(y, leaving, scale);
        if (!free(y, z)) {
          if (stopped_) return false;
          continue;
        }
        steps.push_back(step_of(leaving, scale));
        QueryResult candidate = result;
        candidate.plan.steps = std::move(steps);
        candidate.groups = groups_of_last(candidate.plan.steps.back());
        if (g_.verify(candidate).empty()) {
          result = std::move(candidate);
          return true;
        }
      }
    }
    return false;
  }

 private:
  static constexpr int kMaxDepth = 6;        // a step cut into at most 64 pieces
  static constexpr long kMaxChecks = 20000;  // motion checks per plan
  static constexpr int kAllOrders = 5;       // every order of up to 5 groups (120)

  bool free(const QVector& a, const QVector& b) {
    if (stopped_ || checks_ >= kMaxChecks) return false;
    ++checks_;
    if (g_.stop && g_.stop()) {
      stopped_ = true;
      return false;
    }
    return g_.segment_free(a, b);
  }

  // Orders of r groups to try: all of them for small r, else the given order, its reverse and
  // its rotations.
  static std::vector<std::vector<int>> orders(int r) {
    std::vector<int> order(r);
    std::iota(order.begin(), order.end(), 0);
    std::vector<std::vector<int>> out;
    if (r <= kAllOrders) {
      do out.push_back(order);
      while (std::next_permutation(order.begin(), order.end()));
      return out;
    }
    for (int s = 0; s < r; ++s) {
      std::vector<int> rot(r);
      for (int a = 0; a < r; ++a) rot[a] = (a + s) % r;
      out.push_back(rot);
      std::reverse(rot.begin(), rot.end());
      out.push_back(std::move(rot));
    }
    return out;
  }

  // The staircases of a step with more than m_ groups, for every order of its groups:
  //  - chunks: m_ groups at a time, each by its own translation (the others rest);
  //  - chains: all groups by the first one's translation, then all but the first by the
  //    difference to the second one's, and so on (one group per sub-step; a pair in a tight
  //    channel keeps its relative position until its own sub-step). Only where the differences
  //    are exact doubles.
  std::vector<Staircase> staircases(const Displacement& d) const {
    const std::vector<std::vector<int>> groups = groups_of(d);
    const int r = static_cast<int>(groups.size());
    std::vector<Staircase> out;
    const std::vector<std::vector<int>> all = orders(r);
    for (const std::vector<int>& order : all) {
      Staircase stairs;
      for (int a = 0; a < r; a += m_) {
        std::vector<int> parts;
        for (int b = a; b < std::min(r, a + m_); ++b) {
          parts.insert(parts.end(), groups[order[b]].begin(), groups[order[b]].end());
        }
        stairs.push_back(restricted(d, parts));
      }
      out.push_back(std::move(stairs));
    }
    for (const std::vector<int>& order : all) {
      Staircase stairs;
      bool exact = true;
      for (int a = 0; a < r && exact; ++a) {
        Displacement sub(d.size(), std::vector<double>(g_.dim, 0.0));
        const std::vector<double>& now = d[groups[order[a]].front()];
        for (int b = a; b < r; ++b) {
          for (int p : groups[order[b]]) {
            for (int c = 0; c < g_.dim; ++c) {
              const Q before = a == 0 ? Q(0) : to_rational(d[groups[order[a - 1]].front()][c]);
              const Q diff = to_rational(now[c]) - before;
              const double v = to_double(diff);
              if (to_rational(v) != diff) exact = false;
              sub[p][c] = v;
            }
          }
        }
        stairs.push_back(std::move(sub));
      }
      if (exact) out.push_back(std::move(stairs));
    }
    return out;
  }

  QVector moved(const QVector& x, const Displacement& d, double scale) const {
    QVector y = x;
    for (int p = 0; p < g_.parts; ++p) {
      for (int c = 0; c < g_.dim; ++c) y[g_.dim * p + c] += to_rational(d[p][c] * scale);
    }
    return y;
  }

  PlanStep step_of(const Displacement& d, double scale) const {
    PlanStep s;
    for (int p = 0; p < g_.parts; ++p) {
      if (is_zero(d[p])) continue;
      std::vector<double> t = d[p];
      for (double& c : t) c *= scale;  // a power of two: exact
      s.moves.push_back({p, std::move(t)});
    }
    return s;
  }

  // The groups after the last step: the resting parts first, then one per translation.
  std::vector<std::vector<int>> groups_of_last(const PlanStep& step) const {
    const Displacement d = displacement_of(step, g_.parts, g_.dim);
    std::vector<std::vector<int>> groups;
    std::vector<int> resting;
    for (int p = 0; p < g_.parts; ++p) {
      if (is_zero(d[p])) resting.push_back(p);
    }
    if (!resting.empty()) groups.push_back(std::move(resting));
    for (auto& gr : groups_of(d)) groups.push_back(std::move(gr));
    return groups;
  }

  const GroupBoundGeometry& g_;
  int m_;
  long checks_ = 0;
  bool stopped_ = false;
};

}  // namespace

bool locked_by_contacts(const QueryResult& local, int max_groups) {
  if (local.verdict == Verdict::kNotSeparable) return true;
  // The fewest hands, proven, above the bound (a single-handed motion has one hand).
  return local.verdict == Verdict::kSeparable && local.hands_minimal == 1 &&
         local.hands > max_groups;
}

QueryOptions contact_query_options(const QueryOptions& options, int max_groups) {
  QueryOptions o = options;
  o.query = max_groups == 1 ? Query::kSingle : Query::kOneshot;
  o.min_hands = max_groups > 1;
  o.target = -1;
  o.before.clear();
  o.max_groups = 0;
  return o;
}

int moving_groups(const PlanStep& step) {
  std::vector<std::vector<double>> seen;
  for (const Move& m : step.moves) {
    if (is_zero(m.translation)) continue;
    if (std::find(seen.begin(), seen.end(), m.translation) == seen.end()) {
      seen.push_back(m.translation);
    }
  }
  return static_cast<int>(seen.size());
}

GroupBound bound_moving_groups(QueryResult& result, int max_groups,
                               const GroupBoundGeometry& geometry) {
  const std::vector<PlanStep>& steps = result.plan.steps;
  if (std::all_of(steps.begin(), steps.end(),
                  [&](const PlanStep& s) { return moving_groups(s) <= max_groups; })) {
    return GroupBound::kHolds;
  }
  Rewriter rw(geometry, max_groups);
  QVector x(static_cast<std::size_t>(geometry.parts) * geometry.dim, Q(0));
  std::vector<PlanStep> out;
  for (std::size_t s = 0; s + 1 < steps.size(); ++s) {
    const Displacement d = displacement_of(steps[s], geometry.parts, geometry.dim);
    if (!rw.finite(x, d, 0, out)) {
      return rw.stopped() ? GroupBound::kStopped : GroupBound::kNotFound;
    }
  }
  const Displacement d = displacement_of(steps.back(), geometry.parts, geometry.dim);
  if (moving_groups(steps.back()) <= max_groups) {
    QueryResult candidate = result;
    out.push_back(steps.back());
    candidate.plan.steps = std::move(out);
    if (!geometry.verify(candidate).empty()) return GroupBound::kNotFound;
    result = std::move(candidate);
    return GroupBound::kRewritten;
  }
  if (rw.last(x, d, out, result)) return GroupBound::kRewritten;
  return rw.stopped() ? GroupBound::kStopped : GroupBound::kNotFound;
}

void apply_group_bound(QueryResult& result, const QueryOptions& options,
                       GroupBoundGeometry geometry, std::chrono::steady_clock::time_point start) {
  if (options.max_groups <= 0 || result.verdict != Verdict::kSeparable) return;
  std::string reason;
  double next_report = 0.0;  // the progress callback about every 0.2 s, as in the search
  geometry.stop = [&] {
    const double used =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.time_limit > 0.0 && used >= options.time_limit) {
      reason = "time_limit";
    } else if (options.progress && used >= next_report) {
      next_report = used + 0.2;
      QueryStats s = result.stats;
      s.seconds = used;
      if (!options.progress(s)) reason = "cancelled";
    }
    return !reason.empty();
  };
  const GroupBound outcome = bound_moving_groups(result, options.max_groups, geometry);
  if (outcome == GroupBound::kHolds || outcome == GroupBound::kRewritten) return;
  if (outcome == GroupBound::kNotFound && geometry.locked && geometry.locked(options.max_groups)) {
    result.verdict = Verdict::kNotSeparable;  // no bounded step can start: a proof
    result.reason.clear();
  } else {
    result.verdict = Verdict::kUndecided;
    result.reason = outcome == GroupBound::kStopped ? reason : "group_bound";
  }
  result.plan.steps.clear();
  result.groups.clear();
}

}  // namespace tsep::detail
