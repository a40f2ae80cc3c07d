// `clogbox study --plan` and `clogbox batch --plan`: the runs left and their cost, from journals
// whose seconds the test wrote, and a plan that runs and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_helpers.h"

using namespace clitest;
namespace fs = std::filesystem;

namespace {

// Two sweeps; the second arm has not run yet, so its points are not measured.
const char* kStudy = R"({"runs": 2,
  "set": {"grains": 60, "width": 8, "height": 12, "clog-timeout": 0.5},
  "sweeps": [{"name": "mix", "shapes": "disk,square", "apertures": "2.5,3"},
             {"name": "sq", "shapes": "square", "apertures": "3.5"}],
  "arms": [{"name": "default"},
           {"name": "bouncy", "set": {"restitution-threshold": 0}}]})";

// A journal with every value of `column` set to `seconds` ("" leaves them unknown), or, with
// `drop`, without that column: as a journal of an earlier version has it.
void set_column(const std::string& journal, const std::string& name, const std::string& seconds,
                bool drop = false) {
  const auto rows = csv_rows(journal);
  size_t column = 0;
  while (rows[0][column] != name) ++column;
  std::ostringstream out;
  for (size_t i = 0; i < rows.size(); ++i) {
    bool first = true;
    for (size_t c = 0; c < rows[i].size(); ++c) {
      if (drop && c == column) continue;
      out << (first ? "" : ",") << (i > 0 && c == column ? seconds : rows[i][c]);
      first = false;
    }
    out << "\n";
  }
  std::ofstream(journal) << out.str();
}

// Every file below `dir` with its contents: what a command that writes nothing leaves as it was.
std::map<std::string, std::string> tree(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    files[e.path().string()] = e.is_regular_file() ? slurp(e.path().string()) : "(directory)";
  return files;
}

// The plan's table rows by "arm sweep shape D", each its remaining columns split on blanks.
std::map<std::string, std::vector<std::string>> plan_rows(const std::string& out) {
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream in(out);
  std::string line;
  std::getline(in, line);  // what the plan is of
  std::getline(in, line);  // the header
  while (std::getline(in, line) && line.rfind("left:", 0) != 0) {
    std::istringstream cells(line);
    std::vector<std::string> c;
    for (std::string cell; cells >> cell;) c.push_back(cell);
    if (c.size() != 9) continue;
    rows[c[0] + " " + c[1] + " " + c[2] + " " + c[3]] = {c.begin() + 4, c.end()};
  }
  return rows;
}

// The first arm's batches once for the suite; each test plans over a copy with its own seconds.
class CliStudyPlan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("study-plan");
    std::ofstream(*dir_ / "study.json") << kStudy;
    const Output o = run({"study", *dir_ / "study.json", "--out", *dir_ / "s", "--arms", "default",
                          "--no-figure", "--threads", "2", "--quiet"});
    ASSERT_EQ(o.code, 0) << o.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  // A copy of the study whose default arm took 360 CPU seconds a discharge over "mix", 720 over
  // "sq", and 5000 real seconds (a machine shared with something else): the plan costs CPU.
  static std::string timed_copy(const std::string& name) {
    const std::string copy = *dir_ / name;
    fs::copy(*dir_ / "s", copy, fs::copy_options::recursive);
    for (const char* sweep : {"mix", "sq"}) {
      set_column(copy + "/default/" + sweep + "/runs.csv", "cpu_s",
                 sweep == std::string("mix") ? "360" : "720");
      set_column(copy + "/default/" + sweep + "/runs.csv", "wall_s", "5000");
    }
    return copy;
  }
  static Output plan(const std::string& out, std::vector<std::string> more) {
    return run(concat({"study", *dir_ / "study.json", "--out", out, "--plan"}, more));
  }
  static TempDir* dir_;
};
TempDir* CliStudyPlan::dir_ = nullptr;

}  // namespace

TEST_F(CliStudyPlan, RunsLeftCostTheSecondsTheirPointsRunsTook) {
  const Output o = plan(timed_copy("p"), {"--runs", "10", "--threads", "4"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out.find("plan for "), 0u) << o.out;
  EXPECT_NE(o.out.find(": 10 runs per point"), std::string::npos) << o.out;
  const auto rows = plan_rows(o.out);
  ASSERT_EQ(rows.size(), 10u) << o.out;  // 5 points in each arm
  using Cells = std::vector<std::string>;
  for (const char* point : {"mix disk 2.5", "mix disk 3", "mix square 2.5", "mix square 3"}) {
    // 2 runs done of 10, each run 360 s at this aperture: 8 x 360 s = 0.80 core-hours.
    EXPECT_EQ(rows.at(std::string("default ") + point),
              (Cells{"2", "8", "360.0", "cpu_s", "0.80"}));
    EXPECT_EQ(rows.at(std::string("bouncy ") + point), (Cells{"0", "10", "-", "-", "-"}));
  }
  EXPECT_EQ(rows.at("default sq square 3.5"), (Cells{"2", "8", "720.0", "cpu_s", "1.60"}));
  EXPECT_EQ(rows.at("bouncy sq square 3.5"), (Cells{"0", "10", "-", "-", "-"}));
  // 4 x 0.80 + 1.60 = 4.80 core-hours for the default arm's 40 runs; 50 of bouncy unmeasured.
  EXPECT_NE(o.out.find("left: 90 runs; 4.80 core-hours for the 40 of them at measured points, "
                       "about 1.20 hours on 4 threads\n"),
            std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("not measured: 5 points (50 runs) have no finished run yet"),
            std::string::npos)
      << o.out;
}

TEST_F(CliStudyPlan, AJournalWithoutCpuSecondsIsCostedAtItsRealSecondsAndSaysSo) {
  // "mix" as a clogbox before cpu_s wrote it (no such column): its points cost their 5000 real
  // seconds a run, 8 x 5000 s = 11.11 core-hours each; "sq" keeps its CPU seconds.
  const std::string copy = timed_copy("old");
  set_column(copy + "/default/mix/runs.csv", "cpu_s", "", /*drop=*/true);
  const Output o = plan(copy, {"--runs", "10", "--arms", "default"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto rows = plan_rows(o.out);
  using Cells = std::vector<std::string>;
  EXPECT_EQ(rows.at("default mix disk 3"), (Cells{"2", "8", "5000.0", "wall_s", "11.11"})) << o.out;
  EXPECT_EQ(rows.at("default sq square 3.5"), (Cells{"2", "8", "720.0", "cpu_s", "1.60"}));
  EXPECT_NE(o.out.find("(one core each; clock: cpu_s, or wall_s where a journal of an earlier "
                       "version has no cpu_s)\n"),
            std::string::npos)
      << o.out;
}

TEST_F(CliStudyPlan, ArmsAndSweepsAreThoseOfARunAndSoAreItsChecks) {
  const std::string copy = timed_copy("q");
  const Output o = plan(copy, {"--arms", "default", "--sweeps", "sq"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto rows = plan_rows(o.out);
  ASSERT_EQ(rows.size(), 1u) << o.out;
  // The file's 2 runs are done: nothing is left, the measured mean still stands.
  EXPECT_EQ(rows.at("default sq square 3.5"),
            (std::vector<std::string>{"2", "0", "720.0", "cpu_s", "0.00"}));
  EXPECT_EQ(o.out.find("not measured"), std::string::npos) << o.out;

  // Fewer runs than the batch has are done already (a resume would refuse them; a plan has
  // nothing to refuse), and what a resume would refuse otherwise, the plan refuses: a precision
  // rule over a batch of fixed size.
  const Output fewer = plan(copy, {"--runs", "1"});
  ASSERT_EQ(fewer.code, 0) << fewer.err;
  EXPECT_EQ(plan_rows(fewer.out).at("default mix disk 3"),
            (std::vector<std::string>{"1", "0", "360.0", "cpu_s", "0.00"}));
  EXPECT_EQ(plan_rows(fewer.out).at("bouncy mix disk 3"),
            (std::vector<std::string>{"0", "1", "-", "-", "-"}));
  const Output rule = plan(copy, {"--precision", "0.2", "--max-runs", "6"});
  EXPECT_EQ(rule.code, 2);
  EXPECT_NE(rule.err.find("was started with another configuration"), std::string::npos) << rule.err;
}

TEST_F(CliStudyPlan, ABatchPlansAsItsStudyDoesAndRefusesAnotherConfiguration) {
  // The study's default arm over "mix" is an ordinary batch directory; its own flags plan it.
  const std::string copy = timed_copy("b");
  const std::vector<std::string> batch = {
      "batch",   "--shapes",  "disk,square", "--apertures", "2.5,3",          "--grains", "60",
      "--width", "8",         "--height",    "12",          "--clog-timeout", "0.5",      "--runs",
      "10",      "--threads", "4",           "--plan",      "--out"};
  const Output o = run(concat(batch, {copy + "/default/mix"}));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("\nshape         D   done   left    s/run clock    core-h\n"),
            std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("\nsquare        3      2      8    360.0 cpu_s      0.80\n"),
            std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("left: 32 runs; 3.20 core-hours for the 32 of them at measured points, "
                       "about 0.80 hours on 4 threads\n"),
            std::string::npos)
      << o.out;
  std::vector<std::string> other = batch;
  other[6] = "61";  // --grains
  const Output refused = run(concat(other, {copy + "/default/mix"}));
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("grains: 60 vs 61"), std::string::npos) << refused.err;

  // A precision rule over a batch not started yet: every point at most its --max-runs.
  const Output fresh = run({"batch", "--shapes", "square", "--apertures", "3", "--precision", "0.2",
                            "--max-runs", "6", "--plan", "--out", *dir_ / "fresh"});
  ASSERT_EQ(fresh.code, 0) << fresh.err;
  EXPECT_NE(fresh.out.find(": at most 6 runs per point"), std::string::npos) << fresh.out;
  EXPECT_NE(fresh.out.find("\nsquare        3      0      6        - -             -\n"),
            std::string::npos)
      << fresh.out;
  EXPECT_FALSE(exists(*dir_ / "fresh"));
}

TEST_F(CliStudyPlan, WritesNothingAndCreatesNoDirectory) {
  const std::string copy = timed_copy("r");
  const auto before = tree(copy);
  ASSERT_EQ(plan(copy, {"--runs", "10"}).code, 0);
  EXPECT_EQ(tree(copy), before);

  // A study that has not started: every point to run, none measured, and no directory made.
  const Output o = plan(*dir_ / "none", {"--threads", "1"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_FALSE(exists(*dir_ / "none"));
  for (const auto& [point, cells] : plan_rows(o.out))
    EXPECT_EQ(cells, (std::vector<std::string>{"0", "2", "-", "-", "-"})) << point;
  EXPECT_NE(o.out.find("left: 20 runs; 0.00 core-hours for the 0 of them"), std::string::npos)
      << o.out;
}

TEST_F(CliStudyPlan, RefusesWhatItCannotPlan) {
  struct Bad {
    std::vector<std::string> args;
    std::string says;
  };
  for (const Bad& b :
       {Bad{{"--report"}, "--report excludes --plan"},
        Bad{{"--shard", "1/2"}, "--shard excludes --plan"},
        Bad{{"--merge", *dir_ / "s"}, "--plan excludes --merge"}, Bad{{"--runs", "0"}, "--runs"}}) {
    const Output o = plan(*dir_ / "s", b.args);
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_NE(o.err.find(b.says), std::string::npos) << o.err;
  }
}

TEST(CliValidatePlan, PlansTheCommittedQuickJournalAndNeedsADirectory) {
  // The committed `validate --quick --runs 200` journal, extended in thought to 250 runs: every
  // one of the 12 points has 50 left, each costing what its own 200 took on average.
  const std::string journal = std::string(CLOGBOX_SOURCE_DIR) + "/docs/validate/quick-200";
  const Output o =
      run({"validate", "--quick", "--runs", "250", "--out", journal, "--plan", "--threads", "2"});
  ASSERT_EQ(o.code, 0) << o.err;
  std::istringstream in(o.out);
  std::string line;
  int points = 0;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::vector<std::string> c;
    for (std::string cell; cells >> cell;) c.push_back(cell);
    if (c.size() != 7 || c[0] == "shape") continue;
    ++points;
    EXPECT_EQ(c[2], "200") << line;
    EXPECT_EQ(c[3], "50") << line;
    EXPECT_EQ(c[5], "wall_s") << line;  // its journal is of the version before cpu_s
    EXPECT_NEAR(std::stod(c[6]), 50 * std::stod(c[4]) / 3600, 0.006) << line;
  }
  EXPECT_EQ(points, 12) << o.out;
  EXPECT_NE(o.out.find("left: 600 runs;"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("not measured"), std::string::npos) << o.out;

  const Output bad = run({"validate", "--quick", "--plan"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--plan: needs --out DIR"), std::string::npos) << bad.err;
}

TEST(CliReproducePlan, ListsThePresetsPointsWritesNothingAndRefusesAShard) {
  TempDir dir("reproduce-plan");
  const Output o = run({"reproduce", "--preset", "quick", "--out", dir / "r", "--plan"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out.find("clogbox reproduce: preset quick"), 0u) << o.out;
  EXPECT_NE(o.out.find("\nplan for " + dir / "r" + ": "), std::string::npos) << o.out;
  // Nothing has run there: every point of the preset is to run and none is measured.
  EXPECT_NE(o.out.find("have no finished run yet"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find(" 0.00 core-hours for the 0 of them"), o.out.find(" 0.00 core-hours"))
      << o.out;
  EXPECT_FALSE(exists(dir / "r"));

  const Output bad =
      run({"reproduce", "--preset", "quick", "--out", dir / "r", "--plan", "--shard", "0/2"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--shard excludes --plan"), std::string::npos) << bad.err;
}
