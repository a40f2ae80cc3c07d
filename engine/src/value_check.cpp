// Range checks of command-line values, with short readable ranges: one wording for both programs.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include "clogbox/config_io.h"
#include "clogbox/number_format.h"

namespace clogbox {

namespace {

std::string quoted(std::string_view text) {
  std::string out = "'";
  out.append(escape_control(text));
  out += '\'';
  return out;
}

std::string integer_range(int64_t lo, int64_t hi) {
  constexpr int64_t kMin = std::numeric_limits<int64_t>::min();
  constexpr int64_t kMax = std::numeric_limits<int64_t>::max();
  if (lo == kMin && hi == kMax) return "any integer";
  if (hi == kMax) return "integers >= " + std::to_string(lo);
  if (lo == kMin) return "integers <= " + std::to_string(hi);
  return "integers from " + std::to_string(lo) + " to " + std::to_string(hi);
}

std::string real_range(double lo, double hi) {
  const bool low = std::isfinite(lo), high = std::isfinite(hi);
  if (!low && !high) return "any finite number";
  if (!high) return "numbers >= " + format_double(lo);
  if (!low) return "numbers <= " + format_double(hi);
  return format_double(lo) + " to " + format_double(hi);
}

}  // namespace

std::optional<std::string> check_integer_text(std::string_view text, int64_t lo, int64_t hi) {
  const auto v = parse_int(text);
  if (!v) {
    // All digits but too many for 64 bits: out of range, not malformed.
    std::string_view digits = text;
    if (!digits.empty() && (digits.front() == '+' || digits.front() == '-'))
      digits.remove_prefix(1);
    const bool whole = !digits.empty() && digits.find_first_not_of("0123456789") == digits.npos;
    return quoted(text) + (whole ? " is out of range" : " is not an integer") +
           "; allowed: " + integer_range(lo, hi);
  }
  if (*v < lo || *v > hi)
    return quoted(text) + " is out of range; allowed: " + integer_range(lo, hi);
  return std::nullopt;
}

std::optional<std::string> check_real_text(std::string_view text, double lo, double hi) {
  const auto v = parse_double(text);
  if (!v || !std::isfinite(*v))
    return quoted(text) + " is not a finite number; allowed: " + real_range(lo, hi);
  if (*v < lo || *v > hi) return quoted(text) + " is out of range; allowed: " + real_range(lo, hi);
  return std::nullopt;
}

std::string escape_control(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      static const char* const kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

std::optional<std::string> check_output_file(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return std::string("the output path is empty");
  std::error_code ec;
  const std::string shown = escape_control(path);
  if (fs::is_directory(path, ec)) return shown + ": is a directory";
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    return shown + ": directory " + escape_control(dir.string()) + " does not exist";
  if (access(dir.c_str(), W_OK) != 0)
    return shown + ": directory " + escape_control(dir.string()) + " is not writable";
  return std::nullopt;
}

std::optional<std::string> check_config_text(std::string_view name, std::string_view text) {
  Config scratch;
  return set_config_field(scratch, name, text);
}

}  // namespace clogbox
