#include "fill.h"

#include <algorithm>
#include <cmath>

#include "random.h"

namespace clogbox {

namespace {

constexpr int kMaxTriesPerGrain = 2000;

// Uniform grid of cells at least one circumdiameter wide: two grains can only overlap if their
// cells are neighbours. Rows are added as the fill climbs above the box.
class Grid {
 public:
  Grid(double width, double cell) : cell_(cell), cols_(std::max(1, int(std::ceil(width / cell)))) {}
  void insert(int id, double x, double y) { cell_ref(col(x), row(y)).push_back(id); }
  template <typename F>
  bool any_near(double x, double y, F&& overlaps) {
    const int c = col(x), r = row(y);
    for (int rr = std::max(0, r - 1); rr <= r + 1; ++rr)
      for (int cc = std::max(0, c - 1); cc <= std::min(cols_ - 1, c + 1); ++cc) {
        if (rr >= int(rows_.size())) continue;
        for (int id : rows_[rr][cc])
          if (overlaps(id)) return true;
      }
    return false;
  }

 private:
  int col(double x) const { return std::clamp(int(std::floor(x / cell_)), 0, cols_ - 1); }
  int row(double y) const { return std::max(0, int(std::floor(y / cell_))); }
  std::vector<int>& cell_ref(int c, int r) {
    while (int(rows_.size()) <= r) rows_.emplace_back(cols_);
    return rows_[r][c];
  }
  double cell_;
  int cols_;
  std::vector<std::vector<std::vector<int>>> rows_;
};

}  // namespace

FillResult random_fill(const Config& config, const GrainShape& shape, uint64_t seed) {
  const GrainGeometry& geometry = shape.geometry();
  if (config.fill == FillMode::kLayers) {
    // Each layer is its own random fill of a short band, from its own stream of the run's seed.
    Config band = config;
    band.fill = FillMode::kBox;
    band.height = kLayerHeight;
    const int per_layer =
        std::max(1, int(kLayerCoverage * config.width * kLayerHeight / geometry.area));
    FillResult all;
    for (int k = 0; int(all.grains.size()) < config.grains; ++k) {
      band.grains = std::min(per_layer, config.grains - int(all.grains.size()));
      const FillResult layer = random_fill(band, shape, seed ^ (0x9E3779B97F4A7C15ull * (k + 1)));
      all.layer_start.push_back(int(all.grains.size()));
      all.grains.insert(all.grains.end(), layer.grains.begin(), layer.grains.end());
      all.attempts += layer.attempts;
      all.fill_height = std::max(all.fill_height, layer.fill_height);
    }
    // Walls tall enough for the last layer over a loose pile (40% packing: looser than any
    // settled pile), so that no grain is ever dropped above the walls.
    const double pile = config.grains * geometry.area / (0.4 * config.width);
    all.wall_top = std::max(config.height, pile + kLayerHeight + 2.0);
    return all;
  }
  Rng rng(seed);
  FillResult result;
  result.grains.reserve(config.grains);
  const double R = geometry.circumradius;
  // The walls carry Box2D's skin (Config::polygon_skin) and so may the grain: keep both clear of
  // each other so that nothing starts in contact with a wall. The skin as the float Box2D holds,
  // so the stock 0.01 gives exactly the margin it always did.
  const double margin = double(float(config.polygon_skin)) + shape.skin() + 1e-3;
  const double reach = 2 * R + 2 * margin;  // beyond this centre distance nothing can overlap
  const double W = config.width;
  Grid grid(W, reach);
  auto overlaps = [&](const Placement& p, int other) {
    const Placement& q = result.grains[other];
    const double dx = p.x - q.x, dy = p.y - q.y;
    return dx * dx + dy * dy < reach * reach && shape.overlaps(p, q);
  };

  constexpr double kTwoPi = 6.283185307179586;
  // The column fill draws from twice the silo's height (its walls reach that high).
  const double fill_top = config.fill == FillMode::kColumn ? 2 * config.height : config.height;
  double band_low = 0, band_high = fill_top;
  const double band_step = std::max(5.0, config.height / 10);
  double top = 0;
  while (int(result.grains.size()) < config.grains) {
    bool placed = false;
    for (int t = 0; t < kMaxTriesPerGrain && !placed; ++t) {
      ++result.attempts;
      // Draw in the float precision Box2D will use, so the placement tested is the one simulated.
      Placement p{float(rng.uniform(0, W)), float(rng.uniform(band_low, band_high)),
                  float(rng.uniform(0, kTwoPi))};
      if (!shape.inside_box(p, W, margin)) continue;
      if (grid.any_near(p.x, p.y, [&](int other) { return overlaps(p, other); })) continue;
      grid.insert(int(result.grains.size()), p.x, p.y);
      result.grains.push_back(p);
      top = std::max(top, double(p.y) + R);
      placed = true;
    }
    if (!placed) {  // this band is full: open the next one above it
      band_low = band_high;
      band_high += band_step;
    }
  }
  result.fill_height = top;
  result.wall_top = std::max(fill_top, top + 1.0);
  return result;
}

}  // namespace clogbox
