// The viewer's live statistics are summary.csv's numbers: a small batch's runs, fed to the viewer's
// log in the order they finished, give the counts, mean s and J_N of the batch's own summary.
#include <gtest/gtest.h>

#include <mutex>

#include "avalanche_log.h"
#include "clogbox/batch.h"
#include "clogbox/journal.h"

using namespace clogbox;
using namespace clogbox::viewer;

namespace {

Config small_unclog() {
  Config c;
  c.grains = 150;
  c.width = 10;
  c.height = 25;
  c.clog_timeout = 1;
  c.protocol = Protocol::kUnclog;
  c.avalanches = 3;
  return c;
}

struct Finished {
  Config config;
  RunKey key;
  RunResult result;
};

}  // namespace

TEST(ViewerStatistics, EqualTheBatchSummaryOfTheSameRuns) {
  const Config base = small_unclog();
  const Sweep sweep{{Shape::kSquare}, {2.2}, 4};
  std::mutex m;
  std::vector<Finished> runs;
  BatchCallbacks cb;
  cb.on_run = [&](const FinishedRun& f) {
    std::lock_guard<std::mutex> lock(m);
    runs.push_back({f.config, f.key, f.result});
  };
  ASSERT_EQ(run_batch(base, plan_work(sweep, {0, 1}), 1, cb), 4);
  std::sort(runs.begin(), runs.end(),
            [](const Finished& a, const Finished& b) { return a.key < b.key; });

  // The batch's side: journal records, statistics as summary.csv gets them.
  std::vector<JournalRecord> records;
  for (const auto& f : runs) records.push_back(make_journal_record(f.key, f.result));
  const auto groups = journal_statistics(records, {5, 15}, Protocol::kUnclog);
  ASSERT_EQ(groups.size(), 1u);
  const Summary& batch = groups[0].summary;
  ASSERT_GT(groups[0].dropped_first_of_fill, 0);  // the unclog drop rule is exercised
  ASSERT_GT(batch.clogs, 0);

  // The viewer's side: the same results recorded one by one.
  AvalancheLog log;
  for (const auto& f : runs) log.record(f.config, f.result);
  ASSERT_EQ(log.group_count(), 1u);
  const GroupStats& g = *log.group(runs[0].config);
  EXPECT_EQ(g.runs, batch.runs);
  EXPECT_EQ(g.clogs, batch.clogs);
  EXPECT_EQ(g.censored, batch.censored);
  EXPECT_EQ(g.unsettled, batch.unsettled);
  EXPECT_EQ(g.dropped_first_of_fill, groups[0].dropped_first_of_fill);
  EXPECT_EQ(log.total_runs(), batch.runs);
  EXPECT_DOUBLE_EQ(g.mean_s, batch.mean_s);
  EXPECT_DOUBLE_EQ(g.mean_arch, batch.mean_arch);
  for (int n : {5, 15}) {
    const Proportion viewer_j = n <= static_cast<int>(g.jamming.size())
                                    ? g.jamming[n - 1].j
                                    : g.jamming.back().j;  // past max s + 1 the curve is flat
    EXPECT_EQ(viewer_j.successes, batch.jamming.at(n).successes) << "J_" << n;
    EXPECT_EQ(viewer_j.trials, batch.jamming.at(n).trials) << "J_" << n;
    EXPECT_DOUBLE_EQ(viewer_j.low, batch.jamming.at(n).low);
    EXPECT_DOUBLE_EQ(viewer_j.high, batch.jamming.at(n).high);
  }
  // And the summary.csv line the batch would write is the viewer's group's own.
  EXPECT_EQ(summary_csv({g.stats}, {}, Protocol::kUnclog),
            summary_csv(journal_statistics(records, {}, Protocol::kUnclog), {}, Protocol::kUnclog));
}
