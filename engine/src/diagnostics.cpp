#include "diagnostics.h"

#include <cmath>
#include <complex>
#include <set>

#include "touching_contacts.h"

namespace clogbox {

double bond_order(const std::vector<Bond>& bonds, double width, double surface) {
  std::complex<double> sum = 0;
  int n = 0;
  for (const Bond& bond : bonds) {
    const double mx = 0.5 * (bond.a.x + bond.b.x), my = 0.5 * (bond.a.y + bond.b.y);
    if (mx < 2 || mx > width - 2 || my < 2 || my > surface - 3) continue;
    const double phi = std::atan2(bond.b.y - bond.a.y, bond.b.x - bond.a.x);
    sum += std::polar(1.0, 6 * phi);  // 6 phi: a bond and its reverse (phi + pi) count alike
    ++n;
  }
  return n ? std::abs(sum) / n : 0;
}

std::vector<Bond> touching_bonds(const SiloWorld& silo, const std::vector<b2Body*>& bodies,
                                 const std::vector<char>& passed) {
  std::vector<Bond> out;
  auto live = [&](int id) {
    return id >= 0 && size_t(id) < bodies.size() && bodies[id] && !passed[id];
  };
  for_each_touching_contact(silo, [&](const b2Contact&, const b2Fixture& fa, const b2Fixture& fb) {
    const int a = SiloWorld::grain_id(fa.GetBody()), b = SiloWorld::grain_id(fb.GetBody());
    if (!live(a) || !live(b)) return;
    const b2Vec2 pa = bodies[a]->GetPosition(), pb = bodies[b]->GetPosition();
    out.push_back({{pa.x, pa.y}, {pb.x, pb.y}});
  });
  return out;
}

double arch_side_share(const SiloWorld& silo, const std::vector<int>& arch_grains) {
  const std::set<int> in_arch(arch_grains.begin(), arch_grains.end());
  int contacts = 0, sides = 0;
  for_each_touching_contact(
      silo, [&](const b2Contact& c, const b2Fixture& fa, const b2Fixture& fb) {
        const int a = SiloWorld::grain_id(fa.GetBody()), b = SiloWorld::grain_id(fb.GetBody());
        const bool arch_a = in_arch.count(a) > 0, arch_b = in_arch.count(b) > 0;
        bool counted = arch_a && arch_b;
        if (!counted && (arch_a || arch_b)) {  // an arch grain against a wall piece: the base only
          const WallPart part = SiloWorld::wall_part(arch_a ? &fb : &fa);
          counted = part == WallPart::kBaseLeft || part == WallPart::kBaseRight;
        }
        if (!counted) return;
        ++contacts;
        sides += const_cast<b2Contact&>(c).GetManifold()->pointCount == 2;  // 2.4: no const getter
      });
  return contacts ? double(sides) / contacts : 0;
}

AwakeSummary awake_summary(const SiloWorld& silo, const std::vector<b2Body*>& bodies,
                           const std::vector<char>& passed) {
  AwakeSummary s;
  const double base = silo.box()->GetPosition().y, xc = silo.config().width / 2;
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (!bodies[i] || passed[i] || !bodies[i]->IsAwake()) continue;
    const b2Vec2 p = bodies[i]->GetPosition();
    ++s.grains;
    s.height += p.y - base;
    s.distance += std::hypot(p.x - xc, p.y - base);
  }
  if (s.grains) s.height /= s.grains, s.distance /= s.grains;
  return s;
}

}  // namespace clogbox
