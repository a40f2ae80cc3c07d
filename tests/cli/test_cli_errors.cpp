// Bad input: one line on stderr naming the value and what is allowed, exit code 2, and no file
// created or changed.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_helpers.h"

using namespace clitest;

namespace {

struct BadCase {
  std::vector<std::string> args;
  std::string says;  // a piece of the one-line message
};

void expect_usage_error(const Output& o, const std::string& says, const std::string& what) {
  EXPECT_EQ(o.code, 2) << what << "\n" << o.err;
  EXPECT_NE(o.err.find(says), std::string::npos) << what << "\nstderr: " << o.err;
  EXPECT_EQ(o.out, "") << what;
}

}  // namespace

TEST(CliErrors, BadValuesExit2WithOneLineNamingThem) {
  const std::vector<BadCase> cases = {
      {{"run", "--shape", "circle"}, "'circle'"},
      {{"run", "--walls", "wood"}, "'wood' is not one of: edge, box"},
      {{"run", "--sleep", "maybe"}, "'maybe' is not one of: off, on"},
      {{"run", "--settle-rule", "asleep", "--sleep", "off"},
       "settle-rule: 'asleep' needs sleeping"},
      {{"run", "--fill", "pour"}, "is not one of: box, column, layers"},
      {{"run", "--polygon-skin", "0.5"}, "polygon-skin: 0.5 d; allowed: 0.001 to 0.25 d"},
      {{"run", "--block-solver-limit", "5000"},
       "block-solver-limit: 5000; allowed: 1 to 1000 (Box2D 2.4's own; Box2D 2.1's: 100)"},
      {{"run", "--reference-face", "2.1"}, "'2.1' is not one of: global, hill-climb"},
      {{"run", "--position-tolerance", "4"},
       "position-tolerance: 4 slops; allowed: 1.01 to 3 linear slops (Box2D 2.4's own: 3; Box2D "
       "2.1's: 1.5)"},
      {{"run", "--restitution-threshold", "nan"}, "restitution-threshold"},
      {{"study", "/nonexistent/study.json", "--out", "/tmp/clogbox-never"},
       "cannot read the study"},
      {{"validate", "--runs", "0"}, "--runs"},
      {{"validate", "--apertures", "3,x"}, "--apertures"},
      {{"validate", "--rule", "diff"}, "--rule: diff not in {intervals,difference}"},
      {{"run", "--shape", "circle"}, "allowed: disk, triangle"},
      {{"run", "--aperture", "-1"}, "aperture: -1"},
      {{"run", "--aperture", "19"}, "too wide"},
      {{"run", "--friction", "11"}, "friction: 11"},
      {{"run", "--restitution", "1.5"}, "restitution: 1.5; allowed: 0 to 1"},
      {{"run", "--grains", "0"}, "grains: 0"},
      {{"run", "--grains", "100000", "--width", "8", "--height", "12"}, "cannot be placed"},
      {{"run", "--grains", "many"}, "'many'"},
      {{"run", "--criterion", "volume"}, "'volume'"},
      {{"run", "--dt-factor", "2"}, "dt-factor: 2"},
      {{"run", "--no-such-flag"}, "--no-such-flag"},
      {{"run", "--config", "/nonexistent/c.json"}, "/nonexistent/c.json"},
      {{"stats", "/nonexistent/dir"}, "/nonexistent/dir"},
      {{"snapshot", "--size", "10x10", "--png", "/tmp/never.png"}, "got '10x10'"},
      {{"snapshot", "--size", "1600x-12", "--png", "/tmp/never.png"}, "each from 16 to 16384"},
      {{"snapshot", "--size", "+100x100", "--png", "/tmp/never.png"}, "got '+100x100'"},
      {{"snapshot", "--size", "100x100x", "--png", "/tmp/never.png"}, "got '100x100x'"},
      {{"snapshot", "--size", "123456x20", "--png", "/tmp/never.png"}, "got '123456x20'"},
  };
  for (const auto& c : cases) {
    const Output o = run(c.args);
    expect_usage_error(o, c.says, c.args[1] + " " + (c.args.size() > 2 ? c.args[2] : ""));
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
}

TEST(CliErrors, MalformedConfigFilesNameFileAndKey) {
  TempDir dir("badconfig");
  std::ofstream(dir / "unknown.json") << R"({"grains": 60, "colour": "red"})";
  std::ofstream(dir / "type.json") << R"({"grains": "sixty"})";
  std::ofstream(dir / "broken.json") << R"({"grains": 60,)";
  expect_usage_error(run({"run", "--config", dir / "unknown.json"}),
                     "unknown.json: unknown key 'colour'", "unknown key");
  expect_usage_error(run({"run", "--config", dir / "type.json"}), "type.json: key 'grains'",
                     "wrong type");
  expect_usage_error(run({"batch", "--out", dir / "out", "--config", dir / "broken.json"}),
                     "broken.json: not valid JSON", "malformed");
  EXPECT_FALSE(exists(dir / "out"));
}

TEST(CliErrors, BadBatchInputCreatesNothing) {
  TempDir dir("badbatch");
  const std::string out = dir / "out";
  const std::vector<BadCase> cases = {
      {{"--shard", "3/3"}, "shard '3/3'"},
      {{"--shard", "1"}, "0 <= i < n"},
      {{"--shard", "-1/2"}, "'-1/2'"},
      {{"--shapes", "disk,blob"}, "'blob'"},
      {{"--apertures", "4:2:0.5"}, "'4:2:0.5'"},
      {{"--apertures", "2,7.5"}, "D = 7.5"},
      {{"--runs", "0"}, "--runs"},
      {{"--threads", "-2"}, "--threads"},
      {{"--protocol", "tumble"}, "tumble"},
  };
  for (const auto& c : cases) {
    const Output o = run(concat(concat({"batch", "--out", out, "--quiet"}, tiny_silo()), c.args));
    expect_usage_error(o, c.says, c.args[0] + " " + c.args[1]);
    EXPECT_FALSE(exists(out)) << c.args[0];
  }
}
