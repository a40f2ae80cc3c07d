// The wording of input errors (issue 13, row 14): one line on stderr that names the value, where
// it came from (flag, config file, preset file) and the real allowed range, exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "cli_helpers.h"

using namespace clitest;

namespace {

// One line, exit 2, nothing on stdout, containing every piece of `says` and none of `never`.
void expect_one_line(const std::vector<std::string>& args, const std::vector<std::string>& says,
                     const std::vector<std::string>& never = {}) {
  const Output o = run(args);
  std::string shown;
  for (const auto& a : args) shown += a + " ";
  EXPECT_EQ(o.code, 2) << shown << "\n" << o.err;
  EXPECT_EQ(o.out, "") << shown;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << shown << "\n" << o.err;
  for (const auto& s : says) EXPECT_NE(o.err.find(s), std::string::npos) << shown << "\n" << o.err;
  for (const auto& s : never) EXPECT_EQ(o.err.find(s), std::string::npos) << shown << "\n" << o.err;
}

}  // namespace

TEST(CliMessages, RangesAreTheRealOnes) {
  expect_one_line({"run", "--density", "1e300"},
                  {"density: 1e+300 kg/m^2; allowed: 1e-9 to 1e9 kg/m^2"}, {"a positive number"});
  expect_one_line({"run", "--gravity", "0"}, {"gravity: 0 m/s^2; allowed: 1e-6 to 1e6 m/s^2"});
  expect_one_line({"run", "--gravity", "2e6"}, {"allowed: 1e-6 to 1e6 m/s^2"});
}

TEST(CliMessages, ASiloTooNarrowForTheShapeSaysTheWidthNeeded) {
  // Not "aperture ... allowed: up to width - 2 grain widths = -1.11024 d".
  expect_one_line({"run", "--width", "2", "--shape", "triangle"},
                  {"width: 2 d is too narrow for a silo of triangles", "d or more"}, {"= -"});
  expect_one_line({"run", "--width", "2.5"},
                  {"width: 2.5 d is too narrow for a silo of disks", "allowed: 3 d or more"});
  // Wide enough for some aperture: the aperture's own bound, a positive number.
  expect_one_line({"run", "--width", "4", "--aperture", "3"},
                  {"aperture: 3 d is too wide for a silo 4 d wide", "= 2 d"});
}

TEST(CliMessages, HintsNameTheCommand) {
  expect_one_line({"run", "--grains"}, {"(see clogbox run --help)"}, {"<command>"});
  expect_one_line({"batch", "--frobnicate"}, {"(see clogbox batch --help)"}, {"<command>"});
}

TEST(CliMessages, StatsAndPlotWithoutADirectorySayWhatIsNeeded) {
  expect_one_line({"stats"}, {"stats needs a batch directory", "clogbox stats DIR..."},
                  {"inputs is required"});
  expect_one_line({"plot"}, {"plot needs a batch or reproduce directory", "clogbox plot DIR..."},
                  {"inputs is required"});
}

TEST(CliMessages, EmptyListsAreRefusedNotDefaulted) {
  TempDir dir("empty_lists");
  for (const std::string flag : {"--apertures", "--shapes"}) {
    expect_one_line(concat({"batch", "--out", dir / "b", flag, ""}, tiny_silo()),
                    {flag + ": '' is an empty list; allowed: "});
    expect_one_line({"reproduce", "--preset", "quick", "--out", dir / "r", flag, " "},
                    {flag + ": ' ' is an empty list"});
  }
  expect_one_line({"validate", "--apertures", ""}, {"--apertures: '' is an empty list"});
  EXPECT_FALSE(exists(dir / "b"));
  EXPECT_FALSE(exists(dir / "r"));
}

TEST(CliMessages, ABadValueFromAConfigFileNamesTheFile) {
  TempDir dir("config_origin");
  const std::string file = dir / "c.json";
  std::ofstream(file) << R"({"friction": -1, "grains": 60, "width": 8, "height": 12})";
  expect_one_line({"run", "--config", file}, {file + ": key 'friction': -1; allowed: 0 to 10"});
  expect_one_line({"batch", "--out", dir / "b", "--config", file},
                  {"disk at D = 3.5: " + file + ": key 'friction': -1"});
  EXPECT_FALSE(exists(dir / "b"));
  // The same value from a flag is the flag's, even with the file given.
  expect_one_line({"run", "--config", file, "--friction", "-2"}, {"friction: -2; allowed"},
                  {"key 'friction'"});
  // A directory is not a config file, and not "not valid JSON" either.
  expect_one_line({"run", "--config", dir.path}, {dir.path + ": is a directory"},
                  {"not valid JSON"});
}

TEST(CliMessages, APresetsWrongTypedKeyNamesKeyAndType) {
  TempDir dir("preset_types");
  const std::string head = R"({"description": "x", "sweep": {"shapes": "disk", "apertures": "3", )";
  std::ofstream(dir / "runs.json") << head + R"("runs": "8"}})";
  std::ofstream(dir / "ns.json") << head + R"("runs": 1}, "figures": {"ns": [15, "50"]}})";
  std::ofstream(dir / "note.json") << head + R"("runs": 1}, "figures": {"note": 3}})";
  std::ofstream(dir / "zero.json") << head + R"("runs": 0}})";
  const auto reproduce = [&](const std::string& preset) {
    return std::vector<std::string>{"reproduce", "--preset", dir / preset, "--out", dir / "o"};
  };
  expect_one_line(reproduce("runs.json"),
                  {"runs.json: key 'sweep.runs' must be an integer, not \"8\""}, {"type_error"});
  expect_one_line(reproduce("ns.json"), {"key 'figures.ns' must be an integer, not \"50\""},
                  {"type_error"});
  expect_one_line(reproduce("note.json"), {"key 'figures.note' must be a string, not 3"},
                  {"type_error"});
  expect_one_line(reproduce("zero.json"), {"key 'sweep.runs': 0; allowed: 1 to 100000000"});
  EXPECT_FALSE(exists(dir / "o"));
}
