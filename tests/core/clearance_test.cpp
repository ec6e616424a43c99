// Clearance required per pair (PairRule::clearance, docs/overlap.md): the rules as the file
// gives them, the grown pieces (exact Minkowski sums with the cube), and the queries on a peg
// that must pass a neck: separable while the clearance fits the neck's gap, not separable once
// it exceeds it by the smallest step, bad input once the start is closer than the clearance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "cspace/pair_space_2d.hpp"
#include "cspace/pair_space_3d.hpp"
#include "pair_rules.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep::detail {
namespace {

// A fixed frame with a chamber 4 wide and a neck 2.5 wide above it; the peg P (2 wide) sits in
// the chamber, 1 from its walls, floor and the neck's shoulders: 1/4 on each side in the neck.
std::string neck_2d(const std::string& rule) {
  return R"({"format": "tsep-assembly", "version": 1, "dimension": 2, "parts": [
    {"name": "frame", "fixed": true, "boxes": [[-4, -1, 4, 0], [-4, 0, -2, 4], [2, 0, 4, 4],
      [-4, 4, -1.25, 6], [1.25, 4, 4, 6]]},
    {"name": "P", "boxes": [[-1, 1, 1, 3]]}], "pairs": [)" +
         rule + "]}";
}

// The same in 3D: a square chamber 4 x 4, a square neck 2.5 x 2.5, a peg 2 x 2 x 2.
std::string neck_3d(const std::string& rule) {
  return R"({"format": "tsep-assembly", "version": 1, "dimension": 3, "parts": [
    {"name": "frame", "fixed": true, "boxes": [[-4, -4, -1, 4, 4, 0], [-4, -4, 0, -2, 4, 4],
      [2, -4, 0, 4, 4, 4], [-2, -4, 0, 2, -2, 4], [-2, 2, 0, 2, 4, 4],
      [-4, -4, 4, -1.25, 4, 6], [1.25, -4, 4, 4, 4, 6], [-1.25, -4, 4, 1.25, -1.25, 6],
      [-1.25, 1.25, 4, 1.25, 4, 6]]},
    {"name": "P", "boxes": [[-1, -1, 1, 1, 1, 3]]}], "pairs": [)" +
         rule + "]}";
}

std::string clearance_rule(double c) {
  char text[96];
  std::snprintf(text, sizeof text, R"({"parts": ["P", "frame"], "clearance": %.17g})", c);
  return text;
}

TEST(Clearance, ParsedAndResolved) {
  const Assembly a = parse_assembly_json(neck_2d(clearance_rule(0.25)));
  ASSERT_EQ(a.pair_rules.size(), 1U);
  EXPECT_EQ(a.pair_rules[0].clearance, 0.25);
  EXPECT_LT(a.pair_rules[0].tolerance, 0.0);
  // The pair has no contact tolerance, whatever the query's, and never overlaps.
  EXPECT_EQ(pair_tolerances(a, 0.125), std::vector<double>{0.0});
  EXPECT_EQ(pair_overlap_allowed(a), std::vector<char>{0});
  EXPECT_EQ(pair_clearances(a), std::vector<double>{0.25});
  // No clearance anywhere: empty.
  EXPECT_TRUE(pair_clearances(parse_assembly_json(neck_2d(R"({"parts": ["P", "frame"],
    "tolerance": 0.5})")))
                  .empty());
  // The last rule of a pair counts.
  Assembly twice = a;
  twice.pair_rules.push_back({0, 1, 0.125, true, 0.0});
  EXPECT_TRUE(pair_clearances(twice).empty());
  EXPECT_EQ(pair_tolerances(twice, 0.0), std::vector<double>{0.125});
}

TEST(Clearance, BadRulesAreBadInput) {
  for (const auto& [rule, text] : std::vector<std::pair<std::string, std::string>>{
           {R"({"parts": ["P", "frame"], "clearance": 0})", "must be > 0"},
           {R"({"parts": ["P", "frame"], "clearance": -1})", "must be > 0"},
           {R"({"parts": ["P", "frame"], "clearance": "1"})", "clearance"},
           {R"({"parts": ["P", "frame"], "clearance": 1, "tolerance": 0})", "no \"tolerance\""},
           {R"({"parts": ["P", "frame"], "clearance": 1, "overlap": false})", "no \"overlap\""}}) {
    try {
      parse_assembly_json(neck_2d(rule));
      ADD_FAILURE() << rule << " was accepted";
    } catch (const BadInputError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("pair rule 0"), std::string::npos) << e.what();
    }
  }
  // Rules made by the library's users are checked when resolved.
  Assembly a = parse_assembly_json(neck_2d(clearance_rule(0.25)));
  a.pair_rules[0].tolerance = 0.5;
  EXPECT_THROW(pair_clearances(a), BadInputError);
  a.pair_rules[0].tolerance = -1.0;
  a.pair_rules[0].clearance = std::nan("");
  EXPECT_THROW(pair_clearances(a), BadInputError);
}

TEST(Clearance, GrownPiecesAreMinkowskiSums) {
  // A right triangle grown by the square [-1/4, 1/4]^2: its legs merge with the square's
  // bottom and left edges, the square's right and top edges stay, and the hypotenuse between
  // them: a pentagon.
  const Q h(1, 4);
  const ConvexPolygon2 tri{{{Q(0), Q(0)}, {Q(2), Q(0)}, {Q(0), Q(2)}}};
  const std::vector<ConvexPolygon2> grown = grow_pieces_2d({tri}, 0.25);
  ASSERT_EQ(grown.size(), 1U);
  // Its vertices are the extreme points of {v + s : v vertex, s corner of the square}.
  const std::vector<QPoint2> want{
      {-h, -h}, {Q(2) + h, -h}, {Q(2) + h, h}, {h, Q(2) + h}, {-h, Q(2) + h}};
  ASSERT_EQ(grown[0].vertices.size(), want.size());
  for (const QPoint2& w : want) {
    bool found = false;
    for (const QPoint2& v : grown[0].vertices) found = found || (v.x == w.x && v.y == w.y);
    EXPECT_TRUE(found) << to_double(w.x) << ", " << to_double(w.y);
  }
  EXPECT_THROW(grow_pieces_2d({tri}, 0.0), BadInputError);
  EXPECT_THROW(grow_pieces_2d({tri}, HUGE_VAL), BadInputError);

  // A box grows to the box; a tetrahedron to the hull of its 4 x 8 corner points.
  ConvexPolyhedron3 box;
  for (int c = 0; c < 8; ++c) box.vertices.push_back({Q(c & 1), Q((c >> 1) & 1), Q((c >> 2) & 1)});
  box.normals = {{Q(-1), Q(0), Q(0)}, {Q(0), Q(-1), Q(0)}, {Q(0), Q(0), Q(-1)},
                 {Q(0), Q(0), Q(1)},  {Q(0), Q(1), Q(0)},  {Q(1), Q(0), Q(0)}};
  box.offsets = {Q(0), Q(0), Q(0), Q(1), Q(1), Q(1)};
  const std::vector<ConvexPolyhedron3> big = grow_pieces_3d({box}, 0.25);
  ASSERT_EQ(big.size(), 1U);
  EXPECT_EQ(big[0].vertices.size(), 8U);
  EXPECT_EQ(big[0].normals.size(), 6U);
  for (const Q& c : big[0].offsets) EXPECT_TRUE(c == Q(5, 4) || c == h);
  const auto tet = convex_hull_3d(
      {{Q(0), Q(0), Q(0)}, {Q(1), Q(0), Q(0)}, {Q(0), Q(1), Q(0)}, {Q(0), Q(0), Q(1)}});
  ASSERT_TRUE(tet);
  const ConvexPolyhedron3 grown_tet = grow_pieces_3d({*tet}, 0.25)[0];
  // Every point v + s lies in it; the piece's own facets moved out by h |n|_1.
  for (const QPoint3& v : tet->vertices) {
    for (int c = 0; c < 8; ++c) {
      const QPoint3 p{v.x + (c & 1 ? h : -h), v.y + (c & 2 ? h : -h), v.z + (c & 4 ? h : -h)};
      for (std::size_t f = 0; f < grown_tet.normals.size(); ++f) {
        const QPoint3& n = grown_tet.normals[f];
        EXPECT_LE(Q(n.x * p.x + n.y * p.y + n.z * p.z), grown_tet.offsets[f]);
      }
    }
  }
  // The slanted facet x + y + z <= 1 becomes x + y + z <= 1 + 3/4.
  bool slanted = false;
  for (std::size_t f = 0; f < grown_tet.normals.size(); ++f) {
    const QPoint3& n = grown_tet.normals[f];
    if (n.x == n.y && n.y == n.z && sgn(n.x) > 0) {
      slanted = true;
      EXPECT_EQ(grown_tet.offsets[f] / n.x, Q(7, 4));
    }
  }
  EXPECT_TRUE(slanted);
}

QueryResult run(const std::string& doc, Query q) {
  QueryOptions o;
  o.query = q;
  return check_assembly(parse_assembly_json(doc), o);
}

TEST(Clearance, NeckDecidesExactly) {
  const double just_over = 0.25 + std::ldexp(1.0, -20);
  for (const bool three : {false, true}) {
    auto doc = [&](double c) {
      return three ? neck_3d(clearance_rule(c)) : neck_2d(clearance_rule(c));
    };
    SCOPED_TRACE(three ? "3D" : "2D");
    for (const Query q : {Query::kSequence, Query::kDisassemble}) {
      // The gap in the neck is 1/4: a clearance of 1/4 lets P touch the grown walls.
      for (const double c : {0.125, 0.25}) {
        const QueryResult r = run(doc(c), q);
        EXPECT_EQ(r.verdict, Verdict::kSeparable) << c;
        EXPECT_TRUE(r.verified) << c;
      }
      EXPECT_EQ(run(doc(just_over), q).verdict, Verdict::kNotSeparable);
      // P rests 1 from the chamber's walls: a clearance of 1 is kept at the start, stuck.
      EXPECT_EQ(run(doc(1.0), q).verdict, Verdict::kNotSeparable);
    }
    // One-shot queries see the grown walls as well: straight up needs the same 1/4.
    EXPECT_EQ(run(doc(0.25), Query::kSingle).verdict, Verdict::kSeparable);
    EXPECT_EQ(run(doc(just_over), Query::kSingle).verdict, Verdict::kNotSeparable);
    // The overlap query never relaxes a clearance pair: the first search is the proof.
    const QueryResult ov = run(doc(just_over), Query::kOverlap);
    EXPECT_EQ(ov.verdict, Verdict::kNotSeparable);
    ASSERT_TRUE(ov.overlap);
    EXPECT_FALSE(ov.overlap->found);
    EXPECT_EQ(ov.overlap->searches, 1);
    // Closer than the clearance at the start: bad input, named.
    try {
      run(doc(1.5), Query::kSequence);
      ADD_FAILURE() << "a start closer than the clearance was accepted";
    } catch (const BadInputError& e) {
      EXPECT_NE(std::string(e.what()).find("closer than their clearance"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("\"frame\" and \"P\""), std::string::npos) << e.what();
    }
  }
}

TEST(Clearance, PlanKeepsTheClearance) {
  // With clearance 1/8 P may leave the neck's middle line by 1/8 at most: the 2D sequence
  // query's plan, checked step by step against the frame grown from the pieces written out here
  // (the command's test checks it with the independent checker, tests/tools/plan_check_2d.py).
  const Assembly a = parse_assembly_json(neck_2d(clearance_rule(0.125)));
  QueryOptions o;
  o.query = Query::kSequence;
  const QueryResult r = check_assembly(a, o);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  const std::vector<ConvexPolygon2> frame = {
      {{{Q(-4), Q(-1)}, {Q(4), Q(-1)}, {Q(4), Q(0)}, {Q(-4), Q(0)}}},
      {{{Q(-4), Q(0)}, {Q(-2), Q(0)}, {Q(-2), Q(4)}, {Q(-4), Q(4)}}},
      {{{Q(2), Q(0)}, {Q(4), Q(0)}, {Q(4), Q(4)}, {Q(2), Q(4)}}},
      {{{Q(-4), Q(4)}, {Q(-5, 4), Q(4)}, {Q(-5, 4), Q(6)}, {Q(-4), Q(6)}}},
      {{{Q(5, 4), Q(4)}, {Q(4), Q(4)}, {Q(4), Q(6)}, {Q(5, 4), Q(6)}}}};
  const std::vector<ConvexPolygon2> peg = {
      {{{Q(-1), Q(1)}, {Q(1), Q(1)}, {Q(1), Q(3)}, {Q(-1), Q(3)}}}};
  // Part order: frame 0, P 1; x = p_P - p_frame against P_frame grown (+) (-P).
  const PairSpace2 grown = build_pair_space_2d(1, 0, peg, frame, 0.0, false, 0.125);
  QPoint2 at{Q(0), Q(0)};
  for (const PlanStep& step : r.plan.steps) {
    QPoint2 to = at;
    for (const Move& m : step.moves) {
      if (m.part == 1) {
        to = {at.x + to_rational(m.translation[0]), at.y + to_rational(m.translation[1])};
      }
    }
    EXPECT_TRUE(segment_avoids_obstacle(grown.obstacle, at, to, 0.0));
    at = to;
  }
  // Out of the neck at the end (y beyond its top: 6 - 1 = 5 above the start).
  EXPECT_GE(at.y, Q(5));
}

}  // namespace
}  // namespace tsep::detail
