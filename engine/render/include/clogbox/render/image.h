// An 8-bit RGBA image in memory (row 0 at the top), the box filter that turns a supersampled
// render into an anti-aliased picture, and PNG files written atomically (stb_image_write).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace clogbox::render {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4

  Image() = default;
  Image(int w, int h);
  uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<size_t>(y) * width + x) * 4; }
  const uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<size_t>(y) * width + x) * 4;
  }
};

// Averages every `factor` x `factor` block (width and height must be multiples of factor).
Image downsample(const Image& src, int factor);

// Writes `image` as an RGB PNG to a temporary file beside `path`, then renames it, so `path` is
// either absent or complete. Throws std::runtime_error naming the path on any failure, leaving
// nothing behind.
void write_png(const Image& image, const std::string& path);

// Reads a PNG (any channel count) as RGBA. Throws std::runtime_error when it cannot.
Image read_png(const std::string& path);

}  // namespace clogbox::render
