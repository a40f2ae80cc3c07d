// The disk of diameter d = 1: the unit of length whatever the size criterion (docs/physics.md,
// "Grains"). Box2D's circle carries no skin: its radius is the grain's.
#include "shapes/disk.h"

namespace clogbox {

namespace {

constexpr double kPi = 3.14159265358979323846;

GrainGeometry disk_geometry() {
  GrainGeometry g;
  g.shape = Shape::kDisk;
  g.round = true;
  g.circumradius = g.inradius = 0.5;
  g.min_width = 1.0;
  g.area = kPi / 4;
  g.perimeter = kPi;
  return g;
}

class Disk final : public GrainShape {
 public:
  Disk() : GrainShape(disk_geometry()) {
    circle_.m_radius = static_cast<float>(geometry().circumradius);
    set_box2d_shapes({&circle_});
  }
  double skin() const override { return 0; }

  bool inside_box(const Placement& p, double width, double margin) const override {
    const double R = geometry().circumradius;
    return p.x >= R + margin && p.x <= width - R - margin && p.y >= R + margin;
  }
  bool overlaps(const Placement& p, const Placement& q) const override {
    const double dx = p.x - q.x, dy = p.y - q.y;
    const double reach = 2 * geometry().circumradius;
    return dx * dx + dy * dy < reach * reach + 1e-6;
  }

 private:
  b2CircleShape circle_;
};

}  // namespace

std::unique_ptr<GrainShape> make_disk(SizeCriterion, float) { return std::make_unique<Disk>(); }

}  // namespace clogbox
