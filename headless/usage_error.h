// The two ways a clogbox command ends early on purpose, without the flag parser: files that only
// refuse input or pass on an exit code include this instead of commands.h, so they do not compile
// CLI11 (several seconds per file at -O3).
#pragma once

#include <stdexcept>

namespace clogbox::cli {

// Exit code of every error in the user's input (flags, config file, journals given to --resume).
inline constexpr int kUsageExitCode = 2;

// An error the user can fix: main prints it as one line on stderr and exits with kUsageExitCode.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown by a command that has already said what happened and wants a given exit code (a batch
// stopped by SIGTERM exits 143, as the signal's default would).
struct ExitStatus {
  int code = 0;
};

}  // namespace clogbox::cli
