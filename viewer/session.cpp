#include "session.h"

#include <algorithm>
#include <stdexcept>

#include "clogbox/protocol.h"

namespace clogbox::viewer {

Session::Session(const Config& config) : config_(config), auto_config_(config) {
  if (!validate(config).empty())
    throw std::invalid_argument("invalid configuration: " + format_errors(validate(config)));
}

Session::~Session() = default;

std::string Session::fill_key(const Config& c) const {
  // The run index sequence belongs to the packings, which do not depend on the discharge values.
  Config packing_only = c;
  packing_only.aperture = 0;
  packing_only.clog_timeout = 0;
  return group_key(packing_only) + "|seed=" + std::to_string(c.seed);
}

std::string Session::new_fill(const Config& config) {
  if (auto errors = validate(config); !errors.empty()) return format_errors(errors);
  replay_.reset();
  config_ = config;
  run_index_ = next_index_[fill_key(config)]++;
  // The same seed a batch gives run `run_index_`, so a viewer avalanche can be found again there.
  run_seed_ = derive_run_seed(config.seed, config.shape, run_index_);
  sim_ = std::make_unique<Simulation>(config_, run_seed_);
  sim_->fill();
  opened_settled_ = false;
  recorded_ = false;
  passes_.clear();
  return "";
}

std::string Session::open_aperture(const Config& draft) {
  if (!sim_) return "no silo yet: press New fill first";
  const Phase phase = sim_->phase();
  if (phase != Phase::kSettled && phase != Phase::kSettling)
    return std::string("cannot open while ") + phase_name(phase) + ": press New fill";
  const bool discharge_changed =
      draft.aperture != config_.aperture || draft.clog_timeout != config_.clog_timeout;
  if (phase == Phase::kSettled && discharge_changed) {
    Config next = config_;
    next.aperture = draft.aperture;
    next.clog_timeout = draft.clog_timeout;
    next.max_discharge_time = std::max(next.max_discharge_time, next.clog_timeout);
    if (auto errors = validate(next); !errors.empty()) return format_errors(errors);
    // Same packing, new discharge values: exactly the avalanche a fresh silo of `next` would give.
    const Packing packing = sim_->packing();
    auto fresh = std::make_unique<Simulation>(next, run_seed_);
    fresh->load(packing);
    sim_ = std::move(fresh);
    config_ = next;
  }
  opened_settled_ = sim_->phase() == Phase::kSettled;
  sim_->open_aperture();
  passes_.clear();
  passes_.emplace_back(sim_->time(), sim_->passed());
  return "";
}

std::string Session::start_replay(const ReplayTarget& target) {
  if (auto errors = validate(target.config); !errors.empty()) return format_errors(errors);
  auto_ = false;
  config_ = target.config;
  run_index_ = target.record.run;
  run_seed_ = target.seed;
  sim_ = begin_replay(target.config, target.seed, target.avalanche).sim;
  replay_ = target;
  // The batch recorded this avalanche, so the viewer does too (its statistics show it).
  opened_settled_ = true;
  recorded_ = false;
  passes_.clear();
  passes_.emplace_back(sim_->time(), sim_->passed());
  return "";
}

std::optional<ReplayVerdict> Session::replay_verdict() const {
  if (!replay_ || !sim_ || !phase_is_final(sim_->phase())) return std::nullopt;
  return compare_replay(*replay_, replay_result(*sim_));
}

bool Session::can_perturb() const {
  return sim_ && protocol_info(config_.protocol).avalanche_sequence &&
         sim_->phase() == Phase::kClogged && !sim_->sequence_done();
}

std::string Session::perturb() {
  if (!sim_) return "no silo yet: press New fill first";
  if (!protocol_info(config_.protocol).avalanche_sequence)
    return std::string("perturb: only in a protocol of avalanche sequences (unclog), not ") +
           protocol_name(config_.protocol);
  if (sim_->phase() != Phase::kClogged)
    return std::string("perturb: only after a clog (now ") + phase_name(sim_->phase()) + ")";
  if (sim_->sequence_done())
    return "perturb: this fill's sequence of " + std::to_string(config_.avalanches) +
           " avalanches is done: press New fill";
  // Record the clog first (a no-op when advance() already did), so no avalanche is lost.
  record_if_final();
  replay_.reset();  // the next avalanche is the viewer's own, not the journal's
  sim_->perturb();
  recorded_ = false;  // the next avalanche gets its own verdict
  passes_.clear();
  passes_.emplace_back(sim_->time(), sim_->passed());
  return "";
}

void Session::reset() {
  sim_.reset();
  replay_.reset();
  auto_ = false;
  run_index_ = -1;
  run_seed_ = 0;
  next_index_.clear();
  opened_settled_ = recorded_ = false;
  log_.clear();
  passes_.clear();
  last_result_.reset();
}

std::string Session::set_auto(bool on, const Config& config) {
  if (!on) {
    auto_ = false;
    return "";
  }
  if (auto errors = validate(config); !errors.empty()) return format_errors(errors);
  auto_config_ = config;
  auto_ = true;
  // Start from a fresh silo unless the current one is a protocol run of this very configuration.
  const bool current_fits = sim_ && !phase_is_final(sim_->phase()) &&
                            group_key(config_) == group_key(config) &&
                            (sim_->phase() != Phase::kDischarging || opened_settled_);
  if (!current_fits) return new_fill(config);
  return "";
}

bool Session::runnable() const {
  if (!sim_) return false;
  const Phase p = sim_->phase();
  if (auto_) return true;
  if (p == Phase::kSettled) return open_when_settled_;
  return p == Phase::kSettling || p == Phase::kDischarging || p == Phase::kTapping;
}

void Session::note_passes() {
  const int passed = sim_->passed();
  if (passes_.empty() || passes_.back().second != passed)
    passes_.emplace_back(sim_->time(), passed);
  // Keep one sample older than the window so the rate covers the whole window.
  while (passes_.size() > 2 && passes_[1].first < sim_->time() - kFlowWindow) passes_.pop_front();
}

double Session::recent_flow_rate() const {
  if (!sim_ || passes_.empty()) return 0;
  const double now = sim_->time();
  const double start = std::max(0.0, now - kFlowWindow);
  int before = passes_.front().second;
  for (const auto& [t, n] : passes_)
    if (t <= start) before = n;
  const double span = now - start;
  return span > 0 ? (sim_->passed() - before) / span : 0;
}

void Session::record_if_final() {
  if (!sim_ || recorded_ || !phase_is_final(sim_->phase())) return;
  recorded_ = true;
  // Unsettled fills are runs too (never silently dropped); discharges opened before settling
  // are not the protocol and stay out of the statistics.
  if (opened_settled_ || sim_->phase() == Phase::kUnsettled) log_.record(config_, sim_->result());
  last_result_ = sim_->result();
  last_config_ = config_;
}

int64_t Session::advance(int64_t max_steps) {
  int64_t steps = 0;
  while (sim_ && steps < max_steps) {
    const Phase phase = sim_->phase();
    if (phase_is_final(phase)) {
      // A verdict ends the call, so the front end can show the clog before Auto moves on.
      if (!recorded_) {
        record_if_final();
        break;
      }
      if (!auto_) break;
      // Unclog: the same silo goes on (perturbed) until its sequence is done.
      if (can_perturb()) {
        if (!perturb().empty()) break;
        continue;
      }
      if (!new_fill(auto_config_).empty()) break;
      continue;
    }
    if (phase == Phase::kSettled) {
      if (!auto_ && !open_when_settled_) break;
      if (!open_aperture(auto_ ? auto_config_ : config_).empty()) break;
      continue;
    }
    sim_->step();
    ++steps;
    if (sim_->phase() == Phase::kDischarging) note_passes();
  }
  if (sim_) record_if_final();
  return steps;
}

}  // namespace clogbox::viewer
