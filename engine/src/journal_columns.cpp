// The journal's one table of columns. Each row names a column and says, once, what it holds:
// its member of JournalRecord, how it is written and read (the codec of the member's type), the
// values a run can write, where it comes from in a RunResult and a one-line meaning. The
// header, the writer, the reader, the range checks, make_journal_record and the column reference
// in docs/cli.md are all loops over this table, so a new column is one row (and one member).
#include "journal_columns.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <type_traits>

#include "clogbox/config_io.h"
#include "clogbox/number_format.h"

namespace clogbox {

namespace {

[[noreturn]] void out_of_range(const char* column, const std::string& value, const char* allowed) {
  throw JournalError(std::string("column ") + column + ": " + value +
                     " is out of range; allowed: " + allowed);
}

const char* allowed_text(Range range, bool integral) {
  switch (range) {
    case Range::kAny:
      return "its type's";
    case Range::kAtLeastZero:
      return integral ? "integers >= 0" : "finite numbers >= 0";
    case Range::kPositive:
      return "finite numbers > 0";
    case Range::kFinite:
      return "finite numbers";
    case Range::kFraction:
      return "0 to 1";
  }
  return "its type's";
}

void check_value(const char* column, Range range, int64_t v) {
  if (range == Range::kAtLeastZero && v < 0)
    out_of_range(column, std::to_string(v), allowed_text(range, true));
}

void check_value(const char* column, Range range, double v) {
  bool ok = true;
  switch (range) {
    case Range::kAny:
      break;
    case Range::kAtLeastZero:
      ok = std::isfinite(v) && v >= 0;
      break;
    case Range::kPositive:
      ok = std::isfinite(v) && v > 0;
      break;
    case Range::kFinite:
      ok = std::isfinite(v);
      break;
    case Range::kFraction:
      ok = v >= 0 && v <= 1;
      break;
  }
  if (!ok) out_of_range(column, format_double(v), allowed_text(range, false));
}

template <typename T>
void check_value(const char*, Range, const T&) {}  // shapes, outcomes, flags, hashes: parsed

template <typename T>
void check_value(const char* column, Range range, const std::optional<T>& v) {
  using Checked = std::conditional_t<std::is_integral_v<T>, int64_t, double>;
  if (v) check_value(column, range, static_cast<Checked>(*v));  // unknown: nothing to check
}

// Codecs: how a member's type is written and read, and what the docs call it.
template <typename T>
struct Codec;

template <>
struct Codec<double> {
  static constexpr const char* kType = "number";
  static void write(double v, std::string& out) { out += format_double(v); }
  static double read(FieldReader& in) { return in.real(); }
};

template <>
struct Codec<int> {
  static constexpr const char* kType = "integer";
  static void write(int v, std::string& out) { out += std::to_string(v); }
  static int read(FieldReader& in) { return in.int32(); }
};

template <>
struct Codec<int64_t> {
  static constexpr const char* kType = "integer";
  static void write(int64_t v, std::string& out) { out += std::to_string(v); }
  static int64_t read(FieldReader& in) { return in.integer(); }
};

template <>
struct Codec<uint64_t> {
  static constexpr const char* kType = "integer";
  static void write(uint64_t v, std::string& out) { out += std::to_string(v); }
  static uint64_t read(FieldReader& in) { return in.unsigned_integer(); }
};

template <>
struct Codec<bool> {
  static constexpr const char* kType = "0 or 1";
  static void write(bool v, std::string& out) { out += v ? '1' : '0'; }
  static bool read(FieldReader& in) { return in.boolean(); }
};

template <>
struct Codec<Shape> {
  static constexpr const char* kType = "shape";
  static void write(Shape v, std::string& out) { out += shape_name(v); }
  static Shape read(FieldReader& in) { return in.shape(); }
};

template <>
struct Codec<Outcome> {
  static constexpr const char* kType = "outcome";
  static void write(Outcome v, std::string& out) { out += outcome_name(v); }
  static Outcome read(FieldReader& in) { return in.outcome(); }
};

// A count that journals of an earlier version do not have: empty when unknown.
template <>
struct Codec<std::optional<int>> {
  static constexpr const char* kType = "integer or empty";
  static void write(const std::optional<int>& v, std::string& out) {
    if (v) out += std::to_string(*v);
  }
  static std::optional<int> read(FieldReader& in) {
    if (in.peek().empty()) {
      in.text();
      return std::nullopt;
    }
    return in.int32();
  }
};

// A measure that journals of an earlier version do not have: empty when unknown.
template <>
struct Codec<std::optional<double>> {
  static constexpr const char* kType = "number or empty";
  static void write(const std::optional<double>& v, std::string& out) {
    if (v) out += format_double(*v);
  }
  static std::optional<double> read(FieldReader& in) {
    if (in.peek().empty()) {
      in.text();
      return std::nullopt;
    }
    return in.real();
  }
};

// The state hash is written in hex, so that it reads as the hash it is (and sorts by digits).
struct Hex64 {
  static constexpr const char* kType = "16 hex digits";
  static void write(uint64_t v, std::string& out) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    out += buf;
  }
  static uint64_t read(FieldReader& in) { return in.hex(); }
};

template <auto M>
using MemberType = std::remove_cvref_t<decltype(std::declval<JournalRecord&>().*M)>;

template <typename T>
constexpr bool kUnknowable = false;
template <typename T>
constexpr bool kUnknowable<std::optional<T>> = true;

// Whether a member's values are integers (an unknowable one's known values).
template <typename T>
constexpr bool kIntegral = std::is_integral_v<T>;
template <typename T>
constexpr bool kIntegral<std::optional<T>> = std::is_integral_v<T>;

// One row: column<&JournalRecord::member>(name, range, doc, where the value comes from).
template <auto M, typename C = Codec<MemberType<M>>>
JournalColumn column(const char* name, Range range, const char* doc,
                     MemberType<M> (*from)(const RunKey&, const RunResult&)) {
  JournalColumn c;
  c.name = name;
  c.type = C::kType;
  c.may_be_unknown = kUnknowable<MemberType<M>>;
  // One string per column (this function is instantiated once per member): the docs' text.
  static const std::string allowed = std::string(allowed_text(range, kIntegral<MemberType<M>>)) +
                                     (c.may_be_unknown ? ", or empty: unknown" : "");
  c.allowed = allowed.c_str();
  c.doc = doc;
  c.format = [](const JournalRecord& r, std::string& out) { C::write(r.*M, out); };
  c.parse = [](FieldReader& in, JournalRecord& r) { r.*M = C::read(in); };
  c.check = [name, range](const JournalRecord& r) {
    if constexpr (std::is_integral_v<MemberType<M>> && !std::is_same_v<MemberType<M>, bool>)
      check_value(name, range, static_cast<int64_t>(r.*M));
    else
      check_value(name, range, r.*M);
  };
  c.fill = [from](JournalRecord& j, const RunKey& k, const RunResult& r) { j.*M = from(k, r); };
  return c;
}

using K = const RunKey&;
using R = const RunResult&;
using J = JournalRecord;
constexpr Range kAny = Range::kAny, kZero = Range::kAtLeastZero, kFinite = Range::kFinite,
                kFraction = Range::kFraction, kPositive = Range::kPositive;

std::vector<JournalColumn> make_table() {
  // clang-format off
  return {
    column<&J::shape>("shape", kAny, "grain shape: disk, triangle, square, pentagon, hexagon, heptagon, octagon",
        [](K k, R) { return k.shape; }),
    column<&J::aperture>("aperture", kPositive, "aperture width D, in grain diameters d",
        [](K k, R) { return k.aperture; }),
    column<&J::run>("run", kZero, "run index in the sweep; the run's seed derives from it",
        [](K k, R) { return k.run; }),
    column<&J::avalanche>("avalanche", kZero, "index of the avalanche in its fill's sequence under `--protocol unclog`, 0 otherwise",
        [](K k, R) { return k.avalanche; }),
    column<&J::sequence_end>("sequence_end", kAny, "1 for the last avalanche of its fill (always 1 but under unclog)",
        [](K, R r) { return r.sequence_end; }),
    column<&J::first_of_fill>("first_of_fill", kAny, "1 when the avalanche started from a fresh fill (every avalanche of refill and tap); only under unclog are these left out of the statistics",
        [](K, R r) { return r.first_of_fill; }),
    column<&J::perturbation_tries>("perturbation_tries", kZero, "unclog: perturbations it took to restart the flow",
        [](K, R r) { return r.perturbation_tries; }),
    column<&J::seed>("seed", kAny, "the run's seed (the fill, the settling and the discharge follow from it)",
        [](K, R r) { return r.seed; }),
    column<&J::outcome>("outcome", kAny, "`clogged`, `discharged`, `unsettled` or `timeout`",
        [](K, R r) { return r.outcome; }),
    column<&J::s>("s", kZero, "grains that passed the aperture (a lower bound when censored)",
        [](K, R r) { return r.s; }),
    column<&J::censored>("censored", kAny, "1 when the silo discharged or timed out: `s` is a lower bound",
        [](K, R r) { return r.censored; }),
    column<&J::remaining>("remaining", kZero, "grains left in the silo at the end",
        [](K, R r) { return r.remaining; }),
    column<&J::arch_size>("arch_size", kZero, "grains of the arch (0 unless clogged)",
        [](K, R r) { return static_cast<int>(r.arch.grains.size()); }),
    column<&J::arch_span>("arch_span", kZero, "horizontal extent of the arch grains' centres, d",
        [](K, R r) { return r.arch.span; }),
    column<&J::arch_height>("arch_height", kFinite, "height of the arch's centre of mass above the base, d",
        [](K, R r) { return r.arch.height; }),
    column<&J::duration_s>("duration_s", kZero, "simulated seconds from the opening to the end of the clog window: the last pass plus the whole window, even when the window closed early; for a timeout, the time limit",
        [](K, R r) { return r.duration_s; }),
    column<&J::flow_time_s>("flow_time_s", kZero, "simulated seconds from the opening to the last grain passing",
        [](K, R r) { return r.flow_time_s; }),
    column<&J::flow_rate>("flow_rate", kZero, "grains per second over the avalanche (`s / flow_time_s`)",
        [](K, R r) { return r.flow_rate; }),
    column<&J::fill_height>("fill_height", kZero, "top of the highest grain placed by the fill, d",
        [](K, R r) { return r.packing_info.fill_height; }),
    column<&J::settle_time_s>("settle_time_s", kZero, "simulated seconds the packing took to settle",
        [](K, R r) { return r.packing_info.settle_time_s; }),
    column<&J::settle_steps>("settle_steps", kZero, "time steps the packing took to settle",
        [](K, R r) { return r.packing_info.settle_steps; }),
    column<&J::packing_fraction>("packing_fraction", kZero, "packing fraction of the settled pile, 2 d clear of the walls and base and 3 d below its surface (centre counting: may exceed 1 locally)",
        [](K, R r) { return r.packing_info.packing_fraction; }),
    column<&J::packing_fraction_before_tap>("packing_fraction_before_tap", kZero, "`--protocol tap`: the packing fraction before the first tap (0 otherwise)",
        [](K, R r) { return r.packing_info.packing_fraction_before_tap; }),
    column<&J::window_ended_asleep>("window_ended_asleep", kAny, "1 when the clog window closed early because every body slept",
        [](K, R r) { return r.window_ended_asleep; }),
    column<&J::window_ended_quiescent>("window_ended_quiescent", kAny, "1 when the clog window closed early by the quiescence shortcut",
        [](K, R r) { return r.window_ended_quiescent; }),
    column<&J::discharge_steps>("discharge_steps", kZero, "time steps of the discharge",
        [](K, R r) { return r.discharge_steps; }),
    column<&J::arch_side_share>("arch_side_share", kFraction, "clogs: share of the arch's contacts that are side to side (two-point manifolds)",
        [](K, R r) { return r.arch_side_share; }),
    column<&J::packing_order>("packing_order", kFraction, "bond-orientational order of the settled packing, the modulus of the mean of exp(6 i phi) over bulk contact bonds",
        [](K, R r) { return r.packing_info.packing_order; }),
    column<&J::awake_grains>("awake_grains", kZero, "grains awake when the clog window closed",
        [](K, R r) { return r.awake_grains; }),
    column<&J::awake_height>("awake_height", kFinite, "their mean height above the base, d",
        [](K, R r) { return r.awake_height; }),
    column<&J::awake_distance>("awake_distance", kZero, "their mean distance from the aperture's centre, d",
        [](K, R r) { return r.awake_distance; }),
    column<&J::state_hash, Hex64>("state_hash", kAny, "FNV-1a of the final grain transforms and the end step: equal hashes, equal runs",
        [](K, R r) { return r.state_hash; }),
    column<&J::wall_s>("wall_s", kZero, "real seconds (a packing's first discharge includes its settling); with `cpu_s`, the only columns that differ between identical runs",
        [](K, R r) { return r.wall_s; }),
    // Appended: a journal of an earlier version ends before these and reads them as unknown.
    column<&J::transient_arches>("transient_arches", kZero, "arches that formed and broke before the clog was declared, found every 10 steps (docs/physics.md, \"Transient arches\"); empty: unknown (a journal of an earlier version)",
        [](K, R r) { return std::optional<int>(r.transient_arches); }),
    column<&J::cpu_s>("cpu_s", kZero, "CPU seconds of the thread that ran it (the first discharge of a packing includes its settling; under unclog a fill's seconds are shared out in proportion to its avalanches' real seconds): what `--plan` costs runs at, as other processes on the same cores inflate it far less than `wall_s`; empty: unknown (a journal of an earlier version)",
        [](K, R r) { return std::optional<double>(r.cpu_s); }),
  };
  // clang-format on
}

}  // namespace

const std::vector<JournalColumn>& journal_table() {
  static const std::vector<JournalColumn> table = make_table();
  return table;
}

[[noreturn]] void FieldReader::fail(const char* what) const {
  throw JournalError(std::string("column ") + journal_table()[i_ - 1].name + ": '" +
                     escape_control(fields_[i_ - 1]) + "' is not " + what);
}

double FieldReader::real() {
  auto v = parse_double(text());
  if (!v) fail("a number");
  return *v;
}

int64_t FieldReader::integer() {
  auto v = parse_int(text());
  if (!v) fail("an integer");
  return *v;
}

int FieldReader::int32() {
  const int64_t v = integer();
  if (v < INT32_MIN || v > INT32_MAX) fail("an integer of 32 bits");
  return static_cast<int>(v);
}

uint64_t FieldReader::unsigned_integer() {
  auto v = parse_uint(text());
  if (!v) fail("a non-negative integer");
  return *v;
}

bool FieldReader::boolean() {
  auto t = text();
  if (t == "1") return true;
  if (t == "0") return false;
  fail("0 or 1");
}

uint64_t FieldReader::hex() {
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

Shape FieldReader::shape() {
  auto v = parse_shape(text());
  if (!v) fail("a shape");
  return *v;
}

Outcome FieldReader::outcome() {
  auto t = text();
  for (auto o : {Outcome::kClogged, Outcome::kDischarged, Outcome::kUnsettled, Outcome::kTimedOut})
    if (t == outcome_name(o)) return o;
  fail("an outcome");
}

}  // namespace clogbox
