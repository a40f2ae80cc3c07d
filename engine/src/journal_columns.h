// The journal's column table (journal_columns.cpp) and the field reader its parsers use.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "clogbox/journal.h"

namespace clogbox {

// The values a run can write in a column, checked when a journal is read.
enum class Range { kAny, kAtLeastZero, kPositive, kFinite, kFraction };

// Reads the fields of one line in column order; a bad value throws JournalError naming the
// column (from the table) and the value.
class FieldReader {
 public:
  explicit FieldReader(std::vector<std::string_view> fields) : fields_(std::move(fields)) {}
  std::string_view text() { return fields_[i_++]; }
  std::string_view peek() const { return fields_[i_]; }
  [[noreturn]] void fail(const char* what) const;
  double real();
  int64_t integer();
  int int32();
  uint64_t unsigned_integer();
  bool boolean();
  uint64_t hex();
  Shape shape();
  Outcome outcome();

 private:
  std::vector<std::string_view> fields_;
  size_t i_ = 0;
};

struct JournalColumn {
  const char* name = "";
  const char* type = "";        // for the docs: number, integer, 0 or 1, shape, outcome, hex
  const char* allowed = "";     // the range checked on reading, for the docs
  const char* doc = "";         // one line
  bool may_be_unknown = false;  // appended after the first journals: absent or empty = unknown
  std::function<void(const JournalRecord&, std::string&)> format;  // appends the value
  std::function<void(FieldReader&, JournalRecord&)> parse;
  std::function<void(const JournalRecord&)> check;  // throws JournalError when out of range
  std::function<void(JournalRecord&, const RunKey&, const RunResult&)> fill;
};

// The columns in file order.
const std::vector<JournalColumn>& journal_table();

}  // namespace clogbox
