// Numbers as text (clogbox/number_format.h): shortest, and read back exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "clogbox/number_format.h"

using namespace clogbox;

TEST(NumberFormat, DoublesReadBackExactly) {
  const double values[] = {0.1,
                           1.0 / 3.0,
                           1e-300,
                           123456789.125,
                           -0.0,
                           9007199254740993.0,  // 2^53 + 1 rounds to 2^53: a large integer
                           1e22,
                           18446744073709551616.0,  // 2^64
                           -4.9406564584124654e-324,
                           std::numeric_limits<double>::max(),
                           0.1 + 0.2};
  for (const double v : values) {
    const std::string text = format_double(v);
    char* end = nullptr;
    const double back = std::strtod(text.c_str(), &end);
    EXPECT_EQ(*end, '\0') << text;
    EXPECT_EQ(back, v) << text;
    EXPECT_EQ(std::signbit(back), std::signbit(v)) << text;
  }
}

TEST(NumberFormat, DoublesAreShortest) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(2.5), "2.5");
  EXPECT_EQ(format_double(2.0), "2");
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(1e-300), "1e-300");
  EXPECT_EQ(format_double(123456789.125), "123456789.125");
  EXPECT_EQ(format_double(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_double(0.1 + 0.2), "0.30000000000000004");
}

TEST(NumberFormat, AppendsFloatsAsFloatsAndIntegersInDecimal) {
  std::string out = "x=";
  append_number(out, 0.1f);  // not 0.10000000149011612, the double nearest the float
  out += ' ';
  append_number(out, 0.1);
  out += ' ';
  append_number(out, int64_t{-9007199254740993});
  out += ' ';
  append_number(out, size_t{42});
  EXPECT_EQ(out, "x=0.1 0.1 -9007199254740993 42");
  for (const float v : {0.1f, 1.0f / 3.0f, 3.4e38f, -1e-45f}) {
    std::string text;
    append_number(text, v);
    EXPECT_EQ(std::strtof(text.c_str(), nullptr), v) << text;
  }
}
