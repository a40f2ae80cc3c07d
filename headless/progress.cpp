#include "progress.h"

#include <unistd.h>

#include <cmath>
#include <utility>

namespace clogbox::cli {

namespace {
// Plain-line mode prints at every tenth of the work, and at least this often.
constexpr double kPlainInterval = 60.0;  // s
constexpr double kBarInterval = 0.2;     // s between redraws of the bar
}  // namespace

Progress::Progress(int64_t already, int64_t total, bool quiet, std::FILE* out, std::string label,
                   std::string unit)
    : out_(out),
      label_(std::move(label)),
      unit_(std::move(unit)),
      quiet_(quiet),
      tty_(::isatty(::fileno(out)) == 1),
      already_(already),
      total_(total),
      done_(already),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {
  if (!quiet_ && !tty_)
    std::fprintf(out_, "%s: %lld of %lld %s to do (%lld already done)\n", label_.c_str(),
                 static_cast<long long>(total_ - already_), static_cast<long long>(total_),
                 unit_.c_str(), static_cast<long long>(already_));
}

std::string Progress::format_duration(double s) {
  char buf[64];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60),
                  static_cast<int>(std::fmod(s, 60)));
  } else {
    std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s / 3600),
                  static_cast<int>(std::fmod(s, 3600) / 60));
  }
  return buf;
}

std::string Progress::line(int64_t done, int64_t total, double rate, double elapsed, int width,
                           const std::string& unit) {
  const double frac = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  std::string bar;
  if (width > 0) {
    // Built by appending: "[" + std::string(...) trips a GCC 12 -Wrestrict false positive.
    const int filled = static_cast<int>(frac * width);
    bar += '[';
    bar.append(static_cast<size_t>(filled), '#');
    bar.append(static_cast<size_t>(width - filled), '.');
    bar += "] ";
  }
  char buf[160];
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : NAN;
  const char* u = unit.c_str();
  std::snprintf(buf, sizeof buf, "%lld/%lld %s (%.0f%%), %.2f %s/s, elapsed %s, ETA %s",
                static_cast<long long>(done), static_cast<long long>(total), u, 100 * frac, rate, u,
                format_duration(elapsed).c_str(),
                done >= total ? "0 s" : format_duration(eta).c_str());
  bar += buf;
  return bar;
}

void Progress::draw(bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_ - already_) / elapsed : 0;
  if (tty_) {
    if (!force && since_draw < kBarInterval) return;
    // \r and erase-to-end-of-line: the bar is redrawn in place.
    std::fprintf(out_, "\r%s\033[K", line(done_, total_, rate, elapsed, 30, unit_).c_str());
  } else {
    const int64_t todo = total_ - already_;
    const int64_t decile = todo > 0 ? (done_ - already_) * 10 / todo : 10;
    if (!force && decile == last_plain_decile_ && since_draw < kPlainInterval) return;
    last_plain_decile_ = decile;
    std::fprintf(out_, "%s: %s\n", label_.c_str(),
                 line(done_, total_, rate, elapsed, 0, unit_).c_str());
  }
  std::fflush(out_);
  last_draw_ = now;
  last_drawn_ = done_;
}

void Progress::tick() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (!quiet_) draw(false);
}

void Progress::set_total(int64_t total) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ = total;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (quiet_) return;
  if (tty_ || last_drawn_ != done_) draw(true);
  if (tty_) std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace clogbox::cli
