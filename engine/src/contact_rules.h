// The contact rules of older Box2D releases that clogbox emulates in Box2D 2.4
// (Config::reference_face, Config::block_solver_limit), as the one listener a Box2D world takes.
#pragma once

#include <box2d/box2d.h>

#include <memory>
#include <vector>

namespace clogbox {

class ContactRules : public b2ContactListener {
 public:
  void add(std::unique_ptr<b2ContactListener> rule) { rules_.push_back(std::move(rule)); }
  bool empty() const { return rules_.empty(); }

  // In the order added: the face a contact is built on comes before how its points are solved.
  // A rule that leaves the contact unsolved ends the chain.
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override {
    for (const auto& rule : rules_) {
      rule->PreSolve(contact, old_manifold);
      if (!contact->IsEnabled()) return;
    }
  }

  // The rule of type R, if it was added (for tests and diagnostics).
  template <typename R>
  const R* find() const {
    for (const auto& rule : rules_)
      if (const R* r = dynamic_cast<const R*>(rule.get())) return r;
    return nullptr;
  }

 private:
  std::vector<std::unique_ptr<b2ContactListener>> rules_;
};

}  // namespace clogbox
