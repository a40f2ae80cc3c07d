// Generators of malformed user input for the fuzz tests (test_fuzz_*.cpp): random bytes,
// truncations, wrong types, extreme numbers, deep nesting, built from plausible inputs. Seeded
// (CLOGBOX_FUZZ_SEED overrides the seed), so a failure can be replayed.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/config_io.h"
#include "clogbox/journal.h"
#include "clogbox/number_format.h"
#include "commands.h"

namespace clogbox::fuzz {

inline uint64_t seed() {
  const char* s = std::getenv("CLOGBOX_FUZZ_SEED");
  return s ? std::strtoull(s, nullptr, 10) : 20240613;
}

class Gen {
 public:
  explicit Gen(uint64_t seed) : rng_(seed) {}
  size_t below(size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng_);
  }
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  template <typename T>
  const T& pick(const std::vector<T>& v) {
    return v[below(v.size())];
  }
  std::string bytes(size_t max_len) {
    std::string s(below(max_len + 1), '\0');
    for (auto& c : s) c = static_cast<char>(below(256));
    return s;
  }
  // A token that trips number parsers and type checks.
  std::string nasty() {
    static const std::vector<std::string> tokens = {"",
                                                    "0",
                                                    "-0",
                                                    "1",
                                                    "-1",
                                                    "3.5",
                                                    "1e400",
                                                    "-1e400",
                                                    "1e-400",
                                                    "nan",
                                                    "NaN",
                                                    "inf",
                                                    "-inf",
                                                    "Infinity",
                                                    "18446744073709551615",
                                                    "18446744073709551616",
                                                    "-9223372036854775809",
                                                    "9223372036854775807",
                                                    "2147483648",
                                                    "-2147483649",
                                                    "99999999999999999999",
                                                    "0x10",
                                                    "1e",
                                                    ".",
                                                    "+",
                                                    "-",
                                                    "+-1",
                                                    "1,5",
                                                    " 1",
                                                    "1 ",
                                                    "true",
                                                    "false",
                                                    "maybe",
                                                    "yes",
                                                    "null",
                                                    "disk",
                                                    "square",
                                                    "blob",
                                                    "refill",
                                                    "unclog",
                                                    "tap",
                                                    "\n",
                                                    "a\nb",
                                                    "\t",
                                                    "\x01",
                                                    "\xff\xfe",
                                                    "\"",
                                                    "'",
                                                    "{}",
                                                    "[]",
                                                    std::string(1000, '9'),
                                                    std::string(5000, 'x')};
    return pick(tokens);
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

inline ::testing::AssertionResult one_line(const std::string& message) {
  if (message.empty()) return ::testing::AssertionFailure() << "empty message";
  if (message.find('\n') != std::string::npos)
    return ::testing::AssertionFailure() << "message of several lines: " << message;
  return ::testing::AssertionSuccess();
}

// A JSON value of a random type, sometimes deeply nested or huge.
inline std::string json_value(Gen& g) {
  switch (g.below(9)) {
    case 0:
      return g.nasty();  // often not JSON at all
    case 1:
      return "\"" + g.nasty() + "\"";
    case 2: {
      const size_t depth = g.chance(0.04) ? 100000 : g.below(50);
      return std::string(depth, '[') + (g.chance(0.5) ? "1" : "") + std::string(depth, ']');
    }
    case 3: {
      const size_t depth = g.chance(0.04) ? 50000 : g.below(30);
      std::string s;
      for (size_t i = 0; i < depth; ++i) s += "{\"a\":";
      return s + "1" + std::string(depth, '}');
    }
    case 4:
      return g.pick(std::vector<std::string>{"true", "false", "null"});
    case 5:
      return std::to_string(static_cast<int64_t>(g.rng()()));
    case 6:
      return format_double(std::uniform_real_distribution<double>(-1e6, 1e6)(g.rng()));
    case 7:
      return "[" + g.nasty() + "," + g.nasty() + "]";
    default:
      return "1e" + std::to_string(g.below(700));
  }
}

inline std::string config_text(Gen& g) {
  static const std::string valid = config_to_json(Config{});
  switch (g.below(5)) {
    case 0:
      return g.bytes(200);
    case 1:
      return valid.substr(0, g.below(valid.size() + 1));  // truncated
    case 2: {
      std::string s = valid;  // bytes flipped
      for (size_t i = 0, n = 1 + g.below(5); i < n; ++i)
        s[g.below(s.size())] = static_cast<char>(g.below(256));
      return s;
    }
    default: {
      // An object of keys (valid, unknown, repeated) with values of any type.
      std::string s = "{";
      for (size_t i = 0, n = g.below(6); i < n; ++i) {
        const auto& fields = config_fields();
        const std::string key = g.chance(0.8) ? fields[g.below(fields.size())].name : g.nasty();
        s += (i ? "," : "") + std::string("\"") + key + "\":" + json_value(g);
      }
      return g.chance(0.9) ? s + "}" : s;
    }
  }
}

inline JournalRecord plausible_record(Gen& g) {
  JournalRecord r;
  r.shape = g.pick(std::vector<Shape>{Shape::kDisk, Shape::kSquare, Shape::kTriangle});
  r.aperture = 3.5;
  r.run = static_cast<int64_t>(g.below(1000));
  r.seed = g.rng()();
  r.outcome = Outcome::kClogged;
  r.s = static_cast<int>(g.below(100));
  r.remaining = 100 - r.s;
  r.duration_s = 1.25;
  r.state_hash = g.rng()();
  r.wall_s = 0.5;
  return r;
}

inline std::string journal_line(Gen& g) {
  std::string line = format_journal_record(plausible_record(g));
  line.pop_back();
  switch (g.below(5)) {
    case 0:
      return g.bytes(300);
    case 1:
      return line.substr(0, g.below(line.size() + 1));
    case 2: {
      for (size_t i = 0, n = 1 + g.below(4); i < n; ++i)
        line[g.below(line.size())] = static_cast<char>(g.below(256));
      return line;
    }
    default: {
      // One to three fields replaced by nasty tokens (commas added or lost now and then).
      std::vector<std::string> fields;
      size_t start = 0;
      for (size_t pos; (pos = line.find(',', start)) != std::string::npos; start = pos + 1)
        fields.push_back(line.substr(start, pos - start));
      fields.push_back(line.substr(start));
      for (size_t i = 0, n = 1 + g.below(3); i < n; ++i) fields[g.below(fields.size())] = g.nasty();
      if (g.chance(0.1)) fields.push_back("extra");
      if (g.chance(0.1)) fields.pop_back();
      std::string out;
      for (size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
      return out;
    }
  }
}

// Arguments for the configuration flags: real flag names (also --no-, --x=VALUE), nasty values.
inline std::vector<std::string> flag_args(Gen& g, const std::vector<std::string>& config_files) {
  std::vector<std::string> args;
  const auto& fields = config_fields();
  for (size_t i = 0, n = g.below(6); i < n; ++i) {
    const auto& field = fields[g.below(fields.size())];
    switch (g.below(6)) {
      case 0:
        args.push_back("--" + field.name);
        args.push_back(g.nasty());
        break;
      case 1:
        args.push_back("--" + field.name + "=" + g.nasty());
        break;
      case 2:
        args.push_back("--no-" + field.name + (g.chance(0.5) ? "=" + g.nasty() : ""));
        break;
      case 3:
        args.push_back("--config");
        args.push_back(g.pick(config_files));
        break;
      case 4:
        args.push_back(g.chance(0.5) ? g.bytes(20) : "--" + g.nasty());
        break;
      default:
        args.push_back("--" + field.name);
        break;
    }
  }
  return args;
}

inline std::vector<std::string> fuzz_config_files(Gen& g, const std::string& dir) {
  std::vector<std::string> files = {dir + "/missing.json", dir};  // absent, a directory
  for (int i = 0; i < 20; ++i) {
    files.push_back(dir + "/c" + std::to_string(i) + ".json");
    std::ofstream(files.back(), std::ios::binary) << config_text(g);
  }
  return files;
}

}  // namespace clogbox::fuzz
