// `clogbox study`'s paired comparison: every arm after the first read run by run against the first
// over the sweeps both ran (OUT/study_paired.csv and a table per sweep), recomputed here from the
// two arms' journals; a study of one arm has none.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli_helpers.h"
#include "clogbox/number_format.h"
#include "clogbox/paired.h"

using namespace clitest;

namespace {

using Row = std::map<std::string, std::string>;

// The CSV's header and its lines as column -> text.
std::pair<std::string, std::vector<Row>> read_csv(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string header, line;
  std::getline(in, header);
  const auto names = split_csv_line(header);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const auto fields = split_csv_line(line);
    Row row;
    for (size_t i = 0; i < names.size() && i < fields.size(); ++i) row[names[i]] = fields[i];
    rows.push_back(row);
  }
  return {header, rows};
}

// Two arms that differ in one knob over the sweep "mix"; the first arm alone also runs "sq", so
// it has no partner there.
const char* kStudy = R"({"runs": 4,
  "set": {"grains": 60, "width": 8, "height": 12, "clog-timeout": 0.5},
  "sweeps": [{"name": "mix", "shapes": "disk,square", "apertures": "2.5,3"},
             {"name": "sq", "shapes": "square", "apertures": "3.5"}],
  "arms": [{"name": "default"},
           {"name": "bouncy", "set": {"restitution-threshold": 0}, "sweeps": ["mix"]}]})";

// Runs the study once for the suite (tests read it only).
class CliStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("study-paired");
    std::ofstream(*dir_ / "study.json") << kStudy;
    const Output o = run({"study", *dir_ / "study.json", "--out", *dir_ / "s", "--N", "5,15",
                          "--no-figure", "--threads", "2", "--quiet"});
    ASSERT_EQ(o.code, 0) << o.err;
    stdout_ = new std::string(o.out);
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete stdout_;
  }
  static std::string at(const std::string& leaf) { return *dir_ / ("s/" + leaf); }
  static TempDir* dir_;
  static std::string* stdout_;
};
TempDir* CliStudy::dir_ = nullptr;
std::string* CliStudy::stdout_ = nullptr;

// One avalanche of a journal: its point and (run, avalanche), with what the test needs of it.
using AvalancheKey = std::tuple<std::string, std::string, std::string, std::string>;
struct Avalanche {
  std::string outcome;
  int s = 0;
};

// The avalanches the statistics count (refill: every settled one), by key.
std::map<AvalancheKey, Avalanche> counted_avalanches(const std::string& journal) {
  std::map<AvalancheKey, Avalanche> out;
  for (const Row& r : read_csv(journal).second) {
    if (r.at("outcome") == "unsettled") continue;
    out[{r.at("shape"), r.at("aperture"), r.at("run"), r.at("avalanche")}] = {r.at("outcome"),
                                                                              std::stoi(r.at("s"))};
  }
  return out;
}

}  // namespace

TEST_F(CliStudy, PairedCsvHasOneLinePerArmPointAndN) {
  const auto [header, rows] = read_csv(at("study_paired.csv"));
  EXPECT_EQ(header,
            "arm,reference,sweep,shape,aperture,N,pairs,only_arm,only_reference,both,shift,"
            "shift_low,shift_high,mcnemar_p");
  // bouncy against default over "mix" (4 points) at N = 5 and 15; nothing for "sq", which only
  // the first arm runs.
  ASSERT_EQ(rows.size(), 4u * 2u) << slurp(at("study_paired.csv"));
  std::set<std::tuple<std::string, std::string, std::string>> seen;
  for (const Row& r : rows) {
    EXPECT_EQ(r.at("arm"), "bouncy");
    EXPECT_EQ(r.at("reference"), "default");
    EXPECT_EQ(r.at("sweep"), "mix");
    EXPECT_TRUE(seen.insert({r.at("shape"), r.at("aperture"), r.at("N")}).second)
        << r.at("shape") << " " << r.at("aperture") << " " << r.at("N") << " twice";
  }
  for (const std::string shape : {"disk", "square"})
    for (const std::string d : {"2.5", "3"})
      for (const std::string n : {"5", "15"})
        EXPECT_TRUE(seen.count({shape, d, n})) << shape << " " << d << " N = " << n;
}

TEST_F(CliStudy, PairedCountsAgreeWithTheTwoJournals) {
  const auto arm = counted_avalanches(at("bouncy/mix/runs.csv"));
  const auto reference = counted_avalanches(at("default/mix/runs.csv"));
  int64_t discordant = 0;
  for (const Row& r : read_csv(at("study_paired.csv")).second) {
    const int n = std::stoi(r.at("N"));
    int64_t pairs = 0, only_arm = 0, only_reference = 0, both = 0;
    for (const auto& [key, a] : arm) {
      if (std::get<0>(key) != r.at("shape") || std::get<1>(key) != r.at("aperture")) continue;
      const auto b = reference.find(key);
      if (b == reference.end()) continue;
      ++pairs;
      const bool jam_a = a.outcome == "clogged" && a.s < n;
      const bool jam_b = b->second.outcome == "clogged" && b->second.s < n;
      only_arm += jam_a && !jam_b;
      only_reference += jam_b && !jam_a;
      both += jam_a && jam_b;
    }
    const std::string where = r.at("shape") + " D = " + r.at("aperture") + " N = " + r.at("N");
    EXPECT_EQ(std::stoll(r.at("pairs")), pairs) << where;
    EXPECT_GT(pairs, 0) << where;
    EXPECT_EQ(std::stoll(r.at("only_arm")), only_arm) << where;
    EXPECT_EQ(std::stoll(r.at("only_reference")), only_reference) << where;
    EXPECT_EQ(std::stoll(r.at("both")), both) << where;
    EXPECT_EQ(r.at("shift"), clogbox::format_double(double(only_arm - only_reference) / pairs))
        << where;
    const clogbox::PairedInterval interval = clogbox::paired_score_interval(
        both, only_arm, only_reference, pairs - both - only_arm - only_reference);
    EXPECT_EQ(r.at("shift_low"), clogbox::format_double(interval.low)) << where;
    EXPECT_EQ(r.at("shift_high"), clogbox::format_double(interval.high)) << where;
    EXPECT_EQ(r.at("mcnemar_p"),
              clogbox::format_double(clogbox::mcnemar_exact_p(only_arm, only_reference)))
        << where;
    discordant += only_arm + only_reference;
  }
  // The knob changes some avalanches of these fills, so the counts above were not all zeros.
  EXPECT_GT(discordant, 0);
}

TEST_F(CliStudy, PrintsOnePairedTablePerSharedSweepAndReportRepeatsIt) {
  const std::string& out = *stdout_;
  EXPECT_NE(out.find("\nsweep mix:\npaired: J_N(bouncy) - J_N(default) over the runs both arms "
                     "share (the same fills)\n"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("sweep sq:"), std::string::npos) << out;
  EXPECT_NE(out.find("study: wrote " + at("study_paired.csv") + "\n"), std::string::npos) << out;
  // --report reads the same journals: the same table, paired section and files.
  const std::string before = slurp(at("study_paired.csv"));
  const Output o = run({"study", *dir_ / "study.json", "--out", *dir_ / "s", "--N", "5,15",
                        "--report", "--no-figure"});
  ASSERT_EQ(o.code, 0) << o.err;
  ASSERT_LE(o.out.size(), out.size());
  EXPECT_EQ(out.substr(out.size() - o.out.size()), o.out);
  EXPECT_EQ(slurp(at("study_paired.csv")), before);
}

TEST_F(CliStudy, ASweepWhoseArmJournalIsStillEmptySaysSoInsteadOfAnEmptyTable) {
  // A copy of the study in which the arm's batch over "mix" has just started: its journal holds
  // the header only.
  TempDir copy("study-empty-arm");
  std::filesystem::copy(*dir_ / "s", copy / "s", std::filesystem::copy_options::recursive);
  const std::string journal = copy / "s/bouncy/mix/runs.csv";
  const std::string text = slurp(journal);
  std::ofstream(journal, std::ios::trunc) << text.substr(0, text.find('\n') + 1);
  const Output o = run({"study", *dir_ / "study.json", "--out", copy / "s", "--N", "5,15",
                        "--report", "--no-figure"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("\nsweep mix: no paired runs of bouncy and default yet\n"),
            std::string::npos)
      << o.out;
  EXPECT_EQ(o.out.find("paired: J_N(bouncy)"), std::string::npos) << o.out;
}

TEST_F(CliStudy, ArmsAndSweepsRunOnlyTheNamedOnesAndRefuseAnUnknownName) {
  TempDir dir("study-sweeps");
  const Output o = run({"study", *dir_ / "study.json", "--out", dir / "s", "--sweeps", "sq", "--N",
                        "5,15", "--no-figure", "--threads", "2", "--quiet"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(exists(dir / "s/default/sq/runs.csv"));
  EXPECT_FALSE(exists(dir / "s/default/mix"));
  EXPECT_FALSE(exists(dir / "s/bouncy"));
  // The same runs as the whole study's: the sweep's seeds do not depend on the others.
  EXPECT_EQ(comparable_runs(dir / "s/default/sq/runs.csv"),
            comparable_runs(at("default/sq/runs.csv")));

  struct BadName {
    std::string flag, list, says;
  };
  for (const BadName& b :
       {BadName{"--sweeps", "sq,mux", "--sweeps: no sweep 'mux' in the study; allowed: mix, sq"},
        BadName{"--arms", "bouncy,springy",
                "--arms: no arm 'springy' in the study; allowed: default, bouncy"}}) {
    const Output bad = run({"study", *dir_ / "study.json", "--out", dir / "t", b.flag, b.list,
                            "--no-figure", "--quiet"});
    EXPECT_EQ(bad.code, 2) << bad.err;
    EXPECT_NE(bad.err.find(b.says), std::string::npos) << bad.err;
    EXPECT_FALSE(exists(dir / "t"));
  }
}

TEST(CliStudyOneArm, WritesNoPairedFileAndPrintsNoPairedTable) {
  TempDir dir("study-one-arm");
  std::ofstream(dir / "study.json") << R"({"runs": 2,
    "set": {"grains": 60, "width": 8, "height": 12, "clog-timeout": 0.5},
    "sweeps": [{"name": "sq", "shapes": "square", "apertures": "3"}],
    "arms": [{"name": "default"}]})";
  const Output o = run({"study", dir / "study.json", "--out", dir / "s", "--no-figure", "--threads",
                        "1", "--quiet"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(exists(dir / "s/study.csv"));
  EXPECT_FALSE(exists(dir / "s/study_paired.csv"));
  EXPECT_EQ(o.out.find("paired"), std::string::npos) << o.out;
}

TEST_F(CliStudy, AStudyWhoseOtherArmsHaveNotRunYetWritesNoPairedFile) {
  TempDir dir("study-first-arm");
  const Output o =
      run({"study", *dir_ / "study.json", "--out", dir / "s", "--arms", "default", "--sweeps", "sq",
           "--N", "5,15", "--no-figure", "--threads", "2", "--quiet"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(exists(dir / "s/study.csv"));
  EXPECT_FALSE(exists(dir / "s/study_paired.csv"));
  EXPECT_EQ(o.out.find("paired"), std::string::npos) << o.out;
}

TEST_F(CliStudy, ShapesCsvComparesTheShapesOfEachSweepByTheirOwnJN) {
  // Disks against squares within "mix" (both arms, both apertures, both N); "sq" has one shape.
  const auto [header, rows] = read_csv(at("study_shapes.csv"));
  EXPECT_EQ(header,
            "arm,sweep,aperture,N,first_shape,first_runs,first_J,second_shape,second_runs,"
            "second_J,difference,low,high");
  ASSERT_EQ(rows.size(), 2u * 2u * 2u) << slurp(at("study_shapes.csv"));
  // The study table's own J_N, by arm, shape, D and N.
  std::map<std::tuple<std::string, std::string, std::string, std::string>, double> j;
  for (const Row& r : read_csv(at("study.csv")).second)
    for (const std::string n : {"5", "15"})
      j[{r.at("arm"), r.at("shape"), r.at("aperture"), n}] = std::stod(r.at("J_" + n));
  for (const Row& r : rows) {
    EXPECT_EQ(r.at("sweep"), "mix");
    EXPECT_EQ(r.at("first_shape"), "disk");
    EXPECT_EQ(r.at("second_shape"), "square");
    const double a = j.at({r.at("arm"), "disk", r.at("aperture"), r.at("N")});
    const double b = j.at({r.at("arm"), "square", r.at("aperture"), r.at("N")});
    EXPECT_DOUBLE_EQ(std::stod(r.at("first_J")), a);
    EXPECT_DOUBLE_EQ(std::stod(r.at("second_J")), b);
    EXPECT_NEAR(std::stod(r.at("difference")), a - b, 1e-12);
    EXPECT_LE(std::stod(r.at("low")), a - b);
    EXPECT_GE(std::stod(r.at("high")), a - b);
  }
  EXPECT_NE(stdout_->find("shapes against each other"), std::string::npos) << *stdout_;
}
