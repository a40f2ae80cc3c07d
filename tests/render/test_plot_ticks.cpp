// Tick generation for plot axes: nice numbers, linear steps and labels, log decades.
#include <gtest/gtest.h>

#include <cmath>

#include "clogbox/render/plot.h"

namespace clogbox::render {
namespace {

std::vector<double> values(const std::vector<Tick>& ticks, bool major_only = true) {
  std::vector<double> v;
  for (const auto& t : ticks)
    if (t.major || !major_only) v.push_back(t.value);
  return v;
}

std::vector<std::string> labels(const std::vector<Tick>& ticks) {
  std::vector<std::string> v;
  for (const auto& t : ticks)
    if (!t.label.empty()) v.push_back(t.label);
  return v;
}

TEST(PlotTicks, NiceNumbers) {
  EXPECT_DOUBLE_EQ(nice_number(0.73, true), 1.0);  // 7.3 x 0.1 rounds to 10 x 0.1
  EXPECT_DOUBLE_EQ(nice_number(3.2, true), 5.0);
  EXPECT_DOUBLE_EQ(nice_number(2.9, true), 2.0);
  EXPECT_DOUBLE_EQ(nice_number(0.0212, true), 0.02);
  EXPECT_DOUBLE_EQ(nice_number(1.2, false), 2.0);  // not below x
  EXPECT_DOUBLE_EQ(nice_number(100, false), 100.0);
  EXPECT_DOUBLE_EQ(nice_number(6, false), 10.0);
  EXPECT_DOUBLE_EQ(nice_number(0, true), 0.0);
  EXPECT_DOUBLE_EQ(nice_number(-3, true), 0.0);
}

TEST(PlotTicks, LinearUnitInterval) {
  const auto t = linear_ticks(0, 1);
  const std::vector<double> expected{0, 0.2, 0.4, 0.6, 0.8, 1.0};
  ASSERT_EQ(t.size(), expected.size());
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i].value, expected[i], 1e-12);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
}

TEST(PlotTicks, LinearPaddedProbabilityAxisKeepsFifths) {
  const auto t = linear_ticks(-0.03, 1.03);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
}

TEST(PlotTicks, LinearIntegersAndNegativeZero) {
  EXPECT_EQ(labels(linear_ticks(-16, 416)),
            (std::vector<std::string>{"0", "100", "200", "300", "400"}));
  EXPECT_EQ(labels(linear_ticks(1.3, 6.2)), (std::vector<std::string>{"2", "3", "4", "5", "6"}));
  // -0.0 from k * step must print as 0.
  EXPECT_EQ(labels(linear_ticks(-2.5, 2.5)), (std::vector<std::string>{"-2", "-1", "0", "1", "2"}));
}

TEST(PlotTicks, LinearSmallStepsGetEnoughDecimals) {
  const auto t = linear_ticks(0, 0.3);
  ASSERT_EQ(t.size(), 7u);  // 0 ... 0.30: the end survives k * 0.05 rounding
  EXPECT_EQ(t.front().label, "0.00");
  EXPECT_EQ(t[1].label, "0.05");
  EXPECT_EQ(t.back().label, "0.30");
  for (const auto& tick : t) {
    EXPECT_GE(tick.value, 0.0);
    EXPECT_LE(tick.value, 0.3 + 1e-12);
  }
}

TEST(PlotTicks, LinearTicksStayInsideAndAreEvenlySpaced) {
  for (auto [lo, hi] : std::vector<std::pair<double, double>>{
           {0.1, 0.9}, {-37, 1234}, {1e-6, 3e-6}, {5e4, 5.5e4}, {-1, -0.5}}) {
    const auto v = values(linear_ticks(lo, hi));
    ASSERT_GE(v.size(), 3u) << lo << " " << hi;
    EXPECT_LE(v.size(), 11u);
    const double step = v[1] - v[0];
    for (size_t i = 0; i < v.size(); ++i) {
      EXPECT_GE(v[i], lo - 1e-9 * std::abs(lo));
      EXPECT_LE(v[i], hi + 1e-9 * std::abs(hi));
      if (i > 0) {
        EXPECT_NEAR(v[i] - v[i - 1], step, 1e-9 * step);
      }
    }
  }
}

TEST(PlotTicks, LinearRejectsEmptyOrBadRanges) {
  EXPECT_TRUE(linear_ticks(1, 1).empty());
  EXPECT_TRUE(linear_ticks(2, 1).empty());
  EXPECT_TRUE(linear_ticks(0, INFINITY).empty());
  EXPECT_TRUE(linear_ticks(NAN, 1).empty());
}

TEST(PlotTicks, DecadeLabels) {
  EXPECT_EQ(decade_label(0), "1");
  EXPECT_EQ(decade_label(2), "100");
  EXPECT_EQ(decade_label(3), "1000");
  EXPECT_EQ(decade_label(-2), "0.01");
  EXPECT_EQ(decade_label(-3), "0.001");
  EXPECT_EQ(decade_label(4), "10⁴");
  EXPECT_EQ(decade_label(-5), "10⁻⁵");
  EXPECT_EQ(decade_label(-12), "10⁻¹²");
}

TEST(PlotTicks, LogDecadesWithMinorTicks) {
  const auto t = log_ticks(1e-5, 0.2);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"10⁻⁵", "10⁻⁴", "0.001", "0.01", "0.1"}));
  const auto major = values(t);
  ASSERT_EQ(major.size(), 5u);
  for (size_t i = 0; i < major.size(); ++i)
    EXPECT_NEAR(std::log10(major[i]), -5.0 + static_cast<double>(i), 1e-12);
  // Minor ticks: 2..9 x 10^k inside the range (8 per full decade, then 0.2 in the last one).
  EXPECT_EQ(values(t, false).size() - major.size(), 4u * 8u + 1u);
  for (const auto& tick : t) {
    EXPECT_GE(tick.value, 1e-5 * (1 - 1e-9));
    EXPECT_LE(tick.value, 0.2 * (1 + 1e-9));
  }
}

TEST(PlotTicks, LogShortRangeLabelsTwoAndFive) {
  EXPECT_EQ(labels(log_ticks(3, 40)), (std::vector<std::string>{"5", "10", "20"}));
  EXPECT_EQ(labels(log_ticks(0.0013, 0.006)), (std::vector<std::string>{"0.002", "0.005"}));
  EXPECT_EQ(labels(log_ticks(2e5, 6e5)), (std::vector<std::string>{"2×10⁵", "5×10⁵"}));
}

TEST(PlotTicks, LogLongRangeThinsTheLabels) {
  const auto t = log_ticks(1, 1e20);
  const auto l = labels(t);
  EXPECT_LE(l.size(), 8u);
  EXPECT_GE(l.size(), 5u);
  EXPECT_EQ(l.front(), "1");
  int decades = 0;  // every decade still has a tick
  for (const auto& tick : t) {
    const double e = std::log10(tick.value);
    if (std::abs(e - std::round(e)) < 1e-9) ++decades;
  }
  EXPECT_EQ(decades, 21);
}

TEST(PlotTicks, LogRejectsNonPositiveRanges) {
  EXPECT_TRUE(log_ticks(0, 10).empty());
  EXPECT_TRUE(log_ticks(-1, 10).empty());
  EXPECT_TRUE(log_ticks(10, 1).empty());
  EXPECT_TRUE(log_ticks(1, INFINITY).empty());
}

}  // namespace
}  // namespace clogbox::render
