#include "line_of_sight.h"

namespace clogbox {

namespace {

// Stops at the first grain other than `self` (and other than ignored ones) on the segment.
class Blocker : public b2RayCastCallback {
 public:
  Blocker(int self, const std::vector<char>& ignore) : self_(self), ignore_(ignore) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float) override {
    const int id = SiloWorld::grain_id(fixture->GetBody());
    if (id < 0 || id == self_ || ignore_[id]) return -1.0f;  // walls, itself: look through
    blocked = true;
    return 0.0f;  // one obstacle is enough
  }
  bool blocked = false;

 private:
  int self_;
  const std::vector<char>& ignore_;
};

}  // namespace

std::vector<int> line_of_sight_grains(SiloWorld& silo, const std::vector<b2Body*>& bodies,
                                      const std::vector<char>& ignore) {
  const b2Vec2 target(float(silo.config().width / 2), silo.box()->GetPosition().y);
  std::vector<int> seen;
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (!bodies[i] || ignore[i]) continue;
    const b2Vec2 from = bodies[i]->GetPosition();
    if (b2DistanceSquared(from, target) < 1e-12f) {
      seen.push_back(int(i));
      continue;
    }
    Blocker blocker(int(i), ignore);
    silo.world().RayCast(&blocker, from, target);
    if (!blocker.blocked) seen.push_back(int(i));
  }
  return seen;
}

}  // namespace clogbox
