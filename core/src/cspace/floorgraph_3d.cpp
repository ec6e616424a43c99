// Floorgraphs of 3D pairs: a binary space partition of R^3 by the facet planes of the obstacle
// pieces, its free leaves grown while they stay free, cells contained in others pruned, and the
// adjacency of the cells. Axis-parallel rows are decided by intervals, others by LPs of 3 or 4
// variables (float simplex, every answer confirmed exactly: decide_feasible).
#include "cspace/floorgraph_3d.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

#include "lp/linear_program.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

Q dot3(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A row over the pair's distinct facet normals N (first non-zero coordinate positive):
// sign * N[nid] . x >= c, or = c in a region's eq rows.
struct HRow {
  int nid = 0;
  int sign = 1;
  Q c;
  bool operator==(const HRow& o) const { return nid == o.nid && sign == o.sign && c == o.c; }
  bool operator<(const HRow& o) const {
    return std::tie(nid, sign) != std::tie(o.nid, o.sign)
               ? std::tie(nid, sign) < std::tie(o.nid, o.sign)
               : c < o.c;
  }
};

struct Region {
  std::vector<HRow> ge, eq;
};

// The open half-space s . x < d of a piece's interior.
struct StrictRow {
  QPoint3 s;
  Q d;
};

class Builder {
 public:
  Builder(const PairSpace3& pair, const Floorgraph3Options& options) : options_(options) {
    // Identical pieces (voxel parts give many) are one obstacle.
    std::map<std::vector<QPoint3>, int, VertexLess> seen;
    for (const ObstaclePiece3& p : pair.obstacle) {
      if (seen.emplace(p.vertices, static_cast<int>(pieces_.size())).second) pieces_.push_back(&p);
    }
    facets_.resize(pieces_.size());
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      const ObstaclePiece3& piece = *pieces_[p];
      for (std::size_t k = 0; k < piece.normals.size(); ++k) {
        const auto [nid, sign] = normal_id(piece.normals[k]);
        facets_[p].push_back({nid, sign, piece.offsets[k]});  // sign N . x <= c inside
      }
    }
  }

  Floorgraph3 run() {
    Floorgraph3 out;
    std::vector<int> all(pieces_.size());
    for (std::size_t p = 0; p < all.size(); ++p) all[p] = static_cast<int>(p);
    split(Region{}, all);
    std::vector<Region> cells = std::move(leaves_);
    if (options_.grow) {
      for (Region& r : cells) grow(r);
    }
    for (Region& r : cells) {
      std::sort(r.ge.begin(), r.ge.end());
      r.ge.erase(std::unique(r.ge.begin(), r.ge.end()), r.ge.end());
      std::sort(r.eq.begin(), r.eq.end());
      r.eq.erase(std::unique(r.eq.begin(), r.eq.end()), r.eq.end());
    }
    if (options_.prune) cells = prune(std::move(cells));
    std::vector<QVector> witness;
    for (const Region& r : cells) {
      std::optional<QVector> w = point_in(r);
      if (!w) throw InternalError("floorgraph_3d: an empty cell");
      witness.push_back(std::move(*w));
    }
    const std::size_t n = cells.size();
    out.neighbors.assign(n, {});
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = a + 1; b < n; ++b) {
        bool meet = contains_point(cells[b], witness[a]) || contains_point(cells[a], witness[b]);
        if (!meet) {
          Region both = cells[a];
          both.ge.insert(both.ge.end(), cells[b].ge.begin(), cells[b].ge.end());
          both.eq.insert(both.eq.end(), cells[b].eq.begin(), cells[b].eq.end());
          meet = point_in(both).has_value();
        }
        if (meet) {
          out.neighbors[a].push_back(static_cast<int>(b));
          out.neighbors[b].push_back(static_cast<int>(a));
        }
      }
    }
    for (auto& nb : out.neighbors) std::sort(nb.begin(), nb.end());
    for (const Region& r : cells) {
      FloorCell3 cell;
      for (const HRow& h : r.ge) cell.ge.push_back({oriented(h), h.c});
      for (const HRow& h : r.eq) cell.eq.push_back({oriented(h), h.c});
      cell.bounded = bounded(r);
      out.cells.push_back(std::move(cell));
    }
    return out;
  }

 private:
  struct VertexLess {
    bool operator()(const std::vector<QPoint3>& a, const std::vector<QPoint3>& b) const {
      return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                          [](const QPoint3& p, const QPoint3& q) {
                                            if (p.x != q.x) return p.x < q.x;
                                            if (p.y != q.y) return p.y < q.y;
                                            return p.z < q.z;
                                          });
    }
  };

  std::pair<int, int> normal_id(const QPoint3& a) {
    int sign = 1;
    QPoint3 n = a;
    const Q& first = sgn(a.x) != 0 ? a.x : (sgn(a.y) != 0 ? a.y : a.z);
    if (sgn(first) < 0) {
      sign = -1;
      n = {-a.x, -a.y, -a.z};
    }
    for (std::size_t k = 0; k < normals_.size(); ++k) {
      if (normals_[k].x == n.x && normals_[k].y == n.y && normals_[k].z == n.z)
        return {static_cast<int>(k), sign};
    }
    normals_.push_back(n);
    const auto [axis, unit] = axis_of(n);
    axis_.push_back(unit > 0 ? axis : -1);
    return {static_cast<int>(normals_.size()) - 1, sign};
  }

  QPoint3 oriented(const HRow& h) const {
    const QPoint3& n = normals_[h.nid];
    return h.sign > 0 ? n : QPoint3{-n.x, -n.y, -n.z};
  }

  // min and max of N[nid] . v over the vertices of piece p (cached).
  const std::pair<Q, Q>& support(int p, int nid) {
    auto key = std::make_pair(p, nid);
    auto it = support_.find(key);
    if (it != support_.end()) return it->second;
    const QPoint3& n = normals_[nid];
    Q lo, hi;
    bool first = true;
    for (const QPoint3& v : pieces_[p]->vertices) {
      const Q t = dot3(n, v);
      if (first || t < lo) lo = t;
      if (first || t > hi) hi = t;
      first = false;
    }
    return support_.emplace(key, std::make_pair(lo, hi)).first->second;
  }

  // A region row that the whole piece lies (weakly) outside of: then the piece's interior
  // misses the region (the interior lies strictly inside the piece's extent along any normal).
  bool far(const Region& r, int p) {
    for (const HRow& h : r.ge) {
      const auto& [lo, hi] = support(p, h.nid);
      const Q max_signed = h.sign > 0 ? hi : -lo;
      if (max_signed <= h.c) return true;
    }
    for (const HRow& h : r.eq) {
      const auto& [lo, hi] = support(p, h.nid);
      const Q value = h.sign > 0 ? h.c : -h.c;  // N . x = value
      if (hi <= value || lo >= value) return true;
    }
    return false;
  }

  // offset_var < 0: r's rows over x (3 variables); else homogenised over (y, sigma) with sigma
  // the variable offset_var: a . y - c sigma >= 0 (or = 0).
  void add_rows(const Region& r, int offset_var, LinearProgram& lp) const {
    auto emit = [&](const HRow& h, LpSense sense) {
      const QPoint3 n = oriented(h);
      std::vector<std::pair<int, Q>> e{{0, n.x}, {1, n.y}, {2, n.z}};
      if (offset_var < 0) {
        lp.add_row_q(e, sense, h.c);
      } else {
        e.emplace_back(offset_var, -h.c);
        lp.add_row_q(e, sense, Q(0));
      }
    };
    for (const HRow& h : r.ge) emit(h, LpSense::kGreaterEqual);
    for (const HRow& h : r.eq) emit(h, LpSense::kEqual);
  }

  // Axis-parallel rows (boxes: voxel puzzles, furniture) are decided by intervals, exactly; any
  // other row by an LP, float first and confirmed exactly (decide_feasible).
  struct Interval {
    bool has_lo = false, has_hi = false;
    Q lo, hi;
    void at_least(const Q& v) {
      if (!has_lo || v > lo) lo = v;
      has_lo = true;
    }
    void at_most(const Q& v) {
      if (!has_hi || v < hi) hi = v;
      has_hi = true;
    }
  };

  // The axis of a unit normal +-e_a as (a, sign), or (-1, 0).
  static std::pair<int, int> axis_of(const QPoint3& n) {
    const Q* c[3] = {&n.x, &n.y, &n.z};
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      if (sgn(*c[a]) == 0) continue;
      if (axis >= 0) return {-1, 0};
      axis = a;
    }
    if (axis < 0) return {-1, 0};
    const Q& v = *c[axis];
    if (v == 1) return {axis, 1};
    if (v == -1) return {axis, -1};
    return {-1, 0};
  }

  // The region as three closed intervals, when every row is axis-parallel.
  bool as_box(const Region& r, Interval (&box)[3]) const {
    for (const HRow& h : r.ge) {
      const int a = axis_[h.nid];
      if (a < 0) return false;
      if (h.sign > 0) {
        box[a].at_least(h.c);  // x_a >= c
      } else {
        box[a].at_most(-h.c);  // -x_a >= c
      }
    }
    for (const HRow& h : r.eq) {
      const int a = axis_[h.nid];
      if (a < 0) return false;
      const Q v = h.sign > 0 ? h.c : Q(-h.c);
      box[a].at_least(v);
      box[a].at_most(v);
    }
    return true;
  }

  std::optional<QVector> point_in(const Region& r) const {
    Interval box[3];
    if (as_box(r, box)) {
      QVector x(3);
      for (int a = 0; a < 3; ++a) {
        if (box[a].has_lo && box[a].has_hi && box[a].lo > box[a].hi) return std::nullopt;
        x[a] = box[a].has_lo ? box[a].lo : (box[a].has_hi ? box[a].hi : Q(0));
      }
      return x;
    }
    LinearProgram lp(3);
    add_rows(r, -1, lp);
    std::optional<QVector> w;
    if (!decide_feasible(lp, solves_, &w)) return std::nullopt;
    if (!w) throw InternalError("floorgraph_3d: a feasible region without an exact point");
    return w;
  }

  // Whether the non-empty region r has a point satisfying every strict row. Homogenised:
  // (y, sigma) with r's rows times sigma, s . y - d sigma <= -1 and sigma >= 0. sigma > 0 gives
  // the point y / sigma; sigma = 0 a recession direction of r along which every strict row
  // decreases without bound, so that far enough out from any point of r they all hold; and a
  // strict point x with slack delta gives (x / delta, 1 / delta).
  bool strictly_meets(const Region& r, const std::vector<StrictRow>& strict) const {
    Interval box[3];
    if (as_box(r, box)) {
      Interval open[3];  // strict bounds
      bool axis_parallel = true;
      for (const StrictRow& s : strict) {
        const auto [a, sign] = axis_of(s.s);
        if (a < 0) {
          axis_parallel = false;
          break;
        }
        if (sign > 0) {
          open[a].at_most(s.d);  // x_a < d
        } else {
          open[a].at_least(-s.d);  // -x_a < d
        }
      }
      if (axis_parallel) {
        for (int a = 0; a < 3; ++a) {
          const Interval& c = box[a];
          const Interval& o = open[a];
          if (c.has_lo && c.has_hi && c.lo > c.hi) return false;
          if (o.has_lo && o.has_hi && o.lo >= o.hi) return false;
          if (c.has_lo && o.has_hi && c.lo >= o.hi) return false;
          if (o.has_lo && c.has_hi && o.lo >= c.hi) return false;
        }
        return true;
      }
    }
    LinearProgram lp(4);
    add_rows(r, 3, lp);
    for (const StrictRow& s : strict) {
      const std::vector<std::pair<int, Q>> e{{0, s.s.x}, {1, s.s.y}, {2, s.s.z}, {3, -s.d}};
      lp.add_row_q(e, LpSense::kLessEqual, Q(-1));
    }
    lp.add_row_q(std::vector<std::pair<int, Q>>{{3, Q(1)}}, LpSense::kGreaterEqual, Q(0));
    return decide_feasible(lp, solves_);
  }

  bool interior_meets(const Region& r, int p) {
    if (far(r, p)) return false;
    std::vector<StrictRow> strict;
    for (const HRow& f : facets_[p]) strict.push_back({oriented(f), f.c});
    return strictly_meets(r, strict);
  }

  std::vector<int> blockers_of(const Region& r, const std::vector<int>& candidates) {
    std::vector<int> out;
    for (int p : candidates) {
      if (interior_meets(r, p)) out.push_back(p);
    }
    return out;
  }

  // Whether the plane N[nid] . x = value has points of r strictly on both sides.
  bool cuts(const Region& r, int nid, const Q& value) const {
    for (const HRow& h : r.eq) {
      if (h.nid == nid) return false;
    }
    for (const HRow& h : r.ge) {
      if (h.nid != nid) continue;
      // sign > 0: N . x >= c, no point below value <= c; sign < 0: N . x <= -c.
      if (h.sign > 0 && value <= h.c) return false;
      if (h.sign < 0 && value >= -h.c) return false;
    }
    const QPoint3& n = normals_[nid];
    return strictly_meets(r, {{n, value}}) && strictly_meets(r, {{{-n.x, -n.y, -n.z}, -value}});
  }

  void split(const Region& r, const std::vector<int>& blockers) {
    if (blockers.empty()) {
      leaves_.push_back(r);
      return;
    }
    // Candidate planes: the blockers' facet planes, fewest blockers straddling first.
    std::map<std::pair<int, Q>, int> straddle;
    std::vector<std::pair<int, Q>> order;
    for (int b : blockers) {
      for (const HRow& f : facets_[b]) {
        const Q value = f.sign > 0 ? f.c : -f.c;  // the plane N . x = value
        auto key = std::make_pair(f.nid, value);
        if (straddle.count(key)) continue;
        int count = 0;
        for (int q : blockers) {
          const auto& [lo, hi] = support(q, f.nid);
          count += lo < value && value < hi;
        }
        straddle.emplace(key, count);
        order.push_back(key);
      }
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](const auto& a, const auto& b) { return straddle[a] < straddle[b]; });
    for (const auto& [nid, value] : order) {
      if (!cuts(r, nid, value)) continue;
      Region above = r, below = r;
      above.ge.push_back({nid, 1, value});
      below.ge.push_back({nid, -1, -value});
      split(above, blockers_of(above, blockers));
      split(below, blockers_of(below, blockers));
      return;
    }
    // No facet plane of a blocker cuts r: r lies in every blocker, its free points on their
    // boundaries; those of the first blocker's facet planes that meet r.
    const int b = blockers.front();
    for (const HRow& f : facets_[b]) {
      Region face = r;
      face.eq.push_back(f);
      if (!point_in(face)) continue;
      std::vector<int> rest;
      for (int q : blockers) {
        if (q != b) rest.push_back(q);
      }
      split(face, blockers_of(face, rest));
    }
  }

  bool free(const Region& r) {
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      if (interior_meets(r, static_cast<int>(p))) return false;
    }
    return true;
  }

  void grow(Region& r) {
    // Equations first: each may open to one side.
    for (std::size_t k = 0; k < r.eq.size();) {
      const HRow h = r.eq[k];
      bool opened = false;
      for (int side : {1, -1}) {
        Region t = r;
        t.eq.erase(t.eq.begin() + static_cast<std::ptrdiff_t>(k));
        t.ge.push_back({h.nid, h.sign * side, side * h.c});
        if (free(t)) {
          r = std::move(t);
          opened = true;
          break;
        }
      }
      if (!opened) ++k;
    }
    // Then every inequality, latest cut first.
    for (std::size_t k = r.ge.size(); k-- > 0;) {
      Region t = r;
      t.ge.erase(t.ge.begin() + static_cast<std::ptrdiff_t>(k));
      if (free(t)) r = std::move(t);
    }
  }

  bool contains_point(const Region& r, const QVector& x) const {
    const QPoint3 p{x[0], x[1], x[2]};
    for (const HRow& h : r.ge) {
      if (dot3(oriented(h), p) < h.c) return false;
    }
    for (const HRow& h : r.eq) {
      if (dot3(oriented(h), p) != h.c) return false;
    }
    return true;
  }

  // Whether region a lies in region b (a non-empty; witness: a point of a).
  bool inside(const Region& a, const QVector& witness, const Region& b) const {
    if (!contains_point(b, witness)) return false;
    for (const HRow& h : b.ge) {
      if (strictly_meets(a, {{oriented(h), h.c}})) return false;  // a point with row < c
    }
    for (const HRow& h : b.eq) {
      const QPoint3 n = oriented(h);
      if (strictly_meets(a, {{n, h.c}})) return false;
      if (strictly_meets(a, {{{-n.x, -n.y, -n.z}, -h.c}})) return false;
    }
    return true;
  }

  std::vector<Region> prune(std::vector<Region> cells) {
    // Duplicates first, then cells inside another one: lower-dimensional and smaller ones are
    // the candidates first (more equations, then more inequalities).
    std::sort(cells.begin(), cells.end(), [](const Region& a, const Region& b) {
      return std::tie(a.eq, a.ge) < std::tie(b.eq, b.ge);
    });
    cells.erase(
        std::unique(cells.begin(), cells.end(),
                    [](const Region& a, const Region& b) { return a.eq == b.eq && a.ge == b.ge; }),
        cells.end());
    std::stable_sort(cells.begin(), cells.end(), [](const Region& a, const Region& b) {
      if (a.eq.size() != b.eq.size()) return a.eq.size() > b.eq.size();
      return a.ge.size() > b.ge.size();
    });
    std::vector<QVector> witness;
    for (const Region& r : cells) witness.push_back(*point_in(r));
    std::vector<char> alive(cells.size(), 1);
    for (std::size_t a = 0; a < cells.size(); ++a) {
      for (std::size_t b = 0; b < cells.size(); ++b) {
        if (b == a || !alive[b]) continue;
        if (inside(cells[a], witness[a], cells[b])) {
          alive[a] = 0;
          break;
        }
      }
    }
    std::vector<Region> out;
    for (std::size_t a = 0; a < cells.size(); ++a) {
      if (alive[a]) out.push_back(std::move(cells[a]));
    }
    return out;
  }

  // Whether the recession cone of r is {0}: no non-zero y with every row homogeneous, looked
  // for in each of the 8 orthants (s_i y_i >= 0, sum s_i y_i >= 1).
  bool bounded(const Region& r) const {
    Interval box[3];
    if (as_box(r, box)) {
      for (const Interval& c : box) {
        if (!c.has_lo || !c.has_hi) return false;
      }
      return true;
    }
    Region cone = r;
    for (HRow& h : cone.ge) h.c = 0;
    for (HRow& h : cone.eq) h.c = 0;
    for (int mask = 0; mask < 8; ++mask) {
      LinearProgram lp(3);
      add_rows(cone, -1, lp);
      std::vector<std::pair<int, Q>> sum;
      for (int i = 0; i < 3; ++i) {
        const Q s = (mask >> i) & 1 ? Q(-1) : Q(1);
        lp.add_row_q(std::vector<std::pair<int, Q>>{{i, s}}, LpSense::kGreaterEqual, Q(0));
        sum.emplace_back(i, s);
      }
      lp.add_row_q(sum, LpSense::kGreaterEqual, Q(1));
      if (decide_feasible(lp, solves_)) return false;
    }
    return true;
  }

  Floorgraph3Options options_;
  std::vector<const ObstaclePiece3*> pieces_;
  std::vector<QPoint3> normals_;
  std::vector<std::vector<HRow>> facets_;  // per piece: sign N . x <= c inside
  std::map<std::pair<int, int>, std::pair<Q, Q>> support_;
  std::vector<Region> leaves_;
  std::vector<int> axis_;  // per normal: its axis when it is a unit vector e_a, else -1
  mutable long solves_ = 0;
};

}  // namespace

Floorgraph3 build_floorgraph_3d(const PairSpace3& pair, const Floorgraph3Options& options) {
  return Builder(pair, options).run();
}

bool cell_contains(const FloorCell3& cell, const QPoint3& x) {
  for (const auto& r : cell.ge) {
    if (dot3(r.n, x) < r.c) return false;
  }
  for (const auto& r : cell.eq) {
    if (dot3(r.n, x) != r.c) return false;
  }
  return true;
}

std::vector<int> cells_containing(const Floorgraph3& graph, const QPoint3& x) {
  std::vector<int> out;
  for (std::size_t k = 0; k < graph.cells.size(); ++k) {
    if (cell_contains(graph.cells[k], x)) out.push_back(static_cast<int>(k));
  }
  return out;
}

}  // namespace tsep::detail
