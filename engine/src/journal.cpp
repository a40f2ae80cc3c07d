// The run journal: record <-> CSV line, reading a (possibly torn) journal, appending to it.
#include "clogbox/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

#include "clogbox/file_io.h"
#include "clogbox/number_format.h"
#include "journal_columns.h"

namespace clogbox {

namespace {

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

}  // namespace

JournalRecord make_journal_record(const RunKey& key, const RunResult& result) {
  JournalRecord j;
  for (const JournalColumn& c : journal_table()) c.fill(j, key, result);
  return j;
}

const std::vector<std::string>& journal_columns() {
  static const std::vector<std::string> v = [] {
    std::vector<std::string> names;
    for (const JournalColumn& c : journal_table()) names.push_back(c.name);
    return names;
  }();
  return v;
}

const std::vector<std::string>& journal_timing_columns() {
  static const std::vector<std::string> v = {"wall_s", "cpu_s"};
  return v;
}

JournalRecord without_timing(JournalRecord record) {
  record.wall_s = 0;
  record.cpu_s.reset();
  return record;
}

std::string journal_header() {
  std::string out;
  for (const JournalColumn& c : journal_table()) {
    if (!out.empty()) out += ',';
    out += c.name;
  }
  return out + '\n';
}

std::string journal_columns_markdown() {
  std::string out = "| column | type | allowed | meaning |\n|---|---|---|---|\n";
  for (const JournalColumn& c : journal_table())
    out +=
        std::string("| `") + c.name + "` | " + c.type + " | " + c.allowed + " | " + c.doc + " |\n";
  return out;
}

std::string format_journal_record(const JournalRecord& r) {
  std::string out;
  out.reserve(256);
  for (const JournalColumn& c : journal_table()) {
    if (!out.empty()) out += ',';
    c.format(r, out);
  }
  return out + '\n';
}

JournalRecord parse_journal_record(std::string_view line) {
  return parse_journal_record(line, journal_table().size());
}

JournalRecord parse_journal_record(std::string_view line, size_t columns) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  auto fields = split(line, ',');
  const auto& table = journal_table();
  if (fields.size() != columns)
    throw JournalError(std::to_string(fields.size()) + " columns; expected " +
                       std::to_string(columns));
  FieldReader in(std::move(fields));
  JournalRecord r;
  for (size_t i = 0; i < columns && i < table.size(); ++i) table[i].parse(in, r);
  check_journal_record(r);
  return r;
}

namespace {

// The columns of a journal's header: all of the current ones, or those of an earlier version
// (a prefix that stops at a column older journals lack; columns are only ever appended). 0 when
// the header is neither.
size_t header_columns(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const auto names = split(line, ',');
  const auto& table = journal_table();
  if (names.size() > table.size()) return 0;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] != table[i].name) return 0;
  if (names.size() < table.size() && !table[names.size()].may_be_unknown) return 0;
  return names.size();
}

}  // namespace

JournalContents read_journal(const std::string& path, const Config* config) {
  const std::optional<std::string> file = read_file(path);
  if (!file) throw JournalError(path + ": cannot read the journal");
  const std::string& text = *file;
  JournalContents out;
  const std::string header = journal_header();
  const size_t header_end = text.find('\n');
  // A journal killed before its header was complete holds nothing yet.
  if (header_end == std::string::npos && header.compare(0, text.size(), text) == 0) {
    out.torn_tail = !text.empty();
    out.columns = journal_table().size();
    return out;
  }
  out.columns = header_end == std::string::npos
                    ? 0
                    : header_columns(std::string_view(text).substr(0, header_end));
  if (out.columns == 0)
    throw JournalError(path + ": line 1 is not the journal header (" +
                       header.substr(0, header.size() - 1) + ") nor an earlier version of it");
  size_t pos = header_end + 1;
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
      JournalRecord r =
          parse_journal_record(std::string_view(text).substr(pos, end - pos), out.columns);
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

uint64_t upgrade_journal(const std::string& path, const std::vector<JournalRecord>& records) {
  std::string text = journal_header();
  for (const JournalRecord& r : records) text += format_journal_record(r);
  write_file_atomically(path, text);
  return text.size();
}

JournalWriter::JournalWriter(const std::string& path, bool create, uint64_t keep_bytes,
                             WriteCall write_call)
    : path_(path), write_call_(write_call) {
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
  // regular files, short of a full disk or a network file system). The caller holds the lock.
  size_t done = 0;
  while (done < text.size()) {
    ssize_t n = write_call_(fd_, text.data() + done, text.size() - done);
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

}  // namespace clogbox
