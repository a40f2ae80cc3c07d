// A batch directory has one writer at a time; damaged journal values are refused on reading;
// every bad flag value is one line and exit code 2; a lost write is exit code 1.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli_helpers.h"

extern char** environ;

using namespace clitest;

namespace {

int lines_of(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

void expect_one_line_usage_error(const Output& o, const std::string& says,
                                 const std::string& what) {
  EXPECT_EQ(o.code, 2) << what << "\n" << o.err;
  EXPECT_NE(o.err.find(says), std::string::npos) << what << "\nstderr: " << o.err;
  EXPECT_EQ(lines_of(o.err), 1) << what << "\nstderr: " << o.err;
  EXPECT_EQ(o.err.find("terminate"), std::string::npos) << what;
}

// 1 shape x 1 aperture x `runs` runs of the tiny silo.
std::vector<std::string> small_batch(const std::string& out, const std::string& runs = "3") {
  return concat({"batch", "--out", out, "--apertures", "3", "--runs", runs, "--seed", "3",
                 "--quiet", "--threads", "1"},
                tiny_silo());
}

// Holds DIR/clogbox.lock as a clogbox process would (flock + pid), until destroyed.
struct HeldLock {
  explicit HeldLock(const std::string& dir) {
    fd = ::open((dir + "/clogbox.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    const std::string text = std::to_string(::getpid()) + " test\n";
    EXPECT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  }
  ~HeldLock() { ::close(fd); }
  int fd = -1;
};

// Runs CLOGBOX_BIN with stdout to `out_path` (e.g. /dev/full); returns the exit code and stderr.
Output run_with_stdout(const std::vector<std::string>& args, const std::string& out_path) {
  TempDir tmp("stdout");
  std::vector<std::string> all = {CLOGBOX_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string err = tmp / "err";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, CLOGBOX_BIN, &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  Output o;
  o.code = wait_for(pid);
  o.err = slurp(err);
  return o;
}

}  // namespace

// --- (1) the batch-directory lock ---

TEST(CliLock, EveryWriterIsRefusedWhileAnotherHoldsTheDirectory) {
  TempDir dir("lock");
  const std::string b = dir / "b";
  ASSERT_EQ(run(small_batch(b)).code, 0);
  EXPECT_FALSE(exists(b + "/clogbox.lock")) << "the lock file is removed when the batch ends";
  const std::string journal = slurp(b + "/runs.csv"), summary = slurp(b + "/summary.csv");
  const std::string pid = "pid " + std::to_string(::getpid());
  {
    HeldLock held(b);
    expect_one_line_usage_error(run(concat(small_batch(b), {"--resume"})), pid, "batch --resume");
    expect_one_line_usage_error(run(small_batch(b)), pid, "batch");
    expect_one_line_usage_error(run({"stats", b, "--N", "10"}), pid, "stats DIR");
    expect_one_line_usage_error(run({"plot", b}), pid, "plot DIR");
    expect_one_line_usage_error(
        run(concat({"reproduce", "--preset", "quick", "--out", b, "--resume", "--quiet"},
                   tiny_silo())),
        pid, "reproduce");
    // A new directory for stats --out, held before stats gets there.
    std::filesystem::create_directories(dir / "merged");
    HeldLock merged(dir / "merged");
    expect_one_line_usage_error(run({"stats", b, "--out", dir / "merged"}), pid, "stats --out");
    EXPECT_FALSE(exists(dir / "merged/runs.csv"));
    // Reading alone needs no lock.
    EXPECT_EQ(run({"stats", b + "/runs.csv"}).code, 0);
  }
  EXPECT_EQ(slurp(b + "/runs.csv"), journal);
  EXPECT_EQ(slurp(b + "/summary.csv"), summary);
  // Released: the next writer proceeds.
  EXPECT_EQ(run({"stats", b}).code, 0);
  EXPECT_EQ(run(concat(small_batch(b), {"--resume"})).code, 0);
}

TEST(CliLock, ASecondBatchIsRefusedAtOnceAndKillNineReleasesTheLock) {
  TempDir dir("lock_kill");
  const std::string b = dir / "b";
  const pid_t first = start(small_batch(b, "100000"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_lines(b + "/runs.csv") < 1 + 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_GE(count_lines(b + "/runs.csv"), 2) << "the first batch wrote no run";

  // The same batch resumed while the first runs: refused at once, the journal left alone.
  const auto t0 = std::chrono::steady_clock::now();
  const Output second = run(concat(small_batch(b, "100000"), {"--resume"}));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  expect_one_line_usage_error(second, "pid " + std::to_string(first), "second batch");
  EXPECT_NE(second.err.find("in use"), std::string::npos) << second.err;

  ::kill(first, SIGKILL);
  EXPECT_EQ(wait_for(first), 128 + SIGKILL);
  // The kernel dropped the lock with the process; the stale file blocks nothing.
  EXPECT_TRUE(exists(b + "/clogbox.lock"));
  const Output stats = run({"stats", b});
  EXPECT_EQ(stats.code, 0) << stats.err;
  EXPECT_TRUE(exists(b + "/summary.csv"));
}

// --- (2) journal values range-checked on reading ---

namespace {

// Replaces column `column` of journal line `line_no` (1 = header) with `value`.
void damage(const std::string& path, int line_no, const std::string& column,
            const std::string& value) {
  std::istringstream in(slurp(path));
  std::string header, line, out;
  std::getline(in, header);
  std::vector<std::string> names;
  {
    std::stringstream ss(header);
    std::string x;
    while (std::getline(ss, x, ',')) names.push_back(x);
  }
  const auto col = std::find(names.begin(), names.end(), column) - names.begin();
  out = header + "\n";
  for (int n = 2; std::getline(in, line); ++n) {
    if (n == line_no) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      std::string x;
      while (std::getline(ss, x, ',')) f.push_back(x);
      f.at(static_cast<size_t>(col)) = value;
      line.clear();
      for (size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
    }
    out += line + "\n";
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << out;
}

}  // namespace

TEST(CliJournal, OutOfRangeValuesAreRefusedNamingFileLineColumnAndValue) {
  TempDir dir("journal_values");
  const std::string ref = dir / "ref";
  ASSERT_EQ(run(small_batch(ref)).code, 0);
  struct Case {
    std::string column, value, says;
  };
  const std::vector<Case> cases = {
      {"s", "-5", "column s: -5 is out of range"},
      {"duration_s", "nan", "column duration_s: nan"},
      {"flow_time_s", "inf", "column flow_time_s: inf"},
      {"remaining", "100000", "column remaining: 100000"},  // more than N = 60
      {"s", "61", "s + remaining = N = 60"},                // a count that does not add up
      {"packing_fraction", "-0.5", "column packing_fraction: -0.5"},
      {"censored", "1", "column censored: 1 contradicts outcome clogged"},
      {"outcome", "vanished", "column outcome: 'vanished'"},
      {"s", "4294967301", "column s: '4294967301'"},  // would wrap to 5 in 32 bits
  };
  for (const auto& c : cases) {
    const std::string b = dir / ("b_" + c.column + "_" + c.value);
    std::filesystem::copy(ref, b);
    if (c.column == "censored") damage(b + "/runs.csv", 2, "outcome", "clogged");
    damage(b + "/runs.csv", 2, c.column, c.value);
    const std::string journal = slurp(b + "/runs.csv"), summary = slurp(b + "/summary.csv");
    const std::string where = b + "/runs.csv: line 2: ";
    for (const auto& args :
         {std::vector<std::string>{"stats", b}, concat(small_batch(b), {"--resume"}),
          std::vector<std::string>{"plot", b}}) {
      const Output o = run(args);
      const std::string what = args[0] + " " + c.column + "=" + c.value;
      expect_one_line_usage_error(o, where, what);
      EXPECT_NE(o.err.find(c.says), std::string::npos) << o.err;
      EXPECT_EQ(slurp(b + "/runs.csv"), journal) << what;
      EXPECT_EQ(slurp(b + "/summary.csv"), summary) << what;
      EXPECT_FALSE(exists(b + "/figure3.png")) << what;
    }
  }
}

// --- (3) bad flag values, write errors, subcommands ---

TEST(CliRobustness, BoolFlagValuesAreCheckedLikeConfigValues) {
  TempDir dir("bool");
  for (const std::string v : {"maybe", "99999999999999999999", "2"}) {
    const Output o = run({"run", "--quiescence-shortcut=" + v});
    expect_one_line_usage_error(o, "--quiescence-shortcut: '" + v + "' is not a boolean", v);
    EXPECT_NE(o.err.find("allowed: true, false"), std::string::npos) << o.err;
    expect_one_line_usage_error(
        run(concat(small_batch(dir / "b"), {"--no-quiescence-shortcut=" + v})),
        "--no-quiescence-shortcut: '" + v + "'", "batch " + v);
    EXPECT_FALSE(exists(dir / "b"));
  }
  // The valid spellings still work.
  const Output ok = run(concat({"run", "--quiescence-shortcut=false", "--compact"}, tiny_silo()));
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"quiescence-shortcut\":false"), std::string::npos) << ok.out;
}

TEST(CliRobustness, AnOverflowingConfigValueNamesFileAndKey) {
  TempDir dir("overflow");
  std::ofstream(dir / "f.json") << R"({"grains": 60, "aperture": 1e400})";
  std::ofstream(dir / "g.json") << R"({"grains": 99999999999999999999})";
  expect_one_line_usage_error(run({"run", "--config", dir / "f.json"}), "f.json: key 'aperture'",
                              "1e400");
  expect_one_line_usage_error(run({"run", "--config", dir / "g.json"}), "g.json: key 'grains'",
                              "huge integer");
}

TEST(CliRobustness, RunIndexOutOfRangeIsRefusedWithAShortRange) {
  for (const std::string v :
       {"18446744073709551615", "18446744073709551616", "99999999999999999999", "-1", "1.5"}) {
    const Output o = run({"run", "--run-index", v});
    expect_one_line_usage_error(o, "--run-index: '" + v + "'", v);
    EXPECT_NE(o.err.find("allowed: integers >= 0"), std::string::npos) << o.err;
    EXPECT_LT(o.err.size(), 200u) << o.err;
  }
}

TEST(CliRobustness, AnApertureNarrowerThanAnyGrainIsRefused) {
  TempDir dir("narrow");
  expect_one_line_usage_error(run({"run", "--aperture", "1e-30"}), "narrower than any disk", "run");
  expect_one_line_usage_error(
      run(concat({"batch", "--out", dir / "b", "--apertures", "1e-30,3", "--quiet"}, tiny_silo())),
      "narrower than any disk", "batch");
  EXPECT_FALSE(exists(dir / "b"));
}

TEST(CliRobustness, AWriteErrorOnStdoutIsExitCode1) {
  if (!exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  TempDir dir("full");
  ASSERT_EQ(run(small_batch(dir / "b", "1")).code, 0);
  for (const auto& args : {concat({"run", "--compact"}, tiny_silo()),
                           std::vector<std::string>{"stats", dir / "b/runs.csv"}}) {
    const Output o = run_with_stdout(args, "/dev/full");
    EXPECT_EQ(o.code, 1) << args[0] << "\n" << o.err;
    EXPECT_EQ(lines_of(o.err), 1) << o.err;
    EXPECT_NE(o.err.find("standard output"), std::string::npos) << o.err;
  }
}

TEST(CliRobustness, AnUnknownSubcommandIsNamedWithTheList) {
  for (const std::string name : {"bach", "frob"}) {
    const Output o = run({name, "--runs", "3"});
    expect_one_line_usage_error(o, "unknown subcommand '" + name + "'", name);
    EXPECT_NE(o.err.find("allowed: run, batch, stats"), std::string::npos) << o.err;
  }
  // A parse error points to the help of the command at fault.
  const Output o = run({"run", "--grains"});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("(see clogbox run --help)"), std::string::npos) << o.err;
}

TEST(CliRobustness, DuplicateJNAreDropped) {
  TempDir dir("dupN");
  const Output o = run(concat(small_batch(dir / "b", "1"), {"--N", "15,15,50,15"}));
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string header =
      slurp(dir / "b/summary.csv").substr(0, slurp(dir / "b/summary.csv").find('\n'));
  // Each N once: one J_15 column (and one halfwidth_J_15, which the ',' before J_ tells apart).
  EXPECT_EQ(header.find(",J_15,"), header.rfind(",J_15,")) << header;
  EXPECT_EQ(header.find("halfwidth_J_15"), header.rfind("halfwidth_J_15")) << header;
  EXPECT_NE(header.find(",J_50,"), std::string::npos) << header;
  const Output s = run({"stats", dir / "b", "--N", "10,10"});
  ASSERT_EQ(s.code, 0) << s.err;
  const std::string again = slurp(dir / "b/summary.csv");
  const std::string again_header = again.substr(0, again.find('\n'));
  EXPECT_EQ(again_header.find(",J_10,"), again_header.rfind(",J_10,")) << again_header;
}
