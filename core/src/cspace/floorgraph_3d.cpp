// Floorgraphs of 3D pairs: a binary space partition of R^3 by the facet planes of the obstacle
// pieces, its free leaves grown while they stay free, cells contained in others pruned, and the
// adjacency of the cells. Pairs of axis-parallel pieces (boxes: voxel puzzles, furniture) are
// decided by intervals throughout; other rows by LPs of 3 or 4 variables (float simplex, every
// answer confirmed exactly: decide_feasible).
#include "cspace/floorgraph_3d.hpp"

#include <algorithm>
#include <array>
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
// N[nid] . x >= v (sign > 0) or <= v (sign < 0); in a region's eq rows N[nid] . x = v (sign 1).
struct HRow {
  int nid = 0;
  int sign = 1;
  Q v;
  bool operator==(const HRow& o) const { return nid == o.nid && sign == o.sign && v == o.v; }
  bool operator<(const HRow& o) const {
    if (nid != o.nid) return nid < o.nid;
    if (sign != o.sign) return sign < o.sign;
    return v < o.v;
  }
};

struct Region {
  std::vector<HRow> ge, eq;
};

// A facet plane of a piece, N[nid] . x = v, with the piece's interior on the side N . x < v
// (below) or N . x > v.
struct Facet {
  int nid = 0;
  bool below = true;
  Q v;
};

// A closed interval with optional ends (pointers into rows or supports: no copies).
struct Interval {
  const Q* lo = nullptr;
  const Q* hi = nullptr;
  void at_least(const Q& x) {
    if (lo == nullptr || x > *lo) lo = &x;
  }
  void at_most(const Q& x) {
    if (hi == nullptr || x < *hi) hi = &x;
  }
  bool empty() const { return lo != nullptr && hi != nullptr && *lo > *hi; }
};
using Box = std::array<Interval, 3>;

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
        // a . x <= c with a = sign N: N . x <= c (sign > 0) or N . x >= -c.
        const auto [nid, sign] = normal_id(piece.normals[k]);
        facets_[p].push_back({nid, sign > 0, sign > 0 ? piece.offsets[k] : Q(-piece.offsets[k])});
      }
    }
    const std::size_t nn = normals_.size();
    support_.resize(pieces_.size() * nn);
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      for (std::size_t nid = 0; nid < nn; ++nid) {
        auto& [lo, hi] = support_[p * nn + nid];
        bool first = true;
        for (const QPoint3& v : pieces_[p]->vertices) {
          const Q t = dot3(normals_[nid], v);
          if (first || t < lo) lo = t;
          if (first || t > hi) hi = t;
          first = false;
        }
      }
    }
    boxes_ =
        !pieces_.empty() && std::all_of(axis_.begin(), axis_.end(), [](int a) { return a >= 0; });
    if (boxes_) {
      for (std::size_t nid = 0; nid < nn; ++nid) axis_nid_[axis_[nid]] = static_cast<int>(nid);
      boxes_ = std::all_of(axis_nid_.begin(), axis_nid_.end(), [](int n) { return n >= 0; });
    }
  }

  Floorgraph3 run() {
    Floorgraph3 out;
    std::vector<int> all(pieces_.size());
    for (std::size_t p = 0; p < all.size(); ++p) all[p] = static_cast<int>(p);
    // The leaves of the partition that cuts alone gives (full-dimensional; grown), then the
    // lower-dimensional free sets on the boundaries of the pieces that they do not cover.
    split(Region{}, all);
    std::vector<Region> cells = std::move(leaves_);
    leaves_.clear();
    if (options_.grow) {
      for (Region& r : cells) grow(r);
    }
    const std::vector<Region> full = cells;
    full_ = &full;
    for (const Deferred& d : deferred_) faces(d.region, d.blockers);
    for (Region& r : leaves_) {
      if (options_.grow) grow(r);
      cells.push_back(std::move(r));
    }
    full_ = nullptr;
    for (Region& r : cells) {
      std::sort(r.ge.begin(), r.ge.end());
      r.ge.erase(std::unique(r.ge.begin(), r.ge.end()), r.ge.end());
      std::sort(r.eq.begin(), r.eq.end());
      r.eq.erase(std::unique(r.eq.begin(), r.eq.end()), r.eq.end());
    }
    if (options_.prune) cells = prune(std::move(cells));
    const std::size_t n = cells.size();
    out.neighbors.assign(n, {});
    auto edge = [&](std::size_t a, std::size_t b) {
      out.neighbors[a].push_back(static_cast<int>(b));
      out.neighbors[b].push_back(static_cast<int>(a));
    };
    if (boxes_) {
      // Closed boxes meet iff their intervals meet on every axis.
      std::vector<Box> box(n);
      for (std::size_t a = 0; a < n; ++a) as_box(cells[a], box[a]);
      for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
          bool meet = true;
          for (int c = 0; c < 3 && meet; ++c) {
            const Interval& x = box[a][c];
            const Interval& y = box[b][c];
            if (x.lo != nullptr && y.hi != nullptr && *x.lo > *y.hi) meet = false;
            if (y.lo != nullptr && x.hi != nullptr && *y.lo > *x.hi) meet = false;
          }
          if (meet) edge(a, b);
        }
      }
    } else {
      std::vector<QVector> witness;
      for (const Region& r : cells) {
        std::optional<QVector> w = point_in(r);
        if (!w) throw InternalError("floorgraph_3d: an empty cell");
        witness.push_back(std::move(*w));
      }
      for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
          bool meet = contains_point(cells[b], witness[a]) || contains_point(cells[a], witness[b]);
          if (!meet) {
            Region both = cells[a];
            both.ge.insert(both.ge.end(), cells[b].ge.begin(), cells[b].ge.end());
            both.eq.insert(both.eq.end(), cells[b].eq.begin(), cells[b].eq.end());
            meet = point_in(both).has_value();
          }
          if (meet) edge(a, b);
        }
      }
    }
    for (const Region& r : cells) {
      FloorCell3 cell;
      for (const HRow& h : r.ge) {
        const QPoint3& m = normals_[h.nid];
        if (h.sign > 0) {
          cell.ge.push_back({m, h.v});
        } else {
          cell.ge.push_back({{-m.x, -m.y, -m.z}, -h.v});
        }
      }
      for (const HRow& h : r.eq) cell.eq.push_back({normals_[h.nid], h.v});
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

  // The axis of a unit normal e_a, or -1.
  static int axis_of(const QPoint3& n) {
    const Q* c[3] = {&n.x, &n.y, &n.z};
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      if (sgn(*c[a]) == 0) continue;
      if (axis >= 0 || *c[a] != 1) return -1;
      axis = a;
    }
    return axis;
  }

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
    axis_.push_back(axis_of(n));
    return {static_cast<int>(normals_.size()) - 1, sign};
  }

  const std::pair<Q, Q>& support(int p, int nid) const {
    return support_[static_cast<std::size_t>(p) * normals_.size() + nid];
  }

  // The region as three closed intervals, when every row is axis-parallel; the ge row skip_ge
  // and the eq row skip_eq (indices, -1 for none) left out.
  bool as_box(const Region& r, Box& box, int skip_ge = -1, int skip_eq = -1) const {
    for (std::size_t k = 0; k < r.ge.size(); ++k) {
      const HRow& h = r.ge[k];
      const int a = axis_[h.nid];
      if (a < 0) return false;
      if (static_cast<int>(k) == skip_ge) continue;
      if (h.sign > 0) {
        box[a].at_least(h.v);
      } else {
        box[a].at_most(h.v);
      }
    }
    for (std::size_t k = 0; k < r.eq.size(); ++k) {
      const HRow& h = r.eq[k];
      const int a = axis_[h.nid];
      if (a < 0) return false;
      if (static_cast<int>(k) == skip_eq) continue;
      box[a].at_least(h.v);
      box[a].at_most(h.v);
    }
    return true;
  }

  bool free_box(const Box& box) const {
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      if (box_meets(box, static_cast<int>(p))) return false;
    }
    return true;
  }

  // Whether the open box of piece p meets the closed box b (box pairs only).
  bool box_meets(const Box& b, int p) const {
    for (int a = 0; a < 3; ++a) {
      const auto& [lo, hi] = support(p, axis_nid_[a]);
      if (b[a].lo != nullptr && !(*b[a].lo < hi)) return false;
      if (b[a].hi != nullptr && !(lo < *b[a].hi)) return false;
    }
    return true;
  }

  // A region row that the whole piece lies (weakly) outside of: then the piece's interior
  // misses the region (the interior lies strictly inside the piece's extent along any normal).
  bool far(const Region& r, int p) const {
    for (const HRow& h : r.ge) {
      const auto& [lo, hi] = support(p, h.nid);
      if (h.sign > 0 ? hi <= h.v : lo >= h.v) return true;
    }
    for (const HRow& h : r.eq) {
      const auto& [lo, hi] = support(p, h.nid);
      if (hi <= h.v || lo >= h.v) return true;
    }
    return false;
  }

  // r's rows into an LP: over x (offset_var < 0; 3 variables), or homogenised over (y, sigma)
  // with sigma the variable offset_var: N . y - v sigma >= 0 (<= 0, = 0).
  void add_rows(const Region& r, int offset_var, LinearProgram& lp) const {
    auto emit = [&](const HRow& h, LpSense sense) {
      const QPoint3& n = normals_[h.nid];
      std::vector<std::pair<int, Q>> e{{0, n.x}, {1, n.y}, {2, n.z}};
      if (offset_var < 0) {
        lp.add_row_q(e, sense, h.v);
      } else {
        e.emplace_back(offset_var, -h.v);
        lp.add_row_q(e, sense, Q(0));
      }
    };
    for (const HRow& h : r.ge) emit(h, h.sign > 0 ? LpSense::kGreaterEqual : LpSense::kLessEqual);
    for (const HRow& h : r.eq) emit(h, LpSense::kEqual);
  }

  std::optional<QVector> point_in(const Region& r) const {
    Box box;
    if (as_box(r, box)) {
      QVector x(3);
      for (int a = 0; a < 3; ++a) {
        if (box[a].empty()) return std::nullopt;
        x[a] = box[a].lo != nullptr ? *box[a].lo : (box[a].hi != nullptr ? *box[a].hi : Q(0));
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

  // Whether the non-empty region r has a point strictly on the open side of every facet given.
  // Homogenised: (y, sigma) with r's rows times sigma, the strict rows as N . y - v sigma <= -1
  // (or >= 1) and sigma >= 0. sigma > 0 gives the point y / sigma; sigma = 0 a recession
  // direction of r along which every strict row gains without bound, so that far enough out from
  // any point of r they all hold; and a strict point x with slack delta gives (x / delta,
  // 1 / delta).
  bool strictly_meets(const Region& r, const std::vector<Facet>& strict) const {
    Box box;
    if (as_box(r, box) && std::all_of(strict.begin(), strict.end(),
                                      [&](const Facet& f) { return axis_[f.nid] >= 0; })) {
      Box open;
      for (const Facet& f : strict) {
        if (f.below) {
          open[axis_[f.nid]].at_most(f.v);
        } else {
          open[axis_[f.nid]].at_least(f.v);
        }
      }
      for (int a = 0; a < 3; ++a) {
        const Interval& c = box[a];
        const Interval& o = open[a];
        if (c.empty()) return false;
        if (o.lo != nullptr && o.hi != nullptr && *o.lo >= *o.hi) return false;
        if (c.lo != nullptr && o.hi != nullptr && *c.lo >= *o.hi) return false;
        if (o.lo != nullptr && c.hi != nullptr && *o.lo >= *c.hi) return false;
      }
      return true;
    }
    LinearProgram lp(4);
    add_rows(r, 3, lp);
    for (const Facet& f : strict) {
      const QPoint3& n = normals_[f.nid];
      const std::vector<std::pair<int, Q>> e{{0, n.x}, {1, n.y}, {2, n.z}, {3, -f.v}};
      if (f.below) {
        lp.add_row_q(e, LpSense::kLessEqual, Q(-1));
      } else {
        lp.add_row_q(e, LpSense::kGreaterEqual, Q(1));
      }
    }
    lp.add_row_q(std::vector<std::pair<int, Q>>{{3, Q(1)}}, LpSense::kGreaterEqual, Q(0));
    return decide_feasible(lp, solves_);
  }

  // The pieces of `candidates` whose interior meets the non-empty region r.
  std::vector<int> blockers_of(const Region& r, const std::vector<int>& candidates) const {
    std::vector<int> out;
    Box box;
    if (boxes_ && as_box(r, box)) {
      for (int p : candidates) {
        if (box_meets(box, p)) out.push_back(p);
      }
      return out;
    }
    for (int p : candidates) {
      if (!far(r, p) && strictly_meets(r, facets_[p])) out.push_back(p);
    }
    return out;
  }

  bool free(const Region& r) const {
    Box box;
    if (boxes_ && as_box(r, box)) return free_box(box);
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      if (!far(r, static_cast<int>(p)) && strictly_meets(r, facets_[p])) return false;
    }
    return true;
  }

  // Whether the plane N[nid] . x = v has points of r strictly on both sides.
  bool cuts(const Region& r, int nid, const Q& v) const {
    for (const HRow& h : r.eq) {
      if (h.nid == nid) return false;
    }
    for (const HRow& h : r.ge) {
      if (h.nid != nid) continue;
      if (h.sign > 0 ? v <= h.v : v >= h.v) return false;
    }
    Box box;
    if (axis_[nid] >= 0 && as_box(r, box)) {
      const Interval& c = box[axis_[nid]];
      return (c.lo == nullptr || *c.lo < v) && (c.hi == nullptr || v < *c.hi);
    }
    return strictly_meets(r, {{nid, true, v}}) && strictly_meets(r, {{nid, false, v}});
  }

  // The distinct facet planes (nid, v) of the blockers, by the number of blockers straddling
  // them (lo < v < hi along the normal), fewest first, ties in the order of the blockers' facets.
  std::vector<std::pair<int, const Q*>> candidate_planes(const std::vector<int>& blockers) const {
    struct Candidate {
      int count;
      int nid;
      const Q* v;
    };
    std::vector<Candidate> all;
    if (boxes_) {
      // Per axis: straddling(v) = #{lo < v} - #{hi <= v} (every piece with hi <= v has lo < v),
      // by binary search in the sorted ends.
      for (int a = 0; a < 3; ++a) {
        const int nid = axis_nid_[a];
        std::vector<const Q*> lo, hi;
        for (int b : blockers) {
          const auto& [l, h] = support(b, nid);
          lo.push_back(&l);
          hi.push_back(&h);
        }
        auto less = [](const Q* x, const Q* y) { return *x < *y; };
        std::vector<const Q*> ends = lo;
        ends.insert(ends.end(), hi.begin(), hi.end());
        std::sort(lo.begin(), lo.end(), less);
        std::sort(hi.begin(), hi.end(), less);
        std::sort(ends.begin(), ends.end(), less);
        ends.erase(
            std::unique(ends.begin(), ends.end(), [](const Q* x, const Q* y) { return *x == *y; }),
            ends.end());
        for (const Q* v : ends) {
          const auto below = std::lower_bound(lo.begin(), lo.end(), v, less) - lo.begin();
          const auto done = std::upper_bound(hi.begin(), hi.end(), v, less) - hi.begin();
          all.push_back({static_cast<int>(below - done), nid, v});
        }
      }
    } else {
      std::map<std::pair<int, Q>, int> seen;
      for (int b : blockers) {
        for (const Facet& f : facets_[b]) {
          if (!seen.emplace(std::make_pair(f.nid, f.v), 0).second) continue;
          int count = 0;
          for (int q : blockers) {
            const auto& [lo, hi] = support(q, f.nid);
            count += lo < f.v && f.v < hi;
          }
          all.push_back({count, f.nid, &f.v});
        }
      }
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const Candidate& x, const Candidate& y) { return x.count < y.count; });
    std::vector<std::pair<int, const Q*>> out;
    out.reserve(all.size());
    for (const Candidate& c : all) out.emplace_back(c.nid, c.v);
    return out;
  }

  void split(const Region& r, const std::vector<int>& blockers) {
    tick();
    if (blockers.empty()) {
      leaves_.push_back(r);
      return;
    }
    // Candidate planes: the blockers' facet planes, fewest blockers straddling first.
    for (const auto& [nid, v] : candidate_planes(blockers)) {
      if (!cuts(r, nid, *v)) continue;
      Region above = r, below = r;
      tighten(above, {nid, 1, *v});
      tighten(below, {nid, -1, *v});
      split(above, blockers_of(above, blockers));
      split(below, blockers_of(below, blockers));
      return;
    }
    // No facet plane of a blocker cuts r: r lies in every blocker, its free points on their
    // boundaries. Their turn comes once the full-dimensional cells are known (faces()).
    if (!full_) {
      deferred_.push_back({r, blockers});
      return;
    }
    faces(r, blockers);
  }

  // Adds the row to r, keeping one row per normal and side (the tighter): the partition's
  // regions would otherwise collect every cut on their way down.
  static void tighten(Region& r, HRow row) {
    for (HRow& h : r.ge) {
      if (h.nid != row.nid || h.sign != row.sign) continue;
      if (row.sign > 0 ? row.v > h.v : row.v < h.v) h.v = std::move(row.v);
      return;
    }
    r.ge.push_back(std::move(row));
  }

  // r lies in every blocker: its free points lie in r's intersections with the facet planes of
  // the first blocker; those not covered by a full-dimensional cell already are split on.
  void faces(const Region& r, const std::vector<int>& blockers) {
    const int b = blockers.front();
    std::vector<int> rest;
    for (int q : blockers) {
      if (q != b) rest.push_back(q);
    }
    for (const Facet& f : facets_[b]) {
      Region face = r;
      face.eq.push_back({f.nid, 1, f.v});
      const std::optional<QVector> w = point_in(face);
      if (!w) continue;
      if (covered(face, *w)) continue;
      // The equation implies the region's rows along the same normal (the face is not empty).
      std::erase_if(face.ge, [&](const HRow& h) { return h.nid == f.nid; });
      split(face, blockers_of(face, rest));
    }
  }

  // Whether region r (a point w of it) lies in one of the full-dimensional cells.
  bool covered(const Region& r, const QVector& w) const {
    for (const Region& c : *full_) {
      if (inside(r, w, c)) return true;
    }
    return false;
  }

  void grow(Region& r) const {
    tick();
    if (boxes_) {
      grow_box(r);
      return;
    }
    // Equations first: each may open to one side.
    for (std::size_t k = 0; k < r.eq.size();) {
      const HRow h = r.eq[k];
      bool opened = false;
      for (int side : {1, -1}) {
        Region t = r;
        t.eq.erase(t.eq.begin() + static_cast<std::ptrdiff_t>(k));
        t.ge.push_back({h.nid, side, h.v});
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

  // grow on intervals, without copying the region for each attempt.
  void grow_box(Region& r) const {
    for (std::size_t k = 0; k < r.eq.size();) {
      const int a = axis_[r.eq[k].nid];
      bool opened = false;
      for (int side : {1, -1}) {
        Box box;
        as_box(r, box, -1, static_cast<int>(k));
        if (side > 0) {
          box[a].at_least(r.eq[k].v);
        } else {
          box[a].at_most(r.eq[k].v);
        }
        if (free_box(box)) {
          HRow opened_row{r.eq[k].nid, side, r.eq[k].v};
          r.eq.erase(r.eq.begin() + static_cast<std::ptrdiff_t>(k));
          r.ge.push_back(std::move(opened_row));
          opened = true;
          break;
        }
      }
      if (!opened) ++k;
    }
    for (std::size_t k = r.ge.size(); k-- > 0;) {
      Box box;
      as_box(r, box, static_cast<int>(k));
      if (free_box(box)) r.ge.erase(r.ge.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }

  bool contains_point(const Region& r, const QVector& x) const {
    const QPoint3 p{x[0], x[1], x[2]};
    for (const HRow& h : r.ge) {
      const Q t = dot3(normals_[h.nid], p);
      if (h.sign > 0 ? t < h.v : t > h.v) return false;
    }
    for (const HRow& h : r.eq) {
      if (dot3(normals_[h.nid], p) != h.v) return false;
    }
    return true;
  }

  // Whether region a lies in region b (a non-empty; witness: a point of a).
  bool inside(const Region& a, const QVector& witness, const Region& b) const {
    Box ba, bb;
    if (as_box(a, ba) && as_box(b, bb)) {
      for (int c = 0; c < 3; ++c) {
        if (bb[c].lo != nullptr && (ba[c].lo == nullptr || *ba[c].lo < *bb[c].lo)) return false;
        if (bb[c].hi != nullptr && (ba[c].hi == nullptr || *ba[c].hi > *bb[c].hi)) return false;
      }
      return true;
    }
    if (!contains_point(b, witness)) return false;
    for (const HRow& h : b.ge) {
      // A point of a on the wrong side of the row.
      if (strictly_meets(a, {{h.nid, h.sign > 0, h.v}})) return false;
    }
    for (const HRow& h : b.eq) {
      if (strictly_meets(a, {{h.nid, true, h.v}})) return false;
      if (strictly_meets(a, {{h.nid, false, h.v}})) return false;
    }
    return true;
  }

  std::vector<Region> prune(std::vector<Region> cells) const {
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
    std::vector<char> alive(cells.size(), 1);
    if (boxes_) {
      // Boxes: containment interval by interval.
      std::vector<Box> box(cells.size());
      for (std::size_t a = 0; a < cells.size(); ++a) as_box(cells[a], box[a]);
      auto within = [](const Box& x, const Box& y) {
        for (int c = 0; c < 3; ++c) {
          if (y[c].lo != nullptr && (x[c].lo == nullptr || *x[c].lo < *y[c].lo)) return false;
          if (y[c].hi != nullptr && (x[c].hi == nullptr || *x[c].hi > *y[c].hi)) return false;
        }
        return true;
      };
      for (std::size_t a = 0; a < cells.size(); ++a) {
        for (std::size_t b = 0; b < cells.size(); ++b) {
          if (b != a && alive[b] && within(box[a], box[b])) {
            alive[a] = 0;
            break;
          }
        }
      }
    } else {
      std::vector<QVector> witness;
      for (const Region& r : cells) {
        tick();
        witness.push_back(*point_in(r));
      }
      for (std::size_t a = 0; a < cells.size(); ++a) {
        tick();
        for (std::size_t b = 0; b < cells.size(); ++b) {
          if (b == a || !alive[b]) continue;
          if (inside(cells[a], witness[a], cells[b])) {
            alive[a] = 0;
            break;
          }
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
    Box box;
    if (as_box(r, box)) {
      return std::all_of(box.begin(), box.end(),
                         [](const Interval& c) { return c.lo != nullptr && c.hi != nullptr; });
    }
    Region cone = r;
    for (HRow& h : cone.ge) h.v = 0;
    for (HRow& h : cone.eq) h.v = 0;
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

  void tick() const {
    if (options_.tick) options_.tick();
  }

  Floorgraph3Options options_;
  std::vector<const ObstaclePiece3*> pieces_;
  std::vector<QPoint3> normals_;
  std::vector<int> axis_;                    // per normal: its axis when it is e_a, else -1
  std::array<int, 3> axis_nid_{-1, -1, -1};  // the normal of each axis (box pairs)
  bool boxes_ = false;                       // every piece a box (every normal an axis)
  std::vector<std::vector<Facet>> facets_;   // per piece
  std::vector<std::pair<Q, Q>> support_;     // [piece * normals + nid]: min, max of N . vertices
  std::vector<Region> leaves_;
  struct Deferred {
    Region region;
    std::vector<int> blockers;
  };
  std::vector<Deferred> deferred_;             // regions inside every blocker, for faces()
  const std::vector<Region>* full_ = nullptr;  // the full-dimensional cells, while faces() runs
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
