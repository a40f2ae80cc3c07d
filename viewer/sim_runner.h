// Runs a Session on its own thread so the window never waits for Box2D: the UI posts commands and
// step allowances, the thread steps in short chunks and publishes plain-data Snapshots (a Frame
// copy, the status, the statistics) that the UI reads under a mutex. No GL here.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "avalanche_log.h"
#include "clogbox/frame.h"
#include "session.h"
#include "status.h"

namespace clogbox::viewer {

struct Snapshot {
  uint64_t version = 0;  // increases with every publication
  bool has_frame = false;
  Frame frame;
  Status status;
  Config running;  // the configuration of the silo on screen
  // The statistics of the group being recorded (Auto's configuration, else the silo's).
  std::shared_ptr<const GroupStats> stats;
  int64_t total_runs = 0;       // runs recorded (with verdicts), dropped first avalanches included
  std::string message;          // why the last command was refused ("" when it was done)
  bool filling = false;         // a fill is being placed right now
  double steps_per_second = 0;  // measured simulation throughput
  double publish_seconds = 0;   // what one publication (Frame copy included) costs the thread
  uint64_t commands_done = 0;   // commands executed so far (to wait for one)
};

class SimRunner {
 public:
  using Command = std::function<std::string(Session&)>;

  explicit SimRunner(const Config& config);
  ~SimRunner();  // stops and joins the thread
  SimRunner(const SimRunner&) = delete;
  SimRunner& operator=(const SimRunner&) = delete;

  // Runs `command` on the simulation thread, in order; its message lands in Snapshot::message.
  // Returns the command's sequence number (Snapshot::commands_done reaches it once it ran).
  // `fills`: the command places a new silo (can take a moment): the UI says "filling" meanwhile.
  uint64_t post(Command command, bool fills = false);

  // Stepping. Paused: nothing advances except step_once(). Running: the thread consumes the steps
  // granted by grant() (at most `cap` outstanding, so a slow simulation never builds a backlog),
  // or steps as fast as it can when unlimited.
  void set_running(bool running);
  bool running() const { return running_; }
  void grant(int64_t steps, int64_t cap);
  void set_unlimited(bool unlimited);
  void step_once();
  // How long Auto keeps a verdict on screen before the next fill (0 = no pause).
  void set_auto_hold(double seconds);

  std::shared_ptr<const Snapshot> latest() const;
  // Blocks until a snapshot satisfies `pred` or `timeout` passes (tests, --exit-after-clog).
  std::shared_ptr<const Snapshot> wait_for(const std::function<bool(const Snapshot&)>& pred,
                                           std::chrono::milliseconds timeout) const;

  // Wall-clock budget of one stepping chunk: the thread re-checks commands at least this often.
  static constexpr double kChunkSeconds = 0.01;

 private:
  void loop();
  // The loop's parts: wait for work and take it (false: quit), run the queued commands, step one
  // chunk of at most `budget` steps. Each publishes what the UI must see.
  struct Publication {
    std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
    Phase phase = Phase::kEmpty;
    bool dirty = false;  // stepped since the last publication
  };
  bool take_work(std::vector<std::pair<Command, bool>>& commands, int64_t& budget);
  void run_commands(std::vector<std::pair<Command, bool>>& commands, Publication& pub);
  void step_chunk(int64_t budget, Publication& pub);
  void publish(bool filling, const std::string* message);
  bool has_work_locked() const;

  Session session_;  // touched only by the thread (and the constructor)
  std::thread thread_;
  mutable std::mutex mutex_;
  mutable std::condition_variable wake_;       // commands, grants, quit
  mutable std::condition_variable published_;  // a new snapshot
  std::vector<std::pair<Command, bool>> queue_;
  uint64_t posted_ = 0, done_ = 0;
  int64_t credits_ = 0;
  bool unlimited_ = false;
  std::atomic<bool> running_{false};
  bool step_once_ = false;
  bool quit_ = false;
  double auto_hold_ = 0.75;
  bool runnable_ = false;  // session_.runnable(), cached for the wait predicate
  std::chrono::steady_clock::time_point hold_until_{};
  std::shared_ptr<const Snapshot> snapshot_;
  std::shared_ptr<const GroupStats> stats_;
  std::string stats_key_;
  int64_t stats_runs_ = -1;
  bool was_finished_ = false;
  std::string message_;
  double step_seconds_ = 0.005;  // running estimate of one step's cost
  double publish_seconds_ = 0;   // running estimate of one publication's cost
};

}  // namespace clogbox::viewer
