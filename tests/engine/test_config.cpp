// validate(): every bad value is rejected with its field named; the defaults are the paper's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "clogbox/config.h"

using namespace clogbox;

namespace {
bool has_error(const Config& c, const std::string& field) {
  for (const ConfigError& e : validate(c))
    if (e.field == field) return true;
  return false;
}
}  // namespace

TEST(Config, DefaultsAreThePapersAndValid) {
  const Config c;
  EXPECT_TRUE(validate(c).empty()) << format_errors(validate(c));
  EXPECT_EQ(c.grains, 2000);
  EXPECT_DOUBLE_EQ(c.width, 20);
  EXPECT_DOUBLE_EQ(c.height, 180);
  EXPECT_DOUBLE_EQ(c.friction, 0.5);
  EXPECT_DOUBLE_EQ(c.restitution, 0.05);
  EXPECT_DOUBLE_EQ(c.density, 0.01);
  EXPECT_DOUBLE_EQ(c.clog_timeout, 5.0);
  EXPECT_EQ(c.velocity_iterations, 20);
  EXPECT_EQ(c.position_iterations, 20);
  // dt = 0.025 sqrt(d/g) = 0.000799 s at d = 1 cm (docs/physics.md, "Integrator").
  EXPECT_NEAR(c.dt(), 0.000799, 1e-6);
  EXPECT_NEAR(c.gravity_units(), 980.0, 1e-9);
}

TEST(Config, ShapeNamesRoundTrip) {
  for (Shape s : all_shapes()) EXPECT_EQ(parse_shape(shape_name(s)), s);
  EXPECT_FALSE(parse_shape("circle").has_value());
  EXPECT_EQ(all_shapes().size(), 7u);
  EXPECT_EQ(parse_criterion("perimeter"), SizeCriterion::kPerimeter);
  EXPECT_FALSE(parse_criterion("mass").has_value());
  EXPECT_EQ(parse_protocol("unclog"), Protocol::kUnclog);
}

TEST(Config, EachBadValueNamesItsField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;
    void (*spoil)(Config&);
  };
  const Case cases[] = {
      {"aperture", [](Config& c) { c.aperture = -1; }},
      {"aperture", [](Config& c) { c.aperture = 0; }},
      {"aperture", [](Config& c) { c.aperture = 19.5; }},  // leaves no base either side
      {"friction", [](Config& c) { c.friction = -0.1; }},
      {"restitution", [](Config& c) { c.restitution = 1.5; }},
      {"grains", [](Config& c) { c.grains = 0; }},
      {"grains", [](Config& c) { c.grains = 150000; }},  // cannot be placed in 20 d x 50 H
      {"width", [](Config& c) { c.width = 0.5; }},
      {"height", [](Config& c) { c.height = -3; }},
      {"density", [](Config& c) { c.density = 0; }},
      {"grain-size", [](Config& c) { c.grain_size = 0; }},
      {"clog-timeout", [](Config& c) { c.clog_timeout = 0; }},
      {"dt-factor", [](Config& c) { c.dt_factor = 2; }},
      {"velocity-iterations", [](Config& c) { c.velocity_iterations = 0; }},
      {"position-iterations", [](Config& c) { c.position_iterations = -1; }},
      {"settle-max-time", [](Config& c) { c.settle_max_time = 0.1; }},  // below settle-min
      {"taps", [](Config& c) { c.taps = -1; }},
  };
  for (const Case& k : cases) {
    Config c;
    k.spoil(c);
    EXPECT_TRUE(has_error(c, k.field)) << k.field << ": " << format_errors(validate(c));
  }
  Config c;
  c.friction = nan;
  EXPECT_TRUE(has_error(c, "friction")) << "NaN must not slip through";
}

TEST(Config, ErrorMessagesNameTheValueAndWhatIsAllowed) {
  Config c;
  c.aperture = -2;
  c.restitution = 3;
  const auto errors = validate(c);
  ASSERT_EQ(errors.size(), 2u);
  const std::string text = format_errors(errors);
  EXPECT_NE(text.find("aperture: -2"), std::string::npos) << text;
  EXPECT_NE(text.find("restitution: 3"), std::string::npos) << text;
  EXPECT_NE(text.find("allowed"), std::string::npos) << text;
}
