#include "contact_graph.h"

#include <algorithm>

#include "touching_contacts.h"

namespace clogbox {

std::vector<int> contact_counts(const SiloWorld& silo, int grains) {
  std::vector<int> count(grains, 0);
  for_each_touching_contact(silo, [&](const b2Contact&, const b2Fixture& fa, const b2Fixture& fb) {
    for (const b2Fixture* f : {&fa, &fb}) {
      const int id = SiloWorld::grain_id(f->GetBody());
      if (id >= 0 && id < grains) ++count[id];
    }
  });
  return count;
}

Arch arch_of(const SiloWorld& silo, const std::vector<b2Body*>& bodies,
             const std::vector<char>& passed) {
  // Nodes are the grains still in the silo, numbered densely; node_id maps back to grain ids.
  std::vector<int> node_of(bodies.size(), -1), grain_of;
  ContactGraph g;
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (!bodies[i] || passed[i]) continue;
    node_of[i] = int(grain_of.size());
    grain_of.push_back(int(i));
    g.x.push_back(bodies[i]->GetPosition().x);
    g.y.push_back(bodies[i]->GetPosition().y);
  }
  const size_t n = grain_of.size();
  g.neighbours.assign(n, {});
  g.touches_base_left.assign(n, false);
  g.touches_base_right.assign(n, false);
  for_each_touching_contact(
      silo, [&](const b2Contact&, const b2Fixture& a_fixture, const b2Fixture& b_fixture) {
        const b2Fixture* fa = &a_fixture;
        const b2Fixture* fb = &b_fixture;
        const int ga = SiloWorld::grain_id(fa->GetBody()), gb = SiloWorld::grain_id(fb->GetBody());
        const int a = ga >= 0 ? node_of[ga] : -1, b = gb >= 0 ? node_of[gb] : -1;
        if (a >= 0 && b >= 0) {
          g.neighbours[a].push_back(b);
          g.neighbours[b].push_back(a);
          return;
        }
        const int grain = a >= 0 ? a : b;
        if (grain < 0) return;
        const WallPart part = SiloWorld::wall_part(a >= 0 ? fb : fa);
        if (part == WallPart::kBaseLeft) g.touches_base_left[grain] = true;
        if (part == WallPart::kBaseRight) g.touches_base_right[grain] = true;
      });
  // The contact list's order is Box2D's; sort neighbours so ties resolve the same way always.
  for (auto& nb : g.neighbours) std::sort(nb.begin(), nb.end());
  Arch arch = find_arch(g, silo.config().width / 2, silo.box()->GetPosition().y);
  for (int& k : arch.path) k = grain_of[k];
  for (int& k : arch.grains) k = grain_of[k];
  return arch;
}

}  // namespace clogbox
