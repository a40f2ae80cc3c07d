// Study files: what is accepted, what is refused (naming file and key), and the arm settings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "clogbox/study.h"

using namespace clogbox;

namespace {

const char* kGood = R"({
  "description": "d",
  "runs": 12,
  "set": {"grains": 300, "width": 12, "height": 40},
  "sweeps": [{"name": "hept", "shapes": "heptagon", "apertures": "3,4"},
             {"name": "disk", "shapes": "disk", "apertures": "3"}],
  "arms": [{"name": "default"},
           {"name": "walls-box", "set": {"walls": "box", "grains": 200}, "sweeps": ["hept"]}]
})";

std::string with(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    parse_study(text, "s.json");
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Study, ParsesArmsSweepsAndSettings) {
  const StudyPlan p = parse_study(kGood, "s.json");
  EXPECT_EQ(p.runs, 12);
  ASSERT_EQ(p.sweeps.size(), 2u);
  ASSERT_EQ(p.arms.size(), 2u);
  EXPECT_TRUE(p.arms[0].runs_sweep("disk"));
  EXPECT_FALSE(p.arms[1].runs_sweep("disk"));
  const Settings s = arm_settings(p, p.arms[1]);
  ASSERT_EQ(s.size(), 5u);  // the study's three, then the arm's two (the later one wins)
  EXPECT_EQ(s[3], (std::pair<std::string, std::string>{"walls", "box"}));
  EXPECT_EQ(s[4], (std::pair<std::string, std::string>{"grains", "200"}));
  EXPECT_EQ(study_batch_dir("out", p.arms[1], p.sweeps[0]), "out/walls-box/hept");
}

TEST(Study, RefusesBadFilesNamingTheKey) {
  EXPECT_NE(error_of("{").find("s.json: not valid JSON"), std::string::npos);
  const std::string t = kGood;
  auto error_with = [&](const std::string& from, const std::string& to) {
    return error_of(with(t, from, to));
  };
  EXPECT_NE(error_with("\"walls\": \"box\"", "\"walls\": \"wood\"").find("arms[1].set.walls"),
            std::string::npos);
  EXPECT_NE(error_with("\"grains\": 300", "\"grain\": 300").find("unknown config key 'grain'"),
            std::string::npos);
  EXPECT_NE(error_with("\"sweeps\": [\"hept\"]", "\"sweeps\": [\"nope\"]").find("not a sweep"),
            std::string::npos);
  EXPECT_NE(error_with("\"name\": \"walls-box\"", "\"name\": \"default\"").find("appears twice"),
            std::string::npos);
  EXPECT_NE(error_with("\"3,4\"", "\"3,x\"").find("sweeps[0]"), std::string::npos);
  // An arm whose configuration is invalid at a point of its sweeps.
  EXPECT_NE(error_with("\"grains\": 200", "\"grains\": 0").find("arm 'walls-box'"),
            std::string::npos);
  EXPECT_NE(error_with("\"runs\": 12", "\"runs\": 0").find("runs must be"), std::string::npos);
}

TEST(Study, PrecisionIsAnOptionalHalfWidth) {
  EXPECT_EQ(parse_study(kGood, "s.json").precision, 0);  // absent: a fixed number of runs
  EXPECT_EQ(parse_study(with(kGood, "\"runs\": 12", "\"runs\": 12, \"precision\": 0.1"), "s.json")
                .precision,
            0.1);
  for (const std::string bad : {"0", "0.6", "-0.1", "\"0.1\"", "null"})
    EXPECT_NE(error_of(with(kGood, "\"runs\": 12", "\"runs\": 12, \"precision\": " + bad))
                  .find("s.json: precision " + bad + "; allowed: a half-width in (0, 0.5]"),
              std::string::npos)
        << bad;
}

TEST(Study, TheShippedStudiesParse) {
  // Every study file shipped in assets/studies/, whatever its name.
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(CLOGBOX_SOURCE_DIR) + "/assets/studies")) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(load_study_file(entry.path().string())) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 3);
}

TEST(Study, TheTableWidensItsArmColumnForLongNames) {
  // Two rows whose arms are shorter and longer than the usual 16 characters: every line of the
  // table puts the shape column at the same place.
  StudyRow short_arm{"default", {}}, long_arm{"reference-face-hill-climb", {}};
  for (StudyRow* r : {&short_arm, &long_arm}) {
    r->stats.shape = Shape::kHeptagon;
    r->stats.aperture = 4.5;
    r->stats.summary.jamming[15] = Proportion{};
  }
  const std::string table = study_table({short_arm, long_arm}, {15});
  std::vector<size_t> shape_at;
  size_t start = 0;
  while (start < table.size()) {
    const size_t end = table.find('\n', start);
    const std::string line = table.substr(start, end - start);
    shape_at.push_back(line.find(shape_at.empty() ? "shape" : "heptagon"));
    start = end + 1;
  }
  ASSERT_EQ(shape_at.size(), 3u);
  EXPECT_EQ(shape_at[0], std::string("reference-face-hill-climb").size() + 1);
  EXPECT_EQ(shape_at[1], shape_at[0]);
  EXPECT_EQ(shape_at[2], shape_at[0]);
}

TEST(Study, ShiftDifferencesAreWrittenPerArmAndN) {
  // Arm "knob" shifts heptagons by -0.25 [-0.31, -0.17] and squares by -0.05 [-0.09, -0.02] at
  // N = 15, in two sweeps; arm "other" has one point only and so no difference.
  auto shift = [](Shape shape, int n, double value, double down, double up) {
    PairedShift p;
    p.shape = shape;
    p.aperture = 4.5;
    p.n = n;
    p.shift = value;
    p.low = value - down;
    p.high = value + up;
    return p;
  };
  const std::vector<StudyPairing> pairings = {
      {"knob", "default", "hept", {shift(Shape::kHeptagon, 15, -0.25, 0.06, 0.08)}},
      {"knob", "default", "square", {shift(Shape::kSquare, 15, -0.05, 0.04, 0.03)}},
      {"other", "default", "hept", {shift(Shape::kHeptagon, 15, 0.1, 0.02, 0.02)}},
  };
  const std::vector<StudyShiftDifferences> arms = study_shift_differences(pairings);
  ASSERT_EQ(arms.size(), 1u);
  EXPECT_EQ(arms[0].arm, "knob");
  EXPECT_EQ(arms[0].reference, "default");
  ASSERT_EQ(arms[0].differences.size(), 1u);
  const ShiftDifference& d = arms[0].differences[0];
  EXPECT_DOUBLE_EQ(d.difference, -0.2);
  // Square and add: heptagons' way down with squares' way up, and the other way round.
  EXPECT_NEAR(d.low, -0.2 - std::hypot(0.06, 0.03), 1e-12);
  EXPECT_NEAR(d.high, -0.2 + std::hypot(0.08, 0.04), 1e-12);
  const std::string csv = study_differences_csv(arms);
  const std::string header =
      "arm,reference,N,first_shape,first_aperture,first_shift,second_shape,second_aperture,"
      "second_shift,difference,low,high\n";
  ASSERT_EQ(csv.substr(0, header.size()), header);
  EXPECT_EQ(csv.substr(header.size(), 45), "knob,default,15,heptagon,4.5,-0.25,square,4.5");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
}
