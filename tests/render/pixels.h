// Pixel checks shared by the image tests.
#pragma once

#include <cmath>
#include <cstdint>

#include "clogbox/render/draw_list.h"
#include "clogbox/render/image.h"

namespace clogbox::test {

inline bool near_color(const uint8_t* p, render::Color c, int tolerance = 12) {
  auto ch = [](float v) { return static_cast<int>(std::lround(v * 255)); };
  return std::abs(p[0] - ch(c.r)) <= tolerance && std::abs(p[1] - ch(c.g)) <= tolerance &&
         std::abs(p[2] - ch(c.b)) <= tolerance;
}

inline bool near_color(const render::Image& img, float x, float y, render::Color c,
                       int tolerance = 12) {
  return near_color(img.pixel(static_cast<int>(x), static_cast<int>(y)), c, tolerance);
}

inline long count_color(const render::Image& img, render::Color c, int tolerance = 12) {
  long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += near_color(img.pixel(x, y), c, tolerance);
  return n;
}

// Fraction of the pixels of the rectangle [x0, x1) x [y0, y1) within tolerance of c.
inline double fraction_color(const render::Image& img, int x0, int y0, int x1, int y1,
                             render::Color c, int tolerance = 12) {
  long n = 0, total = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++total) n += near_color(img.pixel(x, y), c, tolerance);
  return total ? static_cast<double>(n) / total : 0;
}

}  // namespace clogbox::test
