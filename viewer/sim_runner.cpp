#include "sim_runner.h"

#include <algorithm>
#include <limits>

namespace clogbox::viewer {

using Clock = std::chrono::steady_clock;

SimRunner::SimRunner(const Config& config) : session_(config) {
  publish(false, nullptr);
  thread_ = std::thread([this] { loop(); });
}

SimRunner::~SimRunner() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

uint64_t SimRunner::post(Command command, bool fills) {
  std::lock_guard lock(mutex_);
  queue_.emplace_back(std::move(command), fills);
  wake_.notify_all();
  return ++posted_;
}

void SimRunner::set_running(bool running) {
  std::lock_guard lock(mutex_);
  running_ = running;
  if (!running) credits_ = 0;
  wake_.notify_all();
}

void SimRunner::grant(int64_t steps, int64_t cap) {
  std::lock_guard lock(mutex_);
  credits_ = std::min(credits_ + std::max<int64_t>(0, steps), std::max<int64_t>(1, cap));
  wake_.notify_all();
}

void SimRunner::set_unlimited(bool unlimited) {
  std::lock_guard lock(mutex_);
  unlimited_ = unlimited;
  wake_.notify_all();
}

void SimRunner::step_once() {
  std::lock_guard lock(mutex_);
  step_once_ = true;
  wake_.notify_all();
}

void SimRunner::set_auto_hold(double seconds) {
  std::lock_guard lock(mutex_);
  auto_hold_ = std::max(0.0, seconds);
}

std::shared_ptr<const Snapshot> SimRunner::latest() const {
  std::lock_guard lock(mutex_);
  return snapshot_;
}

std::shared_ptr<const Snapshot> SimRunner::wait_for(
    const std::function<bool(const Snapshot&)>& pred, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  published_.wait_for(lock, timeout, [&] { return pred(*snapshot_); });
  return snapshot_;
}

bool SimRunner::has_work_locked() const {
  if (quit_ || !queue_.empty()) return true;
  if (!runnable_ || Clock::now() < hold_until_) return false;
  return step_once_ || (running_ && (unlimited_ || credits_ > 0));
}

void SimRunner::publish(bool filling, const std::string* message) {
  // Built outside the lock: frame() copies every grain, and the UI must never wait for that.
  const auto start = Clock::now();
  auto snap = std::make_shared<Snapshot>();
  if (const Simulation* sim = session_.simulation()) {
    snap->frame = sim->frame();
    snap->has_frame = true;
  }
  snap->status = make_status(session_);
  snap->running = session_.running_config();
  const Config& group_config =
      session_.auto_mode() ? session_.auto_config() : session_.running_config();
  const GroupStats* group = session_.log().group(group_config);
  const std::string key = group_key(group_config);
  const int64_t runs = group ? group->runs : 0;
  if (key != stats_key_ || runs != stats_runs_) {
    // The statistics change once per avalanche: copy them then, not at every frame.
    stats_ = group ? std::make_shared<const GroupStats>(*group) : nullptr;
    stats_key_ = key;
    stats_runs_ = runs;
  }
  snap->stats = stats_;
  snap->total_runs = session_.log().total_recorded();
  snap->filling = filling;
  snap->steps_per_second = step_seconds_ > 0 ? 1.0 / step_seconds_ : 0;
  const double cost = std::chrono::duration<double>(Clock::now() - start).count();
  publish_seconds_ = publish_seconds_ == 0 ? cost : 0.9 * publish_seconds_ + 0.1 * cost;
  snap->publish_seconds = publish_seconds_;
  {
    std::lock_guard lock(mutex_);
    if (message) message_ = *message;
    snap->message = message_;
    snap->commands_done = done_;
    snap->version = snapshot_ ? snapshot_->version + 1 : 1;
    snapshot_ = std::move(snap);
  }
  published_.notify_all();
}

bool SimRunner::take_work(std::vector<std::pair<Command, bool>>& commands, int64_t& budget) {
  budget = 0;
  std::unique_lock lock(mutex_);
  const auto until = std::max(Clock::now() + std::chrono::milliseconds(50), hold_until_);
  wake_.wait_until(lock, until, [&] { return has_work_locked(); });
  if (quit_) return false;
  commands.swap(queue_);
  if (runnable_ && Clock::now() >= hold_until_) {
    if (step_once_) {
      budget = 1;
      step_once_ = false;
    } else if (running_) {
      budget = unlimited_ ? std::numeric_limits<int64_t>::max() : credits_;
    }
  }
  return true;
}

void SimRunner::run_commands(std::vector<std::pair<Command, bool>>& commands, Publication& pub) {
  for (auto& [command, fills] : commands) {
    if (fills) publish(true, nullptr);
    const std::string message = command(session_);
    {
      std::lock_guard lock(mutex_);
      ++done_;
      runnable_ = session_.runnable();
      hold_until_ = {};
    }
    publish(false, &message);
    pub.last = Clock::now();
    pub.dirty = false;
  }
}

void SimRunner::step_chunk(int64_t budget, Publication& pub) {
  // A chunk of about kChunkSeconds, so commands and pauses are seen promptly.
  const int64_t chunk = std::clamp<int64_t>(
      static_cast<int64_t>(kChunkSeconds / std::max(1e-7, step_seconds_)), 1, budget);
  const auto start = Clock::now();
  const int64_t steps = session_.advance(chunk);
  const auto end = Clock::now();
  if (steps > 0) {
    const double per_step = std::chrono::duration<double>(end - start).count() / steps;
    step_seconds_ = 0.8 * step_seconds_ + 0.2 * per_step;
  }

  const bool finished = session_.finished() != nullptr;
  const bool new_verdict = finished && !was_finished_;
  was_finished_ = finished;
  const Phase phase = session_.simulation() ? session_.simulation()->phase() : Phase::kEmpty;
  bool going_idle = false;
  {
    std::lock_guard lock(mutex_);
    if (!unlimited_) credits_ = std::max<int64_t>(0, credits_ - steps);
    runnable_ = session_.runnable();
    // Auto keeps each verdict (and its arch) on screen for a moment before refilling.
    if (new_verdict && session_.auto_mode() && auto_hold_ > 0)
      hold_until_ = end + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(auto_hold_));
    going_idle = !has_work_locked();
  }
  pub.dirty = pub.dirty || steps > 0;
  if (going_idle || phase != pub.phase || new_verdict ||
      end - pub.last >= std::chrono::milliseconds(15)) {
    publish(false, nullptr);
    pub.last = Clock::now();
    pub.phase = phase;
    pub.dirty = false;
  }
}

void SimRunner::loop() {
  Publication pub;
  for (;;) {
    std::vector<std::pair<Command, bool>> commands;
    int64_t budget = 0;
    if (!take_work(commands, budget)) return;
    run_commands(commands, pub);
    // After a command, look at the new state (and the wait predicate) before stepping it.
    if (!commands.empty()) budget = 0;
    if (budget > 0) {
      step_chunk(budget, pub);
      continue;
    }
    {
      std::lock_guard lock(mutex_);
      runnable_ = session_.runnable();
    }
    // Going idle: the UI must see where the last chunk stopped.
    if (pub.dirty) {
      publish(false, nullptr);
      pub.last = Clock::now();
      pub.dirty = false;
    }
  }
}

}  // namespace clogbox::viewer
