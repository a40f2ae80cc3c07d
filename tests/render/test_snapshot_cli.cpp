// The PNGs `clogbox snapshot` and `clogbox figure1` write, decoded and checked, on small silos
// (12 x 30 d, a few hundred grains), with DISPLAY unset: no display on this path.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"
#include "clogbox/file_io.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/image.h"
#include "clogbox/render/style.h"
#include "frames.h"
#include "pixels.h"

namespace clogbox::render {
namespace {

namespace fs = std::filesystem;
using test::near_color;

std::string bytes(const std::string& path) { return clogbox::read_file(path).value_or(""); }

class SnapshotCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("clogbox_snapshot_test_" + std::to_string(getpid())));
    fs::create_directories(*dir_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static std::string path(const std::string& name) { return (*dir_ / name).string(); }
  static fs::path* dir_;
};
fs::path* SnapshotCli::dir_ = nullptr;

std::string snapshot_name(int run) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "snapshot_triangle_D3_run%06d.png", run);
  return buf;
}

constexpr const char* kSmall = "--grains 200 --width 12 --height 30";
// Triangles through D = 3 clog at once with this seed; squares through D = 9 in a 12 d silo
// empty it, leaving only columns along the walls.
constexpr const char* kClog = "--shape triangle --aperture 3 --seed 5";
constexpr const char* kDischarge = "--shape square --aperture 9 --seed 2";

// The camera the program uses for a 400 x 400 aperture view. With this shape of picture the
// scale is set by the window's width (13 d), not by the arch, so geometry alone gives it.
Camera aperture_view_camera(double aperture) {
  Frame f = test::empty_silo(12, 30, aperture);
  return aperture_camera(f, {0, 0, 400, 400}, default_style(400, 400));
}

TEST_F(SnapshotCli, ClogSnapshotShowsPileWallsGapAndArch) {
  const std::string png = path("clog.png");
  const CliResult r =
      run_clogbox(std::string("snapshot ") + kClog + " " + kSmall + " --size 400x400 --png " + png);
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_NE(r.output.find("clogged"), std::string::npos) << r.output;
  const Image img = read_png(png);
  ASSERT_EQ(img.width, 400);
  ASSERT_EQ(img.height, 400);
  const Style style = default_style(400, 400);
  const Camera cam = aperture_view_camera(3);
  ASSERT_NEAR(cam.scale, 400.0 / 13.0, 1e-9);
  const double t = style.wall_thickness;
  // Base slab on both sides of the aperture and the side walls.
  for (double x : {1.0, 3.0, 9.0, 11.0}) {
    const Point p = cam.to_pixels(x, -t / 2);
    EXPECT_TRUE(near_color(img, p.x, p.y, style.wall)) << "base at x = " << x;
  }
  for (double y : {2.0, 5.0}) {
    const Point l = cam.to_pixels(-t / 2, y), rr = cam.to_pixels(12 + t / 2, y);
    EXPECT_TRUE(near_color(img, l.x, l.y, style.wall)) << "left wall at y = " << y;
    EXPECT_TRUE(near_color(img, rr.x, rr.y, style.wall)) << "right wall at y = " << y;
  }
  // The aperture's gap below the arch: background, within the thickness of the base.
  for (double x : {5.5, 6.0, 6.5}) {
    const Point p = cam.to_pixels(x, -t / 2);
    EXPECT_TRUE(near_color(img, p.x, p.y, style.background)) << "gap at x = " << x;
  }
  // Grain-coloured pixels in the pile (between the walls, above the base).
  const Point lo = cam.to_pixels(0, 0), hi = cam.to_pixels(12, 8);
  EXPECT_GT(test::fraction_color(img, static_cast<int>(lo.x), static_cast<int>(hi.y),
                                 static_cast<int>(hi.x), static_cast<int>(lo.y), style.grain, 10),
            0.3);
  // The arch, in its own colour.
  EXPECT_GT(test::count_color(img, style.arch, 20), 200);
}

TEST_F(SnapshotCli, SameStateRenderedTwiceGivesIdenticalPixels) {
  const std::string a = path("same_a.png"), b = path("same_b.png");
  const std::string args =
      std::string("snapshot ") + kClog + " " + kSmall + " --size 320x240 --color speed --png ";
  ASSERT_EQ(run_clogbox(args + a).code, 0);
  ASSERT_EQ(run_clogbox(args + b).code, 0);
  EXPECT_EQ(read_png(a).rgba, read_png(b).rgba);
  EXPECT_EQ(bytes(a), bytes(b));
}

TEST_F(SnapshotCli, DischargedSnapshotHasNoArch) {
  const std::string png = path("discharged.png");
  const CliResult r = run_clogbox(std::string("snapshot ") + kDischarge + " " + kSmall +
                                  " --size 400x400 --png " + png);
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_NE(r.output.find("discharged"), std::string::npos) << r.output;
  const Image img = read_png(png);
  const Style style = default_style(400, 400);
  EXPECT_EQ(test::count_color(img, style.arch, 60), 0);
  // Over the open aperture nothing is left: background from the base up.
  const Camera cam = aperture_view_camera(9);
  const Point lo = cam.to_pixels(4.5, 0.5), hi = cam.to_pixels(7.5, 5);
  EXPECT_GT(
      test::fraction_color(img, static_cast<int>(lo.x), static_cast<int>(hi.y),
                           static_cast<int>(hi.x), static_cast<int>(lo.y), style.background, 4),
      0.99);
}

TEST_F(SnapshotCli, WholeSiloIsMostlyBackgroundAwayFromIt) {
  const std::string png = path("silo.png");
  const CliResult r = run_clogbox(std::string("snapshot ") + kClog + " " + kSmall +
                                  " --view silo --size 300x600 --png " + png);
  ASSERT_EQ(r.code, 0) << r.output;
  const Image img = read_png(png);
  ASSERT_EQ(img.width, 300);
  ASSERT_EQ(img.height, 600);
  const Style style = default_style(300, 600);
  // The silo (13 d wide with its walls, about 17 px per d here) is centred: beside it, above
  // the strip of annotations at the bottom, there is nothing but background.
  EXPECT_GT(test::fraction_color(img, 0, 0, 30, 540, style.background, 4), 0.99);
  EXPECT_GT(test::fraction_color(img, 270, 0, 300, 540, style.background, 4), 0.99);
  // Grains fill the bottom of the silo, walls run up its sides.
  EXPECT_GT(test::count_color(img, style.grain, 10), 2000);
  EXPECT_GT(test::count_color(img, style.wall, 10), 2000);
}

// Panels are separated by full columns of background: count the runs of columns that hold
// anything else.
int panel_count(const Image& img, Color background) {
  int runs = 0;
  bool inside = false;
  for (int x = 0; x < img.width; ++x) {
    bool blank = true;
    for (int y = 0; y < img.height && blank; ++y)
      blank = near_color(img.pixel(x, y), background, 3);
    if (!blank && !inside) ++runs;
    inside = !blank;
  }
  return runs;
}

TEST_F(SnapshotCli, Figure1HasThreeLabelledPanels) {
  const std::string png = path("fig1.png");
  const CliResult r = run_clogbox(std::string("figure1 --aperture 3 --seed 5 ") + kSmall +
                                  " --size 900x400 --out " + png);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* label : {"(a) triangles", "(b) squares", "(c) pentagons"})
    EXPECT_NE(r.output.find(label), std::string::npos) << r.output;
  const Image img = read_png(png);
  ASSERT_EQ(img.width, 900);
  ASSERT_EQ(img.height, 400);
  const Style style;
  EXPECT_EQ(panel_count(img, style.background), 3);
  // Each panel holds a clog (arch colour) and a label (dark text in the strip above it).
  EXPECT_GT(test::count_color(img, style.arch, 20), 300);
  long text_pixels = 0;
  for (int y = 16; y < 58; ++y)
    for (int x = 0; x < img.width; ++x) text_pixels += near_color(img.pixel(x, y), style.text, 80);
  EXPECT_GT(text_pixels, 300);
}

TEST_F(SnapshotCli, BatchWritesTheFirstKClogsBesideTheJournal) {
  const fs::path out = *dir_ / "batch";
  const CliResult r = run_clogbox(
      std::string("batch --shapes triangle --apertures 3 --runs 4 --seed 5 ") + kSmall +
      " --threads 2 --quiet --snapshots 2 --snapshot-size 160x120 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  // The clogs of the journal, by run index: columns shape, aperture, run, seed, outcome.
  std::ifstream journal(out / "runs.csv");
  auto split = [](const std::string& line) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
    return cols;
  };
  std::string line;
  std::getline(journal, line);  // header: find the columns by name
  const std::vector<std::string> header = split(line);
  const auto column = [&](const char* name) {
    return size_t(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const size_t run_col = column("run"), outcome_col = column("outcome");
  ASSERT_LT(outcome_col, header.size()) << line;
  std::set<int> clogs;
  while (std::getline(journal, line)) {
    const std::vector<std::string> cols = split(line);
    ASSERT_EQ(cols.size(), header.size()) << line;
    if (cols[outcome_col] == "clogged") clogs.insert(std::stoi(cols[run_col]));
  }
  ASSERT_FALSE(clogs.empty()) << "no clog in the journal: the test would prove nothing";
  std::set<std::string> expected, written;
  for (int run : clogs)
    if (expected.size() < 2) expected.insert(snapshot_name(run));
  for (const auto& entry : fs::directory_iterator(out))
    if (entry.path().extension() == ".png") written.insert(entry.path().filename().string());
  EXPECT_EQ(written, expected);
  for (const std::string& name : written) {
    const Image img = read_png((out / name).string());
    EXPECT_EQ(img.width, 160);
    EXPECT_EQ(img.height, 120);
    EXPECT_GT(test::count_color(img, Style{}.arch, 20), 10) << name;
  }
}

TEST_F(SnapshotCli, BadSizeIsAUsageErrorAndWritesNothing) {
  const std::string png = path("bad_size.png");
  for (const char* size : {"10x10", "1600", "axb", "0x100", "20000x100"}) {
    const CliResult r =
        run_clogbox(std::string("snapshot ") + kSmall + " --size " + size + " --png " + png);
    EXPECT_EQ(r.code, 2) << size << ": " << r.output;
    EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(png));
  }
}

TEST_F(SnapshotCli, UnwritablePathIsAUsageErrorAndLeavesNothing) {
  const std::string missing = path("no_such_dir/out.png");
  CliResult r = run_clogbox(std::string("snapshot ") + kSmall + " --png " + missing);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(missing));
  // A directory given as the file.
  r = run_clogbox(std::string("snapshot ") + kSmall + " --png " + dir_->string());
  EXPECT_EQ(r.code, 2) << r.output;
  r = run_clogbox(std::string("figure1 ") + kSmall + " --out " + missing);
  EXPECT_EQ(r.code, 2) << r.output;
  // Nothing left in the test directory but the pictures of the other tests (no temporaries).
  for (const auto& entry : fs::directory_iterator(*dir_))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(SnapshotCli, UnknownViewIsAUsageError) {
  const std::string png = path("bad_view.png");
  const CliResult r =
      run_clogbox(std::string("snapshot ") + kSmall + " --view sideways --png " + png);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--view"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace clogbox::render
