// A batch directory's runs replayed from its batch.json and their seeds: each ends exactly as its
// journal line says; a missing run, a foreign directory or a changed state is said clearly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "clogbox/file_io.h"
#include "clogbox/replay.h"
#include "replay_batch.h"

using namespace clogbox;

namespace {

std::string temp_dir(const std::string& name) { return temp_path("replay", name); }

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ReplayError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Replay, EveryJournalLineReplaysExactly) {
  const std::string dir = temp_dir("exact");
  write_replay_batch(dir, {{Shape::kDisk, Shape::kSquare}, {2.5}, 2},
                     small_silo(Shape::kDisk, 2.5));
  const ReplayDirectory d = open_replay_directory(dir);
  ASSERT_EQ(d.records.size(), 4u);
  for (const JournalRecord& r : d.records) {
    const ReplayTarget t = find_replay_target(d, r.shape, r.aperture, r.run, r.avalanche);
    EXPECT_EQ(t.seed, r.seed);
    int steps = 0;
    const Replayed replayed = replay_avalanche(t.config, t.seed, t.avalanche,
                                               [&](const Simulation&, double) { ++steps; });
    EXPECT_EQ(replayed.result.s, r.s);
    EXPECT_EQ(replayed.result.state_hash, r.state_hash);
    EXPECT_GT(steps, 1);  // the avalanche was watched step by step
    const ReplayVerdict v = compare_replay(t, replayed.result);
    EXPECT_TRUE(v.exact) << v.line;
    const std::string opening =
        "replayed exactly: " + shape_name(r.shape) + " at D = 2.5 run " + std::to_string(r.run);
    EXPECT_EQ(v.line.rfind(opening, 0), 0u) << v.line;
    // A different end state is reported with the reason it can happen.
    RunResult other = replayed.result;
    other.state_hash ^= 1;
    const ReplayVerdict differs = compare_replay(t, other);
    EXPECT_FALSE(differs.exact);
    EXPECT_NE(differs.line.find("another build or machine"), std::string::npos) << differs.line;
  }
  std::filesystem::remove_all(dir);
}

TEST(Replay, UnclogAvalanchesReplayThroughTheirFill) {
  const std::string dir = temp_dir("unclog");
  Config base = small_silo(Shape::kDisk, 2.0);
  base.protocol = Protocol::kUnclog;
  base.avalanches = 3;
  write_replay_batch(dir, {{Shape::kDisk}, {2.0}, 1}, base);
  const ReplayDirectory d = open_replay_directory(dir);
  ASSERT_GE(d.records.size(), 2u);
  const JournalRecord& later = d.records.back();
  ASSERT_GT(later.avalanche, 0);
  const ReplayTarget t =
      find_replay_target(d, later.shape, later.aperture, later.run, later.avalanche);
  const Replayed replayed = replay_avalanche(t.config, t.seed, t.avalanche);
  EXPECT_EQ(replayed.result.s, later.s);
  EXPECT_EQ(replayed.result.state_hash, later.state_hash);
  std::filesystem::remove_all(dir);
}

TEST(Replay, RefusesMissingRunsAndForeignDirectories) {
  const std::string dir = temp_dir("refuse");
  write_replay_batch(dir, {{Shape::kDisk}, {2.5}, 1}, small_silo(Shape::kDisk, 2.5));
  const ReplayDirectory d = open_replay_directory(dir);
  EXPECT_EQ(error_of([&] { find_replay_target(d, Shape::kDisk, 2.5, 7, 0); }),
            "run 7: no journal line for disk at D = 2.5 in " + dir +
                "/runs.csv (its runs there go up to 0)");
  EXPECT_EQ(error_of([&] { find_replay_target(d, Shape::kSquare, 2.5, 0, 0); }),
            "run 0: no journal line for square at D = 2.5 in " + dir +
                "/runs.csv (none at all for square at D = 2.5)");
  const std::string empty = temp_dir("empty");
  std::filesystem::create_directories(empty);
  EXPECT_EQ(error_of([&] { open_replay_directory(empty); }),
            empty + ": no journal " + empty + "/runs.csv (not a batch or reproduce directory)");
  std::filesystem::copy_file(dir + "/runs.csv", empty + "/runs.csv");
  EXPECT_EQ(error_of([&] { open_replay_directory(empty); }),
            empty + ": no " + empty + "/batch.json, so no configuration to rebuild the runs from");
  // A journal from another configuration than the manifest's is refused, not replayed wrongly.
  BatchManifest other;
  other.config = small_silo(Shape::kDisk, 2.5);
  other.config.grains = 120;
  other.sweep = {{Shape::kDisk}, {2.5}, 1};
  write_file_atomically(empty + "/batch.json", manifest_to_json(other));
  EXPECT_NE(error_of([&] { open_replay_directory(empty); }), "");
  EXPECT_EQ(error_of([&] { open_replay_directory(empty + "/nowhere"); }),
            empty + "/nowhere: not a directory");
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(empty);
}
