// The viewer under the unclog and tap protocols: the panel's protocol fields reach the Config
// through validate(); Auto perturbs each clog until the fill's sequence is done and the
// statistics leave out each fill's first avalanche; the tap phase reads "tapping (k/K)".
#include <gtest/gtest.h>

#include <cstdio>

#include "avalanche_log.h"
#include "params.h"
#include "session.h"
#include "status.h"
#include "test_helpers.h"

using namespace clogbox;
using namespace clogbox::viewer;

namespace {

Config unclog_silo(int avalanches) {
  // Squares through a narrow aperture clog quickly; a short clog timeout keeps the test fast.
  Config c = small_silo(Shape::kSquare, 1.6);
  c.protocol = Protocol::kUnclog;
  c.avalanches = avalanches;
  return c;
}

Config tap_silo(int taps) {
  Config c = small_silo(Shape::kSquare, 1.6);
  c.protocol = Protocol::kTap;
  c.taps = taps;
  return c;
}

void run_until_final(Session& s) {
  for (int i = 0; i < 10000 && s.simulation() && !phase_is_final(s.simulation()->phase()); ++i)
    if (s.advance(500) == 0) break;
}

}  // namespace

TEST(ProtocolParams, ProtocolFieldsGoThroughValidateAndNeedANewFill) {
  const Config running = small_silo(Shape::kSquare, 1.6);
  ParamEditor editor{running};
  editor.draft().protocol = Protocol::kTap;
  editor.draft().taps = 3;
  editor.draft().tap_intensity = 4;
  editor.draft().tap_duration = 0.02;
  ASSERT_TRUE(editor.applicable());
  EXPECT_EQ(editor.applicable()->protocol, Protocol::kTap);
  EXPECT_EQ(editor.applicable()->taps, 3);
  EXPECT_EQ(editor.applicable()->tap_intensity, 4);
  EXPECT_EQ(editor.applicable()->tap_duration, 0.02);
  EXPECT_TRUE(editor.needs_new_fill(running));
  const auto pending = editor.pending(running);
  for (const char* f : {"protocol", "taps", "tap-intensity", "tap-duration"})
    EXPECT_NE(std::find(pending.begin(), pending.end(), f), pending.end()) << f;

  // Out of range values are refused by validate(), by the field the panel shows.
  editor.draft().taps = -1;
  editor.draft().tap_duration = 0;
  editor.draft().avalanches = 0;
  EXPECT_FALSE(editor.applicable());
  for (const char* f : {"taps", "tap-duration", "avalanches"}) {
    EXPECT_TRUE(editor.error_for(f)) << f;
    bool listed = false;
    for (const auto& p : panel_fields()) listed = listed || std::string(p.field) == f;
    EXPECT_TRUE(listed) << f;
    EXPECT_EQ(field_takes(f), Takes::kNewFill) << f;
  }
  EXPECT_EQ(field_takes("protocol"), Takes::kNewFill);
}

TEST(ProtocolParams, TapParametersSeparateStatisticsGroupsOnlyUnderTap) {
  Config a = small_silo(Shape::kSquare, 1.6), b = a;
  b.taps = 7;  // ignored by the refill protocol
  EXPECT_EQ(group_key(a), group_key(b));
  a.protocol = b.protocol = Protocol::kTap;
  EXPECT_NE(group_key(a), group_key(b));
  EXPECT_NE(group_label(a).find("tap"), std::string::npos);
}

TEST(ProtocolLog, FirstAvalancheOfEachFillIsLeftOutAsSummaryCsvDoes) {
  const Config c = unclog_silo(3);
  AvalancheLog log;
  auto clog = [](int size, bool first) {
    RunResult r;
    r.outcome = Outcome::kClogged;
    r.s = size;
    r.first_of_fill = first;
    r.arch.grains = {1, 2, 3};
    return r;
  };
  log.record(c, clog(40, true));
  log.record(c, clog(5, false));
  log.record(c, clog(7, false));
  log.record(c, clog(60, true));
  const GroupStats* g = log.group(c);
  ASSERT_NE(g, nullptr);
  // As summary.csv counts them: the dropped first avalanches are not runs of the statistics.
  EXPECT_EQ(g->runs, 2);
  EXPECT_EQ(g->dropped_first_of_fill, 2);
  EXPECT_EQ(log.total_runs(), 2);
  EXPECT_EQ(log.total_recorded(), 4);  // what --screenshot-runs counts: every verdict
  ASSERT_EQ(g->samples.size(), 2u);
  EXPECT_EQ(g->samples[0].s, 5);
  EXPECT_EQ(g->clogs, 2);
  EXPECT_DOUBLE_EQ(g->mean_s, 6);
  // J_N over the perturbed avalanches only: both are below 10 grains.
  ASSERT_GE(g->jamming.size(), 8u);
  EXPECT_DOUBLE_EQ(g->jamming[7].j.value, 1.0);  // N = 8
  EXPECT_EQ(g->last_s, 60);

  // The refill protocol keeps every avalanche (first_of_fill is always true there).
  Config refill = c;
  refill.protocol = Protocol::kRefill;
  AvalancheLog plain;
  plain.record(refill, clog(40, true));
  EXPECT_EQ(plain.group(refill)->samples.size(), 1u);
  EXPECT_EQ(plain.group(refill)->dropped_first_of_fill, 0);
}

TEST(ProtocolSession, PerturbIsRefusedUnlessClogUnderUnclog) {
  Session refill(small_silo(Shape::kSquare, 1.6));
  EXPECT_NE(refill.perturb(), "");  // no silo
  const Config c = unclog_silo(3);
  Session s(c);
  ASSERT_EQ(s.new_fill(c), "");
  EXPECT_FALSE(s.can_perturb());
  EXPECT_NE(s.perturb().find("only after a clog"), std::string::npos);
}

TEST(ProtocolSession, ManualPerturbStartsTheNextAvalancheOfTheSameFill) {
  const Config c = unclog_silo(3);
  Session s(c);
  s.set_open_when_settled(true);
  ASSERT_EQ(s.new_fill(c), "");
  run_until_final(s);
  ASSERT_EQ(s.simulation()->phase(), Phase::kClogged) << phase_name(s.simulation()->phase());
  ASSERT_TRUE(s.can_perturb());
  // The clog is on screen with the grains the perturbation will remove flagged.
  const Frame f = s.simulation()->frame();
  int flagged = 0;
  for (const auto& g : f.grains) flagged += g.line_of_sight;
  EXPECT_GT(flagged, 0);
  const Status st = make_status(s);
  EXPECT_TRUE(st.can_perturb);
  EXPECT_EQ(st.avalanche, 0);
  // The protocol's own notes: where the sequence is, and the flagged grains, counted alike.
  ASSERT_EQ(st.protocol_notes.size(), 2u);
  EXPECT_EQ(st.protocol_notes[0].text, "unclog: avalanche 1 of at most 3 of this fill");
  EXPECT_FALSE(st.protocol_notes[0].line_of_sight);
  EXPECT_EQ(st.protocol_notes[1].text,
            std::to_string(flagged) + (flagged == 1 ? " grain" : " grains") +
                " in line of sight (ringed), removed by the next perturbation");
  EXPECT_TRUE(st.protocol_notes[1].line_of_sight);
  // Recorded, and (the first of its fill) left out of the runs, as summary.csv does.
  EXPECT_EQ(s.log().group(c)->dropped_first_of_fill, 1);
  EXPECT_EQ(s.log().group(c)->runs, 0);

  const uint64_t seed = s.run_seed();
  ASSERT_EQ(s.perturb(), "");
  EXPECT_EQ(s.simulation()->phase(), Phase::kDischarging);
  EXPECT_EQ(s.finished(), nullptr);  // the next avalanche has no verdict yet
  EXPECT_EQ(s.run_seed(), seed);     // same silo, no refill
  const Status next = make_status(s);
  EXPECT_EQ(next.avalanche, 1);
  ASSERT_EQ(next.protocol_notes.size(), 1u);  // flowing again: no grains to flag
  EXPECT_EQ(next.protocol_notes[0].text, "unclog: avalanche 2 of at most 3 of this fill");
  EXPECT_TRUE(s.runnable());
}

TEST(ProtocolSession, AutoPerturbsEachClogUntilTheSequenceIsDoneThenRefills) {
  const Config c = unclog_silo(3);
  Session s(c);
  ASSERT_EQ(s.set_auto(true, c), "");
  // Every call stops at a verdict (so the runner can hold it on screen with the line of sight);
  // the next call perturbs, or refills when the sequence is done.
  int64_t first_fill_runs = -1;
  for (int i = 0; i < 20000 && s.run_index() < 1; ++i) {
    if (s.advance(500) == 0 && !s.runnable()) break;
    if (s.finished() && s.simulation()->phase() == Phase::kClogged && s.can_perturb()) {
      // Held clog: the frame flags the line of sight for the hold.
      int flagged = 0;
      for (const auto& g : s.simulation()->frame().grains) flagged += g.line_of_sight;
      EXPECT_GT(flagged, 0);
    }
    if (s.run_index() == 0) first_fill_runs = s.log().group(c) ? s.log().group(c)->runs : 0;
  }
  ASSERT_EQ(s.run_index(), 1) << "Auto never refilled";
  const GroupStats* g = s.log().group(c);
  ASSERT_NE(g, nullptr);
  // The first fill gave at most 3 avalanches (fewer if one discharged past N grains), each
  // recorded; only its first was dropped from the samples.
  // (runs, as summary.csv counts them, leave the dropped one out).
  EXPECT_GE(first_fill_runs, 0);
  EXPECT_LE(first_fill_runs, 2);
  EXPECT_EQ(g->dropped_first_of_fill, 1);
  EXPECT_EQ(static_cast<int64_t>(g->samples.size()) + g->unsettled, g->runs);
}

TEST(ProtocolStatus, TappingLabelCountsTheTapUnderWay) {
  EXPECT_EQ(tapping_label(Phase::kTapping, 0, 3), "tapping (1/3)");
  EXPECT_EQ(tapping_label(Phase::kSettling, 1, 3), "settling (after tap 1/3)");
}

TEST(ProtocolStatus, TapSiloShowsTappingThenPackingFractionsBeforeAndAfter) {
  const Config c = tap_silo(2);
  Session s(c);
  ASSERT_EQ(s.new_fill(c), "");
  bool saw_tapping = false;
  for (int i = 0; i < 200000 && s.simulation()->phase() != Phase::kSettled &&
                  !phase_is_final(s.simulation()->phase());
       ++i) {
    s.advance(20);  // short chunks: a tap lasts about 60 steps
    const Status st = make_status(s);
    if (st.phase == Phase::kTapping) {
      saw_tapping = true;
      const int done = s.simulation()->taps_done();
      EXPECT_EQ(st.phase_text, "tapping (" + std::to_string(done + 1) + "/2)");
      ASSERT_EQ(st.protocol_notes.size(), 2u);
      EXPECT_EQ(st.protocol_notes[0].text, "tap: " + std::to_string(done) + " of 2 taps done");
      EXPECT_EQ(st.protocol_notes[1].text.rfind("packing fraction before tapping: 0.", 0), 0u)
          << st.protocol_notes[1].text;
    }
  }
  ASSERT_TRUE(saw_tapping);
  ASSERT_EQ(s.simulation()->phase(), Phase::kSettled);
  const Status st = make_status(s);
  EXPECT_EQ(st.phase_text, "settled: ready to open");
  ASSERT_EQ(st.protocol_notes.size(), 2u);
  EXPECT_EQ(st.protocol_notes[0].text, "tap: 2 of 2 taps done");
  // "packing fraction: 0.7712 before tapping, 0.7790 after": both measured, both plausible.
  double before = 0, after = 0;
  ASSERT_EQ(std::sscanf(st.protocol_notes[1].text.c_str(),
                        "packing fraction: %lf before tapping, %lf after", &before, &after),
            2)
      << st.protocol_notes[1].text;
  EXPECT_GT(before, 0.3);
  EXPECT_GT(after, 0.3);
  EXPECT_LT(after, 1.0);
}

// The paper's protocol has nothing to add: no notes, nothing to perturb.
TEST(ProtocolStatus, RefillHasNoNotes) {
  const Config c = small_silo(Shape::kSquare, 1.6);
  Session s(c);
  s.set_open_when_settled(true);
  ASSERT_EQ(s.new_fill(c), "");
  run_until_final(s);
  const Status st = make_status(s);
  EXPECT_TRUE(st.protocol_notes.empty());
  EXPECT_FALSE(st.can_perturb);
  EXPECT_NE(s.perturb().find("only in a protocol of avalanche sequences"), std::string::npos);
}
