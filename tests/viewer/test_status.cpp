// The status panel's words for each phase and verdict.
#include <gtest/gtest.h>

#include "status.h"

using namespace clogbox;
using namespace clogbox::viewer;

TEST(Status, PhaseLabels) {
  EXPECT_EQ(phase_label(Phase::kEmpty, 0, 5), "filling");
  EXPECT_EQ(phase_label(Phase::kSettling, 0, 5), "settling");
  EXPECT_EQ(phase_label(Phase::kClogged, 5, 5), "clogged");
  EXPECT_EQ(phase_label(Phase::kDischarged, 5, 5), "discharged");
  EXPECT_EQ(phase_label(Phase::kDischarging, 0.01, 5), "discharging");
  // No grain for a tenth of the timeout: the clog rule's clock is what matters now.
  EXPECT_EQ(phase_label(Phase::kDischarging, 0.5, 5), "waiting for the clog rule");
  EXPECT_EQ(phase_label(Phase::kDischarging, 0.49, 5), "discharging");
}

TEST(Status, VerdictLines) {
  RunResult r;
  r.outcome = Outcome::kClogged;
  r.s = 37;
  r.arch.grains = {4, 8, 15, 16, 23};
  EXPECT_EQ(verdict_line(r), "clogged after 37 grains, arch of 5 grains");
  r.s = 1;
  r.arch.grains = {4};
  EXPECT_EQ(verdict_line(r), "clogged after 1 grain, arch of 1 grain");
  r.outcome = Outcome::kDischarged;
  r.s = 120;
  r.censored = true;
  EXPECT_NE(verdict_line(r).find("at least 120 grains"), std::string::npos);
  r.outcome = Outcome::kUnsettled;
  EXPECT_NE(verdict_line(r).find("unsettled"), std::string::npos);
}
