// `snapshot --from DIR` and `movie --from DIR`: a run of a tiny batch rebuilt from the batch's
// batch.json and its seed ends in exactly the state_hash of its journal line; a run the journal
// does not hold, a directory with no journal, or a config flag beside --from are refused with one
// line and exit 2.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"

namespace clogbox::render {
namespace {

namespace fs = std::filesystem;

CliResult clogbox(const std::string& args) { return run_clogbox(args); }

// The state_hash column of the journal line (shape, aperture, run).
std::string journal_hash(const std::string& journal, const std::string& shape,
                         const std::string& aperture, int run) {
  std::ifstream in(journal);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const size_t col = std::find(header.begin(), header.end(), "state_hash") - header.begin();
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream c(line); std::getline(c, line, ',');) cells.push_back(line);
    if (cells.size() > col && cells[0] == shape && cells[1] == aperture &&
        cells[2] == std::to_string(run))
      return cells[col];
  }
  return "";
}

class FromCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ =
        new fs::path(fs::temp_directory_path() / ("clogbox_from_test_" + std::to_string(getpid())));
    fs::create_directories(*dir_);
    const CliResult r = clogbox(
        "batch --shapes square,disk --apertures 3 --runs 2 --grains 150 "
        "--width 10 --height 25 --clog-timeout 1 --threads 2 --quiet --out " +
        batch());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static std::string batch() { return (*dir_ / "batch").string(); }
  static std::string path(const std::string& name) { return (*dir_ / name).string(); }
  static fs::path* dir_;
};
fs::path* FromCli::dir_ = nullptr;

TEST_F(FromCli, SnapshotFromABatchRunReproducesItsStateHash) {
  for (int run : {0, 1}) {
    const std::string svg = path("from" + std::to_string(run) + ".svg");
    const CliResult r =
        clogbox("snapshot --from " + batch() + " --shape square --aperture 3 --run " +
                std::to_string(run) + " --out " + svg);
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string hash = journal_hash(batch() + "/runs.csv", "square", "3", run);
    ASSERT_EQ(hash.size(), 16u);
    EXPECT_NE(r.output.find("replayed exactly"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("state_hash " + hash), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(svg));
  }
}

TEST_F(FromCli, MovieFromABatchRunReproducesItsStateHash) {
  const std::string frames = path("disk_frames");
  const CliResult r =
      clogbox("movie --from " + batch() +
              " --shape disk --aperture 3 --run 1 --fps 5 --size 160x120 --quiet --out " + frames);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string hash = journal_hash(batch() + "/runs.csv", "disk", "3", 1);
  EXPECT_NE(r.output.find("replayed exactly"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("state_hash " + hash), std::string::npos) << r.output;
}

TEST_F(FromCli, BadRunMissingJournalAndConfigFlagsAreRefused) {
  const std::string out = path("never.png");
  const std::string empty = path("empty_dir");
  fs::create_directories(empty);
  for (const std::string& args :
       {"--from " + batch() + " --shape square --aperture 3 --run 7",
        "--from " + batch() + " --shape square --aperture 4 --run 0",
        "--from " + batch() + " --shape square --aperture 3 --run 0 --friction 0.3",
        "--from " + batch() + " --shape square --aperture 3",
        "--from " + empty + " --shape square --aperture 3 --run 0"}) {
    const CliResult r = clogbox("snapshot " + args + " --out " + out);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
  const CliResult r =
      clogbox("snapshot --from " + batch() + " --shape square --aperture 3 --run 7 --out " + out);
  EXPECT_NE(r.output.find("--run 7"), std::string::npos) << r.output;
  const CliResult m = clogbox("movie --from " + empty +
                              " --shape square --aperture 3 --run 0 --out " + path("m.mp4"));
  EXPECT_EQ(m.code, 2) << m.output;
  EXPECT_NE(m.output.find("no journal"), std::string::npos) << m.output;
}

}  // namespace
}  // namespace clogbox::render
