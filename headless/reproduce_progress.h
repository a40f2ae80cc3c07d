// Progress of a whole reproduce sweep on stderr: the overall bar with rate and ETA (progress.h)
// a line each time every point has one more run, with the ETA, and a line for every (shape, D)
// point as it completes, with its own J_N so far and how long the
// point took. One of the batch's hooks (clogbox/batch_directory.h), so it sees every finished run.
#pragma once

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "clogbox/batch_directory.h"
#include "progress.h"

namespace clogbox::cli {

class ReproduceProgress : public BatchHooks {
 public:
  // `header` (the preset and what was changed) is printed at start(), once the batch has checked
  // every flag, so a rejected command prints its error alone.
  explicit ReproduceProgress(bool quiet, std::string header = {}, std::FILE* out = stderr)
      : quiet_(quiet), header_(std::move(header)), out_(out) {}
  void start(const BatchStartInfo& info) override;
  void on_run(const FinishedRun& run) override;
  void finish() override;

 private:
  struct Point {
    // done counts runs (an unclog run is a sequence of avalanches); the rest count avalanches.
    int64_t expected = 0, done = 0, avalanches = 0, clogs = 0, small15 = 0;
  };
  void point_line(const std::pair<Shape, double>& key, const Point& p);
  // Runs go by run index across every point, so the points advance together: a line each time
  // the least advanced point gains a run says where every point is.
  void level_line(int64_t level);
  bool quiet_;
  std::string header_;
  std::FILE* out_;
  std::mutex mutex_;
  std::map<std::pair<Shape, double>, Point> points_;
  int64_t points_done_ = 0;
  int64_t level_ = 0;  // runs done at the least advanced point
  int64_t already_ = 0, total_ = 0, done_ = 0;
  std::unique_ptr<Progress> overall_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace clogbox::cli
