// Readers of voxel puzzle files: BurrTools .xmpuzzle and DESIA .puz (docs/puzzles.md).
//
// BurrTools stores a puzzle as gzip-compressed XML: the shapes as voxel strings, and for each
// problem the pieces (shape ids with counts) and the solutions its solver found, each with an
// <assembly> of one placement per piece: "x y z t", the translation and the number of one of the
// 24 rotations of the cube (an unused piece of a problem with piece ranges is "x"). The XML
// parser here reads the subset these files use (elements, attributes, text, entities, comments,
// CDATA); anything else is reported as malformed, never guessed.
#include "io/puzzle_io.hpp"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <map>
#include <new>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "io/io_util.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

using Voxel = std::array<std::int64_t, 3>;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

// A decimal integer (optional '-'), the whole of s.
bool parse_int(std::string_view s, std::int64_t& out) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto res = std::from_chars(s.data(), end, out);
  return res.ec == std::errc() && res.ptr == end;
}

// s for a message: quoted, cut to a few dozen bytes.
std::string brief(std::string_view s) {
  constexpr std::size_t kMax = 40;
  if (s.size() <= kMax) return quote(std::string(s));
  return quote(std::string(s.substr(0, kMax))) + "...";
}

// Length of the valid UTF-8 sequence at s[i], or 0 when none starts there.
std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0) {
    n = 1;
    cp = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    n = 2;
    cp = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    n = 3;
    cp = c & 0x07;
  } else {
    return 0;
  }
  if (i + n >= s.size()) return 0;
  for (std::size_t k = 1; k <= n; ++k) {
    const auto d = static_cast<unsigned char>(s[i + k]);
    if ((d & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (d & 0x3F);
  }
  static constexpr std::uint32_t kMin[4] = {0, 0x80, 0x800, 0x10000};
  if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n + 1;
}

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Old BurrTools files declare no encoding and hold Latin-1 text (designers' names with umlauts);
// part names must be UTF-8 for the JSON output, so a byte that starts no valid UTF-8 sequence is
// read as Latin-1 (entities such as &#x263A; are UTF-8 already).
std::string utf8_name(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_sequence(s, i);
    if (n == 0) {
      append_utf8(out, static_cast<unsigned char>(s[i]));
      ++i;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

// ---- XML ------------------------------------------------------------------------------------

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;  // the character data directly inside, concatenated
  std::vector<XmlElement> children;
  std::size_t line = 0;

  const std::string* attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes) {
      if (k == key) return &v;
    }
    return nullptr;
  }
  const XmlElement* child(std::string_view key) const {
    for (const XmlElement& c : children) {
      if (c.name == key) return &c;
    }
    return nullptr;
  }
  std::vector<const XmlElement*> children_named(std::string_view key) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& c : children) {
      if (c.name == key) out.push_back(&c);
    }
    return out;
  }
};

// Deeper nesting is refused: BurrTools nests separations once per piece, far below this, and the
// DOM is destroyed recursively.
constexpr std::size_t kMaxXmlDepth = 2000;

class XmlParser {
 public:
  explicit XmlParser(std::string_view text) : s_(text) {}

  XmlElement parse() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
    XmlElement root;
    bool have_root = false;
    std::vector<XmlElement*> open;
    while (pos_ < s_.size()) {
      if (s_[pos_] != '<') {
        const std::size_t start = pos_;
        const std::size_t lt = s_.find('<', pos_);
        const std::size_t end = lt == std::string_view::npos ? s_.size() : lt;
        const std::string_view raw = s_.substr(start, end - start);
        if (open.empty()) {
          if (!trim(raw).empty()) fail("text outside the root element");
          advance_to(end);
        } else {
          decode_text(raw, open.back()->text);
          advance_to(end);
        }
        continue;
      }
      const std::string_view rest = s_.substr(pos_);
      if (rest.starts_with("<?")) {
        skip_past("?>", "processing instruction");
      } else if (rest.starts_with("<!--")) {
        skip_past("-->", "comment");
      } else if (rest.starts_with("<![CDATA[")) {
        if (open.empty()) fail("CDATA outside the root element");
        const std::size_t start = pos_ + 9;
        const std::size_t end = s_.find("]]>", start);
        if (end == std::string_view::npos) fail("unterminated CDATA section (truncated XML?)");
        open.back()->text.append(s_.substr(start, end - start));
        advance_to(end + 3);
      } else if (rest.starts_with("<!")) {
        if (have_root || !open.empty()) fail("a declaration (<!...>) inside the document");
        skip_declaration();
      } else if (rest.starts_with("</")) {
        const std::size_t tag_line = line_;
        advance_to(pos_ + 2);
        const std::string name = read_name();
        skip_blanks();
        expect('>', "'>' to end the closing tag </" + name);
        if (open.empty()) fail("closing tag </" + name + "> without an opening tag", tag_line);
        if (open.back()->name != name) {
          fail("closing tag </" + name + "> does not match <" + open.back()->name +
                   "> (opened at line " + std::to_string(open.back()->line) + ")",
               tag_line);
        }
        open.pop_back();
      } else {
        if (have_root && open.empty()) fail("a second root element");
        XmlElement element;
        element.line = line_;
        advance_to(pos_ + 1);
        element.name = read_name();
        const bool empty = read_attributes(element);
        XmlElement* placed = nullptr;
        if (open.empty()) {
          root = std::move(element);
          have_root = true;
          placed = &root;
        } else {
          // The pointers in `open` stay valid: only the innermost open element grows.
          open.back()->children.push_back(std::move(element));
          placed = &open.back()->children.back();
        }
        if (!empty) {
          if (open.size() >= kMaxXmlDepth) {
            fail("elements nested deeper than " + std::to_string(kMaxXmlDepth));
          }
          open.push_back(placed);
        }
      }
    }
    if (!open.empty()) {
      fail("the document ends inside <" + open.back()->name + "> (opened at line " +
           std::to_string(open.back()->line) + "): truncated XML");
    }
    if (!have_root) fail("no root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what, std::size_t line = 0) const {
    throw BadInputError("malformed XML at line " + std::to_string(line ? line : line_) + ": " +
                        what);
  }

  void advance_to(std::size_t to) {
    line_ += static_cast<std::size_t>(std::count(s_.begin() + pos_, s_.begin() + to, '\n'));
    pos_ = to;
  }

  void skip_past(std::string_view end, const char* what) {
    const std::size_t e = s_.find(end, pos_);
    if (e == std::string_view::npos) {
      fail(std::string("unterminated ") + what + " (truncated XML?)");
    }
    advance_to(e + end.size());
  }

  // <!DOCTYPE ...> with an optional internal subset in brackets.
  void skip_declaration() {
    int brackets = 0;
    for (std::size_t i = pos_ + 2; i < s_.size(); ++i) {
      const char c = s_[i];
      if (c == '[') ++brackets;
      if (c == ']') --brackets;
      if (c == '>' && brackets <= 0) {
        advance_to(i + 1);
        return;
      }
    }
    fail("unterminated declaration (truncated XML?)");
  }

  void skip_blanks() {
    std::size_t i = pos_;
    while (i < s_.size() && is_blank(s_[i])) ++i;
    advance_to(i);
  }

  void expect(char c, const std::string& what) {
    if (pos_ >= s_.size()) fail("the document ends where " + what + " is expected: truncated XML");
    if (s_[pos_] != c) fail("expected " + what + ", found " + brief(s_.substr(pos_, 1)));
    advance_to(pos_ + 1);
  }

  static bool name_char(char c, bool first) {
    const auto u = static_cast<unsigned char>(c);
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' || u >= 0x80) {
      return true;
    }
    return !first && ((c >= '0' && c <= '9') || c == '-' || c == '.');
  }

  std::string read_name() {
    std::size_t i = pos_;
    while (i < s_.size() && name_char(s_[i], i == pos_)) ++i;
    if (i == pos_) {
      if (pos_ >= s_.size()) fail("the document ends inside a tag: truncated XML");
      fail("expected a name, found " + brief(s_.substr(pos_, 1)));
    }
    std::string name(s_.substr(pos_, i - pos_));
    advance_to(i);
    return name;
  }

  // Reads the attributes up to '>' or '/>'; true for an empty element (<x/>).
  bool read_attributes(XmlElement& element) {
    while (true) {
      const std::size_t before = pos_;
      skip_blanks();
      if (pos_ >= s_.size()) {
        fail("the document ends inside <" + element.name + ">: truncated XML");
      }
      if (s_[pos_] == '>') {
        advance_to(pos_ + 1);
        return false;
      }
      if (s_.substr(pos_, 2) == "/>") {
        advance_to(pos_ + 2);
        return true;
      }
      if (pos_ == before) fail("expected a blank between attributes in <" + element.name + ">");
      std::string key = read_name();
      skip_blanks();
      expect('=', "'=' after attribute " + key);
      skip_blanks();
      if (pos_ >= s_.size()) fail("the document ends inside <" + element.name + ">: truncated XML");
      const char q = s_[pos_];
      if (q != '"' && q != '\'') fail("attribute " + key + " has no quoted value");
      const std::size_t start = pos_ + 1;
      const std::size_t end = s_.find(q, start);
      if (end == std::string_view::npos) fail("unterminated attribute value (truncated XML?)");
      const std::string_view raw = s_.substr(start, end - start);
      if (raw.find('<') != std::string_view::npos) fail("'<' in the value of attribute " + key);
      std::string value;
      decode_text(raw, value);
      if (element.attribute(key) != nullptr) {
        fail("attribute " + key + " appears twice in <" + element.name + ">");
      }
      element.attributes.emplace_back(std::move(key), std::move(value));
      advance_to(end + 1);
    }
  }

  // Appends raw with its entity and character references replaced.
  void decode_text(std::string_view raw, std::string& out) const {
    std::size_t i = 0;
    while (i < raw.size()) {
      const std::size_t amp = raw.find('&', i);
      if (amp == std::string_view::npos) {
        out.append(raw.substr(i));
        return;
      }
      out.append(raw.substr(i, amp - i));
      const std::size_t semi = raw.find(';', amp);
      if (semi == std::string_view::npos || semi - amp > 12) fail("a '&' that starts no reference");
      const std::string_view ref = raw.substr(amp + 1, semi - amp - 1);
      if (ref == "lt") {
        out += '<';
      } else if (ref == "gt") {
        out += '>';
      } else if (ref == "amp") {
        out += '&';
      } else if (ref == "quot") {
        out += '"';
      } else if (ref == "apos") {
        out += '\'';
      } else if (ref.starts_with("#")) {
        const bool hex = ref.size() > 1 && (ref[1] == 'x' || ref[1] == 'X');
        const std::string_view digits = ref.substr(hex ? 2 : 1);
        std::uint32_t cp = 0;
        const auto res =
            std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
        if (digits.empty() || res.ec != std::errc() || res.ptr != digits.data() + digits.size() ||
            cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
          fail("bad character reference &" + std::string(ref) + ";");
        }
        append_utf8(out, cp);
      } else {
        fail("unknown entity &" + std::string(ref) + ";");
      }
      i = semi + 1;
    }
  }

  std::string_view s_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

// ---- BurrTools ------------------------------------------------------------------------------

// BurrTools' transformation numbers 0..23 (its cube grid's table of 3x3 rotation matrices,
// written here one signed axis per row); the mirror images 24..47 follow from them.
constexpr std::array<std::array<int, 3>, 24> kRotations24 = {{
    {1, 2, 3},  {1, -3, 2},  {1, -2, -3},  {1, 3, -2},   {-3, 2, 1},   {-2, -3, 1},
    {3, -2, 1}, {2, 3, 1},   {-1, 2, -3},  {-1, -3, -2}, {-1, -2, 3},  {-1, 3, 2},
    {3, 2, -1}, {2, -3, -1}, {-3, -2, -1}, {-2, 3, -1},  {-2, 1, 3},   {3, 1, 2},
    {2, 1, -3}, {-3, 1, -2}, {2, -1, 3},   {-3, -1, 2},  {-2, -1, -3}, {3, -1, -2},
}};

constexpr std::array<std::array<int, 3>, 48> make_rotations48() {
  std::array<std::array<int, 3>, 48> t{};
  for (int k = 0; k < 24; ++k) {
    t[k] = kRotations24[k];
    // R diag(-1, 1, 1): the rows that read x read -x.
    for (int r = 0; r < 3; ++r) {
      const int a = kRotations24[k][r];
      t[k + 24][r] = (a == 1 || a == -1) ? -a : a;
    }
  }
  return t;
}

// A transformation number with this value means "not placed" in older files ("x" in newer).
constexpr std::int64_t kUnplacedTransformation = 255;

// Placement coordinates beyond this are refused: voxel coordinates stay exact in doubles and
// far from overflow.
constexpr std::int64_t kMaxCoordinate = std::int64_t{1} << 30;

const char* grid_name(std::int64_t type) {
  switch (type) {
    case 0:
      return "cubes";
    case 1:
      return "triangular prisms";
    case 2:
      return "spheres";
    case 3:
      return "rhombic tetrahedra";
    case 4:
      return "tetra-octahedra";
    default:
      return nullptr;
  }
}

std::int64_t int_attribute(const XmlElement& e, const char* key, const std::string& what,
                           bool required, std::int64_t fallback = 0) {
  const std::string* v = e.attribute(key);
  if (v == nullptr) {
    if (required) {
      throw BadInputError(what + " (line " + std::to_string(e.line) + ") has no attribute " + key);
    }
    return fallback;
  }
  std::int64_t out = 0;
  if (!parse_int(trim(*v), out)) {
    throw BadInputError(what + " (line " + std::to_string(e.line) + "): attribute " + key +
                        " is not an integer (got " + brief(*v) + ")");
  }
  return out;
}

// One shape of the puzzle: its filled voxels (state '#' fixed or '+' variable; colours are
// irrelevant for the geometry) and its hotspot.
struct Shape {
  std::vector<Voxel> voxels;
  Voxel hotspot{0, 0, 0};
};

std::string shape_label(std::size_t id) { return "shape " + std::to_string(id); }

Shape read_shape(const XmlElement& e, std::size_t id) {
  const std::string what = shape_label(id);
  std::int64_t size[3];
  static const char* const kSize[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    size[a] = int_attribute(e, kSize[a], what, true);
    if (size[a] < 0) {
      throw BadInputError(what + ": negative size " + kSize[a] + "=" + std::to_string(size[a]));
    }
  }
  // Overflow-safe: each factor is checked against the limit before the next product.
  std::int64_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    if (size[a] > kMaxPuzzleVoxels) {
      cells = kMaxPuzzleVoxels + 1;
      break;
    }
    cells *= size[a];
    if (cells > kMaxPuzzleVoxels) break;
  }
  if (cells > kMaxPuzzleVoxels) {
    throw BadInputError(what + ": " + std::to_string(size[0]) + "x" + std::to_string(size[1]) +
                        "x" + std::to_string(size[2]) + " voxels, more than the limit of " +
                        std::to_string(kMaxPuzzleVoxels));
  }
  const std::int64_t type = int_attribute(e, "type", what, false, 0);
  if (type != 0) {
    throw BadInputError(what + ": voxel type " + std::to_string(type) +
                        " is not supported (BurrTools writes type 0, a voxel string)");
  }
  Shape shape;
  static const char* const kHot[3] = {"hx", "hy", "hz"};
  for (int a = 0; a < 3; ++a) {
    shape.hotspot[a] = int_attribute(e, kHot[a], what, false, 0);
    if (shape.hotspot[a] < -kMaxCoordinate || shape.hotspot[a] > kMaxCoordinate) {
      throw BadInputError(what + ": hotspot " + kHot[a] + " out of range");
    }
  }
  std::int64_t index = 0;
  for (const char c : e.text) {
    if (c == '#' || c == '+' || c == '_') {
      if (index >= cells) {
        throw BadInputError(what + ": the voxel string has more cells than " +
                            std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" +
                            std::to_string(size[2]) + " = " + std::to_string(cells));
      }
      if (c != '_') {
        // BurrTools' order: x fastest, then y, then z.
        shape.voxels.push_back(
            {index % size[0], (index / size[0]) % size[1], index / (size[0] * size[1])});
      }
      ++index;
    } else if ((c >= '0' && c <= '9') || is_blank(c)) {
      // A colour number after a voxel; blanks from pretty-printing.
    } else {
      throw BadInputError(what + ": unexpected character " + brief(std::string_view(&c, 1)) +
                          " in the voxel string (expected '_', '#', '+' or colour digits)");
    }
  }
  if (index != cells) {
    throw BadInputError(what + ": the voxel string has " + std::to_string(index) +
                        " cells, but the size " + std::to_string(size[0]) + "x" +
                        std::to_string(size[1]) + "x" + std::to_string(size[2]) + " needs " +
                        std::to_string(cells));
  }
  return shape;
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The pieces of a problem, in BurrTools' order: each <shape> entry of the problem contributes
// `count` (or `max`, with piece ranges) consecutive pieces of that shape.
std::vector<std::size_t> problem_pieces(const XmlElement& problem, std::size_t shape_count,
                                        const std::string& what) {
  std::vector<std::size_t> pieces;
  const XmlElement* shapes = problem.child("shapes");
  if (shapes == nullptr) throw BadInputError(what + " has no <shapes> (no pieces)");
  std::int64_t total = 0;
  for (const XmlElement* s : shapes->children_named("shape")) {
    const std::string label = what + ": a <shape> entry";
    const std::int64_t id = int_attribute(*s, "id", label, true);
    if (id < 0 || static_cast<std::uint64_t>(id) >= shape_count) {
      throw BadInputError(label + " (line " + std::to_string(s->line) + ") refers to shape " +
                          std::to_string(id) + ", but the puzzle has " +
                          plural(shape_count, "shape", "shapes"));
    }
    std::int64_t count = 1;
    if (s->attribute("count") != nullptr) {
      count = int_attribute(*s, "count", label, true);
    } else if (s->attribute("max") != nullptr) {
      count = int_attribute(*s, "max", label, true);
    }
    if (count < 0 || count > kMaxPuzzlePieces || total + count > kMaxPuzzlePieces) {
      throw BadInputError(label + " (line " + std::to_string(s->line) + "): piece count " +
                          std::to_string(count) + " is negative or beyond the limit of " +
                          std::to_string(kMaxPuzzlePieces) + " pieces");
    }
    total += count;
    pieces.insert(pieces.end(), static_cast<std::size_t>(count), static_cast<std::size_t>(id));
  }
  return pieces;
}

struct Placement {
  bool placed = false;
  std::int64_t t[3] = {0, 0, 0};
  int transformation = 0;
};

std::vector<Placement> read_placements(const XmlElement& assembly, std::size_t piece_count,
                                       const std::string& what) {
  std::vector<std::string_view> tokens;
  const std::string_view text = assembly.text;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_blank(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_blank(text[i])) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  std::vector<Placement> out;
  out.reserve(piece_count);
  std::size_t k = 0;
  const std::string at = what + ": the <assembly> (line " + std::to_string(assembly.line) + ")";
  while (k < tokens.size()) {
    if (out.size() == piece_count) {
      throw BadInputError(at + " has more placements than the problem's " +
                          plural(piece_count, "piece", "pieces"));
    }
    Placement p;
    if (tokens[k] == "x") {
      ++k;
      out.push_back(p);
      continue;
    }
    if (k + 4 > tokens.size()) {
      throw BadInputError(at + ": piece " + std::to_string(out.size()) +
                          " has an incomplete placement (expected x y z transformation)");
    }
    std::int64_t v[4];
    for (int j = 0; j < 4; ++j) {
      if (!parse_int(tokens[k + j], v[j])) {
        throw BadInputError(at + ": piece " + std::to_string(out.size()) + ": " +
                            brief(tokens[k + j]) + " is not an integer");
      }
    }
    k += 4;
    if (v[3] != kUnplacedTransformation) {
      if (v[3] < 0 || v[3] >= 48) {
        throw BadInputError(at + ": piece " + std::to_string(out.size()) + " has transformation " +
                            std::to_string(v[3]) +
                            " (the cube grid has 0..23, and 24..47 for mirror images)");
      }
      for (int j = 0; j < 3; ++j) {
        if (v[j] < -kMaxCoordinate || v[j] > kMaxCoordinate) {
          throw BadInputError(at + ": piece " + std::to_string(out.size()) +
                              ": position out of range (" + std::to_string(v[j]) + ")");
        }
        p.t[j] = v[j];
      }
      p.placed = true;
      p.transformation = static_cast<int>(v[3]);
    }
    out.push_back(p);
  }
  if (out.size() != piece_count) {
    throw BadInputError(at + " places " + std::to_string(out.size()) + " of the problem's " +
                        plural(piece_count, "piece", "pieces"));
  }
  return out;
}

Part make_voxel_part(std::string name, std::vector<Voxel> voxels) {
  Part part;
  part.name = std::move(name);
  part.kind = GeometryKind::kBoxes;
  part.boxes3 = voxels_to_boxes(std::move(voxels));
  return part;
}

// Unique names: `base`, or base#2, base#3, ... when taken.
std::string unique_name(const std::string& base, std::size_t first, std::set<std::string>& used) {
  std::string name = first <= 1 ? base : base + "#" + std::to_string(first);
  for (std::size_t n = std::max<std::size_t>(first, 1) + 1; used.count(name) != 0; ++n) {
    name = base + "#" + std::to_string(n);
  }
  used.insert(name);
  return name;
}

Assembly voxel_assembly() {
  Assembly a;
  a.dimension = 3;
  a.units = "unit";  // one voxel edge; the files have no physical unit
  a.tolerance = 0.0;
  return a;
}

}  // namespace

const std::array<std::array<int, 3>, 48> kBurrToolsRotations = make_rotations48();

PuzzleFormat sniff_puzzle_format(std::string_view bytes) {
  if (bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
      static_cast<unsigned char>(bytes[1]) == 0x8b) {
    return PuzzleFormat::kBurrToolsGzip;
  }
  std::string_view s = bytes;
  if (s.starts_with("\xEF\xBB\xBF")) s.remove_prefix(3);
  std::size_t i = 0;
  while (i < s.size() && is_blank(s[i])) ++i;
  if (i < s.size() && s[i] == '<') return PuzzleFormat::kBurrToolsXml;
  // Three integers: "nx ny nz" (a sign is allowed so that negative sizes get their message).
  for (int n = 0; n < 3; ++n) {
    while (i < s.size() && is_blank(s[i])) ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    if (i == start) return PuzzleFormat::kNone;
    if (i < s.size() && !is_blank(s[i])) return PuzzleFormat::kNone;
  }
  return PuzzleFormat::kDesia;
}

std::string gunzip(std::string_view data, std::size_t max_bytes) {
  z_stream zs{};
  // 16 + MAX_WBITS: gzip wrapper only (header, CRC-32 and length are checked by zlib).
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) throw std::bad_alloc();
  struct End {
    z_stream* z;
    ~End() { inflateEnd(z); }
  } end{&zs};

  std::string out;
  std::array<unsigned char, 1 << 16> buf{};
  std::size_t offset = 0;
  bool stream_end = false;
  while (true) {
    if (zs.avail_in == 0 && offset < data.size()) {
      const std::size_t n = std::min<std::size_t>(data.size() - offset, UINT_MAX / 2);
      // zlib does not write through next_in; its type lacks const only for old compilers.
      zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data() + offset));
      zs.avail_in = static_cast<uInt>(n);
      offset += n;
    }
    zs.next_out = buf.data();
    zs.avail_out = static_cast<uInt>(buf.size());
    const int rc = inflate(&zs, Z_NO_FLUSH);
    const std::size_t produced = buf.size() - zs.avail_out;
    if (out.size() + produced > max_bytes) {
      throw BadInputError("gzip data decompress to more than " + std::to_string(max_bytes >> 20) +
                          " MiB (the limit for a puzzle file)");
    }
    out.append(reinterpret_cast<const char*>(buf.data()), produced);
    if (rc == Z_STREAM_END) {
      stream_end = true;
      // Another gzip member may follow (concatenated .gz files); anything else is ignored.
      const std::size_t consumed = offset - zs.avail_in;
      if (data.size() - consumed >= 2 && static_cast<unsigned char>(data[consumed]) == 0x1f &&
          static_cast<unsigned char>(data[consumed + 1]) == 0x8b) {
        if (inflateReset(&zs) != Z_OK) throw std::bad_alloc();
        stream_end = false;
        continue;
      }
      break;
    }
    if (rc == Z_MEM_ERROR) throw std::bad_alloc();
    if (rc != Z_OK && rc != Z_BUF_ERROR) {
      throw BadInputError(std::string("corrupt gzip data (") + (zs.msg ? zs.msg : "zlib error") +
                          ")");
    }
    // No output and no input left: the data end before the stream does.
    if (produced == 0 && zs.avail_in == 0 && offset >= data.size()) break;
  }
  if (!stream_end) {
    throw BadInputError("truncated gzip data: the compressed stream ends after " +
                        std::to_string(out.size()) + " decompressed bytes, before its end");
  }
  return out;
}

Assembly parse_burrtools(std::string_view bytes, const ReadOptions& options) {
  if (sniff_puzzle_format(bytes) == PuzzleFormat::kBurrToolsGzip) {
    const std::string xml = gunzip(bytes);
    if (sniff_puzzle_format(xml) != PuzzleFormat::kBurrToolsXml) {
      throw BadInputError("gzip-compressed data that are not XML (not a BurrTools puzzle)");
    }
    return parse_burrtools_xml(xml, options);
  }
  return parse_burrtools_xml(bytes, options);
}

Assembly parse_burrtools_xml(std::string_view xml, const ReadOptions& options) {
  if (options.problem < 0) {
    throw BadInputError("problem index " + std::to_string(options.problem) + " is negative");
  }
  if (options.solution < 0) {
    throw BadInputError("solution index " + std::to_string(options.solution) + " is negative");
  }
  const XmlElement root = XmlParser(xml).parse();
  if (root.name != "puzzle") {
    throw BadInputError("not a BurrTools puzzle (the XML root element is <" + root.name +
                        ">, expected <puzzle>)");
  }
  if (const XmlElement* grid = root.child("gridType")) {
    const std::int64_t type = int_attribute(*grid, "type", "<gridType>", false, 0);
    if (type != 0) {
      const char* name = grid_name(type);
      throw UnsupportedError(std::string("BurrTools grid ") +
                             (name ? std::string("\"") + name + "\"" : std::string("type")) +
                             " (gridType " + std::to_string(type) +
                             ") is not supported: only the cube grid (gridType 0) is read");
    }
  }
  const XmlElement* shapes_node = root.child("shapes");
  const std::vector<const XmlElement*> shape_nodes =
      shapes_node ? shapes_node->children_named("voxel") : std::vector<const XmlElement*>{};
  const XmlElement* problems_node = root.child("problems");
  const std::vector<const XmlElement*> problems =
      problems_node ? problems_node->children_named("problem") : std::vector<const XmlElement*>{};
  const auto p = static_cast<std::size_t>(options.problem);
  if (p >= problems.size()) {
    throw BadInputError(
        "problem " + std::to_string(p) + " does not exist: the puzzle has " +
        plural(problems.size(), "problem", "problems") +
        (problems.empty() ? "" : " (0.." + std::to_string(problems.size() - 1) + ")"));
  }
  const XmlElement& problem = *problems[p];
  const std::string what = "problem " + std::to_string(p);
  const std::vector<std::size_t> piece_shapes = problem_pieces(problem, shape_nodes.size(), what);

  const XmlElement* solutions_node = problem.child("solutions");
  const std::vector<const XmlElement*> solutions = solutions_node
                                                       ? solutions_node->children_named("solution")
                                                       : std::vector<const XmlElement*>{};
  if (solutions.empty()) {
    throw BadInputError("the puzzle has no stored assembled solution for problem " +
                        std::to_string(p) +
                        " (BurrTools keeps solutions only after its solver ran)");
  }
  const auto s = static_cast<std::size_t>(options.solution);
  if (s >= solutions.size()) {
    throw BadInputError("solution " + std::to_string(s) + " does not exist: problem " +
                        std::to_string(p) + " has " +
                        plural(solutions.size(), "stored solution", "stored solutions") + " (0.." +
                        std::to_string(solutions.size() - 1) + ")");
  }
  const std::string where = what + ", solution " + std::to_string(s);
  const XmlElement* assembly_node = solutions[s]->child("assembly");
  if (assembly_node == nullptr) throw BadInputError(where + " has no <assembly>");
  const std::vector<Placement> placements =
      read_placements(*assembly_node, piece_shapes.size(), where);

  std::map<std::size_t, Shape> shape_cache;
  std::map<std::size_t, std::size_t> instances;  // shape id -> pieces named so far
  std::set<std::string> used_names;
  Assembly assembly = voxel_assembly();
  std::int64_t total_voxels = 0;
  for (std::size_t i = 0; i < placements.size(); ++i) {
    const Placement& pl = placements[i];
    if (!pl.placed) continue;
    const std::size_t id = piece_shapes[i];
    auto it = shape_cache.find(id);
    if (it == shape_cache.end())
      it = shape_cache.emplace(id, read_shape(*shape_nodes[id], id)).first;
    const Shape& shape = it->second;

    const std::string* raw_name = shape_nodes[id]->attribute("name");
    const std::string trimmed = raw_name ? std::string(trim(*raw_name)) : std::string();
    // BurrTools shows unnamed shapes as S1, S2, ... (its shape number from 1).
    const std::string base = trimmed.empty() ? "S" + std::to_string(id + 1) : utf8_name(trimmed);
    const std::string name = unique_name(base, ++instances[id], used_names);
    if (shape.voxels.empty()) {
      throw BadInputError(where + ": piece " + std::to_string(i) + " (" + quote(name) + ", " +
                          shape_label(id) + ") has no filled voxels");
    }
    total_voxels += static_cast<std::int64_t>(shape.voxels.size());
    if (total_voxels > kMaxPuzzleVoxels) {
      throw BadInputError(where + ": the pieces have more than " +
                          std::to_string(kMaxPuzzleVoxels) + " voxels together");
    }
    // The placed voxel: translation + R (v - hotspot); BurrTools puts the rotated hotspot at the
    // placement's position.
    const std::array<int, 3>& rot =
        kBurrToolsRotations[static_cast<std::size_t>(pl.transformation)];
    std::vector<Voxel> voxels;
    voxels.reserve(shape.voxels.size());
    for (const Voxel& v : shape.voxels) {
      Voxel w{};
      for (int r = 0; r < 3; ++r) {
        const int a = rot[r];
        const int axis = (a < 0 ? -a : a) - 1;
        const std::int64_t c = v[axis] - shape.hotspot[axis];
        w[r] = pl.t[r] + (a < 0 ? -c : c);
      }
      voxels.push_back(w);
    }
    assembly.parts.push_back(make_voxel_part(name, std::move(voxels)));
  }
  if (assembly.parts.empty()) throw BadInputError(where + " places no pieces");
  return assembly;
}

Assembly parse_desia_puz(std::string_view text) {
  std::size_t i = 0;
  std::size_t line = 1;
  // The next whitespace-separated token, or empty at the end.
  auto next = [&]() -> std::string_view {
    while (i < text.size() && (is_blank(text[i]) || text[i] == '\f' || text[i] == '\v')) {
      if (text[i] == '\n') ++line;
      ++i;
    }
    const std::size_t start = i;
    while (i < text.size() && !is_blank(text[i]) && text[i] != '\f' && text[i] != '\v') ++i;
    return text.substr(start, i - start);
  };
  std::int64_t size[3];
  static const char* const kSize[3] = {"nx", "ny", "nz"};
  for (int a = 0; a < 3; ++a) {
    const std::string_view tok = next();
    if (tok.empty()) throw BadInputError("DESIA .puz: the header \"nx ny nz\" is incomplete");
    if (!parse_int(tok, size[a])) {
      throw BadInputError(std::string("DESIA .puz: ") + kSize[a] + " is not an integer (got " +
                          brief(tok) + ")");
    }
    if (size[a] <= 0) {
      throw BadInputError(std::string("DESIA .puz: ") + kSize[a] + " must be positive (got " +
                          std::to_string(size[a]) + ")");
    }
  }
  if (size[0] > kMaxPuzzleVoxels || size[1] > kMaxPuzzleVoxels || size[2] > kMaxPuzzleVoxels ||
      size[0] * size[1] > kMaxPuzzleVoxels || size[0] * size[1] * size[2] > kMaxPuzzleVoxels) {
    throw BadInputError("DESIA .puz: " + std::to_string(size[0]) + "x" + std::to_string(size[1]) +
                        "x" + std::to_string(size[2]) + " voxels, more than the limit of " +
                        std::to_string(kMaxPuzzleVoxels));
  }
  const std::int64_t cells = size[0] * size[1] * size[2];
  std::map<std::int64_t, std::vector<Voxel>> pieces;
  for (std::int64_t k = 0; k < cells; ++k) {
    const std::string_view tok = next();
    if (tok.empty()) {
      throw BadInputError("DESIA .puz: truncated: " + std::to_string(k) + " of " +
                          std::to_string(cells) + " voxel labels");
    }
    std::int64_t label = 0;
    if (!parse_int(tok, label) || label < 0) {
      throw BadInputError("DESIA .puz: line " + std::to_string(line) + ": voxel label " +
                          brief(tok) + " is not a non-negative integer");
    }
    if (label == 0) continue;
    // x fastest, then y (the rows of a block), then z (the blocks), as docs/puzzles.md says.
    pieces[label].push_back({k % size[0], (k / size[0]) % size[1], k / (size[0] * size[1])});
  }
  if (!next().empty()) {
    throw BadInputError("DESIA .puz: line " + std::to_string(line) + ": more than " +
                        std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" +
                        std::to_string(size[2]) + " = " + std::to_string(cells) + " voxel labels");
  }
  if (pieces.empty()) throw BadInputError("DESIA .puz: every voxel label is 0 (no pieces)");
  Assembly assembly = voxel_assembly();
  for (auto& [label, voxels] : pieces) {
    assembly.parts.push_back(make_voxel_part("piece " + std::to_string(label), std::move(voxels)));
  }
  return assembly;
}

std::vector<Box3> voxels_to_boxes(std::vector<Voxel> voxels) {
  // Sorted by (z, y, x): the runs of one row are consecutive.
  std::sort(voxels.begin(), voxels.end(), [](const Voxel& a, const Voxel& b) {
    return std::tie(a[2], a[1], a[0]) < std::tie(b[2], b[1], b[0]);
  });
  voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());

  // Half-open integer boxes [lo, hi).
  struct IBox {
    std::int64_t lo[3], hi[3];
  };
  // 1. Runs along x.
  std::vector<IBox> runs;
  for (std::size_t i = 0; i < voxels.size();) {
    std::size_t j = i + 1;
    while (j < voxels.size() && voxels[j][2] == voxels[i][2] && voxels[j][1] == voxels[i][1] &&
           voxels[j][0] == voxels[j - 1][0] + 1) {
      ++j;
    }
    runs.push_back({{voxels[i][0], voxels[i][1], voxels[i][2]},
                    {voxels[j - 1][0] + 1, voxels[i][1] + 1, voxels[i][2] + 1}});
    i = j;
  }
  // 2./3. Merge along axis `a` (1: y, 2: z) the boxes that agree on the axes below it and touch:
  // boxes come sorted by their lower corner along a, so the box that ends at a box's start and
  // has the same extent below is the open one with that key.
  auto merge = [](const std::vector<IBox>& in, int a) {
    using Key = std::array<std::int64_t, 5>;
    std::vector<IBox> out;
    std::map<Key, std::size_t> open;  // extent on the lower axes, lo on the higher one -> out
    for (const IBox& b : in) {
      Key key{};
      std::size_t n = 0;
      for (int k = 0; k < a; ++k) {
        key[n++] = b.lo[k];
        key[n++] = b.hi[k];
      }
      for (int k = a + 1; k < 3; ++k) key[n++] = b.lo[k];
      const auto it = open.find(key);
      if (it != open.end() && out[it->second].hi[a] == b.lo[a]) {
        out[it->second].hi[a] = b.hi[a];
      } else {
        open[key] = out.size();
        out.push_back(b);
      }
    }
    return out;
  };
  // merge keeps the order of the first box of each merged group: the rectangles come sorted by
  // (z, y, x) of their lower corner, as merging along z needs.
  std::vector<IBox> boxes = merge(merge(runs, 1), 2);
  std::sort(boxes.begin(), boxes.end(), [](const IBox& a, const IBox& b) {
    return std::tie(a.lo[2], a.lo[1], a.lo[0]) < std::tie(b.lo[2], b.lo[1], b.lo[0]);
  });
  std::vector<Box3> result;
  result.reserve(boxes.size());
  for (const IBox& b : boxes) {
    result.push_back(
        {{static_cast<double>(b.lo[0]), static_cast<double>(b.lo[1]), static_cast<double>(b.lo[2])},
         {static_cast<double>(b.hi[0]), static_cast<double>(b.hi[1]),
          static_cast<double>(b.hi[2])}});
  }
  return result;
}

}  // namespace tsep::detail
