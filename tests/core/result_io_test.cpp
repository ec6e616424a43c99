#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsep/error.hpp"
#include "tsep/query.hpp"
#include "tsep/version.hpp"

namespace tsep {
namespace {

using ojson = nlohmann::ordered_json;

Assembly frame_and_block() {
  Assembly a;
  a.dimension = 2;
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  frame.regions.push_back({{{0, 0}, {10, 0}, {10, 6}, {0, 6}}, {{{1, 1}, {1, 5}, {9, 5}, {9, 1}}}});
  Part block;
  block.name = "block";
  block.regions.push_back({{{1, 1}, {4, 1}, {4, 2}, {1, 2}}, {}});
  a.parts = {frame, block};
  return a;
}

std::vector<std::string> keys(const ojson& j) {
  std::vector<std::string> k;
  for (const auto& item : j.items()) k.push_back(item.key());
  return k;
}

TEST(ResultIo, QueryAndVerdictNames) {
  EXPECT_STREQ(to_string(Query::kSingle), "single");
  EXPECT_STREQ(to_string(Query::kOneshot), "oneshot");
  EXPECT_STREQ(to_string(Query::kSequence), "sequence");
  EXPECT_STREQ(to_string(Query::kDisassemble), "disassemble");
  EXPECT_STREQ(to_string(Query::kExpand), "expand");
  EXPECT_STREQ(to_string(Query::kOverlap), "overlap");
  EXPECT_STREQ(to_string(Verdict::kSeparable), "separable");
  EXPECT_STREQ(to_string(Verdict::kNotSeparable), "not_separable");
  EXPECT_STREQ(to_string(Verdict::kUndecided), "undecided");
}

TEST(ResultIo, ContractExampleDocument) {
  QueryResult r;
  r.query = Query::kSequence;
  r.verdict = Verdict::kSeparable;
  r.groups = {{0}, {1}};
  r.plan.steps = {PlanStep{{Move{1, {3.0, 0.0}}}}};
  r.verified = true;
  r.stats = {4, 9, 2, 4, 13, 0.002};
  const std::string text = result_json(frame_and_block(), r);
  EXPECT_EQ(text.find('\n'), std::string::npos);  // one line
  const ojson j = ojson::parse(text);
  EXPECT_EQ(keys(j), (std::vector<std::string>{"schema", "schema_version", "tool_version", "query",
                                               "dimension", "parts", "verdict", "reason", "groups",
                                               "plan", "velocities", "hands", "hands_minimal",
                                               "disassembly", "overlap", "verified", "stats"}));
  EXPECT_EQ(j["schema"], "tsep-result");
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["tool_version"], kVersionString);
  EXPECT_EQ(j["query"], "sequence");
  EXPECT_EQ(j["dimension"], 2);
  EXPECT_EQ(j["parts"], ojson::parse(R"(["frame","block"])"));
  EXPECT_EQ(j["verdict"], "separable");
  EXPECT_TRUE(j["reason"].is_null());
  EXPECT_EQ(j["groups"], ojson::parse(R"([["frame"],["block"]])"));
  EXPECT_EQ(j["plan"],
            ojson::parse(R"({"steps":[{"moves":[{"part":"block","translation":[3.0,0.0]}]}]})"));
  EXPECT_EQ(keys(j["plan"]["steps"][0]["moves"][0]),
            (std::vector<std::string>{"part", "translation"}));
  EXPECT_TRUE(j["velocities"].is_null());
  EXPECT_TRUE(j["hands"].is_null());
  EXPECT_TRUE(j["hands_minimal"].is_null());
  EXPECT_TRUE(j["disassembly"].is_null());
  EXPECT_TRUE(j["overlap"].is_null());
  EXPECT_EQ(j["verified"], true);
  EXPECT_EQ(keys(j["stats"]),
            (std::vector<std::string>{"cells", "door_tests", "visited", "unboundedness_tests",
                                      "lp_solves", "seconds"}));
  EXPECT_EQ(j["stats"]["cells"], 4);
  EXPECT_EQ(j["stats"]["door_tests"], 9);
  EXPECT_EQ(j["stats"]["visited"], 2);
  EXPECT_EQ(j["stats"]["unboundedness_tests"], 4);
  EXPECT_EQ(j["stats"]["lp_solves"], 13);
  EXPECT_EQ(j["stats"]["seconds"].get<double>(), 0.002);
}

TEST(ResultIo, NullRules) {
  const Assembly a = frame_and_block();
  QueryResult stuck;
  stuck.query = Query::kDisassemble;
  stuck.verdict = Verdict::kNotSeparable;
  stuck.groups = {{0, 1}};
  ojson j = ojson::parse(result_json(a, stuck));
  EXPECT_EQ(j["verdict"], "not_separable");
  EXPECT_TRUE(j["plan"].is_null());  // no steps, not separable
  EXPECT_TRUE(j["reason"].is_null());
  EXPECT_EQ(j["verified"], false);
  EXPECT_EQ(j["groups"], ojson::parse(R"([["frame","block"]])"));

  QueryResult late;
  late.verdict = Verdict::kUndecided;
  late.reason = "time_limit";
  j = ojson::parse(result_json(a, late));
  EXPECT_EQ(j["verdict"], "undecided");
  EXPECT_EQ(j["reason"], "time_limit");
  EXPECT_TRUE(j["plan"].is_null());
  EXPECT_EQ(j["groups"], ojson::array());

  // Separable without any motion (parts already apart): the plan is present and empty.
  QueryResult apart;
  apart.verdict = Verdict::kSeparable;
  apart.verified = true;
  j = ojson::parse(result_json(a, apart));
  EXPECT_EQ(j["plan"], ojson::parse(R"({"steps":[]})"));
}

TEST(ResultIo, VelocitiesAndHandsByName) {
  QueryResult r;
  r.query = Query::kOneshot;
  r.verdict = Verdict::kSeparable;
  r.groups = {{0}, {1}};
  r.velocities = {{0.0, 0.0}, {0.1, -1.0 / 3.0}};
  r.hands = 1;
  r.plan.steps = {PlanStep{{Move{1, {0.1, -1.0 / 3.0}}}}};
  r.verified = true;
  const ojson j = ojson::parse(result_json(frame_and_block(), r));
  EXPECT_EQ(j["query"], "oneshot");
  EXPECT_EQ(keys(j["velocities"]), (std::vector<std::string>{"frame", "block"}));
  // Doubles round-trip exactly.
  EXPECT_EQ(j["velocities"]["block"][0].get<double>(), 0.1);
  EXPECT_EQ(j["velocities"]["block"][1].get<double>(), -1.0 / 3.0);
  EXPECT_EQ(j["plan"]["steps"][0]["moves"][0]["translation"][1].get<double>(), -1.0 / 3.0);
  EXPECT_EQ(j["hands"], 1);
}

TEST(ResultIo, InconsistentResultsAreInternalErrors) {
  const Assembly a = frame_and_block();
  QueryResult bad_group;
  bad_group.groups = {{0, 2}};
  EXPECT_THROW(result_json(a, bad_group), InternalError);
  QueryResult bad_move;
  bad_move.verdict = Verdict::kSeparable;
  bad_move.plan.steps = {PlanStep{{Move{-1, {1, 0}}}}};
  EXPECT_THROW(result_json(a, bad_move), InternalError);
  QueryResult bad_velocities;
  bad_velocities.velocities = {{1, 0}};
  EXPECT_THROW(result_json(a, bad_velocities), InternalError);
}

TEST(ResultIo, NamesThatAreNotUtf8DoNotThrow) {
  Assembly a = frame_and_block();
  a.parts[1].name =
      "bl\xff"
      "ck";
  QueryResult r;
  r.groups = {{0}, {1}};
  const ojson j = ojson::parse(result_json(a, r));
  EXPECT_EQ(j["parts"][1],
            "bl\xEF\xBF\xBD"
            "ck");  // U+FFFD replacement character
}

}  // namespace
}  // namespace tsep
