// Floorgraphs of 2D pairs (3.3.1) in exact rational arithmetic.
//
// The free set F of a pair is the complement of the union of the open, relaxed obstacle pieces
// of PairSpace2 (a closed set). It is covered by closed convex cells in four steps:
// 1. Vertical slab decomposition. The events are the x-coordinates of the relaxed pieces'
//    vertices and of the crossings of edges of different pieces, except those strictly inside
//    a piece: then no vertex or crossing of the boundary of the union lies inside an open slab,
//    so the edges bounding the free set there stay the same across the slab, and the free set
//    is a union of trapezoids between edge lines, found at the slab's middle x. A free
//    interval of zero length there is a segment cell on a line shared by two pieces (a slot of
//    exactly the moving part's width). On an event line x = e the free set is the complement
//    of the open intervals of the pieces whose x-range contains e strictly; the parts of it
//    not covered by the closures of the adjacent slab cells become vertical segment, ray or
//    point cells (vertical zero-clearance slots, isolated contact points).
// 2. Hertel-Mehlhorn merging. Cells of consecutive slabs sharing exactly the same wall are
//    merged when the union stays convex (the lower chain turns left, the upper chain right).
// 3. Growing. Each cell drops the rows (vertical walls first) whose removal keeps it inside F:
//    cells become bounded by obstacle edge lines only where possible (e.g. the cell above an
//    edge of a lone convex piece becomes the half-plane outside that edge).
// 4. Pruning. A cell covered by the union of the others is dropped (exact recursive subtraction,
//    under a work budget: when the budget runs out the cell is kept, which is always safe).
// 5. Shrinking. Grown cells overlap (3.3.1 allows a covering), which multiplies neighbours: a
//    cell gives up its part beyond a row of an overlapping cell when the others cover that
//    part, so that cells meet mostly along obstacle edge lines extended as rays (Fig. 3.6).
// For a contact tolerance, dilate_floorgraph_2d dilates the cells of the floorgraph at
// tolerance 0 by a diamond of radius tol (the penetration-depth model; see the header).
// Adjacency is an exact separating-axis test. Every decision is the sign of a rational
// expression; no floating point is involved.
#include "cspace/floorgraph_2d.hpp"

#include <algorithm>
#include <numeric>
#include <optional>
#include <utility>

#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

using Row = FloorCell2::Row;

QPoint2 operator-(const QPoint2& a, const QPoint2& b) { return {a.x - b.x, a.y - b.y}; }
QPoint2 operator+(const QPoint2& a, const QPoint2& b) { return {a.x + b.x, a.y + b.y}; }
QPoint2 scaled(const QPoint2& a, const Q& s) { return {a.x * s, a.y * s}; }
bool operator==(const QPoint2& a, const QPoint2& b) { return a.x == b.x && a.y == b.y; }
Q dot2(const QPoint2& a, const QPoint2& b) { return a.x * b.x + a.y * b.y; }
Q cross2(const QPoint2& a, const QPoint2& b) { return a.x * b.y - a.y * b.x; }
Q orient(const QPoint2& o, const QPoint2& a, const QPoint2& b) { return cross2(a - o, b - o); }
QPoint2 perp(const QPoint2& a) { return {-a.y, a.x}; }
bool is_zero(const QPoint2& a) { return sgn(a.x) == 0 && sgn(a.y) == 0; }

// Signed slack of a row at x: n.x - c (>= 0 inside a ge row).
Q slack(const Row& r, const QPoint2& x) { return dot2(r.n, x) - r.c; }

// Two rows describing the same line (any positive or negative scaling).
bool same_line(const Row& a, const Row& b) {
  return sgn(cross2(a.n, b.n)) == 0 && a.n.x * b.c == b.n.x * a.c && a.n.y * b.c == b.n.y * a.c;
}
// The same closed half-plane (positive scaling only).
bool same_row(const Row& a, const Row& b) { return same_line(a, b) && sgn(dot2(a.n, b.n)) > 0; }

// The y of the line of row r at x (r.n.y != 0).
Q y_at(const Row& r, const Q& x) { return (r.c - r.n.x * x) / r.n.y; }
Q slope(const Row& r) { return -r.n.x / r.n.y; }

// ---------------------------------------------------------------------------------------------
// Generators of a 2D polyhedron {n.x >= c (ge), n.x = c (eq)}: the set is conv(pts) + cone(rays)
// (lines appear as two opposite rays). pts contain at least one point of every facet, so a ge
// row tight at none of them defines no facet and is redundant.

struct Gens {
  bool empty = false;
  std::vector<QPoint2> pts, rays;
  int dim = 0;
};

void add_point(std::vector<QPoint2>& v, QPoint2 p) {
  for (const QPoint2& q : v)
    if (q == p) return;
  v.push_back(std::move(p));
}

void add_ray(std::vector<QPoint2>& v, QPoint2 r) {
  for (const QPoint2& q : v)
    if (sgn(cross2(q, r)) == 0 && sgn(dot2(q, r)) > 0) return;
  v.push_back(std::move(r));
}

int dimension(const Gens& g) {
  std::vector<QPoint2> vs;
  for (std::size_t k = 1; k < g.pts.size(); ++k) vs.push_back(g.pts[k] - g.pts[0]);
  for (const QPoint2& r : g.rays) vs.push_back(r);
  const QPoint2* first = nullptr;
  for (const QPoint2& v : vs) {
    if (is_zero(v)) continue;
    if (!first) {
      first = &v;
    } else if (sgn(cross2(*first, v)) != 0) {
      return 2;
    }
  }
  return first ? 1 : 0;
}

bool satisfies(const std::vector<Row>& ge, const std::vector<Row>& eq, const QPoint2& x) {
  for (const Row& r : ge)
    if (sgn(slack(r, x)) < 0) return false;
  for (const Row& r : eq)
    if (sgn(slack(r, x)) != 0) return false;
  return true;
}

// One-dimensional bounds lo <= t <= hi, each possibly absent (infinite).
struct Bounds1 {
  std::optional<Q> lo, hi;
  void at_least(const Q& v) {
    if (!lo || v > *lo) lo = v;
  }
  void at_most(const Q& v) {
    if (!hi || v < *hi) hi = v;
  }
  bool empty() const { return lo && hi && *lo > *hi; }
};

Gens generators(std::vector<Row> ge, std::vector<Row> eq) {
  Gens g;
  // Rows with a zero normal are constants: true (dropped) or false (empty set).
  std::vector<Row> ge2, eq2;
  for (Row& r : ge) {
    if (!is_zero(r.n)) {
      ge2.push_back(std::move(r));
    } else if (sgn(r.c) > 0) {
      g.empty = true;
      return g;
    }
  }
  for (Row& r : eq) {
    if (!is_zero(r.n)) {
      eq2.push_back(std::move(r));
    } else if (sgn(r.c) != 0) {
      g.empty = true;
      return g;
    }
  }
  ge = std::move(ge2);
  eq = std::move(eq2);

  if (!eq.empty()) {
    const QPoint2& n0 = eq[0].n;
    const QPoint2 p0 = scaled(n0, eq[0].c / dot2(n0, n0));
    for (std::size_t k = 1; k < eq.size(); ++k) {
      const Q det = cross2(n0, eq[k].n);
      if (sgn(det) != 0) {  // two independent equations: a single point
        const QPoint2 x{(eq[0].c * eq[k].n.y - n0.y * eq[k].c) / det,
                        (n0.x * eq[k].c - eq[k].n.x * eq[0].c) / det};
        if (!satisfies(ge, eq, x)) {
          g.empty = true;
          return g;
        }
        g.pts.push_back(x);
        g.dim = 0;
        return g;
      }
      if (sgn(slack(eq[k], p0)) != 0) {  // parallel and distinct
        g.empty = true;
        return g;
      }
    }
    // The line p0 + t d; every ge row bounds t from one side (or holds for all or no t).
    const QPoint2 d = perp(n0);
    Bounds1 t;
    for (const Row& r : ge) {
      const Q s = dot2(r.n, d), rhs = -slack(r, p0);
      const int sg = sgn(s);
      if (sg == 0) {
        if (sgn(rhs) > 0) {
          g.empty = true;
          return g;
        }
      } else if (sg > 0) {
        t.at_least(rhs / s);
      } else {
        t.at_most(rhs / s);
      }
    }
    if (t.empty()) {
      g.empty = true;
      return g;
    }
    if (t.lo) add_point(g.pts, p0 + scaled(d, *t.lo));
    if (t.hi) add_point(g.pts, p0 + scaled(d, *t.hi));
    if (!t.lo && !t.hi) g.pts.push_back(p0);
    if (!t.lo) g.rays.push_back({-d.x, -d.y});
    if (!t.hi) g.rays.push_back(d);
    g.dim = dimension(g);
    return g;
  }

  if (ge.empty()) {  // the whole plane
    g.pts.push_back({0, 0});
    g.rays = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    g.dim = 2;
    return g;
  }

  const QPoint2& n0 = ge[0].n;
  bool parallel = true;
  for (const Row& r : ge) parallel = parallel && sgn(cross2(n0, r.n)) == 0;
  if (parallel) {
    // A strip or half-plane: bounds on s = n0.x, the lines s = const with direction perp(n0).
    Bounds1 s;
    const Q nn = dot2(n0, n0);
    for (const Row& r : ge) {
      const Q lambda = sgn(n0.x) != 0 ? r.n.x / n0.x : r.n.y / n0.y;  // r.n = lambda n0
      if (sgn(lambda) > 0) {
        s.at_least(r.c / lambda);
      } else {
        s.at_most(r.c / lambda);
      }
    }
    if (s.empty()) {
      g.empty = true;
      return g;
    }
    if (s.lo) add_point(g.pts, scaled(n0, *s.lo / nn));
    if (s.hi) add_point(g.pts, scaled(n0, *s.hi / nn));
    const QPoint2 d = perp(n0);
    g.rays = {d, {-d.x, -d.y}};
    if (!s.hi) g.rays.push_back(n0);
    if (!s.lo) g.rays.push_back({-n0.x, -n0.y});
    g.dim = dimension(g);
    return g;
  }

  // Pointed (two independent normals): a non-empty set has a vertex, the intersection of two
  // independent tight rows; the recession cone {u : n.u >= 0} is spanned by the directions of
  // the rows' lines that it contains (a proper non-zero 2D cone has its boundary rays on them).
  const std::size_t m = ge.size();
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      const Q det = cross2(ge[i].n, ge[j].n);
      if (sgn(det) == 0) continue;
      const QPoint2 x{(ge[i].c * ge[j].n.y - ge[i].n.y * ge[j].c) / det,
                      (ge[i].n.x * ge[j].c - ge[j].n.x * ge[i].c) / det};
      if (satisfies(ge, eq, x)) add_point(g.pts, x);
    }
  }
  if (g.pts.empty()) {
    g.empty = true;
    return g;
  }
  for (const Row& r : ge) {
    const QPoint2 d = perp(r.n);
    for (const QPoint2& u : {d, QPoint2{-d.x, -d.y}}) {
      bool ok = true;
      for (const Row& q : ge) ok = ok && sgn(dot2(q.n, u)) >= 0;
      if (ok) add_ray(g.rays, u);
    }
  }
  g.dim = dimension(g);
  return g;
}

// Drops ge rows tight at no generator point (redundant, see Gens) and duplicate equations.
void simplify(std::vector<Row>& ge, std::vector<Row>& eq, const Gens& g,
              std::vector<bool>* flags = nullptr) {
  std::vector<Row> kept;
  std::vector<bool> kept_flags;
  for (std::size_t k = 0; k < ge.size(); ++k) {
    bool tight = false;
    for (const QPoint2& p : g.pts) tight = tight || sgn(slack(ge[k], p)) == 0;
    for (const Row& r : kept) tight = tight && !same_row(r, ge[k]);
    if (!tight) continue;
    kept.push_back(std::move(ge[k]));
    if (flags) kept_flags.push_back((*flags)[k]);
  }
  ge = std::move(kept);
  if (flags) *flags = std::move(kept_flags);
  if (eq.size() > 1) {
    // Keep the first equation and one independent of it (a point), if any.
    std::vector<Row> e{eq[0]};
    for (std::size_t k = 1; k < eq.size(); ++k) {
      if (sgn(cross2(eq[0].n, eq[k].n)) != 0) {
        e.push_back(eq[k]);
        break;
      }
    }
    eq = std::move(e);
  }
}

// The range of m.x over a polyhedron (absent ends are infinite).
struct Span {
  std::optional<Q> min, max;
};

Span project(const Gens& g, const QPoint2& m) {
  Span s;
  bool down = false, up = false;
  for (const QPoint2& r : g.rays) {
    const int sg = sgn(dot2(m, r));
    down = down || sg < 0;
    up = up || sg > 0;
  }
  for (const QPoint2& p : g.pts) {
    Q v = dot2(m, p);
    if (!down && (!s.min || v < *s.min)) s.min = v;
    if (!up && (!s.max || v > *s.max)) s.max = std::move(v);
  }
  return s;
}

// The candidate separating axes of a polyhedron: its row normals and the directions of its
// equations (facet normals of a Minkowski difference come from the summands' normal fans; the
// directions of a lower-dimensional cell are needed where its fan has a half-plane cone).
void add_axes(std::vector<QPoint2>& axes, const std::vector<Row>& ge, const std::vector<Row>& eq) {
  for (const Row& r : ge) axes.push_back(r.n);
  for (const Row& r : eq) {
    axes.push_back(r.n);
    axes.push_back(perp(r.n));
  }
}

// A closed convex cell with its generators.
struct Region {
  std::vector<Row> ge, eq;
  Gens g;
};

Region make_region(std::vector<Row> ge, std::vector<Row> eq) {
  Region r{std::move(ge), std::move(eq), {}};
  r.g = generators(r.ge, r.eq);
  return r;
}

// Whether two closed cells intersect: the separating-axis test, exact because 0 lies outside
// the closed polyhedron A - B iff one of its facet inequalities fails at 0, and those facet
// normals are among the axes of A and B (both signs are tried).
bool intersects(const Region& a, const Region& b) {
  if (a.g.empty || b.g.empty) return false;
  std::vector<QPoint2> axes;
  add_axes(axes, a.ge, a.eq);
  add_axes(axes, b.ge, b.eq);
  for (const QPoint2& m : axes) {
    const Span sa = project(a.g, m), sb = project(b.g, m);
    if (sa.max && sb.min && *sa.max < *sb.min) return false;
    if (sb.max && sa.min && *sb.max < *sa.min) return false;
  }
  return true;
}

// Whether cell a lies inside cell b.
bool contained(const Region& a, const Region& b) {
  for (const Row& r : b.ge) {
    const Span s = project(a.g, r.n);
    if (!s.min || *s.min < r.c) return false;
  }
  for (const Row& r : b.eq) {
    const Span s = project(a.g, r.n);
    if (!s.min || !s.max || *s.min != r.c || *s.max != r.c) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Relaxed obstacle pieces.

struct Piece {
  std::vector<QPoint2> v;  // counterclockwise, strictly convex, positive area
  std::vector<Row> out;    // out[k]: the closed outside a.x >= c' of edge k (v[k] to v[k+1])
  Q x0, x1, y0, y1;        // bounding box
};

// Sutherland-Hodgman: the part of a convex polygon (possibly degenerate) with n.x >= c.
std::vector<QPoint2> clip(const std::vector<QPoint2>& poly, const Row& keep) {
  std::vector<QPoint2> out;
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    const QPoint2& p = poly[k];
    const QPoint2& q = poly[(k + 1) % n];
    const Q sp = slack(keep, p), sq = slack(keep, q);
    if (sgn(sp) >= 0) out.push_back(p);
    if ((sgn(sp) < 0 && sgn(sq) > 0) || (sgn(sp) > 0 && sgn(sq) < 0))
      out.push_back(p + scaled(q - p, sp / (sp - sq)));
  }
  return out;
}

// Removes repeated and straight vertices (a flat polygon shrinks below 3 vertices).
void clean(std::vector<QPoint2>& p) {
  for (bool changed = true; changed && p.size() >= 2;) {
    changed = false;
    const std::size_t n = p.size();
    for (std::size_t k = 0; k < n; ++k) {
      const QPoint2& a = p[(k + n - 1) % n];
      const QPoint2& c = p[(k + 1) % n];
      if (p[k] == c || (n >= 3 && sgn(orient(a, p[k], c)) == 0)) {
        p.erase(p.begin() + static_cast<std::ptrdiff_t>(k));
        changed = true;
        break;
      }
    }
  }
}

Q area2(const std::vector<QPoint2>& v) {
  Q s = 0;
  for (std::size_t k = 0; k < v.size(); ++k) s += cross2(v[k], v[(k + 1) % v.size()]);
  return s;
}

std::vector<Piece> relaxed_pieces(const PairSpace2& pair) {
  std::vector<Piece> pieces;
  for (const ObstaclePiece2& op : pair.obstacle) {
    const std::size_t n = op.normals.size();
    std::vector<Row> rows(n);
    for (std::size_t k = 0; k < n; ++k)
      rows[k] = {op.normals[k], relaxed_offset(op, static_cast<int>(k), pair.tolerance)};
    // The relaxed piece is the intersection of the relaxed half-planes, inside the piece.
    std::vector<QPoint2> poly = op.vertices;
    if (pair.tolerance > 0.0) {
      for (const Row& r : rows) poly = clip(poly, Row{{-r.n.x, -r.n.y}, -r.c});
    }
    clean(poly);
    // Empty interior (relaxed away, or flat): the open piece forbids nothing.
    if (poly.size() < 3 || sgn(area2(poly)) <= 0) continue;
    Piece p;
    const std::size_t m = poly.size();
    for (std::size_t k = 0; k < m; ++k) {
      const QPoint2& a = poly[k];
      const QPoint2& b = poly[(k + 1) % m];
      const Row* line = nullptr;
      for (const Row& r : rows) {
        if (sgn(slack(r, a)) == 0 && sgn(slack(r, b)) == 0) {
          line = &r;
          break;
        }
      }
      if (!line) throw InternalError("floorgraph_2d: relaxed edge on no constraint line");
      p.out.push_back(*line);
    }
    p.x0 = p.x1 = poly[0].x;
    p.y0 = p.y1 = poly[0].y;
    for (const QPoint2& q : poly) {
      p.x0 = std::min(p.x0, q.x), p.x1 = std::max(p.x1, q.x);
      p.y0 = std::min(p.y0, q.y), p.y1 = std::max(p.y1, q.y);
    }
    p.v = std::move(poly);
    pieces.push_back(std::move(p));
  }
  return pieces;
}

// Whether the closed cell misses every open piece: for each piece some axis weakly separates
// (0 is outside the interior of C - P iff a facet inequality of C - P fails strictly at 0 or
// holds with equality there; the facet normals are C's axes and P's edge normals).
bool is_free(const Region& c, const std::vector<Piece>& pieces) {
  std::vector<QPoint2> axes;
  add_axes(axes, c.ge, c.eq);
  const Span sx = project(c.g, {1, 0}), sy = project(c.g, {0, 1});
  for (const Piece& p : pieces) {
    if ((sx.max && *sx.max <= p.x0) || (sx.min && *sx.min >= p.x1) || (sy.max && *sy.max <= p.y0) ||
        (sy.min && *sy.min >= p.y1))
      continue;
    bool separated = false;
    auto try_axis = [&](const QPoint2& m) {
      const Span s = project(c.g, m);
      Q lo = dot2(m, p.v[0]), hi = lo;
      for (const QPoint2& v : p.v) {
        Q d = dot2(m, v);
        if (d < lo) lo = d;
        if (d > hi) hi = std::move(d);
      }
      return (s.max && *s.max <= lo) || (s.min && *s.min >= hi);
    };
    for (const QPoint2& m : axes) {
      if (try_axis(m)) {
        separated = true;
        break;
      }
    }
    for (std::size_t k = 0; k < p.out.size() && !separated; ++k) separated = try_axis(p.out[k].n);
    if (!separated) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Slab decomposition.

// A free interval of a slab: bounded below by the outside row of the upper edge of a piece
// (lo, y >= its line) and above by the outside row of the lower edge of a piece (hi); a
// point interval (lo and hi on one line) is a segment cell.
struct FreeInterval {
  std::optional<Row> lo, hi;
  bool point = false;
};

// The vertical range at x = e of the closure of a slab cell: the wall shared with a neighbour.
struct Wall {
  std::optional<Q> lo, hi;
};

bool same_wall(const Wall& a, const Wall& b) {
  return a.lo.has_value() == b.lo.has_value() && a.hi.has_value() == b.hi.has_value() &&
         (!a.lo || *a.lo == *b.lo) && (!a.hi || *a.hi == *b.hi);
}

Wall wall_at(const FreeInterval& f, const Q& e) {
  Wall w;
  if (f.lo) w.lo = y_at(*f.lo, e);
  if (f.hi) w.hi = y_at(*f.hi, e);
  return w;
}

// An x-monotone convex cell being merged from left to right: walls at left / right (absent:
// infinite), a convex lower chain and a concave upper chain of rows, or one line (segment).
struct Mono {
  std::optional<Q> left, right;
  std::vector<Row> lower, upper;
  bool segment = false;
  Wall right_wall;
};

// Open intervals (lo, hi) of the pieces at one x, with the rows of the bounding edges.
struct OpenSpan {
  Q lo, hi;
  const Row* lo_row;  // the lower edge's outside row (a.y < 0)
  const Row* hi_row;  // the upper edge's outside row (a.y > 0)
};

// The closed complement of a union of open intervals, as free intervals bounded by rows.
std::vector<FreeInterval> complement(std::vector<OpenSpan>& spans) {
  std::sort(spans.begin(), spans.end(),
            [](const OpenSpan& a, const OpenSpan& b) { return a.lo < b.lo; });
  std::vector<FreeInterval> out;
  const OpenSpan* top = nullptr;  // the span reaching highest so far
  for (const OpenSpan& s : spans) {
    if (!top || s.lo >= top->hi) {
      FreeInterval f;
      if (top) f.lo = *top->hi_row;
      f.hi = *s.lo_row;
      f.point = top && s.lo == top->hi;
      out.push_back(std::move(f));
    }
    if (!top || s.hi > top->hi) top = &s;
  }
  FreeInterval last;
  if (top) last.lo = *top->hi_row;
  out.push_back(std::move(last));
  return out;
}

// The free closed intervals of the vertical line x = e, with their ends (absent: infinite).
std::vector<Wall> free_on_line(const std::vector<Piece>& pieces, const std::vector<int>& active,
                               const Q& e) {
  std::vector<std::pair<Q, Q>> spans;
  for (int pi : active) {
    // Only pieces whose x-range contains e strictly: those touching the line forbid none of it.
    const Piece& p = pieces[pi];
    std::optional<Q> lo, hi;
    const std::size_t n = p.v.size();
    for (std::size_t k = 0; k < n; ++k) {
      const QPoint2& a = p.v[k];
      const QPoint2& b = p.v[(k + 1) % n];
      if (a.x == b.x || e < std::min(a.x, b.x) || e > std::max(a.x, b.x)) continue;
      Q y = y_at(p.out[k], e);
      if (!lo || y < *lo) lo = y;
      if (!hi || y > *hi) hi = std::move(y);
    }
    if (!lo || !hi || !(*lo < *hi)) throw InternalError("floorgraph_2d: bad piece cross-section");
    spans.emplace_back(*lo, *hi);
  }
  std::sort(spans.begin(), spans.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Wall> out;
  std::optional<Q> top;
  for (const auto& [lo, hi] : spans) {
    if (!top || lo >= *top) out.push_back(Wall{top, lo});
    if (!top || hi > *top) top = hi;
  }
  out.push_back(Wall{top, std::nullopt});
  return out;
}

// Whether the closed interval w lies in the union of the closed intervals walls (absent ends
// are infinite).
bool covered_by(const Wall& w, std::vector<Wall> walls) {
  std::sort(walls.begin(), walls.end(), [](const Wall& a, const Wall& b) {
    if (!a.lo || !b.lo) return !a.lo && b.lo.has_value();
    return *a.lo < *b.lo;
  });
  bool have = false;       // [w.lo, reach] is covered
  std::optional<Q> reach;  // absent (with have): up to +infinity
  for (const Wall& c : walls) {
    if (!have) {
      const bool from_below = !c.lo || (w.lo && *c.lo <= *w.lo);
      if (!from_below) return false;                // later walls start even higher
      if (w.lo && c.hi && *c.hi < *w.lo) continue;  // ends below w
      have = true;
      reach = c.hi;
    } else {
      if (c.lo && *c.lo > *reach) return false;  // a gap above reach
      if (!c.hi) {
        reach.reset();
      } else if (*c.hi > *reach) {
        reach = c.hi;
      }
    }
    if (!reach) return true;
    if (w.hi && *reach >= *w.hi) return true;
  }
  return false;
}

struct Draft {
  std::vector<Row> ge, eq;
  std::vector<bool> artificial;  // per ge row: a vertical wall of the slab decomposition
};

Row wall_row(const Q& x, bool left) {  // left: x >= x0; right: x <= x1, i.e. -x >= -x1
  return left ? Row{{1, 0}, x} : Row{{-1, 0}, -x};
}

Draft draft_of(const Mono& m) {
  Draft d;
  if (m.segment) {
    d.eq.push_back(m.lower.front());
  } else {
    for (const Row& r : m.lower) d.ge.push_back(r), d.artificial.push_back(false);
    for (const Row& r : m.upper) d.ge.push_back(r), d.artificial.push_back(false);
  }
  if (m.left) d.ge.push_back(wall_row(*m.left, true)), d.artificial.push_back(true);
  if (m.right) d.ge.push_back(wall_row(*m.right, false)), d.artificial.push_back(true);
  return d;
}

// Tries to extend the open cell m (ending at x = a) by the free interval f of the slab
// [a, b]: same wall, same kind, convex junction (Hertel-Mehlhorn).
bool try_merge(Mono& m, const FreeInterval& f, const Wall& f_left, const std::optional<Q>& b) {
  if (m.segment != f.point || !same_wall(m.right_wall, f_left)) return false;
  if (m.segment) {
    if (!same_line(m.lower.back(), *f.lo)) return false;
  } else {
    // Two cells pinched to the same point would form a bow tie.
    if (f_left.lo && f_left.hi && *f_left.lo == *f_left.hi) return false;
    if (f.lo && !same_line(m.lower.back(), *f.lo) && !(slope(*f.lo) > slope(m.lower.back())))
      return false;
    if (f.hi && !same_line(m.upper.back(), *f.hi) && !(slope(*f.hi) < slope(m.upper.back())))
      return false;
    if (f.lo && !same_line(m.lower.back(), *f.lo)) m.lower.push_back(*f.lo);
    if (f.hi && !same_line(m.upper.back(), *f.hi)) m.upper.push_back(*f.hi);
  }
  m.right = b;
  if (b) m.right_wall = wall_at(f, *b);
  return true;
}

bool strictly_inside(const Piece& p, const QPoint2& x) {
  if (!(p.x0 < x.x && x.x < p.x1 && p.y0 < x.y && x.y < p.y1)) return false;
  for (const Row& r : p.out)
    if (sgn(slack(r, x)) >= 0) return false;
  return true;
}

// The pieces sorted by their left end, for sweeps.
std::vector<int> by_left_end(const std::vector<Piece>& pieces) {
  std::vector<int> order(pieces.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return pieces[a].x0 < pieces[b].x0; });
  return order;
}

// A uniform grid of buckets over the pieces' boxes, for "which pieces may contain x strictly"
// (exact: bucket bounds are rationals and the bucket of a point is found by comparisons; a
// point strictly inside a piece falls in a bucket the piece's box overlaps).
class PieceGrid {
 public:
  explicit PieceGrid(const std::vector<Piece>& pieces) {
    Q x0 = pieces[0].x0, x1 = pieces[0].x1, y0 = pieces[0].y0, y1 = pieces[0].y1;
    for (const Piece& p : pieces) {
      x0 = std::min(x0, p.x0), x1 = std::max(x1, p.x1);
      y0 = std::min(y0, p.y0), y1 = std::max(y1, p.y1);
    }
    int g = 1;
    while (g < 32 && g * g < static_cast<int>(pieces.size())) ++g;
    for (int k = 1; k < g; ++k) {
      xs_.push_back(x0 + (x1 - x0) * Q(k, g));
      ys_.push_back(y0 + (y1 - y0) * Q(k, g));
    }
    n_ = g;
    cells_.resize(static_cast<std::size_t>(g * g));
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const int i0 = index(xs_, pieces[p].x0), i1 = index(xs_, pieces[p].x1);
      const int j0 = index(ys_, pieces[p].y0), j1 = index(ys_, pieces[p].y1);
      for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) cells_[i * n_ + j].push_back(static_cast<int>(p));
    }
  }
  const std::vector<int>& candidates(const QPoint2& x) const {
    return cells_[index(xs_, x.x) * n_ + index(ys_, x.y)];
  }

 private:
  static int index(const std::vector<Q>& lines, const Q& v) {
    return static_cast<int>(std::upper_bound(lines.begin(), lines.end(), v) - lines.begin());
  }
  std::vector<Q> xs_, ys_;
  int n_ = 1;
  std::vector<std::vector<int>> cells_;
};

// The event abscissae: vertices and crossings of edges of different pieces, except those
// strictly inside some piece. Those never lie on the boundary of the union, and only boundary
// vertices and crossings change the free intervals: between consecutive events the edges that
// bound free intervals stay the same. (Dropping them matters: the pieces of a non-convex pair
// overlap heavily, and most crossings are deep inside the obstacle.)
std::vector<Q> event_xs(const std::vector<Piece>& pieces) {
  const PieceGrid grid(pieces);
  // Whether x lies strictly inside a piece other than skip1, skip2. The hints and the piece
  // that answered last are tried first: neighbouring queries tend to lie in the same piece.
  int hint = -1;
  auto hidden = [&](const QPoint2& x, int skip1, int skip2, std::initializer_list<int> hints) {
    for (int h : hints) {
      if (h >= 0 && h != skip1 && h != skip2 && strictly_inside(pieces[h], x)) {
        hint = h;
        return true;
      }
    }
    if (hint >= 0 && hint != skip1 && hint != skip2 && strictly_inside(pieces[hint], x))
      return true;
    for (int r : grid.candidates(x)) {
      if (r == skip1 || r == skip2 || r == hint) continue;
      if (strictly_inside(pieces[r], x)) {
        hint = r;
        return true;
      }
    }
    return false;
  };
  std::vector<Q> xs;
  // in[p][k]: a piece strictly containing vertex k of piece p, or -1. An edge with both ends
  // strictly inside one piece lies inside it and crosses nothing that matters.
  std::vector<std::vector<int>> in(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    for (const QPoint2& v : pieces[p].v) {
      const int h = hidden(v, static_cast<int>(p), -1, {}) ? hint : -1;
      in[p].push_back(h);
      if (h < 0) xs.push_back(v.x);
    }
  }
  auto edge_hidden = [&](std::size_t p, std::size_t k) {
    const std::size_t n = pieces[p].v.size();
    const int h0 = in[p][k], h1 = in[p][(k + 1) % n];
    return (h0 >= 0 && strictly_inside(pieces[h0], pieces[p].v[(k + 1) % n])) ||
           (h1 >= 0 && strictly_inside(pieces[h1], pieces[p].v[k]));
  };
  std::vector<std::vector<char>> live(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (std::size_t k = 0; k < pieces[p].v.size(); ++k) live[p].push_back(!edge_hidden(p, k));

  // Only live edges can cross where it matters: pair the pieces by the boxes of their live
  // edges (a piece inside the others' union edge by edge takes no part).
  struct Box {
    Q x0, x1, y0, y1;
  };
  std::vector<Box> lb(pieces.size());
  std::vector<int> live_order;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    bool any = false;
    const std::size_t n = pieces[p].v.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (!live[p][k]) continue;
      for (const QPoint2& v : {pieces[p].v[k], pieces[p].v[(k + 1) % n]}) {
        if (!any) {
          lb[p] = {v.x, v.x, v.y, v.y};
          any = true;
        }
        lb[p].x0 = std::min(lb[p].x0, v.x), lb[p].x1 = std::max(lb[p].x1, v.x);
        lb[p].y0 = std::min(lb[p].y0, v.y), lb[p].y1 = std::max(lb[p].y1, v.y);
      }
    }
    if (any) live_order.push_back(static_cast<int>(p));
  }
  std::sort(live_order.begin(), live_order.end(),
            [&](int a, int b) { return lb[a].x0 < lb[b].x0; });
  for (std::size_t oi = 0; oi < live_order.size(); ++oi) {
    const int pi = live_order[oi];
    const Piece& p = pieces[pi];
    for (std::size_t oj = oi + 1; oj < live_order.size(); ++oj) {
      const int qi = live_order[oj];
      const Piece& q = pieces[qi];
      if (lb[qi].x0 > lb[pi].x1) break;
      if (lb[pi].y1 < lb[qi].y0 || lb[qi].y1 < lb[pi].y0) continue;
      const std::size_t pn = p.v.size(), qn = q.v.size();
      // Signs of p's edge lines at q's vertices and the converse, computed once per pair.
      std::vector<signed char> at_q(pn * qn, 2), at_p(qn * pn, 2);
      auto side = [](std::vector<signed char>& memo, std::size_t i, const Row& r,
                     const QPoint2& x) {
        if (memo[i] == 2) memo[i] = static_cast<signed char>(sgn(slack(r, x)));
        return static_cast<int>(memo[i]);
      };
      for (std::size_t e = 0; e < pn; ++e) {
        if (!live[pi][e]) continue;
        const QPoint2& a0 = p.v[e];
        const QPoint2& a1 = p.v[(e + 1) % pn];
        if (std::max(a0.x, a1.x) < lb[qi].x0 || std::min(a0.x, a1.x) > lb[qi].x1 ||
            std::max(a0.y, a1.y) < lb[qi].y0 || std::min(a0.y, a1.y) > lb[qi].y1)
          continue;
        for (std::size_t f = 0; f < qn; ++f) {
          if (!live[qi][f]) continue;
          const Row& r1 = p.out[e];
          const Row& r2 = q.out[f];
          const std::size_t f1 = (f + 1) % qn, e1 = (e + 1) % pn;
          // The segments cross iff each one's ends are not strictly on one side of the other's
          // line (signs of the rows: cheaper than constructing the crossing point).
          const int s0 = side(at_q, e * qn + f, r1, q.v[f]);
          const int s1 = side(at_q, e * qn + f1, r1, q.v[f1]);
          if (s0 == s1) continue;  // same side, or both on the line (collinear: no crossing)
          const int t0 = side(at_p, f * pn + e, r2, a0), t1 = side(at_p, f * pn + e1, r2, a1);
          if (t0 == t1) continue;
          // Crossing at an end of either edge: a vertex, an event already (or hidden alike).
          if (s0 == 0 || s1 == 0 || t0 == 0 || t1 == 0) continue;
          const Q det = cross2(r1.n, r2.n);
          const QPoint2 x{(r1.c * r2.n.y - r1.n.y * r2.c) / det,
                          (r1.n.x * r2.c - r2.n.x * r1.c) / det};
          if (!hidden(x, pi, qi, {in[pi][e], in[pi][e1], in[qi][f], in[qi][f1]})) xs.push_back(x.x);
        }
      }
    }
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  return xs;
}

// The pieces whose x-range contains t strictly, for increasing t (a sweep).
class ActivePieces {
 public:
  explicit ActivePieces(const std::vector<Piece>& pieces)
      : pieces_(pieces), order_(by_left_end(pieces)) {}
  const std::vector<int>& at(const Q& t) {
    while (next_ < order_.size() && pieces_[order_[next_]].x0 < t)
      active_.push_back(order_[next_++]);
    std::erase_if(active_, [&](int p) { return !(t < pieces_[p].x1); });
    return active_;
  }

 private:
  const std::vector<Piece>& pieces_;
  std::vector<int> order_, active_;
  std::size_t next_ = 0;
};

std::vector<Draft> slab_cells(const std::vector<Piece>& pieces) {
  const std::vector<Q> xs = event_xs(pieces);
  ActivePieces active(pieces);

  std::vector<Mono> done, open;
  std::vector<Draft> vertical;
  {
    Mono left_half;  // x <= xs[0]: no piece
    left_half.right = xs.front();
    open.push_back(std::move(left_half));
  }
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const Q& a = xs[i];
    const bool last = i + 1 == xs.size();
    // The free parts of the line x = a (before the slab: the sweep runs left to right).
    std::vector<Wall> on_line;
    if (i > 0 && !last) on_line = free_on_line(pieces, active.at(a), a);
    std::optional<Q> b;
    std::vector<FreeInterval> free;
    if (last) {
      free.emplace_back();  // x >= xs.back(): no piece
    } else {
      b = xs[i + 1];
      const Q mid = (a + *b) / 2;
      std::vector<OpenSpan> spans;
      for (int pi : active.at(mid)) {
        // The piece's edges at mid. A hidden vertex of the piece may lie in the slab; then
        // either edge at it serves (its value there is inside another piece, never a bound).
        const Piece& p = pieces[pi];
        const Row* lo = nullptr;
        const Row* hi = nullptr;
        const std::size_t n = p.v.size();
        for (std::size_t k = 0; k < n; ++k) {
          const QPoint2& s = p.v[k];
          const QPoint2& t = p.v[(k + 1) % n];
          if (s.x == t.x || mid < std::min(s.x, t.x) || std::max(s.x, t.x) < mid) continue;
          (sgn(p.out[k].n.y) < 0 ? lo : hi) = &p.out[k];
        }
        if (!lo || !hi) throw InternalError("floorgraph_2d: piece without slab edges");
        spans.push_back({y_at(*lo, mid), y_at(*hi, mid), lo, hi});
      }
      free = complement(spans);
    }
    std::vector<Wall> left_walls;
    for (const FreeInterval& f : free) left_walls.push_back(wall_at(f, a));

    // Vertical cells on x = a: the free parts of the line not in the closure of a slab cell.
    if (i > 0 && !last) {
      std::vector<Wall> walls = left_walls;
      for (const Mono& m : open) walls.push_back(m.right_wall);
      for (const Wall& w : on_line) {
        if (covered_by(w, walls)) continue;
        Draft d;
        d.eq.push_back({{1, 0}, a});
        if (w.lo) d.ge.push_back({{0, 1}, *w.lo}), d.artificial.push_back(false);
        if (w.hi) d.ge.push_back({{0, -1}, -*w.hi}), d.artificial.push_back(false);
        vertical.push_back(std::move(d));
      }
    }

    std::vector<Mono> next;
    std::vector<bool> used(open.size(), false);
    for (std::size_t k = 0; k < free.size(); ++k) {
      const FreeInterval& f = free[k];
      bool merged = false;
      for (std::size_t o = 0; o < open.size() && !merged; ++o) {
        if (used[o]) continue;
        if (try_merge(open[o], f, left_walls[k], b)) {
          used[o] = true;
          merged = true;
          next.push_back(std::move(open[o]));
        }
      }
      if (merged) continue;
      Mono m;
      m.left = a;
      m.right = b;
      m.segment = f.point;
      if (f.lo) m.lower.push_back(*f.lo);
      if (f.hi && !f.point) m.upper.push_back(*f.hi);
      if (b) m.right_wall = wall_at(f, *b);
      next.push_back(std::move(m));
    }
    for (std::size_t o = 0; o < open.size(); ++o)
      if (!used[o]) done.push_back(std::move(open[o]));
    open = std::move(next);
  }
  for (Mono& m : open) done.push_back(std::move(m));

  std::vector<Draft> drafts;
  for (const Mono& m : done) drafts.push_back(draft_of(m));
  for (Draft& d : vertical) drafts.push_back(std::move(d));
  return drafts;
}

// ---------------------------------------------------------------------------------------------
// Growing and pruning.

void grow(Draft& d, const std::vector<Piece>& pieces) {
  // Vertical walls first: they are artefacts of the decomposition.
  std::vector<Row> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t k = 0; k < d.ge.size(); ++k)
      if (d.artificial[k] == (pass == 0)) order.push_back(d.ge[k]);
  for (const Row& r : order) {
    std::vector<Row> ge;
    std::vector<bool> flags;
    bool found = false;
    for (std::size_t k = 0; k < d.ge.size(); ++k) {
      if (!found && d.ge[k].n == r.n && d.ge[k].c == r.c) {
        found = true;
        continue;
      }
      ge.push_back(d.ge[k]);
      flags.push_back(d.artificial[k]);
    }
    if (!found) continue;  // dropped as redundant meanwhile
    Region c = make_region(ge, d.eq);
    if (c.g.empty || !is_free(c, pieces)) continue;
    simplify(c.ge, c.eq, c.g, &flags);
    d.ge = std::move(c.ge);
    d.eq = std::move(c.eq);
    d.artificial = std::move(flags);
  }
}

// Whether region r lies in the union of the cells cells[idx[k..]]: subtract the cells one by one;
// r minus a cell is the union of the closed pieces r n {row j violated} n {rows i < j hold}
// over the rows j of the cell that cut r, and only pieces of full dimension (relative to r)
// matter: r \ cell is relatively open in r, so it lies in the union of those pieces.
bool covered(const Region& r, const std::vector<Region>& cells, const std::vector<int>& idx,
             std::size_t k, int& budget) {
  if (--budget < 0) return false;
  for (; k < idx.size(); ++k) {
    const Region& c = cells[idx[k]];
    if (!intersects(r, c)) continue;
    if (contained(r, c)) return true;
    std::vector<Row> cuts;
    auto add_cut = [&](const Row& row) {
      const Span s = project(r.g, row.n);
      if (!s.min || *s.min < row.c) cuts.push_back(row);
    };
    for (const Row& row : c.ge) add_cut(row);
    for (const Row& row : c.eq) {
      add_cut(row);
      add_cut(Row{{-row.n.x, -row.n.y}, -row.c});
    }
    for (std::size_t j = 0; j < cuts.size(); ++j) {
      std::vector<Row> ge = r.ge;
      ge.push_back(Row{{-cuts[j].n.x, -cuts[j].n.y}, -cuts[j].c});
      for (std::size_t i = 0; i < j; ++i) ge.push_back(cuts[i]);
      Region piece = make_region(std::move(ge), r.eq);
      if (piece.g.empty || piece.g.dim < r.g.dim) continue;
      simplify(piece.ge, piece.eq, piece.g);
      if (!covered(piece, cells, idx, k + 1, budget)) return false;
    }
    return true;
  }
  return false;
}

constexpr int kCoverBudget = 4000;  // recursive subtractions per pruned cell

Row opposite(const Row& r) { return {{-r.n.x, -r.n.y}, -r.c}; }

// Removes overlaps of full-dimensional cells where the others cover the part given up: a cell
// a overlapping the interior of b gives up its part on b's side of a row r of b (the cell
// gains the row -r), when that part lies in the union of the other cells. Grown cells overlap
// a lot (the half-planes outside the edges of a convex piece all meet); after this they meet
// mostly along obstacle edge lines extended as rays, as in Fig. 3.6, with far fewer
// neighbours, and the rows stay obstacle edge lines.
void shrink(std::vector<Region>& cells, const std::vector<bool>& alive) {
  const int n = static_cast<int>(cells.size());
  for (int a = 0; a < n; ++a) {
    if (!alive[a] || cells[a].g.dim < 2) continue;
    for (int b = 0; b < n; ++b) {
      if (b == a || !alive[b] || cells[b].g.dim < 2 || !intersects(cells[a], cells[b])) continue;
      std::vector<Row> both = cells[a].ge;
      both.insert(both.end(), cells[b].ge.begin(), cells[b].ge.end());
      if (make_region(std::move(both), {}).g.dim < 2) continue;  // no overlap of interiors
      for (const Row& r : cells[b].ge) {
        std::vector<Row> give = cells[a].ge, keep = cells[a].ge;
        give.push_back(r);
        keep.push_back(opposite(r));
        Region gone = make_region(std::move(give), {});
        Region kept = make_region(std::move(keep), {});
        if (gone.g.empty || gone.g.dim < 2 || kept.g.empty || kept.g.dim < 2) continue;
        std::vector<int> others;
        for (int c = 0; c < n; ++c)
          if (c != a && alive[c] && intersects(gone, cells[c])) others.push_back(c);
        int budget = kCoverBudget;
        if (!covered(gone, cells, others, 0, budget)) continue;
        simplify(kept.ge, kept.eq, kept.g);
        cells[a] = std::move(kept);
        break;  // a now lies on the other side of r: it no longer overlaps b
      }
    }
  }
}

// The drawing polygon: a box clipped by the rows, reduced to 2 or 1 points when flat.
std::vector<QPoint2> draw(const Region& c, const std::vector<QPoint2>& box) {
  std::vector<QPoint2> poly = box;
  for (const Row& r : c.ge) poly = clip(poly, r);
  for (const Row& r : c.eq) {
    poly = clip(poly, r);
    poly = clip(poly, Row{{-r.n.x, -r.n.y}, -r.c});
  }
  if (poly.empty()) {  // the cell misses the box (it never does for cells of the obstacle)
    for (const QPoint2& p : c.g.pts) poly.push_back(p);
    return poly;
  }
  clean(poly);
  if (poly.size() >= 3 && sgn(area2(poly)) > 0) return poly;
  // Flat: the two extreme points along the line, or one point.
  std::vector<QPoint2> pts;
  for (const QPoint2& p : poly) add_point(pts, p);
  if (pts.size() <= 1) return pts;
  const QPoint2 dir = pts[1] - pts[0];
  const QPoint2* lo = &pts[0];
  const QPoint2* hi = &pts[0];
  for (const QPoint2& p : pts) {
    if (dot2(dir, p) < dot2(dir, *lo)) lo = &p;
    if (dot2(dir, p) > dot2(dir, *hi)) hi = &p;
  }
  return {*lo, *hi};
}

}  // namespace

Floorgraph2 build_floorgraph_2d(const PairSpace2& pair) {
  return build_floorgraph_2d(pair, Floorgraph2Options{});
}

Floorgraph2 build_floorgraph_2d(const PairSpace2& pair, const Floorgraph2Options& options) {
  const std::vector<Piece> pieces = relaxed_pieces(pair);
  Floorgraph2 out;

  // A box around the obstacle for drawing.
  std::vector<QPoint2> box;
  {
    Q x0 = -1, x1 = 1, y0 = -1, y1 = 1;
    if (!pieces.empty()) {
      x0 = pieces[0].x0, x1 = pieces[0].x1, y0 = pieces[0].y0, y1 = pieces[0].y1;
      for (const Piece& p : pieces) {
        x0 = std::min(x0, p.x0), x1 = std::max(x1, p.x1);
        y0 = std::min(y0, p.y0), y1 = std::max(y1, p.y1);
      }
    }
    const Q w = x1 - x0, h = y1 - y0;
    const Q margin = std::max({w, h, Q(1)});
    x0 -= margin, x1 += margin, y0 -= margin, y1 += margin;
    box = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  }

  std::vector<Draft> drafts;
  if (pieces.empty()) {
    drafts.emplace_back();  // the whole plane
  } else {
    drafts = slab_cells(pieces);
  }
  if (options.grow)
    for (Draft& d : drafts) grow(d, pieces);

  std::vector<Region> cells;
  std::vector<int> artificial;
  for (Draft& d : drafts) {
    int count = 0;
    for (bool a : d.artificial) count += a;
    artificial.push_back(count);
    Region r = make_region(std::move(d.ge), std::move(d.eq));
    if (r.g.empty) throw InternalError("floorgraph_2d: empty cell");
    simplify(r.ge, r.eq, r.g);
    cells.push_back(std::move(r));
  }

  std::vector<bool> alive(cells.size(), true);
  if (options.prune && cells.size() > 1) {
    // Lower-dimensional cells first, then those with more artificial walls: the likeliest to
    // be redundant.
    std::vector<int> order(cells.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      if (cells[a].g.dim != cells[b].g.dim) return cells[a].g.dim < cells[b].g.dim;
      return artificial[a] > artificial[b];
    });
    for (int a : order) {
      std::vector<int> others;
      for (int b = 0; b < static_cast<int>(cells.size()); ++b)
        if (b != a && alive[b] && intersects(cells[a], cells[b])) others.push_back(b);
      // Containing cells first: the common case, and a single test.
      std::stable_partition(others.begin(), others.end(),
                            [&](int b) { return contained(cells[a], cells[b]); });
      int budget = kCoverBudget;
      if (covered(cells[a], cells, others, 0, budget)) alive[a] = false;
    }
  }
  if (options.shrink) shrink(cells, alive);

  std::vector<int> index;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (!alive[k]) continue;
    index.push_back(static_cast<int>(k));
    FloorCell2 c;
    c.ge = cells[k].ge;
    c.eq = cells[k].eq;
    c.bounded = cells[k].g.rays.empty();
    c.vertices = draw(cells[k], box);
    out.cells.push_back(std::move(c));
  }
  const std::size_t n = index.size();
  out.neighbors.assign(n, {});
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (!intersects(cells[index[a]], cells[index[b]])) continue;
      out.neighbors[a].push_back(static_cast<int>(b));
      out.neighbors[b].push_back(static_cast<int>(a));
    }
  }
  for (auto& nb : out.neighbors) std::sort(nb.begin(), nb.end());
  return out;
}

namespace {

Q abs_q(const Q& v) { return sgn(v) < 0 ? Q(-v) : v; }

// The adjacency of cells (exact), ascending.
std::vector<std::vector<int>> adjacency(const std::vector<Region>& cells) {
  const std::size_t n = cells.size();
  std::vector<std::vector<int>> nb(n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (!intersects(cells[a], cells[b])) continue;
      nb[a].push_back(static_cast<int>(b));
      nb[b].push_back(static_cast<int>(a));
    }
  }
  for (auto& v : nb) std::sort(v.begin(), v.end());
  return nb;
}

// A box around the drawing vertices of g, grown by margin.
std::vector<QPoint2> drawing_box(const Floorgraph2& g, const Q& margin) {
  Q x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  for (const FloorCell2& c : g.cells) {
    for (const QPoint2& v : c.vertices) {
      x0 = std::min(x0, v.x), x1 = std::max(x1, v.x);
      y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
    }
  }
  x0 -= margin, x1 += margin, y0 -= margin, y1 += margin;
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Region region_of(const FloorCell2& c) {
  Region r = make_region(c.ge, c.eq);
  if (r.g.empty) throw InternalError("floorgraph_2d: empty cell");
  return r;
}

}  // namespace

Floorgraph2 dilate_floorgraph_2d(const Floorgraph2& g, const Q& tol) {
  if (sgn(tol) < 0) throw InternalError("floorgraph_2d: negative dilation");
  if (sgn(tol) == 0) return g;
  std::vector<Region> cells;
  for (const FloorCell2& c : g.cells) {
    const Region base = region_of(c);
    std::vector<QPoint2> normals;
    for (const Row& r : c.ge) normals.push_back(r.n);
    for (const Row& r : c.eq) {
      normals.push_back(r.n);
      normals.push_back({-r.n.x, -r.n.y});
    }
    for (int sx : {1, -1})
      for (int sy : {1, -1}) normals.push_back({Q(sx), Q(sy)});
    // h_K(n) = max over K of n.k = tol max(|n_x|, |n_y|) (at K's vertices (+-tol, 0), (0, +-tol)).
    std::vector<Row> ge;
    for (const QPoint2& n : normals) {
      const Span s = project(base.g, n);
      if (!s.min) continue;  // unbounded below on the cell: no facet of the sum
      ge.push_back({n, *s.min - tol * std::max(abs_q(n.x), abs_q(n.y))});
    }
    Region r = make_region(std::move(ge), {});
    if (r.g.empty) throw InternalError("floorgraph_2d: empty dilated cell");
    simplify(r.ge, r.eq, r.g);
    cells.push_back(std::move(r));
  }
  Floorgraph2 out;
  const std::vector<QPoint2> box = drawing_box(g, tol + 1);
  for (const Region& r : cells) {
    FloorCell2 c;
    c.ge = r.ge;
    c.eq = r.eq;
    c.bounded = r.g.rays.empty();
    c.vertices = draw(r, box);
    out.cells.push_back(std::move(c));
  }
  out.neighbors = adjacency(cells);
  return out;
}

bool add_start_cell_2d(Floorgraph2& dilated, const Floorgraph2& base, const QPoint2& x,
                       const Q& tol) {
  if (!cells_containing(dilated, x).empty()) return true;
  // A nearest point of the union of base's cells: per cell, x itself, a vertex, or the
  // projection of x on the line of a row (the nearest point of a convex polygon, segment, ray
  // or line lies on a face, and is the projection on its line or a vertex).
  std::optional<QPoint2> best;
  Q best_d2;
  auto consider = [&](const FloorCell2& c, const QPoint2& p) {
    if (!cell_contains(c, p)) return;
    const QPoint2 d = p - x;
    Q d2 = dot2(d, d);
    if (!best || d2 < best_d2) best = p, best_d2 = std::move(d2);
  };
  for (const FloorCell2& c : base.cells) {
    const Region r = region_of(c);
    consider(c, x);
    for (const QPoint2& p : r.g.pts) consider(c, p);
    auto project_on = [&](const Row& row) {
      const Q t = slack(row, x) / dot2(row.n, row.n);
      consider(c, x - scaled(row.n, t));
    };
    for (const Row& row : c.ge) project_on(row);
    for (const Row& row : c.eq) project_on(row);
  }
  if (!best || best_d2 > tol * tol) return false;
  if (*best == x) throw InternalError("floorgraph_2d: a free start outside its dilated cell");
  const QPoint2 d = *best - x;
  const QPoint2 n = perp(d);
  FloorCell2 seg;
  seg.eq.push_back({n, dot2(n, x)});
  seg.ge.push_back({d, dot2(d, x)});
  seg.ge.push_back({{-d.x, -d.y}, -dot2(d, *best)});
  seg.bounded = true;
  seg.vertices = {x, *best};
  const Region sr = region_of(seg);
  const int k = static_cast<int>(dilated.cells.size());
  dilated.neighbors.emplace_back();
  for (int b = 0; b < k; ++b) {
    if (!intersects(sr, region_of(dilated.cells[b]))) continue;
    dilated.neighbors[b].push_back(k);  // k is the largest index: stays ascending
    dilated.neighbors[k].push_back(b);
  }
  dilated.cells.push_back(std::move(seg));
  return true;
}

bool cell_contains(const FloorCell2& cell, const QPoint2& x) {
  return satisfies(cell.ge, cell.eq, x);
}

std::vector<int> cells_containing(const Floorgraph2& graph, const QPoint2& x) {
  std::vector<int> out;
  for (std::size_t k = 0; k < graph.cells.size(); ++k)
    if (cell_contains(graph.cells[k], x)) out.push_back(static_cast<int>(k));
  return out;
}

}  // namespace tsep::detail
