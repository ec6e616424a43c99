// The D-graph search of Table 3.1 (basic incremental algorithm): depth first over D-nodes (or
// in one of the orders of 3.5.1 A), door tests by LP warm-started from the current D-node (5.3),
// the unboundedness test of Chapter 4 on every new D-node, exact certificates for every verdict,
// the visited D-nodes in a hash table or a trie (5.2).
#include "sequence/dgraph_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <queue>
#include <unordered_map>

#include "limits.hpp"
#include "lp/linear_program.hpp"
#include "sequence/difference_constraints.hpp"
#include "sequence/goal_direction.hpp"
#include "sequence/visited_store.hpp"
#include "tsep/error.hpp"
#include "unbounded/double_direction.hpp"

namespace tsep::detail {

namespace {

using Clock = std::chrono::steady_clock;
using Tuple = std::vector<int>;  // one floorgraph node per pair

// The symbolic cache of guard tests: (entry, guard, cell of (i, g), cell of (j, g)), hashed
// without allocating (a lookup per eliminated entry and switch).
using TripleKey = std::array<int, 4>;
struct TripleHash {
  std::size_t operator()(const TripleKey& k) const noexcept {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (int v : k) h = (h ^ static_cast<std::uint32_t>(v)) * 0xbf58476d1ce4e5b9ull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

// Multiples of 2^-40 below 2^12 in magnitude: differences of such points are exact doubles.
bool on_grid(const QVector& x) {
  const Q unit = Q(mpz_class(1) << 40);
  return std::all_of(x.begin(), x.end(), [&](const Q& v) {
    const Q s = v * unit;
    return s.get_den() == 1 && abs(v) < Q(4096);
  });
}

bool all_doubles(const QVector& x) {
  return std::all_of(x.begin(), x.end(), [](const Q& v) { return to_rational(to_double(v)) == v; });
}

LpSense sense_of(RowType t) {
  return t == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual;
}

std::vector<double> doubles(const QVector& x) {
  std::vector<double> d(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) d[k] = to_double(x[k]);
  return d;
}

// The exact verdict behind a float solve: feasible (a rational witness), infeasible (an exact
// Farkas certificate), else the exact simplex decides. `point` (if given) gets the witness of a
// feasible answer in doubles, for the search orders (never for a decision).
bool decide_feasible(LinearProgram& lp, long& lp_solves, std::vector<double>* point) {
  std::optional<QVector> witness;
  const bool feasible = decide_feasible(lp, lp_solves, point != nullptr ? &witness : nullptr);
  if (feasible && point != nullptr && witness) *point = doubles(*witness);
  return feasible;
}

// The rows of a D-node with door cells added and removed on top (checkpoint / rollback): the
// LP facade, or for difference rows (axis-parallel parts, 5.3) the graph engine, whose verdicts
// are exact by themselves (a witness, or a negative cycle). With `points`, every feasible answer
// also leaves its witness in point() (in doubles: the orders H and H0 rank door points).
class DoorSystem {
 public:
  DoorSystem(int n, int dim, bool difference, bool points) : points_(points) {
    if (difference) {
      ds_.emplace(n, dim);
    } else {
      lp_.emplace(n);
    }
  }
  void add(const std::vector<ExactCellRow>& rows) {
    if (ds_) {
      if (!ds_->add_rows(rows)) throw InternalError("D-graph: a row is not a difference row");
      return;
    }
    for (const ExactCellRow& r : rows) lp_->add_row_q(r.entries, sense_of(r.type), r.b);
  }
  int checkpoint() { return ds_ ? ds_->checkpoint() : lp_->checkpoint(); }
  void rollback(int mark) {
    if (ds_) {
      ds_->rollback(mark);
    } else {
      lp_->rollback(mark);
    }
  }
  bool feasible(long& lp_solves) {
    if (ds_) {
      if (!ds_->feasible()) return false;
      if (points_) point_ = doubles(ds_->witness());
      return true;
    }
    return decide_feasible(*lp_, lp_solves, points_ ? &point_ : nullptr);
  }
  // Feasibility with an exact witness when one is derived (the graph engine always has one).
  bool feasible_at(long& lp_solves, std::optional<QVector>& witness) {
    witness.reset();
    if (ds_) {
      if (!ds_->feasible()) return false;
      witness = ds_->witness();
    } else if (!decide_feasible(*lp_, lp_solves, &witness)) {
      return false;
    }
    if (points_ && witness) point_ = doubles(*witness);
    return true;
  }
  // The witness of the last feasible answer (points only), or one set by the caller.
  const std::vector<double>& point() const { return point_; }
  void set_point(const QVector& x) {
    if (points_) point_ = doubles(x);
  }
  bool points() const { return points_; }

 private:
  std::optional<LinearProgram> lp_;
  std::optional<DifferenceSystem> ds_;
  bool points_ = false;
  std::vector<double> point_;
};

// Euclidean distance of a and b; an empty b is the origin (the initial placement).
double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = a[k] - (k < b.size() ? b[k] : 0.0);
    s += d * d;
  }
  return std::sqrt(s);
}

std::vector<int> cell_counts(const DgraphProblem& p) {
  std::vector<int> c;
  for (const EmbeddedFloorgraph& g : p.pairs) c.push_back(static_cast<int>(g.cells.size()));
  return c;
}

// The visited-store report of this thread (take_visited_store_report).
thread_local bool store_timing = false;
thread_local VisitedStoreReport store_report;

Clock::time_point store_clock() { return store_timing ? Clock::now() : Clock::time_point{}; }

void store_time(Clock::time_point since) {
  if (!store_timing) return;
  store_report.seconds += std::chrono::duration<double>(Clock::now() - since).count();
  ++store_report.operations;
}

class Search {
 public:
  Search(const DgraphProblem& p, const QueryOptions& o, Clock::time_point t0)
      : p_(p), opt_(o), t0_(t0), index_(o.visited, cell_counts(p)) {
    const int n = p.parts * p.dim;
    for (int q = 0; q < p.parts; ++q) {
      if (!p.fixed[q]) continue;
      for (int c = 0; c < p.dim; ++c) {
        fixed_rows_.push_back({{{p.dim * q + c, Q(1)}}, RowType::kEqual, Q(0)});
      }
    }
    dimension_ = n;
    expand_ = o.query == Query::kExpand;
    pair_of_.assign(static_cast<std::size_t>(p.parts) * p.parts, -1);
    for (std::size_t q = 0; q < p.pairs.size(); ++q) {
      const EmbeddedFloorgraph& g = p.pairs[q];
      pair_of_[g.i * p.parts + g.j] = pair_of_[g.j * p.parts + g.i] = static_cast<int>(q);
    }
    // Triple guards need every pair of a triple to have a floorgraph.
    difference_ = o.difference_constraints && as_difference_rows(fixed_rows_, p.dim).has_value();
    for (const EmbeddedFloorgraph& g : p.pairs) {
      for (const auto& cell : g.cells) {
        difference_ = difference_ && as_difference_rows(cell, p.dim).has_value();
      }
    }
    // kAuto: triples, except on difference rows, where door tests are so cheap that the
    // reduction's upkeep (and the entries it re-adds) costs more than it saves (bench/sequence).
    const bool triples = o.dnode_reduction == DnodeReduction::kTriples ||
                         (o.dnode_reduction == DnodeReduction::kAuto && !difference_);
    const bool complete = p.reducible && p.parts >= 3 &&
                          p.pairs.size() == static_cast<std::size_t>(p.parts) * (p.parts - 1) / 2;
    reduce_ = triples && complete;
    construct_ = o.dnode_reduction == DnodeReduction::kConstruction && complete;
    if ((reduce_ || construct_) && o.cover) cover_.emplace(VisitedStore::kTrie, cell_counts(p));
    order_ = o.order;
    points_ = order_ == SearchOrder::kNearCurrent || order_ == SearchOrder::kNearInitial;
    if (order_ == SearchOrder::kCounters) {
      for (const EmbeddedFloorgraph& g : p.pairs) {
        counter_first_.push_back(static_cast<int>(counters_.size()));
        counters_.resize(counters_.size() + g.cells.size(), 0);
      }
    }
    if (order_ == SearchOrder::kActiveParts) {
      buckets_.resize(p.pairs.size() + 1);
      active_.assign(p.parts, 0);
    }
  }

  std::size_t store_bytes() const { return index_.bytes(); }

  // The initial D-node reduced by triples (whatever options.dnode_reduction says): its present
  // entries are the pairs whose constraints the initial placement needs (3.4.4.1, Fig. 6.10 b).
  Tuple initial_reduced() {
    Node n0;
    for (const EmbeddedFloorgraph& g : p_.pairs) n0.tuple.push_back(g.initial);
    n0.guard.assign(n0.tuple.size(), -1);
    if (p_.reducible && p_.parts >= 3 &&
        p_.pairs.size() == static_cast<std::size_t>(p_.parts) * (p_.parts - 1) / 2) {
      reduce_pass(n0);
    }
    return n0.tuple;
  }

  DgraphResult run() {
    Node n0;
    for (const EmbeddedFloorgraph& g : p_.pairs) {
      if (g.initial < 0)
        throw InternalError("D-graph: a pair has no cell for the initial placement");
      n0.tuple.push_back(g.initial);
    }
    n0.guard.assign(n0.tuple.size(), -1);
    if (reduce_) reduce_pass(n0);
    if (construct_) construct_initial(n0);
    add_node(std::move(n0));
    if (!expand_ && unbounded(0)) {
      if (finish(0)) return res_;
      unfinished_ = true;
    }
    open_push({0});
    while (!open_empty()) {
      if (over_limit()) return limit();
      const int s = open_pop();
      const Node node = nodes_[s];  // copied: nodes_ grows below
      DoorSystem lp = door_system(node.tuple);
      door_ = &lp;  // create() reads the door point of the successor from it (H, H0)
      std::vector<int> fresh;
      for (std::size_t q = 0; q < p_.pairs.size(); ++q) {
        if (node.tuple[q] < 0) continue;  // eliminated: no constraint to cross
        const EmbeddedFloorgraph& g = p_.pairs[q];
        for (int next : g.neighbors[node.tuple[q]]) {
          if (over_limit()) return limit();
          bool done = false;
          if (!successor(s, node, static_cast<int>(q), next, lp, fresh, done)) return limit();
          if (done) return res_;
        }
      }
      door_ = nullptr;
      open_push(fresh);
    }
    if (expand_) {
      // The whole reachable component is known: it is unbounded iff one of its cells is.
      for (int id = 0; id < static_cast<int>(nodes_.size()); ++id) {
        if (over_limit()) return limit();
        if (unbounded(id)) {
          if (finish(id)) return res_;
          unfinished_ = true;
        }
      }
    }
    if (unfinished_) {
      throw InternalError("sequence: no plan with waypoints representable in doubles was found");
    }
    res_.status = DgraphResult::Status::kNotSeparable;
    return res_;
  }

 private:
  // A (reduced) D-node: one floorgraph cell per pair, or -1 where the pair's constraints were
  // eliminated safely (3.4.1); guard[q] is then the third part whose handcuffs (the pairs of q's
  // parts with it, both present) keep q's parts apart (3.4.4.1), -1 for present entries.
  struct Node {
    Tuple tuple;
    std::vector<int> guard;
    int pred = -1;
    int switched = -1;  // the pair whose entry the step from pred switched (-1: the first)
  };

  // The open D-nodes (created, not expanded yet) in the order of QueryOptions::order (3.5.1 A).
  // Completeness does not depend on it: every D-node created is pushed once and expanded once
  // with all its successors, so every order expands the same reachable component (without
  // D-node reduction exactly the same D-nodes; with it, the reduced tuples may depend on the
  // path, the region covered does not).
  //
  // kDepthFirst, H, H0: the successors of the D-node just expanded go to the front of the list
  // (depth first, Table 3.1), in the order found or sorted by their key (largest first, stable).
  // kCounters: the smallest weight first, the newest among equal weights; a weight is fixed when
  // its D-node is created (the counters only grow, so re-evaluation would reorder the open set
  // by how often its nodes were seen *since*, at the cost of a sweep per expansion; the weight
  // at creation already says how novel the D-node was when found).
  // kActiveParts: per switched pair a stack; see pop_active().
  void open_push(const std::vector<int>& fresh) {
    switch (order_) {
      case SearchOrder::kDepthFirst:
        list_.insert(list_.begin(), fresh.begin(), fresh.end());
        return;
      case SearchOrder::kNearCurrent:
      case SearchOrder::kNearInitial: {
        std::vector<int> sorted = fresh;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [&](int a, int b) { return key_[a] > key_[b]; });
        list_.insert(list_.begin(), sorted.begin(), sorted.end());
        return;
      }
      case SearchOrder::kCounters:
        for (int id : fresh) heap_.emplace(-weight_[id], id);
        return;
      case SearchOrder::kActiveParts:
        for (int id : fresh) {
          const int q = nodes_[id].switched;
          buckets_[q < 0 ? buckets_.size() - 1 : static_cast<std::size_t>(q)].push_back(id);
        }
        open_count_ += static_cast<long>(fresh.size());
        return;
    }
  }

  bool open_empty() const {
    switch (order_) {
      case SearchOrder::kCounters:
        return heap_.empty();
      case SearchOrder::kActiveParts:
        return open_count_ == 0;
      default:
        return list_.empty();
    }
  }

  int open_pop() {
    if (order_ == SearchOrder::kCounters) {
      const int id = heap_.top().second;
      heap_.pop();
      return id;
    }
    if (order_ == SearchOrder::kActiveParts) return pop_active();
    const int id = list_.front();
    list_.pop_front();
    return id;
  }

  // Minimising the set of active parts (3.5.1 A): the parts of the pairs switched by the
  // D-nodes expanded so far are active. Next comes an open D-node whose switch joins two active
  // parts; when there is none, one that joins an active part to the part linked to the most
  // active parts by present entries (edges of the reduced D-node's graph), which becomes
  // active; else any (the first steps). Ties: the newest D-node (depth first).
  int pop_active() {
    --open_count_;
    std::vector<int>& first = buckets_.back();  // the initial D-node
    if (!first.empty()) {
      const int id = first.back();
      first.pop_back();
      return id;
    }
    int best = -1, best_class = 3, best_links = -1, best_id = -1;
    for (std::size_t q = 0; q + 1 < buckets_.size(); ++q) {
      if (buckets_[q].empty()) continue;
      const EmbeddedFloorgraph& g = p_.pairs[q];
      const int cls = (active_[g.i] ? 0 : 1) + (active_[g.j] ? 0 : 1);
      const int id = buckets_[q].back();
      int links = 0;
      if (cls == 1) {
        const int fresh_part = active_[g.i] ? g.j : g.i;
        for (int a = 0; a < p_.parts; ++a) {
          if (a == fresh_part || !active_[a]) continue;
          const int pq = pair_of(fresh_part, a);
          links += pq >= 0 && nodes_[id].tuple[pq] >= 0 ? 1 : 0;
        }
      }
      if (cls < best_class || (cls == best_class && links > best_links) ||
          (cls == best_class && links == best_links && id > best_id)) {
        best = static_cast<int>(q), best_class = cls, best_links = links, best_id = id;
      }
    }
    buckets_[best].pop_back();
    active_[p_.pairs[best].i] = active_[p_.pairs[best].j] = 1;
    return best_id;
  }

  // The ordering data of a D-node being created (H, H0: its door point; counters: its weight).
  void rank(int id) {
    const Node& n = nodes_[id];
    if (points_) {
      std::vector<double> at =
          n.pred < 0 || door_ == nullptr ? std::vector<double>(dimension_, 0.0) : door_->point();
      key_.push_back(order_ == SearchOrder::kNearInitial || n.pred < 0
                         ? distance(at, {})
                         : distance(at, entry_[n.pred]));
      if (order_ == SearchOrder::kNearCurrent) entry_.push_back(std::move(at));
    }
    if (order_ == SearchOrder::kCounters) {
      // Weight: how often the D-node's floorgraph nodes were seen in earlier D-nodes; then this
      // one is counted.
      long w = 0;
      for (std::size_t q = 0; q < n.tuple.size(); ++q) {
        if (n.tuple[q] >= 0) w += counters_[counter_first_[q] + n.tuple[q]]++;
      }
      weight_.push_back(w);
    }
  }

  int pair_of(int a, int b) const { return pair_of_[a * p_.parts + b]; }

  int add_node(Node n) {
    const int id = static_cast<int>(nodes_.size());
    for (int v : n.tuple) res_.stats.dnode_entries += v >= 0 ? 1 : 0;
    const auto t = store_clock();
    index_.insert(n.tuple, id);
    if (cover_) cover_->insert(n.tuple, id);
    store_time(t);
    nodes_.push_back(std::move(n));
    edges_.emplace_back();
    ++res_.stats.cells;
    rank(id);
    return id;
  }

  // The successor of D-node s (copied into `node`) across floorgraph edge tuple[q] -> next
  // (Table 3.3): switch, verify the eliminated entries whose handcuffs changed (another guard, or
  // the entry comes back with every cell of its floorgraph that meets the door, each a door
  // test), reduce again, and add what is new. `lp` holds s's cell. false: a limit was hit;
  // done: an unbounded D-node with its plan ended the search.
  bool successor(int s, const Node& node, int q, int next, DoorSystem& lp, std::vector<int>& fresh,
                 bool& done) {
    Node cand = node;
    cand.tuple[q] = next;
    cand.pred = s;
    cand.switched = q;
    const EmbeddedFloorgraph& sw = p_.pairs[q];
    if (reduce_) {
      // Eliminated entries guarded by a handcuff that was switched: still guarded?
      std::vector<int> back;
      for (std::size_t e = 0; e < cand.tuple.size(); ++e) {
        if (cand.tuple[e] >= 0) continue;
        const EmbeddedFloorgraph& pe = p_.pairs[e];
        const int g = cand.guard[e];
        const bool affected = (g == sw.i && (pe.i == sw.j || pe.j == sw.j)) ||
                              (g == sw.j && (pe.i == sw.i || pe.j == sw.i));
        if (!affected || guarded(static_cast<int>(e), g, cand)) continue;
        const int other = find_guard(static_cast<int>(e), cand);
        if (other >= 0) {
          cand.guard[e] = other;
        } else {
          back.push_back(static_cast<int>(e));
        }
      }
      if (!back.empty()) return come_back(s, cand, back, sw.cells[next], lp, fresh, done);
      reduce_pass(cand);
    }
    if (construct_) {
      // Eliminated entries that the switched cell no longer keeps apart come back.
      std::vector<int> back;
      const std::vector<ExactCellRow> rows = rows_of(cand.tuple);
      for (std::size_t e = 0; e < cand.tuple.size(); ++e) {
        if (cand.tuple[e] < 0 && !safe_in(static_cast<int>(e), cand.tuple, rows)) {
          back.push_back(static_cast<int>(e));
        }
      }
      if (!back.empty()) return come_back(s, cand, back, sw.cells[next], lp, fresh, done);
    }
    if (seen(s, cand.tuple)) return true;
    ++res_.stats.door_tests;
    if (!door_open(lp, sw.cells[next])) return true;
    return create(std::move(cand), fresh, done);
  }

  // A candidate already in the visited store: counted (V) and remembered as a D-graph edge.
  // With D-node reduction also a candidate whose cell a stored reduced D-node contains (its
  // present entries a superset with the same cells): that D-node covers it (5.2, 3.5.3).
  bool seen(int s, const Tuple& t) {
    const auto t0 = store_clock();
    int hit = index_.find(t);
    if (hit < 0 && cover_) {
      long budget = kCoverBudget;
      hit = cover_->find_covering(t, budget);
      if (hit >= 0) ++res_.stats.covered;
    }
    store_time(t0);
    if (hit < 0) return false;
    ++res_.stats.visited;
    edges_[s].push_back(hit);
    return true;
  }

  // The eliminated entries `back` that lost their guard come back (3.4.4.1).
  bool come_back(int s, Node& cand, const std::vector<int>& back,
                 const std::vector<ExactCellRow>& door, DoorSystem& lp, std::vector<int>& fresh,
                 bool& done) {
    // Entries that come back: every combination of their cells that meets the door, so that the
    // D-nodes created cover the door region (completeness).
    res_.stats.readded += static_cast<long>(back.size());
    const int mark = lp.checkpoint();
    lp.add(door);
    ++res_.stats.door_tests;
    bool ok = true;
    std::optional<QVector> w;
    if (lp.feasible_at(res_.stats.lp_solves, w)) {
      for (int e : back) cand.guard[e] = -1;
      ok = readd(s, cand, back, 0, lp, w, fresh, done);
    }
    lp.rollback(mark);
    return ok;
  }

  // The cells of back[at], back[at + 1], ... that meet the region of lp (the door and the cells
  // chosen so far; w: a point of it, if known), every combination a D-node. The cells of one
  // entry that meet the region are connected in its floorgraph: the region is convex and free
  // for the entry (it was eliminated in the current cell, which contains the door), so a segment
  // between two of them within the region passes through cells that meet it, consecutive ones
  // intersecting (floorgraph neighbours). So a search from the cell of w over neighbours that
  // meet the region finds them all, with a door test for each cell it reaches instead of one for
  // every cell of the floorgraph.
  bool readd(int s, Node& cand, const std::vector<int>& back, std::size_t at, DoorSystem& lp,
             const std::optional<QVector>& w, std::vector<int>& fresh, bool& done) {
    if (at == back.size()) {
      Node c = cand;
      if (reduce_) reduce_pass(c);
      if (seen(s, c.tuple)) return true;
      if (w) lp.set_point(*w);  // H, H0 rank the D-node by a point of its door
      return create(std::move(c), fresh, done);
    }
    const int e = back[at];
    const EmbeddedFloorgraph& g = p_.pairs[e];
    const int n = static_cast<int>(g.cells.size());
    // The cells that meet the region, each with a point of it, found first; then one D-node per
    // cell in ascending order (the order of a scan over all cells).
    std::vector<std::pair<int, std::optional<QVector>>> meeting;
    const int start = w ? cell_at(g, *w) : -1;
    std::vector<char> reached(n, 0);
    std::deque<int> queue;
    if (start >= 0) {
      reached[start] = 1;
      queue.push_back(start);
    } else {
      for (int cell = 0; cell < n; ++cell) queue.push_back(cell);  // no point: every cell
    }
    while (!queue.empty()) {
      if (over_limit()) return false;
      const int cell = queue.front();
      queue.pop_front();
      std::optional<QVector> inner = w;  // w lies in the start cell
      if (cell != start) {
        const int mark = lp.checkpoint();
        lp.add(g.cells[cell]);
        ++res_.stats.door_tests;
        // A point only where the next entry's search starts from it or the order ranks the
        // D-node by it (exact witnesses cost).
        const bool meets = at + 1 < back.size() || lp.points()
                               ? lp.feasible_at(res_.stats.lp_solves, inner)
                               : lp.feasible(res_.stats.lp_solves);
        lp.rollback(mark);
        if (!meets) continue;
      }
      meeting.emplace_back(cell, std::move(inner));
      if (start < 0) continue;
      for (int next : g.neighbors[cell]) {
        if (!reached[next]) {
          reached[next] = 1;
          queue.push_back(next);
        }
      }
    }
    std::sort(meeting.begin(), meeting.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [cell, inner] : meeting) {
      if (done) return true;
      if (over_limit()) return false;
      const int mark = lp.checkpoint();
      lp.add(g.cells[cell]);
      cand.tuple[e] = cell;
      const bool ok = readd(s, cand, back, at + 1, lp, inner, fresh, done);
      cand.tuple[e] = -1;
      lp.rollback(mark);
      if (!ok) return false;
    }
    return true;
  }

  // A cell of the floorgraph that contains x (every row exact), or -1. Rows clearly violated in
  // doubles are skipped without the exact test.
  static int cell_at(const EmbeddedFloorgraph& g, const QVector& x) {
    std::vector<double> xd(x.size());
    for (std::size_t c = 0; c < x.size(); ++c) xd[c] = to_double(x[c]);
    auto clearly_violated = [&](const ExactCellRow& r) {
      double v = 0.0, scale = std::fabs(to_double(r.b));
      for (const auto& [index, a] : r.entries) {
        const double term = to_double(a) * xd[index];
        v += term;
        scale += std::fabs(term);
      }
      const double b = to_double(r.b), slack = 1e-9 * (1.0 + scale);
      return r.type == RowType::kEqual ? std::fabs(v - b) > slack : v < b - slack;
    };
    for (int cell = 0; cell < static_cast<int>(g.cells.size()); ++cell) {
      const auto& rows = g.cells[cell];
      if (std::any_of(rows.begin(), rows.end(), clearly_violated)) continue;
      if (std::all_of(rows.begin(), rows.end(),
                      [&](const ExactCellRow& r) { return holds(r, x); })) {
        return cell;
      }
    }
    return -1;
  }

  static bool holds(const ExactCellRow& r, const QVector& x) {
    Q v = 0;
    for (const auto& [index, a] : r.entries) v += a * x[index];
    return r.type == RowType::kEqual ? v == r.b : v >= r.b;
  }

  // A new D-node (its door is open): tested for unboundedness at once unless expanding.
  bool create(Node n, std::vector<int>& fresh, bool& done) {
    const int pred = n.pred;
    const int id = add_node(std::move(n));
    edges_[pred].push_back(id);
    if (!expand_ && unbounded(id)) {
      if (finish(id)) {
        done = true;
        return true;
      }
      unfinished_ = true;  // no plan in doubles through it: look for another one
    }
    fresh.push_back(id);
    return true;
  }

  // Eliminates present entries that no eliminated entry needs as a handcuff, in pair order,
  // each when some guard's handcuffs keep its parts apart (3.4.4.1).
  void reduce_pass(Node& n) {
    std::vector<int> cuffs(n.tuple.size(), 0);
    auto cuff = [&](int e, int g, int delta) {
      const EmbeddedFloorgraph& pe = p_.pairs[e];
      cuffs[pair_of(pe.i, g)] += delta;
      cuffs[pair_of(pe.j, g)] += delta;
    };
    for (std::size_t e = 0; e < n.tuple.size(); ++e) {
      if (n.tuple[e] < 0) cuff(static_cast<int>(e), n.guard[e], 1);
    }
    for (std::size_t e = 0; e < n.tuple.size(); ++e) {
      if (n.tuple[e] < 0 || cuffs[e] > 0) continue;
      const int saved = n.tuple[e];
      n.tuple[e] = -1;  // its own entry is no handcuff of itself
      const int g = find_guard(static_cast<int>(e), n);
      if (g < 0) {
        n.tuple[e] = saved;
        continue;
      }
      n.guard[e] = g;
      cuff(static_cast<int>(e), g, 1);
    }
  }

  // A guard for pair e among the parts whose handcuffs are present in n; -1 when none.
  int find_guard(int e, const Node& n) {
    const EmbeddedFloorgraph& pe = p_.pairs[e];
    for (int g = 0; g < p_.parts; ++g) {
      if (g == pe.i || g == pe.j) continue;
      if (guarded(e, g, n)) return g;
    }
    return -1;
  }

  // Whether the handcuffs of guard g in n (the cells of pairs (i, g) and (j, g), both present)
  // keep e's parts i and j apart: no placement in both cells puts i and j in a forbidden
  // relative position. Symbolic cache over (e, g, cells) (3.4.4.1).
  bool guarded(int e, int g, const Node& n) {
    const EmbeddedFloorgraph& pe = p_.pairs[e];
    const int a = pair_of(pe.i, g), b = pair_of(pe.j, g);
    const int ca = n.tuple[a], cb = n.tuple[b];
    if (ca < 0 || cb < 0) return false;
    const TripleKey key{e, g, ca, cb};
    if (const auto it = triples_.find(key); it != triples_.end()) return it->second;
    ++res_.stats.guard_tests;
    const bool safe = apart(pe, g, p_.pairs[a].cells[ca], p_.pairs[b].cells[cb]);
    triples_.emplace(key, safe);
    return safe;
  }

  // No x in cells A and B (rows over the parts i, j, g of pair pe and guard g), with x_g = 0,
  // has x_i - x_j in the interior of a piece of CO(i, j) (meets_interior over the three parts);
  // each verdict exact.
  bool apart(const EmbeddedFloorgraph& pe, int g, const std::vector<ExactCellRow>& ca,
             const std::vector<ExactCellRow>& cb) {
    if (pe.obstacle.empty()) return true;
    const int d = p_.dim;
    auto local = [&](int index) {
      const int part = index / d, c = index % d;
      if (part == pe.i) return c;
      if (part == pe.j) return d + c;
      if (part == g) return 2 * d + c;
      throw InternalError("D-node reduction: a handcuff row involves a fourth part");
    };
    std::vector<ExactCellRow> rows = ca;
    rows.insert(rows.end(), cb.begin(), cb.end());
    for (int c = 0; c < d; ++c) {
      rows.push_back({{{d * g + c, Q(1)}}, RowType::kEqual, Q(0)});  // the guard at 0
    }
    return !meets_interior(3 * d, rows, pe.obstacle, local);
  }

  // Whether some point of the cell `rows` (columns local(index) of n) lies in the interior of a
  // piece of `obstacle`: per piece one exact feasibility problem over (x, s, t),
  //   rows: a.x - b s >= 0 (= 0), piece rows: a.x - b s - t >= 0, s >= 0, t >= 1,
  // feasible iff x/s is such a point (s = 0 is impossible: the piece is bounded, so no
  // direction gains on all its rows).
  template <class Local>
  bool meets_interior(int n, const std::vector<ExactCellRow>& rows,
                      const std::vector<std::vector<ExactCellRow>>& obstacle, Local local) {
    const int s = n, t = n + 1;
    LinearProgram lp(n + 2);
    auto add = [&](const ExactCellRow& r, bool strict) {
      std::vector<std::pair<int, Q>> entries;
      for (const auto& [index, v] : r.entries) entries.emplace_back(local(index), v);
      if (sgn(r.b) != 0) entries.emplace_back(s, -r.b);
      if (strict) entries.emplace_back(t, Q(-1));
      lp.add_row_q(entries, sense_of(r.type), Q(0));
    };
    for (const ExactCellRow& r : rows) add(r, false);
    lp.add_row_q(std::vector<std::pair<int, Q>>{{s, Q(1)}}, LpSense::kGreaterEqual, Q(0));
    lp.add_row_q(std::vector<std::pair<int, Q>>{{t, Q(1)}}, LpSense::kGreaterEqual, Q(1));
    for (const std::vector<ExactCellRow>& piece : obstacle) {
      const int mark = lp.checkpoint();
      for (const ExactCellRow& r : piece) add(r, true);
      const bool meets = decide_feasible(lp, res_.stats.lp_solves);
      lp.rollback(mark);
      if (meets) return true;
    }
    return false;
  }

  // Construction (3.4.4.2) of the first D-node around the initial placement: pairs in CH order
  // (the obstacle facet line nearest the placement first), each keeping its initial cell only
  // when the cell of the entries kept so far does not keep its parts apart. The cell only
  // shrinks as entries are kept, so every eliminated pair stays apart in the final cell.
  void construct_initial(Node& n) {
    std::vector<std::pair<double, int>> order;
    for (std::size_t e = 0; e < p_.pairs.size(); ++e) {
      order.emplace_back(hyperplane_distance(p_.pairs[e]), static_cast<int>(e));
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    Tuple t(n.tuple.size(), -1);
    for (const auto& [distance, e] : order) {
      if (!safe_in(e, t, rows_of(t))) t[e] = n.tuple[e];
    }
    n.tuple = std::move(t);
  }

  // CH distance of a pair at the initial placement: over its obstacle pieces, the nearest of
  // the supporting hyperplanes of the facets that have the placement outside or on them.
  static double hyperplane_distance(const EmbeddedFloorgraph& g) {
    double best = HUGE_VAL;
    for (const auto& piece : g.obstacle) {
      double far = 0.0;  // the largest facet distance: a lower bound on the distance to the piece
      for (const ExactCellRow& r : piece) {
        double norm = 0.0;
        for (const auto& [index, a] : r.entries) norm += to_double(a) * to_double(a);
        const double b = to_double(r.b);  // row a.x >= b at x = 0: violated by b > 0
        if (b > 0.0 && norm > 0.0) far = std::max(far, b / std::sqrt(norm));
      }
      best = std::min(best, far);
    }
    return best;
  }

  // Whether the parts of pair e cannot collide anywhere in the cell of t's present entries (and
  // the fixed rows; `rows` = rows_of(t)): a guard with both handcuffs present, else
  // meets_interior over all parts.
  bool safe_in(int e, const Tuple& t, const std::vector<ExactCellRow>& rows) {
    const EmbeddedFloorgraph& pe = p_.pairs[e];
    if (pe.obstacle.empty()) return true;
    // A guard whose two handcuffs are present proves it at the price of a table look-up.
    Node n;
    n.tuple = t;
    if (find_guard(e, n) >= 0) return true;
    ++res_.stats.guard_tests;
    return !meets_interior(dimension_, rows, pe.obstacle, [](int index) { return index; });
  }

  std::vector<ExactCellRow> rows_of(const Tuple& t) const {
    std::vector<ExactCellRow> rows = fixed_rows_;
    for (std::size_t q = 0; q < t.size(); ++q) {
      if (t[q] < 0) continue;
      const auto& cell = p_.pairs[q].cells[t[q]];
      rows.insert(rows.end(), cell.begin(), cell.end());
    }
    return rows;
  }

  LinearProgram cell_lp(const Tuple& t) const {
    LinearProgram lp(dimension_);
    for (const ExactCellRow& r : rows_of(t)) lp.add_row_q(r.entries, sense_of(r.type), r.b);
    return lp;
  }

  DoorSystem door_system(const Tuple& t) const {
    DoorSystem d(dimension_, p_.dim, difference_, points_);
    d.add(rows_of(t));
    return d;
  }

  // Feasibility of the current D-node's rows plus the cell's rows, exact either way.
  bool door_open(DoorSystem& lp, const std::vector<ExactCellRow>& cell) {
    const int mark = lp.checkpoint();
    lp.add(cell);
    const bool open = lp.feasible(res_.stats.lp_solves);
    lp.rollback(mark);
    return open;
  }

  bool unbounded(int id) {
    ExactCell cell;
    cell.dimension = dimension_;
    cell.rows = rows_of(nodes_[id].tuple);
    ++res_.stats.unboundedness_tests;
    if (difference_) {
      auto d = test_unboundedness_difference(cell, p_.dim);
      if (!d) throw InternalError("D-graph: a row is not a difference row");
      if (d->verdict == CellVerdict::kEmpty) {
        throw InternalError("D-graph: a D-node reached through an open door is empty");
      }
      if (d->verdict != CellVerdict::kUnbounded) return false;
      res_.direction = d->direction;  // entries in {-1, 0, 1}: doubles
      return goal_met(cell);
    }
    UnboundedResult u = test_unboundedness_exact(cell, {});
    res_.stats.lp_solves += u.stats.lp_solves;
    if (u.verdict == CellVerdict::kEmpty) {
      throw InternalError("D-graph: a D-node reached through an open door is empty");
    }
    if (u.verdict != CellVerdict::kUnbounded) return false;
    res_.direction.assign(dimension_, Q(0));
    for (int c = 0; c < dimension_; ++c) res_.direction[c] = Q(u.direction_exact[c]);
    // The plan is written in doubles: a direction of the same recession cone that is one.
    if (!all_doubles(res_.direction)) {
      if (auto d = double_direction(cell, res_.direction)) res_.direction = std::move(*d);
    }
    return goal_met(cell);
  }

  // With a target part or precedence constraints, an unbounded cell ends the search only when
  // its cone has a direction that takes the parts apart as asked (then res_.direction is one).
  bool goal_met(const ExactCell& cell) {
    if (p_.target < 0 && p_.before.empty()) return true;
    GoalRequest request;
    request.dim = p_.dim;
    request.fixed = p_.fixed;
    request.target = p_.target;
    request.before = p_.before;
    auto d = goal_direction(cell, request, res_.direction, res_.stats.lp_solves);
    if (!d) return false;
    res_.direction = std::move(*d);
    return true;
  }

  // Limits and the progress callback (about every 0.2 s; false from it cancels the search).
  bool over_limit() {
    if (cancelled_) return true;
    const double t = std::chrono::duration<double>(Clock::now() - t0_).count();
    if (opt_.progress && t >= next_report_) {
      next_report_ = t + 0.2;
      res_.stats.seconds = t;
      if (!opt_.progress(res_.stats)) {
        cancelled_ = true;
        return true;
      }
    }
    if (opt_.time_limit > 0.0 && t > opt_.time_limit) return true;
    if (memory_exceeded(opt_)) return true;
    return opt_.max_cells > 0 && res_.stats.cells >= opt_.max_cells;
  }

  DgraphResult limit() {
    res_.status = DgraphResult::Status::kLimit;
    res_.reason = cancelled_                                                 ? "cancelled"
                  : opt_.max_cells > 0 && res_.stats.cells >= opt_.max_cells ? "cell_limit"
                  : memory_limit_hit()                                       ? "memory_limit"
                                                                             : "time_limit";
    return res_;
  }

  // A point of the door cell between two D-nodes, preferring one whose coordinates are doubles
  // on a coarse grid (the plan is written in doubles, as differences of waypoints, and must be
  // exactly the plan that is verified). `prev` is the waypoint before it.
  // nullopt when no such point is found (e.g. the door is a single non-dyadic point) or the door
  // is empty.
  // The waypoints through the door from D-node a into D-node b, starting from `prev` (a point
  // of a's cell): one grid point of the door, or when there is none, one or two grid points just
  // past it (checked with the geometry's exact segment test). nullopt when none is found.
  std::optional<std::vector<QVector>> door_points(const Tuple& a, const Tuple& b,
                                                  const QVector& prev) {
    std::vector<QVector> vertices;
    if (auto d = door_point(a, b, prev, &vertices)) return std::vector<QVector>{std::move(*d)};
    if (!p_.segment_free || vertices.empty()) return std::nullopt;
    // A lower-dimensional door off the grid (a facet between two cells at a non-dyadic offset,
    // as a tolerance or an overlap bound puts it): from a grid point of a's cell just before the
    // door's relative interior (the mean of its vertices found) to a grid point of b's cell just
    // past it.
    QVector mid(dimension_, Q(0));
    for (const QVector& v : vertices) {
      for (int c = 0; c < dimension_; ++c) mid[c] += v[c];
    }
    for (Q& x : mid) x /= Q(static_cast<long>(vertices.size()));
    ExactCell here, next;
    here.dimension = next.dimension = dimension_;
    here.rows = rows_of(a);
    next.rows = rows_of(b);
    res_.stats.lp_solves += 2;
    const auto centre_a = double_point(here, mid);
    const auto centre_b = double_point(next, mid);
    if (!centre_a || !centre_b) return std::nullopt;
    for (int e : {30, 24, 16, 10, 4}) {
      const Q lambda = Q(1) / Q(mpz_class(1) << e);
      QVector pa(dimension_), pb(dimension_);
      for (int v = 0; v < dimension_; ++v) {
        pa[v] = mid[v] + lambda * ((*centre_a)[v] - mid[v]);
        pb[v] = mid[v] + lambda * ((*centre_b)[v] - mid[v]);
      }
      for (int g : {40, 32, 24}) {
        QVector qa = snap_to_grid(pa, g), qb = snap_to_grid(pb, g);
        if (on_grid(qa) && on_grid(qb) && in_cell(here, qa) && in_cell(next, qb) &&
            p_.segment_free(prev, qa) && p_.segment_free(qa, qb)) {
          return std::vector<QVector>{std::move(qa), std::move(qb)};
        }
      }
    }
    return std::nullopt;
  }

  std::optional<QVector> door_point(const Tuple& a, const Tuple& b, const QVector& prev,
                                    std::vector<QVector>* vertices) {
    LinearProgram lp = cell_lp(a);
    const std::vector<ExactCellRow> rows_b = rows_of(b);
    for (const ExactCellRow& r : rows_b) lp.add_row_q(r.entries, sense_of(r.type), r.b);
    std::optional<QVector> exact;
    if (p_.central_waypoints) {
      ++res_.stats.lp_solves;
      std::optional<QVector> w;
      if (lp.confirm_feasible(lp.solve(), w) == LpStatus::kOptimal && w) {
        ExactCell door;
        door.dimension = dimension_;
        door.rows = rows_of(a);
        door.rows.insert(door.rows.end(), rows_b.begin(), rows_b.end());
        if (auto d = grid_point(door, *w, 40, &res_.stats.lp_solves); d && on_grid(*d)) return *d;
        exact = std::move(*w);
      }
    }
    // Objectives: none, then a few deterministic sign patterns (other vertices of the door).
    for (int attempt = 0; attempt < 6; ++attempt) {
      if (attempt > 0) {
        std::vector<double> c(dimension_);
        for (int v = 0; v < dimension_; ++v) c[v] = ((v * 7 + attempt * 3) % 5) - 2.0;
        lp.set_objective(c);
      }
      ++res_.stats.lp_solves;
      std::optional<QVector> w;
      const LpStatus st = lp.confirm_feasible(lp.solve(), w);
      if (st != LpStatus::kOptimal || !w) continue;
      if (all_doubles(*w) && on_grid(*w)) return *w;
      if (vertices != nullptr) vertices->push_back(*w);
      if (!exact) exact = std::move(*w);
    }
    if (!exact) {
      ++res_.stats.lp_solves;
      if (lp.solve_exact() == LpStatus::kOptimal) exact = lp.exact_witness();
    }
    if (!exact) return std::nullopt;
    if (vertices != nullptr && vertices->empty()) vertices->push_back(*exact);
    // No vertex was on the grid. First the most interior grid point of the door cell itself.
    ExactCell door;
    door.dimension = dimension_;
    door.rows = rows_of(a);
    door.rows.insert(door.rows.end(), rows_b.begin(), rows_b.end());
    ++res_.stats.lp_solves;
    if (auto d = double_point(door, *exact); d && on_grid(*d)) return *d;
    // A lower-dimensional door (zero-clearance contacts, facets between cells): a grid point
    // exactly on the door's implicit equalities, by integer linear algebra, checked exactly.
    if (auto d = grid_point(door, *exact, 40, &res_.stats.lp_solves); d && on_grid(*d)) return *d;
    // A lower-dimensional door (a facet between two cells): step just past it into the next
    // D-node's cell, towards that cell's most interior point, onto the grid, and check the
    // motion from the previous waypoint with the geometry's own exact collision test.
    if (p_.segment_free) {
      ExactCell next;
      next.dimension = dimension_;
      next.rows = rows_b;
      ++res_.stats.lp_solves;
      if (auto centre = double_point(next, *exact)) {
        for (int e : {30, 20, 12, 6, 2}) {
          const Q lambda = Q(1) / Q(mpz_class(1) << e);
          QVector p(dimension_);
          for (int v = 0; v < dimension_; ++v) {
            p[v] = (*exact)[v] + lambda * ((*centre)[v] - (*exact)[v]);
          }
          for (int g : {40, 32, 24, 16}) {
            QVector q = snap_to_grid(p, g);
            if (on_grid(q) && in_cell(next, q) && p_.segment_free(prev, q)) return q;
          }
        }
      }
      // A lower-dimensional next cell (a slanted zero-clearance channel cut at a non-dyadic
      // point): a grid point exactly on its implicit equalities, reached straight from `prev`.
      if (auto q = grid_point(next, *exact, 40, &res_.stats.lp_solves);
          q && on_grid(*q) && p_.segment_free(prev, *q)) {
        return q;
      }
    }
    return std::nullopt;
  }

  // The plan to the unbounded D-node `id`: the waypoints along the search tree's path; when a
  // door on it has no grid point, a shortest path over the D-nodes found so far whose every door
  // has one (breadth first, each door's point found from the waypoint before it). false when
  // neither works or the cell's direction has no double form (the search then goes on for
  // another unbounded D-node).
  bool finish(int id) {
    if (!all_doubles(res_.direction)) return false;  // double_direction found none
    std::vector<int> path;
    for (int v = id; v >= 0; v = nodes_[v].pred) path.push_back(v);
    std::reverse(path.begin(), path.end());
    std::vector<QVector> wp(1, QVector(dimension_, Q(0)));
    bool ok = true;
    for (std::size_t a = 1; a < path.size() && ok; ++a) {
      auto d = door_points(nodes_[path[a - 1]].tuple, nodes_[path[a]].tuple, wp.back());
      if (d) {
        for (QVector& x : *d) wp.push_back(std::move(x));
      } else {
        ok = false;
      }
    }
    if (!ok) {
      std::vector<int> from(nodes_.size(), -2);
      std::vector<std::vector<QVector>> at(nodes_.size());  // the waypoints into each D-node
      from[0] = -1;
      at[0] = {QVector(dimension_, Q(0))};
      std::deque<int> queue{0};
      while (!queue.empty() && from[id] == -2) {
        if (over_limit()) return false;
        const int u = queue.front();
        queue.pop_front();
        for (int v : edges_[u]) {
          if (from[v] != -2) continue;
          auto d = door_points(nodes_[u].tuple, nodes_[v].tuple, at[u].back());
          if (!d) continue;
          from[v] = u;
          at[v] = std::move(*d);
          queue.push_back(v);
          if (v == id) break;
        }
      }
      if (from[id] == -2) return false;
      path.clear();
      for (int v = id; v >= 0; v = from[v]) path.push_back(v);
      std::reverse(path.begin(), path.end());
      wp.clear();
      for (int v : path) {
        for (const QVector& x : at[v]) wp.push_back(x);
      }
    }
    res_.waypoints = std::move(wp);
    res_.status = DgraphResult::Status::kSeparable;
    return true;
  }

  const DgraphProblem& p_;
  const QueryOptions& opt_;
  Clock::time_point t0_;
  int dimension_ = 0;
  std::vector<ExactCellRow> fixed_rows_;
  std::vector<Node> nodes_;
  VisitedTuples index_;                  // tuple -> D-node id (5.2)
  std::vector<std::vector<int>> edges_;  // D-graph edges found (doors tested or visited hits)
  std::vector<int> pair_of_;             // parts (a, b) -> pair index
  bool reduce_ = false;
  bool construct_ = false;   // kConstruction (3.4.4.2)
  bool difference_ = false;  // every row a difference row: the graph engine (5.3)
  std::unordered_map<TripleKey, bool, TripleHash> triples_;  // (e, guard, cells) -> guarded
  // With D-node reduction: every D-node's tuple in a trie too, for covering lookups (seen()).
  std::optional<VisitedTuples> cover_;
  static constexpr long kCoverBudget = 4096;  // trie steps per covering lookup
  DgraphResult res_;
  bool unfinished_ = false;  // an unbounded D-node was found but no plan in doubles through it
  bool expand_ = false;      // Query::kExpand: the whole component first, cell tests after
  bool cancelled_ = false;
  double next_report_ = 0.2;

  // The order (3.5.1 A) and its data.
  SearchOrder order_ = SearchOrder::kDepthFirst;
  std::deque<int> list_;                    // depth first, H, H0
  bool points_ = false;                     // H, H0: door tests keep their witnesses
  DoorSystem* door_ = nullptr;              // the door system of the D-node being expanded
  std::vector<double> key_;                 // H, H0: per D-node, the distance ranked
  std::vector<std::vector<double>> entry_;  // H: per D-node, the point the search entered it by
  std::vector<long> counters_;              // counters: per floorgraph node (pair, cell)
  std::vector<int> counter_first_;          // counters: index of each pair's first cell
  std::vector<long> weight_;                // counters: per D-node, its weight at creation
  std::priority_queue<std::pair<long, int>> heap_;  // counters: (-weight, id), largest first
  std::vector<std::vector<int>> buckets_;  // active: open D-nodes by switched pair (+ the first)
  std::vector<char> active_;               // active: per part
  long open_count_ = 0;                    // active: open D-nodes
};

}  // namespace

void time_visited_store(bool on) { store_timing = on; }

VisitedStoreReport take_visited_store_report() {
  const VisitedStoreReport r = store_report;
  store_report = {};
  return r;
}

DgraphResult search_dgraph(const DgraphProblem& problem, const QueryOptions& options,
                           std::chrono::steady_clock::time_point start) {
  Search s(problem, options, start);
  DgraphResult r = s.run();
  store_report.bytes = std::max(store_report.bytes, s.store_bytes());
  return r;
}

QueryStats add_stats(QueryStats a, const QueryStats& b) {
  a.cells += b.cells;
  a.door_tests += b.door_tests;
  a.visited += b.visited;
  a.unboundedness_tests += b.unboundedness_tests;
  a.lp_solves += b.lp_solves;
  a.dnode_entries += b.dnode_entries;
  a.guard_tests += b.guard_tests;
  a.readded += b.readded;
  a.subproblems += b.subproblems;
  a.covered += b.covered;
  return a;
}

std::vector<int> initial_dnode(const DgraphProblem& problem) {
  QueryOptions options;
  options.dnode_reduction = DnodeReduction::kTriples;
  Search s(problem, options, std::chrono::steady_clock::now());
  return s.initial_reduced();
}

}  // namespace tsep::detail
