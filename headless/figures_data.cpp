#include "figures_data.h"

#include <cmath>
#include <set>

#include "clogbox/number_format.h"

namespace clogbox::cli {

double nearest_aperture(const std::vector<JournalRecord>& records, double target) {
  std::set<double> apertures;
  for (const auto& r : records) apertures.insert(r.aperture);
  double best = target;
  double best_distance = INFINITY;
  for (double d : apertures) {  // ascending, so a tie keeps the smaller D
    const double distance = std::abs(d - target);
    if (distance < best_distance) {
      best = d;
      best_distance = distance;
    }
  }
  return best;
}

std::vector<AvalancheSample> avalanches_of(const std::vector<JournalRecord>& records, Shape shape,
                                           double aperture) {
  std::vector<AvalancheSample> out;
  for (const auto& r : records) {
    if (r.shape != shape || r.aperture != aperture || r.outcome == Outcome::kUnsettled) continue;
    out.push_back({r.s, r.outcome != Outcome::kClogged});
  }
  return out;
}

Figure2Data figure2_data(const std::vector<JournalRecord>& records, double target_aperture) {
  Figure2Data data;
  data.aperture = nearest_aperture(records, target_aperture);
  std::set<Shape> shapes;
  for (const auto& r : records) shapes.insert(r.shape);
  for (Shape shape : all_shapes()) {
    if (!shapes.count(shape)) continue;
    const auto avalanches = avalanches_of(records, shape, data.aperture);
    if (avalanches.empty()) continue;
    data.shapes.push_back(render::make_shape_distribution(shape, avalanches));
  }
  return data;
}

std::string figure2_csv(const Figure2Data& data) {
  std::string out =
      "shape,aperture,bin_low,bin_high,s,count,density,fit_density,tail_s_min,tail_scale,"
      "tail_scale_error,avalanches\n";
  for (const auto& d : data.shapes) {
    const std::string tail = d.tail.ok ? std::to_string(d.tail.s_min) + "," +
                                             format_double(d.tail.scale) + "," +
                                             format_double(d.tail.scale_error)
                                       : ",,";
    for (const auto& b : d.bins) {
      if (b.count == 0) continue;
      const bool fitted = d.tail.ok && b.centre >= d.tail.s_min;
      out += shape_name(d.shape) + "," + format_double(data.aperture) + "," + format_double(b.low) +
             "," + format_double(b.high) + "," + format_double(b.centre) + "," +
             std::to_string(b.count) + "," + format_double(b.density) + "," +
             (fitted ? format_double(d.tail.density(b.centre)) : "") + "," + tail + "," +
             std::to_string(d.avalanches) + "\n";
    }
  }
  return out;
}

std::vector<render::ShapeSweep> figure3_data(const std::vector<GroupStatistics>& groups) {
  std::vector<render::ShapeSweep> sweeps;
  for (const auto& g : groups) {  // in key order: shape, then D
    if (sweeps.empty() || sweeps.back().shape != g.shape) sweeps.push_back({g.shape, {}});
    sweeps.back().points.push_back({g.aperture, g.summary.jamming});
  }
  return sweeps;
}

std::string figure3_csv(const std::vector<render::ShapeSweep>& sweeps, const std::vector<int>& ns) {
  std::string out = "D,shape,N,J,low,high,n\n";
  for (int n : ns)
    for (const auto& sh : sweeps)
      for (const auto& pt : sh.points) {
        const auto it = pt.jamming.find(n);
        if (it == pt.jamming.end() || it->second.trials == 0) continue;
        const Proportion& j = it->second;
        out += format_double(pt.aperture) + "," + shape_name(sh.shape) + "," + std::to_string(n) +
               "," + format_double(j.value) + "," + format_double(j.low) + "," +
               format_double(j.high) + "," + std::to_string(j.trials) + "\n";
      }
  return out;
}

}  // namespace clogbox::cli
