// Independent verification of 3D plans: shares nothing with the search but the obstacle pieces
// of the pairs (their H-representation, relaxed by the scene's contact tolerance: parts may
// overlap by up to the tolerance per pair of convex pieces) and the exact arithmetic. Without
// the scene's pair spaces the pieces come from its lazy obstacles (the same pieces, built only
// where a step's motion meets their bounding box), and "apart" is checked against the parts'
// own vertices, a bound of the obstacle.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "sequence/scene_3d.hpp"

namespace tsep::detail {

namespace {

// The pair spaces the plan needs: every pair whose relative position changes in some step (the
// others keep the placement the scene was built in, which no query accepts overlapping). Taken
// from the scene when it has them, else built here.
// moves[i * k + j] (i < j) tells which pairs they are.
std::vector<const PairSpace3*> moving_pairs(const Scene3& sc, const QueryResult& r,
                                            std::vector<PairSpace3>& built,
                                            std::vector<char>& moves) {
  moves.assign(static_cast<std::size_t>(sc.k) * sc.k, 0);
  for (const PlanStep& step : r.plan.steps) {
    std::vector<const std::vector<double>*> t(sc.k, nullptr);
    for (const Move& m : step.moves) {
      if (m.part >= 0 && m.part < sc.k) t[m.part] = &m.translation;
    }
    auto zero = [](const std::vector<double>* v) {
      return v == nullptr || std::all_of(v->begin(), v->end(), [](double c) { return c == 0.0; });
    };
    for (int i = 0; i < sc.k; ++i) {
      for (int j = i + 1; j < sc.k; ++j) {
        const bool same = (zero(t[i]) && zero(t[j])) || (t[i] && t[j] && *t[i] == *t[j]);
        if (!same) moves[static_cast<std::size_t>(i) * sc.k + j] = 1;
      }
    }
  }
  std::vector<std::pair<int, int>> wanted;
  for (int i = 0; i < sc.k; ++i) {
    for (int j = i + 1; j < sc.k; ++j) {
      if (moves[static_cast<std::size_t>(i) * sc.k + j]) wanted.emplace_back(i, j);
    }
  }
  std::vector<const PairSpace3*> out;
  if (!sc.pairs_built && sc.lazy) {
    // Lazy pieces: a pair space per moving pair with only i and j set.
    built.reserve(wanted.size());
    for (const auto& [i, j] : wanted) {
      PairSpace3 pr;
      pr.i = i;
      pr.j = j;
      built.push_back(std::move(pr));
    }
    for (const PairSpace3& pr : built) out.push_back(&pr);
  } else if (!sc.pairs_built) {
    built.reserve(wanted.size());  // no reallocation: the pointers below stay valid
    for (const auto& [i, j] : wanted) {
      built.push_back(build_pair_space_3d(i, j, sc.pieces[i], sc.pieces[j], sc.tolerance_of(i, j),
                                          {}, sc.clearance_of(i, j)));
    }
    for (const PairSpace3& pr : built) out.push_back(&pr);
  } else {
    for (const auto& [i, j] : wanted) out.push_back(&sc.pair(i, j));
  }
  return out;
}

}  // namespace

std::string verify_plan_3d(const Scene3& sc, const QueryResult& r) {
  std::ostringstream err;
  std::vector<PairSpace3> built;
  std::vector<char> moves;
  const std::vector<const PairSpace3*> pairs = moving_pairs(sc, r, built, moves);
  const bool lazy = !sc.pairs_built && sc.lazy;
  const QPoint3 zero{Q(0), Q(0), Q(0)};
  std::vector<QPoint3> pos(sc.k, zero);
  std::vector<QPoint3> last(sc.k, zero);
  if (r.plan.steps.empty()) return "the plan has no step";
  for (std::size_t s = 0; s < r.plan.steps.size(); ++s) {
    std::vector<QPoint3> next = pos;
    std::vector<QPoint3> disp(sc.k, zero);
    for (const Move& m : r.plan.steps[s].moves) {
      if (m.part < 0 || m.part >= sc.k || m.translation.size() != 3) {
        err << "step " << s << ": malformed move";
        return err.str();
      }
      for (double t : m.translation) {
        if (!std::isfinite(t)) {
          err << "step " << s << ": translation not finite";
          return err.str();
        }
      }
      if (sc.fixed[m.part]) {
        err << "step " << s << ": fixed part " << m.part << " moves";
        return err.str();
      }
      disp[m.part] = {to_rational(m.translation[0]), to_rational(m.translation[1]),
                      to_rational(m.translation[2])};
      const QPoint3& p = pos[m.part];
      next[m.part] = {p.x + disp[m.part].x, p.y + disp[m.part].y, p.z + disp[m.part].z};
    }
    for (const PairSpace3* p : pairs) {
      const PairSpace3& pr = *p;
      const QPoint3 a{pos[pr.i].x - pos[pr.j].x, pos[pr.i].y - pos[pr.j].y,
                      pos[pr.i].z - pos[pr.j].z};
      const QPoint3 b{next[pr.i].x - next[pr.j].x, next[pr.i].y - next[pr.j].y,
                      next[pr.i].z - next[pr.j].z};
      const bool hits =
          lazy ? scene_motion_enters_3d(sc, pr.i, pr.j, a, {b.x - a.x, b.y - a.y, b.z - a.z}, false)
               : !segment_avoids_obstacle_3d(pr.obstacle, a, b);
      if (hits) {
        err << "step " << s << ": parts " << pr.i << " and " << pr.j << " collide";
        return err.str();
      }
    }
    pos = std::move(next);
    last = std::move(disp);
  }
  // Apart: parts of different groups have a non-zero relative displacement w in the last step
  // and lie beyond their obstacle along w (w.x > w.v for every obstacle vertex v).
  std::vector<int> group(sc.k, -1);
  for (std::size_t g = 0; g < r.groups.size(); ++g) {
    for (int i : r.groups[g]) {
      if (i < 0 || i >= sc.k || group[i] >= 0) return "groups are not a partition of the parts";
      group[i] = static_cast<int>(g);
    }
  }
  for (int i = 0; i < sc.k; ++i) {
    if (group[i] < 0) return "a part belongs to no group";
  }
  // Parts of different groups that never moved apart are caught here as well: their pair is
  // not among the moving ones.
  for (int i = 0; i < sc.k; ++i) {
    for (int j = i + 1; j < sc.k; ++j) {
      if (group[i] == group[j]) continue;
      if (!moves[static_cast<std::size_t>(i) * sc.k + j]) {
        err << "parts " << i << " and " << j << " are in different groups but did not move "
            << "apart in the last step";
        return err.str();
      }
    }
  }
  for (const PairSpace3* p : pairs) {
    const PairSpace3& pr = *p;
    if (group[pr.i] == group[pr.j]) continue;
    const QPoint3 w{last[pr.i].x - last[pr.j].x, last[pr.i].y - last[pr.j].y,
                    last[pr.i].z - last[pr.j].z};
    const QPoint3 x{pos[pr.i].x - pos[pr.j].x, pos[pr.i].y - pos[pr.j].y,
                    pos[pr.i].z - pos[pr.j].z};
    if (sgn(w.x) == 0 && sgn(w.y) == 0 && sgn(w.z) == 0) {
      err << "parts " << pr.i << " and " << pr.j << " are in different groups but did not move "
          << "apart in the last step";
      return err.str();
    }
    const Q wx = w.x * x.x + w.y * x.y + w.z * x.z;
    if (lazy) {
      // Every a - b, a of part j and b of part i (in the scene's placement): w.(a - b) < w.x.
      bool first = true;
      Q hi_j, lo_i;
      for (const ConvexPolyhedron3& piece : sc.pieces[pr.j]) {
        for (const QPoint3& v : piece.vertices) {
          const Q d = w.x * v.x + w.y * v.y + w.z * v.z;
          if (first || d > hi_j) hi_j = d;
          first = false;
        }
      }
      first = true;
      for (const ConvexPolyhedron3& piece : sc.pieces[pr.i]) {
        for (const QPoint3& v : piece.vertices) {
          const Q d = w.x * v.x + w.y * v.y + w.z * v.z;
          if (first || d < lo_i) lo_i = d;
          first = false;
        }
      }
      // Part j grown by a clearance's cube reaches c |w|_1 further along w.
      if (const double c = sc.clearance_of(pr.i, pr.j); c > 0) {
        hi_j += to_rational(c) * Q(abs(w.x) + abs(w.y) + abs(w.z));
      }
      if (hi_j - lo_i >= wx) {
        err << "parts " << pr.i << " and " << pr.j << " are not apart after the last step";
        return err.str();
      }
      continue;
    }
    for (const ObstaclePiece3& piece : pr.obstacle) {
      for (const QPoint3& v : piece.vertices) {
        if (w.x * v.x + w.y * v.y + w.z * v.z >= wx) {
          err << "parts " << pr.i << " and " << pr.j << " are not apart after the last step";
          return err.str();
        }
      }
    }
  }
  return {};
}

}  // namespace tsep::detail
