// How the clogbox program is put together: main.cpp calls one add_<name>_command() per subcommand
// (no static-initialisation registration), and every subcommand that builds a Config takes the
// same flags through add_config_flags(). Errors the user can fix are thrown as UsageError: main
// prints them as one line on stderr and exits with code 2.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/flags/config_flags.h"
#include "usage_error.h"  // UsageError, ExitStatus, kUsageExitCode

namespace clogbox::cli {

// --config FILE plus one flag per Config field, shared with the viewer (clogbox_flags).
using flags::add_config_flags;
using flags::ConfigOptions;
using flags::integer_in;
using flags::non_empty_list;
using flags::real_in;

// --N 15,15,50 -> 15,50: each J_N once, in the order given.
inline void drop_duplicates(std::vector<int>& ns) {
  std::vector<int> kept;
  for (int n : ns)
    if (std::find(kept.begin(), kept.end(), n) == kept.end()) kept.push_back(n);
  ns = std::move(kept);
}

// defaults < --config file < flags. Throws UsageError naming the file and key, or the flag and
// value. With `check`, also runs validate() and throws its errors (every one, on one line).
Config resolve_config(const ConfigOptions& options, bool check = true);

// Throws UsageError if validate(config) finds anything; `context` prefixes the message
// (e.g. "square at D = 9"). With `origin`, a bad value its --config file set names the file.
void check_config(const Config& config, const std::string& context = "",
                  const ConfigOptions* origin = nullptr);

class BatchPlugin;  // batch_plugin.h

// The subcommands. Each adds itself (flags, help, callback) to `app`.
void add_run_command(CLI::App& app);
void add_batch_command(CLI::App& app, std::vector<std::shared_ptr<BatchPlugin>> plugins);
void add_stats_command(CLI::App& app);
// The paper's study and its figures (headless/cmd_reproduce.cpp, headless/cmd_plot.cpp).
void add_reproduce_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_compare_command(CLI::App& app);   // refill vs unclog J_N(D) (cmd_compare.cpp)
void add_study_command(CLI::App& app);     // arms x sweeps of a study file (cmd_study.cpp)
void add_validate_command(CLI::App& app);  // the paper's shape claims (cmd_validate.cpp)

// Rendering commands (headless/cmd_snapshot.cpp, headless/cmd_figure1.cpp).
void add_snapshot_command(CLI::App& app);
void add_figure1_command(CLI::App& app);
void add_movie_command(CLI::App& app);  // cmd_movie.cpp (with the snapshot command)
// `batch --snapshots K` (defined with the snapshot command, cmd_snapshot.cpp).
std::shared_ptr<BatchPlugin> make_snapshot_batch_plugin();
// `batch --dump DIR` (batch_dump.cpp): VTK state dumps of every run.
std::shared_ptr<BatchPlugin> make_dump_batch_plugin();

}  // namespace clogbox::cli
