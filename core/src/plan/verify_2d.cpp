// Independent verification of 2D plans: shares nothing with the search but the obstacle
// pieces of the pairs (their H-representation) and the exact arithmetic.
#include <cmath>
#include <sstream>

#include "oneshot/scene_2d.hpp"

namespace tsep::detail {

std::string verify_plan_2d(const Scene2& sc, const QueryResult& r) {
  std::ostringstream err;
  std::vector<QPoint2> pos(sc.k, QPoint2{Q(0), Q(0)});
  std::vector<QPoint2> last(sc.k, QPoint2{Q(0), Q(0)});
  if (r.plan.steps.empty()) return "the plan has no step";
  for (std::size_t s = 0; s < r.plan.steps.size(); ++s) {
    std::vector<QPoint2> next = pos;
    std::vector<QPoint2> disp(sc.k, QPoint2{Q(0), Q(0)});
    for (const Move& m : r.plan.steps[s].moves) {
      if (m.part < 0 || m.part >= sc.k || m.translation.size() != 2) {
        err << "step " << s << ": malformed move";
        return err.str();
      }
      if (!std::isfinite(m.translation[0]) || !std::isfinite(m.translation[1])) {
        err << "step " << s << ": translation not finite";
        return err.str();
      }
      if (sc.fixed[m.part]) {
        err << "step " << s << ": fixed part " << m.part << " moves";
        return err.str();
      }
      disp[m.part] = {to_rational(m.translation[0]), to_rational(m.translation[1])};
      next[m.part] = {pos[m.part].x + disp[m.part].x, pos[m.part].y + disp[m.part].y};
    }
    for (const PairSpace2& pr : sc.pairs) {
      const QPoint2 a{pos[pr.i].x - pos[pr.j].x, pos[pr.i].y - pos[pr.j].y};
      const QPoint2 b{next[pr.i].x - next[pr.j].x, next[pr.i].y - next[pr.j].y};
      if (!segment_avoids_obstacle(pr.obstacle, a, b, pr.tolerance)) {
        err << "step " << s << ": parts " << pr.i << " and " << pr.j << " collide";
        return err.str();
      }
    }
    pos = std::move(next);
    last = std::move(disp);
  }
  // Apart: parts of different groups have a non-zero relative displacement w in the last step
  // and lie beyond their obstacle along w (w.x > w.v for every obstacle vertex v), so moving on
  // along w never brings them back together.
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
  for (const PairSpace2& pr : sc.pairs) {
    if (group[pr.i] == group[pr.j]) continue;
    const QPoint2 w{last[pr.i].x - last[pr.j].x, last[pr.i].y - last[pr.j].y};
    const QPoint2 x{pos[pr.i].x - pos[pr.j].x, pos[pr.i].y - pos[pr.j].y};
    if (sgn(w.x) == 0 && sgn(w.y) == 0) {
      err << "parts " << pr.i << " and " << pr.j << " are in different groups but did not move "
          << "apart in the last step";
      return err.str();
    }
    const Q wx = w.x * x.x + w.y * x.y;
    for (const ObstaclePiece2& piece : pr.obstacle) {
      for (const QPoint2& v : piece.vertices) {
        if (w.x * v.x + w.y * v.y >= wx) {
          err << "parts " << pr.i << " and " << pr.j << " are not apart after the last step";
          return err.str();
        }
      }
    }
  }
  return {};
}

}  // namespace tsep::detail
