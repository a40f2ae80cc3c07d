// Golden avalanches: the state hash (every grain's transform bits and the end step) of fixed
// small-silo avalanches, recorded from this build. The determinism tests compare two runs of one
// binary; these catch a change of the physics itself (a Box2D upgrade, a changed default, a
// reordered fill) that would silently change every study's numbers.
//
// If a change of the physics is intended, print the new values with
//   CLOGBOX_PRINT_GOLDEN=1 build/tests/clogbox_engine_tests --gtest_filter='Golden*'
// and update the table below in the same, reviewed, commit that changes the physics.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "clogbox/simulation.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

struct Golden {
  Shape shape;
  double aperture;
  uint64_t seed;
  uint64_t state_hash;
  int size;
};

// Recorded with the defaults (edge walls, speed settle rule, box fill, Box2D 2.4.1 from Debian 12).
const Golden kGolden[] = {
    {Shape::kDisk, 2.5, 1, 0x84f96735dfdb424dull, 2},
    {Shape::kSquare, 2.5, 2, 0x23cd6ba35c71b842ull, 5},
    {Shape::kHeptagon, 2.5, 3, 0xb7dabf594d16aba4ull, 4},
};

}  // namespace

TEST(Golden, AvalanchesOfTheDefaultPhysicsAreUnchanged) {
  const bool print = std::getenv("CLOGBOX_PRINT_GOLDEN") != nullptr;
  for (const Golden& g : kGolden) {
    const RunResult r = run_avalanche(small_silo(g.shape, g.aperture), g.seed);
    if (print) {
      std::printf("    {Shape(%d), %g, %llu, 0x%016llxull, %d},\n", static_cast<int>(g.shape),
                  g.aperture, static_cast<unsigned long long>(g.seed),
                  static_cast<unsigned long long>(r.state_hash), r.s);
      continue;
    }
    EXPECT_EQ(r.state_hash, g.state_hash)
        << shape_name(g.shape) << " D=" << g.aperture << " seed " << g.seed
        << ": the default physics changed (see the top of this file to update on purpose)";
    EXPECT_EQ(r.s, g.size) << shape_name(g.shape);
  }
}
