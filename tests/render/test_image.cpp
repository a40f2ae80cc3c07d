// Images: the supersampling filter and PNG files (atomic writes, clear errors, nothing left
// behind).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "clogbox/render/image.h"

namespace clogbox::render {
namespace {

namespace fs = std::filesystem;

TEST(Image, DownsampleAveragesBlocks) {
  Image src(4, 2);
  // Left 2x2 block: black and white checker -> mid grey; right block: all 200.
  const uint8_t values[2][4] = {{0, 255, 200, 200}, {255, 0, 200, 200}};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 4; ++c) src.pixel(x, y)[c] = values[y][x];
  const Image dst = downsample(src, 2);
  ASSERT_EQ(dst.width, 2);
  ASSERT_EQ(dst.height, 1);
  EXPECT_EQ(dst.pixel(0, 0)[0], 128);  // (0 + 255 + 255 + 0) / 4 rounded
  EXPECT_EQ(dst.pixel(1, 0)[2], 200);
  EXPECT_THROW(downsample(Image(5, 4), 2), std::invalid_argument);
  EXPECT_EQ(downsample(src, 1).rgba, src.rgba);
}

class ImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("clogbox_image_test_" + std::to_string(getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(ImageFiles, PngRoundTripKeepsPixels) {
  Image img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<uint8_t>(x * 30);
      p[1] = static_cast<uint8_t>(y * 50);
      p[2] = 77;
      p[3] = 255;
    }
  const std::string path = (dir / "round.png").string();
  write_png(img, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, img.rgba);
  // Only the file itself: the temporary was renamed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST_F(ImageFiles, UnwritablePathThrowsAndLeavesNothing) {
  const std::string path = (dir / "missing" / "x.png").string();
  try {
    write_png(Image(4, 4), path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
  EXPECT_THROW(write_png(Image(), (dir / "empty.png").string()), std::runtime_error);
}

TEST_F(ImageFiles, ReadingGarbageThrows) {
  EXPECT_THROW(read_png((dir / "none.png").string()), std::runtime_error);
}

}  // namespace
}  // namespace clogbox::render
