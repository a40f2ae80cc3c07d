// The run journal: exact CSV round trip, torn lines, concurrent appends, atomic files, and the
// per-(shape, D) statistics computed from hand-made records.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "clogbox/journal.h"
#include "clogbox/number_format.h"
#include "clogbox/study.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

JournalRecord record(Shape shape, double d, int64_t run, Outcome outcome, int s, int arch = 0) {
  JournalRecord r;
  r.shape = shape;
  r.aperture = d;
  r.run = run;
  r.seed = 0xfedcba9876543210ull + static_cast<uint64_t>(run);
  r.outcome = outcome;
  r.s = s;
  r.censored = outcome == Outcome::kDischarged || outcome == Outcome::kTimedOut;
  r.arch_size = arch;
  r.flow_rate = 10.0 * s;
  r.duration_s = 0.1 + 0.2;  // not exactly representable
  r.state_hash = 0x0123456789abcdefull;
  r.wall_s = 1.5;
  r.cpu_s = 1.25;
  return r;
}

std::string temp_dir(const std::string& name) {
  const std::string dir = temp_path("journal", name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST(Journal, RecordRoundTripsBitForBit) {
  JournalRecord r = record(Shape::kPentagon, 2.8, 42, Outcome::kClogged, 17, 6);
  r.arch_span = 1.0 / 3.0;
  r.arch_height = 1e-17;
  r.packing_fraction = 0.8123456789012345;
  r.settle_steps = 1234567890123;
  r.window_ended_asleep = true;
  const std::string line = format_journal_record(r);
  ASSERT_EQ(line.back(), '\n');
  const JournalRecord back = parse_journal_record(line.substr(0, line.size() - 1));
  EXPECT_EQ(format_journal_record(back), line);
  EXPECT_EQ(back.arch_span, r.arch_span);
  EXPECT_EQ(back.duration_s, r.duration_s);
  EXPECT_EQ(back.state_hash, r.state_hash);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_TRUE(back.window_ended_asleep);
  EXPECT_EQ(back.key(), r.key());
}

TEST(Journal, HeaderHasTheDocumentedColumns) {
  const std::string h = journal_header();
  EXPECT_EQ(h.rfind("shape,aperture,run,avalanche,sequence_end,first_of_fill,perturbation_tries,"
                    "seed,outcome,s,censored,remaining,arch_size,",
                    0),
            0u);
  for (const char* col :
       {"arch_span", "arch_height", "duration_s", "flow_time_s", "flow_rate", "fill_height",
        "settle_time_s", "window_ended_asleep", "discharge_steps", "state_hash", "wall_s", "cpu_s"})
    EXPECT_NE(h.find(col), std::string::npos) << col;
  EXPECT_EQ(journal_columns().size(), static_cast<size_t>(std::count(h.begin(), h.end(), ',') + 1));
}

// Comparing runs across threads, shards and merges clears exactly the columns named as timing:
// every other field of the line survives, and those two are cleared.
TEST(Journal, WithoutTimingClearsExactlyTheTimingColumns) {
  const JournalRecord r = record(Shape::kHeptagon, 3.5, 7, Outcome::kClogged, 12, 5);
  const auto fields = [](const JournalRecord& x) {
    std::string line = format_journal_record(x);
    line.pop_back();
    std::vector<std::string> out(1);  // every field, the empty last one (cpu_s unknown) too
    for (const char c : line) {
      if (c == ',')
        out.emplace_back();
      else
        out.back().push_back(c);
    }
    return out;
  };
  const std::vector<std::string> before = fields(r), after = fields(without_timing(r));
  const std::vector<std::string>& names = journal_columns();
  ASSERT_EQ(before.size(), names.size());
  ASSERT_EQ(after.size(), names.size());
  const auto& timing = journal_timing_columns();
  for (size_t i = 0; i < names.size(); ++i) {
    const bool is_timing = std::find(timing.begin(), timing.end(), names[i]) != timing.end();
    if (is_timing)
      EXPECT_NE(before[i], after[i]) << names[i];
    else
      EXPECT_EQ(before[i], after[i]) << names[i];
  }
  EXPECT_EQ(without_timing(r).wall_s, 0);
  EXPECT_FALSE(without_timing(r).cpu_s.has_value());
}

TEST(Journal, ParseErrorsNameTheColumn) {
  std::string line = format_journal_record(record(Shape::kDisk, 3, 1, Outcome::kClogged, 5));
  line.pop_back();
  std::string bad = line;
  bad.replace(0, 4, "blob");
  try {
    parse_journal_record(bad);
    FAIL();
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("column shape"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_journal_record(line + ",extra"), JournalError);
  EXPECT_THROW(parse_journal_record("disk,3"), JournalError);
}

TEST(Journal, ReadsBackAndIgnoresATornLastLine) {
  const std::string dir = temp_dir("torn");
  const std::string path = dir + "/runs.csv";
  {
    JournalWriter w(path, /*create=*/true);
    w.append(record(Shape::kDisk, 3, 0, Outcome::kClogged, 5, 4));
    w.append(record(Shape::kDisk, 3, 1, Outcome::kDischarged, 60));
  }
  const uint64_t good_size = std::filesystem::file_size(path);
  {
    std::ofstream out(path, std::ios::app | std::ios::binary);
    out << "disk,3,2,123,clog";  // a kill in the middle of a write
  }
  JournalContents c = read_journal(path);
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_TRUE(c.torn_tail);
  EXPECT_EQ(c.complete_bytes, good_size);
  EXPECT_EQ(c.records[1].outcome, Outcome::kDischarged);

  // Resuming cuts the torn line off before appending.
  {
    JournalWriter w(path, /*create=*/false, c.complete_bytes);
    w.append(record(Shape::kDisk, 3, 2, Outcome::kClogged, 7, 5));
  }
  c = read_journal(path);
  EXPECT_FALSE(c.torn_tail);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_EQ(c.records[2].s, 7);
  std::filesystem::remove_all(dir);
}

TEST(Journal, RejectsForeignFilesAndDuplicateKeys) {
  const std::string dir = temp_dir("bad");
  { std::ofstream(dir + "/a.csv") << "x,y\n1,2\n"; }
  EXPECT_THROW(read_journal(dir + "/a.csv"), JournalError);
  {
    std::ofstream out(dir + "/b.csv");
    out << journal_header()
        << format_journal_record(record(Shape::kDisk, 3, 0, Outcome::kClogged, 1))
        << format_journal_record(record(Shape::kDisk, 3, 0, Outcome::kClogged, 2));
  }
  try {
    read_journal(dir + "/b.csv");
    FAIL();
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_journal(dir + "/missing.csv"), JournalError);
  EXPECT_THROW(JournalWriter(dir + "/b.csv", /*create=*/true), std::runtime_error);  // exists
  std::filesystem::remove_all(dir);
}

TEST(Journal, ConcurrentAppendsKeepWholeLines) {
  const std::string dir = temp_dir("threads");
  const std::string path = dir + "/runs.csv";
  {
    JournalWriter w(path, true);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&w, t] {
        for (int i = 0; i < 200; ++i)
          w.append(record(Shape::kSquare, 2.5, t * 1000 + i, Outcome::kClogged, i, 3));
      });
    for (auto& t : threads) t.join();
  }
  const JournalContents c = read_journal(path);
  EXPECT_EQ(c.records.size(), 800u);
  EXPECT_FALSE(c.torn_tail);
  std::filesystem::remove_all(dir);
}

namespace {
// The kernel taking a line a few bytes at a time (as on a full disk or a network file system),
// with a chance for another thread to run in between: only the writer's lock keeps lines whole.
ssize_t trickle_write(int fd, const void* data, size_t size) {
  std::this_thread::yield();
  return ::write(fd, data, std::min<size_t>(size, 7));
}
}  // namespace

TEST(Journal, ConcurrentAppendsKeepWholeLinesWhenTheKernelTakesThemInParts) {
  const std::string dir = temp_dir("trickle");
  const std::string path = dir + "/runs.csv";
  {
    JournalWriter w(path, true, 0, &trickle_write);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&w, t] {
        for (int i = 0; i < 100; ++i)
          w.append(record(Shape::kSquare, 2.5, t * 1000 + i, Outcome::kClogged, i, 3));
      });
    for (auto& t : threads) t.join();
  }
  const JournalContents c = read_journal(path);  // throws on a line made of two
  EXPECT_EQ(c.records.size(), 400u);
  EXPECT_FALSE(c.torn_tail);
  std::filesystem::remove_all(dir);
}

TEST(JournalStatistics, GroupsCountsAndJamming) {
  std::vector<JournalRecord> rs = {
      record(Shape::kSquare, 3, 0, Outcome::kClogged, 4, 5),
      record(Shape::kSquare, 3, 1, Outcome::kClogged, 20, 7),
      record(Shape::kSquare, 3, 2, Outcome::kDischarged, 60),
      record(Shape::kSquare, 3, 3, Outcome::kUnsettled, 0),
      record(Shape::kSquare, 3, 4, Outcome::kClogged, 4, 6),
      record(Shape::kDisk, 2.5, 0, Outcome::kClogged, 1, 3),
  };
  const auto groups = journal_statistics(rs, {15, 50});
  ASSERT_EQ(groups.size(), 2u);
  // Key order: disk before square.
  EXPECT_EQ(groups[0].shape, Shape::kDisk);
  const GroupStatistics& sq = groups[1];
  EXPECT_EQ(sq.summary.runs, 5);
  EXPECT_EQ(sq.summary.unsettled, 1);
  EXPECT_EQ(sq.summary.clogs, 3);
  EXPECT_EQ(sq.summary.censored, 1);
  EXPECT_EQ(sq.avalanches, 4);
  // J_15: two clogs with s < 15 out of four avalanches (the censored one included).
  EXPECT_EQ(sq.summary.jamming.at(15).successes, 2);
  EXPECT_EQ(sq.summary.jamming.at(15).trials, 4);
  EXPECT_DOUBLE_EQ(sq.summary.jamming.at(15).value, 0.5);
  EXPECT_DOUBLE_EQ(sq.summary.jamming.at(50).value, 0.75);
  EXPECT_DOUBLE_EQ(sq.summary.mean_arch, 6.0);
  EXPECT_EQ(sq.size_counts.at(4), 2);
  EXPECT_EQ(sq.size_counts.count(60), 0u);  // censored sizes are not in n_s

  const std::string summary = summary_csv(groups, {15, 50});
  EXPECT_EQ(summary.substr(0, summary.find('\n')),
            "shape,aperture,runs,clogs,censored,unsettled,timeouts,mean_s,median_s,J_15,J_15_low,"
            "J_15_high,J_50,J_50_low,J_50_high,mean_arch,mean_flow_rate,tail_s_min,tail_scale,"
            "tail_scale_error,packing_fraction,packing_fraction_before_tap,dropped_first_of_fill,"
            "protocol,packing_order,arch_side_share,awake_grains,runs_target,halfwidth_J_15,"
            "halfwidth_J_50,transient_arches,transient_arches_known,arch_side_share_low,"
            "arch_side_share_high,windows_asleep,windows_asleep_low,windows_asleep_high,packings,"
            "packing_fraction_low,packing_fraction_high,packing_order_low,packing_order_high,"
            "awake_grains_low,awake_grains_high,awake_windows,awake_share,awake_share_low,"
            "awake_share_high,awake_height,awake_height_low,awake_height_high,awake_distance,"
            "awake_distance_low,awake_distance_high");
  EXPECT_NE(summary.find("\nsquare,3,5,3,1,1,0,"), std::string::npos) << summary;

  const std::string dist = distribution_csv(groups);
  EXPECT_EQ(dist,
            "shape,aperture,s,count,fraction\ndisk,2.5,1,1,1\nsquare,3,4,2,0.5\n"
            "square,3,20,1,0.25\n");
  const std::string table = summary_table(groups, {15});
  EXPECT_NE(table.find("J_15"), std::string::npos);
  EXPECT_NE(table.find("0.500"), std::string::npos);
}

// The diagnostics over their own samples: the arch's side share and the windows that ended asleep
// over the clogs only, the packing over the fills (first avalanche of each), the grains awake over
// every avalanche; each with its 95% interval, and study.csv writes them after the means.
TEST(JournalStatistics, DiagnosticsHaveTheirSampleSizesAndIntervals) {
  std::vector<JournalRecord> rs;
  const double shares[] = {0.2, 0.4, 0.6, 0.8};
  for (int run = 0; run < 4; ++run) {
    JournalRecord r = record(Shape::kHeptagon, 4.5, run, Outcome::kClogged, 5, 6);
    r.first_of_fill = true;
    r.arch_side_share = shares[run];
    r.window_ended_asleep = run < 3;
    r.packing_fraction = 0.75 + 0.01 * run;
    r.awake_grains = run < 3 ? 0 : 1200;
    r.remaining = 1995;
    r.awake_height = run < 3 ? 0 : 48.5;
    r.awake_distance = run < 3 ? 0 : 49.0;
    rs.push_back(r);
  }
  // A second window that ran its full length, with two grains awake of the 1995 left.
  JournalRecord rolling = record(Shape::kHeptagon, 4.5, 5, Outcome::kClogged, 5, 6);
  rolling.arch_side_share = 0.5;
  rolling.remaining = 1995;
  rolling.awake_grains = 2;
  rolling.awake_height = 0.5;
  rolling.awake_distance = 9.0;
  // A silo that emptied: no arch, its window never closed on a clog; asleep is not counted.
  JournalRecord emptied = record(Shape::kHeptagon, 4.5, 4, Outcome::kDischarged, 900);
  emptied.first_of_fill = true;
  emptied.window_ended_asleep = true;
  emptied.arch_side_share = 0.99;
  emptied.packing_fraction = 0.79;
  emptied.awake_grains = 40;
  rs.push_back(emptied);
  std::vector<JournalRecord> with_rolling = rs;
  with_rolling.push_back(rolling);
  const GroupStatistics g = journal_statistics(rs, {15}).at(0);
  EXPECT_EQ(g.arch_side_share.n, 4);
  EXPECT_DOUBLE_EQ(g.arch_side_share.value, 0.5);
  // Where the awake grains were, over the clog windows that ran their full length only (not the
  // emptied silo's, nor the three that ended asleep): one here, two with the rolling grains.
  EXPECT_EQ(g.awake_windows, 1);
  EXPECT_DOUBLE_EQ(g.awake_share.value, 1200.0 / 1995);
  EXPECT_DOUBLE_EQ(g.awake_height.value, 48.5);
  EXPECT_TRUE(std::isnan(g.awake_height.low));  // one window: no spread known
  const GroupStatistics h = journal_statistics(with_rolling, {15}).at(0);
  EXPECT_EQ(h.awake_windows, 2);
  EXPECT_DOUBLE_EQ(h.awake_share.value, (1200.0 + 2) / 1995 / 2);
  EXPECT_DOUBLE_EQ(h.awake_height.value, (48.5 + 0.5) / 2);
  EXPECT_DOUBLE_EQ(h.awake_distance.value, (49.0 + 9.0) / 2);
  // sd of {49, 9} is 20 sqrt(2); t(1) = 12.706205.
  EXPECT_NEAR(h.awake_distance.high - h.awake_distance.value, 12.706205 * 20, 1e-4);
  // sd of {0.2, 0.4, 0.6, 0.8} is sqrt(0.2 / 3); t(3) = 3.182446.
  const double half = 3.182446305 * std::sqrt(0.2 / 3) / 2;
  EXPECT_NEAR(g.arch_side_share.low, 0.5 - half, 1e-9);
  EXPECT_NEAR(g.arch_side_share.high, 0.5 + half, 1e-9);
  EXPECT_EQ(g.window_asleep.trials, 4);
  EXPECT_EQ(g.window_asleep.successes, 3);
  EXPECT_DOUBLE_EQ(g.window_asleep.value, 0.75);
  EXPECT_EQ(g.packing_fraction.n, 5);
  EXPECT_NEAR(g.packing_fraction.value, (0.75 + 0.76 + 0.77 + 0.78 + 0.79) / 5, 1e-12);
  EXPECT_EQ(g.awake_grains.n, 5);
  EXPECT_DOUBLE_EQ(g.awake_grains.value, (1200.0 + 40) / 5);

  StudyRow row{"default", g};
  const std::string csv = study_csv({row}, {15});
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",awake_grains,clogs,arch_side_share_low,arch_side_share_high,"
                        "windows_asleep,windows_asleep_low,windows_asleep_high,packings,"),
            std::string::npos)
      << header;
  EXPECT_NE(csv.find(",6,0.5,"), std::string::npos) << csv;  // mean arch, side share
  EXPECT_NE(csv.find(",248,4,"), std::string::npos) << csv;  // awake grains, clogs
  EXPECT_NE(csv.find(",0.75,"), std::string::npos) << csv;
  // summary.csv ends with the same columns: the side share's bounds first (its n is `clogs`),
  // then asleep 3 of 4 with its Wilson interval, 5 packings.
  const std::string summary = summary_csv({g}, {15});
  const std::string last = summary.substr(summary.find('\n') + 1);
  const std::string tail = diagnostics_interval_values(g);
  EXPECT_EQ(last.substr(last.size() - tail.size() - 1), tail + "\n");
  EXPECT_EQ(tail.substr(0, tail.find(",0.75,")),
            format_double(g.arch_side_share.low) + ',' + format_double(g.arch_side_share.high));
  EXPECT_NE(tail.find(",0.75," + format_double(g.window_asleep.low) + ',' +
                      format_double(g.window_asleep.high) + ",5,"),
            std::string::npos)
      << tail;
  const std::string table = study_diagnostics_table({row});
  EXPECT_NE(table.find("0.500 ["), std::string::npos) << table;
  EXPECT_NE(table.find("0.750 ["), std::string::npos) << table;
  EXPECT_NE(table.find("248.0 ["), std::string::npos) << table;

  // One run says nothing of the spread: its bounds are empty in the CSV and "-" in the table.
  StudyRow single{"default", journal_statistics({rs[0]}, {15}).at(0)};
  EXPECT_EQ(single.stats.arch_side_share.n, 1);
  EXPECT_TRUE(std::isnan(single.stats.arch_side_share.low));
  EXPECT_NE(study_csv({single}, {15}).find(",1,,,1,"), std::string::npos)  // clogs, no bounds
      << study_csv({single}, {15});
  EXPECT_NE(study_diagnostics_table({single}).find("0.200 [-,-]"), std::string::npos)
      << study_diagnostics_table({single});
  const std::string one = summary_csv({single.stats}, {15});
  // 1 packing and no bounds; no window ran its full length: 0 of them and no mean of where.
  EXPECT_EQ(one.substr(one.size() - 20), ",1,,,,,,,0,,,,,,,,,\n") << one;
}

// A journal's lines are in the order the workers finished. The means must not depend on it:
// with packing fractions chosen so that their floating-point sum changes with the order of the
// terms, every permutation of the same records gives the same summary.csv, byte for byte.
TEST(JournalStatistics, SummaryDoesNotDependOnTheJournalsLineOrder) {
  std::vector<JournalRecord> rs;
  const double fractions[] = {0.1, 0.7761, 1e-17, 0.3, 0.2, 0.05};
  for (int run = 0; run < 6; ++run) {
    JournalRecord r = record(Shape::kSquare, 4.5, run, Outcome::kClogged, 3 + run, 5);
    r.first_of_fill = true;
    r.packing_fraction = fractions[run];
    r.packing_order = fractions[5 - run] * 3;
    r.arch_side_share = fractions[(run + 2) % 6];
    rs.push_back(r);
  }
  // The sum in two orders really differs, so the test can fail.
  ASSERT_NE(((0.1 + 0.7761) + 1e-17) + 0.3, 0.1 + (0.7761 + (1e-17 + 0.3)));
  const std::string canonical = summary_csv(journal_statistics(rs, {15}), {15});
  std::vector<size_t> order = {0, 1, 2, 3, 4, 5};
  int permutations = 0;
  do {
    std::vector<JournalRecord> shuffled;
    for (size_t i : order) shuffled.push_back(rs[i]);
    ASSERT_EQ(summary_csv(journal_statistics(shuffled, {15}), {15}), canonical)
        << "order " << order[0] << order[1] << order[2] << order[3] << order[4] << order[5];
    ++permutations;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(permutations, 720);
}

// transient_arches and cpu_s were appended after the first journals: a line knows them or leaves
// them empty.
TEST(Journal, AppendedColumnsRoundTripAndMayBeUnknown) {
  JournalRecord r = record(Shape::kSquare, 3, 4, Outcome::kClogged, 9, 5);
  r.transient_arches = 3;
  r.cpu_s = 0.1 + 0.2;  // not exactly representable: written in its shortest exact form
  std::string line = format_journal_record(r);
  const std::string tail = ",3,0.30000000000000004\n";
  EXPECT_EQ(line.substr(line.size() - tail.size()), tail);
  JournalRecord back = parse_journal_record(line.substr(0, line.size() - 1));
  EXPECT_EQ(back.transient_arches, 3);
  EXPECT_EQ(back.cpu_s, 0.1 + 0.2);
  r.transient_arches.reset();
  r.cpu_s.reset();
  line = format_journal_record(r);
  EXPECT_EQ(line.substr(line.size() - 3), ",,\n");  // unknown: empty
  back = parse_journal_record(line.substr(0, line.size() - 1));
  EXPECT_FALSE(back.transient_arches);
  EXPECT_FALSE(back.cpu_s);
  for (const auto& [arches, cpu] : {std::pair<std::optional<int>, std::optional<double>>{-1, 1},
                                    {1, -0.5},
                                    {1, std::numeric_limits<double>::infinity()}}) {
    r.transient_arches = arches;
    r.cpu_s = cpu;
    line = format_journal_record(r);
    EXPECT_THROW(parse_journal_record(line.substr(0, line.size() - 1)), JournalError) << line;
  }
}

namespace {
// The journal at `path` as an earlier version wrote it: without its last `n` columns.
void drop_last_columns(const std::string& path, int n) {
  std::istringstream in(slurp(path));
  std::string text;
  for (std::string line; std::getline(in, line);) {
    for (int i = 0; i < n; ++i) line = line.substr(0, line.rfind(','));
    text += line + "\n";
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}
}  // namespace

TEST(Journal, AJournalOfAnEarlierVersionIsReadWithTheNewColumnsUnknown) {
  const std::string dir = temp_dir("old_header");
  const std::string path = dir + "/runs.csv";
  {
    JournalWriter w(path, /*create=*/true);
    for (int run = 0; run < 3; ++run) {
      JournalRecord r = record(Shape::kDisk, 3, run, Outcome::kClogged, 5 + run, 4);
      r.transient_arches = 2 * run;
      w.append(r);
    }
  }
  drop_last_columns(path, 2);  // a journal from before transient_arches and cpu_s
  ASSERT_EQ(slurp(path).substr(0, slurp(path).find('\n') + 1).find("transient_arches"),
            std::string::npos);
  JournalContents c = read_journal(path);
  EXPECT_EQ(c.columns, journal_columns().size() - 2);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_EQ(c.records[2].s, 7);
  for (const auto& r : c.records) {
    EXPECT_FALSE(r.transient_arches);
    EXPECT_FALSE(r.cpu_s);
    EXPECT_EQ(r.wall_s, 1.5);
  }
  // Statistics leave the unknown counts out: with one known count of 4 the mean is 4, not 4/4.
  std::vector<JournalRecord> mixed = c.records;
  JournalRecord known = record(Shape::kDisk, 3, 3, Outcome::kClogged, 6, 4);
  known.transient_arches = 4;
  mixed.push_back(known);
  const auto g = journal_statistics(mixed, {15});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].transient_arches_known, 1);
  EXPECT_DOUBLE_EQ(g[0].mean_transient_arches, 4.0);
  const std::string summary = summary_csv(g, {15});
  // transient_arches and transient_arches_known, before the diagnostics' intervals.
  EXPECT_NE(summary.find(",4,1," + diagnostics_interval_values(g[0]) + "\n"), std::string::npos)
      << summary;
  const auto none = journal_statistics(c.records, {15});
  EXPECT_NE(summary_csv(none, {15}).find(",,0," + diagnostics_interval_values(none[0]) + "\n"),
            std::string::npos);  // none known: empty, not 0

  // Upgrading rewrites it with the current header, the unknown values empty; appending goes on.
  const uint64_t size = upgrade_journal(path, c.records);
  EXPECT_EQ(size, std::filesystem::file_size(path));
  EXPECT_EQ(slurp(path).substr(0, journal_header().size()), journal_header());
  {
    JournalWriter w(path, /*create=*/false, size);
    w.append(known);
  }
  c = read_journal(path);
  EXPECT_EQ(c.columns, journal_columns().size());
  ASSERT_EQ(c.records.size(), 4u);
  EXPECT_FALSE(c.records[0].transient_arches);
  EXPECT_FALSE(c.records[0].cpu_s);
  EXPECT_EQ(c.records[3].transient_arches, 4);
  EXPECT_EQ(c.records[3].cpu_s, 1.25);
  std::filesystem::remove_all(dir);
}

TEST(Journal, AJournalWithTransientArchesButNoCpuSecondsIsTheVersionBefore) {
  const std::string dir = temp_dir("no_cpu");
  const std::string path = dir + "/runs.csv";
  {
    JournalWriter w(path, /*create=*/true);
    JournalRecord r = record(Shape::kHeptagon, 3.5, 0, Outcome::kClogged, 5, 4);
    r.transient_arches = 2;
    w.append(r);
  }
  drop_last_columns(path, 1);
  const JournalContents c = read_journal(path);
  EXPECT_EQ(c.columns, journal_columns().size() - 1);
  ASSERT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.records[0].transient_arches, 2);
  EXPECT_FALSE(c.records[0].cpu_s);
  std::filesystem::remove_all(dir);
}

TEST(Journal, AHeaderMissingAColumnOlderJournalsHadIsRefused) {
  const std::string dir = temp_dir("bad_header");
  const std::string path = dir + "/runs.csv";
  {
    JournalWriter w(path, /*create=*/true);
    w.append(record(Shape::kDisk, 3, 0, Outcome::kClogged, 5, 4));
  }
  drop_last_columns(path, 3);  // no wall_s either: no clogbox wrote this
  EXPECT_THROW(read_journal(path), JournalError);
  std::filesystem::remove_all(dir);
}
