#include "arch_watch.h"

#include <utility>

#include "contact_graph.h"

namespace clogbox {

void ArchWatch::reset() {
  arch_.clear();
  broken_ = 0;
}

void ArchWatch::check(const SiloWorld& silo, const std::vector<b2Body*>& bodies,
                      const std::vector<char>& passed) {
  Arch now = arch_of(silo, bodies, passed);
  if (!arch_.empty() && now.grains.empty()) ++broken_;
  arch_ = std::move(now.grains);
}

}  // namespace clogbox
