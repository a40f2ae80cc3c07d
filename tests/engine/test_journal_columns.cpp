// The journal's column table: every column is filled from the run it records, every range it
// declares is checked on reading, and docs/cli.md holds the table's reference verbatim.
#include <gtest/gtest.h>

#include <optional>
#include <sstream>

#include "clogbox/file_io.h"
#include "clogbox/journal.h"
#include "journal_columns.h"

using namespace clogbox;

namespace {

RunResult distinct_result() {
  RunResult r;
  r.outcome = Outcome::kClogged;
  r.seed = 0x1234567890abcdefull;
  r.s = 17;
  r.remaining = 83;
  r.arch.grains = {4, 9, 12};
  r.arch.span = 2.5;
  r.arch.height = 0.75;
  r.duration_s = 6.25;
  r.flow_time_s = 1.25;
  r.flow_rate = 13.6;
  r.window_ended_asleep = true;
  r.window_ended_quiescent = false;
  r.arch_side_share = 0.375;
  r.awake_grains = 5;
  r.awake_height = 3.5;
  r.awake_distance = 4.5;
  r.discharge_steps = 3750;
  r.packing_info.fill_height = 31.5;
  r.packing_info.settle_time_s = 2.125;
  r.packing_info.settle_steps = 1275;
  r.packing_info.packing_fraction = 0.8125;
  r.packing_info.packing_fraction_before_tap = 0.78125;
  r.packing_info.packing_order = 0.0625;
  r.state_hash = 0xfedcba9876543210ull;
  r.first_of_fill = false;
  r.sequence_end = false;
  r.perturbation_tries = 2;
  r.wall_s = 0.5;
  r.cpu_s = 0.375;
  r.transient_arches = 7;
  return r;
}

}  // namespace

TEST(JournalColumns, EveryColumnComesFromItsOwnQuantity) {
  const RunKey key{Shape::kPentagon, 3.5, 41, 3};
  const JournalRecord j = make_journal_record(key, distinct_result());
  EXPECT_EQ(j.key(), key);
  EXPECT_EQ(j.seed, 0x1234567890abcdefull);
  EXPECT_EQ(j.outcome, Outcome::kClogged);
  EXPECT_EQ(j.s, 17);
  EXPECT_FALSE(j.censored);
  EXPECT_EQ(j.remaining, 83);
  EXPECT_EQ(j.arch_size, 3);
  EXPECT_EQ(j.arch_span, 2.5);
  EXPECT_EQ(j.arch_height, 0.75);
  EXPECT_EQ(j.duration_s, 6.25);
  EXPECT_EQ(j.flow_time_s, 1.25);
  EXPECT_EQ(j.flow_rate, 13.6);
  EXPECT_TRUE(j.window_ended_asleep);
  EXPECT_FALSE(j.window_ended_quiescent);
  EXPECT_EQ(j.arch_side_share, 0.375);
  EXPECT_EQ(j.awake_grains, 5);
  EXPECT_EQ(j.awake_height, 3.5);
  EXPECT_EQ(j.awake_distance, 4.5);
  EXPECT_EQ(j.discharge_steps, 3750);
  EXPECT_EQ(j.fill_height, 31.5);
  EXPECT_EQ(j.settle_time_s, 2.125);
  EXPECT_EQ(j.settle_steps, 1275);
  EXPECT_EQ(j.packing_fraction, 0.8125);
  EXPECT_EQ(j.packing_fraction_before_tap, 0.78125);
  EXPECT_EQ(j.packing_order, 0.0625);
  EXPECT_EQ(j.state_hash, 0xfedcba9876543210ull);
  EXPECT_FALSE(j.first_of_fill);
  EXPECT_FALSE(j.sequence_end);
  EXPECT_EQ(j.perturbation_tries, 2);
  EXPECT_EQ(j.wall_s, 0.5);
  EXPECT_EQ(j.cpu_s, 0.375);
  EXPECT_EQ(j.transient_arches, 7);
  // And the line written from it reads back to the same record.
  const std::string line = format_journal_record(j);
  EXPECT_EQ(format_journal_record(parse_journal_record(line.substr(0, line.size() - 1))), line);
}

// Every column whose table row declares a range refuses a value outside it, and names itself.
TEST(JournalColumns, EveryDeclaredRangeIsCheckedOnReading) {
  const RunKey key{Shape::kSquare, 4.5, 2, 0};
  std::string good = format_journal_record(make_journal_record(key, distinct_result()));
  good.pop_back();
  std::vector<std::string> fields;
  std::stringstream ss(good);
  for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
  const auto& table = journal_table();
  ASSERT_EQ(fields.size(), table.size());
  int checked = 0;
  for (size_t i = 0; i < table.size(); ++i) {
    const std::string allowed = table[i].allowed;
    if (allowed == "its type's") continue;  // parsed: a bad value fails the parse
    const std::string bad_value = allowed == "0 to 1"           ? "1.5"
                                  : allowed == "finite numbers" ? "inf"
                                                                : "-1";
    auto bad = fields;
    bad[i] = bad_value;
    std::string line;
    for (size_t k = 0; k < bad.size(); ++k) line += (k ? "," : "") + bad[k];
    try {
      parse_journal_record(line);
      ADD_FAILURE() << table[i].name << " = " << bad_value << " was accepted";
    } catch (const JournalError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("column ") + table[i].name),
                std::string::npos)
          << e.what();
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(JournalColumns, DocsHoldTheTablesReference) {
  const std::optional<std::string> text = read_file(CLOGBOX_SOURCE_DIR "/docs/cli.md");
  ASSERT_TRUE(text);
  const std::string reference = journal_columns_markdown();
  EXPECT_NE(text->find(reference), std::string::npos)
      << "docs/cli.md's runs.csv column table differs from the journal's column table; put this "
         "in its place:\n"
      << reference;
}
