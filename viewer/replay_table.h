// --replay DIR: the runs of a batch (or reproduce) directory as a table the user sorts, filters
// and walks through, and which run the command line chose. GL-free, so tests/viewer checks it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "clogbox/render/draw_list.h"
#include "clogbox/replay.h"

namespace clogbox::viewer {

// The status line's colour for "replayed exactly" (the window test looks for it).
inline constexpr render::Color kReplayExactColor{0.4f, 0.85f, 0.4f, 1};

enum class ReplayColumn { kShape, kAperture, kRun, kAvalanche, kS, kOutcome, kArch };
inline constexpr int kReplayColumns = 7;
const char* replay_column_name(ReplayColumn column);

class ReplayTable {
 public:
  explicit ReplayTable(std::shared_ptr<const ReplayDirectory> directory);

  const ReplayDirectory& directory() const { return *dir_; }
  // The text of a cell (what the panel shows and the filter matches).
  std::string cell(size_t record, ReplayColumn column) const;
  // Stable sort of the rows by a column (numbers as numbers); the filter is kept.
  void sort_by(ReplayColumn column, bool ascending);
  // Rows whose cells contain every word of `text` (case-insensitive); "" shows all.
  void set_filter(const std::string& text);
  const std::string& filter() const { return filter_; }
  // Journal record indices of the rows shown, in table order.
  const std::vector<size_t>& rows() const { return rows_; }
  // The row `delta` places from `record` in the shown order (clamped to the ends); the first
  // shown row when `record` is not shown. Nothing when no row is shown.
  std::optional<size_t> neighbour(std::optional<size_t> record, int delta) const;

 private:
  void refresh();
  std::shared_ptr<const ReplayDirectory> dir_;
  std::vector<size_t> order_;  // every record, sorted
  std::vector<size_t> rows_;   // order_ through the filter
  std::string filter_;
};

// What --replay asks for, resolved before any window exists: the directory read and the run
// found (the first journal line, or the one --shape/--aperture/--run/--avalanche name). Throws
// ReplayError with one line naming the value.
struct ReplayRequest {
  std::string dir;
  std::optional<Shape> shape;
  std::optional<double> aperture;
  int64_t run = -1;
  int avalanche = 0;
};
struct ReplayChoice {
  std::shared_ptr<const ReplayDirectory> directory;
  size_t record = 0;  // index into directory->records
};
ReplayChoice resolve_replay(const ReplayRequest& request);

}  // namespace clogbox::viewer
