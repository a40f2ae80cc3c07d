// The batch engine: sweep text, sharding, planning around finished runs, the manifest, and the
// thread pool (same runs whatever the thread count, and the same as one-off avalanches).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <thread>

#include "clogbox/batch.h"
#include "clogbox/journal.h"
#include "clogbox/number_format.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

Config tiny() { return tiny_silo(0.5, 11); }

// The journal line of every run of a batch, minus the time it took (real and CPU), by key.
std::map<RunKey, std::string> run_lines(const Config& base, const Sweep& sweep, int threads) {
  std::map<RunKey, std::string> out;
  std::mutex m;
  BatchCallbacks cb;
  cb.on_run = [&](const FinishedRun& run) {
    const JournalRecord r = without_timing(make_journal_record(run.key, run.result));
    std::lock_guard<std::mutex> lock(m);
    EXPECT_TRUE(out.emplace(run.key, format_journal_record(r)).second);
  };
  const auto units = plan_work(sweep, {0, 1});
  EXPECT_EQ(run_batch(base, units, threads, cb), count_runs(units));
  return out;
}

}  // namespace

TEST(BatchText, ApertureRangesAndLists) {
  EXPECT_EQ(parse_aperture_list("2.5:4.5:0.5"), (std::vector<double>{2.5, 3, 3.5, 4, 4.5}));
  EXPECT_EQ(parse_aperture_list("3.5"), (std::vector<double>{3.5}));
  EXPECT_EQ(parse_aperture_list("2,3:4:1,2"), (std::vector<double>{2, 3, 4}));  // deduplicated
  // 0.1 steps land on the decimal values and include the end.
  const auto v = parse_aperture_list("2.5:2.8:0.1");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[3], 2.8);
  EXPECT_EQ(format_double(v[1]), "2.6");
  for (const char* bad : {"", "a", "2:1:0.5", "2:3:0", "2:3:-1", "2:3", "2::1", "2,,3", "nan"})
    EXPECT_THROW(parse_aperture_list(bad), std::invalid_argument) << bad;
}

TEST(BatchText, ShapesAndShards) {
  EXPECT_EQ(parse_shape_list("square,disk,square"),
            (std::vector<Shape>{Shape::kSquare, Shape::kDisk}));
  EXPECT_EQ(parse_shape_list("all").size(), 7u);
  try {
    parse_shape_list("disk,blob");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'blob'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("heptagon"), std::string::npos);
  }
  const ShardSpec s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(format_shard(s), "2/5");
  for (const char* bad : {"5/5", "-1/3", "1", "1/0", "a/b", "1/3/4", ""})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

TEST(BatchPlan, ShardsPartitionTheSweep) {
  const Sweep sweep{{Shape::kDisk, Shape::kSquare, Shape::kTriangle}, {2, 3}, 7};
  std::set<std::pair<Shape, int64_t>> seen;
  int64_t runs = 0;
  for (int i = 0; i < 4; ++i) {
    const auto units = plan_work(sweep, {i, 4});
    runs += count_runs(units);
    for (const auto& u : units) {
      EXPECT_TRUE(seen.insert({u.shape, u.run}).second);  // no unit in two shards
      EXPECT_EQ(u.apertures, (std::vector<double>{2, 3}));
    }
    // Shard i holds units k = i, i+4, ... of the shape-major order.
    for (const auto& u : units) {
      const int64_t shape_index = u.shape == Shape::kDisk ? 0 : u.shape == Shape::kSquare ? 1 : 2;
      EXPECT_EQ((shape_index * 7 + u.run) % 4, i);
    }
  }
  EXPECT_EQ(runs, 3 * 2 * 7);
  EXPECT_EQ(seen.size(), 21u);
  // Execution order is run-major.
  const auto all = plan_work(sweep, {0, 1});
  for (size_t k = 1; k < all.size(); ++k) EXPECT_LE(all[k - 1].run, all[k].run);
  EXPECT_EQ(all[0].shape, Shape::kDisk);
  EXPECT_EQ(all[1].shape, Shape::kSquare);
}

TEST(BatchPlan, SkipsFinishedRuns) {
  const Sweep sweep{{Shape::kDisk}, {2, 3, 4}, 2};
  const std::set<RunKey> done = {
      {Shape::kDisk, 3, 0}, {Shape::kDisk, 2, 1}, {Shape::kDisk, 3, 1}, {Shape::kDisk, 4, 1}};
  const auto units = plan_work(sweep, {0, 1}, done);
  ASSERT_EQ(units.size(), 1u);  // run 1 is complete: no unit at all
  EXPECT_EQ(units[0].run, 0);
  EXPECT_EQ(units[0].apertures, (std::vector<double>{2, 4}));
  EXPECT_EQ(count_runs(units), 2);
}

TEST(BatchThreads, ZeroMeansEveryCoreAndAPositiveCountIsKept) {
  EXPECT_EQ(resolved_threads(3), 3);
  EXPECT_EQ(resolved_threads(1), 1);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(resolved_threads(0), cores);
  EXPECT_EQ(resolved_threads(-2), cores);
}

TEST(BatchManifest, RoundTripAndDifferences) {
  BatchManifest m{"0.1.0", tiny(), {{Shape::kSquare, Shape::kDisk}, {2.5, 2.6}, 10}, {1, 3}};
  const BatchManifest back = manifest_from_json(manifest_to_json(m), "batch.json");
  EXPECT_TRUE(manifest_differences(m, back).empty());
  EXPECT_EQ(back.sweep.apertures, m.sweep.apertures);
  EXPECT_EQ(back.shard.index, 1);
  BatchManifest other = m;
  other.config.grains = 61;
  other.sweep.runs = 11;
  other.shard = {2, 3};
  const auto diffs = manifest_differences(m, other);
  ASSERT_EQ(diffs.size(), 3u);
  EXPECT_EQ(diffs[0], "grains: 60 vs 61");
  EXPECT_EQ(diffs[1], "runs: 10 vs 11");
  EXPECT_EQ(diffs[2], "shard: 1/3 vs 2/3");
  EXPECT_EQ(manifest_differences(m, other, /*compare_shard=*/false).size(), 2u);
  other = m;
  other.config.aperture = 9;  // the sweep decides the aperture: not a difference
  EXPECT_TRUE(manifest_differences(m, other).empty());
  EXPECT_THROW(manifest_from_json("{}", "batch.json"), std::invalid_argument);
}

TEST(BatchRun, SameRunsWhateverTheThreadCountAndAsOneOffAvalanches) {
  const Config base = tiny();
  const Sweep sweep{{Shape::kDisk, Shape::kSquare}, {2.5, 3}, 2};
  const auto one = run_lines(base, sweep, 1);
  const auto two = run_lines(base, sweep, 2);
  EXPECT_EQ(one.size(), 8u);
  EXPECT_EQ(one, two);
  // Settle once, discharge many gives each run exactly the avalanche of a fresh silo.
  for (const RunKey key : {RunKey{Shape::kSquare, 3, 1}, RunKey{Shape::kDisk, 2.5, 0}}) {
    RunResult fresh = run_avalanche(run_config(base, key.shape, key.aperture),
                                    derive_run_seed(base.seed, key.shape, key.run));
    EXPECT_EQ(one.at(key), format_journal_record(without_timing(make_journal_record(key, fresh))));
  }
}

// What --plan costs runs at: every avalanche carries the CPU seconds of the thread that ran it,
// which cannot exceed the real seconds it took (one thread runs a packing and its discharges).
TEST(BatchRun, EveryAvalancheHasItsCpuSecondsAndNoMoreThanItsRealSeconds) {
  for (const Protocol protocol : {Protocol::kRefill, Protocol::kUnclog}) {
    Config base = small_silo(Shape::kDisk, 1.8);
    base.protocol = protocol;
    base.avalanches = 3;
    std::mutex m;
    std::vector<RunResult> results;
    BatchCallbacks cb;
    cb.on_run = [&](const FinishedRun& run) {
      std::lock_guard<std::mutex> lock(m);
      results.push_back(run.result);
    };
    const auto units = plan_work({{Shape::kDisk, Shape::kSquare}, {1.8, 2.2}, 2}, {0, 1});
    ASSERT_EQ(run_batch(base, units, 2, cb), count_runs(units));
    ASSERT_GE(results.size(), 8u);
    for (const RunResult& r : results) {
      EXPECT_GT(r.cpu_s, 0) << protocol_name(protocol);
      // The CPU clock is read just after the real one: allow a millisecond of reading order.
      EXPECT_LE(r.cpu_s, r.wall_s + 1e-3) << protocol_name(protocol);
    }
  }
}

TEST(BatchRun, StopRequestAndCallbackErrors) {
  const Config base = tiny();
  const auto units = plan_work({{Shape::kDisk}, {3}, 4}, {0, 1});
  BatchCallbacks stop;
  stop.stop_requested = [] { return true; };
  EXPECT_EQ(run_batch(base, units, 2, stop), 0);
  BatchCallbacks throwing;
  throwing.on_run = [](const FinishedRun&) { throw std::runtime_error("disk full"); };
  EXPECT_THROW(run_batch(base, units, 2, throwing), std::runtime_error);
}

TEST(BatchRun, ReplayGivesTheRunsFinalFrame) {
  const Config c = run_config(tiny(), Shape::kSquare, 2.5);
  const uint64_t seed = derive_run_seed(c.seed, c.shape, 0);
  const Packing p = settle_packing(c, seed);
  const RunResult r = discharge_packing(c, p, seed);
  const Frame f = replay_final_frame(c, p, seed);
  EXPECT_EQ(f.passed, r.s);
  EXPECT_EQ(f.arch, r.arch.grains);
  EXPECT_TRUE(phase_is_final(f.phase));
}
