// `clogbox compare REFILL_DIR UNCLOG_DIR --out FILE.png` on a tiny refill batch and a tiny unclog
// batch: the PNG decodes at the requested size with both shapes' colours in both panels, the CSV
// holds the journals' statistics, and arguments in the wrong order exit 2 with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "cli_helpers.h"
#include "clogbox/config.h"
#include "clogbox/journal.h"
#include "clogbox/statistics.h"

// The PNG decoder, compiled privately into this test (Debian's libstb headers).
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

using namespace clitest;

namespace {

std::vector<std::string> tiny_batch(const std::string& out, std::vector<std::string> extra = {}) {
  return concat(concat({"batch", "--shapes", "disk,square", "--apertures", "1.8,2.5", "--runs", "2",
                        "--threads", "2", "--out", out},
                       tiny_silo()),
                extra);
}

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

Png decode(const std::string& path) {
  Png p;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &p.width, &p.height, &channels, 3);
  if (data == nullptr) return {};
  p.rgb.assign(data, data + 3 * p.width * p.height);
  stbi_image_free(data);
  return p;
}

// Pixels within `tolerance` of `rgb` with x in [x0, x1).
int count_colour(const Png& png, std::array<int, 3> rgb, int x0, int x1, int tolerance) {
  int n = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = png.rgb.data() + 3 * (y * png.width + x);
      if (std::abs(p[0] - rgb[0]) <= tolerance && std::abs(p[1] - rgb[1]) <= tolerance &&
          std::abs(p[2] - rgb[2]) <= tolerance)
        ++n;
    }
  return n;
}

class Compare : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("compare");
    const Output a = run(tiny_batch(*dir_ / "A"));
    ASSERT_EQ(a.code, 0) << a.err;
    const Output b = run(tiny_batch(*dir_ / "B", {"--protocol", "unclog", "--avalanches", "3"}));
    ASSERT_EQ(b.code, 0) << b.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
};
TempDir* Compare::dir_ = nullptr;

}  // namespace

TEST_F(Compare, DrawsBothProtocolsAndWritesTheirStatistics) {
  const Output o = run({"compare", *dir_ / "A", *dir_ / "B", "--out", *dir_ / "cmp.png", "--size",
                        "800x400", "--supersample", "1"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("cmp.csv"), std::string::npos) << o.out;

  const Png png = decode(*dir_ / "cmp.png");
  ASSERT_EQ(png.width, 800);
  ASSERT_EQ(png.height, 400);
  // Both panels (left and right half) hold both shapes' curves: disk black, square sky blue.
  // Black is matched tightly: the text and frame are dark grey, not black.
  for (const auto& [x0, x1] : {std::pair{0, 400}, std::pair{400, 800}}) {
    EXPECT_GT(count_colour(png, {0, 0, 0}, x0, x1, 6), 20) << "disk in x " << x0 << "-" << x1;
    EXPECT_GT(count_colour(png, {86, 180, 233}, x0, x1, 24), 20)
        << "square in x " << x0 << "-" << x1;
  }

  // The CSV: one line per (protocol, shape, D) with avalanches, equal to journal_statistics.
  const auto rows = csv_rows(*dir_ / "cmp.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"protocol", "shape", "D", "N", "J", "low", "high", "n"}));
  size_t expected_rows = 0;
  for (const auto& [protocol, leaf] : {std::pair{"refill", "A"}, std::pair{"unclog", "B"}}) {
    const auto records = clogbox::read_journal(*dir_ / (std::string(leaf) + "/runs.csv")).records;
    const auto groups = clogbox::journal_statistics(records, {50});
    ASSERT_EQ(groups.size(), 4u) << protocol;
    for (const auto& g : groups) {
      const clogbox::Proportion& j = g.summary.jamming.at(50);
      if (j.trials == 0) continue;
      ++expected_rows;
      const std::string shape = clogbox::shape_name(g.shape);
      bool found = false;
      for (size_t i = 1; i < rows.size(); ++i) {
        const auto& r = rows[i];
        ASSERT_EQ(r.size(), 8u);
        if (r[0] != protocol || r[1] != shape || std::stod(r[2]) != g.aperture) continue;
        found = true;
        EXPECT_EQ(r[3], "50");
        EXPECT_DOUBLE_EQ(std::stod(r[4]), j.value) << protocol << " " << shape;
        EXPECT_DOUBLE_EQ(std::stod(r[5]), j.low);
        EXPECT_DOUBLE_EQ(std::stod(r[6]), j.high);
        EXPECT_EQ(std::stoll(r[7]), j.trials);
      }
      EXPECT_TRUE(found) << protocol << " " << shape << " D = " << g.aperture;
    }
    if (std::string(protocol) == "unclog") {
      // The first avalanche of each fill is not counted.
      int64_t dropped = 0;
      for (const auto& g : groups) dropped += g.dropped_first_of_fill;
      EXPECT_GT(dropped, 0);
    }
  }
  EXPECT_EQ(rows.size(), 1 + expected_rows);
}

TEST_F(Compare, RefusesProtocolsInTheWrongOrderOrAMissingJournal) {
  const std::string out = *dir_ / "swapped.png";
  const Output swapped = run({"compare", *dir_ / "B", *dir_ / "A", "--out", out});
  EXPECT_EQ(swapped.code, 2) << swapped.err;
  EXPECT_NE(swapped.err.find("unclog"), std::string::npos) << swapped.err;
  EXPECT_EQ(std::count(swapped.err.begin(), swapped.err.end(), '\n'), 1) << swapped.err;
  // Both unclog: the second is fine, the first is not refill.
  EXPECT_EQ(run({"compare", *dir_ / "B", *dir_ / "B", "--out", out}).code, 2);
  // Both refill: the second is not unclog.
  EXPECT_EQ(run({"compare", *dir_ / "A", *dir_ / "A", "--out", out}).code, 2);
  // A directory without a journal.
  EXPECT_EQ(run({"compare", *dir_ / "A", dir_->path, "--out", out}).code, 2);
  EXPECT_FALSE(exists(out));
  EXPECT_FALSE(exists(*dir_ / "swapped.csv"));
}
