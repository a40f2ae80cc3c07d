// The simulation thread: commands run in order, pausing stops the clock, allowances bound the
// steps, and snapshots carry the frame, the status and the statistics to the UI.
#include <gtest/gtest.h>

#include "sim_runner.h"
#include "test_helpers.h"

using namespace clogbox;
using namespace clogbox::viewer;
using namespace std::chrono_literals;

namespace {

uint64_t fill(SimRunner& r, const Config& c) {
  return r.post([c](Session& s) { return s.new_fill(c); }, true);
}

bool done(const Snapshot& s, uint64_t command) { return s.commands_done >= command; }

}  // namespace

TEST(SimRunner, PausedRunnerDoesNotStep) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  SimRunner r(c);
  const uint64_t id = fill(r, c);
  auto snap = r.wait_for([&](const Snapshot& s) { return done(s, id); }, 30s);
  ASSERT_TRUE(done(*snap, id));
  EXPECT_TRUE(snap->has_frame);
  EXPECT_EQ(snap->status.phase, Phase::kSettling);
  EXPECT_EQ(snap->frame.grains.size(), 150u);
  EXPECT_EQ(snap->message, "");
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(r.latest()->status.step_count, 0);  // never started
  r.step_once();
  snap = r.wait_for([](const Snapshot& s) { return s.status.step_count >= 1; }, 10s);
  EXPECT_EQ(snap->status.step_count, 1);
}

TEST(SimRunner, AllowancesBoundTheSteps) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  SimRunner r(c);
  const uint64_t id = fill(r, c);
  r.wait_for([&](const Snapshot& s) { return done(s, id); }, 30s);
  r.set_running(true);
  r.grant(25, 1000);
  auto snap = r.wait_for([](const Snapshot& s) { return s.status.step_count >= 25; }, 10s);
  EXPECT_EQ(snap->status.step_count, 25);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(r.latest()->status.step_count, 25);  // nothing beyond what was granted
  // The cap stops a backlog from building while the simulation is slower than asked.
  r.set_running(false);
  r.grant(1000000, 10);
  r.set_running(true);
  r.grant(0, 10);
  std::this_thread::sleep_for(200ms);
  EXPECT_LE(r.latest()->status.step_count, 25 + 10);
}

TEST(SimRunner, RunsToAVerdictAndPublishesTheStatistics) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  SimRunner r(c);
  r.post([](Session& s) {
    s.set_open_when_settled(true);
    return std::string();
  });
  fill(r, c);
  r.set_unlimited(true);
  r.set_running(true);
  auto snap = r.wait_for([](const Snapshot& s) { return phase_is_final(s.status.phase); }, 120s);
  ASSERT_TRUE(phase_is_final(snap->status.phase));
  EXPECT_FALSE(snap->status.verdict.empty());
  ASSERT_NE(snap->stats, nullptr);
  EXPECT_EQ(snap->stats->runs, 1);
  EXPECT_EQ(snap->total_runs, 1);
  if (snap->status.phase == Phase::kClogged) {
    EXPECT_FALSE(snap->frame.arch.empty());  // the renderer can highlight it
    EXPECT_EQ(snap->stats->clogs, 1);
  }
}

TEST(SimRunner, RefusedCommandSaysWhy) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  SimRunner r(c);
  const uint64_t id = r.post([](Session& s) { return s.open_aperture(s.running_config()); });
  auto snap = r.wait_for([&](const Snapshot& s) { return done(s, id); }, 10s);
  EXPECT_NE(snap->message.find("New fill"), std::string::npos) << snap->message;
}

TEST(SimRunner, AutoKeepsGoingAndPausesStopIt) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  SimRunner r(c);
  r.set_auto_hold(0);
  r.post([c](Session& s) { return s.set_auto(true, c); }, true);
  r.set_unlimited(true);
  r.set_running(true);
  auto snap = r.wait_for([](const Snapshot& s) { return s.total_runs >= 2; }, 240s);
  ASSERT_GE(snap->total_runs, 2);
  EXPECT_TRUE(snap->status.auto_mode);
  r.set_running(false);
  std::this_thread::sleep_for(50ms);
  const auto paused = r.latest();
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(r.latest()->status.step_count, paused->status.step_count);
  EXPECT_EQ(r.latest()->status.run_index, paused->status.run_index);
}
