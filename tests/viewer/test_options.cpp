// The command line: configuration flags shared with clogbox, the viewer's own switches, and a
// clear error with exit status 2 for a bad value.
#include <gtest/gtest.h>

#include "options.h"

using namespace clogbox;
using namespace clogbox::viewer;

namespace {

ParseResult parse(std::vector<const char*> args, ViewerOptions& o) {
  args.insert(args.begin(), "clogbox-viewer");
  return parse_options(static_cast<int>(args.size()), args.data(), o);
}

}  // namespace

TEST(Options, TheAutomatedCheckLine) {
  ViewerOptions o;
  const auto r = parse({"--shape", "square", "--aperture", "3", "--seed", "2", "--auto-open",
                        "--screenshot", "out.png", "--exit-after-clog", "--grains", "120",
                        "--width", "10", "--height", "25", "--clog-timeout", "1"},
                       o);
  ASSERT_FALSE(r.exit) << r.message;
  EXPECT_EQ(o.config.shape, Shape::kSquare);
  EXPECT_EQ(o.config.aperture, 3);
  EXPECT_EQ(o.config.seed, 2u);
  EXPECT_EQ(o.config.grains, 120);
  EXPECT_EQ(o.config.width, 10);
  EXPECT_EQ(o.config.height, 25);
  EXPECT_EQ(o.config.clog_timeout, 1);
  EXPECT_TRUE(o.auto_open);
  EXPECT_TRUE(o.exit_after_clog);
  EXPECT_EQ(o.screenshot, "out.png");
  EXPECT_EQ(o.screenshot_when, ShotWhen::kEnd);
}

TEST(Options, DefaultsAreThePapers) {
  ViewerOptions o;
  ASSERT_FALSE(parse({}, o).exit);
  const Config paper;
  EXPECT_EQ(o.config.grains, paper.grains);
  EXPECT_EQ(o.config.aperture, paper.aperture);
  EXPECT_FALSE(o.auto_open);
}

TEST(Options, BadValuesExit2WithTheReason) {
  struct Case {
    std::vector<const char*> args;
    const char* expect;
  };
  for (const Case& c :
       std::vector<Case>{{{"--shape", "circle"}, "shape"},
                         {{"--aperture", "wide"}, "aperture"},
                         {{"--aperture", "30"}, "aperture"},  // wider than the silo: validate()
                         {{"--friction", "-0.1"}, "friction"},
                         {{"--grains", "0"}, "grains"},
                         {{"--screenshot-when", "soon"}, "screenshot-when"},
                         {{"--no-such-flag"}, "no-such-flag"}}) {
    ViewerOptions o;
    const auto r = parse(c.args, o);
    EXPECT_TRUE(r.exit) << c.args[0];
    EXPECT_EQ(r.code, 2) << c.args[0];
    EXPECT_NE(r.message.find(c.expect), std::string::npos) << r.message;
  }
}

TEST(Options, HelpExits0) {
  ViewerOptions o;
  const auto r = parse({"--help"}, o);
  EXPECT_TRUE(r.exit);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.message.find("--aperture"), std::string::npos);
  EXPECT_NE(r.message.find("--exit-after-clog"), std::string::npos);
}
