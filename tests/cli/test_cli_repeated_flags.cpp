// A flag given twice: the last one wins in every command (as for the configuration flags), so a
// job script can append overrides to a common command line. Checked on the flags whose effect
// is plain to see: where the output goes and how many runs a point has.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "cli_helpers.h"

using namespace clitest;

namespace {

// A study of one sweep of one point in the tests' tiny silo.
const char* kStudy = R"({"runs": 2,
  "set": {"grains": 60, "width": 8, "height": 12, "clog-timeout": 0.5},
  "sweeps": [{"name": "sq", "shapes": "square", "apertures": "3"}],
  "arms": [{"name": "default"}]})";

TEST(CliRepeatedFlags, BatchWritesToTheLastOutAndRunsTheLastRuns) {
  TempDir dir("repeat-batch");
  const Output o =
      run(concat({"batch", "--shapes", "disk", "--apertures", "3", "--runs", "3", "--runs", "1",
                  "--out", dir / "first", "--out", dir / "last", "--quiet", "--threads", "1"},
                 tiny_silo()));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_FALSE(exists(dir / "first"));
  EXPECT_EQ(count_lines(dir / "last/runs.csv"), 2);  // the header and the one run
}

TEST(CliRepeatedFlags, StudyWritesToTheLastOutAndRunsTheLastRuns) {
  TempDir dir("repeat-study");
  std::ofstream(dir / "study.json") << kStudy;
  const Output o =
      run({"study", dir / "study.json", "--runs", "2", "--runs", "1", "--out", dir / "first",
           "--out", dir / "last", "--no-figure", "--quiet", "--threads", "1"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_FALSE(exists(dir / "first"));
  EXPECT_EQ(count_lines(dir / "last/default/sq/runs.csv"), 2);
}

TEST(CliRepeatedFlags, StatsMergesIntoTheLastOut) {
  TempDir dir("repeat-stats");
  const Output batch = run(concat({"batch", "--shapes", "disk", "--apertures", "3", "--runs", "1",
                                   "--out", dir / "b", "--quiet", "--threads", "1"},
                                  tiny_silo()));
  ASSERT_EQ(batch.code, 0) << batch.err;
  const Output o = run({"stats", dir / "b", "--out", dir / "first", "--out", dir / "last"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_FALSE(exists(dir / "first"));
  EXPECT_EQ(count_lines(dir / "last/runs.csv"), 2);
}

TEST(CliRepeatedFlags, AnEarlierBadValueIsStillRefused) {
  // The last value wins, but every value given is checked: a typo is never silently dropped.
  TempDir dir("repeat-bad");
  std::ofstream(dir / "study.json") << kStudy;
  const Output o = run({"study", dir / "study.json", "--runs", "0", "--runs", "1", "--out",
                        dir / "s", "--no-figure", "--quiet"});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--runs"), std::string::npos) << o.err;
  EXPECT_FALSE(exists(dir / "s"));
}

}  // namespace
