// `clogbox movie` read back with FFmpeg's own tools (Debian's ffmpeg package): ffprobe gives the
// codec, the size and the number of frames, which must be fps x simulated time / speed to within
// one; the first and last frames, decoded to PNG by ffmpeg and read with stb, show grains, and
// only the last shows the arch's colour (it is highlighted once it holds). Errors exit 2 with one
// line and leave nothing in the output directory.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>

#include "cli_run.h"
#include "clogbox/render/image.h"
#include "clogbox/render/style.h"
#include "pixels.h"

namespace clogbox::render {
namespace {

namespace fs = std::filesystem;

CliResult clogbox(const std::string& args, const std::string& env = "") {
  return run_clogbox(args, env);
}

class MovieCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("clogbox_movie_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// A small silo whose triangles clog after a few grains; a 1 s clog window keeps the film short.
constexpr const char* kRun =
    "--shape triangle --aperture 3 --seed 5 --grains 200 --width 12 --height 30 --clog-timeout 1";

struct Printed {
  int frames = 0;
  double simulated = 0;
};

Printed parse_summary(const std::string& output) {
  std::smatch m;
  Printed p;
  if (std::regex_search(output, m,
                        std::regex("(\\d+) frames at \\d+ fps \\(\\w[\\w-]*\\), "
                                   "([0-9.]+) simulated s"))) {
    p.frames = std::stoi(m[1]);
    p.simulated = std::stod(m[2]);
  }
  return p;
}

std::string probe(const std::string& file, const std::string& entry) {
  const CliResult r =
      shell("ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=" + entry +
            " -of default=nw=1:nk=1 " + file);
  std::string v = r.output;
  while (!v.empty() && (v.back() == '\n' || v.back() == '\r')) v.pop_back();
  return v;
}

TEST_F(MovieCli, Mp4HasH264TheSizeAndOneFramePerFilmInstant) {
  const std::string mp4 = path("discharge.mp4");
  const CliResult r = clogbox(std::string("movie ") + kRun +
                              " --fps 20 --speed 0.5 --size 320x240 --quiet --out " + mp4);
  ASSERT_EQ(r.code, 0) << r.output;
  const Printed printed = parse_summary(r.output);
  ASSERT_GT(printed.frames, 5) << r.output;
  EXPECT_EQ(probe(mp4, "codec_name"), "h264");
  EXPECT_EQ(probe(mp4, "width"), "320");
  EXPECT_EQ(probe(mp4, "height"), "240");
  EXPECT_EQ(probe(mp4, "pix_fmt"), "yuv420p");
  const int frames = std::stoi(probe(mp4, "nb_read_frames"));
  EXPECT_EQ(frames, printed.frames);
  EXPECT_NEAR(frames, 20 * printed.simulated / 0.5, 1.0) << r.output;

  // Every frame back as PNG; the first and the last are looked at.
  ASSERT_EQ(shell("ffmpeg -v error -i " + mp4 + " " + path("f_%04d.png")).code, 0);
  const Image first = read_png(path("f_0001.png"));
  char last_name[32];
  std::snprintf(last_name, sizeof last_name, "f_%04d.png", frames);
  const Image last = read_png(path(last_name));
  const Style style = default_style(320, 240);
  // H.264 in yuv420p shifts colours a little: wider tolerances than for PNGs.
  EXPECT_GT(test::count_color(first, style.grain, 24), 320 * 240 / 10);
  EXPECT_GT(test::count_color(last, style.grain, 24), 320 * 240 / 10);
  EXPECT_LT(test::count_color(first, style.arch, 40), 20);  // the arch does not hold yet
  EXPECT_GT(test::count_color(last, style.arch, 40), 150);
}

TEST_F(MovieCli, GifAndPngFrames) {
  const std::string gif = path("d.gif");
  CliResult r =
      clogbox(std::string("movie ") + kRun + " --fps 10 --size 320x240 --quiet --out " + gif);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(probe(gif, "codec_name"), "gif");
  EXPECT_EQ(std::stoi(probe(gif, "nb_read_frames")), parse_summary(r.output).frames);
  const std::string frames = path("frames");
  r = clogbox(std::string("movie ") + kRun + " --fps 10 --size 320x240 --quiet --out " + frames);
  ASSERT_EQ(r.code, 0) << r.output;
  const int printed = parse_summary(r.output).frames;
  EXPECT_EQ(std::distance(fs::directory_iterator(frames), fs::directory_iterator{}), printed);
  const Image last =
      read_png(frames + "/frame_" + std::string(6 - std::to_string(printed - 1).size(), '0') +
               std::to_string(printed - 1) + ".png");
  EXPECT_GT(test::count_color(last, default_style(320, 240).arch, 12), 20);
}

TEST_F(MovieCli, BadValuesAndMissingFfmpegExit2LeavingNothing) {
  const std::string mp4 = path("bad.mp4");
  for (const char* flags : {"--fps 0", "--fps 1000", "--speed -1", "--speed 0", "--size 321x240",
                            "--size 10x10", "--format gif"}) {
    const CliResult r = clogbox(std::string("movie ") + kRun + " " + flags + " --out " + mp4);
    EXPECT_EQ(r.code, 2) << flags << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << flags << ": " << r.output;
  }
  const CliResult r = clogbox(std::string("movie ") + kRun + " --out " + mp4, "PATH=/nonexistent");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("ffmpeg"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_TRUE(fs::is_empty(dir_));  // no movie, no temporary file
}

}  // namespace
}  // namespace clogbox::render
