// The list of avalanche protocols (clogbox/protocol.h) and the rules each runs with.
#include <stdexcept>

#include "clogbox/protocol.h"
#include "protocol_rules.h"

namespace clogbox {

const std::vector<ProtocolInfo>& protocols() {
  static const std::vector<ProtocolInfo> list = {
      {Protocol::kRefill,
       "refill",
       "every avalanche from a new fill of the silo (the paper's protocol)",
       {},
       /*avalanche_sequence=*/false,
       /*grains_leave=*/true,
       /*moving_silo=*/false},
      {Protocol::kUnclog,
       "unclog",
       "after a clog, the grains in line of sight of the aperture are reinjected at the top and "
       "the discharge goes on: several avalanches per fill",
       {"avalanches"},
       /*avalanche_sequence=*/true,
       /*grains_leave=*/false,
       /*moving_silo=*/false},
      {Protocol::kTap,
       "tap",
       "the settled packing is tapped (vertical half-sine pulses of the silo) before opening",
       {"taps", "tap-intensity", "tap-duration"},
       /*avalanche_sequence=*/false,
       /*grains_leave=*/true,
       /*moving_silo=*/true},
  };
  return list;
}

const ProtocolInfo& protocol_info(Protocol protocol) {
  for (const ProtocolInfo& p : protocols())
    if (p.id == protocol) return p;
  throw std::logic_error("protocol without an entry in protocols()");
}

std::string protocol_names_joined() {
  std::string out;
  for (const ProtocolInfo& p : protocols()) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

std::unique_ptr<ProtocolRules> make_protocol_rules(const Config& config, uint64_t seed) {
  switch (config.protocol) {
    case Protocol::kUnclog:
      return make_unclog_rules(seed);
    case Protocol::kTap:
      return make_tap_rules(config);
    case Protocol::kRefill:
      break;
  }
  return make_refill_rules();
}

}  // namespace clogbox
