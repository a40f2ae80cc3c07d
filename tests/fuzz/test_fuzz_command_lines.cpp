// Fuzzing the command lines of both programs with generated malformed inputs: random bytes,
// truncations, wrong types, extreme numbers, deep nesting. Each input is either accepted or refused
// with the parser's own error type and a one-line message; nothing crashes, hangs or throws
// anything else. Seeded (CLOGBOX_FUZZ_SEED overrides the seed), so a failure can be replayed.
#include <gtest/gtest.h>

#include "fuzz_generators.h"
#ifdef CLOGBOX_FUZZ_VIEWER
#include "options.h"
#endif

using namespace clogbox;
using namespace clogbox::fuzz;

TEST(Fuzz, ConfigFlagsOfClogboxAreAcceptedOrRefusedInOneLine) {
  Gen g(seed() + 4);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("clogbox_fuzz_flags_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::create_directories(dir);
  const auto files = fuzz_config_files(g, dir);
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    CLI::App app{"fuzz"};
    cli::ConfigOptions options;
    cli::add_config_flags(app, options);
    std::vector<std::string> args = flag_args(g, files);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
    try {
      app.parse(reversed);
      (void)cli::resolve_config(options, /*check=*/true);
      ++accepted;
    } catch (const CLI::ParseError& e) {
      // Printed by clogbox through escape_control: one line whatever the value held.
      EXPECT_TRUE(one_line(escape_control(e.what()))) << "args #" << i;
    } catch (const cli::UsageError& e) {
      EXPECT_TRUE(one_line(e.what())) << "args #" << i;
    } catch (const ConfigFileError& e) {
      EXPECT_TRUE(one_line(e.what())) << "args #" << i;
    } catch (const std::exception& e) {
      std::string all;
      for (const auto& a : args) all += " [" + escape_control(a) + "]";
      ADD_FAILURE() << "args" << all << " threw " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_GT(accepted, 0);
  std::filesystem::remove_all(dir);
}

#ifdef CLOGBOX_FUZZ_VIEWER
TEST(Fuzz, TheViewersCommandLineNeverThrows) {
  Gen g(seed() + 5);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("clogbox_fuzz_viewer_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::create_directories(dir);
  const auto files = fuzz_config_files(g, dir);
  const std::vector<std::string> own = {"--timeout",         "--window-width", "--screenshot-runs",
                                        "--screenshot-when", "--colour",       "--auto"};
  for (int i = 0; i < 2000; ++i) {
    std::vector<std::string> args = {"clogbox-viewer"};
    for (auto& a : flag_args(g, files)) args.push_back(std::move(a));
    if (g.chance(0.5)) {
      args.push_back(g.pick(own));
      args.push_back(g.nasty());
    }
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    viewer::ViewerOptions options;
    viewer::ParseResult r;
    ASSERT_NO_THROW(r = viewer::parse_options(static_cast<int>(argv.size()), argv.data(), options))
        << "args #" << i;
    if (r.exit) {
      EXPECT_TRUE(r.code == 0 || r.code == 2) << r.code;
      if (r.code == 2) {
        EXPECT_TRUE(one_line(r.message)) << "args #" << i;
      }
    }
  }
  std::filesystem::remove_all(dir);
}
#endif
