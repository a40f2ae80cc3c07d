// `clogbox study --shard i/n` and `--merge`: a study split over jobs and merged is the unsharded
// study, run for run, and goes on from the merge with --resume as the unsharded one does. Bad
// merges are refused before anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_helpers.h"

using namespace clitest;

namespace {

// Two arms over one sweep of four points in the tests' tiny silo.
const char* kStudy = R"({"runs": 3,
  "set": {"grains": 60, "width": 8, "height": 12, "clog-timeout": 0.5},
  "sweeps": [{"name": "mix", "shapes": "disk,square", "apertures": "2.5,3"}],
  "arms": [{"name": "default"}, {"name": "bouncy", "set": {"restitution-threshold": 0}}]})";
const char* kArms[] = {"default", "bouncy"};

// The study unsharded (U), as shards 0/2 and 1/2 (S0, S1), and the shards merged (M), once.
class CliStudyShards : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("study-shards");
    std::ofstream(*dir_ / "study.json") << kStudy;
    study({"--out", *dir_ / "U"});
    study({"--out", *dir_ / "S0", "--shard", "0/2"});
    study({"--out", *dir_ / "S1", "--shard", "1/2"});
    study({"--merge", *dir_ / "S0", *dir_ / "S1", "--out", *dir_ / "M"});
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static Output study(const std::vector<std::string>& args) {
    const Output o = run(
        concat({"study", *dir_ / "study.json", "--no-figure", "--quiet", "--threads", "2"}, args));
    EXPECT_EQ(o.code, 0) << o.err;
    return o;
  }
  static std::string journal(const std::string& study, const std::string& arm) {
    return *dir_ / (study + "/" + arm + "/mix/runs.csv");
  }
  static TempDir* dir_;
};
TempDir* CliStudyShards::dir_ = nullptr;

TEST_F(CliStudyShards, EachShardRunsItsShareAndTheMergeIsTheUnshardedStudy) {
  for (const char* arm : kArms) {
    const auto whole = comparable_runs(journal("U", arm));
    ASSERT_EQ(whole.size(), 12u) << arm;  // 2 shapes x 2 apertures x 3 runs
    const size_t s0 = comparable_runs(journal("S0", arm)).size();
    const size_t s1 = comparable_runs(journal("S1", arm)).size();
    EXPECT_GT(s0, 0u) << arm;
    EXPECT_GT(s1, 0u) << arm;
    EXPECT_EQ(s0 + s1, whole.size()) << arm;
    EXPECT_EQ(comparable_runs(journal("M", arm)), whole) << arm;
  }
  EXPECT_EQ(slurp(*dir_ / "M/study.csv"), slurp(*dir_ / "U/study.csv"));
  EXPECT_EQ(slurp(*dir_ / "M/study_paired.csv"), slurp(*dir_ / "U/study_paired.csv"));
  EXPECT_EQ(slurp(*dir_ / "M/study.json"), slurp(*dir_ / "study.json"));
}

TEST_F(CliStudyShards, AMergedStudyGoesOnWithResumeAsTheUnshardedOne) {
  TempDir more("study-shards-more");
  // Copies, so that the suite's directories stay as they were for the other tests.
  for (const char* name : {"U", "M"}) {
    const Output cp = run({"study", *dir_ / "study.json", "--merge", *dir_ / name, "--out",
                           more / name, "--no-figure", "--quiet"});
    ASSERT_EQ(cp.code, 0) << cp.err;
    const Output o = run({"study", *dir_ / "study.json", "--out", more / name, "--resume", "--runs",
                          "4", "--no-figure", "--quiet", "--threads", "2"});
    ASSERT_EQ(o.code, 0) << o.err;
  }
  for (const char* arm : kArms) {
    const auto grown = comparable_runs(more / ("U/" + std::string(arm) + "/mix/runs.csv"));
    EXPECT_EQ(grown.size(), 16u) << arm;
    EXPECT_EQ(comparable_runs(more / ("M/" + std::string(arm) + "/mix/runs.csv")), grown) << arm;
  }
}

TEST_F(CliStudyShards, AShardsTableSaysItIsOneShardAndHowToMerge) {
  TempDir shard("study-shards-note");
  const Output o = run({"study", *dir_ / "study.json", "--out", shard / "S", "--shard", "1/3",
                        "--no-figure", "--threads", "1"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("shard 1/3's alone"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("--merge"), std::string::npos) << o.err;
}

TEST_F(CliStudyShards, BadShardsAndMergesAreRefusedAndWriteNothing) {
  TempDir bad("study-shards-bad");
  std::ofstream(bad / "other.json") << std::string(kStudy) + "\n";  // another text
  const std::string file = *dir_ / "study.json";
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"--shard", "2/2"}, "--shard: shard '2/2' is out of range"},
      {{"--shard", "0/2", "--precision", "0.1"}, "each point's size is fixed by its whole pilot"},
      {{"--merge", *dir_ / "S0/default"}, "is not a study directory (no study.json)"},
      {{"--merge", *dir_ / "S0", "--resume"}, "--resume excludes --merge"},
      {{"--merge", *dir_ / "S0", "--runs", "5"}, "--runs excludes --merge"},
      {{"--merge", *dir_ / "S0", "--precision", "0.1"}, "drop --precision, --min-runs"},
  };
  for (const Case& c : cases) {
    const Output o = run(concat({"study", file, "--out", bad / "out", "--no-figure"}, c.args));
    EXPECT_EQ(o.code, 2) << c.says;
    EXPECT_NE(o.err.find(c.says), std::string::npos) << o.err;
    EXPECT_FALSE(exists(bad / "out")) << c.says;
  }
  // Shards of another study file, and a merge into a directory that holds something.
  const Output other = run(
      {"study", bad / "other.json", "--merge", *dir_ / "S0", "--out", bad / "out", "--no-figure"});
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("is another study file"), std::string::npos) << other.err;
  EXPECT_FALSE(exists(bad / "out"));
  const Output full =
      run({"study", file, "--merge", *dir_ / "S0", "--out", *dir_ / "U", "--no-figure"});
  EXPECT_EQ(full.code, 2);
  EXPECT_NE(full.err.find("is not empty"), std::string::npos) << full.err;
}

TEST_F(CliStudyShards, ShardsOfDifferentRunsAreRefusedBeforeTheMergeWritesAnything) {
  // A copy of shard 1 whose second arm holds a run unlike shard 1's own: the whole merge is
  // refused before the first arm's merge (which agrees) is written.
  TempDir bad("study-shards-clash");
  std::filesystem::copy(*dir_ / "S1", bad / "S1", std::filesystem::copy_options::recursive);
  const std::string journal_path = bad / "S1/bouncy/mix/runs.csv";
  // The first run's line, one grain more through the aperture (s + 1, remaining - 1: still a
  // consistent line, but not the run the other shard's journal and the study's seeds give).
  auto rows = csv_rows(journal_path);
  ASSERT_GE(rows.size(), 2u);
  const auto& header = rows[0];
  const auto column = [&](const std::string& name) {
    return size_t(std::find(header.begin(), header.end(), name) - header.begin());
  };
  auto& first = rows[1];
  first[column("s")] = std::to_string(std::stol(first[column("s")]) + 1);
  first[column("remaining")] = std::to_string(std::stol(first[column("remaining")]) - 1);
  std::string text;
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) text += (i ? "," : "") + row[i];
    text += "\n";
  }
  std::ofstream(journal_path, std::ios::trunc) << text;
  const Output o = run({"study", *dir_ / "study.json", "--merge", *dir_ / "S0", *dir_ / "S1",
                        bad / "S1", "--out", bad / "out", "--no-figure", "--quiet"});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("differs from the same run"), std::string::npos) << o.err;
  EXPECT_FALSE(exists(bad / "out"));
}

}  // namespace
