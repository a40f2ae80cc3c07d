// `clogbox reproduce` and `clogbox plot` on a tiny custom preset: every CSV and PNG is written, the
// PNGs decode at the requested size with each shape's curve drawn inside the axes, the numbers
// behind the figures are the journal's statistics, 3 shards merged by plot equal one unsharded
// run, and a SIGKILLed sweep resumed equals an uninterrupted one.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_helpers.h"
#include "clogbox/journal.h"
#include "clogbox/statistics.h"
#include "reproduce_test_preset.h"

// The PNG decoder, compiled privately into this test (Debian's libstb headers).
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

using namespace clitest;
using nlohmann::json;

namespace {

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return rgb.data() + 3 * (y * width + x); }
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

// Okabe-Ito colours of figures.h, in 8 bits: the shapes of the test preset.
const std::map<std::string, std::array<int, 3>> kShapeRgb = {{"disk", {0, 0, 0}},
                                                             {"triangle", {230, 159, 0}},
                                                             {"square", {86, 180, 233}},
                                                             {"pentagon", {0, 158, 115}}};

// Pixels within `tolerance` of `rgb` inside the rectangle, outside `hole` (the legend).
int count_colour(const Png& png, std::array<int, 3> rgb, const json& rect, const json& hole,
                 int tolerance = 24) {
  int n = 0;
  const int x0 = std::max(0, int(rect[0].get<double>()) + 3);
  const int y0 = std::max(0, int(rect[1].get<double>()) + 3);
  const int x1 = std::min(png.width, int(rect[2].get<double>()) - 3);
  const int y1 = std::min(png.height, int(rect[3].get<double>()) - 3);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      // The legend box and its padding (the rectangle of its rows, widened).
      if (!hole.is_null() && x >= hole[0].get<double>() - 12 && x <= hole[2].get<double>() + 12 &&
          y >= hole[1].get<double>() - 12 && y <= hole[3].get<double>() + 12)
        continue;
      const unsigned char* p = png.at(x, y);
      if (std::abs(p[0] - rgb[0]) <= tolerance && std::abs(p[1] - rgb[1]) <= tolerance &&
          std::abs(p[2] - rgb[2]) <= tolerance)
        ++n;
    }
  return n;
}

// The reference: one uninterrupted reproduce, shared by the tests.
class Reproduce : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("reproduce");
    std::ofstream(*dir_ / "tiny.json") << kPreset;
    const Output o = run(reproduce(preset(), *dir_ / "r", {"--threads", "2"}));
    ASSERT_EQ(o.code, 0) << o.err;
    stdout_ = new std::string(o.out);
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete stdout_;
  }
  static std::string preset() { return *dir_ / "tiny.json"; }
  static std::string ref(const std::string& leaf) { return *dir_ / ("r/" + leaf); }
  static TempDir* dir_;
  static std::string* stdout_;
};
TempDir* Reproduce::dir_ = nullptr;
std::string* Reproduce::stdout_ = nullptr;

}  // namespace

TEST_F(Reproduce, WritesEveryCsvAndPng) {
  for (const char* f :
       {"runs.csv", "batch.json", "summary.csv", "distribution.csv", "metadata.json",
        "reproduce.json", "figure2.csv", "figure2.png", "figure3.csv", "figure3.png",
        "figure1_montage.png", "clog_window.csv", "figures_layout.json"})
    EXPECT_TRUE(exists(ref(f))) << f;
  EXPECT_EQ(count_lines(ref("runs.csv")), 1 + 24);
  EXPECT_EQ(count_lines(ref("summary.csv")), 1 + 8);
  // The batch's summary table, then what reproduce wrote.
  EXPECT_NE(stdout_->find("clog window: ended asleep in"), std::string::npos) << *stdout_;
  EXPECT_NE(stdout_->find("figure3.png"), std::string::npos) << *stdout_;
  const json info = json::parse(slurp(ref("reproduce.json")));
  EXPECT_EQ(info.at("figures").at("montage_aperture"), 2.5);
  EXPECT_EQ(info.at("description"), "test preset: a tiny silo");
  // The preset's config went to the batch: the manifest has its grains and seed.
  const json meta = json::parse(slurp(ref("metadata.json")));
  EXPECT_EQ(meta.at("config").at("grains"), 60);
  EXPECT_EQ(meta.at("sweep").at("runs"), 3);
  // Window endings add up to the runs that discharged.
  const auto window = csv_rows(ref("clog_window.csv"));
  ASSERT_EQ(window.size(), 1u + 8u);
  EXPECT_EQ(window[0][3], "ended_asleep");
  for (size_t i = 1; i < window.size(); ++i)
    EXPECT_EQ(std::stoi(window[i][3]) + std::stoi(window[i][4]) + std::stoi(window[i][5]),
              std::stoi(window[i][2]));
}

TEST_F(Reproduce, PngsDecodeAtTheRequestedSizeWithEveryCurve) {
  const json layouts = json::parse(slurp(ref("figures_layout.json")));
  const std::map<std::string, std::pair<int, int>> sizes = {{"figure2.png", {600, 450}},
                                                            {"figure3.png", {800, 400}},
                                                            {"figure1_montage.png", {600, 300}}};
  for (const auto& [name, size] : sizes) {
    const Png png = decode(ref(name));
    ASSERT_EQ(png.width, size.first) << name;
    ASSERT_EQ(png.height, size.second) << name;
  }
  // Figure 2: every shape's markers (and fit line) inside the axes, outside the legend.
  const auto f2rows = csv_rows(ref("figure2.csv"));
  const Png f2 = decode(ref("figure2.png"));
  const json& p2 = layouts.at("figure2.png").at("panels").at(0);
  for (const auto& [shape, rgb] : kShapeRgb) {
    const bool plotted =
        std::any_of(f2rows.begin() + 1, f2rows.end(), [&](const auto& r) { return r[0] == shape; });
    if (!plotted) continue;  // all of its avalanches censored at this D: nothing to draw
    EXPECT_GT(count_colour(f2, rgb, p2.at("axes"), p2.at("legend")), 20) << shape;
  }
  // Figure 3: both panels hold every shape's curve (the legend is in the first one only).
  const Png f3 = decode(ref("figure3.png"));
  const json& panels = layouts.at("figure3.png").at("panels");
  ASSERT_EQ(panels.size(), 2u);
  for (const auto& panel : panels)
    for (const auto& [shape, rgb] : kShapeRgb)
      EXPECT_GT(count_colour(f3, rgb, panel.at("axes"), panel.at("legend")), 20) << shape;
  // The montage: the arch is red (render Style's arch colour) in every panel's picture.
  const Png m = decode(ref("figure1_montage.png"));
  const json whole = {0, 0, m.width, m.height};
  EXPECT_GT(count_colour(m, {219, 46, 36}, whole, nullptr, 30), 30);
}

TEST_F(Reproduce, FigureNumbersAreTheJournalsStatistics) {
  const auto records = clogbox::read_journal(ref("runs.csv")).records;
  const auto groups = clogbox::journal_statistics(records, {15, 50});
  // Figure 3: one line per (N, shape, D), equal to the journal's J_N and Wilson bounds.
  const auto f3 = csv_rows(ref("figure3.csv"));
  ASSERT_EQ(f3[0], (std::vector<std::string>{"D", "shape", "N", "J", "low", "high", "n"}));
  ASSERT_EQ(f3.size(), 1u + 2 * groups.size());
  for (size_t i = 1; i < f3.size(); ++i) {
    const auto& r = f3[i];
    const auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& g) {
      return clogbox::shape_name(g.shape) == r[1] && g.aperture == std::stod(r[0]);
    });
    ASSERT_NE(g, groups.end()) << r[1] << " " << r[0];
    const clogbox::Proportion& j = g->summary.jamming.at(std::stoi(r[2]));
    EXPECT_DOUBLE_EQ(std::stod(r[3]), j.value);
    EXPECT_DOUBLE_EQ(std::stod(r[4]), j.low);
    EXPECT_DOUBLE_EQ(std::stod(r[5]), j.high);
    EXPECT_EQ(std::stoll(r[6]), j.trials);
  }
  // Figure 2 at D = 3.5: each shape's bins hold exactly its clogs there, normalised by all its
  // avalanches, and its tail is the journal's censored fit.
  const auto f2 = csv_rows(ref("figure2.csv"));
  std::map<std::string, int64_t> binned;
  std::map<std::string, double> fraction;
  for (size_t i = 1; i < f2.size(); ++i) {
    EXPECT_EQ(f2[i][1], "3.5");
    binned[f2[i][0]] += std::stoll(f2[i][5]);
    const double width = std::stod(f2[i][3]) - std::stod(f2[i][2]);
    fraction[f2[i][0]] += std::stod(f2[i][6]) * width;
  }
  for (const auto& g : groups) {
    if (g.aperture != 3.5) continue;
    const std::string shape = clogbox::shape_name(g.shape);
    int64_t clogs = 0;
    std::vector<clogbox::AvalancheSample> samples;
    for (const auto& r : records)
      if (r.shape == g.shape && r.aperture == 3.5) {
        samples.push_back({r.s, r.outcome != clogbox::Outcome::kClogged});
        clogs += r.outcome == clogbox::Outcome::kClogged;
      }
    EXPECT_EQ(binned[shape], clogs) << shape;
    EXPECT_NEAR(fraction[shape], double(clogs) / double(samples.size()), 1e-9) << shape;
    const auto tail = clogbox::fit_exponential_tail(samples, clogbox::default_tail_start(samples));
    for (size_t i = 1; i < f2.size(); ++i) {
      if (f2[i][0] != shape || !tail.ok) continue;
      EXPECT_DOUBLE_EQ(std::stod(f2[i][9]), tail.scale);
    }
  }
}

TEST_F(Reproduce, ThreeShardsMergedByPlotEqualOneRun) {
  TempDir dir("shards");
  std::vector<std::string> inputs;
  for (int i = 0; i < 3; ++i) {
    // Appended: "s" + std::to_string(i) trips GCC 12's -Wrestrict false positive.
    const std::string out = dir / std::string("s").append(std::to_string(i));
    const Output o =
        run(reproduce(preset(), out, {"--threads", "1", "--shard", std::to_string(i) + "/3"}));
    ASSERT_EQ(o.code, 0) << o.err;
    inputs.push_back(out);
    // A shard's figures say they are one shard.
    EXPECT_TRUE(exists(out + "/figure3.png"));
  }
  const Output merged =
      run(concat(concat({"plot"}, inputs), concat({"--out", dir / "m"}, small_figures())));
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(comparable_runs(dir / "m/runs.csv"), comparable_runs(ref("runs.csv")));
  for (const char* f :
       {"summary.csv", "distribution.csv", "figure2.csv", "figure3.csv", "clog_window.csv"})
    EXPECT_EQ(slurp(dir / ("m/" + std::string(f))), slurp(ref(f))) << f;
  EXPECT_TRUE(exists(dir / "m/figure1_montage.png"));
}

TEST_F(Reproduce, PlotRemakesTheFiguresFromTheJournalAlone) {
  TempDir dir("plot");
  std::filesystem::create_directories(dir / "p");
  for (const char* f : {"runs.csv", "batch.json", "reproduce.json"})
    std::filesystem::copy(ref(f), dir / ("p/" + std::string(f)));
  const Output o = run(concat({"plot", dir / "p"}, small_figures()));
  ASSERT_EQ(o.code, 0) << o.err;
  for (const char* f : {"figure2.csv", "figure3.csv", "clog_window.csv", "figures_layout.json"})
    EXPECT_EQ(slurp(dir / ("p/" + std::string(f))), slurp(ref(f))) << f;
  // Deterministic pictures too: the montage is rebuilt from the runs' seeds.
  for (const char* f : {"figure2.png", "figure3.png", "figure1_montage.png"})
    EXPECT_EQ(slurp(dir / ("p/" + std::string(f))), slurp(ref(f))) << f;
}

TEST_F(Reproduce, KilledAndResumedEqualsUninterrupted) {
  TempDir dir("kill");
  const std::string journal = dir / "k/runs.csv";
  const pid_t pid = start(reproduce(preset(), dir / "k", {"--threads", "2"}));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_lines(journal) < 1 + 5 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  const int before = count_lines(journal) - 1;
  ASSERT_GE(before, 5);
  ASSERT_LT(before, 24) << "the sweep finished before it could be killed";
  EXPECT_FALSE(exists(dir / "k/figure3.png"));
  const Output o = run(reproduce(preset(), dir / "k", {"--threads", "2", "--resume"}));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(comparable_runs(journal), comparable_runs(ref("runs.csv")));
  for (const char* f : {"summary.csv", "figure2.csv", "figure3.csv"})
    EXPECT_EQ(slurp(dir / ("k/" + std::string(f))), slurp(ref(f))) << f;
}
