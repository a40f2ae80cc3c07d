// The fidelity studies' journals committed in docs/fidelity/ report again to the committed
// tables: `clogbox study FILE --out COPY --report` on a copy of each directory writes the same
// study.csv and study_paired.csv byte for byte, so the numbers in docs/fidelity.md can be drawn
// again by anyone from the repository, as it says.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_helpers.h"

using namespace clitest;
namespace fs = std::filesystem;

namespace {

void expect_reports_again(const std::string& study, const std::string& journals,
                          bool paired_committed) {
  const std::string src = std::string(CLOGBOX_SOURCE_DIR) + "/";
  TempDir tmp("fidelity_" + journals);
  const std::string copy = tmp / "journals";
  fs::copy(src + "docs/fidelity/" + journals, copy, fs::copy_options::recursive);
  fs::remove(copy + "/study.csv");
  fs::remove(copy + "/study_paired.csv");
  const Output o =
      run({"study", src + "assets/studies/" + study, "--out", copy, "--report", "--no-figure"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(slurp(copy + "/study.csv"), slurp(src + "docs/fidelity/" + journals + "/study.csv"));
  if (paired_committed) {
    EXPECT_EQ(slurp(copy + "/study_paired.csv"),
              slurp(src + "docs/fidelity/" + journals + "/study_paired.csv"));
  }
}

}  // namespace

TEST(FidelityJournals, TheScreeningReportsItsCommittedTable) {
  expect_reports_again("fidelity-screen.json", "screen", false);
}

TEST(FidelityJournals, TheRestitutionFollowUpReportsItsCommittedTables) {
  expect_reports_again("fidelity-restitution.json", "restitution", true);
}

TEST(FidelityJournals, TheBlockLimitFollowUpReportsItsCommittedTables) {
  expect_reports_again("fidelity-block-limit.json", "block-limit", true);
}
