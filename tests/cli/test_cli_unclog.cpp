// Batches of the unclog protocol: a run is a sequence of avalanches of one fill, one journal line
// each; a sequence cut short is run again on --resume without repeating the lines already there.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_helpers.h"

using namespace clitest;

namespace {

std::vector<std::string> unclog_batch(const std::string& out, std::vector<std::string> extra = {}) {
  return concat(
      concat({"batch", "--out", out, "--protocol", "unclog", "--avalanches", "3", "--shapes",
              "disk", "--apertures", "1.8", "--runs", "3", "--seed", "2", "--quiet"},
             tiny_silo()),
      extra);
}

std::vector<std::vector<std::string>> rows(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
    out.push_back(cols);
  }
  return out;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

}  // namespace

TEST(CliUnclog, SequencesInTheJournalAndFirstAvalanchesDroppedFromTheSummary) {
  TempDir dir("unclog");
  const Output o = run(unclog_batch(dir / "b", {"--threads", "2"}));
  ASSERT_EQ(o.code, 0) << o.err;
  const auto journal = rows(slurp(dir / "b/runs.csv"));
  ASSERT_GT(journal.size(), 4u) << "three runs of up to three avalanches each";
  const auto& h = journal[0];
  const size_t run = column(h, "run"), av = column(h, "avalanche"), end = column(h, "sequence_end"),
               first = column(h, "first_of_fill"), tries = column(h, "perturbation_tries");
  std::map<std::string, std::vector<std::vector<std::string>>> by_run;
  for (size_t i = 1; i < journal.size(); ++i) by_run[journal[i][run]].push_back(journal[i]);
  ASSERT_EQ(by_run.size(), 3u);
  for (auto& [r, lines] : by_run) {
    std::sort(lines.begin(), lines.end(),
              [&](const auto& a, const auto& b) { return std::stoi(a[av]) < std::stoi(b[av]); });
    for (size_t k = 0; k < lines.size(); ++k) {
      EXPECT_EQ(lines[k][av], std::to_string(k)) << "run " << r;
      EXPECT_EQ(lines[k][first], k == 0 ? "1" : "0") << "run " << r;
      EXPECT_EQ(lines[k][end], k + 1 == lines.size() ? "1" : "0") << "run " << r;
      if (k > 0) {
        EXPECT_GE(std::stoi(lines[k][tries]), 1) << "run " << r;
      }
    }
  }
  const auto summary = rows(slurp(dir / "b/summary.csv"));
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[1][column(summary[0], "protocol")], "unclog");
  EXPECT_EQ(summary[1][column(summary[0], "dropped_first_of_fill")], "3");
  EXPECT_EQ(std::stoi(summary[1][column(summary[0], "runs")]), int(journal.size()) - 1 - 3);
  // `stats` on it: the three runs (fills) are all there, however many lines their sequences took.
  const Output st = clitest::run({"stats", dir / "b"});
  ASSERT_EQ(st.code, 0) << st.err;
  EXPECT_EQ(st.err.find("runs are in the journals"), std::string::npos) << st.err;
  EXPECT_NE(slurp(dir / "b/metadata.json").find("\"complete\": true"), std::string::npos)
      << slurp(dir / "b/metadata.json");
}

TEST(CliUnclog, ResumeFinishesACutSequenceWithoutRepeatingLines) {
  TempDir dir("unclog-resume");
  ASSERT_EQ(run(unclog_batch(dir / "ref", {"--threads", "1"})).code, 0);
  const std::string full = slurp(dir / "ref/runs.csv");
  // Keep the header and the first line of the first sequence only, as a kill right after that
  // line was written would.
  std::istringstream in(full);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  namespace fs = std::filesystem;
  fs::create_directories(dir / "cut");
  fs::copy_file(dir / "ref/batch.json", dir / "cut/batch.json");
  std::ofstream(dir / "cut/runs.csv") << header << '\n' << first << '\n';
  const Output o = run(unclog_batch(dir / "cut", {"--threads", "2", "--resume"}));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(comparable_runs(dir / "cut/runs.csv"), comparable_runs(dir / "ref/runs.csv"));
  EXPECT_EQ(slurp(dir / "cut/summary.csv"), slurp(dir / "ref/summary.csv"));
}
