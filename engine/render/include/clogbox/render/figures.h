// The paper's Figures 2 and 3 built from statistics, as Plot descriptions (plot.h) that the
// headless program renders to PNG and the viewer draws live, plus the per-shape colours and
// markers every view of the project shares.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/render/plot.h"
#include "clogbox/statistics.h"

namespace clogbox::render {

// Okabe & Ito's colour-blind-safe palette ("Color Universal Design", 2008), one colour per shape:
// disk black, triangle orange, square sky blue, pentagon bluish green, hexagon blue,
// heptagon vermillion, octagon reddish purple (their yellow is too pale on white and is unused).
Color shape_color(Shape shape);
// The shape itself as the marker (a circle for disks, the n-gon otherwise), so the figures stay
// readable in grey scale too.
Marker shape_marker(Shape shape);
// Colour and marker of one shape at the rank-th of the apertures a figure shows it at (0 the
// smallest), for figures whose x axis is not D (a study's arms): rank 0 is the shape's own colour
// and marker, filled; rank 1 the same hollow; ranks 2 and 3 a lighter tint, filled then hollow;
// ranks 4 and 5 a lighter one still. Six apertures of one shape look different; beyond that the
// last tint repeats.
void style_shape_at_aperture(Series& series, Shape shape, int aperture_rank);

// One shape's avalanche size distribution at one aperture, ready to plot.
struct ShapeDistribution {
  Shape shape = Shape::kDisk;
  std::vector<DistributionBin> bins;
  TailFit tail;
  int64_t avalanches = 0;  // all of them, censored included (the normalisation)
};
// Linear bins (width 0: a nice width giving about 40 bins up to the largest size) and the tail
// fit from default_tail_start().
ShapeDistribution make_shape_distribution(Shape shape,
                                          const std::vector<AvalancheSample>& avalanches,
                                          double bin_width = 0);

// Figure 2: normalised n_s against s on a log-linear plot, one marker series per shape (empty bins
// left out) and its fitted exponential tail as a line from s_min to the largest bin; the legend
// gives each tail's decay length s0.
Plot figure2_plot(const std::vector<ShapeDistribution>& shapes, double aperture);

// J_N at one aperture, e.g. {aperture, summary.jamming} from a Summary.
struct SweepPoint {
  double aperture = 0;
  std::map<int, Proportion> jamming;  // N -> J_N
};
struct ShapeSweep {
  Shape shape = Shape::kDisk;
  std::vector<SweepPoint> points;
};

// One panel of Figure 3: J_N(D) for every shape with its 95% Wilson bars. Points without J_N or
// with no avalanche are left out. Markers are spread a little sideways (at most 1.5% of the
// D range) so the bars of the shapes at one D do not hide each other.
Plot jamming_plot(const std::vector<ShapeSweep>& shapes, int n, const std::string& title);
// Figure 3: one jamming_plot per N, titled (a), (b), ...; the legend sits in the first panel.
Figure figure3(const std::vector<ShapeSweep>& shapes, const std::vector<int>& ns = {15, 50});

// "1500" when all counts are equal, "1480–1500" otherwise ("0" for none).
std::string count_range_text(const std::vector<int64_t>& counts);
// The same followed by "avalanche" or "avalanches": "1 avalanche", "8 avalanches", "1–8
// avalanches".
std::string avalanche_count_text(const std::vector<int64_t>& counts);
// N as subscript digits: 15 -> "₁₅".
std::string subscript_number(int n);

}  // namespace clogbox::render
