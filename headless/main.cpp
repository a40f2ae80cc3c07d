// clogbox: the command-line program. Each subcommand lives in its own cmd_<name>.cpp and is added
// here explicitly; errors in the user's input exit with code 2 and a one-line message.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "batch_plugin.h"
#include "clogbox/config_io.h"
#include "commands.h"
#include "gl_flag.h"

int main(int argc, char** argv) {
  using namespace clogbox::cli;
  CLI::App app{"clogbox " CLOGBOX_VERSION
               ": clogging of grains in a 2D silo (Box2D). Lengths in grain diameters d, times "
               "in seconds."};
  app.name("clogbox");
  // The version, the off-screen GL backends built and the one `--gl auto` takes on this machine.
  app.set_version_flag("--version", [] { return version_text(); });
  app.require_subcommand(1);
  // Parse errors in the same one-line form as every other input error.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "clogbox: error: " + std::string(e.what()) + " (see clogbox <command> --help)\n";
  });

  std::vector<std::shared_ptr<BatchPlugin>> batch_plugins;
#ifdef CLOGBOX_HAS_SNAPSHOT
  batch_plugins.push_back(make_snapshot_batch_plugin());
#endif

  add_run_command(app);
  add_batch_command(app, batch_plugins);
  add_stats_command(app);
  add_reproduce_command(app);
  add_plot_command(app);
  add_compare_command(app);
#ifdef CLOGBOX_HAS_SNAPSHOT
  add_snapshot_command(app);
#endif
#ifdef CLOGBOX_HAS_FIGURE1
  add_figure1_command(app);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with code 0; every real parse error exits 2.
    const int code = app.exit(e);
    return code == 0 ? 0 : kUsageExitCode;
  } catch (const ExitStatus& e) {
    return e.code;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "clogbox: error: %s\n", e.what());
    return kUsageExitCode;
  } catch (const clogbox::ConfigFileError& e) {
    std::fprintf(stderr, "clogbox: error: %s\n", e.what());
    return kUsageExitCode;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clogbox: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
