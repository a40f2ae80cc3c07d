// Runs a shell command or the clogbox program (CLOGBOX_EXE, with no display) for the render CLI
// tests, capturing stdout and stderr together and the exit code.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace clogbox::render {

struct CliResult {
  int code = -1;
  std::string output;
};

inline CliResult shell(const std::string& cmd) {
  CliResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) r.output += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `env` holds extra VAR=value assignments for the program's environment.
inline CliResult run_clogbox(const std::string& args, const std::string& env = "") {
  return shell("env -u DISPLAY " + env + " " + std::string(CLOGBOX_EXE) + " " + args);
}

}  // namespace clogbox::render
