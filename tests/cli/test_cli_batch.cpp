// `clogbox batch` and `clogbox stats`: the files and their columns, resume after SIGKILL, and the
// same runs with 1 thread, 2 threads, or 3 shards merged by stats.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_helpers.h"

using namespace clitest;

namespace {

// 2 shapes x 2 apertures x 3 runs = 12 runs of a tiny silo.
std::vector<std::string> sweep() {
  return concat({"--shapes", "disk,square", "--apertures", "2.5:3:0.5", "--runs", "3", "--seed",
                 "5", "--quiet"},
                tiny_silo());
}

std::vector<std::string> batch(const std::string& out, std::vector<std::string> extra = {}) {
  return concat(concat({"batch", "--out", out}, sweep()), extra);
}

std::string first_line(const std::string& path) {
  const std::string s = slurp(path);
  return s.substr(0, s.find('\n'));
}

// The reference: one uninterrupted batch on one thread, shared by the tests.
class CliBatch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ref_dir_ = new TempDir("reference");
    const Output o = run(batch(*ref_dir_ / "b", {"--threads", "1"}));
    ASSERT_EQ(o.code, 0) << o.err;
    ref_stdout_ = new std::string(o.out);
  }
  static void TearDownTestSuite() {
    delete ref_dir_;
    delete ref_stdout_;
  }
  static std::string ref(const std::string& leaf) { return *ref_dir_ / ("b/" + leaf); }
  static TempDir* ref_dir_;
  static std::string* ref_stdout_;
};
TempDir* CliBatch::ref_dir_ = nullptr;
std::string* CliBatch::ref_stdout_ = nullptr;

}  // namespace

TEST_F(CliBatch, WritesTheDocumentedFiles) {
  EXPECT_EQ(first_line(ref("runs.csv")),
            "shape,aperture,run,avalanche,sequence_end,first_of_fill,perturbation_tries,seed,"
            "outcome,s,censored,remaining,arch_size,arch_span,arch_height,duration_s,flow_time_s,"
            "flow_rate,fill_height,settle_time_s,settle_steps,packing_fraction,"
            "packing_fraction_before_tap,window_ended_asleep,window_ended_quiescent,"
            "discharge_steps,arch_side_share,packing_order,awake_grains,awake_height,"
            "awake_distance,state_hash,wall_s,transient_arches,cpu_s");
  EXPECT_EQ(count_lines(ref("runs.csv")), 1 + 12);
  EXPECT_EQ(first_line(ref("summary.csv")),
            "shape,aperture,runs,clogs,censored,unsettled,timeouts,mean_s,median_s,J_15,J_15_low,"
            "J_15_high,J_50,J_50_low,J_50_high,mean_arch,mean_flow_rate,tail_s_min,tail_scale,"
            "tail_scale_error,packing_fraction,packing_fraction_before_tap,dropped_first_of_fill,"
            "protocol,packing_order,arch_side_share,awake_grains,runs_target,halfwidth_J_15,"
            "halfwidth_J_50,transient_arches,transient_arches_known,arch_side_share_low,"
            "arch_side_share_high,windows_asleep,windows_asleep_low,windows_asleep_high,packings,"
            "packing_fraction_low,packing_fraction_high,packing_order_low,packing_order_high,"
            "awake_grains_low,awake_grains_high,awake_windows,awake_share,awake_share_low,"
            "awake_share_high,awake_height,awake_height_low,awake_height_high,awake_distance,"
            "awake_distance_low,awake_distance_high");
  EXPECT_EQ(count_lines(ref("summary.csv")), 1 + 4);  // one line per (shape, D)
  const std::string summary = slurp(ref("summary.csv"));
  EXPECT_NE(summary.find("\ndisk,2.5,3,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\nsquare,3,3,"), std::string::npos) << summary;
  EXPECT_EQ(first_line(ref("distribution.csv")), "shape,aperture,s,count,fraction");
  const auto meta = nlohmann::json::parse(slurp(ref("metadata.json")));
  EXPECT_EQ(meta.at("config").at("grains"), 60);
  EXPECT_EQ(meta.at("seeds").at("base_seed"), 5);
  EXPECT_TRUE(meta.at("version").is_string());
  EXPECT_EQ(meta.at("sweep").at("runs"), 3);
  EXPECT_EQ(meta.at("runs_in_journals"), 12);
  EXPECT_TRUE(meta.at("complete").get<bool>());
  EXPECT_TRUE(exists(ref("batch.json")));
  // The summary table on stdout.
  EXPECT_NE(ref_stdout_->find("J_15"), std::string::npos);
  EXPECT_NE(ref_stdout_->find("square"), std::string::npos);
  // No temporary file left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(ref(""))) ++files;
  EXPECT_EQ(files, 5);
}

TEST_F(CliBatch, TwoThreadsGiveTheSameRuns) {
  TempDir dir("threads");
  const Output o = run(batch(dir / "b", {"--threads", "2"}));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(comparable_runs(dir / "b/runs.csv"), comparable_runs(ref("runs.csv")));
  EXPECT_EQ(slurp(dir / "b/summary.csv"), slurp(ref("summary.csv")));
}

TEST_F(CliBatch, ThreeShardsMergedByStatsGiveTheSameRuns) {
  TempDir dir("shards");
  std::vector<std::string> dirs;
  for (int i = 0; i < 3; ++i) {
    dirs.push_back(dir.path + "/s" + std::to_string(i));
    const Output o =
        run(batch(dirs.back(), {"--shard", std::to_string(i) + "/3", "--threads", "1"}));
    ASSERT_EQ(o.code, 0) << o.err;
    EXPECT_GT(count_lines(dirs.back() + "/runs.csv"), 1);
  }
  const Output o = run({"stats", dirs[0], dirs[1], dirs[2], "--out", dir / "merged"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(comparable_runs(dir / "merged/runs.csv"), comparable_runs(ref("runs.csv")));
  EXPECT_EQ(slurp(dir / "merged/summary.csv"), slurp(ref("summary.csv")));
  EXPECT_EQ(slurp(dir / "merged/distribution.csv"), slurp(ref("distribution.csv")));
  // Two shards of three: the merge says runs are missing but still summarises them.
  const Output partial = run({"stats", dirs[0], dirs[1]});
  EXPECT_EQ(partial.code, 0);
  EXPECT_NE(partial.err.find("of the sweep's 12 runs"), std::string::npos) << partial.err;
}

TEST_F(CliBatch, ResumeAfterSigkillGivesExactlyTheUninterruptedRuns) {
  TempDir dir("kill");
  const std::string journal = dir / "b/runs.csv";
  const pid_t pid = start(batch(dir / "b", {"--threads", "2"}));
  // Kill it once a few runs are in the journal, with others in flight.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_lines(journal) < 1 + 4 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  const int before = count_lines(journal) - 1;
  ASSERT_GE(before, 4);
  ASSERT_LT(before, 12) << "the batch finished before it could be killed";
  EXPECT_FALSE(exists(dir / "b/summary.csv"));

  // A torn last line, as a kill in the middle of a write leaves.
  std::ofstream(journal, std::ios::app) << "square,3,2,123,clo";
  const Output o = run(batch(dir / "b", {"--threads", "2", "--resume"}));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(comparable_runs(journal), comparable_runs(ref("runs.csv")));
  EXPECT_EQ(slurp(dir / "b/summary.csv"), slurp(ref("summary.csv")));

  // Resuming a finished batch runs nothing and changes no run.
  const std::string lines = slurp(journal);
  EXPECT_EQ(run(batch(dir / "b", {"--resume"})).code, 0);
  EXPECT_EQ(slurp(journal), lines);
}

TEST_F(CliBatch, SigtermStopsCleanlyAndResumeFinishes) {
  TempDir dir("term");
  const std::string journal = dir / "b/runs.csv";
  const pid_t pid = start(batch(dir / "b", {"--threads", "2"}));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_lines(journal) < 1 + 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGTERM);
  // Stops after the runs in flight, writes the summaries of what is done, exits 128 + 15.
  EXPECT_EQ(wait_for(pid), 128 + SIGTERM);
  const int done = count_lines(journal) - 1;
  ASSERT_LT(done, 12) << "the batch finished before it could be stopped";
  ASSERT_TRUE(exists(dir / "b/summary.csv"));
  EXPECT_FALSE(nlohmann::json::parse(slurp(dir / "b/metadata.json")).at("complete").get<bool>());
  const Output o = run(batch(dir / "b", {"--resume"}));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(comparable_runs(journal), comparable_runs(ref("runs.csv")));
}

TEST_F(CliBatch, RefusesToOverwriteOrResumeAnotherConfiguration) {
  TempDir dir("guard");
  std::filesystem::copy(ref(""), dir / "b");
  const std::string journal = slurp(dir / "b/runs.csv");
  const std::string summary = slurp(dir / "b/summary.csv");
  // Without --resume: exit 2, nothing touched.
  Output o = run(batch(dir / "b"));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--resume"), std::string::npos) << o.err;
  // --resume with a different configuration: exit 2 naming what differs.
  o = run(batch(dir / "b", {"--resume", "--grains", "70"}));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("grains: 60 vs 70"), std::string::npos) << o.err;
  // Fewer runs than started is another batch (more runs extend it: the next test).
  o = run(batch(dir / "b", {"--resume", "--runs", "2"}));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("runs: 3 vs 2"), std::string::npos) << o.err;
  o = run(batch(dir / "b", {"--resume", "--shard", "1/2"}));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("shard: 0/1 vs 1/2"), std::string::npos) << o.err;
  EXPECT_EQ(slurp(dir / "b/runs.csv"), journal);
  EXPECT_EQ(slurp(dir / "b/summary.csv"), summary);
  // The same batch twice merges (identical runs); batches of different configurations do not.
  const Output same = run({"stats", ref(""), dir / "b"});
  EXPECT_EQ(same.code, 0) << same.err;
  const Output other =
      run(concat({"batch", "--out", dir / "other", "--runs", "1", "--quiet", "--seed", "5"},
                 concat(tiny_silo(), {"--grains", "70"})));
  ASSERT_EQ(other.code, 0) << other.err;
  const Output mixed = run({"stats", ref(""), dir / "other", "--out", dir / "mixed"});
  EXPECT_EQ(mixed.code, 2);
  EXPECT_NE(mixed.err.find("grains: 60 vs 70"), std::string::npos) << mixed.err;
  EXPECT_FALSE(exists(dir / "mixed"));
}

TEST_F(CliBatch, ResumeWithMoreRunsExtendsTheBatchWithTheNextRunIndices) {
  TempDir dir("extend");
  std::filesystem::copy(ref(""), dir / "b");
  const std::string journal = slurp(dir / "b/runs.csv");
  const Output o = run(batch(dir / "b", {"--resume", "--runs", "4"}));
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string extended = slurp(dir / "b/runs.csv");
  EXPECT_EQ(extended.substr(0, journal.size()), journal) << "the old runs must stay as they were";
  EXPECT_EQ(count_lines(dir / "b/runs.csv"), count_lines(ref("runs.csv")) + 4);  // run 3 x 4 points
  EXPECT_NE(extended.find(",3,0,1,1,0,"), std::string::npos) << "run index 3 was not added";
  EXPECT_NE(slurp(dir / "b/batch.json").find("\"runs\": 4"), std::string::npos);
}

TEST_F(CliBatch, StatsRecomputesWithOtherN) {
  TempDir dir("stats");
  std::filesystem::copy(ref(""), dir / "b");
  const Output o = run({"stats", dir / "b", "--N", "5,10,100"});
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string header = first_line(dir / "b/summary.csv");
  EXPECT_NE(header.find("J_5,J_5_low,J_5_high,J_10,"), std::string::npos) << header;
  EXPECT_NE(header.find("J_100_high"), std::string::npos) << header;
  EXPECT_NE(o.out.find("J_100"), std::string::npos);
  EXPECT_EQ(run({"stats", dir / "b", "--N", "0"}).code, 2);
}
