#include "reproduce_batch.h"

#include <CLI/CLI.hpp>

#include "commands.h"

namespace clogbox::cli {

namespace {

void parse_as(const std::string& command, std::vector<std::string> args,
              const std::function<void(CLI::App&)>& add) {
  CLI::App app{"clogbox (internal)"};
  app.name("clogbox");
  add(app);
  args.insert(args.begin(), command);
  // CLI11 takes the arguments in reverse order.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw UsageError(command + ": " + e.what());
  }
}

}  // namespace

void run_batch_subcommand(const std::vector<std::string>& args,
                          std::vector<std::shared_ptr<BatchPlugin>> plugins) {
  parse_as("batch", args, [&](CLI::App& app) { add_batch_command(app, std::move(plugins)); });
}

void run_stats_subcommand(const std::vector<std::string>& args) {
  parse_as("stats", args, [](CLI::App& app) { add_stats_command(app); });
}

}  // namespace clogbox::cli
