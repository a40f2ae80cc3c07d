// Fuzzing every parser of user input with generated malformed inputs: random bytes, truncations,
// wrong types, extreme numbers, deep nesting. Each input is either accepted or refused with the
// parser's own error type and a one-line message; nothing crashes, hangs or throws anything else.
// Seeded (CLOGBOX_FUZZ_SEED overrides the seed), so a failure can be replayed.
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
#include "commands.h"
#ifdef CLOGBOX_FUZZ_VIEWER
#include "options.h"
#endif

using namespace clogbox;

namespace {

uint64_t seed() {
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

::testing::AssertionResult one_line(const std::string& message) {
  if (message.empty()) return ::testing::AssertionFailure() << "empty message";
  if (message.find('\n') != std::string::npos)
    return ::testing::AssertionFailure() << "message of several lines: " << message;
  return ::testing::AssertionSuccess();
}

// A JSON value of a random type, sometimes deeply nested or huge.
std::string json_value(Gen& g) {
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

std::string config_text(Gen& g) {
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

JournalRecord plausible_record(Gen& g) {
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

std::string journal_line(Gen& g) {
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
std::vector<std::string> flag_args(Gen& g, const std::vector<std::string>& config_files) {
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

std::vector<std::string> fuzz_config_files(Gen& g, const std::string& dir) {
  std::vector<std::string> files = {dir + "/missing.json", dir};  // absent, a directory
  for (int i = 0; i < 20; ++i) {
    files.push_back(dir + "/c" + std::to_string(i) + ".json");
    std::ofstream(files.back(), std::ios::binary) << config_text(g);
  }
  return files;
}

}  // namespace

TEST(Fuzz, ConfigFilesAreAcceptedOrRefusedInOneLine) {
  Gen g(seed());
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::string text = config_text(g);
    try {
      const Config c = config_from_json(text, "fuzz.json");
      ++accepted;
      (void)validate(c);
      // What was accepted writes back and reads back the same.
      EXPECT_EQ(config_to_json(config_from_json(config_to_json(c), "again.json")),
                config_to_json(c));
    } catch (const ConfigFileError& e) {
      EXPECT_TRUE(one_line(e.what())) << "input #" << i;
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.json: ", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "input #" << i << " threw " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_GT(accepted, 0);  // the generator also makes valid files
}

TEST(Fuzz, JournalLinesAreAcceptedOrRefusedInOneLine) {
  Gen g(seed() + 1);
  Config config;
  config.grains = 100;
  int accepted = 0;
  for (int i = 0; i < 4000; ++i) {
    const std::string line = journal_line(g);
    try {
      const JournalRecord r = parse_journal_record(line);
      ++accepted;
      // Accepted lines round-trip exactly and pass (or fail cleanly) the batch's checks.
      std::string again = format_journal_record(r);
      again.pop_back();
      EXPECT_EQ(format_journal_record(parse_journal_record(again)), format_journal_record(r));
      try {
        check_journal_record(r, &config);
      } catch (const JournalError& e) {
        EXPECT_TRUE(one_line(e.what()));
      }
    } catch (const JournalError& e) {
      EXPECT_TRUE(one_line(e.what())) << "line #" << i;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "line #" << i << " threw " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_GT(accepted, 0);
}

TEST(Fuzz, JournalFilesAreReadOrRefusedNamingTheLine) {
  Gen g(seed() + 2);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("clogbox_fuzz_journal_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/runs.csv";
  Config config;
  config.grains = 100;
  for (int i = 0; i < 300; ++i) {
    std::string text = g.chance(0.9) ? journal_header() : g.bytes(50);
    for (size_t k = 0, n = g.below(8); k < n; ++k) {
      std::string line =
          g.chance(0.5) ? format_journal_record(plausible_record(g)) : journal_line(g) + "\n";
      text += line;
    }
    if (g.chance(0.3)) text = text.substr(0, g.below(text.size() + 1));  // torn
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    try {
      (void)read_journal(path, g.chance(0.5) ? &config : nullptr);
    } catch (const JournalError& e) {
      EXPECT_TRUE(one_line(e.what())) << "file #" << i;
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "file #" << i << " threw " << typeid(e).name() << ": " << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(Fuzz, SweepListsAreAcceptedOrRefusedInOneLine) {
  Gen g(seed() + 3);
  for (int i = 0; i < 3000; ++i) {
    std::string text;
    for (size_t k = 0, n = 1 + g.below(4); k < n; ++k) {
      if (k) text += ',';
      text += g.nasty();
      if (g.chance(0.3)) {  // start:stop:step
        for (int part = 0; part < 2; ++part) {
          text += ':';
          text += g.nasty();
        }
      }
    }
    for (int which = 0; which < 3; ++which) {
      try {
        if (which == 0) (void)parse_shape_list(text);
        if (which == 1) (void)parse_aperture_list(text);
        if (which == 2) (void)parse_shard(text);
      } catch (const std::invalid_argument& e) {
        EXPECT_TRUE(one_line(e.what())) << "list #" << i;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "list #" << i << " threw " << typeid(e).name() << ": " << e.what();
      }
    }
  }
}

TEST(Fuzz, ConfigFlagsOfClogboxAreAcceptedOrRefusedInOneLine) {
  Gen g(seed() + 4);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("clogbox_fuzz_flags_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::create_directories(dir);
  const auto files = fuzz_config_files(g, dir);
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    CLI::App app{"fuzz"};
    cli::ConfigOptions options;
    cli::add_config_flags(app, options);
    std::vector<std::string> args = flag_args(g, files);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
    try {
      app.parse(reversed);
      (void)cli::resolve_config(options, /*check=*/true);
      ++accepted;
    } catch (const CLI::ParseError& e) {
      // Printed by clogbox through escape_control: one line whatever the value held.
      EXPECT_TRUE(one_line(escape_control(e.what()))) << "args #" << i;
    } catch (const cli::UsageError& e) {
      EXPECT_TRUE(one_line(e.what())) << "args #" << i;
    } catch (const ConfigFileError& e) {
      EXPECT_TRUE(one_line(e.what())) << "args #" << i;
    } catch (const std::exception& e) {
      std::string all;
      for (const auto& a : args) all += " [" + escape_control(a) + "]";
      ADD_FAILURE() << "args" << all << " threw " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_GT(accepted, 0);
  std::filesystem::remove_all(dir);
}

#ifdef CLOGBOX_FUZZ_VIEWER
TEST(Fuzz, TheViewersCommandLineNeverThrows) {
  Gen g(seed() + 5);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("clogbox_fuzz_viewer_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::create_directories(dir);
  const auto files = fuzz_config_files(g, dir);
  const std::vector<std::string> own = {"--timeout",         "--window-width", "--screenshot-runs",
                                        "--screenshot-when", "--colour",       "--auto"};
  for (int i = 0; i < 2000; ++i) {
    std::vector<std::string> args = {"clogbox-viewer"};
    for (auto& a : flag_args(g, files)) args.push_back(std::move(a));
    if (g.chance(0.5)) {
      args.push_back(g.pick(own));
      args.push_back(g.nasty());
    }
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    viewer::ViewerOptions options;
    viewer::ParseResult r;
    ASSERT_NO_THROW(r = viewer::parse_options(static_cast<int>(argv.size()), argv.data(), options))
        << "args #" << i;
    if (r.exit) {
      EXPECT_TRUE(r.code == 0 || r.code == 2) << r.code;
      if (r.code == 2) {
        EXPECT_TRUE(one_line(r.message)) << "args #" << i;
      }
    }
  }
  std::filesystem::remove_all(dir);
}
#endif
