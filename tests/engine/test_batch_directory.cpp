// The batch directory library (clogbox/batch_directory.h) without the command line: a request
// makes the directory's files, a stopped batch resumed ends with the journal of an uninterrupted
// one, bad requests and foreign journals are refused with nothing written, and a merge of shards
// summarises as the unsharded batch does.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>

#include "clogbox/batch_directory.h"
#include "clogbox/config_io.h"
#include "test_helpers.h"

using namespace clogbox;
namespace fs = std::filesystem;

namespace {

// Two shapes x two apertures x 3 runs of a 60-grain silo: 12 runs, a few seconds.
BatchRequest tiny_request(const std::string& out) {
  BatchRequest r;
  r.out = out;
  r.base = tiny_silo(0.5, 11);
  r.sweep.shapes = {Shape::kDisk, Shape::kSquare};
  r.sweep.apertures = {3, 4};
  r.sweep.runs = 3;
  r.threads = 2;
  r.quiet = true;
  return r;
}

BatchOutcome run(BatchRequest request, const std::function<bool()>& stop = {}) {
  OpenedBatch batch = open_batch(std::move(request));
  return run_batch_directory(batch, stop);
}

// The journal's lines by key, without the timing columns: what must not depend on threads,
// shards or interruptions.
std::map<RunKey, std::string> journal_lines(const std::string& dir) {
  std::map<RunKey, std::string> out;
  for (const JournalRecord& r : read_journal(BatchPaths(dir).journal).records) {
    EXPECT_TRUE(out.emplace(r.key(), format_journal_record(without_timing(r))).second);
  }
  return out;
}

// Every file of a directory and its bytes.
std::map<std::string, std::string> contents_of(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::directory_iterator(dir))
    out[entry.path().filename().string()] = slurp(entry.path().string());
  return out;
}

// Counts the runs the batch has journaled, so a test can stop it part-way.
struct RunCounter : BatchHooks {
  void on_run(const FinishedRun&) override { ++runs; }
  std::atomic<int> runs{0};
};

}  // namespace

TEST(BatchDirectory, ARequestMakesTheManifestJournalAndSummaries) {
  ScratchDir dir("batchdir", "make");
  const BatchRequest request = tiny_request(dir / "b");
  const BatchOutcome done = run(request);
  EXPECT_FALSE(done.stopped);
  EXPECT_TRUE(done.complete);
  EXPECT_EQ(done.journal_lines, 12u);
  EXPECT_EQ(done.expected_runs, 12);
  ASSERT_EQ(done.groups.size(), 4u);
  for (const auto& g : done.groups) EXPECT_EQ(g.runs_target, 3);
  const BatchPaths paths(dir / "b");
  const auto manifest = read_manifest(paths.manifest);
  ASSERT_TRUE(manifest);
  EXPECT_TRUE(
      manifest_differences(*manifest, {"", request.base, request.sweep, {}, {}, {}}).empty());
  EXPECT_EQ(journal_lines(dir / "b").size(), 12u);
  EXPECT_EQ(slurp(paths.summary), summary_csv(done.groups, request.ns, request.base.protocol));
  EXPECT_TRUE(fs::exists(paths.distribution));
  EXPECT_TRUE(fs::exists(paths.metadata));
  EXPECT_FALSE(fs::exists(dir / "b/clogbox.lock"));  // released with the batch
}

TEST(BatchDirectory, AStoppedBatchResumedEndsAsAnUninterruptedOne) {
  ScratchDir dir("batchdir", "resume");
  run(tiny_request(dir / "whole"));
  BatchRequest first = tiny_request(dir / "cut");
  first.threads = 1;
  auto counter = std::make_shared<RunCounter>();
  first.hooks = {counter};
  const BatchOutcome stopped = run(first, [&] { return counter->runs >= 5; });
  EXPECT_TRUE(stopped.stopped);
  EXPECT_FALSE(stopped.complete);
  EXPECT_LT(stopped.journal_lines, 12u);
  EXPECT_GE(stopped.journal_lines, 5u);
  BatchRequest again = tiny_request(dir / "cut");
  again.resume = true;
  const BatchOutcome done = run(again);
  EXPECT_TRUE(done.complete);
  EXPECT_EQ(journal_lines(dir / "cut"), journal_lines(dir / "whole"));
  EXPECT_EQ(slurp(dir / "cut/summary.csv"), slurp(dir / "whole/summary.csv"));
  EXPECT_EQ(slurp(dir / "cut/distribution.csv"), slurp(dir / "whole/distribution.csv"));
}

// Under a precision rule the batch runs in two stages (the pilots fix each point's size, then
// the rest): stopped in the pilots and resumed, it runs the same runs.
TEST(BatchDirectory, APrecisionBatchStoppedInItsPilotsResumesToTheSameRuns) {
  ScratchDir dir("batchdir", "precision");
  auto precise = [&](const std::string& leaf) {
    BatchRequest r = tiny_request(dir / leaf);
    r.sweep.runs = 6;
    r.precision = {0.3, 2, 6, {15, 50}};
    r.threads = 1;
    return r;
  };
  const BatchOutcome whole = run(precise("whole"));
  EXPECT_TRUE(whole.complete);
  int64_t beyond_pilots = 0;  // stage 2 ran: some point needs more runs than its pilot
  for (const auto& g : whole.groups) {
    EXPECT_GE(g.runs_target, 2);
    beyond_pilots += g.runs_target - 2;
  }
  std::string sizes;
  for (const auto& g : whole.groups) sizes += " " + std::to_string(g.runs_target);
  EXPECT_GT(beyond_pilots, 0) << sizes;
  BatchRequest first = precise("cut");
  auto counter = std::make_shared<RunCounter>();
  first.hooks = {counter};
  EXPECT_TRUE(run(first, [&] { return counter->runs >= 3; }).stopped);
  EXPECT_LT(journal_lines(dir / "cut").size(), 8u);  // within the 4 points' pilots of 2
  BatchRequest again = precise("cut");
  again.resume = true;
  EXPECT_TRUE(run(again).complete);
  EXPECT_EQ(journal_lines(dir / "cut"), journal_lines(dir / "whole"));
  EXPECT_EQ(slurp(dir / "cut/summary.csv"), slurp(dir / "whole/summary.csv"));
}

// A hook refusing the batch (a front end's bad flag) stops it before anything is written.
TEST(BatchDirectory, AHookThatRefusesLeavesNoDirectory) {
  struct Refuse : BatchHooks {
    void check(const BatchStartInfo& info) override {
      EXPECT_FALSE(info.resumed);
      throw BatchError("--snapshots: refused");
    }
  };
  ScratchDir dir("batchdir", "hook");
  BatchRequest request = tiny_request(dir / "b");
  request.hooks = {std::make_shared<Refuse>()};
  EXPECT_THROW(open_batch(request), BatchError);
  EXPECT_FALSE(fs::exists(dir / "b"));
}

TEST(BatchDirectory, BadRequestsAreRefusedWithNothingWritten) {
  ScratchDir dir("batchdir", "bad");
  BatchRequest request = tiny_request(dir / "b");
  request.base.grains = -4;
  EXPECT_THROW(open_batch(request), BatchError);
  request = tiny_request(dir / "b");
  request.ns = {15, 0};
  try {
    open_batch(request);
    FAIL() << "N = 0 accepted";
  } catch (const BatchError& e) {
    EXPECT_STREQ(e.what(), "--N: 0; allowed: integers >= 1");
  }
  request = tiny_request(dir / "b");
  request.targets = dir / "elsewhere";  // targets without a precision rule
  EXPECT_THROW(open_batch(request), BatchError);
  EXPECT_FALSE(fs::exists(dir / "b"));
}

TEST(BatchDirectory, AnotherConfigurationIsRefusedAndNothingIsWritten) {
  ScratchDir dir("batchdir", "other");
  run(tiny_request(dir / "b"));
  const auto before = contents_of(dir / "b");
  BatchRequest other = tiny_request(dir / "b");
  other.resume = true;
  other.base.grains = 61;
  try {
    open_batch(other);
    FAIL() << "another configuration resumed";
  } catch (const BatchError& e) {
    EXPECT_NE(std::string(e.what()).find("was started with another configuration"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("grains: 60 vs 61"), std::string::npos) << e.what();
  }
  // Without resume an existing batch is refused as well.
  EXPECT_THROW(open_batch(tiny_request(dir / "b")), BatchError);
  EXPECT_EQ(contents_of(dir / "b"), before);
}

TEST(BatchDirectory, FewerRunsAreAnotherBatchAndAJournalWithoutItsManifestIsRefused) {
  ScratchDir dir("batchdir", "runs");
  run(tiny_request(dir / "b"));
  const BatchRequest started = tiny_request(dir / "b");
  BatchRequest fewer = started;
  fewer.resume = true;
  fewer.sweep.runs = started.sweep.runs - 1;  // more would extend it; fewer is not this batch
  try {
    open_batch(fewer);
    FAIL() << "fewer runs resumed";
  } catch (const BatchError& e) {
    EXPECT_NE(std::string(e.what()).find("runs: " + std::to_string(started.sweep.runs) + " vs " +
                                         std::to_string(fewer.sweep.runs)),
              std::string::npos)
        << e.what();
  }
  fs::remove(dir / "b/batch.json");
  const auto before = contents_of(dir / "b");
  BatchRequest resume = started;
  resume.resume = true;
  try {
    open_batch(resume);
    FAIL() << "a journal without its batch.json resumed";
  } catch (const BatchError& e) {
    const std::string b = dir / "b";
    EXPECT_EQ(std::string(e.what()), "--resume: " + b + "/runs.csv has no " + b +
                                         "/batch.json beside it; cannot check it belongs to "
                                         "this configuration");
  }
  EXPECT_EQ(contents_of(dir / "b"), before);
}

TEST(BatchDirectory, AForeignJournalLineIsRefused) {
  ScratchDir dir("batchdir", "foreign");
  BatchRequest mine = tiny_request(dir / "mine");
  mine.shard = {0, 2};
  run(mine);
  BatchRequest theirs = tiny_request(dir / "theirs");
  theirs.shard = {1, 2};
  run(theirs);
  // A line of shard 1 appended to shard 0's journal.
  const std::string theirs_text = slurp(dir / "theirs/runs.csv");
  const std::string line = theirs_text.substr(theirs_text.find('\n') + 1);
  std::ofstream(dir / "mine/runs.csv", std::ios::app) << line.substr(0, line.find('\n') + 1);
  const auto before = contents_of(dir / "mine");
  mine.resume = true;
  try {
    open_batch(mine);
    FAIL() << "a foreign line accepted";
  } catch (const BatchError& e) {
    EXPECT_NE(std::string(e.what()).find("which is not in this batch's sweep and shard"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(contents_of(dir / "mine"), before);
}

TEST(BatchDirectory, AMergeOfTheShardsSummarisesAsTheUnshardedBatch) {
  ScratchDir dir("batchdir", "merge");
  run(tiny_request(dir / "whole"));
  MergeRequest merge;
  merge.notes = nullptr;
  for (int i = 0; i < 2; ++i) {
    BatchRequest shard = tiny_request(dir / ("shard" + std::to_string(i)));
    shard.shard = {i, 2};
    shard.threads = 1;
    const BatchOutcome part = run(shard);
    EXPECT_TRUE(part.complete);
    EXPECT_EQ(part.expected_runs, 6);
    merge.inputs.push_back(shard.out);
  }
  merge.out = dir / "merged";
  const MergeOutcome merged = merge_batches(merge);
  EXPECT_FALSE(merged.precision);
  EXPECT_EQ(merged.groups.size(), 4u);
  EXPECT_EQ(slurp(dir / "merged/summary.csv"), slurp(dir / "whole/summary.csv"));
  EXPECT_EQ(slurp(dir / "merged/distribution.csv"), slurp(dir / "whole/distribution.csv"));
  EXPECT_EQ(journal_lines(dir / "merged"), journal_lines(dir / "whole"));
  // The merged directory is the whole sweep's batch: resuming it has nothing left to run.
  BatchRequest resume = tiny_request(dir / "merged");
  resume.resume = true;
  OpenedBatch opened = open_batch(resume);
  EXPECT_EQ(opened.done.size(), 12u);
  // A merge into a directory that already holds a journal is refused.
  EXPECT_THROW(merge_batches(merge), BatchError);
}
