// --replay: a small batch's runs, each replayed through the viewer's state logic (Session, no
// window), end exactly as their journal lines say; the table sorts, filters and walks its rows;
// a foreign directory or a run the journal lacks is refused at the command line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "clogbox/file_io.h"
#include "options.h"
#include "replay_batch.h"
#include "replay_table.h"
#include "session.h"
#include "status.h"

using namespace clogbox;
using namespace clogbox::viewer;

namespace {

// One directory per process: ctest runs these tests in parallel, each in its own process. It is
// removed when the process exits, so repeated runs leave nothing in the temporary directory.
const std::string& replay_dir_path() {
  static const std::string d = (std::filesystem::temp_directory_path() /
                                ("clogbox-viewer-replay-" + std::to_string(::getpid())))
                                   .string();
  return d;
}

void remove_replay_dir() {
  std::error_code ignored;
  std::filesystem::remove_all(replay_dir_path(), ignored);
}

std::string batch_dir() {
  static const std::string dir = [] {
    const std::string& d = replay_dir_path();
    std::atexit(remove_replay_dir);
    write_replay_batch(d, {{Shape::kDisk, Shape::kSquare}, {2.5}, 2},
                       small_silo(Shape::kDisk, 2.5));
    return d;
  }();
  return dir;
}

ParseResult parse(std::vector<const char*> args, ViewerOptions& o) {
  args.insert(args.begin(), "clogbox-viewer");
  return parse_options(static_cast<int>(args.size()), args.data(), o);
}

}  // namespace

TEST(ViewerReplay, EveryRunReproducesItsJournalLine) {
  const ReplayDirectory d = open_replay_directory(batch_dir());
  ASSERT_EQ(d.records.size(), 4u);
  for (const JournalRecord& r : d.records) {
    const ReplayTarget t = replay_target(d, r);
    Session s(t.config);
    ASSERT_EQ(s.start_replay(t), "");
    EXPECT_EQ(make_status(s).replay_exact, -1);  // running: no verdict yet
    while (s.runnable()) s.advance(500);
    ASSERT_NE(s.finished(), nullptr);
    EXPECT_EQ(s.finished()->s, r.s);
    EXPECT_EQ(s.finished()->state_hash, r.state_hash);
    const Status status = make_status(s);
    EXPECT_EQ(status.replay_exact, 1) << status.replay_text;
    EXPECT_EQ(status.replay_text.rfind("replayed exactly: ", 0), 0u) << status.replay_text;
    EXPECT_EQ(s.log().total_runs(), 1);  // the statistics panel counts it
  }
}

TEST(ViewerReplay, TableSortsFiltersAndWalks) {
  auto d = std::make_shared<const ReplayDirectory>(open_replay_directory(batch_dir()));
  ReplayTable table(d);
  ASSERT_EQ(table.rows().size(), 4u);
  table.sort_by(ReplayColumn::kS, false);
  for (size_t i = 1; i < table.rows().size(); ++i)
    EXPECT_GE(d->records[table.rows()[i - 1]].s, d->records[table.rows()[i]].s);
  table.set_filter("SQUARE");
  ASSERT_EQ(table.rows().size(), 2u);
  for (size_t row : table.rows()) EXPECT_EQ(d->records[row].shape, Shape::kSquare);
  const size_t first = table.rows()[0], second = table.rows()[1];
  EXPECT_EQ(table.neighbour(first, +1), second);
  EXPECT_EQ(table.neighbour(second, +1), second);  // stays at the end
  EXPECT_EQ(table.neighbour(second, -1), first);
  EXPECT_EQ(table.neighbour(std::nullopt, +1), first);
  table.set_filter("square run-that-is-not-there");
  EXPECT_TRUE(table.rows().empty());
  EXPECT_EQ(table.neighbour(first, 1), std::nullopt);
}

TEST(ViewerReplay, CommandLineChoosesTheRun) {
  ViewerOptions o;
  const std::string dir = batch_dir();
  auto r = parse({"--replay", dir.c_str(), "--shape", "square", "--aperture", "2.5", "--run", "1",
                  "--exit-after-replay"},
                 o);
  ASSERT_FALSE(r.exit) << r.message;
  ASSERT_TRUE(o.replay);
  const JournalRecord& chosen = o.replay->records[o.replay_record];
  EXPECT_EQ(chosen.shape, Shape::kSquare);
  EXPECT_EQ(chosen.run, 1);
  EXPECT_EQ(o.config.shape, Shape::kSquare);
  EXPECT_EQ(o.config.grains, 150);  // the directory's configuration
  EXPECT_TRUE(o.exit_after_replay);
}

TEST(ViewerReplay, BadDirectoriesAndRunsAreOneLineExitTwo) {
  const std::string dir = batch_dir();
  const std::string empty =
      (std::filesystem::temp_directory_path() / "clogbox-viewer-empty").string();
  std::filesystem::create_directories(empty);
  // Another configuration's directory: its journal does not fit the batch.json beside it.
  const std::string foreign =
      (std::filesystem::temp_directory_path() / "clogbox-viewer-foreign").string();
  std::filesystem::create_directories(foreign);
  std::filesystem::copy_file(dir + "/runs.csv", foreign + "/runs.csv",
                             std::filesystem::copy_options::overwrite_existing);
  BatchManifest other;
  other.config = small_silo(Shape::kDisk, 2.5);
  other.config.grains = 120;
  other.sweep = {{Shape::kDisk}, {2.5}, 1};
  write_file_atomically(foreign + "/batch.json", manifest_to_json(other));
  struct Case {
    std::vector<const char*> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"--replay", empty.c_str()}, "no journal " + empty + "/runs.csv"},
      {{"--replay", dir.c_str(), "--shape", "disk", "--aperture", "2.5", "--run", "9"},
       "run 9: no journal line for disk at D = 2.5"},
      {{"--replay", dir.c_str(), "--grains", "100"}, "--grains: with --replay"},
      {{"--exit-after-replay"}, "need --replay DIR"},
      {{"--replay", foreign.c_str()}, foreign + "/runs.csv"},
  };
  for (const auto& c : cases) {
    ViewerOptions o;
    const auto r = parse(c.args, o);
    EXPECT_TRUE(r.exit);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.message.find(c.says), std::string::npos) << r.message;
    EXPECT_EQ(r.message.find('\n'), std::string::npos) << r.message;
  }
  std::filesystem::remove_all(empty);
  std::filesystem::remove_all(foreign);
}
