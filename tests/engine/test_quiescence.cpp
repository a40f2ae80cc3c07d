// The optional quiescence shortcut of the clog window (Config::quiescence_shortcut): on a small
// silo sweep it must not change J_N beyond its 95% error bars, and it must save steps; the exact
// early end (every body asleep) is reported per run either way.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <mutex>

#include "clogbox/batch.h"
#include "clogbox/statistics.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

// A small silo whose clog window (1 s) is longer than the shortcut's quiescence_time (0.5 s),
// so the shortcut has something to cut.
Config silo_with_shortcut(bool shortcut) {
  Config c = tiny_silo(1.0, 21);
  c.quiescence_shortcut = shortcut;
  return c;
}

struct SweepResult {
  std::map<RunKey, RunResult> runs;
  int64_t steps = 0;
};

SweepResult run_sweep(bool shortcut) {
  const Sweep sweep{{Shape::kDisk, Shape::kSquare}, {2.5, 3.5}, 8};
  SweepResult out;
  std::mutex m;
  BatchCallbacks cb;
  cb.on_run = [&](const FinishedRun& run) {
    std::lock_guard<std::mutex> lock(m);
    out.runs.emplace(run.key, run.result);
    out.steps += run.result.discharge_steps;
  };
  run_batch(silo_with_shortcut(shortcut), plan_work(sweep, {0, 1}), 2, cb);
  return out;
}

std::vector<AvalancheSample> samples(const SweepResult& r, Shape shape, double aperture) {
  std::vector<AvalancheSample> out;
  for (const auto& [key, res] : r.runs)
    if (key.shape == shape && key.aperture == aperture && res.outcome != Outcome::kUnsettled)
      out.push_back({res.s, res.outcome != Outcome::kClogged});
  return out;
}

class Quiescence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    off_ = new SweepResult(run_sweep(false));
    on_ = new SweepResult(run_sweep(true));
  }
  static void TearDownTestSuite() {
    delete off_;
    delete on_;
  }
  static SweepResult* off_;
  static SweepResult* on_;
};
SweepResult* Quiescence::off_ = nullptr;
SweepResult* Quiescence::on_ = nullptr;

}  // namespace

TEST_F(Quiescence, SameRunsWithTheSameSeeds) {
  ASSERT_EQ(off_->runs.size(), 32u);
  ASSERT_EQ(on_->runs.size(), 32u);
  for (const auto& [key, off] : off_->runs) {
    const RunResult& on = on_->runs.at(key);
    EXPECT_EQ(on.seed, off.seed);
    // Settling does not depend on the clog window: the same packing is discharged.
    EXPECT_EQ(on.packing_info.settle_steps, off.packing_info.settle_steps);
    EXPECT_FALSE(off.window_ended_quiescent) << "the shortcut is off by default";
  }
}

TEST_F(Quiescence, JammingProbabilityWithinTheErrorBars) {
  for (Shape shape : {Shape::kDisk, Shape::kSquare})
    for (double d : {2.5, 3.5})
      for (int n : {5, 15, 30}) {
        const Proportion off = jamming_probability(samples(*off_, shape, d), n);
        const Proportion on = jamming_probability(samples(*on_, shape, d), n);
        EXPECT_EQ(on.trials, off.trials);
        EXPECT_GE(on.value, off.low) << shape_name(shape) << " D=" << d << " N=" << n;
        EXPECT_LE(on.value, off.high) << shape_name(shape) << " D=" << d << " N=" << n;
      }
}

TEST_F(Quiescence, ShortcutSavesSteps) {
  int quiescent = 0;
  for (const auto& [key, on] : on_->runs) {
    const RunResult& off = off_->runs.at(key);
    // Ending the window early can only shorten a run.
    EXPECT_LE(on.discharge_steps, off.discharge_steps) << shape_name(key.shape) << " #" << key.run;
    if (on.window_ended_quiescent) {
      ++quiescent;
      EXPECT_FALSE(on.window_ended_asleep);  // one reason per run
    }
  }
  EXPECT_GT(quiescent, 0) << "no window ended by the shortcut: the test silo says nothing";
  EXPECT_LT(on_->steps, off_->steps);
  std::printf("quiescence shortcut: %d of %zu windows ended quiescent, %lld vs %lld steps\n",
              quiescent, on_->runs.size(), static_cast<long long>(on_->steps),
              static_cast<long long>(off_->steps));
}

TEST_F(Quiescence, AsleepEndIsExactAndReported) {
  // The exact early end is always on: a run whose window ended asleep without the shortcut ends
  // the same way with it (every body asleep before any quiescence period could complete), or
  // earlier by the shortcut, never later.
  for (const auto& [key, off] : off_->runs) {
    if (!off.window_ended_asleep) continue;
    const RunResult& on = on_->runs.at(key);
    EXPECT_TRUE(on.window_ended_asleep || on.window_ended_quiescent);
    EXPECT_LE(on.discharge_steps, off.discharge_steps);
  }
}
