// Text forms of a sweep: shape lists, aperture lists and ranges, shards.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "clogbox/batch.h"
#include "clogbox/config_io.h"

namespace clogbox {

namespace {

std::vector<std::string_view> split_commas(std::string_view text) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    size_t pos = text.find(',', start);
    out.push_back(text.substr(start, pos == std::string_view::npos ? pos : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

double round_significant(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return std::strtod(buf, nullptr);
}

std::string q(std::string_view s) {
  std::string out =
      "'";  // appended, not "'" + std::string: dodges a GCC 12 -Wrestrict false positive
  out.append(escape_control(s));  // a message stays on one line
  out += '\'';
  return out;
}

}  // namespace

std::vector<Shape> parse_shape_list(std::string_view text) {
  if (text == "all") return all_shapes();
  std::vector<Shape> out;
  for (auto item : split_commas(text)) {
    auto shape = parse_shape(item);
    if (!shape)
      throw std::invalid_argument("unknown shape " + q(item) + "; allowed: " +
                                  shape_names_joined() + " (comma-separated), or all");
    if (std::find(out.begin(), out.end(), *shape) == out.end()) out.push_back(*shape);
  }
  return out;
}

std::vector<double> parse_aperture_list(std::string_view text) {
  std::vector<double> out;
  auto add = [&](double d) {
    if (std::find(out.begin(), out.end(), d) == out.end()) out.push_back(d);
  };
  const std::string allowed = "; allowed: numbers and start:stop:step ranges, comma-separated";
  for (auto item : split_commas(text)) {
    if (item.find(':') == std::string_view::npos) {
      auto d = parse_double(item);
      if (!d || !std::isfinite(*d))
        throw std::invalid_argument("aperture " + q(item) + " is not a number" + allowed);
      add(*d);
      continue;
    }
    const size_t c1 = item.find(':'), c2 = item.find(':', c1 + 1);
    auto start = parse_double(item.substr(0, c1));
    auto stop = c2 == std::string_view::npos ? std::nullopt
                                             : parse_double(item.substr(c1 + 1, c2 - c1 - 1));
    auto step = c2 == std::string_view::npos ? std::nullopt : parse_double(item.substr(c2 + 1));
    if (!start || !stop || !step || !std::isfinite(*start) || !std::isfinite(*stop) ||
        !std::isfinite(*step))
      throw std::invalid_argument("aperture range " + q(item) + " is not start:stop:step" +
                                  allowed);
    if (*step <= 0 || *stop < *start)
      throw std::invalid_argument("aperture range " + q(item) +
                                  ": needs step > 0 and stop >= start");
    // Count the values first, allowing for rounding of the last one (2.5:4.5:0.1 includes 4.5).
    const double count = std::floor((*stop - *start) / *step + 1e-9);
    if (count > 10000)
      throw std::invalid_argument("aperture range " + q(item) + " has more than 10000 values");
    for (int i = 0; i <= static_cast<int>(count); ++i)
      add(round_significant(*start + i * *step, 12));
  }
  if (out.empty()) throw std::invalid_argument("no aperture given" + allowed);
  return out;
}

ShardSpec parse_shard(std::string_view text) {
  const std::string allowed = "; allowed: i/n with 0 <= i < n (0-based, as Slurm array ids)";
  const size_t slash = text.find('/');
  if (slash == std::string_view::npos)
    throw std::invalid_argument("shard " + q(text) + " is not i/n" + allowed);
  auto i = parse_int(text.substr(0, slash));
  auto n = parse_int(text.substr(slash + 1));
  if (!i || !n) throw std::invalid_argument("shard " + q(text) + " is not i/n" + allowed);
  if (*n < 1 || *n > 1000000 || *i < 0 || *i >= *n)
    throw std::invalid_argument("shard " + q(text) + " is out of range" + allowed);
  return {static_cast<int>(*i), static_cast<int>(*n)};
}

std::string format_shard(ShardSpec shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

}  // namespace clogbox
