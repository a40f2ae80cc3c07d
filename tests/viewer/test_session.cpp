// What the controls do to a real silo (small, so the tests stay quick): New fill settles with the
// aperture closed and stops for the user; Open discharges to a verdict that is recorded; a D
// changed after settling discharges the same packing; Auto runs avalanche after avalanche.
#include <gtest/gtest.h>

#include "session.h"
#include "status.h"
#include "test_helpers.h"

using namespace clogbox;
using namespace clogbox::viewer;

namespace {

// Steps until `phase` or a final phase, a chunk at a time as the runner does.
void run_until(Session& s, Phase phase) {
  for (int i = 0; i < 10000 && s.simulation() && s.simulation()->phase() != phase &&
                  !phase_is_final(s.simulation()->phase());
       ++i)
    if (s.advance(500) == 0) break;
}

}  // namespace

TEST(Session, NothingToRunBeforeTheFirstFill) {
  Session s(small_silo(Shape::kSquare, 1.6));
  EXPECT_EQ(s.simulation(), nullptr);
  EXPECT_FALSE(s.runnable());
  EXPECT_EQ(s.advance(100), 0);
  EXPECT_NE(s.open_aperture(s.running_config()), "");  // refused: no silo
  EXPECT_EQ(make_status(s).phase_text, "no silo: press New fill");
}

TEST(Session, InvalidConfigurationIsRefusedAndNothingChanges) {
  Session s(small_silo(Shape::kSquare, 1.6));
  Config bad = small_silo(Shape::kSquare, 1.6);
  bad.friction = -1;
  const std::string why = s.new_fill(bad);
  EXPECT_NE(why.find("friction"), std::string::npos) << why;
  EXPECT_EQ(s.simulation(), nullptr);
  EXPECT_EQ(s.running_config().friction, 0.5);
}

TEST(Session, FillSettlesThenWaitsForOpenThenClogsAndRecords) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  Session s(c);
  ASSERT_EQ(s.new_fill(c), "");
  EXPECT_EQ(s.simulation()->phase(), Phase::kSettling);
  EXPECT_EQ(s.run_index(), 0);
  EXPECT_EQ(s.run_seed(), derive_run_seed(c.seed, c.shape, 0));
  EXPECT_EQ(make_status(s).phase_text, "settling");

  run_until(s, Phase::kSettled);
  ASSERT_EQ(s.simulation()->phase(), Phase::kSettled);
  // Settled, not Auto: the silo waits for the user.
  EXPECT_FALSE(s.runnable());
  EXPECT_EQ(s.advance(100), 0);

  ASSERT_EQ(s.open_aperture(c), "");
  EXPECT_EQ(s.simulation()->phase(), Phase::kDischarging);
  EXPECT_TRUE(s.protocol_run());
  run_until(s, Phase::kClogged);
  ASSERT_EQ(s.simulation()->phase(), Phase::kClogged);
  ASSERT_NE(s.finished(), nullptr);
  const Status st = make_status(s);
  EXPECT_EQ(st.phase_text, "clogged");
  EXPECT_EQ(st.verdict, verdict_line(*s.finished()));
  EXPECT_NE(st.verdict.find("clogged after"), std::string::npos);
  EXPECT_GE(st.since_last_pass, c.clog_timeout);
  // Recorded once, with the engine's own numbers.
  const GroupStats* g = s.log().group(c);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->runs, 1);
  EXPECT_EQ(g->clogs, 1);
  EXPECT_EQ(g->last_s, s.finished()->s);
  EXPECT_EQ(s.advance(100), 0);
  EXPECT_EQ(s.log().group(c)->runs, 1);
}

TEST(Session, OpeningBeforeSettlingIsNotRecorded) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  Session s(c);
  ASSERT_EQ(s.new_fill(c), "");
  s.advance(20);
  ASSERT_EQ(s.open_aperture(c), "");
  EXPECT_FALSE(s.protocol_run());
  run_until(s, Phase::kClogged);
  ASSERT_TRUE(phase_is_final(s.simulation()->phase()));
  EXPECT_EQ(s.log().total_runs(), 0);
  EXPECT_TRUE(s.last_result().has_value());
}

TEST(Session, NewApertureAfterSettlingDischargesTheSamePacking) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  Session s(c);
  ASSERT_EQ(s.new_fill(c), "");
  run_until(s, Phase::kSettled);
  Config wider = c;
  wider.aperture = 2.2;
  ASSERT_EQ(s.open_aperture(wider), "");
  EXPECT_EQ(s.running_config().aperture, 2.2);
  run_until(s, Phase::kClogged);
  ASSERT_TRUE(phase_is_final(s.simulation()->phase()));
  // The same avalanche as a batch run of that D and seed (the packing does not depend on D).
  const RunResult batch = run_avalanche(wider, s.run_seed());
  EXPECT_EQ(s.finished()->outcome, batch.outcome);
  EXPECT_EQ(s.finished()->s, batch.s);
  EXPECT_EQ(s.finished()->state_hash, batch.state_hash);
  EXPECT_NE(s.log().group(wider), nullptr);
  EXPECT_EQ(s.log().group(c), nullptr);
}

TEST(Session, AutoRunsAvalancheAfterAvalanche) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  Session s(c);
  ASSERT_EQ(s.set_auto(true, c), "");
  ASSERT_NE(s.simulation(), nullptr);
  EXPECT_TRUE(s.runnable());
  std::vector<uint64_t> seeds;
  for (int i = 0; i < 100000 && s.log().total_runs() < 3; ++i) {
    s.advance(1000);
    if (seeds.empty() || seeds.back() != s.run_seed()) seeds.push_back(s.run_seed());
  }
  ASSERT_EQ(s.log().total_runs(), 3);
  const GroupStats* g = s.log().group(c);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->runs, 3);
  EXPECT_EQ(g->clogs + g->censored + g->unsettled, 3);
  // Each avalanche a new silo from the batch's seed sequence.
  ASSERT_GE(seeds.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(seeds[i], derive_run_seed(c.seed, c.shape, i));
  // A verdict stops the advance so it can be seen; the next call refills.
  EXPECT_EQ(g->jamming.back().j.trials, 3);
  ASSERT_EQ(s.set_auto(false, c), "");
  EXPECT_FALSE(s.auto_mode());
}

TEST(Session, OpenWhenSettledOpensByItself) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  Session s(c);
  s.set_open_when_settled(true);
  ASSERT_EQ(s.new_fill(c), "");
  run_until(s, Phase::kClogged);
  EXPECT_TRUE(phase_is_final(s.simulation()->phase()));
  EXPECT_TRUE(s.protocol_run());
  EXPECT_EQ(s.log().total_runs(), 1);
}

TEST(Session, ResetForgetsEverything) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  Session s(c);
  s.set_open_when_settled(true);
  ASSERT_EQ(s.new_fill(c), "");
  run_until(s, Phase::kClogged);
  ASSERT_EQ(s.log().total_runs(), 1);
  s.reset();
  EXPECT_EQ(s.simulation(), nullptr);
  EXPECT_EQ(s.log().total_runs(), 0);
  ASSERT_EQ(s.new_fill(c), "");
  EXPECT_EQ(s.run_index(), 0);  // the run indices start again
}

TEST(Session, FlowRateCountsTheLastSecond) {
  Config c = small_silo(Shape::kDisk, 6.0);  // wide: it flows
  Session s(c);
  s.set_open_when_settled(true);
  ASSERT_EQ(s.new_fill(c), "");
  run_until(s, Phase::kDischarging);
  for (int i = 0; i < 1000 && s.simulation()->passed() < 30; ++i) s.advance(50);
  ASSERT_EQ(s.simulation()->phase(), Phase::kDischarging);
  const Status st = make_status(s);
  EXPECT_GT(st.recent_flow_rate, 0);
  EXPECT_NEAR(st.flow_rate, st.passed / st.time, 1e-9);
}
