// The avalanche protocols as one list. Parsing `--protocol`, its error message, the viewer's
// choice and the parameters it shows, the statistics' drop rule and the journal's checks all read
// this list, so a protocol is described once. Its rules during a run are the engine's
// (engine/src/protocol_rules.h, one file per protocol).
#pragma once

#include <string>
#include <vector>

#include "clogbox/config.h"

namespace clogbox {

struct ProtocolInfo {
  Protocol id;
  const char* name;     // the value of --protocol and of the JSON key "protocol"
  const char* summary;  // one line for --help, the viewer's tooltip and the docs
  // Configuration fields (their config_fields() names) that only this protocol reads: the viewer
  // shows them under it, and runs of another protocol are not told apart by them.
  std::vector<std::string> fields;
  // Several avalanches per fill, each started by perturbing the previous clog. The first of each
  // fill starts from a fresh packing, so the statistics leave it out.
  bool avalanche_sequence = false;
  // Every grain that passes leaves the silo: once it opened, s + remaining = N (checked when a
  // journal is read). A protocol that reinjects grains does not conserve them so.
  bool grains_leave = true;
  // The silo is a kinematic body the protocol moves (taps), not a static one.
  bool moving_silo = false;
};

// In enum order: refill (the paper's), unclog, tap.
const std::vector<ProtocolInfo>& protocols();
const ProtocolInfo& protocol_info(Protocol protocol);
std::string protocol_names_joined();  // "refill, unclog, tap" for messages and docs

}  // namespace clogbox
