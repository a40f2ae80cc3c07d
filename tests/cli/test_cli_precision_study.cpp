// --precision through `clogbox study` (the flag, and the study file's "precision") and `clogbox
// validate`: the batches they run record the rule; bad values are refused before anything is
// written.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "cli_helpers.h"
#include "clogbox/batch.h"

using namespace clitest;

namespace {

// DIR/NAME.json: one arm, one sweep of one point, in the tiny silo; `extra` goes into the file's
// top level.
std::string write_study(const TempDir& dir, const std::string& name, const std::string& extra) {
  const std::string path = dir / (name + ".json");
  std::ofstream(path) << R"({"runs": 4, )" << extra
                      << R"("set": {"grains": 100, "width": 10, "height": 18, "clog-timeout": 1},
  "sweeps": [{"name": "sq", "shapes": "square", "apertures": "2.5"}],
  "arms": [{"name": "default"}]})";
  return path;
}

clogbox::BatchManifest manifest_of(const std::string& dir) {
  return clogbox::manifest_from_json(slurp(dir + "/batch.json"), dir);
}

}  // namespace

TEST(CliPrecisionStudy, AnArmsBatchRecordsTheRule) {
  TempDir dir("precision-study");
  // The flag: H = 0.5 needs one run per point (the default pilot of 1 fixes it).
  const std::string plain = write_study(dir, "plain", "");
  Output o = run({"study", plain, "--out", dir / "flag", "--precision", "0.5", "--no-figure",
                  "--threads", "1", "--quiet"});
  ASSERT_EQ(o.code, 0) << o.err;
  auto m = manifest_of(dir / "flag/default/sq");
  EXPECT_EQ(m.precision.halfwidth, 0.5);
  EXPECT_EQ(m.precision.min_runs, 1);
  EXPECT_EQ(m.sweep.runs, 4);  // the file's runs, the most per point
  EXPECT_EQ(count_lines(dir / "flag/default/sq/runs.csv"), 1 + 1);
  EXPECT_NE(o.err.find("precision +-0.5, at most 4 runs"), std::string::npos) << o.err;

  // The file's key, with --min-runs and --max-runs from the flags.
  const std::string keyed = write_study(dir, "keyed", R"("precision": 0.45, )");
  o = run({"study", keyed, "--out", dir / "key", "--min-runs", "2", "--max-runs", "3",
           "--no-figure", "--threads", "1", "--quiet"});
  ASSERT_EQ(o.code, 0) << o.err;
  m = manifest_of(dir / "key/default/sq");
  EXPECT_EQ(m.precision.halfwidth, 0.45);
  EXPECT_EQ(m.precision.min_runs, 2);
  EXPECT_EQ(m.sweep.runs, 3);
  // The flag wins over the file.
  o = run({"study", keyed, "--out", dir / "both", "--precision", "0.5", "--no-figure", "--threads",
           "1", "--quiet"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(manifest_of(dir / "both/default/sq").precision.halfwidth, 0.5);
}

TEST(CliPrecisionStudy, ValidateRunsItsBatchWithTheRule) {
  TempDir dir("precision-validate");
  const Output o = run({"validate", "--quick", "--apertures", "4.5", "--runs", "2", "--precision",
                        "0.5", "--out", dir / "v", "--threads", "2", "--quiet", "--grains", "100",
                        "--width", "10", "--height", "18"});
  ASSERT_TRUE(o.code == 0 || o.code == 1) << o.err;  // 1: a claim failed, which 6 runs may say
  const auto m = manifest_of(dir / "v");
  EXPECT_EQ(m.precision.halfwidth, 0.5);
  EXPECT_EQ(m.precision.min_runs, 1);
  EXPECT_EQ(m.sweep.runs, 2);
  EXPECT_NE(o.out.find("claims of the paper"), std::string::npos) << o.out;
}

TEST(CliPrecisionStudy, BadValuesExit2WithOneLineAndWriteNothing) {
  TempDir dir("precision-study-errors");
  const std::string plain = write_study(dir, "plain", "");
  const std::string bad_key = write_study(dir, "bad-key", R"("precision": 0.7, )");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"study", plain, "--precision", "0.7"},
       "--precision: 0.7; allowed: a half-width in (0, 0.5]"},
      {{"study", plain, "--precision", "0.1", "--min-runs", "9"},
       "--min-runs: 9 is more than --max-runs 4"},
      {{"study", plain, "--min-runs", "2"}, "--min-runs: only with --precision H"},
      {{"study", plain, "--max-runs", "2"}, "--max-runs: only with --precision H"},
      {{"study", bad_key}, "precision 0.7; allowed: a half-width in (0, 0.5]"},
      {{"validate", "--precision", "0"}, "--precision: 0; allowed: a half-width in (0, 0.5]"},
      {{"validate", "--precision", "0.2", "--min-runs", "0"},
       "--min-runs: 0; allowed: integers >= 1"},
      {{"validate", "--max-runs", "5"}, "--max-runs: only with --precision H"},
  };
  for (const auto& [args, says] : cases) {
    const Output o = run(concat(args, {"--out", dir / "never"}));
    EXPECT_EQ(o.code, 2) << says << "\n" << o.err;
    EXPECT_NE(o.err.find(says), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_FALSE(exists(dir / "never")) << says;
  }
}
