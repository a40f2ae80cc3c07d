// Checks a clogbox-viewer window screenshot: not blank, the panels are there (dark ImGui windows
// with text at the sides), the silo view shows grains, and (with --arch) the arch colour of the
// snapshots appears in the silo view, not just in the status text; with --line-of-sight, the unclog
// protocol's line-of-sight ring colour too; with --replayed, the green "replayed exactly" line in
// the status panel (--replay). Used by screenshot_test.sh.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "clogbox/render/image.h"
#include "clogbox/render/style.h"
#include "layout.h"
#include "replay_table.h"

using clogbox::render::Color;
using clogbox::render::Image;

namespace {

bool near(const uint8_t* p, Color c, int tolerance) {
  return std::abs(p[0] - static_cast<int>(std::lround(c.r * 255))) <= tolerance &&
         std::abs(p[1] - static_cast<int>(std::lround(c.g * 255))) <= tolerance &&
         std::abs(p[2] - static_cast<int>(std::lround(c.b * 255))) <= tolerance;
}

struct Counts {
  long total = 0, dark = 0, bright = 0, grain = 0, arch = 0, sight = 0, replayed = 0;
};

Counts count(const Image& img, const clogbox::viewer::Rect& r) {
  const clogbox::render::Style style;
  Counts c;
  for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h) && y < img.height; ++y)
    for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w) && x < img.width; ++x) {
      const uint8_t* p = img.pixel(x, y);
      ++c.total;
      const int lum = (p[0] + p[1] + p[2]) / 3;
      c.dark += lum < 45;
      c.bright += lum > 200;
      c.grain += near(p, style.grain, 24);
      c.arch += near(p, style.arch, 30);
      c.sight += near(p, style.line_of_sight, 30);
      c.replayed += near(p, clogbox::viewer::kReplayExactColor, 20);
    }
  return c;
}

int fail(const std::string& why) {
  std::fprintf(stderr, "png_check: FAIL: %s\n", why.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: png_check FILE.png [--arch] [--line-of-sight] [--replayed]\n");
    return 2;
  }
  bool want_arch = false, want_sight = false, want_replayed = false;
  for (int i = 2; i < argc; ++i) {
    want_arch = want_arch || std::string(argv[i]) == "--arch";
    want_sight = want_sight || std::string(argv[i]) == "--line-of-sight";
    want_replayed = want_replayed || std::string(argv[i]) == "--replayed";
  }
  Image img;
  try {
    img = clogbox::render::read_png(argv[1]);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  std::set<uint32_t> colours;
  for (int i = 0; i < img.width * img.height; i += 7) {
    const uint8_t* p = img.rgba.data() + static_cast<size_t>(i) * 4;
    colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
  }
  // The screenshot is of the whole window at scale 1 (Xvfb has no HiDPI).
  const auto layout = clogbox::viewer::layout_window(img.width, img.height, 1);
  // The right panel's lower part holds the (white) plots once avalanches are recorded: its status
  // text at the top is what must be there.
  clogbox::viewer::Rect status = layout.right;
  status.h *= 0.2f;
  const Counts left = count(img, layout.left), right = count(img, status);
  const Counts scene = count(img, layout.scene);
  const long replayed = count(img, layout.right).replayed;  // the plots have no such green
  std::printf(
      "png_check: %dx%d, %zu colours; left panel dark %.0f%% text %.1f%%; scene grains %ld "
      "px, arch %ld px, line of sight %ld px; status replay-green %ld px\n",
      img.width, img.height, colours.size(), 100.0 * left.dark / left.total,
      100.0 * left.bright / left.total, scene.grain, scene.arch, scene.sight, replayed);
  if (colours.size() < 20) return fail("the picture is (nearly) blank");
  for (const auto* panel : {&left, &right}) {
    if (panel->dark < panel->total / 2) return fail("no ImGui panel at the side of the window");
    if (panel->bright < panel->total / 1000) return fail("a panel without text");
  }
  if (scene.grain < 500) return fail("no grains in the silo view");
  if (want_arch && scene.arch < 100) return fail("no arch highlighted in the silo view");
  if (want_sight && scene.sight < 100)
    return fail("no line-of-sight grains highlighted in the silo view");
  if (want_replayed && replayed < 20)
    return fail("no green \"replayed exactly\" line in the status panel");
  std::printf("png_check: OK\n");
  return 0;
}
