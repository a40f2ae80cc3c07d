// The viewer's silo and what the controls do to it: New fill, Open, Step, Reset and Auto (refill,
// settle, open, clog, record, repeat). Single-threaded and free of GL/ImGui, so the tests drive it
// directly; the SimRunner runs one on its own thread for the window.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "avalanche_log.h"
#include "clogbox/config.h"
#include "clogbox/replay.h"
#include "clogbox/simulation.h"

namespace clogbox::viewer {

class Session {
 public:
  // `config` must validate; nothing is placed until new_fill().
  explicit Session(const Config& config);
  ~Session();

  // Commands. Each returns "" when done, or says why it was refused (the state is then unchanged).
  // A new silo of `config` from the next run seed of (config.seed, shape): the grains are placed
  // and start to settle with the aperture closed.
  std::string new_fill(const Config& config);
  // Opens the aperture. `draft` carries the discharge-only values (aperture, clog timeout): when
  // the silo has settled and they differ, the settled packing is discharged with them (SPEC: the
  // packing does not depend on D).
  std::string open_aperture(const Config& draft);
  // Unclog protocol, after a clog: removes the grains in line of sight of the aperture, reinjects
  // them at the top and starts the next avalanche of the same fill (Simulation::perturb()).
  // Refused unless the silo is clogged under the unclog protocol with its sequence not done.
  std::string perturb();
  // --replay: the silo of `target` at the start of its avalanche (rebuilt from its seed, through
  // the fill's earlier avalanches), to be stepped like any other; once it ends, replay_verdict()
  // compares it with the journal line. Auto is switched off. Any other silo ends the replay.
  std::string start_replay(const ReplayTarget& target);
  const std::optional<ReplayTarget>& replay() const { return replay_; }
  // The comparison with the journal line, once the replayed avalanche has ended.
  std::optional<ReplayVerdict> replay_verdict() const;
  // Whether perturb() would be accepted now (the P key and the button).
  bool can_perturb() const;
  // Drops the silo and the recorded avalanches; the run index starts again at 0.
  void reset();
  // Auto: avalanche after avalanche with `config`. Starts a fill when there is nothing to run.
  // Under the unclog protocol a clog is perturbed (after the runner's hold, which shows the
  // line-of-sight grains) until the fill's sequence is done; then a new fill.
  std::string set_auto(bool on, const Config& config);
  bool auto_mode() const { return auto_; }
  // Opens the aperture by itself as soon as the silo has settled (--auto-open), Auto or not.
  void set_open_when_settled(bool on) { open_when_settled_ = on; }
  bool open_when_settled() const { return open_when_settled_; }
  const Config& auto_config() const { return auto_config_; }

  // Up to `max_steps` time steps. Stops early at a phase change that needs the user (settled,
  // or a final phase) unless Auto handles it. Returns the steps taken.
  int64_t advance(int64_t max_steps);
  // True when advance() would do something.
  bool runnable() const;

  const Simulation* simulation() const { return sim_.get(); }
  const Config& running_config() const { return config_; }
  int64_t run_index() const { return run_index_; }
  uint64_t run_seed() const { return run_seed_; }
  // The last final run's result, once there is one for the current silo.
  const RunResult* finished() const { return recorded_ ? &sim_->result() : nullptr; }
  // The most recent verdict of any silo (survives Auto's refill) and its configuration.
  const std::optional<RunResult>& last_result() const { return last_result_; }
  const Config& last_config() const { return last_config_; }
  // Whether the current run follows the protocol (opened after settling), so it is recorded.
  bool protocol_run() const { return opened_settled_; }
  const AvalancheLog& log() const { return log_; }
  // Grains per second over the last second of discharge (over the discharge so far when shorter).
  double recent_flow_rate() const;
  static constexpr double kFlowWindow = 1.0;  // s of simulated time

 private:
  void record_if_final();
  void note_passes();
  std::string fill_key(const Config& config) const;

  Config config_;
  std::unique_ptr<Simulation> sim_;
  int64_t run_index_ = -1;
  uint64_t run_seed_ = 0;
  std::map<std::string, int64_t> next_index_;  // per fill signature: the batch's run indices
  bool auto_ = false;
  bool open_when_settled_ = false;
  Config auto_config_;
  bool opened_settled_ = false;
  bool recorded_ = false;
  AvalancheLog log_;
  std::deque<std::pair<double, int>> passes_;
  std::optional<RunResult> last_result_;
  std::optional<ReplayTarget> replay_;
  Config last_config_;  // (time, passed) at each change of `passed`
};

}  // namespace clogbox::viewer
