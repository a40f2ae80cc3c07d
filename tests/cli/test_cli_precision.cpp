// `clogbox batch --precision H`: each point stops at the size its pilot fixes, the same with 1 or
// 2 threads, after a kill -9 and --resume, and with 3 shards (pilots, merge, --targets, merge);
// summary.csv's runs_target and halfwidth_J_N; the flags' errors.
#include <gtest/gtest.h>
#include <signal.h>

#include <array>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "cli_helpers.h"
#include "clogbox/batch.h"
#include "clogbox/journal.h"
#include "clogbox/precision.h"

using namespace clitest;

namespace {

// 2 shapes x 2 apertures; a pilot of 6 runs per point, at most 12. 100 grains: the disks at
// D = 4.5 empty the silo in every run, so the silo's size is most of the test's time.
std::vector<std::string> batch(const std::string& out, std::vector<std::string> extra = {}) {
  return concat(concat({"batch",
                        "--out",
                        out,
                        "--shapes",
                        "disk,square",
                        "--apertures",
                        "2.5,4.5",
                        "--precision",
                        "0.25",
                        "--min-runs",
                        "6",
                        "--max-runs",
                        "12",
                        "--N",
                        "15",
                        "--seed",
                        "3",
                        "--quiet",
                        "--grains",
                        "100",
                        "--width",
                        "10",
                        "--height",
                        "18",
                        "--clog-timeout",
                        "1"},
                       extra),
                {});
}

class CliPrecision : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ref_dir_ = new TempDir("precision");
    const Output o = run(batch(*ref_dir_ / "b", {"--threads", "1"}));
    ASSERT_EQ(o.code, 0) << o.err;
  }
  static void TearDownTestSuite() { delete ref_dir_; }
  static std::string ref(const std::string& leaf) { return *ref_dir_ / ("b/" + leaf); }
  static TempDir* ref_dir_;
};
TempDir* CliPrecision::ref_dir_ = nullptr;

}  // namespace

TEST_F(CliPrecision, EachPointStopsAtTheSizeItsPilotFixes) {
  const auto records = clogbox::read_journal(ref("runs.csv")).records;
  const clogbox::PrecisionRule rule{0.25, 6, 12, {15}};
  const clogbox::Sweep sweep{{clogbox::Shape::kDisk, clogbox::Shape::kSquare}, {2.5, 4.5}, 12};
  const auto targets = clogbox::precision_targets(rule, sweep, records);
  ASSERT_EQ(targets.size(), 4u);
  std::map<clogbox::PointKey, int64_t> runs;
  for (const auto& r : records) {
    ++runs[{r.shape, r.aperture}];
    EXPECT_LT(r.run, targets.at({r.shape, r.aperture})) << "a run beyond its point's target";
  }
  for (const auto& [key, target] : targets) {
    EXPECT_EQ(runs[key], target) << clogbox::shape_name(key.first) << " D=" << key.second;
    EXPECT_GE(target, 6);
    EXPECT_LE(target, 12);
  }
  // summary.csv: runs_target is the journal's count, halfwidth_J_15 half the Wilson interval.
  std::stringstream summary(slurp(ref("summary.csv")));
  std::string line;
  std::getline(summary, line);
  const auto head = split_csv_line(line);
  auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  ASSERT_LT(col("halfwidth_J_15"), head.size()) << line;
  int rows = 0;
  while (std::getline(summary, line)) {
    const auto cells = split_csv_line(line);
    ASSERT_EQ(cells.size(), head.size()) << line;
    EXPECT_EQ(cells[col("runs_target")], cells[col("runs")]) << line;
    const double half =
        (std::stod(cells[col("J_15_high")]) - std::stod(cells[col("J_15_low")])) / 2;
    EXPECT_NEAR(std::stod(cells[col("halfwidth_J_15")]), half, 1e-12) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  const std::string manifest = slurp(ref("batch.json"));
  EXPECT_NE(manifest.find("\"precision\""), std::string::npos) << manifest;
}

TEST_F(CliPrecision, TwoThreadsGiveTheSameJournal) {
  TempDir dir("precision-threads");
  const Output o = run(batch(dir / "b", {"--threads", "2"}));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(comparable_runs(dir / "b/runs.csv"), comparable_runs(ref("runs.csv")));
  EXPECT_EQ(slurp(dir / "b/summary.csv"), slurp(ref("summary.csv")));
}

TEST_F(CliPrecision, KilledAndResumedGivesTheSameJournal) {
  TempDir dir("precision-kill");
  const std::string journal = dir / "b/runs.csv";
  const pid_t pid = start(batch(dir / "b", {"--threads", "2"}));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (count_lines(journal) < 1 + 10 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  ASSERT_LT(count_lines(journal) - 1, count_lines(ref("runs.csv")) - 1)
      << "the batch finished before it could be killed";
  const Output o = run(batch(dir / "b", {"--threads", "2", "--resume"}));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(comparable_runs(journal), comparable_runs(ref("runs.csv")));
  EXPECT_EQ(slurp(dir / "b/summary.csv"), slurp(ref("summary.csv")));
  // Another rule is another batch.
  auto other = batch(dir / "b", {"--resume"});
  other[std::find(other.begin(), other.end(), "0.25") - other.begin()] = "0.3";
  const Output refused = run(other);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("precision: 0.25 (min-runs 6, N 15) vs 0.3"), std::string::npos)
      << refused.err;
}

// The shard procedure of docs/cli.md: each shard runs its share of the pilots; a merge fixes the
// sizes into its batch.json; each shard finishes its share of them with --targets; the final
// merge is the unsharded batch.
TEST_F(CliPrecision, ThreeShardsMergedEqualOneBatch) {
  TempDir dir("precision-shards");
  auto shard_dir = [&](int i) { return dir / ("s" + std::to_string(i)); };
  auto shard = [](int i) { return std::to_string(i) + "/3"; };
  auto stats = [&](std::vector<int> shards, const std::string& out) {
    std::vector<std::string> args = {"stats"};
    for (int i : shards) args.push_back(shard_dir(i));
    return run(concat(args, {"--N", "15", "--out", out}));
  };
  for (int i = 0; i < 3; ++i) {
    const Output o = run(batch(shard_dir(i), {"--shard", shard(i), "--threads", "2"}));
    ASSERT_EQ(o.code, 0) << o.err;
    // A shard holds a share of every pilot, never a whole one: it stops at the pilots.
    for (const auto& r : clogbox::read_journal(shard_dir(i) + "/runs.csv").records)
      EXPECT_LT(r.run, 6) << "shard " << i << " ran past the pilot";
  }
  const Output pilots = stats({0, 1, 2}, dir / "pilots");
  ASSERT_EQ(pilots.code, 0) << pilots.err;
  // The merge fixed every point's size, the same as the unsharded batch's pilots did.
  const auto manifest = clogbox::manifest_from_json(slurp(dir / "pilots/batch.json"), "pilots");
  const clogbox::PrecisionRule rule{0.25, 6, 12, {15}};
  const clogbox::Sweep sweep{{clogbox::Shape::kDisk, clogbox::Shape::kSquare}, {2.5, 4.5}, 12};
  EXPECT_EQ(manifest.targets, clogbox::precision_targets(
                                  rule, sweep, clogbox::read_journal(ref("runs.csv")).records));
  EXPECT_EQ(manifest.targets.size(), 4u);
  // A merge of one shard's pilots holds no whole pilot: it fixes nothing.
  ASSERT_EQ(stats({0}, dir / "part").code, 0);
  EXPECT_EQ(slurp(dir / "part/batch.json").find("targets"), std::string::npos);

  for (int i = 0; i < 3; ++i) {
    const Output o = run(batch(shard_dir(i), {"--shard", shard(i), "--threads", "2", "--resume",
                                              "--targets", dir / "pilots"}));
    ASSERT_EQ(o.code, 0) << o.err;
  }
  const Output merged = stats({0, 1, 2}, dir / "m");
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(comparable_runs(dir / "m/runs.csv"), comparable_runs(ref("runs.csv")));
  EXPECT_EQ(slurp(dir / "m/summary.csv"), slurp(ref("summary.csv")));
  EXPECT_NE(slurp(dir / "m/metadata.json").find("\"complete\": true"), std::string::npos);
  // A finished shard keeps the sizes in its batch.json: resumed without --targets, it runs
  // nothing more.
  const std::string finished = slurp(shard_dir(1) + "/runs.csv");
  const Output again = run(batch(shard_dir(1), {"--shard", shard(1), "--resume"}));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(slurp(shard_dir(1) + "/runs.csv"), finished);

  // Sizes from another batch are refused, naming what differs, and nothing is written: neither
  // in a shard's directory nor in a new one.
  const std::string pilots_json = slurp(dir / "pilots/batch.json");
  const TempDir fresh("precision-fresh-shard");
  const std::vector<std::array<std::string, 3>> edits = {
      {"\"halfwidth\": 0.25", "\"halfwidth\": 0.3",
       "precision: 0.3 (min-runs 6, N 15) vs 0.25 (min-runs 6, N 15)"},
      {"\"seed\": 3", "\"seed\": 4", "seed: 4 vs 3"},
      // The first "runs" is the sweep's (the targets' come after it).
      {"\"runs\": 12", "\"runs\": 16", "runs: 16 vs 12"},
  };
  for (const auto& [from, to, says] : edits) {
    std::string text = pilots_json;
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const TempDir other("precision-other-targets");
    std::ofstream(other / "batch.json") << text;
    for (const std::string& out : {shard_dir(2), fresh / "s"}) {
      const std::string journal = slurp(out + "/runs.csv"), json = slurp(out + "/batch.json");
      const Output o = run(batch(out, {"--shard", shard(2), "--resume", "--targets", other.path}));
      EXPECT_EQ(o.code, 2) << says << "\n" << o.err;
      EXPECT_NE(o.err.find("--targets: " + other.path +
                           "/batch.json is of another batch (stored vs now): " + says),
                std::string::npos)
          << o.err;
      EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
      EXPECT_EQ(slurp(out + "/runs.csv"), journal);
      EXPECT_EQ(slurp(out + "/batch.json"), json);
    }
  }
  // No merge there, and a merge that fixed nothing.
  const std::vector<std::pair<std::string, std::string>> empty = {
      {fresh.path, "--targets: " + fresh.path + ": no batch.json there"},
      {dir / "part", "--targets: " + dir / "part/batch.json fixes no point's size"}};
  for (const auto& [where, says] : empty) {
    const Output o = run(batch(fresh / "s", {"--shard", shard(0), "--targets", where}));
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_NE(o.err.find(says), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
  EXPECT_FALSE(exists(fresh / "s")) << "a refused shard was started";
}

TEST(CliPrecisionErrors, BadValuesExit2WithOneLineAndCreateNothing) {
  TempDir dir("precision-errors");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--precision", "0"}, "--precision: 0; allowed: a half-width in (0, 0.5]"},
      {{"--precision", "0.6"}, "--precision: 0.6; allowed"},
      {{"--precision", "nan"}, "--precision: nan"},
      {{"--precision", "x"}, "--precision"},
      {{"--precision", "0.1", "--min-runs", "0"}, "--min-runs: 0; allowed: integers >= 1"},
      {{"--precision", "0.1", "--min-runs", "9", "--max-runs", "5"},
       "--min-runs: 9 is more than --max-runs 5"},
      {{"--precision", "0.1", "--max-runs", "0"}, "--max-runs: 0"},
      {{"--min-runs", "5"}, "--min-runs: only with --precision H"},
      {{"--targets", "somewhere"}, "--targets: only with --precision H"},
  };
  for (const auto& [args, says] : cases) {
    const Output o = run(concat({"batch", "--out", dir / "never"}, args));
    EXPECT_EQ(o.code, 2) << says << "\n" << o.err;
    EXPECT_NE(o.err.find(says), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_FALSE(exists(dir / "never")) << says;
  }  // reproduce hands the flags to its batch, which checks them the same way.
  const Output o =
      run({"reproduce", "--preset", "quick", "--out", dir / "never", "--precision", "0.7"});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("--precision: 0.7; allowed: a half-width in (0, 0.5]"), std::string::npos)
      << o.err;
  EXPECT_FALSE(exists(dir / "never"));
}
