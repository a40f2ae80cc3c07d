// `run --dump` and `batch --dump` from the command line: the avalanche and the journal are the
// same with a dump as without, the files land where docs/cli.md says, and nonsense flags are
// refused with one line and nothing written. (tests/cli/test_vtk_dump.py reads the files back
// with VTK.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_helpers.h"

using namespace clitest;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> run_args(const std::vector<std::string>& extra) {
  return concat(
      concat({"run", "--shape", "square", "--aperture", "2.5", "--seed", "2", "--compact"},
             tiny_silo()),
      extra);
}

// The JSON of a run without its wall-clock timings: what two runs of one avalanche share.
nlohmann::json without_timings(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("timings");
  return j;
}

int count_frames(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    n += e.path().extension() == ".vtp" && e.path().filename() != "walls.vtp";
  return n;
}

}  // namespace

TEST(CliDump, RunWithDumpIsTheSameAvalancheAndWritesTheSeries) {
  TempDir tmp("cli-dump-run");
  const Output plain = run(run_args({}));
  ASSERT_EQ(plain.code, 0) << plain.err;
  const Output dumped = run(run_args({"--dump", tmp / "d", "--dump-every", "100"}));
  ASSERT_EQ(dumped.code, 0) << dumped.err;
  EXPECT_EQ(without_timings(dumped.out), without_timings(plain.out));
  EXPECT_TRUE(exists(tmp / "d/walls.vtp"));
  EXPECT_TRUE(exists(tmp / "d/states.pvd"));
  EXPECT_TRUE(exists(tmp / "d/step_00000000.vtp"));
  EXPECT_TRUE(exists(tmp / "d/step_00000100.vtp"));
  const int frames = count_frames(tmp / "d");
  EXPECT_NE(dumped.err.find(std::to_string(frames) + " frames in"), std::string::npos)
      << dumped.err;
  for (const auto& e : fs::directory_iterator(tmp.path + "/d"))  // nothing left half-written
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(CliDump, BatchWithDumpWritesTheSameJournalAndOneDirectoryPerRun) {
  TempDir tmp("cli-dump-batch");
  const std::vector<std::string> batch =
      concat({"batch", "--shapes", "disk,square", "--apertures", "2.5,3", "--runs", "1", "--quiet"},
             tiny_silo());
  ASSERT_EQ(run(concat(batch, {"--out", tmp / "plain"})).code, 0);
  const Output o =
      run(concat(batch, {"--out", tmp / "dumped", "--dump", tmp / "vtk", "--dump-at", "clog"}));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(comparable_runs(tmp / "dumped/runs.csv"), comparable_runs(tmp / "plain/runs.csv"));
  for (const char* name :
       {"disk_D2.5_run0", "disk_D3_run0", "square_D2.5_run0", "square_D3_run0"}) {
    EXPECT_TRUE(exists(tmp / "vtk/" + name + "/states.pvd")) << name;
    EXPECT_TRUE(exists(tmp / "vtk/" + name + "/walls.vtp")) << name;
  }
}

TEST(CliDump, NonsenseIsRefusedWithOneLineAndNothingWritten) {
  TempDir tmp("cli-dump-errors");
  { std::ofstream(tmp / "file") << "x"; }
  fs::create_directories(tmp / "full");
  { std::ofstream(tmp / "full/old.vtp") << "x"; }
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::string fresh = tmp / "fresh";
  const std::vector<Case> cases = {
      {{"--dump", fresh, "--dump-every", "0"}, "--dump-every"},
      {{"--dump", fresh, "--dump-every", "ten"}, "'ten'"},
      {{"--dump", fresh, "--dump-at", "opening"},
       "unknown event 'opening'; allowed: open, clog, end"},
      {{"--dump", fresh, "--dump-at", "open,"}, "an empty event"},
      {{"--dump-every", "10"}, "--dump-every: only with --dump DIR"},
      {{"--dump-at", "clog"}, "--dump-at: only with --dump DIR"},
      {{"--dump", tmp / "file"}, "exists and is not a directory"},
      {{"--dump", tmp / "full"}, "is not empty"},
  };
  for (const auto& c : cases) {
    for (const std::string command : {"run", "batch"}) {
      std::vector<std::string> args =
          command == "run" ? run_args(c.args)
                           : concat(concat({"batch", "--out", tmp / "b"}, tiny_silo()), c.args);
      const Output o = run(args);
      EXPECT_EQ(o.code, 2) << command << " " << c.says << "\n" << o.err;
      EXPECT_NE(o.err.find(c.says), std::string::npos) << command << "\nstderr: " << o.err;
      EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
      EXPECT_FALSE(exists(fresh)) << command << " " << c.says;
      EXPECT_FALSE(exists(tmp / "b")) << command << " " << c.says;
    }
  }
  EXPECT_EQ(slurp(tmp / "full/old.vtp"), "x");
}
