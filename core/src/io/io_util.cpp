#include "io/io_util.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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

std::string brief_json(const nlohmann::json& v) {
  constexpr std::size_t kMax = 40;
  std::string s = v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (s.size() > kMax) {
    // Cut at a character boundary: messages stay valid UTF-8.
    std::size_t cut = kMax;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    s = s.substr(0, cut) + "...";
  }
  return s;
}

}  // namespace tsep::detail
