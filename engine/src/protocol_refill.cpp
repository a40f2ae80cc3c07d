// The refill protocol (the paper's): one avalanche per fill; grains that pass are removed. Every
// hook keeps ProtocolRules' default.
#include "protocol_rules.h"

namespace clogbox {

namespace {
class RefillRules final : public ProtocolRules {};
}  // namespace

std::unique_ptr<ProtocolRules> make_refill_rules() { return std::make_unique<RefillRules>(); }

}  // namespace clogbox
