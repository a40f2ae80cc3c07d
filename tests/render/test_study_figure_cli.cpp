// The figure `clogbox study --report` draws (OUT/study.png): J_N by arm, one series per (shape, D).
// A shape at several apertures is told apart by tint and fill (style_shape_at_aperture): decoded
// here, the figure of a tiny two-arm study of squares at three apertures shows the squares' own
// colour and the tint of their third aperture (which a figure of squares at one aperture has not a
// pixel of); --no-figure draws none.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.h"
#include "clogbox/render/figures.h"
#include "clogbox/render/image.h"
#include "pixels.h"

namespace clogbox::render {
namespace {

namespace fs = std::filesystem;

// Two arms over one sweep of disks and squares at three apertures, two runs each: seconds.
constexpr const char* kStudy = R"({"runs": 2,
  "set": {"grains": 60, "width": 8, "height": 12, "clog-timeout": 0.5},
  "sweeps": [{"name": "mix", "shapes": "disk,square", "apertures": "2.5,3,3.5"}],
  "arms": [{"name": "default"}, {"name": "bouncy", "set": {"restitution-threshold": 0}}]})";

TEST(StudyFigureCli, ShapesAtSeveralAperturesAreDrawnInTheirTints) {
  const fs::path dir =
      fs::temp_directory_path() / ("clogbox_study_fig_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "study.json") << kStudy;
  const std::string out = (dir / "s").string();
  const CliResult quiet = run_clogbox("study " + (dir / "study.json").string() + " --out " + out +
                                      " --threads 2 --quiet --no-figure");
  ASSERT_EQ(quiet.code, 0) << quiet.output;
  EXPECT_FALSE(fs::exists(out + "/study.png")) << "--no-figure drew a figure";

  const CliResult report =
      run_clogbox("study " + (dir / "study.json").string() + " --out " + out + " --report");
  ASSERT_EQ(report.code, 0) << report.output;
  const Image png = read_png(out + "/study.png");
  ASSERT_GT(png.width, 400);
  ASSERT_GT(png.height, 400);

  Series third_square;
  style_shape_at_aperture(third_square, Shape::kSquare, 2);
  EXPECT_GT(test::count_color(png, shape_color(Shape::kSquare), 6), 500) << "the squares' colour";
  EXPECT_GT(test::count_color(png, third_square.color, 6), 500) << "the tint of D = 3.5";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clogbox::render
