// The overlap query's pieces (sequence/overlap.hpp): the exact max-min walk, the pair rules of
// the assembly file, and the query on the 3D lock whose groove is too narrow with a tolerance
// that is not dyadic (waypoints through off-grid doors).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "pair_rules.hpp"
#include "sequence/overlap.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep::detail {
namespace {

std::pair<Q, Q> line(long a, long b, long d = 1) { return {Q(a, d), Q(b, d)}; }

TEST(MaxMinOnUnit, ConcaveWalk) {
  // min(t, 1 - t) peaks at 1/2 with 1/2.
  MaxMin m = max_min_on_unit({line(0, 1), line(1, -1)});
  EXPECT_EQ(m.value, Q(1, 2));
  EXPECT_EQ(m.tau, Q(1, 2));
  // Rising everywhere: the end. Falling everywhere: the start.
  m = max_min_on_unit({line(0, 2), line(1, 1)});
  EXPECT_EQ(m.value, Q(2));
  EXPECT_EQ(m.tau, Q(1));
  m = max_min_on_unit({line(3, -1), line(5, -4)});
  EXPECT_EQ(m.value, Q(3));
  EXPECT_EQ(m.tau, Q(0));
  EXPECT_EQ(m.line, 0U);
  // A plateau: min(4t, 1, 4 - 4t) is 1 on [1/4, 3/4]; the walk stops at its first point, on
  // the flat line.
  m = max_min_on_unit({line(0, 4), line(1, 0), line(4, -4)});
  EXPECT_EQ(m.value, Q(1));
  EXPECT_EQ(m.tau, Q(1, 4));
  EXPECT_EQ(m.line, 1U);
  // Several breakpoints: min(10 t - 1, 2 t + 1, 3 - 2 t) = 2 at t = 1/2.
  m = max_min_on_unit({line(-1, 10), line(1, 2), line(3, -2)});
  EXPECT_EQ(m.value, Q(2));
  EXPECT_EQ(m.tau, Q(1, 2));
  // Brute force over a grid never beats it.
  const std::vector<std::pair<Q, Q>> lines{line(-7, 13, 3), line(2, 1, 5), line(9, -11, 4),
                                           line(1, -1, 7), line(5, 3, 2)};
  m = max_min_on_unit(lines);
  for (int k = 0; k <= 1000; ++k) {
    const Q t(k, 1000);
    Q low = lines[0].first + lines[0].second * t;
    for (const auto& [a, b] : lines) low = std::min(low, Q(a + b * t));
    EXPECT_LE(low, m.value);
  }
  Q at = lines[0].first + lines[0].second * m.tau;
  for (const auto& [a, b] : lines) at = std::min(at, Q(a + b * m.tau));
  EXPECT_EQ(at, m.value);
  EXPECT_THROW(max_min_on_unit({}), InternalError);
}

const char* const kPegCover = R"({"format": "tsep-assembly", "version": 1, "dimension": 2,
  "tolerance": 0.001, "parts": [
  {"name": "frame", "fixed": true, "boxes": [[-10, -5, -1, 0], [1, -5, 10, 0], [-1, -5, 1, -2]]},
  {"name": "cover", "fixed": true, "boxes": [[-6, 2.75, 6, 4]]},
  {"name": "P", "boxes": [[-4, 0, 4, 1], [-1, -2, 1, 0]]}],
  "pairs": [{"parts": ["P", "cover"], "tolerance": 0.25}, {"parts": ["frame", "P"],
             "overlap": false}]})";

TEST(PairRules, ParsedAndResolved) {
  const Assembly a = parse_assembly_json(kPegCover);
  ASSERT_EQ(a.pair_rules.size(), 2U);
  EXPECT_EQ(a.pair_rules[0].a, 2);
  EXPECT_EQ(a.pair_rules[0].b, 1);
  EXPECT_EQ(a.pair_rules[0].tolerance, 0.25);
  EXPECT_TRUE(a.pair_rules[0].overlap);
  EXPECT_EQ(a.pair_rules[1].tolerance, -1.0);
  EXPECT_FALSE(a.pair_rules[1].overlap);
  // Pairs (0,1), (0,2), (1,2): the file's tolerance where no rule gives one.
  EXPECT_EQ(pair_tolerances(a, 0.001), (std::vector<double>{0.001, 0.001, 0.25}));
  EXPECT_EQ(pair_overlap_allowed(a), (std::vector<char>{1, 0, 1}));
  // The press fit frees P: separable by a sequence, and the overlap query needs none.
  QueryOptions o;
  o.query = Query::kSequence;
  const QueryResult fit = check_assembly(a, o);
  EXPECT_EQ(fit.verdict, Verdict::kSeparable);
  EXPECT_TRUE(fit.verified);  // the command's test checks the plan independently
  o.query = Query::kOverlap;
  const QueryResult r = check_assembly(a, o);
  EXPECT_EQ(r.verdict, Verdict::kSeparable);
  ASSERT_TRUE(r.overlap);
  EXPECT_TRUE(r.overlap->pairs.empty());
}

TEST(PairRules, BadRulesAreBadInput) {
  const std::string head = R"({"format": "tsep-assembly", "version": 1, "dimension": 2,
    "parts": [{"name": "a", "boxes": [[0, 0, 1, 1]]}, {"name": "b", "boxes": [[2, 0, 3, 1]]}],
    "pairs": )";
  for (const auto& [rules, text] : std::vector<std::pair<std::string, std::string>>{
           {"{}", "must be an array"},
           {"[3]", "must be an object"},
           {R"([{"parts": ["a"]}])", "two part names"},
           {R"([{"parts": ["a", "c"]}])", "no part is named \"c\""},
           {R"([{"parts": ["a", "a"]}])", "two different parts"},
           {R"([{"parts": ["a", "b"], "tolerance": -1}])", ">= 0"},
           {R"([{"parts": ["a", "b"], "overlap": 1}])", "true or false"},
           {R"([{"parts": ["a", "b"], "tolerence": 1}])", "unknown key"}}) {
    try {
      parse_assembly_json(head + rules + "}");
      ADD_FAILURE() << rules << " was accepted";
    } catch (const BadInputError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("pair rule"), std::string::npos) << e.what();
    }
  }
}

// The 3D lock whose groove is 1/4 too narrow, as examples/3d/lock_bolt_3d_narrow.json.
Assembly narrow_lock_3d() {
  Assembly a = read_assembly_file(std::string(TSEP_EXAMPLES_DIR) + "/3d/lock_bolt_3d_narrow.json");
  return a;
}

TEST(Overlap3d, NarrowGrooveNeedsAQuarter) {
  const Assembly a = narrow_lock_3d();
  QueryOptions o;
  o.query = Query::kSequence;
  EXPECT_EQ(check_assembly(a, o).verdict, Verdict::kNotSeparable);
  // Tolerances that are not dyadic put doors off the grid of waypoints: the search still
  // gives a verified plan (it failed with "no plan with waypoints representable in doubles").
  for (double t : {0.15, 0.2, 0.3}) {
    o.tolerance = t;
    const QueryResult r = check_assembly(a, o);
    EXPECT_EQ(r.verdict, Verdict::kSeparable) << t;
    EXPECT_TRUE(r.verified) << t;
  }
  o = QueryOptions{};
  o.query = Query::kOverlap;
  o.max_overlap = 0.5;
  const QueryResult r = check_assembly(a, o);
  EXPECT_EQ(r.verdict, Verdict::kNotSeparable);
  EXPECT_TRUE(r.verified);
  ASSERT_TRUE(r.overlap);
  EXPECT_TRUE(r.overlap->minimal);
  EXPECT_EQ(r.overlap->total, 0.25);
  EXPECT_EQ(r.overlap->least_contact_max, 0.125);
  ASSERT_EQ(r.overlap->pairs.size(), 1U);
  EXPECT_EQ(r.overlap->pairs[0].a, 1);  // lock
  EXPECT_EQ(r.overlap->pairs[0].b, 2);  // bolt
  for (const OverlapFeature& f : r.overlap->pairs[0].features) {
    EXPECT_EQ(f.kind, "box_face");
    EXPECT_EQ(f.points.size(), 4U);
  }
}

// A box as a convex piece (its 8 corners).
ConvexPiece3 box_piece(double x0, double y0, double z0, double x1, double y1, double z1) {
  ConvexPiece3 c;
  for (int k = 0; k < 8; ++k) {
    c.vertices.push_back({k & 1 ? x1 : x0, k & 2 ? y1 : y0, k & 4 ? z1 : z0});
  }
  return c;
}

TEST(Overlap3d, ConvexPiecesNameTheirPieces) {
  // The peg and cover of examples/2d/gen_overlap.py in space, parts as convex pieces: a floor
  // with a pocket 2 deep, a plate whose peg sits in it, a cover that lets it rise by 1.75.
  // Total 1/4 over frame / P and cover / P, and the features are pieces of those parts.
  Assembly a;
  a.dimension = 3;
  auto add = [&](const char* name, bool fixed, std::vector<ConvexPiece3> pieces) {
    Part p;
    p.name = name;
    p.fixed = fixed;
    p.kind = GeometryKind::kConvexPieces;
    p.convex_pieces = std::move(pieces);
    a.parts.push_back(std::move(p));
  };
  add("frame", true,
      {box_piece(-10, -5, -10, -1, 0, 10), box_piece(1, -5, -10, 10, 0, 10),
       box_piece(-1, -5, -10, 1, 0, -1), box_piece(-1, -5, 1, 1, 0, 10),
       box_piece(-1, -5, -1, 1, -2, 1)});
  add("cover", true, {box_piece(-6, 2.75, -6, 6, 4, 6)});
  add("P", false, {box_piece(-4, 0, -4, 4, 1, 4), box_piece(-1, -2, -1, 1, 0, 1)});
  QueryOptions o;
  o.query = Query::kOverlap;
  const QueryResult r = check_assembly(a, o);
  EXPECT_EQ(r.verdict, Verdict::kNotSeparable);
  ASSERT_TRUE(r.overlap);
  EXPECT_TRUE(r.overlap->minimal);
  EXPECT_EQ(r.overlap->total, 0.25);
  EXPECT_EQ(r.overlap->least_contact_max, 0.125);
  ASSERT_FALSE(r.overlap->pairs.empty());
  for (const PairOverlap& p : r.overlap->pairs) {
    EXPECT_EQ(p.b, 2);
    ASSERT_FALSE(p.features.empty());
    for (const OverlapFeature& f : p.features) {
      EXPECT_EQ(f.kind, "piece");
      EXPECT_TRUE(f.part == p.a || f.part == p.b);
      EXPECT_EQ(f.points.size(), 8U);
    }
  }
}

}  // namespace
}  // namespace tsep::detail
