// The voxel puzzle readers (core/src/io/puzzle_io.cpp, docs/puzzles.md): BurrTools .xmpuzzle and
// DESIA .puz files against independent conversions of the same files (tests/data/puzzles/*.json:
// the voxels of every piece at integer positions), bad input, and the box decomposition.
#include <gtest/gtest.h>
#include <zlib.h>

#include <unistd.h>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/puzzle_io.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"

namespace tsep {
namespace {

using Voxel = std::array<std::int64_t, 3>;
using VoxelSet = std::set<Voxel>;

const std::string kDir = std::string(TSEP_TEST_DATA_DIR) + "/puzzles/";

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A file in the temporary directory that is removed at the end of the test.
class TempFile {
 public:
  explicit TempFile(const std::string& bytes, const std::string& suffix = ".xmpuzzle") {
    static int counter = 0;
    path_ = (std::filesystem::temp_directory_path() /
             ("tsep_puzzle_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) +
              suffix))
                .string();
    std::ofstream(path_, std::ios::binary) << bytes;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string gzip(const std::string& data) {
  z_stream zs{};
  EXPECT_EQ(
      deflateInit2(&zs, Z_BEST_COMPRESSION, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY),
      Z_OK);
  std::string out(deflateBound(&zs, static_cast<uLong>(data.size())) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

// The unit cells of a part's boxes. The boxes must have integer corners and be disjoint (their
// volumes add up to the number of cells).
VoxelSet cells_of(const Part& part) {
  EXPECT_EQ(part.kind, GeometryKind::kBoxes);
  VoxelSet cells;
  std::int64_t volume = 0;
  for (const Box3& b : part.boxes3) {
    const double lo[3] = {b.min.x, b.min.y, b.min.z};
    const double hi[3] = {b.max.x, b.max.y, b.max.z};
    std::int64_t l[3], h[3];
    for (int a = 0; a < 3; ++a) {
      l[a] = static_cast<std::int64_t>(lo[a]);
      h[a] = static_cast<std::int64_t>(hi[a]);
      EXPECT_EQ(static_cast<double>(l[a]), lo[a]);
      EXPECT_EQ(static_cast<double>(h[a]), hi[a]);
      EXPECT_LT(l[a], h[a]);
    }
    volume += (h[0] - l[0]) * (h[1] - l[1]) * (h[2] - l[2]);
    for (std::int64_t x = l[0]; x < h[0]; ++x)
      for (std::int64_t y = l[1]; y < h[1]; ++y)
        for (std::int64_t z = l[2]; z < h[2]; ++z) cells.insert({x, y, z});
  }
  EXPECT_EQ(volume, static_cast<std::int64_t>(cells.size())) << part.name << ": boxes overlap";
  return cells;
}

// The expected pieces of a converted file, in its order.
std::vector<VoxelSet> expected_pieces(const std::string& json_file) {
  const nlohmann::json doc = nlohmann::json::parse(read_bytes(kDir + json_file));
  std::vector<VoxelSet> pieces;
  for (const auto& p : doc.at("pieces")) {
    VoxelSet s;
    for (const auto& v : p.at("voxels"))
      s.insert({v[0].get<std::int64_t>(), v[1].get<std::int64_t>(), v[2].get<std::int64_t>()});
    pieces.push_back(std::move(s));
  }
  return pieces;
}

void expect_same_pieces(const Assembly& a, const std::vector<VoxelSet>& expected,
                        const std::string& what) {
  EXPECT_EQ(a.dimension, 3) << what;
  EXPECT_EQ(a.units, "unit") << what;
  ASSERT_EQ(a.parts.size(), expected.size()) << what;
  std::set<std::string> names;
  VoxelSet all;
  std::size_t total = 0;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const VoxelSet cells = cells_of(a.parts[i]);
    EXPECT_EQ(cells, expected[i]) << what << ": piece " << i << " (" << a.parts[i].name << ")";
    EXPECT_FALSE(a.parts[i].name.empty());
    EXPECT_TRUE(names.insert(a.parts[i].name).second) << "repeated name " << a.parts[i].name;
    EXPECT_FALSE(a.parts[i].fixed);
    all.insert(cells.begin(), cells.end());
    total += cells.size();
  }
  EXPECT_EQ(all.size(), total) << what << ": pieces overlap";
}

std::vector<std::string> names_of(const Assembly& a) {
  std::vector<std::string> n;
  for (const Part& p : a.parts) n.push_back(p.name);
  return n;
}

// Reading must fail with E whose one-line message contains every fragment.
template <class E>
void expect_error(const std::string& path, const ReadOptions& options,
                  std::initializer_list<std::string> fragments) {
  try {
    read_assembly_file(path, options);
    ADD_FAILURE() << "accepted: " << path;
  } catch (const E& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
    for (const std::string& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

void expect_bad_bytes(const std::string& bytes, std::initializer_list<std::string> fragments,
                      const ReadOptions& options = {}) {
  const TempFile f(bytes);
  expect_error<BadInputError>(f.path(), options, fragments);
}

// ---- BurrTools ------------------------------------------------------------------------------

struct BurrCase {
  const char* puzzle;
  int problem, solution;
  const char* json;
};

TEST(PuzzleIo, BurrToolsMatchesTheConvertedVoxels) {
  const BurrCase cases[] = {
      {"AlPackino.xmpuzzle", 0, 0, "AlPackino__p0_s0.json"},
      {"CubeInCage.xmpuzzle", 0, 0, "CubeInCage__p0_s0.json"},
      {"DraculasDentalDesaster.xmpuzzle", 0, 0, "DraculasDentalDesaster__p0_s0.json"},
      {"PelikanBurr.xmpuzzle", 0, 0, "PelikanBurr__p0_s0.json"},
      {"SolidSixPieceBurrs.xmpuzzle", 0, 0, "SolidSixPieceBurrs__p0_s0.json"},
      {"SolidSixPieceBurrs.xmpuzzle", 0, 7, "SolidSixPieceBurrs__p0_s7.json"},
      {"SolidSixPieceBurrs.xmpuzzle", 0, 24, "SolidSixPieceBurrs__p0_s24.json"},
  };
  for (const BurrCase& c : cases) {
    const std::string what = std::string(c.puzzle) + " p" + std::to_string(c.problem) + " s" +
                             std::to_string(c.solution);
    const Assembly a = read_assembly_file(kDir + c.puzzle, {c.problem, c.solution});
    expect_same_pieces(a, expected_pieces(c.json), what);
    // The parts are valid boxes for the geometry as well.
    Assembly copy = a;
    EXPECT_NO_THROW(normalize_assembly(copy)) << what;
  }
}

TEST(PuzzleIo, DefaultSelectionIsProblemZeroSolutionZero) {
  const Assembly a = read_assembly_file(kDir + "CubeInCage.xmpuzzle");
  expect_same_pieces(a, expected_pieces("CubeInCage__p0_s0.json"), "CubeInCage default");
}

// Shape names where the file has them, S<n> (BurrTools' own label) otherwise; repeated
// instances of a shape are numbered from the second.
TEST(PuzzleIo, BurrToolsPieceNames) {
  EXPECT_EQ(names_of(read_assembly_file(kDir + "CubeInCage.xmpuzzle")),
            (std::vector<std::string>{"Frame1", "Frame2", "Frame2#2", "S4", "S5", "S6"}));
  const std::vector<std::string> al = names_of(read_assembly_file(kDir + "AlPackino.xmpuzzle"));
  ASSERT_EQ(al.size(), 13u);
  EXPECT_EQ(al[0], "Box");
  EXPECT_EQ(al[1], "S2");
  EXPECT_EQ(al[4], "S2#4");
  EXPECT_EQ(al[5], "S3");
  EXPECT_EQ(al[12], "S4#4");
  // Piece ranges: the unused pieces ("x") are left out; the names follow the shape numbers.
  EXPECT_EQ(names_of(read_assembly_file(kDir + "SolidSixPieceBurrs.xmpuzzle")),
            (std::vector<std::string>{"S13", "S14", "S14#2", "S18", "S22", "S22#2"}));
}

// Every stored solution of the file: the pieces are disjoint and fill the result shape's fixed
// voxels (an independent check that the orientation table is applied as BurrTools does).
TEST(PuzzleIo, EverySolutionOfSolidSixPieceBurrsIsADisjointPacking) {
  const std::string path = kDir + "SolidSixPieceBurrs.xmpuzzle";
  const Assembly first = read_assembly_file(path, {0, 0});
  VoxelSet target;
  for (const Part& p : first.parts) {
    const VoxelSet c = cells_of(p);
    target.insert(c.begin(), c.end());
  }
  EXPECT_EQ(target.size(), 104u);  // the solid knot's 6x6x6 result minus its holes
  for (int s = 0; s < 314; ++s) {
    const Assembly a = read_assembly_file(path, {0, s});
    ASSERT_EQ(a.parts.size(), 6u);
    VoxelSet all;
    std::size_t total = 0;
    for (const Part& p : a.parts) {
      const VoxelSet c = cells_of(p);
      all.insert(c.begin(), c.end());
      total += c.size();
    }
    EXPECT_EQ(total, all.size()) << "solution " << s;
    EXPECT_EQ(all, target) << "solution " << s;
  }
  expect_error<BadInputError>(path, {0, 314},
                              {"solution 314 does not exist", "314 stored solutions"});
}

TEST(PuzzleIo, UncompressedXmlReadsTheSame) {
  const std::string xml = detail::gunzip(read_bytes(kDir + "CubeInCage.xmpuzzle"));
  ASSERT_EQ(xml.rfind("<?xml", 0), 0u);
  const TempFile plain(xml, ".xml");
  const Assembly a = read_assembly_file(plain.path());
  expect_same_pieces(a, expected_pieces("CubeInCage__p0_s0.json"), "CubeInCage as XML");
  // And again through gzip written here (another compressor than BurrTools').
  const TempFile regz(gzip(xml));
  expect_same_pieces(read_assembly_file(regz.path()), expected_pieces("CubeInCage__p0_s0.json"),
                     "CubeInCage regzipped");
}

TEST(PuzzleIo, NoStoredSolution) {
  const std::string path = kDir + "DemoMirrorParadox.xmpuzzle";
  expect_error<BadInputError>(path, {}, {"has no stored assembled solution for problem 0"});
  expect_error<BadInputError>(path, {1, 0}, {"has no stored assembled solution for problem 1"});
  expect_error<BadInputError>(path, {2, 0}, {"problem 2 does not exist", "2 problems"});
}

TEST(PuzzleIo, IndexOutOfRange) {
  const std::string path = kDir + "AlPackino.xmpuzzle";
  expect_error<BadInputError>(path, {1, 0}, {"problem 1 does not exist", "1 problem (0..0)"});
  expect_error<BadInputError>(path, {0, 1},
                              {"solution 1 does not exist", "problem 0 has 1 stored solution"});
  expect_error<BadInputError>(path, {-1, 0}, {"problem index -1 is negative"});
}

TEST(PuzzleIo, NonCubeGridIsUnsupported) {
  expect_error<UnsupportedError>(kDir + "BallRoom.xmpuzzle", {},
                                 {"BurrTools grid \"spheres\" (gridType 2) is not supported"});
}

TEST(PuzzleIo, TruncatedAndCorruptGzip) {
  const std::string gz = read_bytes(kDir + "PelikanBurr.xmpuzzle");
  ASSERT_GT(gz.size(), 100u);
  expect_bad_bytes(gz.substr(0, gz.size() / 2), {"truncated gzip data"});
  expect_bad_bytes(gz.substr(0, gz.size() - 4), {"truncated gzip data"});  // trailer cut
  expect_bad_bytes(gz.substr(0, 2), {"truncated gzip data"});              // magic only
  expect_bad_bytes(gz.substr(0, 12), {"truncated gzip data"});
  std::string flipped = gz;
  flipped[gz.size() / 2] = static_cast<char>(flipped[gz.size() / 2] ^ 0x5a);
  expect_bad_bytes(flipped, {"gzip data"});
  std::string bad_crc = gz;
  bad_crc[gz.size() - 6] = static_cast<char>(bad_crc[gz.size() - 6] ^ 1);
  expect_bad_bytes(bad_crc, {"corrupt gzip data"});
  // gzip of something that is not XML, and of XML that is not a puzzle.
  expect_bad_bytes(gzip("\x01\x02 random bytes, no markup"), {"not XML"});
  expect_bad_bytes(gzip("<html><body>hello</body></html>"), {"not a BurrTools puzzle", "<html>"});
  // Two members: read as one stream (what gzip -c a b > c produces).
  const std::string xml = detail::gunzip(gz);
  const TempFile two(gzip(xml.substr(0, 100)) + gzip(xml.substr(100)));
  EXPECT_EQ(names_of(read_assembly_file(two.path())),
            names_of(read_assembly_file(kDir + "PelikanBurr.xmpuzzle")));
}

// A small puzzle in XML: shapes (x y z, voxel string) and one problem with one solution.
std::string puzzle_xml(const std::string& shapes, const std::string& problem_shapes,
                       const std::string& assembly, const std::string& grid = "0") {
  return "<?xml version=\"1.0\"?>\n<puzzle version=\"2\">\n  <gridType type=\"" + grid +
         "\"/>\n  <shapes>\n" + shapes +
         "  </shapes>\n  <problems>\n    <problem state=\"2\">\n"
         "      <shapes>" +
         problem_shapes +
         "</shapes>\n      <result id=\"0\"/>\n"
         "      <solutions><solution><assembly>" +
         assembly +
         "</assembly></solution></solutions>\n    </problem>\n  </problems>\n</puzzle>\n";
}

Assembly parse_xml(const std::string& xml, const ReadOptions& options = {}) {
  return detail::parse_burrtools_xml(xml, options);
}

void expect_bad_xml(const std::string& xml, std::initializer_list<std::string> fragments) {
  try {
    parse_xml(xml);
    ADD_FAILURE() << "accepted: " << xml;
  } catch (const BadInputError& e) {
    const std::string m = e.what();
    for (const std::string& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

const char* const kBar = "    <voxel x=\"2\" y=\"1\" z=\"1\" type=\"0\">##</voxel>\n";

// Placement "x y z t": the voxel v goes to (x, y, z) + R_t (v - hotspot).
TEST(PuzzleIo, PlacementAppliesTheRotationAndHotspot) {
  // Transformation 7 maps (x, y, z) to (y, z, x): the bar along x stands along z.
  Assembly a = parse_xml(puzzle_xml(kBar, "<shape id=\"0\" count=\"1\"/>", "5 6 7 7"));
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_EQ(cells_of(a.parts[0]), (VoxelSet{{5, 6, 7}, {5, 6, 8}}));
  // Transformation 10 (half turn about z): x to -x.
  a = parse_xml(puzzle_xml(kBar, "<shape id=\"0\"/>", "5 6 7 10"));
  EXPECT_EQ(cells_of(a.parts[0]), (VoxelSet{{5, 6, 7}, {4, 6, 7}}));
  // With the hotspot at the second voxel, that voxel lands on the position.
  a = parse_xml(puzzle_xml("    <voxel x=\"2\" y=\"1\" z=\"1\" hx=\"1\" type=\"0\">##</voxel>\n",
                           "<shape id=\"0\"/>", "5 6 7 7"));
  EXPECT_EQ(cells_of(a.parts[0]), (VoxelSet{{5, 6, 6}, {5, 6, 7}}));
  // A mirror transformation (24 + t: R_t after x -> -x) is applied too.
  a = parse_xml(puzzle_xml(kBar, "<shape id=\"0\"/>", "0 0 0 24"));
  EXPECT_EQ(cells_of(a.parts[0]), (VoxelSet{{0, 0, 0}, {-1, 0, 0}}));
  // Voxel order x fastest, then y, then z; colour digits and '+' (variable) voxels.
  a = parse_xml(puzzle_xml("    <voxel x=\"2\" y=\"2\" z=\"2\" type=\"0\">#1_\n__ _+12#_</voxel>\n",
                           "<shape id=\"0\"/>", "0 0 0 0"));
  EXPECT_EQ(cells_of(a.parts[0]), (VoxelSet{{0, 0, 0}, {1, 0, 1}, {0, 1, 1}}));
  // Unplaced pieces: "x" and the old transformation 255.
  // (Instances are numbered among the placed pieces.)
  a = parse_xml(puzzle_xml(kBar, "<shape id=\"0\" count=\"4\"/>", "x 0 0 0 0 9 9 9 255 3 0 0 0"));
  EXPECT_EQ(names_of(a), (std::vector<std::string>{"S1", "S1#2"}));
  EXPECT_EQ(cells_of(a.parts[1]), (VoxelSet{{3, 0, 0}, {4, 0, 0}}));
}

TEST(PuzzleIo, RotationTable) {
  const auto& t = detail::kBurrToolsRotations;
  std::set<std::array<int, 3>> seen;
  for (std::size_t k = 0; k < t.size(); ++k) {
    int m[3][3] = {};
    for (int r = 0; r < 3; ++r) {
      const int a = t[k][r];
      ASSERT_TRUE(a != 0 && a >= -3 && a <= 3);
      m[r][(a < 0 ? -a : a) - 1] = a < 0 ? -1 : 1;
    }
    const int det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    EXPECT_EQ(det, k < 24 ? 1 : -1) << "transformation " << k;
    EXPECT_TRUE(seen.insert(t[k]).second) << "transformation " << k << " repeated";
  }
  EXPECT_EQ(t[0], (std::array<int, 3>{1, 2, 3}));
}

TEST(PuzzleIo, NamesAreUniqueAndUtf8) {
  const std::string shapes =
      "    <voxel x=\"1\" y=\"1\" z=\"1\" name=\"A\" type=\"0\">#</voxel>\n"
      "    <voxel x=\"1\" y=\"1\" z=\"1\" name=\"A\" type=\"0\">#</voxel>\n"
      "    <voxel x=\"1\" y=\"1\" z=\"1\" name=\"S4\" type=\"0\">#</voxel>\n"
      "    <voxel x=\"1\" y=\"1\" z=\"1\" type=\"0\">#</voxel>\n"
      "    <voxel x=\"1\" y=\"1\" z=\"1\" name=\"G\xF6tz &amp; &#x263A;\" type=\"0\">#</voxel>\n";
  const Assembly a = parse_xml(
      puzzle_xml(shapes,
                 "<shape id=\"0\" count=\"2\"/><shape id=\"1\"/><shape id=\"2\"/><shape id=\"3\"/>"
                 "<shape id=\"4\"/>",
                 "0 0 0 0 1 0 0 0 2 0 0 0 3 0 0 0 4 0 0 0 5 0 0 0"));
  EXPECT_EQ(names_of(a), (std::vector<std::string>{"A", "A#2", "A#3", "S4", "S4#2",
                                                   "G\xC3\xB6tz & \xE2\x98\xBA"}));
}

TEST(PuzzleIo, MalformedXml) {
  const std::string good = puzzle_xml(kBar, "<shape id=\"0\"/>", "0 0 0 0");
  EXPECT_NO_THROW(parse_xml(good));
  expect_bad_xml(good.substr(0, good.size() / 2), {"malformed XML at line", "truncated"});
  expect_bad_xml(good.substr(0, good.find("</voxel>") + 3), {"malformed XML", "truncated"});
  expect_bad_xml("<puzzle><shapes></puzzle>",
                 {"closing tag </puzzle> does not match <shapes> (opened at line 1)"});
  expect_bad_xml("<puzzle a=\"1\" a=\"2\"/>", {"attribute a appears twice"});
  expect_bad_xml("<puzzle>&nbsp;</puzzle>", {"unknown entity &nbsp;"});
  expect_bad_xml("<puzzle/><puzzle/>", {"a second root element"});
  expect_bad_xml("junk<puzzle/>", {"text outside the root element"});
  expect_bad_xml("", {"no root element"});
  expect_bad_xml("<puzzle>\n<!-- open comment", {"line 2", "unterminated comment"});
  expect_bad_xml("<tsep/>", {"not a BurrTools puzzle", "<tsep>"});
  std::string deep;
  for (int i = 0; i < 3000; ++i) deep += "<a>";
  expect_bad_xml(deep, {"nested deeper than"});
}

TEST(PuzzleIo, MalformedPuzzle) {
  const std::string one = "<shape id=\"0\"/>";
  expect_bad_xml(
      puzzle_xml("    <voxel x=\"2\" y=\"1\" z=\"1\" type=\"0\">###</voxel>\n", one, "0 0 0 0"),
      {"shape 0", "more cells than 2x1x1 = 2"});
  expect_bad_xml(
      puzzle_xml("    <voxel x=\"3\" y=\"1\" z=\"1\" type=\"0\">##</voxel>\n", one, "0 0 0 0"),
      {"shape 0", "has 2 cells, but the size 3x1x1 needs 3"});
  expect_bad_xml(
      puzzle_xml("    <voxel x=\"-2\" y=\"1\" z=\"1\" type=\"0\">##</voxel>\n", one, "0 0 0 0"),
      {"shape 0: negative size x=-2"});
  expect_bad_xml(
      puzzle_xml("    <voxel x=\"1000\" y=\"1000\" z=\"2\" type=\"0\"></voxel>\n", one, "0 0 0 0"),
      {"1000x1000x2 voxels, more than the limit of 1000000"});
  expect_bad_xml(
      puzzle_xml("    <voxel x=\"2\" y=\"1\" z=\"1\" type=\"0\">#*</voxel>\n", one, "0 0 0 0"),
      {"unexpected character \"*\""});
  expect_bad_xml(
      puzzle_xml("    <voxel x=\"two\" y=\"1\" z=\"1\" type=\"0\">##</voxel>\n", one, "0 0 0 0"),
      {"attribute x is not an integer"});
  expect_bad_xml(puzzle_xml("    <voxel y=\"1\" z=\"1\" type=\"0\">##</voxel>\n", one, "0 0 0 0"),
                 {"has no attribute x"});
  expect_bad_xml(
      puzzle_xml("    <voxel x=\"2\" y=\"1\" z=\"1\" type=\"0\">__</voxel>\n", one, "0 0 0 0"),
      {"piece 0 (\"S1\", shape 0) has no filled voxels"});
  expect_bad_xml(puzzle_xml(kBar, one, "0 0 0 60"), {"transformation 60"});
  expect_bad_xml(puzzle_xml(kBar, one, "0 0 0"), {"incomplete placement"});
  expect_bad_xml(puzzle_xml(kBar, one, "0 0 0 0 1 1 1 0"), {"more placements than"});
  expect_bad_xml(puzzle_xml(kBar, "<shape id=\"0\" count=\"2\"/>", "0 0 0 0"),
                 {"places 1 of the problem's 2 pieces"});
  expect_bad_xml(puzzle_xml(kBar, one, "0 zero 0 0"), {"\"zero\" is not an integer"});
  expect_bad_xml(puzzle_xml(kBar, one, "0 0 99999999999 0"), {"position out of range"});
  expect_bad_xml(puzzle_xml(kBar, one, "x"), {"places no pieces"});
  expect_bad_xml(puzzle_xml(kBar, "<shape id=\"3\"/>", "0 0 0 0"),
                 {"refers to shape 3, but the puzzle has 1 shape"});
  expect_bad_xml(puzzle_xml(kBar, "<shape id=\"0\" count=\"-1\"/>", ""), {"piece count -1"});
  expect_bad_xml(puzzle_xml(kBar, "<shape id=\"0\" count=\"4000000000\"/>", ""),
                 {"beyond the limit"});
  expect_bad_xml(
      puzzle_xml("    <voxel x=\"1\" y=\"1\" z=\"1\" type=\"1\">#</voxel>\n", one, "0 0 0 0"),
      {"voxel type 1 is not supported"});
  try {
    parse_xml(puzzle_xml(kBar, one, "0 0 0 0", "1"));
    ADD_FAILURE() << "grid 1 accepted";
  } catch (const UnsupportedError& e) {
    EXPECT_NE(std::string(e.what()).find("\"triangular prisms\" (gridType 1)"), std::string::npos);
  }
  // The voxels of all pieces together are limited as well (here 8 x 150000).
  const std::string big = "    <voxel x=\"150000\" y=\"1\" z=\"1\" type=\"0\">" +
                          std::string(150000, '#') + "</voxel>\n";
  std::string eight;
  for (int k = 0; k < 8; ++k) eight += "0 " + std::to_string(k) + " 0 0 ";
  expect_bad_xml(puzzle_xml(big, "<shape id=\"0\" count=\"8\"/>", eight),
                 {"more than 1000000 voxels together"});
}

// ---- DESIA ----------------------------------------------------------------------------------

TEST(PuzzleIo, DesiaMatchesTheConvertedVoxels) {
  const char* const files[] = {"result_puz__Cube_4x4x4_K9",        "result_puz__Cube_4x4x4_K9_01",
                               "result_puz__Cube_Hollow_4x4x4_K7", "result_puz__bunny_15x14x11_K80",
                               "result_puz__cartoon_dog",          "result_puz__cube_5x5x5_K16"};
  for (const char* f : files) {
    const std::string base = f;
    const Assembly a = read_assembly_file(kDir + base + ".puz");
    expect_same_pieces(a, expected_pieces(base + ".json"), base);
    const nlohmann::json doc = nlohmann::json::parse(read_bytes(kDir + base + ".json"));
    ASSERT_EQ(a.parts.size(), doc.at("pieces").size());
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
      EXPECT_EQ(a.parts[i].name, "piece " + std::to_string(doc["pieces"][i]["label"].get<int>()));
    }
    Assembly copy = a;
    EXPECT_NO_THROW(normalize_assembly(copy)) << base;
  }
}

TEST(PuzzleIo, DesiaBadInput) {
  const auto bad = [](const std::string& text, std::initializer_list<std::string> fragments) {
    const TempFile f(text, ".puz");
    expect_error<BadInputError>(f.path(), {}, fragments);
  };
  bad("2 1 -1\n", {"nz must be positive (got -1)"});
  bad("2 1 1\n1\n", {"truncated: 1 of 2 voxel labels"});
  bad("2 1 1\n1 2 3\n", {"line 2", "more than 2x1x1 = 2 voxel labels"});
  bad("2 1 1\n1 a\n", {"voxel label \"a\" is not a non-negative integer"});
  bad("2 1 1\n1 -4\n", {"voxel label \"-4\""});
  bad("2 1 1\n0 0\n", {"every voxel label is 0"});
  bad("1000 1000 2\n", {"more than the limit of 1000000"});
  bad("99999999999999999999 1 1\n", {"nx is not an integer"});
  // Labels need not be contiguous; parts come in label order.
  const TempFile ok("3 1 2\n7 0 3\n3 3 7\n", ".puz");
  const Assembly a = read_assembly_file(ok.path());
  EXPECT_EQ(names_of(a), (std::vector<std::string>{"piece 3", "piece 7"}));
  EXPECT_EQ(cells_of(a.parts[0]), (VoxelSet{{2, 0, 0}, {0, 0, 1}, {1, 0, 1}}));
  EXPECT_EQ(cells_of(a.parts[1]), (VoxelSet{{0, 0, 0}, {2, 0, 1}}));
}

// ---- dispatch and boxes ---------------------------------------------------------------------

TEST(PuzzleIo, FormatByContent) {
  using detail::PuzzleFormat;
  using detail::sniff_puzzle_format;
  EXPECT_EQ(sniff_puzzle_format("\x1f\x8b\x08"), PuzzleFormat::kBurrToolsGzip);
  EXPECT_EQ(sniff_puzzle_format("\xEF\xBB\xBF  <?xml version=\"1.0\"?>"),
            PuzzleFormat::kBurrToolsXml);
  EXPECT_EQ(sniff_puzzle_format("4 4 4\n1 1"), PuzzleFormat::kDesia);
  EXPECT_EQ(sniff_puzzle_format("  -4 4 4"), PuzzleFormat::kDesia);
  EXPECT_EQ(sniff_puzzle_format("4 4"), PuzzleFormat::kNone);
  EXPECT_EQ(sniff_puzzle_format("4 4 4x"), PuzzleFormat::kNone);
  EXPECT_EQ(sniff_puzzle_format("{\"format\": \"tsep-assembly\"}"), PuzzleFormat::kNone);
  EXPECT_EQ(sniff_puzzle_format("ISO-10303-21;"), PuzzleFormat::kNone);
  EXPECT_EQ(sniff_puzzle_format("solid x"), PuzzleFormat::kNone);
  // The suffix does not matter: a .puz file with BurrTools content is read as BurrTools.
  const TempFile renamed(read_bytes(kDir + "CubeInCage.xmpuzzle"), ".puz");
  EXPECT_EQ(read_assembly_file(renamed.path()).parts.size(), 6u);
}

TEST(PuzzleIo, VoxelsToBoxesIsExactAndMerges) {
  // A full 3x2x4 block is one box.
  std::vector<Voxel> block;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 4; ++z) block.push_back({x - 1, y + 5, z});
  const std::vector<Box3> one = detail::voxels_to_boxes(block);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].min.x, -1.0);
  EXPECT_EQ(one[0].min.y, 5.0);
  EXPECT_EQ(one[0].min.z, 0.0);
  EXPECT_EQ(one[0].max.x, 2.0);
  EXPECT_EQ(one[0].max.y, 7.0);
  EXPECT_EQ(one[0].max.z, 4.0);
  // Random sets: the boxes cover exactly the voxels, disjointly.
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Voxel> vs;
    VoxelSet want;
    const int n = 1 + trial % 5;
    const int density = 20 + static_cast<int>(rng() % 80);
    for (int x = 0; x < n + 1; ++x)
      for (int y = 0; y < n; ++y)
        for (int z = 0; z < n + 2; ++z) {
          if (static_cast<int>(rng() % 100) < density) {
            vs.push_back({x, y, z});
            want.insert({x, y, z});
            if (rng() % 7 == 0) vs.push_back({x, y, z});  // duplicates are ignored
          }
        }
    std::shuffle(vs.begin(), vs.end(), rng);
    Part p;
    p.kind = GeometryKind::kBoxes;
    p.boxes3 = detail::voxels_to_boxes(vs);
    EXPECT_LE(p.boxes3.size(), want.size());
    EXPECT_EQ(cells_of(p), want) << "trial " << trial;
  }
  // The puzzles' pieces need far fewer boxes than voxels.
  const Assembly pelikan = read_assembly_file(kDir + "PelikanBurr.xmpuzzle");
  std::size_t boxes = 0, voxels = 0;
  for (const Part& p : pelikan.parts) {
    boxes += p.boxes3.size();
    voxels += cells_of(p).size();
  }
  EXPECT_LT(boxes * 3, voxels);
}

}  // namespace
}  // namespace tsep
