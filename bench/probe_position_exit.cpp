// Where Box2D 2.1's position solver and Box2D 2.4's would part, measured in the silo.
//
// Each step, Box2D runs up to `position-iterations` passes of its position solver over an island
// and stops after the first pass in which no contact was deeper than a tolerance: 3 linear slops
// from 2.2.1 on (2.4 included), 1.5 in 2.1. The loop is inside Box2D's island solver, with no
// callback, so the old tolerance cannot be emulated from outside the library. What can be seen
// from outside is how deep the island's deepest contact is after the step, which tells in which
// steps the two tolerances could lead to different passes:
//   - deeper than 3 slops: Box2D 2.4 did not stop early either (it ran every pass, or the deepest
//     contact is one the passes could not lift): both releases run the same passes;
//   - between 3 and 1.5 slops: 2.4 may have stopped where 2.1 would have gone on;
//   - shallower than 1.5 slops: 2.1 would stop after at most one more pass than 2.4, a pass that
//     corrects contacts by at most 0.1 slop (Baumgarte's 0.2 of what exceeds one slop).
// Box2D's linear slop is 0.005 length units, and d is one unit here: 0.005 d.
//
// It runs the batch's avalanches (the same seeds: derive_run_seed) in the paper's silo with the
// default physics, stepped with bare Box2D calls (bare_silo.h) so that the world can be read after
// every step, and checks that each took the engine's number of steps: the same avalanche.
//
// Usage: clogbox_probe_position_exit [SHAPES [D [RUNS]]]   (default: disk,square,heptagon 4.5 2)
#include <box2d/box2d.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bare_silo.h"
#include "clogbox/batch.h"
#include "clogbox/config.h"
#include "clogbox/config_io.h"
#include "clogbox/simulation.h"
#include "position_tolerance.h"  // deepest_solved_contact: the knob's own measure

using namespace clogbox;

namespace {

double percentile(std::vector<float> v, double q) {
  if (v.empty()) return 0;
  const size_t k = size_t(q * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<Shape> shapes = parse_shape_list(argc > 1 ? argv[1] : "disk,square,heptagon");
    Config base;  // the paper's silo and parameters: clogbox's defaults
    const std::optional<double> aperture = parse_double(argc > 2 ? argv[2] : "4.5");
    if (!aperture) throw std::invalid_argument(std::string("D '") + argv[2] + "' is not a number");
    base.aperture = *aperture;
    const std::optional<int64_t> runs = parse_int(argc > 3 ? argv[3] : "2");
    if (!runs || *runs < 1 || *runs > 1000)
      throw std::invalid_argument(std::string("RUNS '") + argv[3] + "'; allowed: 1 to 1000");
    for (Shape shape : shapes) {
      Config c = base;
      c.shape = shape;
      if (const auto errors = validate(c); !errors.empty())
        throw std::invalid_argument(format_errors(errors));
    }
    std::printf(
        "deepest solved contact after each step of the discharge, in linear slops "
        "(0.005 d); share of steps by band\n");
    std::printf("%-9s %4s %4s %6s %7s %7s %7s %7s %9s %9s %9s\n", "shape", "D", "run", "steps",
                "engine", "p10", "p50", "p90", ">=-1.5", "-3..-1.5", "<-3");
    for (Shape shape : shapes)
      for (int64_t run = 0; run < *runs; ++run) {
        Config c = base;
        c.shape = shape;
        const uint64_t seed = derive_run_seed(c.seed, shape, run);
        const Packing packing = settle_packing(c, seed);
        const int64_t engine_steps = discharge_packing(c, packing, seed).discharge_steps;
        std::vector<float> deepest;
        const int64_t steps = bench::bare_discharge(
            c, packing, [&](b2World& world) { deepest.push_back(deepest_solved_contact(world)); });
        int64_t shallow = 0, band = 0, deep = 0;
        for (float s : deepest) {
          if (s >= -1.5f)
            ++shallow;
          else if (s >= -3.0f)
            ++band;
          else
            ++deep;
        }
        const double n = double(deepest.size());
        std::printf("%-9s %4.1f %4d %6lld %7s %7.2f %7.2f %7.2f %9.3f %9.3f %9.3f\n",
                    shape_name(shape).c_str(), c.aperture, static_cast<int>(run),
                    static_cast<long long>(steps), steps == engine_steps ? "same" : "DIFFERS",
                    percentile(deepest, 0.1), percentile(deepest, 0.5), percentile(deepest, 0.9),
                    shallow / n, band / n, deep / n);
        std::fflush(stdout);
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "clogbox_probe_position_exit: %s\nusage: clogbox_probe_position_exit "
                 "[SHAPES [D [RUNS]]]\n",
                 e.what());
    return 2;
  }
  return 0;
}
