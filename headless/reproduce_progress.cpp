#include "reproduce_progress.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "clogbox/batch_files.h"
#include "clogbox/journal.h"
#include "clogbox/number_format.h"

namespace clogbox::cli {

void ReproduceProgress::start(const BatchStartInfo& info) {
  start_ = std::chrono::steady_clock::now();
  if (!quiet_ && !header_.empty()) std::fputs(header_.c_str(), out_);
  for (const auto& unit : plan_work(info.sweep, info.shard))
    for (double d : unit.apertures) ++points_[{unit.shape, d}].expected;
  int64_t already = 0, total = 0;
  if (info.resumed) {
    const BatchPaths paths(info.out_dir);
    std::error_code ec;
    if (std::filesystem::exists(paths.journal, ec))
      for (const auto& r : read_journal(paths.journal).records) {
        Point& p = points_[{r.shape, r.aperture}];
        p.done += r.sequence_end;
        ++p.avalanches;
        if (r.outcome == Outcome::kClogged) ++p.clogs;
        if (r.outcome == Outcome::kClogged && r.s < 15) ++p.small15;
      }
  }
  level_ = points_.empty() ? 0 : points_.begin()->second.done;
  for (const auto& [key, p] : points_) {
    level_ = std::min(level_, p.done);
    already += p.done;
    total += p.expected;
    if (p.expected > 0 && p.done >= p.expected) ++points_done_;
  }
  if (!quiet_)
    std::fprintf(out_, "clogbox reproduce: %zu point%s (shape, D), %lld run%s, %lld already done\n",
                 points_.size(), points_.size() == 1 ? "" : "s", static_cast<long long>(total),
                 total == 1 ? "" : "s", static_cast<long long>(already));
  already_ = done_ = already;
  total_ = total;
  overall_ = std::make_unique<Progress>(already, total, quiet_, out_, "clogbox reproduce");
}

void ReproduceProgress::level_line(int64_t level) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_ - already_) / elapsed : 0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : -1;
  int64_t runs = 0;
  for (const auto& [key, p] : points_) runs = std::max(runs, p.expected);
  const bool tty = ::isatty(::fileno(out_)) == 1;
  std::fprintf(out_, "%severy point has %lld of its %lld runs (%zu points), elapsed %s, ETA %s\n",
               tty ? "\r\033[K" : "", static_cast<long long>(level), static_cast<long long>(runs),
               points_.size(), Progress::format_duration(elapsed).c_str(),
               Progress::format_duration(eta).c_str());
  std::fflush(out_);
}

void ReproduceProgress::point_line(const std::pair<Shape, double>& key, const Point& p) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // On a terminal the bar is on the current line: clear it, print, and let the bar redraw.
  const bool tty = ::isatty(::fileno(out_)) == 1;
  std::fprintf(
      out_, "%spoint %lld/%zu done: %s D=%s, %lld run%s, %lld clog%s, J_15 = %.2f (%s)\n",
      tty ? "\r\033[K" : "", static_cast<long long>(points_done_), points_.size(),
      shape_name(key.first).c_str(), format_double(key.second).c_str(),
      static_cast<long long>(p.done), p.done == 1 ? "" : "s", static_cast<long long>(p.clogs),
      p.clogs == 1 ? "" : "s",
      p.avalanches > 0 ? static_cast<double>(p.small15) / static_cast<double>(p.avalanches) : 0.0,
      Progress::format_duration(elapsed).c_str());
  std::fflush(out_);
}

void ReproduceProgress::on_run(const FinishedRun& run) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::pair<Shape, double> key{run.key.shape, run.key.aperture};
    Point& p = points_[key];
    ++p.avalanches;
    if (run.result.outcome == Outcome::kClogged) {
      ++p.clogs;
      if (run.result.s < 15) ++p.small15;
    }
    if (!run.result.sequence_end) return;  // an unclog run is done with its last avalanche
    ++p.done;
    ++done_;
    if (p.done == p.expected) {
      ++points_done_;
      if (!quiet_) point_line(key, p);
    }
    int64_t level = p.done;
    for (const auto& [k, q] : points_) level = std::min(level, q.done);
    if (level > level_) {
      level_ = level;
      if (!quiet_ && points_done_ < static_cast<int64_t>(points_.size())) level_line(level);
    }
  }
  overall_->tick();
}

void ReproduceProgress::finish() {
  if (overall_) overall_->finish();
}

}  // namespace clogbox::cli
