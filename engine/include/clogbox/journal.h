// The run journal (DIR/runs.csv): a header line, then one CSV line per finished run, appended with
// a single write per line so a killed batch leaves at most a torn last line. Reading it back gives
// the records a resumed batch skips and the statistics are computed from.
#pragma once

#include <unistd.h>  // write(2), ssize_t

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/simulation.h"
#include "clogbox/statistics.h"

namespace clogbox {

// One journal line. Its columns (names, order, formats, ranges, meanings) are one table in
// engine/src/journal_columns.cpp: a new column is a member here and a row there.
struct JournalRecord {
  Shape shape = Shape::kDisk;
  double aperture = 0;
  int64_t run = 0;
  int avalanche = 0;           // unclog: index in the fill's sequence (0 otherwise)
  bool sequence_end = true;    // unclog: the last avalanche of the fill (a run is done with it)
  bool first_of_fill = true;   // unclog: started from a fresh fill (statistics drop these)
  int perturbation_tries = 0;  // unclog: perturbations it took to restart the flow
  uint64_t seed = 0;
  Outcome outcome = Outcome::kUnsettled;
  int s = 0;
  bool censored = false;
  int remaining = 0;
  int arch_size = 0;
  double arch_span = 0;
  double arch_height = 0;  // height of the arch's centre of mass above the base, d
  double duration_s = 0;
  double flow_time_s = 0;
  double flow_rate = 0;
  double fill_height = 0;
  double settle_time_s = 0;
  int64_t settle_steps = 0;
  double packing_fraction = 0;
  double packing_fraction_before_tap = 0;  // tap protocol: of the pile before the first tap
  bool window_ended_asleep = false;
  bool window_ended_quiescent = false;
  int64_t discharge_steps = 0;
  double arch_side_share = 0;  // clogs: share of the arch's contacts that are side to side
  double packing_order = 0;    // bond-orientational order of the settled packing (0 to 1)
  int awake_grains = 0;        // grains awake when the clog window closed
  double awake_height = 0;     // their mean height above the base, d
  double awake_distance = 0;   // their mean distance from the aperture's centre, d
  uint64_t state_hash = 0;
  double wall_s = 0;  // real seconds: with cpu_s, the only columns identical runs do not share
  // Columns appended later: unknown (empty in the file) in a journal of an earlier version.
  std::optional<int> transient_arches;  // arches that formed and broke before the clog
  std::optional<double> cpu_s;          // CPU seconds of the thread that ran it

  RunKey key() const { return {shape, aperture, run, avalanche}; }
};

JournalRecord make_journal_record(const RunKey& key, const RunResult& result);

// Column names, in file order.
const std::vector<std::string>& journal_columns();
// Columns measuring the time a run took (real or CPU), which identical runs do not share (tests
// compare the rest).
const std::vector<std::string>& journal_timing_columns();
// The record with those columns cleared (wall_s 0, cpu_s unknown): what two computations of the
// same run must share, bit for bit.
JournalRecord without_timing(JournalRecord record);
std::string journal_header();  // column names joined by ',', with '\n'
// The column reference as a Markdown table (column, type, allowed values, meaning): docs/cli.md
// holds exactly this text, and a test keeps the two equal.
std::string journal_columns_markdown();
// One CSV line with '\n'. Doubles are written in their shortest exact form, so parsing the line
// gives back the same record bit for bit; state_hash is 16 hex digits.
std::string format_journal_record(const JournalRecord& record);

struct JournalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses one line (without its '\n'); throws JournalError naming the column and the value. Every
// value is range-checked by check_journal_record (without a configuration).
// With `columns`, the line holds only the first `columns` columns (a journal of an earlier
// version); the others stay unknown.
JournalRecord parse_journal_record(std::string_view line);
JournalRecord parse_journal_record(std::string_view line, size_t columns);

// Throws JournalError naming the column, the value and what is allowed if a record cannot have
// been written by a run: negative counts, lengths, rates, times or packing fractions, values that
// are not finite, censored contradicting the outcome. With the batch's configuration, also
// remaining <= N and, but for the unclog protocol and unsettled runs, s + remaining = N.
void check_journal_record(const JournalRecord& record, const Config* config = nullptr);

struct JournalContents {
  std::vector<JournalRecord> records;  // in file order
  // Columns of its header: fewer than journal_columns() for a journal of an earlier version,
  // whose later columns are unknown (upgrade_journal rewrites it with the current header).
  size_t columns = 0;
  bool torn_tail = false;       // the last line had no '\n' (the batch was killed)
  uint64_t complete_bytes = 0;  // bytes up to the end of the last complete line
};

// Reads DIR/runs.csv (or any journal path). A torn last line is left out and reported; any
// other bad line throws JournalError naming the file and line number, as does a header that is
// neither journal_header() nor an earlier version of it (the current columns up to one that an
// older clogbox did not write: columns are only appended), or a key present twice. With `config`
// (the batch's, from its batch.json) every record is also checked against it
// (check_journal_record).
JournalContents read_journal(const std::string& path, const Config* config = nullptr);

// Rewrites a journal of an earlier version with the current header, its records with their
// unknown values empty, atomically (write_file_atomically, clogbox/file_io.h); returns its size in
// bytes. A torn last line is dropped.
uint64_t upgrade_journal(const std::string& path, const std::vector<JournalRecord>& records);

// Appends records to a journal, one write(2) per line under a mutex: safe to call from every
// worker thread, and a record is in the file (the kernel's page cache) as soon as append returns.
class JournalWriter {
 public:
  // The system call that writes: write(2). The kernel may take a line in parts (a full disk, a
  // network file system); the writer then writes the rest, under its lock, so that lines from
  // other threads never land in between. A test passes one that takes a few bytes at a time.
  using WriteCall = ssize_t (*)(int fd, const void* data, size_t size);

  // Opens `path` for appending. With create, the file must not exist and gets the header; without
  // it, the file is first cut back to `keep_bytes` (dropping a torn last line).
  JournalWriter(const std::string& path, bool create, uint64_t keep_bytes = 0,
                WriteCall write_call = &::write);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  void append(const JournalRecord& record);

 private:
  void write_all(const std::string& text);
  std::mutex mutex_;
  int fd_ = -1;
  std::string path_;
  WriteCall write_call_;
};

// Per-(shape, D) statistics of a set of journal records.
struct GroupStatistics {
  Shape shape = Shape::kDisk;
  double aperture = 0;
  int64_t timeouts = 0;  // outcome timeout (censored, counted among `censored` too)
  Summary summary;
  std::map<int, int64_t> size_counts;  // n_s of the uncensored avalanches
  int64_t avalanches = 0;              // runs that discharged (not unsettled)
  int64_t dropped_first_of_fill = 0;   // unclog: first avalanches of a fill, left out
  // The diagnostics (fidelity.md), each a mean with its 95% interval and sample size: packing
  // over the packings (one per fill), the arch's side-to-side share over the clogs, the grains
  // awake at the window's end over the avalanches.
  MeanInterval packing_fraction;                // of the packings as discharged
  double mean_packing_fraction_before_tap = 0;  // tap protocol (0 otherwise)
  MeanInterval packing_order;                   // bond-orientational order of the packings
  MeanInterval arch_side_share;                 // over the clogs: side-to-side arch contacts
  MeanInterval awake_grains;                    // over the avalanches: awake at the window's end
  // Over the clogs: the clog windows that ended early with every grain asleep (the rest ran their
  // full length with part of the pile awake), with its Wilson interval.
  Proportion window_asleep;
  // Over the clog windows that ran their full length (some grain still awake at the end): how
  // many there were, and what kept the pile awake: the awake grains' share of the grains left in
  // the silo (Box2D sleeps a touching island of grains as a whole, so a share near 1 is the whole
  // pile, a small one a few grains apart), their mean height above the base and distance from the
  // aperture's centre, in d.
  int64_t awake_windows = 0;
  MeanInterval awake_share;
  MeanInterval awake_height;
  MeanInterval awake_distance;
  // Over the avalanches whose count is known (journals of an earlier version lack it): a
  // diagnostic, so an unknown count is left out, never taken as 0.
  double mean_transient_arches = 0;
  int64_t transient_arches_known = 0;
  // The avalanches counted, in record order (censored ones at their lower bound): what n_s, J_N
  // and the viewer's plots are computed from.
  std::vector<AvalancheSample> samples;
  // The runs the batch plans for this point: the sweep's runs, or the final size --precision
  // fixed from the pilot (precision.h); 0 when not known (a pilot unfinished, no manifest).
  int64_t runs_target = 0;
};

// Groups by (shape, D) in key order and summarises each with summarize(); `ns` lists the N of
// the J_N to report. Under the unclog protocol the first avalanche of every fill is left out: it
// started from a fresh fill, not from a perturbed clog (README, physics: "Other protocols").
// `protocol` is the one that made the records when it is known (a batch's batch.json, the
// viewer's configuration); without it a group is taken as unclog when it holds an avalanche that
// is not the first of its fill (so an unclog group whose every fill discharged at once is not).
std::vector<GroupStatistics> journal_statistics(const std::vector<JournalRecord>& records,
                                                const std::vector<int>& ns,
                                                std::optional<Protocol> protocol = std::nullopt);

// DIR/summary.csv: shape,aperture,runs,clogs,censored,unsettled,timeouts,mean_s,median_s,
// then J_<N>,J_<N>_low,J_<N>_high for each N, then mean_arch,mean_flow_rate,tail_s_min,
// tail_scale,tail_scale_error, then packing_fraction,packing_fraction_before_tap (means over the
// packings), dropped_first_of_fill (unclog) and protocol (which protocol made the avalanches),
// then packing_order, arch_side_share and awake_grains (means: the diagnostics of fidelity.md),
// then runs_target (empty when 0) and halfwidth_J_<N> for each N (half the width of J_N's
// Wilson interval, what --precision asks to bring down to H), then transient_arches (their mean
// over the avalanches that know it; empty when none does) and transient_arches_known, then the
// diagnostics' intervals (diagnostics_interval_header()).
std::string summary_csv(const std::vector<GroupStatistics>& groups, const std::vector<int>& ns,
                        Protocol protocol = Protocol::kRefill);
// The diagnostics' 95% intervals and the sizes of their samples, the columns that summary.csv and
// study.csv write after their older ones (so a reader by position of an earlier version still
// reads what it read): arch_side_share_low/_high (over the clogs, whose count is the file's
// `clogs`), windows_asleep with its Wilson interval (the clog windows that ended with every grain
// asleep), packings (how many), packing_fraction_low/_high, packing_order_low/_high (over the
// packings) and awake_grains_low/_high (over the avalanches); then awake_windows (the clog windows
// that ran their full length) and, over them, awake_share, awake_height and awake_distance, each
// with _low/_high. A bound that is not known (fewer than two values) is left empty, and so is a
// mean over no window. No leading comma.
std::string diagnostics_interval_header();
std::string diagnostics_interval_values(const GroupStatistics& g);
// DIR/distribution.csv: shape,aperture,s,count,fraction (fraction = count / avalanches, censored
// included in the denominator, as n_s is normalised in the README's physics section).
std::string distribution_csv(const std::vector<GroupStatistics>& groups);
// The summary as an aligned text table for a terminal. With targets, two more kinds of column:
// the runs the rule asks for ("target") and the half-width reached of each J_N ("+-J_N").
std::string summary_table(const std::vector<GroupStatistics>& groups, const std::vector<int>& ns,
                          bool targets = false);

}  // namespace clogbox
