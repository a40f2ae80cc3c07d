#include "replay_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "clogbox/number_format.h"

namespace clogbox::viewer {

const char* replay_column_name(ReplayColumn column) {
  static const char* const kNames[kReplayColumns] = {"shape", "D",       "run", "A",
                                                     "s",     "outcome", "arch"};
  return kNames[static_cast<int>(column)];
}

ReplayTable::ReplayTable(std::shared_ptr<const ReplayDirectory> directory)
    : dir_(std::move(directory)) {
  for (size_t i = 0; i < dir_->records.size(); ++i) order_.push_back(i);
  refresh();
}

std::string ReplayTable::cell(size_t record, ReplayColumn column) const {
  const JournalRecord& r = dir_->records.at(record);
  switch (column) {
    case ReplayColumn::kShape:
      return shape_name(r.shape);
    case ReplayColumn::kAperture:
      return format_double(r.aperture);
    case ReplayColumn::kRun:
      return std::to_string(r.run);
    case ReplayColumn::kAvalanche:
      return std::to_string(r.avalanche);
    case ReplayColumn::kS:
      return std::to_string(r.s) + (r.censored ? "+" : "");
    case ReplayColumn::kOutcome:
      return outcome_name(r.outcome);
    case ReplayColumn::kArch:
      return std::to_string(r.arch_size);
  }
  return "";
}

namespace {

// The number a numeric column sorts by; text columns sort by their cell.
double sort_value(const JournalRecord& r, ReplayColumn column) {
  switch (column) {
    case ReplayColumn::kAperture:
      return r.aperture;
    case ReplayColumn::kRun:
      return static_cast<double>(r.run);
    case ReplayColumn::kAvalanche:
      return r.avalanche;
    case ReplayColumn::kS:
      return r.s;
    case ReplayColumn::kArch:
      return r.arch_size;
    default:
      return 0;
  }
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

void ReplayTable::sort_by(ReplayColumn column, bool ascending) {
  const bool text = column == ReplayColumn::kShape || column == ReplayColumn::kOutcome;
  std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) {
    if (!ascending) std::swap(a, b);
    if (text) return cell(a, column) < cell(b, column);
    return sort_value(dir_->records[a], column) < sort_value(dir_->records[b], column);
  });
  refresh();
}

void ReplayTable::set_filter(const std::string& text) {
  filter_ = text;
  refresh();
}

void ReplayTable::refresh() {
  std::vector<std::string> words;
  std::istringstream in(lower(filter_));
  for (std::string w; in >> w;) words.push_back(w);
  rows_.clear();
  for (size_t record : order_) {
    std::string line;
    for (int c = 0; c < kReplayColumns; ++c)
      line += cell(record, static_cast<ReplayColumn>(c)) + " ";
    line = lower(line);
    if (std::all_of(words.begin(), words.end(),
                    [&](const std::string& w) { return line.find(w) != std::string::npos; }))
      rows_.push_back(record);
  }
}

std::optional<size_t> ReplayTable::neighbour(std::optional<size_t> record, int delta) const {
  if (rows_.empty()) return std::nullopt;
  const auto it = record ? std::find(rows_.begin(), rows_.end(), *record) : rows_.end();
  if (it == rows_.end()) return rows_.front();
  const auto at = static_cast<long>(it - rows_.begin()) + delta;
  return rows_[static_cast<size_t>(std::clamp<long>(at, 0, static_cast<long>(rows_.size()) - 1))];
}

ReplayChoice resolve_replay(const ReplayRequest& q) {
  ReplayChoice choice;
  try {
    choice.directory = std::make_shared<const ReplayDirectory>(open_replay_directory(q.dir));
  } catch (const ReplayError& e) {
    throw ReplayError("--replay " + std::string(e.what()));
  }
  const ReplayDirectory& d = *choice.directory;
  if (d.records.empty())
    throw ReplayError("--replay " + q.dir + ": " + d.journal_path + " holds no runs yet");
  if (q.run < 0) {  // the first line of the shape and D asked for, or the journal's first
    for (size_t i = 0; i < d.records.size(); ++i) {
      const JournalRecord& r = d.records[i];
      if ((!q.shape || r.shape == *q.shape) &&
          (!q.aperture || std::abs(r.aperture - *q.aperture) <= 1e-9))
        return ReplayChoice{choice.directory, i};
    }
  }
  const Shape shape = q.shape.value_or(d.records.front().shape);
  const double aperture = q.aperture.value_or(d.records.front().aperture);
  try {
    const ReplayTarget t =
        find_replay_target(d, shape, aperture, std::max<int64_t>(q.run, 0), q.avalanche);
    for (size_t i = 0; i < d.records.size(); ++i)
      if (d.records[i].key() == t.record.key()) choice.record = i;
  } catch (const ReplayError& e) {
    throw ReplayError("--replay " + q.dir + ": " + e.what());
  }
  return choice;
}

}  // namespace clogbox::viewer
