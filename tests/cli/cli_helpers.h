// Running the clogbox binary from a test: arguments in, exit code and output out.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace clitest {

struct Output {
  int code = -1;  // exit code, or 128 + signal
  std::string out, err;
};

// Runs CLOGBOX_BIN with `args` and waits for it.
Output run(const std::vector<std::string>& args);

// Starts CLOGBOX_BIN with `args` in the background, stdout and stderr to /dev/null.
pid_t start(const std::vector<std::string>& args);
// Waits for a started process; returns its exit code, or 128 + signal.
int wait_for(pid_t pid);

// A fresh empty directory under the temp dir, removed by the destructor.
struct TempDir {
  explicit TempDir(const std::string& name);
  ~TempDir();
  std::string path;
  std::string operator/(const std::string& leaf) const { return path + "/" + leaf; }
};

std::string slurp(const std::string& path);
// The cells of one CSV line (no quoting in clogbox's files); a trailing ',' is a last empty cell.
std::vector<std::string> split_csv_line(const std::string& line);
// Every line of a CSV file (its header first), split.
std::vector<std::vector<std::string>> csv_rows(const std::string& path);
int count_lines(const std::string& path);
bool exists(const std::string& path);

// The journal's run lines without the timing columns, sorted: what identical batches share.
std::vector<std::string> comparable_runs(const std::string& journal_path);

// The flags of a silo small enough for a CLI test to take seconds.
std::vector<std::string> tiny_silo();
std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b);

}  // namespace clitest
