// The run journal: record <-> CSV line, reading a (possibly torn) journal, appending to it.
#include "clogbox/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "clogbox/config_io.h"

namespace clogbox {

namespace {

const char* const kColumns[] = {"shape",
                                "aperture",
                                "run",
                                "avalanche",
                                "sequence_end",
                                "first_of_fill",
                                "perturbation_tries",
                                "seed",
                                "outcome",
                                "s",
                                "censored",
                                "remaining",
                                "arch_size",
                                "arch_span",
                                "arch_height",
                                "duration_s",
                                "flow_time_s",
                                "flow_rate",
                                "fill_height",
                                "settle_time_s",
                                "settle_steps",
                                "packing_fraction",
                                "packing_fraction_before_tap",
                                "window_ended_asleep",
                                "window_ended_quiescent",
                                "discharge_steps",
                                "arch_side_share",
                                "packing_order",
                                "awake_grains",
                                "awake_height",
                                "awake_distance",
                                "state_hash",
                                "wall_s"};
constexpr size_t kColumnCount = sizeof kColumns / sizeof kColumns[0];

std::string hex64(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    size_t pos = line.find(sep, start);
    out.push_back(line.substr(start, pos == std::string_view::npos ? pos : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

// Field-by-field parser that names the column of the first bad value.
class FieldReader {
 public:
  explicit FieldReader(std::vector<std::string_view> fields) : fields_(std::move(fields)) {}
  std::string_view text() { return fields_[i_++]; }
  [[noreturn]] void fail(const char* what) const {
    throw JournalError(std::string("column ") + kColumns[i_ - 1] + ": '" +
                       escape_control(fields_[i_ - 1]) + "' is not " + what);
  }
  double real() {
    auto v = parse_double(text());
    if (!v) fail("a number");
    return *v;
  }
  int64_t integer() {
    auto v = parse_int(text());
    if (!v) fail("an integer");
    return *v;
  }
  int int32() {
    const int64_t v = integer();
    if (v < INT32_MIN || v > INT32_MAX) fail("an integer of 32 bits");
    return static_cast<int>(v);
  }
  uint64_t unsigned_integer() {
    auto v = parse_uint(text());
    if (!v) fail("a non-negative integer");
    return *v;
  }
  bool boolean() {
    auto t = text();
    if (t == "1") return true;
    if (t == "0") return false;
    fail("0 or 1");
  }
  uint64_t hex() {
    auto t = text();
    uint64_t v = 0;
    if (t.size() != 16) fail("16 hex digits");
    for (char c : t) {
      int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
      if (d < 0) fail("16 hex digits");
      v = v * 16 + static_cast<uint64_t>(d);
    }
    return v;
  }
  Shape shape() {
    auto v = parse_shape(text());
    if (!v) fail("a shape");
    return *v;
  }
  Outcome outcome() {
    auto t = text();
    for (auto o :
         {Outcome::kClogged, Outcome::kDischarged, Outcome::kUnsettled, Outcome::kTimedOut})
      if (t == outcome_name(o)) return o;
    fail("an outcome");
  }

 private:
  std::vector<std::string_view> fields_;
  size_t i_ = 0;
};

}  // namespace

JournalRecord make_journal_record(const RunKey& key, const RunResult& r) {
  JournalRecord j;
  j.shape = key.shape;
  j.aperture = key.aperture;
  j.run = key.run;
  j.avalanche = key.avalanche;
  j.sequence_end = r.last_of_sequence;
  j.first_of_fill = r.first_of_fill;
  j.perturbation_tries = r.perturbation_tries;
  j.seed = r.seed;
  j.outcome = r.outcome;
  j.s = r.size;
  j.censored = r.censored;
  j.remaining = r.remaining;
  j.arch_size = static_cast<int>(r.arch.grains.size());
  j.arch_span = r.arch.span;
  j.arch_height = r.arch.com_height;
  j.duration_s = r.duration;
  j.flow_time_s = r.flow_time;
  j.flow_rate = r.flow_rate;
  j.fill_height = r.packing_info.fill_height;
  j.settle_time_s = r.packing_info.settle_time;
  j.settle_steps = r.packing_info.settle_steps;
  j.packing_fraction = r.packing_info.packing_fraction;
  j.packing_fraction_before_tap = r.packing_info.packing_fraction_before_tap;
  j.window_ended_asleep = r.window_ended_asleep;
  j.window_ended_quiescent = r.window_ended_quiescent;
  j.discharge_steps = r.discharge_steps;
  j.arch_side_share = r.arch_side_share;
  j.packing_order = r.packing_info.packing_order;
  j.awake_grains = r.awake_grains;
  j.awake_height = r.awake_height;
  j.awake_distance = r.awake_distance;
  j.state_hash = r.state_hash;
  j.wall_s = r.wall_seconds;
  return j;
}

const std::vector<std::string>& journal_columns() {
  static const std::vector<std::string> v(std::begin(kColumns), std::end(kColumns));
  return v;
}

const std::vector<std::string>& journal_wall_clock_columns() {
  static const std::vector<std::string> v = {"wall_s"};
  return v;
}

std::string journal_header() {
  std::string out;
  for (size_t i = 0; i < kColumnCount; ++i) {
    if (i) out += ',';
    out += kColumns[i];
  }
  return out + '\n';
}

std::string format_journal_record(const JournalRecord& r) {
  const auto d = format_double;
  const auto b = [](bool v) { return v ? "1" : "0"; };
  std::string out;
  out.reserve(256);
  for (const std::string& f : {shape_name(r.shape),
                               d(r.aperture),
                               std::to_string(r.run),
                               std::to_string(r.avalanche),
                               std::string(b(r.sequence_end)),
                               std::string(b(r.first_of_fill)),
                               std::to_string(r.perturbation_tries),
                               std::to_string(r.seed),
                               std::string(outcome_name(r.outcome)),
                               std::to_string(r.s),
                               std::string(b(r.censored)),
                               std::to_string(r.remaining),
                               std::to_string(r.arch_size),
                               d(r.arch_span),
                               d(r.arch_height),
                               d(r.duration_s),
                               d(r.flow_time_s),
                               d(r.flow_rate),
                               d(r.fill_height),
                               d(r.settle_time_s),
                               std::to_string(r.settle_steps),
                               d(r.packing_fraction),
                               d(r.packing_fraction_before_tap),
                               std::string(b(r.window_ended_asleep)),
                               std::string(b(r.window_ended_quiescent)),
                               std::to_string(r.discharge_steps),
                               d(r.arch_side_share),
                               d(r.packing_order),
                               std::to_string(r.awake_grains),
                               d(r.awake_height),
                               d(r.awake_distance),
                               hex64(r.state_hash),
                               d(r.wall_s)}) {
    if (!out.empty()) out += ',';
    out += f;
  }
  return out + '\n';
}

JournalRecord parse_journal_record(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  auto fields = split(line, ',');
  if (fields.size() != kColumnCount)
    throw JournalError(std::to_string(fields.size()) + " columns; expected " +
                       std::to_string(kColumnCount));
  FieldReader in(std::move(fields));
  JournalRecord r;
  r.shape = in.shape();
  r.aperture = in.real();
  r.run = in.integer();
  r.avalanche = in.int32();
  r.sequence_end = in.boolean();
  r.first_of_fill = in.boolean();
  r.perturbation_tries = in.int32();
  r.seed = in.unsigned_integer();
  r.outcome = in.outcome();
  r.s = in.int32();
  r.censored = in.boolean();
  r.remaining = in.int32();
  r.arch_size = in.int32();
  r.arch_span = in.real();
  r.arch_height = in.real();
  r.duration_s = in.real();
  r.flow_time_s = in.real();
  r.flow_rate = in.real();
  r.fill_height = in.real();
  r.settle_time_s = in.real();
  r.settle_steps = in.integer();
  r.packing_fraction = in.real();
  r.packing_fraction_before_tap = in.real();
  r.window_ended_asleep = in.boolean();
  r.window_ended_quiescent = in.boolean();
  r.discharge_steps = in.integer();
  r.arch_side_share = in.real();
  r.packing_order = in.real();
  r.awake_grains = in.int32();
  r.awake_height = in.real();
  r.awake_distance = in.real();
  r.state_hash = in.hex();
  r.wall_s = in.real();
  check_journal_record(r);
  return r;
}

JournalContents read_journal(const std::string& path, const Config* config) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw JournalError(path + ": cannot read the journal");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  JournalContents out;
  const std::string header = journal_header();
  if (text.compare(0, header.size(), header) != 0) {
    // A journal killed before its header was complete holds nothing yet.
    if (header.compare(0, text.size(), text) == 0) {
      out.torn_tail = !text.empty();
      return out;
    }
    throw JournalError(path + ": line 1 is not the journal header (" +
                       header.substr(0, header.size() - 1) + ")");
  }
  size_t pos = header.size();
  out.complete_bytes = pos;
  int line_no = 1;
  std::set<RunKey> seen;
  while (pos < text.size()) {
    ++line_no;
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) {
      out.torn_tail = true;  // a write cut short by a kill: the run is simply not done
      break;
    }
    try {
      JournalRecord r = parse_journal_record(std::string_view(text).substr(pos, end - pos));
      if (config) check_journal_record(r, config);
      if (!seen.insert(r.key()).second)
        throw JournalError("run " + shape_name(r.shape) + " D=" + format_double(r.aperture) + " #" +
                           std::to_string(r.run) + " avalanche " + std::to_string(r.avalanche) +
                           " appears twice");
      out.records.push_back(r);
    } catch (const JournalError& e) {
      throw JournalError(path + ": line " + std::to_string(line_no) + ": " + e.what());
    }
    pos = end + 1;
    out.complete_bytes = pos;
  }
  return out;
}

JournalWriter::JournalWriter(const std::string& path, bool create, uint64_t keep_bytes)
    : path_(path) {
  const int flags = O_WRONLY | O_APPEND | O_CLOEXEC | (create ? O_CREAT | O_EXCL : 0);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0)
    throw std::runtime_error(path + ": cannot open the journal: " + std::strerror(errno));
  if (create) {
    write_all(journal_header());
  } else if (::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0) {
    throw std::runtime_error(path + ": cannot cut the torn last line: " + std::strerror(errno));
  }
  // A journal killed before its header was written has none: give it one.
  if (!create && keep_bytes == 0) write_all(journal_header());
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::write_all(const std::string& text) {
  // One write(2) for the whole line; loop only if the kernel takes it in parts (it does not for
  // regular files, short of a full disk).
  size_t done = 0;
  while (done < text.size()) {
    ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(path_ + ": cannot write the journal: " + std::strerror(errno));
    }
    done += static_cast<size_t>(n);
  }
}

void JournalWriter::append(const JournalRecord& record) {
  const std::string line = format_journal_record(record);
  std::lock_guard<std::mutex> lock(mutex_);
  write_all(line);
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(tmp + ": cannot write");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp + " over it: " + std::strerror(errno));
  }
}

}  // namespace clogbox
