// The two off-screen backends (EGL on Mesa's surfaceless platform, OSMesa) draw the same pictures:
// the same snapshot and the same Figure 1 with `--gl egl` and `--gl osmesa`, decoded and compared
// pixel by pixel. Also what --version and metadata.json say about the backend, and --gl errors.
// Each backend runs in its own process, as it does for users: one process uses one backend.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_run.h"
#include "clogbox/file_io.h"
#include "clogbox/render/image.h"

namespace clogbox::render {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) { return clogbox::read_file(path.string()).value_or(""); }

bool built(const std::string& backend) {
  static const std::string version = run_clogbox("--version").output;
  const size_t line = version.find("backends built:");
  const size_t end = version.find('\n', line);
  return line != std::string::npos &&
         version.substr(line, end - line).find(backend) != std::string::npos;
}

// How two pictures of the same size differ: pixels with any channel off by more than 2 levels.
struct PixelDiff {
  long pixels = 0, over_2_levels = 0;
  int worst = 0;
  bool identical_bytes = false;
  double fraction() const { return pixels ? static_cast<double>(over_2_levels) / pixels : 1; }
};

PixelDiff compare_png(const fs::path& a, const fs::path& b) {
  PixelDiff d;
  d.identical_bytes = slurp(a) == slurp(b);
  const Image ia = read_png(a.string()), ib = read_png(b.string());
  EXPECT_EQ(ia.width, ib.width);
  EXPECT_EQ(ia.height, ib.height);
  if (ia.width != ib.width || ia.height != ib.height) return d;
  d.pixels = static_cast<long>(ia.width) * ia.height;
  for (long i = 0; i < d.pixels; ++i) {
    int worst_here = 0;
    for (int c = 0; c < 4; ++c)
      worst_here = std::max(worst_here, std::abs(ia.rgba[i * 4 + c] - ib.rgba[i * 4 + c]));
    d.worst = std::max(d.worst, worst_here);
    d.over_2_levels += worst_here > 2;
  }
  return d;
}

class GlBackends : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!built("egl") || !built("osmesa")) GTEST_SKIP() << "needs both backends built";
    dir_ = fs::temp_directory_path() / ("clogbox_gl_backends_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

constexpr const char* kSmall = "--grains 200 --width 12 --height 30 --clog-timeout 1";

// Both backends are Mesa's llvmpipe fed the same GL calls, but the bytes are not always the same
// (README, "Off-screen rendering": Figure 1 identical, the snapshot 4 edge pixels apart). The test
// requires under 0.1% of the pixels to differ by more than 2 levels, and prints what it found.
void expect_same_picture(const fs::path& egl, const fs::path& osmesa, const char* what) {
  const PixelDiff d = compare_png(egl, osmesa);
  EXPECT_LT(d.fraction(), 0.001) << what << ": " << d.over_2_levels << " of " << d.pixels
                                 << " pixels differ by more than 2 levels (worst " << d.worst
                                 << ")";
  std::printf("%s: %s; %ld of %ld pixels differ by more than 2 levels, worst %d levels\n", what,
              d.identical_bytes ? "identical bytes" : "bytes differ", d.over_2_levels, d.pixels,
              d.worst);
}

TEST_F(GlBackends, SnapshotIsTheSameWithEglAndOsmesa) {
  for (const char* gl : {"egl", "osmesa"}) {
    const CliResult r =
        run_clogbox(std::string("snapshot --shape triangle --aperture 3 --seed 5 ") + kSmall +
                    " --size 800x600 --color contacts --label snapshot --gl " + gl + " --png " +
                    (dir_ / (std::string(gl) + ".png")).string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  expect_same_picture(dir_ / "egl.png", dir_ / "osmesa.png", "snapshot");
}

TEST_F(GlBackends, Figure1IsTheSameWithEglAndOsmesa) {
  for (const char* gl : {"egl", "osmesa"}) {
    const CliResult r =
        run_clogbox(std::string("figure1 --aperture 3 --size 900x400 ") + kSmall + " --gl " + gl +
                    " --out " + (dir_ / (std::string(gl) + ".png")).string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  expect_same_picture(dir_ / "egl.png", dir_ / "osmesa.png", "figure1");
}

TEST_F(GlBackends, VersionNamesTheBackends) {
  const CliResult r = run_clogbox("--version");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("off-screen GL backends built: egl, osmesa"), std::string::npos)
      << r.output;
  // On Debian 12's Mesa the surfaceless platform works without a display or a GPU.
  EXPECT_NE(r.output.find("(--gl auto): egl (EGL 1."), std::string::npos) << r.output;
}

TEST_F(GlBackends, MetadataRecordsTheBackendOfABatchThatDraws) {
  for (const char* gl : {"egl", "osmesa"}) {
    const fs::path out = dir_ / gl;
    const CliResult r = run_clogbox(
        std::string("batch --shapes triangle --apertures 3 --runs 1 ") + kSmall +
        " --snapshots 1 --snapshot-size 200x150 --quiet --gl " + gl + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string meta = slurp(out / "metadata.json");
    EXPECT_NE(meta.find(std::string("\"backend\": \"") + gl + "\""), std::string::npos) << meta;
    EXPECT_NE(meta.find(std::string("\"requested\": \"") + gl + "\""), std::string::npos) << meta;
  }
  // A batch that draws nothing says nothing about GL.
  const fs::path plain = dir_ / "plain";
  const CliResult r = run_clogbox(std::string("batch --shapes triangle --apertures 3 --runs 1 ") +
                                  kSmall + " --quiet --out " + plain.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(plain / "metadata.json").find("\"gl\""), std::string::npos);
}

// Where libEGL has no Mesa vendor (libglvnd pointed at none), auto falls back to OSMesa and says
// why, and an explicit --gl egl fails at once with the reason, writing nothing.
TEST_F(GlBackends, AutoFallsBackToOsmesaWhenEglCannotStart) {
  const std::string no_egl = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/vendor.json";
  const CliResult version = run_clogbox("--version", no_egl);
  ASSERT_EQ(version.code, 0) << version.output;
  EXPECT_NE(version.output.find("(--gl auto): osmesa (OSMesa; "), std::string::npos)
      << version.output;
  EXPECT_NE(version.output.find("; not egl: "), std::string::npos) << version.output;

  const fs::path png = dir_ / "auto.png";
  CliResult r = run_clogbox(std::string("snapshot --shape square --aperture 3 --seed 2 ") + kSmall +
                                " --size 200x150 --png " + png.string(),
                            no_egl);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(png));

  const fs::path never = dir_ / "never.png";
  r = run_clogbox(std::string("snapshot --gl egl ") + kSmall + " --png " + never.string(), no_egl);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("clogbox: failed: --gl egl: "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(never));
}

TEST_F(GlBackends, BadGlValueIsOneLineAndExitCode2) {
  const fs::path png = dir_ / "never.png";
  const CliResult r = run_clogbox("snapshot --gl vulkan --png " + png.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--gl: unknown GL backend 'vulkan'; allowed: auto, egl, osmesa"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace clogbox::render
