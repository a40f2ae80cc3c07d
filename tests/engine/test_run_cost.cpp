// Runs left and their cost per point, from journals whose seconds the test chose.
#include <gtest/gtest.h>

#include "clogbox/file_io.h"
#include "clogbox/precision.h"
#include "clogbox/run_cost.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

JournalRecord line(Shape shape, double d, int64_t run, double wall_s, int avalanche = 0,
                   bool sequence_end = true) {
  JournalRecord r;
  r.shape = shape;
  r.aperture = d;
  r.run = run;
  r.avalanche = avalanche;
  r.sequence_end = sequence_end;
  r.wall_s = wall_s;
  return r;
}

Sweep sweep_of(std::vector<Shape> shapes, std::vector<double> apertures, int64_t runs) {
  Sweep s;
  s.shapes = std::move(shapes);
  s.apertures = std::move(apertures);
  s.runs = runs;
  return s;
}

}  // namespace

TEST(RunCost, MeanOfFinishedRunsTimesRunsLeft) {
  // Squares at D = 4: runs of 10, 20 and 30 s; 10 asked for, so 7 left at 20 s each.
  const std::vector<JournalRecord> j = {line(Shape::kSquare, 4, 0, 10),
                                        line(Shape::kSquare, 4, 2, 30),
                                        line(Shape::kSquare, 4, 1, 20)};
  const auto c = point_costs(j, sweep_of({Shape::kSquare}, {4}, 10));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].done, 3);
  EXPECT_EQ(c[0].measured, 3);
  EXPECT_EQ(c[0].left(), 7);
  EXPECT_DOUBLE_EQ(c[0].mean_run_s, 20);
  EXPECT_DOUBLE_EQ(c[0].left_s(), 140);
}

TEST(RunCost, CpuSecondsAreCostedWhereTheJournalHasThem) {
  // Squares at D = 4: runs 0 and 1 took 10 and 30 CPU seconds (100 and 300 real: the machine was
  // shared); run 2, from a clogbox before cpu_s, took 20 real seconds. The mean is of the CPU
  // seconds, over the two runs that have them. Disks have real seconds only and are costed so.
  std::vector<JournalRecord> j = {line(Shape::kSquare, 4, 0, 100), line(Shape::kSquare, 4, 1, 300),
                                  line(Shape::kSquare, 4, 2, 20), line(Shape::kDisk, 4, 0, 8)};
  j[0].cpu_s = 10;
  j[1].cpu_s = 30;
  const auto c = point_costs(j, sweep_of({Shape::kSquare, Shape::kDisk}, {4}, 10));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_TRUE(c[0].measured_cpu);
  EXPECT_EQ(c[0].done, 3);
  EXPECT_EQ(c[0].measured, 2);
  EXPECT_DOUBLE_EQ(c[0].mean_run_s, 20);
  EXPECT_DOUBLE_EQ(c[0].left_s(), 7 * 20);
  EXPECT_FALSE(c[1].measured_cpu);
  EXPECT_EQ(c[1].measured, 1);
  EXPECT_DOUBLE_EQ(c[1].mean_run_s, 8);
}

TEST(RunCost, AnUnclogRunHasCpuSecondsOnlyWhenEachOfItsAvalanchesHasThem) {
  // Run 0: 1 + 2 CPU seconds over its two avalanches. Run 1: its first avalanche was journaled
  // before cpu_s (an upgraded journal, then resumed), so only its real seconds are whole.
  std::vector<JournalRecord> j = {
      line(Shape::kHexagon, 4, 0, 5, 0, false), line(Shape::kHexagon, 4, 0, 5, 1, true),
      line(Shape::kHexagon, 4, 1, 5, 0, false), line(Shape::kHexagon, 4, 1, 5, 1, true)};
  j[0].cpu_s = 1;
  j[1].cpu_s = 2;
  j[3].cpu_s = 4;
  const auto c = point_costs(j, sweep_of({Shape::kHexagon}, {4}, 3));
  EXPECT_TRUE(c[0].measured_cpu);
  EXPECT_EQ(c[0].done, 2);
  EXPECT_EQ(c[0].measured, 1);
  EXPECT_DOUBLE_EQ(c[0].mean_run_s, 3);
}

TEST(RunCost, PointsInSweepOrderAndUnmeasuredPointsCostNothingKnown) {
  // The journal holds only disks at D = 3; heptagons and D = 5 have no line yet.
  const std::vector<JournalRecord> j = {line(Shape::kDisk, 3, 0, 8)};
  const auto c = point_costs(j, sweep_of({Shape::kHeptagon, Shape::kDisk}, {5, 3}, 4));
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].shape, Shape::kHeptagon);
  EXPECT_EQ(c[0].aperture, 5);
  EXPECT_EQ(c[1].aperture, 3);
  EXPECT_EQ(c[2].shape, Shape::kDisk);
  EXPECT_EQ(c[3].aperture, 3);
  for (int i : {0, 1, 2}) {
    EXPECT_EQ(c[i].measured, 0);
    EXPECT_EQ(c[i].left(), 4);
    EXPECT_EQ(c[i].left_s(), 0);
  }
  EXPECT_EQ(c[3].done, 1);
  EXPECT_DOUBLE_EQ(c[3].left_s(), 3 * 8);
}

TEST(RunCost, AnUnclogSequenceIsOneRunAndAnUnfinishedOneIsNotCounted) {
  // Run 0: three avalanches (1 + 2 + 3 s), finished. Run 1: two avalanches, cut short.
  const std::vector<JournalRecord> j = {
      line(Shape::kPentagon, 4, 0, 1, 0, false), line(Shape::kPentagon, 4, 0, 2, 1, false),
      line(Shape::kPentagon, 4, 0, 3, 2, true), line(Shape::kPentagon, 4, 1, 50, 0, false),
      line(Shape::kPentagon, 4, 1, 50, 1, false)};
  const auto c = point_costs(j, sweep_of({Shape::kPentagon}, {4}, 5));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].done, 1);
  EXPECT_EQ(c[0].measured, 1);
  EXPECT_DOUBLE_EQ(c[0].mean_run_s, 6);
  EXPECT_EQ(c[0].left(), 4);
}

TEST(RunCost, RunsBeyondTheTargetAreMeasuredButLeaveNothingToRun) {
  // A journal extended to 4 runs, planned at 2: nothing is left, the mean is still over all 4.
  const std::vector<JournalRecord> j = {
      line(Shape::kTriangle, 5, 0, 1), line(Shape::kTriangle, 5, 1, 2),
      line(Shape::kTriangle, 5, 2, 3), line(Shape::kTriangle, 5, 3, 6)};
  const auto c = point_costs(j, sweep_of({Shape::kTriangle}, {5}, 2));
  EXPECT_EQ(c[0].done, 2);
  EXPECT_EQ(c[0].measured, 4);
  EXPECT_EQ(c[0].left(), 0);
  EXPECT_DOUBLE_EQ(c[0].mean_run_s, 3);
  EXPECT_EQ(c[0].left_s(), 0);
}

TEST(RunCost, APrecisionBatchIsPlannedToEachFinishedPilotsFinalSize) {
  // Squares at D = 3 finished their pilot of 10 runs (every one discharged: J = 0, so the rule
  // stops well below its most); disks at D = 3 ran 4 of the 10 and keep the rule's most, 40.
  ScratchDir dir("run-cost", "precision");
  BatchRequest r;
  r.out = dir.path;
  r.base.grains = 60;
  r.sweep = sweep_of({Shape::kSquare, Shape::kDisk}, {3}, 40);
  r.precision = {0.2, 10, 40, {15, 50}};
  std::vector<JournalRecord> records;
  for (const auto& [shape, runs] : {std::pair{Shape::kSquare, 10}, std::pair{Shape::kDisk, 4}})
    for (int run = 0; run < runs; ++run) {
      JournalRecord j = line(shape, 3, run, 5);
      j.outcome = Outcome::kDischarged;
      j.censored = true;
      j.s = 60;
      records.push_back(j);
    }
  write_file_atomically(dir / "batch.json",
                        manifest_to_json({CLOGBOX_VERSION, r.base, r.sweep, {}, r.precision, {}}));
  std::string journal = journal_header();
  for (const JournalRecord& j : records) journal += format_journal_record(j);
  write_file_atomically(dir / "runs.csv", journal);

  const auto targets = precision_targets(r.precision, r.sweep, records);
  ASSERT_EQ(targets.size(), 1u);
  const int64_t square_size = targets.at({Shape::kSquare, 3.0});
  ASSERT_LT(square_size, 40);
  const auto c = plan_batch(r);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].target, square_size);
  EXPECT_EQ(c[0].left(), square_size - 10);
  EXPECT_DOUBLE_EQ(c[0].left_s(), 5.0 * static_cast<double>(square_size - 10));
  EXPECT_EQ(c[1].target, 40);
  EXPECT_EQ(c[1].left(), 36);

  // The same directory planned with another configuration is refused, as a resume would be.
  BatchRequest other = r;
  other.base.grains = 61;
  EXPECT_THROW(plan_batch(other), BatchError);
  // A journal without the batch.json that says what it is of is refused too.
  std::filesystem::remove(dir / "batch.json");
  EXPECT_THROW(plan_batch(r), BatchError);
}
