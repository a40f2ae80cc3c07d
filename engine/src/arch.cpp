#include "arch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace clogbox {

namespace {

// Path cost compared lexicographically: first the number of grains, then the sum of their heights
// (the "lowest" of equally short paths). Both parts only grow along a path, so Dijkstra applies.
struct Cost {
  int hops = std::numeric_limits<int>::max();
  double height = 0;
  bool operator<(const Cost& o) const { return hops != o.hops ? hops < o.hops : height < o.height; }
};

std::vector<int> shortest_path(const ContactGraph& g) {
  const int n = int(g.x.size());
  std::vector<Cost> best(n);
  std::vector<int> parent(n, -1);
  using Item = std::pair<Cost, int>;
  auto later = [](const Item& a, const Item& b) {
    if (b.first < a.first) return true;
    if (a.first < b.first) return false;
    return a.second > b.second;  // ties by node index: deterministic
  };
  std::priority_queue<Item, std::vector<Item>, decltype(later)> queue(later);
  for (int i = 0; i < n; ++i)
    if (g.touches_base_left[i]) {
      best[i] = {1, g.y[i]};
      queue.push({best[i], i});
    }
  int end = -1;
  while (!queue.empty()) {
    auto [cost, i] = queue.top();
    queue.pop();
    if (best[i] < cost) continue;
    if (g.touches_base_right[i]) {  // the first right grain popped is the best path's end
      end = i;
      break;
    }
    for (int j : g.neighbours[i]) {
      const Cost next{cost.hops + 1, cost.height + g.y[j]};
      if (next < best[j]) {
        best[j] = next;
        parent[j] = i;
        queue.push({next, j});
      }
    }
  }
  std::vector<int> path;
  for (int i = end; i != -1; i = parent[i]) path.push_back(i);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

Arch find_arch(const ContactGraph& g, double aperture_centre_x, double base_y) {
  Arch arch;
  arch.path = shortest_path(g);
  if (arch.path.empty()) return arch;
  const std::vector<int>& p = arch.path;
  // Trim: from the grain nearest the aperture's centre, walk right while x increases and left
  // while x decreases; the arch proper is what is reached.
  int centre = 0;
  for (int k = 1; k < int(p.size()); ++k)
    if (std::abs(g.x[p[k]] - aperture_centre_x) < std::abs(g.x[p[centre]] - aperture_centre_x))
      centre = k;
  int right = centre;
  while (right + 1 < int(p.size()) && g.x[p[right + 1]] >= g.x[p[right]]) ++right;
  int left = centre;
  while (left - 1 >= 0 && g.x[p[left - 1]] <= g.x[p[left]]) --left;
  arch.grains.assign(p.begin() + left, p.begin() + right + 1);

  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
  double sum_y = 0;
  for (int i : arch.grains) {
    lo = std::min(lo, g.x[i]);
    hi = std::max(hi, g.x[i]);
    sum_y += g.y[i];
  }
  arch.span = hi - lo;
  arch.height = sum_y / double(arch.grains.size()) - base_y;
  return arch;
}

}  // namespace clogbox
