// clogbox: the command-line program. Each subcommand lives in its own cmd_<name>.cpp and is added
// here explicitly; errors in the user's input exit with code 2 and a one-line message.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "batch_plugin.h"
#include "clogbox/config_io.h"
#include "commands.h"
#include "gl_flag.h"

namespace {

using namespace clogbox::cli;

// The program's commands and its one-line error form.
void add_commands(CLI::App& app, const std::vector<std::shared_ptr<BatchPlugin>>& batch_plugins) {
  app.name("clogbox");
  // The version, the off-screen GL backends built and the one `--gl auto` takes on this machine.
  app.set_version_flag("--version", [] { return version_text(); });
  app.require_subcommand(1);
  // One rule for every flag of every command: given twice, the last one wins, as for the
  // configuration flags, so that a job script can append overrides to a common command line.
  // Subcommands copy these defaults when they are added, below.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  // Parse errors in the same one-line form as every other input error, with the command's help.
  app.failure_message([](const CLI::App* top, const CLI::Error& e) {
    std::string command;
    for (const CLI::App* sub : top->get_subcommands()) command = " " + sub->get_name();
    return "clogbox: error: " + clogbox::escape_control(e.what()) + " (see clogbox" + command +
           " --help)\n";
  });

  add_run_command(app);
  add_batch_command(app, batch_plugins);
  add_stats_command(app);
  add_reproduce_command(app);
  add_plot_command(app);
  add_compare_command(app);
  add_study_command(app);
  add_validate_command(app);
  add_snapshot_command(app);
  add_movie_command(app);
  add_figure1_command(app);
}

// CLI11 reports a mistyped subcommand as a missing one: name it, with the list.
bool unknown_subcommand(CLI::App& app, int argc, char** argv) {
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "clogbox: error: unknown subcommand '%s'; allowed: %s\n",
                   clogbox::escape_control(argv[1]).c_str(), names.c_str());
      return true;
    }
  }

  return false;
}

// Parses and runs the command: its exit code, input errors as 2 with a one-line message.
int run_command(CLI::App& app, int argc, char** argv) {
  int code = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with code 0; every real parse error exits 2.
    const int code = app.exit(e);
    return code == 0 ? 0 : kUsageExitCode;
  } catch (const ExitStatus& e) {
    code = e.code;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "clogbox: error: %s\n", clogbox::escape_control(e.what()).c_str());
    return kUsageExitCode;
  } catch (const clogbox::BatchError& e) {  // the batch library's usage errors
    std::fprintf(stderr, "clogbox: error: %s\n", clogbox::escape_control(e.what()).c_str());
    return kUsageExitCode;
  } catch (const clogbox::ConfigFileError& e) {
    std::fprintf(stderr, "clogbox: error: %s\n", clogbox::escape_control(e.what()).c_str());
    return kUsageExitCode;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clogbox: failed: %s\n", clogbox::escape_control(e.what()).c_str());
    return 1;
  } catch (...) {  // the last guard: nothing ends the program with an uncaught exception
    std::fprintf(stderr, "clogbox: failed: an unexpected error\n");
    return 1;
  }
  return code;
}

// Output that could not be written (a full disk, `> /dev/full`) is an error, not a success.
int check_stdout(int code) {
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    // errno still says why, unless something else set it since the failed write.
    const int err = errno == ENOSPC || errno == EIO || errno == EPIPE || errno == EFBIG ||
                            errno == EDQUOT || errno == EBADF
                        ? errno
                        : 0;
    std::fprintf(stderr, "clogbox: failed: cannot write to standard output%s%s\n", err ? ": " : "",
                 err ? std::strerror(err) : "");
    return 1;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"clogbox " CLOGBOX_VERSION
               ": clogging of grains in a 2D silo (Box2D). Lengths in grain diameters d, times "
               "in seconds."};
  // The plugins outlive the parse: the batch command holds them.
  const std::vector<std::shared_ptr<BatchPlugin>> batch_plugins{make_dump_batch_plugin(),
                                                                make_snapshot_batch_plugin()};
  add_commands(app, batch_plugins);
  if (unknown_subcommand(app, argc, argv)) return kUsageExitCode;
  return check_stdout(run_command(app, argc, argv));
}
