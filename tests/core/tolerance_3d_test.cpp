// 3D queries with a contact tolerance: parts may overlap by up to the tolerance per pair of
// convex pieces (every obstacle piece relaxed on its own). Pegs too wide for their holes,
// an octagonal peg in an octagonal hole rotated by 22.5 degrees, thin plates whose obstacle
// vanishes, and the box fast paths; every separable answer's plan is checked (its moves, its
// verification, and here again with the library's verification of a scene built on its own).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "exact/rational.hpp"
#include "geometry/convex_pieces_3d.hpp"
#include "sequence/scene_3d.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

using detail::Q;
using Poly = std::vector<std::array<double, 2>>;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A convex piece: the prism over a polygon, z in [z0, z1], as JSON.
std::string prism(const Poly& poly, double z0, double z1) {
  std::string s = R"({"vertices": [)";
  bool first = true;
  for (double z : {z0, z1}) {
    for (const auto& [x, y] : poly) {
      s += (first ? "[" : ", [") + num(x) + ", " + num(y) + ", " + num(z) + "]";
      first = false;
    }
  }
  return s + "]}";
}

std::string part(const std::string& name, const std::vector<std::string>& pieces, bool fixed) {
  std::string s = R"({"name": ")" + name + R"(", )" + (fixed ? R"("fixed": true, )" : "") +
                  R"("convex_pieces": [)";
  for (std::size_t k = 0; k < pieces.size(); ++k) s += (k ? ", " : "") + pieces[k];
  return s + "]}";
}

Assembly parse(const std::vector<std::string>& parts, double tolerance = 0.0) {
  std::string s = R"({"format": "tsep-assembly", "version": 1, "dimension": 3, "tolerance": )" +
                  num(tolerance) + R"(, "parts": [)";
  for (std::size_t k = 0; k < parts.size(); ++k) s += (k ? ", " : "") + parts[k];
  return parse_assembly_json(s + "]}");
}

QueryResult run(const Assembly& a, Query q, double tol) {
  QueryOptions o;
  o.query = q;
  o.tolerance = tol;
  return check_assembly(a, o);
}

// A separable answer with a plan, verified again by a scene of its own built with the tolerance.
void expect_verified(const Assembly& a, const QueryResult& r, double tol, const std::string& what) {
  ASSERT_EQ(r.verdict, Verdict::kSeparable) << what;
  EXPECT_TRUE(r.verified) << what;
  ASSERT_FALSE(r.plan.steps.empty()) << what;
  Assembly n = a;
  normalize_assembly(n);
  QueryOptions o;
  o.tolerance = tol;
  const detail::Scene3 scene = detail::build_scene_3d(n, o);
  EXPECT_EQ(detail::verify_plan_3d(scene, r), "") << what;
}

// Only part `p` moves in the plan, and every one of its moves is along the z axis.
void expect_axis_moves(const QueryResult& r, int p, const std::string& what) {
  for (const PlanStep& step : r.plan.steps) {
    for (const Move& m : step.moves) {
      EXPECT_EQ(m.part, p) << what;
      ASSERT_EQ(m.translation.size(), 3u);
      EXPECT_EQ(m.translation[0], 0.0) << what;
      EXPECT_EQ(m.translation[1], 0.0) << what;
      EXPECT_NE(m.translation[2], 0.0) << what;
    }
  }
}

std::string bad_input(const Assembly& a, Query q, double tol) {
  try {
    run(a, q, tol);
  } catch (const BadInputError& e) {
    return e.what();
  }
  return "";
}

const double kE = std::ldexp(1.0, -10);

// The mitred frame around the hole [1, 2]^2 (outer [0, 3]^2, z in [0, 2]), optionally with a
// floor under the hole (a blind hole), and the peg [1 - e, 2 + e]^2 over [z0, z1]: 2^-10 too
// wide on each side.
std::string frame(bool blind) {
  std::vector<std::string> pieces{
      prism({{0, 0}, {3, 0}, {2, 1}, {1, 1}}, 0, 2), prism({{3, 0}, {3, 3}, {2, 2}, {2, 1}}, 0, 2),
      prism({{3, 3}, {0, 3}, {1, 2}, {2, 2}}, 0, 2), prism({{0, 3}, {0, 0}, {1, 1}, {1, 2}}, 0, 2)};
  if (blind) pieces.push_back(prism({{0, 0}, {3, 0}, {3, 3}, {0, 3}}, -1, 0));
  return part("frame", pieces, true);
}
std::string peg(double z0, double z1) {
  return part(
      "peg",
      {prism({{1 - kE, 1 - kE}, {2 + kE, 1 - kE}, {2 + kE, 2 + kE}, {1 - kE, 2 + kE}}, z0, z1)},
      false);
}

TEST(Tolerance3d, APegTooWideForAThroughHole) {
  const Assembly a = parse({frame(false), peg(-1, 3)});
  // Overlapping by 2^-10: bad input without a tolerance or with half of it.
  EXPECT_NE(bad_input(a, Query::kSingle, 0.0).find(R"("frame" and "peg" by 0.000976562 mm)"),
            std::string::npos)
      << bad_input(a, Query::kSingle, 0.0);
  EXPECT_NE(bad_input(a, Query::kSequence, kE / 2).find("beyond the tolerance"), std::string::npos);
  // At tol = 2^-10 the relaxed walls touch the peg: it leaves along the axis only, either way.
  for (Query q : {Query::kSingle, Query::kOneshot, Query::kSequence}) {
    const QueryResult r = run(a, q, kE);
    expect_verified(a, r, kE, to_string(q));
    expect_axis_moves(r, 1, to_string(q));
    EXPECT_EQ(r.groups.size(), 2u);
  }
  // The file's own tolerance does the same; disassemble and expand too.
  const Assembly own = parse({frame(false), peg(-1, 3)}, kE);
  for (Query q : {Query::kDisassemble, Query::kExpand, Query::kSingle}) {
    const QueryResult r = run(own, q, -1.0);
    expect_verified(own, r, kE, to_string(q));
    expect_axis_moves(r, 1, to_string(q));
  }
  // At 2^-9 there is room: still separable, plans verified.
  for (Query q : {Query::kSingle, Query::kSequence}) {
    expect_verified(a, run(a, q, 2 * kE), 2 * kE, to_string(q));
  }
}

// The same frame as one closed mesh (a block [0, 3]^2 x [0, 2] with the square hole [1, 2]^2
// through it: genus one, decomposed into convex pieces by CGAL), outward triangles.
std::string mesh_frame() {
  const double o[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}},
               in[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  std::string v;
  for (const auto* ring : {o, in}) {
    for (double z : {0.0, 2.0}) {
      for (int k = 0; k < 4; ++k) {
        v += (v.empty() ? "[" : ", [") + num(ring[k][0]) + ", " + num(ring[k][1]) + ", " + num(z) +
             "]";
      }
    }
  }
  // Vertices: outer bottom 0-3, outer top 4-7, inner bottom 8-11, inner top 12-15.
  std::vector<std::array<int, 3>> t;
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    t.push_back({4 + k, 4 + n, 12 + n});  // top ring, +z
    t.push_back({4 + k, 12 + n, 12 + k});
    t.push_back({k, 8 + n, n});  // bottom ring, -z
    t.push_back({k, 8 + k, 8 + n});
    t.push_back({k, n, 4 + n});  // outer wall
    t.push_back({k, 4 + n, 4 + k});
    t.push_back({8 + k, 12 + n, 8 + n});  // inner wall, facing the hole
    t.push_back({8 + k, 12 + k, 12 + n});
  }
  std::string tri;
  for (const auto& [a, b, c] : t) {
    tri += (tri.empty() ? "[" : ", [") + std::to_string(a) + ", " + std::to_string(b) + ", " +
           std::to_string(c) + "]";
  }
  return R"({"name": "frame", "fixed": true, "mesh": {"vertices": [)" + v + R"(], "triangles": [)" +
         tri + "]}}";
}

TEST(Tolerance3d, APegTooWideForAMeshHole) {
  const Assembly a = parse({mesh_frame(), peg(-1, 3)});
  const std::size_t pieces = detail::convex_pieces_3d(a.parts[0]).size();
  EXPECT_GE(pieces, 4u);  // a frame needs four convex pieces at least
  std::printf("[ pieces ] mesh frame: %zu\n", pieces);
  EXPECT_NE(bad_input(a, Query::kSingle, kE / 2).find(R"("frame" and "peg" by 0.000976562 mm)"),
            std::string::npos)
      << bad_input(a, Query::kSingle, kE / 2);
  for (Query q : {Query::kSingle, Query::kSequence}) {
    const QueryResult r = run(a, q, kE);
    expect_verified(a, r, kE, to_string(q));
    expect_axis_moves(r, 1, to_string(q));
  }
}

TEST(Tolerance3d, APegTooWideForABlindHoleLeavesUpwardsOnly) {
  const Assembly a = parse({frame(true), peg(0, 3)});
  EXPECT_FALSE(bad_input(a, Query::kSingle, 0.0).empty());
  for (Query q : {Query::kSingle, Query::kOneshot, Query::kSequence, Query::kDisassemble}) {
    const QueryResult r = run(a, q, kE);
    expect_verified(a, r, kE, to_string(q));
    expect_axis_moves(r, 1, to_string(q));
    EXPECT_GT(r.plan.steps.back().moves.front().translation[2], 0.0) << to_string(q);
  }
  // Under a fixed lid resting on the peg (z = 3) the peg is trapped, with or without room.
  const std::string lid = part("lid", {prism({{0, 0}, {3, 0}, {3, 3}, {0, 3}}, 3, 4)}, true);
  const Assembly closed = parse({frame(true), peg(0, 3), lid});
  for (double tol : {kE, 2 * kE}) {
    for (Query q : {Query::kSingle, Query::kOneshot, Query::kSequence}) {
      const QueryResult r = run(closed, q, tol);
      EXPECT_EQ(r.verdict, Verdict::kNotSeparable) << to_string(q) << " " << tol;
      EXPECT_TRUE(r.plan.steps.empty());
    }
  }
}

// An octagonal prism peg (radius 1, vertices at multiples of 45 degrees) in an octagonal hole
// rotated by 22.5 degrees, both inscribed in the unit circle: each peg vertex pokes through the
// middle of a hole edge by the sagitta 1 - cos(22.5 deg). The block around the hole is eight
// convex prisms, one per sector between the rays through the hole's vertices. `grid`: every
// coordinate rounded to a multiple of 2^-10 (small integer facet normals: the floorgraphs of the
// sequence queries take seconds, not minutes as with the rounded cosines' 50-bit normals).
Assembly octagon_assembly(double tol, bool grid = false) {
  auto r = [grid](double v) { return grid ? std::round(std::ldexp(v, 10)) / 1024 : v; };
  const double c = r(std::cos(M_PI / 8)), s = r(std::sin(M_PI / 8)), h = r(std::sqrt(0.5));
  const double t2 = r(2 * std::tan(M_PI / 8));
  const Poly hole{{c, s}, {s, c}, {-s, c}, {-c, s}, {-c, -s}, {-s, -c}, {s, -c}, {c, -s}};
  const Poly ray{{2, t2}, {t2, 2}, {-t2, 2}, {-2, t2}, {-2, -t2}, {-t2, -2}, {t2, -2}, {2, -t2}};
  const Poly corner{{2, 2}, {-2, 2}, {-2, -2}, {2, -2}};
  std::vector<std::string> block;
  for (int k = 0; k < 8; ++k) {
    const int n = (k + 1) % 8;
    Poly sector{hole[k], ray[k]};
    if (k % 2 == 0) sector.push_back(corner[k / 2]);
    sector.push_back(ray[n]);
    sector.push_back(hole[n]);
    block.push_back(prism(sector, 0, 1));
  }
  const Poly oct{{1, 0}, {h, h}, {0, 1}, {-h, h}, {-1, 0}, {-h, -h}, {0, -1}, {h, -h}};
  return parse({part("block", block, true), part("peg", {prism(oct, -1, 2)}, false)}, tol);
}

TEST(Tolerance3d, AnOctagonalPegInARotatedOctagonalHole) {
  const double sagitta = 1.0 - std::cos(M_PI / 8);  // exact: Sterbenz
  // Overlapping by the sagitta: bad input without a tolerance and just below it.
  for (double tol : {0.0, sagitta * (1 - std::ldexp(1.0, -20))}) {
    const std::string msg = bad_input(octagon_assembly(0.0), Query::kSingle, tol);
    EXPECT_NE(msg.find(R"("block" and "peg" by 0.0761)"), std::string::npos) << msg;
  }
  // Just above it: a clearance of about 7e-8 around the axis; the peg leaves along it.
  const double tol = sagitta * (1 + std::ldexp(1.0, -20));
  const Assembly a = octagon_assembly(tol);
  for (Query q : {Query::kSingle, Query::kOneshot}) {
    const QueryResult r = run(a, q, -1.0);
    expect_verified(a, r, tol, to_string(q));
    expect_axis_moves(r, 1, to_string(q));
  }
  // Sideways by 10^-3 is far beyond the clearance: the verification refuses it; straight out
  // along the axis it accepts.
  Assembly n = a;
  normalize_assembly(n);
  QueryOptions o;
  o.tolerance = tol;
  const detail::Scene3 scene = detail::build_scene_3d(n, o);
  QueryResult sideways;
  sideways.query = Query::kSequence;
  sideways.verdict = Verdict::kSeparable;
  sideways.plan.steps = {PlanStep{{Move{1, {1e-3, 0, 0}}}}, PlanStep{{Move{1, {0, 0, 8}}}}};
  sideways.groups = {{0}, {1}};
  EXPECT_NE(detail::verify_plan_3d(scene, sideways).find("collide"), std::string::npos);
  sideways.plan.steps = {PlanStep{{Move{1, {0, 0, 8}}}}};
  EXPECT_EQ(detail::verify_plan_3d(scene, sideways), "");
}

TEST(Tolerance3d, AnOctagonalPegOnAGridLeavesBySequence) {
  // On the 2^-10 grid the axis vertices poke through by 1 - c exactly, the others by a little
  // more or less: 2^-4 of margin either way.
  const double sagitta = 1.0 - std::round(std::ldexp(std::cos(M_PI / 8), 10)) / 1024;
  EXPECT_FALSE(
      bad_input(octagon_assembly(0.0, true), Query::kSequence, sagitta * (1 - 1.0 / 16)).empty());
  const double tol = sagitta * (1 + 1.0 / 16);
  const Assembly a = octagon_assembly(tol, true);
  const QueryResult r = run(a, Query::kSequence, -1.0);
  expect_verified(a, r, tol, "sequence");
  // While the peg is in the block (its z-range [-1, 2] + p_z meets (0, 1)), it stays within the
  // clearance sideways (at most tol - sagitta); only the peg moves.
  Q x(0), y(0), z(0);
  const Q room = detail::to_rational(tol - sagitta) * 2;
  for (const PlanStep& step : r.plan.steps) {
    for (const Move& m : step.moves) {
      EXPECT_EQ(m.part, 1);
      x += detail::to_rational(m.translation[0]);
      y += detail::to_rational(m.translation[1]);
      z += detail::to_rational(m.translation[2]);
    }
    if (z > -2 && z < 1) {
      EXPECT_LE(abs(x), room);
      EXPECT_LE(abs(y), room);
    }
  }
  EXPECT_TRUE(z >= 1 || z <= -2);
}

// Two thin hexagonal plates (0.1 thick) side by side: with tol = 0.1 their obstacle vanishes,
// so a plan that moves one straight through the other is valid; with 0.05 it is not.
TEST(Tolerance3d, ThinPlatesPassThroughEachOtherWhenTheirObstacleVanishes) {
  auto hexagon = [](double cx) {
    const double h = std::sqrt(0.75);
    return prism(
        {{cx + 1, 0}, {cx + 0.5, h}, {cx - 0.5, h}, {cx - 1, 0}, {cx - 0.5, -h}, {cx + 0.5, -h}}, 0,
        0.1);
  };
  const Assembly a = parse({part("a", {hexagon(0)}, true), part("b", {hexagon(3)}, false)});
  QueryResult through;
  through.query = Query::kSequence;
  through.verdict = Verdict::kSeparable;
  through.plan.steps = {PlanStep{{Move{1, {-6, 0, 0}}}}};
  through.groups = {{0}, {1}};
  for (double tol : {0.1, 0.05}) {
    Assembly n = a;
    normalize_assembly(n);
    QueryOptions o;
    o.tolerance = tol;
    const detail::Scene3 scene = detail::build_scene_3d(n, o);
    const std::string problem = detail::verify_plan_3d(scene, through);
    if (tol == 0.1) {
      EXPECT_EQ(problem, "");
    } else {
      EXPECT_NE(problem.find("collide"), std::string::npos) << problem;
    }
  }
  // Stacked in the same place they overlap by 0.1 (along z): within tol = 0.1 every direction
  // is free, beyond it the placement is bad input.
  const Assembly stacked = parse({part("a", {hexagon(0)}, true), part("b", {hexagon(0)}, false)});
  EXPECT_NE(bad_input(stacked, Query::kSingle, 0.09).find(R"("a" and "b" by 0.1 mm)"),
            std::string::npos);
  for (Query q : {Query::kSingle, Query::kSequence}) {
    const QueryResult r = run(stacked, q, 0.1);
    expect_verified(stacked, r, 0.1, to_string(q));
  }
}

// Parts made only of boxes take the fast paths (the overlap check box by box, lazy pair spaces,
// the grid search): the tolerance holds there as in the pair spaces.
TEST(Tolerance3d, TheBoxFastPathsHonourTheTolerance) {
  const auto boxes = [](const std::string& parts) {
    return parse_assembly_json(R"({"format": "tsep-assembly", "version": 1, "dimension": 3,
      "parts": [)" + parts + "]}");
  };
  const std::string sunk = R"({"name": "table", "fixed": true, "boxes": [[0,0,0,10,10,1]]},
      {"name": "sunk", "boxes": [[2,2,0.5,4,4,3], [6,6,0.75,7,7,2]]},
      {"name": "peg", "boxes": [[3,3,2,3.5,3.5,5]]})";
  const std::string tetra = R"(, {"name": "far", "convex_pieces": [{"vertices":
      [[50,50,50],[51,50,50],[50,51,50],[50,50,51]]}]})";
  // Box by box and through the pair spaces (a part that is no box): the same report, without
  // the pair within the tolerance.
  std::string by_boxes = bad_input(boxes(sunk), Query::kSequence, 0.5);
  std::string by_pairs = bad_input(boxes(sunk + tetra), Query::kSequence, 0.5);
  EXPECT_EQ(by_boxes.find(R"("table" and "sunk")"), std::string::npos) << by_boxes;
  EXPECT_NE(by_boxes.find(R"("sunk" and "peg" by 1)"), std::string::npos) << by_boxes;
  EXPECT_EQ(by_boxes, by_pairs);
  EXPECT_EQ(bad_input(boxes(sunk), Query::kSequence, 1.0), "");
  EXPECT_EQ(bad_input(boxes(sunk + tetra), Query::kSequence, 1.0), "");
  // Within the tolerance the sunk block and the peg lift off the table.
  const Assembly lifted = boxes(sunk);
  for (Query q : {Query::kSingle, Query::kSequence, Query::kDisassemble}) {
    expect_verified(lifted, run(lifted, q, 1.0), 1.0, to_string(q));
  }
  // Integer boxes: the grid search answers with a tolerance too (its plans avoid the unrelaxed
  // boxes), and the exact search agrees.
  const Assembly bolt = boxes(R"({"name": "housing", "fixed": true, "boxes": [[0,0,0,10,10,1],
      [0,0,1,10,1,10], [0,2,1,10,10,10], [0,1,1,1,2,10], [8,1,1,10,2,10], [1,1,2,7,2,10]]},
      {"name": "bolt", "boxes": [[1,1,1,2,2,2]]})");
  for (bool grid : {true, false}) {
    QueryOptions o;
    o.query = Query::kSequence;
    o.tolerance = 0.25;
    o.grid_search = grid;
    const QueryResult r = check_assembly(bolt, o);
    expect_verified(bolt, r, 0.25, grid ? "grid" : "exact");
  }
  // A bolt 2^-10 too wide for its zero-clearance tunnel (no longer on the grid): touching at
  // tol = 2^-10 it still slides out through the tunnel and up the shaft.
  const std::string wide = "[[" + num(1 - kE) + ", " + num(1 - kE) + ", " + num(1 - kE) + ", " +
                           num(2 + kE) + ", " + num(2 + kE) + ", " + num(2 + kE) + "]]";
  const Assembly tight = boxes(R"({"name": "housing", "fixed": true, "boxes": [[0,0,0,10,10,1],
      [0,0,1,10,1,10], [0,2,1,10,10,10], [0,1,1,1,2,10], [8,1,1,10,2,10], [1,1,2,7,2,10]]},
      {"name": "bolt", "boxes": )" +
                               wide + "}");
  EXPECT_FALSE(bad_input(tight, Query::kSequence, kE / 2).empty());
  const QueryResult r = run(tight, Query::kSequence, kE);
  expect_verified(tight, r, kE, "tight");
  ASSERT_GE(r.plan.steps.size(), 2u);
  const Move& out = r.plan.steps.back().moves.front();
  EXPECT_EQ(out.translation[0], 0.0);
  EXPECT_EQ(out.translation[1], 0.0);
  EXPECT_GT(out.translation[2], 0.0);
}

}  // namespace
}  // namespace tsep
