// `clogbox snapshot --out FILE.svg` and `clogbox figure1 --out FILE.svg` on small silos: the files
// parse as XML and hold the grains, walls, arch and labels of the run the program reports; a
// --format that contradicts the file's extension is refused with nothing written.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

#include "cli_run.h"
#include "clogbox/file_io.h"
#include "svg_reader.h"

namespace clogbox::render {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& path) { return clogbox::read_file(path).value_or(""); }

class SvgCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("clogbox_svg_cli_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

constexpr const char* kSmall = "--grains 200 --width 12 --height 30";

TEST_F(SvgCli, SnapshotSvgHoldsTheRunsGrainsWallsArchAndLabels) {
  const std::string svg = path("clog.svg");
  const CliResult r = run_clogbox(std::string("snapshot --shape triangle --aperture 3 --seed 5 ") +
                                  kSmall + " --view silo --size 300x700 --out " + svg);
  ASSERT_EQ(r.code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("clogged, s = (\\d+), arch of (\\d+)")))
      << r.output;
  const int passed = std::stoi(m[1]), arch = std::stoi(m[2]);
  const test::SvgDocument doc = test::parse_svg(slurp(svg));
  ASSERT_TRUE(doc.ok) << doc.error;
  // The whole silo is in view: every grain left in it (200 - s, and those passed but not yet
  // removed, which hang below the base) is one triangle.
  const auto grains = doc.find("polygon", "grain");
  EXPECT_GE(static_cast<int>(grains.size()), 200 - passed);
  EXPECT_LE(static_cast<int>(grains.size()), 200);
  EXPECT_EQ(static_cast<int>(doc.find("polygon", "arch").size()), arch);
  for (const auto* g : doc.find("polygon", "arch")) EXPECT_EQ(g->attr("fill"), "#db2e24");
  EXPECT_EQ(doc.find("polygon", "wall").size(), 4u);  // two walls, the base either side of D
  std::set<std::string> texts;
  for (const auto* t : doc.find("text")) texts.insert(t->text);
  EXPECT_TRUE(texts.count("D = 3 d"));
  EXPECT_TRUE(texts.count("5 d") || texts.count("2 d") || texts.count("10 d"));
}

TEST_F(SvgCli, FormatFlagAndExtension) {
  // --format svg with a .png name: refused, one line, nothing written.
  const std::string bad = path("x.png");
  CliResult r = run_clogbox(std::string("snapshot --shape square --aperture 3 ") + kSmall +
                            " --format svg --out " + bad);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--format svg"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(bad));
  // --format svg with no extension writes SVG.
  const std::string plain = path("picture");
  r = run_clogbox(std::string("snapshot --shape square --aperture 3 --seed 2 ") + kSmall +
                  " --size 200x200 --format svg --out " + plain);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(test::parse_svg(slurp(plain)).ok);
  // Neither --out nor --png: refused.
  r = run_clogbox(std::string("snapshot --shape square --aperture 3 ") + kSmall);
  EXPECT_EQ(r.code, 2) << r.output;
}

TEST_F(SvgCli, Figure1SvgHasThreeLabelledPanels) {
  const std::string svg = path("fig1.svg");
  const CliResult r =
      run_clogbox(std::string("figure1 --aperture 3 ") + kSmall + " --size 900x400 --out " + svg);
  ASSERT_EQ(r.code, 0) << r.output;
  const test::SvgDocument doc = test::parse_svg(slurp(svg));
  ASSERT_TRUE(doc.ok) << doc.error;
  EXPECT_EQ(doc.find("polygon", "panel").size(), 3u);
  EXPECT_EQ(doc.find("polygon", "wall").size(), 12u);
  EXPECT_GT(doc.find("polygon", "grain").size(), 30u);
  EXPECT_GE(doc.find("polygon", "arch").size(), 3u * 3u);  // an arch in each panel
  std::set<std::string> texts;
  for (const auto* t : doc.find("text")) texts.insert(t->text);
  for (const char* label : {"(a) triangles", "(b) squares", "(c) pentagons"})
    EXPECT_TRUE(texts.count(label)) << label;
}

TEST_F(SvgCli, PlotFormatSvgWritesTheFiguresAsVectors) {
  const std::string dir = path("batch");
  CliResult r =
      run_clogbox(std::string("batch --shapes square,triangle --apertures 3,4 --runs 2 ") +
                  "--grains 150 --width 10 --height 25 --clog-timeout 1 --threads 2 "
                  "--quiet --out " +
                  dir);
  ASSERT_EQ(r.code, 0) << r.output;
  r = run_clogbox("plot " + dir + " --format svg --montage-aperture 3");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/figure3.png"));
  const test::SvgDocument fig3 = test::parse_svg(slurp(dir + "/figure3.svg"));
  ASSERT_TRUE(fig3.ok) << fig3.error;
  // J_15(D) and J_50(D) of two shapes: a curve per shape and panel, a marker and three bar lines
  // per point.
  EXPECT_EQ(fig3.find("", "curve").size(), 4u);  // two points each: <line>s
  EXPECT_EQ(fig3.find("line", "errorbar").size(), 2u * 2u * 2u * 3u);
  std::set<std::string> texts;
  for (const auto* t : fig3.find("text")) texts.insert(t->text);
  EXPECT_TRUE(texts.count("square") && texts.count("triangle"));
  const test::SvgDocument fig2 = test::parse_svg(slurp(dir + "/figure2.svg"));
  EXPECT_TRUE(fig2.ok) << fig2.error;
  const test::SvgDocument montage = test::parse_svg(slurp(dir + "/figure1_montage.svg"));
  ASSERT_TRUE(montage.ok) << montage.error;
  EXPECT_FALSE(montage.find("polygon", "arch").empty());
}

}  // namespace
}  // namespace clogbox::render
