#include "cli_helpers.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "clogbox/file_io.h"
#include "clogbox/journal.h"

extern char** environ;

namespace clitest {

namespace {

pid_t spawn(const std::vector<std::string>& args, const std::string& out, const std::string& err) {
  std::vector<std::string> all = {CLOGBOX_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, CLOGBOX_BIN, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " CLOGBOX_BIN);
  return pid;
}

std::string unique_name(const std::string& name) {
  static std::atomic<int> counter{0};
  return "clogbox_cli_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
}

}  // namespace

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

Output run(const std::vector<std::string>& args) {
  TempDir tmp("io");
  const pid_t pid = spawn(args, tmp / "out", tmp / "err");
  Output o;
  o.code = wait_for(pid);
  o.out = slurp(tmp / "out");
  o.err = slurp(tmp / "err");
  return o;
}

pid_t start(const std::vector<std::string>& args) { return spawn(args, "/dev/null", "/dev/null"); }

TempDir::TempDir(const std::string& name)
    : path((std::filesystem::temp_directory_path() / unique_name(name)).string()) {
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

std::string slurp(const std::string& path) { return clogbox::read_file(path).value_or(""); }

int count_lines(const std::string& path) {
  const std::string s = slurp(path);
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

bool exists(const std::string& path) { return std::filesystem::exists(path); }

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
  std::istringstream in(slurp(path));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(split_csv_line(line));
  return rows;
}

std::vector<std::string> comparable_runs(const std::string& journal_path) {
  // Text, not parsed records: the lines themselves must agree, minus the timing columns.
  std::istringstream in(slurp(journal_path));
  std::string header, line;
  std::getline(in, header);
  const auto names = split_csv_line(header);
  std::vector<bool> keep(names.size(), true);
  for (size_t i = 0; i < names.size(); ++i)
    for (const auto& wall : clogbox::journal_timing_columns())
      if (names[i] == wall) keep[i] = false;
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // a torn last line (no '\n') is not a run
    const auto f = split_csv_line(line);
    std::string kept;
    for (size_t i = 0; i < f.size(); ++i)
      if (i >= keep.size() || keep[i]) kept += f[i] + ",";
    out.push_back(kept);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> tiny_silo() {
  return {"--grains", "60", "--width", "8", "--height", "12", "--clog-timeout", "0.5"};
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace clitest
