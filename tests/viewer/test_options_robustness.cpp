// The viewer's command line never ends in an exception: every bad value is one line, exit 2, in
// the same words as clogbox's (issue 13, rows 2 and 7).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "options.h"

using namespace clogbox;
using namespace clogbox::viewer;

namespace {

ParseResult parse(std::vector<std::string> args, ViewerOptions& o) {
  args.insert(args.begin(), "clogbox-viewer");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  return parse_options(static_cast<int>(argv.size()), argv.data(), o);
}

void expect_one_line_error(const std::vector<std::string>& args, const std::string& says) {
  ViewerOptions o;
  ParseResult r;
  ASSERT_NO_THROW(r = parse(args, o)) << args[0];
  EXPECT_TRUE(r.exit) << args[0];
  EXPECT_EQ(r.code, 2) << args[0];
  EXPECT_EQ(r.message.rfind("clogbox-viewer: error: ", 0), 0u) << r.message;
  EXPECT_NE(r.message.find(says), std::string::npos) << r.message;
  EXPECT_EQ(std::count(r.message.begin(), r.message.end(), '\n'), 0) << r.message;
  EXPECT_LT(r.message.size(), 300u) << r.message;
}

}  // namespace

TEST(OptionsRobustness, BoolFlagValuesAreCheckedNotThrown) {
  for (const std::string v : {"maybe", "99999999999999999999", "2"}) {
    expect_one_line_error({"--quiescence-shortcut=" + v}, "'" + v + "' is not a boolean");
    expect_one_line_error({"--no-quiescence-shortcut=" + v}, "allowed: true, false");
  }
  ViewerOptions o;
  ASSERT_FALSE(parse({"--no-quiescence-shortcut"}, o).exit);
  EXPECT_FALSE(o.config.quiescence_shortcut);
  ASSERT_FALSE(parse({"--no-quiescence-shortcut", "--quiescence-shortcut=yes"}, o).exit);
  EXPECT_TRUE(o.config.quiescence_shortcut);  // the last one given wins
  ASSERT_FALSE(parse({"--quiescence-shortcut", "--no-quiescence-shortcut=true"}, o).exit);
  EXPECT_FALSE(o.config.quiescence_shortcut);
}

TEST(OptionsRobustness, AnOverflowingConfigValueNamesFileAndKey) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("clogbox_viewer_overflow_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << R"({"aperture": 1e400})";
  expect_one_line_error({"--config", path.string()}, path.string() + ": key 'aperture'");
  std::filesystem::remove(path);
}

TEST(OptionsRobustness, RangesAreShortAndReadable) {
  expect_one_line_error({"--timeout", "-1"},
                        "--timeout: '-1' is out of range; allowed: numbers >= 0");
  expect_one_line_error({"--timeout", "nan"}, "--timeout: 'nan' is not a finite number");
  expect_one_line_error({"--window-width", "99999999999999999999"},
                        "allowed: integers from 200 to 10000");
  // A configuration error is one line, as clogbox prints it.
  expect_one_line_error({"--aperture", "30", "--friction", "-1"}, "aperture: 30 d is too wide");
}

TEST(OptionsRobustness, OutputPathsAreCheckedAtStart) {
  // Found before the window opens and the run is simulated (issue 13, row 13), in clogbox's words.
  expect_one_line_error({"--screenshot", "/missing/dir/v.png", "--exit-after-clog"},
                        "--screenshot /missing/dir/v.png: directory /missing/dir does not exist");
  expect_one_line_error({"--screenshot", "v.png", "--save-view", "/missing/dir/s.png"},
                        "--save-view /missing/dir/s.png: directory /missing/dir does not exist");
  const std::string dir = std::filesystem::temp_directory_path().string();
  expect_one_line_error({"--screenshot", dir}, "--screenshot " + dir + ": is a directory");
  ViewerOptions o;
  EXPECT_FALSE(parse({"--screenshot", dir + "/v.png"}, o).exit);
}

TEST(OptionsRobustness, HelpGivesEveryConfigFlagItsTypeAndDefault) {
  ViewerOptions o;
  const ParseResult r = parse({"--help"}, o);
  ASSERT_TRUE(r.exit);
  EXPECT_EQ(r.code, 0);
  for (const char* piece : {"--grains INT", "--aperture REAL", "[default: 3.5]", "--walls edge|box",
                            "[default: edge]", "--settle-rule speed|energy|asleep"})
    EXPECT_NE(r.message.find(piece), std::string::npos) << piece << "\n" << r.message;
  // No configuration flag is an untyped TEXT, as CLI11 would list it.
  const auto config = r.message.find("Configuration:");
  ASSERT_NE(config, std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("TEXT", config), std::string::npos) << r.message.substr(config);
}
