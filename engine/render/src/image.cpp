// Images, the supersampling box filter, and PNG files. stb's implementations come from Debian's
// libstb (linked), so only the headers are included here.
#include "clogbox/render/image.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "clogbox/file_io.h"
#include "stb_image.h"
#include "stb_image_write.h"

namespace clogbox::render {

Image::Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 0) {}

Image downsample(const Image& src, int factor) {
  if (factor <= 1) return src;
  if (src.width % factor || src.height % factor)
    throw std::invalid_argument("downsample: size is not a multiple of the factor");
  Image dst(src.width / factor, src.height / factor);
  const int n = factor * factor;
  std::vector<uint32_t> row(static_cast<size_t>(dst.width) * 4);
  for (int y = 0; y < dst.height; ++y) {
    std::fill(row.begin(), row.end(), 0u);
    for (int sy = y * factor; sy < (y + 1) * factor; ++sy) {
      const uint8_t* s = src.pixel(0, sy);
      for (int x = 0; x < dst.width; ++x)
        for (int k = 0; k < factor; ++k, s += 4)
          for (int c = 0; c < 4; ++c) row[static_cast<size_t>(x) * 4 + c] += s[c];
    }
    uint8_t* d = dst.pixel(0, y);
    for (size_t i = 0; i < row.size(); ++i) d[i] = static_cast<uint8_t>((row[i] + n / 2) / n);
  }
  return dst;
}

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0)
    throw std::runtime_error("cannot write an empty image to " + path);
  std::vector<uint8_t> rgb(static_cast<size_t>(image.width) * image.height * 3);
  for (size_t i = 0, j = 0; j < rgb.size(); i += 4, j += 3) {
    rgb[j] = image.rgba[i];
    rgb[j + 1] = image.rgba[i + 1];
    rgb[j + 2] = image.rgba[i + 2];
  }
  // Encoded in memory (as stbi_write_png does before it writes), then written as every other file.
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<size_t>(size));
  };
  const auto failure = [&path](int err) {
    return std::runtime_error("cannot write PNG " + path +
                              (err ? ": " + std::string(std::strerror(err)) : ""));
  };
  errno = 0;
  if (!stbi_write_png_to_func(append, &png, image.width, image.height, 3, rgb.data(),
                              image.width * 3))
    throw failure(errno);
  try {
    write_file_atomically(path, png);
  } catch (const FileWriteError& e) {
    throw failure(e.error);
  }
}

Image read_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw std::runtime_error("cannot read PNG " + path + ": " + stbi_failure_reason());
  Image img(w, h);
  std::memcpy(img.rgba.data(), data, img.rgba.size());
  stbi_image_free(data);
  return img;
}

}  // namespace clogbox::render
