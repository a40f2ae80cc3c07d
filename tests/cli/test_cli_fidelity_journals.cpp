// The fidelity studies' journals committed in docs/fidelity/ report again to the committed
// tables: `clogbox study FILE --out COPY --report` on a copy of each directory writes the same
// study.csv, study_paired.csv, study_differences.csv and study_shapes.csv byte for byte, so the
// numbers in docs/fidelity.md can be drawn again by anyone from the repository, as it says; and
// the report and plan blocks the docs show are what the program prints on those journals.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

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
  fs::remove(copy + "/study_differences.csv");
  fs::remove(copy + "/study_shapes.csv");
  const Output o =
      run({"study", src + "assets/studies/" + study, "--out", copy, "--report", "--no-figure"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(slurp(copy + "/study.csv"), slurp(src + "docs/fidelity/" + journals + "/study.csv"));
  // The shapes' differences exist where a sweep has two shapes, and are then committed too.
  const std::string shapes = "docs/fidelity/" + journals + "/study_shapes.csv";
  EXPECT_EQ(fs::exists(copy + "/study_shapes.csv"), fs::exists(src + shapes)) << shapes;
  if (fs::exists(src + shapes)) {
    EXPECT_EQ(slurp(copy + "/study_shapes.csv"), slurp(src + shapes));
  }
  if (paired_committed) {
    for (const char* table : {"/study_paired.csv", "/study_differences.csv"}) {
      ASSERT_TRUE(fs::exists(copy + table)) << table;
      EXPECT_EQ(slurp(copy + table), slurp(src + "docs/fidelity/" + journals + table)) << table;
    }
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

TEST(FidelityJournals, TheBox2D21FollowUpReportsItsCommittedTables) {
  expect_reports_again("fidelity-box2d-2.1.json", "box2d-2.1", true);
}

// The confirmation: its default arm and a pilot of the restitution arm, paired with it.
TEST(FidelityJournals, TheConfirmationSoFarReportsItsCommittedTable) {
  expect_reports_again("fidelity-confirm.json", "confirm", true);
}

TEST(FidelityJournals, TheIterationsFollowUpReportsItsCommittedTables) {
  expect_reports_again("fidelity-iterations.json", "iterations", true);
}

TEST(FidelityJournals, ThePositionToleranceFollowUpReportsItsCommittedTables) {
  expect_reports_again("fidelity-position-tolerance.json", "position-tolerance", true);
}

// `text` cut into its lines (without their '\n').
std::vector<std::string> lines_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The lines of the output block under the command line `command` (exactly) in `doc`, a path
// from the source tree's top.
std::vector<std::string> doc_output_of(const std::string& doc, const std::string& command) {
  std::istringstream readme(slurp(std::string(CLOGBOX_SOURCE_DIR) + "/" + doc));
  std::vector<std::string> lines;
  bool in_block = false;
  for (std::string line; std::getline(readme, line);) {
    if (in_block && line.rfind("```", 0) == 0) break;
    if (in_block) lines.push_back(line);
    if (line == command) in_block = true;
  }
  return lines;
}

TEST(FidelityJournals, TheCommittedValidateRunsPrintWhatTheReadmeShows) {
  // The README's validate runs, resumed from copies of their journals: nothing left to run,
  // every line of the output the README shows, and exit 1 (claims fail). The third is the
  // mid-size journal judged by the difference rule, the last the full run in the paper's silo
  // (validate's defaults: 2000 grains, 20 x 180 d, 100 runs a point).
  const std::string src = std::string(CLOGBOX_SOURCE_DIR) + "/";
  struct Case {
    std::string dir;
    std::vector<std::string> flags;
    std::string readme_command;
  };
  const std::vector<std::string> mid = {"--grains",       "600", "--width", "20", "--height", "60",
                                        "--clog-timeout", "1",   "--runs",  "100"};
  std::vector<std::string> mid_difference = mid;
  mid_difference.insert(mid_difference.end(), {"--rule", "difference"});
  const std::string mid_command =
      "$ clogbox validate --grains 600 --width 20 --height 60 --clog-timeout 1 --runs 100 --out "
      "docs/validate/mid-100";
  const std::vector<Case> cases = {
      {"quick-200",
       {"--quick", "--runs", "200"},
       "$ clogbox validate --quick --runs 200 --out docs/validate/quick-200 --threads 2"},
      {"mid-100", mid, mid_command + " --threads 2"},
      {"mid-100", mid_difference, mid_command + " --resume --rule difference"},
      {"paper-100", {}, "$ clogbox validate --out docs/validate/paper-100 --threads 2"}};
  for (const Case& c : cases) {
    const std::vector<std::string> shown = doc_output_of("README.md", c.readme_command);
    ASSERT_GT(shown.size(), 20u) << c.readme_command << ": no output block in the README";
    TempDir tmp("validate_" + c.dir);
    const std::string copy = tmp / c.dir;
    fs::copy(src + "docs/validate/" + c.dir, copy, fs::copy_options::recursive);
    std::vector<std::string> args = {"validate", "--out", copy, "--resume", "--threads", "1"};
    args.insert(args.end(), c.flags.begin(), c.flags.end());
    const Output o = run(args);
    EXPECT_EQ(o.code, 1) << c.readme_command << ": " << o.err;
    EXPECT_NE(o.err.find(" 0 of "), std::string::npos) << c.dir << ": the resume ran: " << o.err;
    for (const std::string& line : shown)
      EXPECT_NE(o.out.find(line + "\n"), std::string::npos) << c.readme_command << ": " << line;
  }
}

TEST(FidelityJournals, EveryPlanOfACommittedJournalIsWhatTheDocsShow) {
  // The docs show what a committed run cost and has left: the confirmation's plan in
  // docs/cli.md and docs/fidelity.md, the paper-size validate's in the README. A plan reads the
  // journals and writes nothing, so it runs on them in place.
  struct Plan {
    std::vector<std::string> args;  // after `clogbox`; the journal directory follows --out
    std::vector<const char*> docs;
  };
  const std::vector<Plan> plans = {{{"study", "assets/studies/fidelity-confirm.json", "--out",
                                     "docs/fidelity/confirm", "--plan", "--threads", "2"},
                                    {"docs/cli.md", "docs/fidelity.md"}},
                                   {{"validate", "--out", "docs/validate/paper-100", "--plan",
                                     "--runs", "200", "--threads", "2"},
                                    {"README.md"}}};
  const std::string src = std::string(CLOGBOX_SOURCE_DIR) + "/";
  for (const Plan& p : plans) {
    std::string command = "$ clogbox", journal;
    std::vector<std::string> args;
    for (size_t i = 0; i < p.args.size(); ++i) {
      command += " " + p.args[i];
      // The study file and the journal are named from the source tree.
      const bool out = i > 0 && p.args[i - 1] == "--out";
      args.push_back(out || (i == 1 && p.args[0] == "study") ? src + p.args[i] : p.args[i]);
      if (out) journal = args.back();
    }
    const Output o = run(args);
    ASSERT_EQ(o.code, 0) << command << ": " << o.err;
    const std::vector<std::string> lines = lines_of(o.out);
    ASSERT_GT(lines.size(), 3u) << o.out;
    // The first line names the directory as given: the docs' relative path, the test's absolute.
    const std::string first = "plan for " + journal + ":";
    ASSERT_EQ(lines[0].rfind(first, 0), 0u) << lines[0];
    const std::string relative = journal.substr(src.size());
    for (const char* doc : p.docs) {
      const std::vector<std::string> shown = doc_output_of(doc, command);
      ASSERT_EQ(shown.size(), lines.size()) << doc << ": no or another plan block\n" << o.out;
      EXPECT_EQ(shown[0], "plan for " + relative + ":" + lines[0].substr(first.size())) << doc;
      for (size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(shown[i], lines[i]) << doc;
    }
  }
}

// Every report block of docs/fidelity.md (a `$ clogbox study ... --report` line and the output
// under it) is what the program prints on the committed journals, table for table: the command is
// run as shown on a copy of its directory, whose path the output then names. A block cut with a
// last line `...` is compared up to the cut. scripts/refresh-doc-blocks.py rewrites them.
TEST(FidelityJournals, EveryReportBlockOfTheFidelityPageIsWhatTheProgramPrints) {
  const std::string src = std::string(CLOGBOX_SOURCE_DIR) + "/";
  std::istringstream page(slurp(src + "docs/fidelity.md"));
  std::vector<std::string> commands;
  for (std::string line; std::getline(page, line);)
    if (line.rfind("$ clogbox study ", 0) == 0 && line.find(" --report") != std::string::npos)
      commands.push_back(line);
  ASSERT_GE(commands.size(), 7u) << "the page has a report block for each of its studies";
  for (const std::string& command : commands) {
    std::istringstream in(command.substr(std::string("$ clogbox ").size()));
    std::vector<std::string> args;
    for (std::string word; in >> word;) args.push_back(word);
    const auto out = std::find(args.begin(), args.end(), "--out");
    ASSERT_NE(out, args.end()) << command;
    ASSERT_NE(out + 1, args.end()) << command;
    const std::string dir = *(out + 1);
    TempDir tmp("fidelity_block");
    const std::string copy = tmp / "journals";
    fs::copy(src + dir, copy, fs::copy_options::recursive);
    *(out + 1) = copy;
    args[1] = src + args[1];  // the study file
    const Output o = run(args);
    ASSERT_EQ(o.code, 0) << command << ": " << o.err;
    std::vector<std::string> printed = lines_of(o.out);
    for (std::string& line : printed)
      for (size_t at; (at = line.find(copy)) != std::string::npos;)
        line.replace(at, copy.size(), dir);
    std::vector<std::string> shown = doc_output_of("docs/fidelity.md", command);
    ASSERT_GT(shown.size(), 3u) << command << ": no output block";
    if (shown.back() == "...") {
      shown.pop_back();
      ASSERT_GE(printed.size(), shown.size()) << command << "\n" << o.out;
      printed.resize(shown.size());
    }
    EXPECT_EQ(printed.size(), shown.size()) << command << "\n" << o.out;
    for (size_t i = 0; i < std::min(printed.size(), shown.size()); ++i)
      EXPECT_EQ(shown[i], printed[i]) << command << ", line " << i + 1 << " of its block";
  }
}
