// `clogbox reproduce`'s presets, its errors and its log: a preset's precision rule reaches the
// batch, an unknown preset lists the known ones, the log names the sweep and its overrides, and
// the shipped paper preset is the study of the paper.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_helpers.h"
#include "reproduce_test_preset.h"

using namespace clitest;
using nlohmann::json;

// A preset may carry the precision rule (sweep.precision, sweep.min_runs): the batch runs under
// it and records it; a flag given to reproduce wins; a bad value is refused before anything runs.
TEST(ReproducePresets, APresetsPrecisionRuleReachesTheBatch) {
  TempDir dir("preset-precision");
  std::string text = kPreset;
  const std::string runs = "\"runs\": 3";
  text.replace(text.find(runs), runs.size(), "\"runs\": 3, \"precision\": 0.3, \"min_runs\": 2");
  std::ofstream(dir / "p.json") << text;
  const Output o = run(reproduce(dir / "p.json", dir / "r"));
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string manifest = slurp(dir / "r/batch.json");
  EXPECT_NE(manifest.find("\"halfwidth\": 0.3"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"min_runs\": 2"), std::string::npos) << manifest;
  const Output flag = run(reproduce(dir / "p.json", dir / "f", {"--precision", "0.4"}));
  ASSERT_EQ(flag.code, 0) << flag.err;
  EXPECT_NE(slurp(dir / "f/batch.json").find("\"halfwidth\": 0.4"), std::string::npos);
  std::string bad = text;
  bad.replace(bad.find("0.3"), 3, "0.7");
  std::ofstream(dir / "bad.json") << bad;
  const Output refused = run(reproduce(dir / "bad.json", dir / "b"));
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("--precision: 0.7; allowed: a half-width in (0, 0.5]"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(exists(dir / "b/runs.csv"));
}

TEST(ReproduceErrors, UnknownPresetListsThePresets) {
  TempDir dir("errors");
  const Output o = run({"reproduce", "--preset", "nosuch", "--out", dir / "x"});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("no preset named 'nosuch'"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("paper, quick"), std::string::npos) << o.err;
  EXPECT_FALSE(exists(dir / "x"));
  // A bad override is a usage error before anything runs.
  const Output bad = run({"reproduce", "--preset", "quick", "--out", dir / "y", "--grains", "-4"});
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_FALSE(exists(dir / "y/runs.csv"));
  // The error alone, one line naming the flag and what is allowed: no preset banner before it.
  const Output range =
      run({"reproduce", "--preset", "quick", "--out", dir / "z", "--apertures", "3:2:0.5"});
  EXPECT_EQ(range.code, 2);
  EXPECT_EQ(range.err,
            "clogbox: error: --apertures: aperture range '3:2:0.5': needs step > 0 and stop >= "
            "start\n");
  EXPECT_FALSE(exists(dir / "z"));
}

TEST(ReproduceLog, NamesTheSweepAndItsOverrides) {
  TempDir dir("sweep_log");
  const Output o = run({"reproduce", "--preset", "quick", "--out", dir / "r", "--shapes", "disk",
                        "--apertures", "3", "--runs", "1", "--threads", "1"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("changed from the paper's defaults: grains = 600, height = 60, "
                       "clog-timeout = 1\n"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("sweep: shapes disk (preset: disk,triangle,square,pentagon,hexagon,"
                       "heptagon); apertures 3 (preset: 2,3,3.5,4.5); runs per point 1 "
                       "(preset: 8)\n"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("clogbox reproduce: 1 point (shape, D), 1 run, 0 already done"),
            std::string::npos)
      << o.err;
  // The preset's configuration ran unchanged (only the sweep was trimmed): the preset's caption.
  const json info = json::parse(slurp(dir / "r/reproduce.json"));
  EXPECT_EQ(info.at("figures").at("note"),
            "quick preset: 600 grains, 20 x 60 d silo, 1 s clog window (paper: 2000, 20 x 180 d, "
            "5 s)");
}

TEST(ReproduceLog, FiguresStateTheConfigurationThatRan) {
  // Issue 13, row 5: an overridden silo is not captioned as the preset's nominal one.
  TempDir dir("note");
  const Output o =
      run(concat({"reproduce",   "--preset", "quick",   "--out", dir / "r",   "--shapes", "disk",
                  "--apertures", "3",        "--runs",  "1",     "--threads", "1",        "--quiet",
                  "--grains",    "150",      "--width", "10",    "--height",  "25"},
                 small_figures()));
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string note =
      json::parse(slurp(dir / "r/reproduce.json")).at("figures").at("note").get<std::string>();
  EXPECT_EQ(note,
            "quick preset with overrides: grains = 150, width = 10, height = 25, clog-timeout = 1 "
            "(paper: 2000, 20, 180, 5)");
}

TEST(ReproducePresets, ThePaperPresetIsTheSeedsStudy) {
  const json paper =
      json::parse(slurp(std::string(CLOGBOX_SOURCE_DIR) + "/assets/reproduce/paper.json"));
  EXPECT_EQ(paper.at("sweep").at("shapes"), "disk,triangle,square,pentagon,hexagon,heptagon");
  EXPECT_EQ(paper.at("sweep").at("apertures"), "1.5:7:0.5");
  EXPECT_EQ(paper.at("sweep").at("runs"), 1500);
  EXPECT_TRUE(paper.at("config").empty())
      << "the paper preset is the README's physics section's defaults";
  const json quick =
      json::parse(slurp(std::string(CLOGBOX_SOURCE_DIR) + "/assets/reproduce/quick.json"));
  EXPECT_EQ(quick.at("sweep").at("shapes"), paper.at("sweep").at("shapes"));
  EXPECT_FALSE(quick.at("figures").at("note").get<std::string>().empty())
      << "the quick figures must say what was reduced";
}

// Under a precision rule each shard runs only its share of the pilots; a merge of the shards fixes
// every point's final size, each shard finishes from it (--resume --targets), and the shards
// merged by plot are the unsharded reproduce, run for run and figure number for figure number.
TEST(ReproducePresets, PrecisionShardsFinishedFromTheMergedTargetsEqualOneRun) {
  TempDir dir("precision-shards");
  std::string text = kPreset;
  const std::string runs = "\"runs\": 3";
  text.replace(text.find(runs), runs.size(), "\"runs\": 4, \"precision\": 0.3, \"min_runs\": 2");
  std::ofstream(dir / "p.json") << text;
  const Output one = run(reproduce(dir / "p.json", dir / "one", {"--threads", "2"}));
  ASSERT_EQ(one.code, 0) << one.err;
  std::vector<std::string> shards;
  for (int i = 0; i < 2; ++i) {
    const std::string out = dir / std::string("s").append(std::to_string(i));
    const Output o = run(
        reproduce(dir / "p.json", out, {"--threads", "1", "--shard", std::to_string(i) + "/2"}));
    ASSERT_EQ(o.code, 0) << o.err;
    shards.push_back(out);
  }
  const Output merged = run(concat(concat({"stats"}, shards), {"--out", dir / "targets"}));
  ASSERT_EQ(merged.code, 0) << merged.err;
  for (int i = 0; i < 2; ++i) {
    const Output o = run(reproduce(dir / "p.json", shards[i],
                                   {"--threads", "1", "--shard", std::to_string(i) + "/2",
                                    "--resume", "--targets", dir / "targets"}));
    ASSERT_EQ(o.code, 0) << o.err;
  }
  const Output plot =
      run(concat(concat({"plot"}, shards), concat({"--out", dir / "m"}, small_figures())));
  ASSERT_EQ(plot.code, 0) << plot.err;
  const auto lines = comparable_runs(dir / "m/runs.csv");
  EXPECT_EQ(lines, comparable_runs(dir / "one/runs.csv"));
  EXPECT_GT(lines.size(), 16u);  // more than the 2 x 8 pilot runs: some point went on
  for (const char* f : {"summary.csv", "figure2.csv", "figure3.csv"})
    EXPECT_EQ(slurp(dir / ("m/" + std::string(f))), slurp(dir / ("one/" + std::string(f)))) << f;
}
