// The config field table, flag-text parsing and JSON config files (config_io.h).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>

#include "clogbox/config_io.h"
#include "clogbox/number_format.h"

using namespace clogbox;

namespace {

Config unusual_config() {
  Config c;
  c.shape = Shape::kHeptagon;
  c.criterion = SizeCriterion::kPerimeter;
  c.grains = 123;
  c.friction = 0.1;  // not exactly representable: must still round-trip
  c.restitution = 1.0 / 3.0;
  c.grain_size = 0.0123;
  c.aperture = 4.25;
  c.protocol = Protocol::kTap;
  c.quiescence_shortcut = true;
  c.taps = 7;
  c.seed = 18446744073709551615ull;
  return c;
}

std::string error_of(const std::string& json) {
  try {
    config_from_json(json, "cfg.json");
  } catch (const ConfigFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ConfigIo, EveryFieldRoundTripsThroughItsText) {
  const Config c = unusual_config();
  for (const auto& f : config_fields()) {
    Config d;
    const std::string text = get_config_field(c, f.name);
    EXPECT_FALSE(set_config_field(d, f.name, text).has_value()) << f.name << " = " << text;
    EXPECT_EQ(get_config_field(d, f.name), text) << f.name;
  }
  EXPECT_TRUE(config_differences(c, c).empty());
  EXPECT_EQ(config_differences(Config{}, c).size(), 11u);
}

TEST(ConfigIo, JsonRoundTripIsExact) {
  const Config c = unusual_config();
  const Config back = config_from_json(config_to_json(c), "x");
  EXPECT_TRUE(config_differences(c, back).empty());
  EXPECT_EQ(back.friction, 0.1);
  EXPECT_EQ(back.restitution, 1.0 / 3.0);
  EXPECT_EQ(back.seed, 18446744073709551615ull);
}

TEST(ConfigIo, JsonKeysAreTheFlagNames) {
  const std::string json = config_to_json(Config{}, -1);
  for (const auto& f : config_fields())
    EXPECT_NE(json.find("\"" + f.name + "\":"), std::string::npos) << f.name;
}

TEST(ConfigIo, AbsentKeysKeepTheBase) {
  Config base;
  base.grains = 77;
  const Config c = config_from_json(R"({"aperture": 2.5})", "x", base);
  EXPECT_EQ(c.grains, 77);
  EXPECT_EQ(c.aperture, 2.5);
}

TEST(ConfigIo, FileErrorsNameTheFileAndKey) {
  EXPECT_NE(error_of(R"({"grains": 10, "colour": "red"})").find("cfg.json: unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"grains": "many"})").find("cfg.json: key 'grains' must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"grains": 2.5})").find("key 'grains' must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"aperture": "wide"})").find("key 'aperture' must be a number"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"seed": -1})").find("key 'seed'"), std::string::npos);
  EXPECT_NE(error_of(R"({"quiescence-shortcut": 1})").find("'quiescence-shortcut' must be true"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"shape": "blob"})").find("unknown shape 'blob'"), std::string::npos);
  EXPECT_NE(error_of(R"({"grains": 10,)").find("cfg.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("cfg.json: must be a JSON object"), std::string::npos);
  EXPECT_EQ(error_of(R"({"grains": 10})"), "");
}

TEST(ConfigIo, MissingFileIsAConfigFileError) {
  EXPECT_THROW(load_config_file("/nonexistent/clogbox.json"), ConfigFileError);
}

TEST(ConfigIo, FlagTextErrorsNameTheValue) {
  Config c;
  auto err = set_config_field(c, "grains", "abc");
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("'abc'"), std::string::npos);
  EXPECT_TRUE(set_config_field(c, "grains", "2.5"));
  EXPECT_TRUE(set_config_field(c, "aperture", "3.5x"));
  EXPECT_TRUE(set_config_field(c, "seed", "-3"));
  EXPECT_TRUE(set_config_field(c, "nonsense", "1"));
  err = set_config_field(c, "shape", "circle");
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("disk"), std::string::npos);  // lists what is allowed
  EXPECT_FALSE(set_config_field(c, "aperture", "+3.5"));
  EXPECT_EQ(c.aperture, 3.5);
}

TEST(ConfigIo, ValidateFieldNamesAreConfigFields) {
  // A configuration wrong everywhere: every field validate() names must have a flag and key.
  Config c;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.grains = 0;
  c.density = c.friction = c.restitution = c.grain_size = c.gravity = nan;
  c.width = c.height = c.aperture = c.dt_factor = nan;
  c.velocity_iterations = c.position_iterations = 0;
  c.clog_timeout = c.settle_speed = c.settle_min_time = c.settle_max_time = nan;
  c.max_discharge_time = c.quiescence_speed = c.quiescence_time = nan;
  c.avalanches = 0;
  c.taps = -1;
  c.tap_intensity = c.tap_duration = nan;
  const auto errors = validate(c);
  EXPECT_GE(errors.size(), 20u);
  for (const auto& e : errors) EXPECT_NE(find_config_field(e.field), nullptr) << e.field;
}

TEST(ConfigIo, PaperPresetIsTheDefaults) {
  const Config c = load_config_file(CLOGBOX_SOURCE_DIR "/assets/presets/paper.json");
  EXPECT_TRUE(config_differences(c, Config{}).empty());
  EXPECT_TRUE(validate(c).empty());
}

TEST(ConfigIo, FormatDoubleIsShortestExact) {
  EXPECT_EQ(format_double(3.5), "3.5");
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(2.0), "2");
  for (double v : {0.1 + 0.2, 1e-300, 6.02214076e23, -0.0, 1.0 / 7.0})
    EXPECT_EQ(*parse_double(format_double(v)), v);
  EXPECT_FALSE(parse_double(""));
  EXPECT_FALSE(parse_double("1.5.2"));
  EXPECT_FALSE(parse_int("12a"));
  EXPECT_FALSE(parse_uint("-1"));
}
