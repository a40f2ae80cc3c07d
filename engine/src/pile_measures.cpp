#include "pile_measures.h"

#include <algorithm>
#include <cmath>

#include "clogbox/simulation.h"
#include "diagnostics.h"

namespace clogbox {

namespace {

template <class F>
void for_each_grain(const Pile& p, F&& f) {
  for (size_t i = 0; i < p.bodies.size(); ++i)
    if (p.bodies[i] && !p.passed[i]) f(*p.bodies[i]);
}

}  // namespace

double max_grain_speed(const Pile& p) {
  const double R = p.silo.geometry().circumradius;
  double m = 0;
  for_each_grain(p, [&](const b2Body& b) {
    m = std::max(
        m, double(b.GetLinearVelocity().Length()) + std::abs(double(b.GetAngularVelocity())) * R);
  });
  return m;
}

double energy_speed(const Pile& p) {
  double sum = 0;
  int n = 0;
  for_each_grain(p, [&](const b2Body& b) {
    const double w = b.GetAngularVelocity();
    sum += double(b.GetLinearVelocity().LengthSquared()) +
           double(b.GetInertia()) / double(b.GetMass()) * w * w;
    ++n;
  });
  return n ? std::sqrt(sum / n) : 0;
}

bool all_asleep(const Pile& p) {
  bool asleep = true;
  for_each_grain(p, [&](const b2Body& b) { asleep = asleep && !b.IsAwake(); });
  return asleep;
}

double pile_packing_fraction(const Pile& p, double width) {
  std::vector<Vec2> centres;
  for_each_grain(p, [&](const b2Body& b) {
    centres.push_back({b.GetPosition().x, b.GetPosition().y});
  });
  return measure_packing_fraction(centres, p.silo.geometry(), width, p.silo.box()->GetPosition().y);
}

double pile_surface_height(const Pile& p) {
  std::vector<double> ys;
  const double base = p.silo.box()->GetPosition().y;
  for_each_grain(p, [&](const b2Body& b) { ys.push_back(b.GetPosition().y - base); });
  if (ys.empty()) return 0;
  std::sort(ys.begin(), ys.end());
  return ys[size_t(0.98 * double(ys.size() - 1))];
}

double pile_packing_order(const Pile& p, double width) {
  std::vector<Bond> bonds = touching_bonds(p.silo, p.bodies, p.passed);
  const double base = p.silo.box()->GetPosition().y;
  for (Bond& b : bonds) b.a.y -= base, b.b.y -= base;
  return bond_order(bonds, width, pile_surface_height(p));
}

}  // namespace clogbox
