#include "io/io_util.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "io/json_util.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

std::string read_text_file(const std::string& path, std::size_t limit) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("cannot read " + path + ": is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw IoError("cannot open " + path + (err ? std::string(": ") + std::strerror(err) : ""));
  }
  if (limit != std::string::npos) {
    std::string head(limit, '\0');
    in.read(head.data(), static_cast<std::streamsize>(limit));
    if (in.bad()) throw IoError("cannot read " + path);
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError("cannot read " + path);
  return ss.str();
}

std::string quote(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string part_label(const std::string& name, std::size_t index) {
  if (name.empty()) return "part " + std::to_string(index);
  return "part " + quote(name);
}

std::string number_text(double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

double finite_number(const nlohmann::json& v, const std::string& what) {
  if (!v.is_number()) throw BadInputError(what + " is not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw BadInputError(what + " is not a finite number");
  return x;
}

namespace {

using nlohmann::json;

// Builds the same DOM as json::parse, but knows where it is. json::parse reports neither the
// JSON path of a syntax error nor the part a number that overflows a double (1e400) belongs to,
// and it silently keeps the last of two equal keys: a part with two "boxes" would lose one.
class LocatingBuilder final : public nlohmann::json_sax<json> {
 public:
  json root;
  std::string error;  // the one-line message when parsing stopped

  bool null() override { return put(json(nullptr)); }
  bool boolean(bool v) override { return put(json(v)); }
  bool number_integer(number_integer_t v) override { return put(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
  bool number_float(number_float_t v, const string_t& /*text*/) override { return put(json(v)); }
  bool string(string_t& v) override {
    capture_name(v);
    return put(json(std::move(v)));
  }
  bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t /*elements*/) override { return open(json::object(), false); }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      f.key = k;
      error = prefix() + "key " + quote(k) + " appears twice in one object (at " + path() + ")";
      return false;
    }
    f.key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t /*elements*/) override { return open(json::array(), true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t /*position*/, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& ex) override {
    const std::string where = path();
    const std::string at = where.empty() ? "" : " at " + where;
    if (dynamic_cast<const json::out_of_range*>(&ex) != nullptr) {
      // The only out_of_range of the parser: a number beyond the range of a double.
      error = prefix() + "number" + at + " does not fit a double (" + ex.what() + ")";
    } else {
      error = prefix() + "malformed JSON" + at + " (" + ex.what() + ")";
    }
    return false;
  }

 private:
  struct Frame {
    json* value = nullptr;
    bool is_array = false;
    std::size_t index = 0;  // arrays: the element being read
    std::string key;        // objects: the key whose value is being read
    std::set<std::string> keys;
  };

  // Element pointers stay valid: a container only grows while it is the innermost open one.
  json* insert(json&& v) {
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    Frame& f = frames_.back();
    if (f.is_array) {
      f.value->push_back(std::move(v));
      return &f.value->back();
    }
    json& slot = (*f.value)[f.key];
    slot = std::move(v);
    return &slot;
  }
  bool put(json&& v) {
    insert(std::move(v));
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    return true;
  }
  bool open(json&& container, bool is_array) {
    json* p = insert(std::move(container));
    Frame f;
    f.value = p;
    f.is_array = is_array;
    frames_.push_back(std::move(f));
    return true;
  }
  bool close() {
    frames_.pop_back();
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    return true;
  }
  bool in_parts() const {
    return frames_.size() >= 2 && !frames_[0].is_array && frames_[0].key == "parts" &&
           frames_[1].is_array;
  }
  void capture_name(const std::string& v) {
    if (frames_.size() == 3 && in_parts() && !frames_[2].is_array && frames_[2].key == "name") {
      names_[frames_[1].index] = v;
    }
  }
  // `part "frame": ` or `part 3: ` when the position lies inside parts[i], else "".
  std::string prefix() const {
    if (!in_parts()) return "";
    const std::size_t i = frames_[1].index;
    const auto it = names_.find(i);
    return detail::part_label(it == names_.end() ? "" : it->second, i) + ": ";
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.is_array) {
        p += '[';  // not "[" + s: GCC 12 warns falsely (-Wrestrict) on that form
        p += std::to_string(f.index);
        p += ']';
      } else if (!f.key.empty()) {
        if (!p.empty()) p += '.';
        p += f.key;
      }
    }
    return p;
  }

  std::vector<Frame> frames_;
  std::unordered_map<std::size_t, std::string> names_;  // parts[i].name, when already read
};

}  // namespace

nlohmann::json parse_document(const std::string& text) {
  LocatingBuilder builder;
  bool ok = false;
  try {
    ok = json::sax_parse(text, &builder);
  } catch (const json::exception& e) {
    throw BadInputError(std::string("unreadable JSON (") + e.what() + ")");
  }
  if (!ok) throw BadInputError(builder.error.empty() ? "malformed JSON" : builder.error);
  return std::move(builder.root);
}

namespace {

// v as compact JSON, but only as far as `limit` characters and 8 levels deep: a value nested a
// hundred thousand levels (a malformed file) would overflow the stack of a full dump.
void brief_into(const nlohmann::json& v, std::string& out, std::size_t limit, int depth) {
  if (out.size() > limit) return;
  if (!v.is_structured()) {
    out += v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return;
  }
  if (depth >= 8) {
    out += v.is_array() ? "[...]" : "{...}";
    return;
  }
  out += v.is_array() ? '[' : '{';
  bool first = true;
  for (auto it = v.begin(); it != v.end() && out.size() <= limit; ++it) {
    if (!first) out += ',';
    first = false;
    if (v.is_object()) {
      out +=
          nlohmann::json(it.key()).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      out += ':';
    }
    brief_into(*it, out, limit, depth + 1);
  }
  out += v.is_array() ? ']' : '}';
}

}  // namespace

std::string brief_json(const nlohmann::json& v) {
  constexpr std::size_t kMax = 40;
  std::string s;
  brief_into(v, s, kMax, 0);
  if (s.size() > kMax) {
    // Cut at a character boundary: messages stay valid UTF-8.
    std::size_t cut = kMax;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    s = s.substr(0, cut) + "...";
  }
  return s;
}

}  // namespace tsep::detail
