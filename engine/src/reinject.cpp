#include "reinject.h"

#include <algorithm>
#include <cmath>

namespace clogbox {

namespace {

class OverlapQuery : public b2QueryCallback {
 public:
  OverlapQuery(const std::vector<const b2Shape*>& shapes, const b2Transform& xf)
      : shapes_(shapes), xf_(xf) {}
  bool ReportFixture(b2Fixture* f) override {
    for (const b2Shape* shape : shapes_)
      if (b2TestOverlap(shape, 0, f->GetShape(), 0, xf_, f->GetBody()->GetTransform())) {
        hit = true;
        return false;
      }
    return true;
  }
  bool hit = false;

 private:
  const std::vector<const b2Shape*>& shapes_;
  const b2Transform& xf_;
};

}  // namespace

b2Body* Reinjector::reinject(SiloWorld& silo, std::vector<b2Body*>& bodies,
                             const std::vector<char>& ignore, int id, Rng& rng) {
  const double R = silo.geometry().circumradius, W = silo.config().width;
  const double margin = 2 * double(float(silo.config().polygon_skin)) + 1e-3;
  double top = 0;  // highest point of any other grain in the silo
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i] && !ignore[i] && int(i) != id)
      top = std::max(top, double(bodies[i]->GetPosition().y) + R);
  if (bodies[id]) silo.remove_grain(bodies[id]);
  bodies[id] = nullptr;
  // Try a band just above the pile, widening upwards; the walls reach wall_top.
  const double y_max = silo.wall_top() - R - margin;
  double low = std::min(top + R + margin, y_max), high = std::min(low + 2 * R, y_max);
  constexpr double kTwoPi = 6.283185307179586;
  const std::vector<const b2Shape*>& shapes = silo.grain_shape().box2d_shapes();
  for (int attempt = 0;; ++attempt) {
    const float x = float(rng.uniform(R + margin, W - R - margin));
    const float y = float(rng.uniform(low, std::max(low, high)));
    const float a = float(rng.uniform(0, kTwoPi));
    b2Transform xf;
    xf.Set(b2Vec2(x, y), a);
    b2AABB box;  // around all of the grain's shapes
    shapes.front()->ComputeAABB(&box, xf, 0);
    for (const b2Shape* shape : shapes) {
      b2AABB part;
      shape->ComputeAABB(&part, xf, 0);
      box.Combine(part);
    }
    OverlapQuery q(shapes, xf);
    silo.world().QueryAABB(&q, box);
    if (!q.hit || attempt > 10000) return bodies[id] = silo.add_grain(id, x, y, a);
    if (attempt % 50 == 49) high = std::min(high + R, y_max);  // crowded: use more height
  }
}

}  // namespace clogbox
