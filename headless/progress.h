// Progress of a batch on stderr: a redrawn bar with rate and ETA when stderr is a terminal, plain
// lines now and then otherwise (logs of Slurm jobs), nothing with quiet.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace clogbox::cli {

class Progress {
 public:
  // `already` runs were done before this session (--resume); `total` counts them too. `label`
  // starts every plain line, so a log says which command is speaking.
  Progress(int64_t already, int64_t total, bool quiet, std::FILE* out = stderr,
           std::string label = "clogbox batch", std::string unit = "runs");
  // One more run finished. Thread-safe.
  void tick();
  // The total changed (--precision: the pilots fixed the points' final sizes). Thread-safe.
  void set_total(int64_t total);
  // Final line (the bar is finished with a newline).
  void finish();

  // "1.2 s", "3 min 20 s", "2 h 05 min": for ETAs and elapsed times.
  static std::string format_duration(double seconds);
  // The bar line, without redraw codes, for a given state (exposed for tests).
  // `unit` names what is counted ("runs", or "frames" for a movie).
  static std::string line(int64_t done, int64_t total, double rate, double elapsed, int width,
                          const std::string& unit = "runs");

 private:
  void draw(bool force);
  std::mutex mutex_;
  std::FILE* out_;
  std::string label_, unit_;
  bool quiet_;
  bool tty_;
  int64_t already_, total_, done_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  int64_t last_plain_decile_ = -1;
  int64_t last_drawn_ = -1;  // done_ at the last line drawn
};

}  // namespace clogbox::cli
