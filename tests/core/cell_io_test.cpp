#include "tsep/cell_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tsep/error.hpp"

namespace tsep {
namespace {

std::string doc(const std::string& rows, int d = 2) {
  return R"({"format":"tsep-cell","version":1,"dimension":)" + std::to_string(d) + R"(,"rows":[)" +
         rows + "]}";
}

TEST(CellIo, ParsesDenseSparseAndTypes) {
  Cell c = parse_cell_json(doc(R"({"a":[1,0],"b":0,"type":">="},
                                  {"a":{"index":[1],"value":[2.5]},"b":1,"type":"="},
                                  {"a":[1,1],"b":3,"type":"<="},
                                  {"a":[0,1],"b":-1})"));
  ASSERT_EQ(c.dimension, 2);
  ASSERT_EQ(c.rows.size(), 4u);
  EXPECT_EQ(c.rows[1].type, RowType::kEqual);
  EXPECT_EQ(c.rows[1].a, (std::vector<double>{0, 2.5}));
  // a.x <= b is stored as -a.x >= -b.
  EXPECT_EQ(c.rows[2].a, (std::vector<double>{-1, -1}));
  EXPECT_EQ(c.rows[2].b, -3);
  EXPECT_EQ(c.rows[3].type, RowType::kGreaterEqual);
}

void expect_bad(const std::string& text, const std::string& fragment) {
  try {
    parse_cell_json(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const BadInputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CellIo, BadInputIsNamed) {
  expect_bad("{not json", "malformed JSON");
  expect_bad("[]", "object");
  expect_bad(R"({"format":"tsep-assembly","version":1})", "tsep-cell");
  expect_bad(R"({"format":"tsep-cell","version":2,"dimension":2,"rows":[]})", "version");
  expect_bad(R"({"format":"tsep-cell","version":1,"dimension":0,"rows":[]})", "dimension");
  expect_bad(R"({"format":"tsep-cell","version":1,"dimension":2.5,"rows":[]})", "dimension");
  expect_bad(R"({"format":"tsep-cell","version":1,"dimension":2})", "rows");
  expect_bad(doc(R"({"a":[1],"b":0})"), "row 0");
  expect_bad(doc(R"({"a":[1,"x"],"b":0})"), "not a number");
  expect_bad(doc(R"({"a":[1,1e400],"b":0})"), "");
  expect_bad(doc(R"({"a":[1,0]})"), "no \"b\"");
  expect_bad(doc(R"({"a":[1,0],"b":0,"type":">"})"), "unknown type");
  expect_bad(doc(R"({"a":{"index":[2],"value":[1]},"b":0})"), "outside");
  expect_bad(doc(R"({"a":{"index":[0,0],"value":[1,1]},"b":0})"), "repeated");
  expect_bad(doc(R"({"a":{"index":[0],"value":[1,2]},"b":0})"), "values");
}

TEST(CellIo, MissingFileIsAnIoError) {
  try {
    read_cell_file("/nonexistent/cell.json");
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_cell_file("/tmp"), IoError);  // a directory is not a readable file
}

TEST(CellIo, ResultDocumentFields) {
  Cell c{2, {{{-1, 0}, -2, RowType::kGreaterEqual}, {{2, 0}, 2, RowType::kGreaterEqual}}};
  auto r = test_unboundedness(c);
  auto j = nlohmann::json::parse(cell_result_json(r, UnboundedMethod::kNew));
  EXPECT_EQ(j["schema"], "tsep-cell-result");
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["method"], "new");
  EXPECT_EQ(j["verdict"], "unbounded");
  ASSERT_TRUE(j["direction"].is_array());
  EXPECT_EQ(j["direction"][0], 0.0);
  EXPECT_TRUE(j["verified"].get<bool>());
  EXPECT_TRUE(j["stats"]["lp_solves"].is_number_integer());
  EXPECT_TRUE(j["stats"]["seconds"].is_number());
  Cell b{1, {{{1}, 0, RowType::kGreaterEqual}, {{-1}, -1, RowType::kGreaterEqual}}};
  auto jb =
      nlohmann::json::parse(cell_result_json(test_unboundedness(b), UnboundedMethod::kSimple));
  EXPECT_EQ(jb["verdict"], "bounded");
  EXPECT_TRUE(jb["direction"].is_null());
}

}  // namespace
}  // namespace tsep
