// Queries on assemblies and their results (CONTRACT.md sections 3 and 4).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tsep/assembly.hpp"

namespace tsep {

enum class Query { kSingle, kOneshot, kSequence, kDisassemble, kExpand, kOverlap };
enum class Verdict { kSeparable, kNotSeparable, kUndecided };

struct Move {
  int part = -1;                    // index into Assembly::parts
  std::vector<double> translation;  // dimension entries
};

// One straight simultaneous motion: every listed part translates by its vector, the others
// rest.
struct PlanStep {
  std::vector<Move> moves;
};

struct Plan {
  std::vector<PlanStep> steps;
};

struct QueryStats {
  long cells = 0;       // D-nodes in the search tree (T)
  long door_tests = 0;  // D
  long visited = 0;     // V
  long unboundedness_tests = 0;
  long lp_solves = 0;
  double seconds = 0.0;
  // oneshot: pairs whose separating set is not convex (disjunctions of ONESHOT, the initially
  // separated pairs) and how many of them are left after the base-cell reduction (2.2.4).
  long disjunctions = 0;
  long disjunctions_left = 0;
  // sequence: floorgraph entries kept by the D-node reduction, summed over the D-nodes created
  // (divided by cells: the mean size of a reduced D-node; pairs * cells without reduction), and
  // the guard tests decided by LPs (the rest were table look-ups), and the eliminated entries
  // that had to come back after a switch.
  long dnode_entries = 0;
  long guard_tests = 0;
  long readded = 0;
  // sequence: searches run on parts of the assembly by the decoupling of independent
  // subproblems (3.5.3); 0 when the assembly was searched as one.
  long subproblems = 0;
  // sequence with D-node reduction: candidates counted as visited (V) because a stored reduced
  // D-node's cell contains theirs (covering lookups), not only an equal tuple.
  long covered = 0;
};

// D-node reduction of the sequence search (3.4.4): none (the basic algorithm of Table 3.1) or
// triple-based guards with dynamic verification (Table 3.3, 3.4.4.1); auto: triples unless the
// difference-constraint engine applies (measured in docs/bench-sequence.md).
enum class DnodeReduction {
  kAuto,
  kNone,
  kTriples,
  // Construction (3.4.4.2): the first D-node built around the initial placement in CH order
  // (a pair gets its cell only when the cell built so far does not keep it apart, an exact LP
  // over all parts); after a switch, every eliminated entry that the new cell no longer keeps
  // apart comes back (one such LP per eliminated entry and successor).
  kConstruction,
};

// The order in which the sequence search expands its open D-nodes (3.5.1 A). Every order
// expands the same reachable component (each D-node created is expanded once, all its
// successors are tried), so verdicts never depend on it; only the counts and the plan found do.
enum class SearchOrder {
  kDepthFirst,   // the new successors first, in the order found (Table 3.1)
  kNearCurrent,  // H: the successors first, the largest step first (the distance from the
                 // point where the search entered the D-node to the door point of the successor)
  kNearInitial,  // H0: the successors first, the door point farthest from the initial
                 // placement first (Table 6.2, row S9)
  kCounters,     // floorgraph-node counters (3.5.1, 3.5.3): the open D-node of smallest weight
  kActiveParts,  // minimise the set of active parts (3.5.1): prefer switches between active parts
};
// The visited store of the sequence search (5.2): a hash table of packed tuples, or a trie.
enum class VisitedStore { kHash, kTrie };

// Names: "depth_first", "h", "h0", "counters", "active"; "hash", "trie". The parsers return
// nullopt for other names.
const char* to_string(SearchOrder o);
const char* to_string(VisitedStore v);
std::optional<SearchOrder> search_order_from_string(const std::string& name);
std::optional<VisitedStore> visited_store_from_string(const std::string& name);

struct QueryOptions {
  Query query = Query::kDisassemble;
  double tolerance = -1.0;  // < 0: the assembly's own
  double time_limit = 0.0;  // seconds; 0 = none
  long max_cells = 0;       // 0 = none
  // Bytes of resident memory of the whole process; 0 = none. Checked where the time limit is:
  // past it the query ends undecided, reason "memory_limit".
  long long max_memory = 0;
  std::vector<int> extra_fixed;  // parts held still in addition to the file's
  int target = -1;               // --target: only this part must come free
  // --before A:B (sequence, disassemble, expand): B may leave the group of the fixed parts
  // (without fixed parts: of the first part) only when A leaves it too, in a group of its own
  // (docs/sequence.md). Pairs of part indices (A, B), A != B.
  std::vector<std::pair<int, int>> before;
  bool min_hands = false;  // oneshot: fewest distinct non-zero velocities
  bool reduction = true;   // oneshot: base-cell reduction of the disjunctions (2.2.4)
  DnodeReduction dnode_reduction = DnodeReduction::kAuto;  // sequence, disassemble, expand
  SearchOrder order = SearchOrder::kDepthFirst;            // sequence, disassemble, expand
  VisitedStore visited = VisitedStore::kHash;              // sequence, disassemble, expand
  // sequence: door and cell tests by graph algorithms when every row is a difference row
  // (axis-parallel parts, 5.3); false: always the simplex (for comparison).
  bool difference_constraints = true;
  // sequence: split the search at a part that separates the others in the reduced initial
  // D-node (independent subproblems, 3.5.3); false: one search over all parts (for comparison).
  bool decouple = true;
  // sequence with D-node reduction: a candidate whose cell a visited reduced D-node contains
  // counts as visited (a trie lookup through the wildcards); false: equal tuples only (for
  // comparison, bench/sequence).
  bool cover = true;
  // sequence in 3D, parts made of boxes with integer corners (voxel puzzles): first a
  // breadth-first search over integer placements with unit axis moves of groups (BurrTools' move
  // model); a plan found there is the answer (verified exactly), otherwise the exact search runs.
  // false: the exact search only (for comparison).
  bool grid_search = true;
  // sequence, disassemble, expand, oneshot: at most this many moving groups (distinct non-zero
  // translations) in every plan step; 0 = no bound. sequence plans are rewritten as staircases
  // of chunks of groups; when none is found, not_separable if no motion within the bound can
  // start (the contacts at the initial placement), else undecided "group_bound"; the search's
  // not_separable stays a proof; oneshot asks for the fewest hands and is not_separable when
  // they exceed the bound (docs/sequence.md).
  int max_groups = 0;
  // overlap: the largest overlap (penetration depth, in the assembly's units) any pair may be
  // given; < 0: 5 % of the largest extent of the assembly's bounding box (docs/overlap.md).
  double max_overlap = -1.0;
  bool branch_and_bound = true;  // oneshot: false = test every cell of the disjunctive normal
                                 // form (the naive approach, for benchmarks only)
  // Called about every 0.2 s by long searches with the statistics so far (seconds set);
  // returning false cancels the query (verdict undecided, reason "cancelled").
  std::function<bool(const QueryStats&)> progress;
};

// One node of a complete disassembly (query disassemble): a group of parts, the sequence
// query's answer for it alone, from the placement its parent's plan left it in, and the groups
// it falls into, each disassembled in turn (children, in the order of `groups`). A single part
// is a separable leaf without a plan; a stuck group a not_separable leaf (no plan). Parts are
// indices into Assembly::parts; plans act on this node's parts only (the other groups are
// apart: moved on along their parent's last step first).
struct DisassemblyNode {
  std::vector<int> parts;
  Verdict verdict = Verdict::kUndecided;
  std::string reason;  // "" or time_limit / cell_limit / cancelled / group_bound
  std::vector<std::vector<int>> groups;
  Plan plan;
  std::vector<DisassemblyNode> children;
};

// What blocks what along the axes (3D): a part and, for each of +x, -x, +y, -y, +z, -z in that
// order, the parts that block its straight motion out for ever that way, the others resting
// where the group stands (part indices; empty: free that way).
struct AxisBlocking {
  int part = -1;
  std::array<std::vector<int>, 6> blockers;
};

// A piece of a part's boundary that lies inside the other part of a pair where the overlap
// query's plan is deepest: in 2D an edge (index over the part's rings after normalisation: each
// region's outer ring, then its holes), in 3D a triangle of its mesh, a face of one of its
// boxes (6 * box + face, faces -x, +x, -y, +y, -z, +z) or one of its convex pieces. `points`:
// the edge's or triangle's vertices (the box face's corners) in the part's coordinates.
struct OverlapFeature {
  int part = -1;
  std::string kind;  // "edge", "triangle", "box_face", "piece"
  int index = -1;
  // A triangle of a part read from a STEP or BREP file: its B-rep face (CadSource::
  // triangle_faces, from 1); -1 otherwise.
  int face = -1;
  std::vector<std::vector<double>> points;
};

// A contact that the overlap query's plan penetrates: a facet plane of the pair's
// configuration obstacle (a face of one part against a vertex or edge of the other), given by
// its outward unit normal in the relative position p_a - p_b (moving part a along it backs out
// of the contact), with the greatest depth reached and the step of it.
struct OverlapContact {
  double depth = 0.0;
  int step = -1;
  std::vector<double> direction;
};

// A pair that the overlap query's plan lets overlap beyond its contact tolerance.
struct PairOverlap {
  int a = -1, b = -1;  // part indices, a < b
  // The sum of its contacts' depths (how far the parts' features would have to be cut back in
  // all for this motion), in the assembly's units.
  double amount = 0.0;
  int step = -1;  // the plan step where the pair is deepest
  std::vector<OverlapContact> contacts;
  std::vector<OverlapFeature> features;  // at the deepest placement, at most 20 per part
};

struct OverlapSummary {
  double bound = 0.0;  // the largest contact depth allowed (QueryOptions::max_overlap, resolved)
  bool found = false;  // a plan within the bound was found (else the sums are 0)
  double total = 0.0;  // sum of the pairs' amounts
  double max = 0.0;    // the largest pair amount
  double contact_max = 0.0;  // the deepest contact of the plan
  // The least depth every contact can be kept within (the plan may go deeper at one contact to
  // need less in all): a plan within it was found, and none within `lower` (a search proves
  // it). The depths searched are multiples of `resolution` (2^-30 of the bound's binary order);
  // minimal when lower is least_contact_max rounded up to that grid less one step: the least
  // possible depth is then in (lower, least_contact_max].
  double least_contact_max = 0.0;
  double lower = 0.0;
  double resolution = 0.0;
  bool minimal = false;
  long searches = 0;  // sequence searches run
  std::vector<PairOverlap> pairs;
};

struct QueryResult {
  Query query = Query::kDisassemble;
  Verdict verdict = Verdict::kUndecided;
  std::string reason;                    // "" or time_limit / cell_limit / cancelled / group_bound
  std::vector<std::vector<int>> groups;  // part indices
  Plan plan;
  std::vector<std::vector<double>> velocities;  // oneshot/single: one per part (else empty)
  int hands = -1;                               // -1: none
  int hands_minimal = -1;  // min_hands: 1 hands is the proven minimum, 0 a limit stopped the proof
  bool verified = false;
  QueryStats stats;
  // disassemble: the tree (its root is the whole assembly; groups and plan above are the
  // root's). verdict: separable when every leaf is a single part, not_separable when some
  // group is stuck (a proof: a subassembly interlocked on its own stays so among more parts),
  // else undecided. stats: the sums over the tree.
  std::optional<DisassemblyNode> disassembly;
  // 3D single, sequence and disassemble answers other than separable: for every part of the
  // group that stayed together (the whole assembly; for disassemble the first stuck or
  // undecided group of the tree, `axis_blocking_group`), what blocks it along each axis
  // direction. Not part of the tsep-result document; the report shows it.
  std::vector<AxisBlocking> axis_blocking;
  std::vector<int> axis_blocking_group;
  // overlap: the overlap the plan needs (CONTRACT.md section 4, "overlap").
  std::optional<OverlapSummary> overlap;
};

const char* to_string(Query q);
const char* to_string(Verdict v);

// Runs the query on the assembly (normalized first). Every plan returned has passed an
// independent exact verification (verified = true). Throws BadInputError for invalid geometry
// or an overlapping initial placement, UnsupportedError for a query or dimension not yet
// available, std::invalid_argument for option values out of range.
QueryResult check_assembly(const Assembly& assembly, const QueryOptions& options);

// An SVG picture of a 2D assembly and its plan: the initial placement with a velocity arrow per
// moving part, then a snapshot after each step (the last one part-way along its motion).
std::string plan_svg_2d(const Assembly& assembly, const QueryResult& result);

// The tsep-result document of CONTRACT.md section 4 (one line; doubles round-trip).
std::string result_json(const Assembly& assembly, const QueryResult& result);

}  // namespace tsep
