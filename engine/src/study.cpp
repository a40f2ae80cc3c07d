#include "clogbox/study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "clogbox/batch.h"
#include "clogbox/config_io.h"
#include "clogbox/file_io.h"
#include "clogbox/number_format.h"

namespace clogbox {

namespace {

bool good_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name == "." || name == "..") return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_'))
      return false;
  return true;
}

// A JSON scalar as the text a flag would carry.
std::string value_text(const nlohmann::ordered_json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_unsigned()) return std::to_string(v.get<uint64_t>());
  if (v.is_number_integer()) return std::to_string(v.get<int64_t>());
  if (v.is_number_float()) return format_double(v.get<double>());
  throw StudyError(where + " must be a string, a number or true/false, not " + v.dump());
}

Settings read_settings(const nlohmann::ordered_json& j, const std::string& where) {
  if (!j.is_object()) throw StudyError(where + " must be an object of config keys");
  Settings out;
  for (const auto& [key, value] : j.items()) {
    const std::string at = where + "." + key;
    if (!find_config_field(key)) throw StudyError(at + ": unknown config key '" + key + "'");
    if (key == "shape" || key == "aperture")
      throw StudyError(at + ": shapes and apertures come from the sweeps");
    std::string text = value_text(value, at);
    Config probe;
    if (auto err = set_config_field(probe, key, text)) throw StudyError(at + ": " + *err);
    out.emplace_back(key, std::move(text));
  }
  return out;
}

std::string get_string(const nlohmann::ordered_json& j, const char* key, const std::string& where,
                       bool required = true) {
  if (!j.contains(key)) {
    if (required) throw StudyError(where + ": missing key '" + key + "'");
    return "";
  }
  if (!j.at(key).is_string()) throw StudyError(where + "." + key + " must be a string");
  return j.at(key).get<std::string>();
}

void check_keys(const nlohmann::ordered_json& j, const std::set<std::string>& allowed,
                const std::string& where) {
  for (const auto& [key, value] : j.items())
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw StudyError(where + ": unknown key '" + key + "'; allowed: " + list);
    }
}

}  // namespace

namespace {

StudySweep parse_sweep(const nlohmann::ordered_json& s, const std::string& where,
                       std::set<std::string>& names) {
  if (!s.is_object()) throw StudyError(where + " must be an object");
  check_keys(s, {"name", "shapes", "apertures"}, where);
  StudySweep sweep{get_string(s, "name", where), get_string(s, "shapes", where),
                   get_string(s, "apertures", where)};
  if (!good_name(sweep.name))
    throw StudyError(where + ".name '" + sweep.name + "': allowed: a-z, 0-9, '-', '.', '_'");
  if (!names.insert("sweep:" + sweep.name).second)
    throw StudyError(where + ".name '" + sweep.name + "' appears twice");
  try {
    parse_shape_list(sweep.shapes);
    parse_aperture_list(sweep.apertures);
  } catch (const std::invalid_argument& e) {
    throw StudyError(where + ": " + e.what());
  }
  return sweep;
}

// `names` holds the sweeps' names (as "sweep:NAME") and the arms' read so far ("arm:NAME").
StudyArm parse_arm(const nlohmann::ordered_json& a, const std::string& where,
                   std::set<std::string>& names) {
  if (!a.is_object()) throw StudyError(where + " must be an object");
  check_keys(a, {"name", "note", "set", "sweeps"}, where);
  StudyArm arm;
  arm.name = get_string(a, "name", where);
  arm.note = get_string(a, "note", where, false);
  if (!good_name(arm.name))
    throw StudyError(where + ".name '" + arm.name + "': allowed: a-z, 0-9, '-', '.', '_'");
  if (!names.insert("arm:" + arm.name).second)
    throw StudyError(where + ".name '" + arm.name + "' appears twice");
  if (a.contains("set")) arm.set = read_settings(a.at("set"), where + ".set");
  if (a.contains("sweeps")) {
    const auto& list = a.at("sweeps");
    if (!list.is_array() || list.empty())
      throw StudyError(where + ".sweeps must be a non-empty array of sweep names");
    for (const auto& name : list) {
      if (!name.is_string() || !names.count("sweep:" + name.get<std::string>()))
        throw StudyError(where + ".sweeps: " + name.dump() + " is not a sweep of this study");
      arm.sweeps.push_back(name.get<std::string>());
    }
  }
  return arm;
}

// Every arm at every point of every sweep must be a valid configuration.
void check_every_point(const StudyPlan& plan, const std::string& source) {
  for (const StudyArm& arm : plan.arms) {
    const Config base = arm_config(plan, arm);
    for (const StudySweep& sweep : plan.sweeps)
      if (arm.runs_sweep(sweep.name))
        for (Shape shape : parse_shape_list(sweep.shapes))
          for (double d : parse_aperture_list(sweep.apertures)) {
            const auto errors = validate(run_config(base, shape, d));
            if (!errors.empty())
              throw StudyError(source + ": arm '" + arm.name + "', " + shape_name(shape) +
                               " at D = " + format_double(d) + ": " + format_errors(errors));
          }
  }
}

}  // namespace

StudyPlan parse_study(std::string_view text, const std::string& source) {
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    auto pos = what.find("] ");
    throw StudyError(
        source + ": not valid JSON: " + (pos == std::string::npos ? what : what.substr(pos + 2)));
  }
  if (!j.is_object()) throw StudyError(source + ": must be a JSON object");
  check_keys(j, {"description", "runs", "precision", "set", "sweeps", "arms"}, source);
  StudyPlan plan;
  plan.description = get_string(j, "description", source, false);
  if (!j.contains("runs") || !j.at("runs").is_number_integer() || j.at("runs").get<int64_t>() < 1 ||
      j.at("runs").get<int64_t>() > 100000000)
    throw StudyError(source + ": runs must be an integer from 1 to 100000000");
  plan.runs = j.at("runs").get<int64_t>();
  if (j.contains("precision")) {
    const auto& p = j.at("precision");
    if (!p.is_number() || !(p.get<double>() > 0 && p.get<double>() <= 0.5))
      throw StudyError(source + ": precision " + p.dump() +
                       "; allowed: a half-width in (0, 0.5] (runs is then the most per point)");
    plan.precision = p.get<double>();
  }
  if (j.contains("set")) plan.set = read_settings(j.at("set"), source + ": set");
  if (!j.contains("sweeps") || !j.at("sweeps").is_array() || j.at("sweeps").empty())
    throw StudyError(source + ": sweeps must be a non-empty array");
  if (!j.contains("arms") || !j.at("arms").is_array() || j.at("arms").empty())
    throw StudyError(source + ": arms must be a non-empty array");
  std::set<std::string> names;
  for (size_t i = 0; i < j.at("sweeps").size(); ++i)
    plan.sweeps.push_back(
        parse_sweep(j.at("sweeps")[i], source + ": sweeps[" + std::to_string(i) + "]", names));
  for (size_t i = 0; i < j.at("arms").size(); ++i)
    plan.arms.push_back(
        parse_arm(j.at("arms")[i], source + ": arms[" + std::to_string(i) + "]", names));
  check_every_point(plan, source);
  return plan;
}

StudyPlan load_study_file(const std::string& path) {
  const std::optional<std::string> text = read_file(path);
  if (!text) throw StudyError(path + ": cannot read the study file");
  return parse_study(*text, path);
}

bool StudyArm::runs_sweep(const std::string& sweep) const {
  if (sweeps.empty()) return true;
  for (const auto& s : sweeps)
    if (s == sweep) return true;
  return false;
}

Settings arm_settings(const StudyPlan& plan, const StudyArm& arm) {
  Settings out = plan.set;
  out.insert(out.end(), arm.set.begin(), arm.set.end());
  return out;
}

Config arm_config(const StudyPlan& plan, const StudyArm& arm) {
  Config config;
  for (const auto& [key, text] : arm_settings(plan, arm))
    if (auto error = set_config_field(config, key, text))
      throw StudyError("arm '" + arm.name + "': " + key + ": " + *error);
  return config;
}

Sweep study_sweep(const StudySweep& sweep, int64_t runs) {
  Sweep out;
  out.shapes = parse_shape_list(sweep.shapes);
  out.apertures = parse_aperture_list(sweep.apertures);
  out.runs = runs;
  return out;
}

std::string study_batch_dir(const std::string& out, const StudyArm& arm, const StudySweep& sweep) {
  return out + "/" + arm.name + "/" + sweep.name;
}

std::string study_csv(const std::vector<StudyRow>& rows, const std::vector<int>& ns) {
  std::ostringstream os;
  os << "arm,shape,aperture,runs,avalanches,unsettled";
  for (int n : ns) os << ",J_" << n << ",J_" << n << "_low,J_" << n << "_high";
  os << ",mean_s,median_s,mean_arch,arch_side_share,packing_fraction,packing_order,awake_grains"
        ",clogs,"
     << diagnostics_interval_header() << '\n';
  const auto d = format_double;
  for (const StudyRow& r : rows) {
    const GroupStatistics& g = r.stats;
    const Summary& s = g.summary;
    os << r.arm << ',' << shape_name(g.shape) << ',' << d(g.aperture) << ',' << s.runs << ','
       << g.avalanches << ',' << s.unsettled;
    for (int n : ns) {
      const Proportion& j = s.jamming.at(n);
      os << ',' << d(j.value) << ',' << d(j.low) << ',' << d(j.high);
    }
    os << ',' << d(s.mean_s) << ',' << d(s.median_s) << ',' << d(s.mean_arch) << ','
       << d(g.arch_side_share.value) << ',' << d(g.packing_fraction.value) << ','
       << d(g.packing_order.value) << ',' << d(g.awake_grains.value);
    // The diagnostics' intervals, after the columns earlier versions wrote.
    os << ',' << g.arch_side_share.n << ',' << diagnostics_interval_values(g) << '\n';
  }
  return os.str();
}

namespace {

// The arm column is 16 wide, or as wide as the longest arm's name: the columns stay aligned.
int arm_column_width(const std::vector<StudyRow>& rows) {
  int width = 16;
  for (const StudyRow& r : rows) width = std::max(width, static_cast<int>(r.arm.size()));
  return std::min(width, 200);  // the line buffer's bound; names are never this long
}

// "0.452 [0.431,0.473]" at `decimals`, the bounds as "-" where not known (fewer than two values).
std::string with_interval(double value, double low, double high, int decimals) {
  char buf[96];
  if (std::isnan(low) || std::isnan(high))
    std::snprintf(buf, sizeof buf, "%.*f [-,-]", decimals, value);
  else
    std::snprintf(buf, sizeof buf, "%.*f [%.*f,%.*f]", decimals, value, decimals, low, decimals,
                  high);
  return buf;
}

}  // namespace

std::string study_table(const std::vector<StudyRow>& rows, const std::vector<int>& ns) {
  std::string out;
  char buf[512];
  const int arm_width = arm_column_width(rows);
  std::snprintf(buf, sizeof buf, "%-*s %-9s %5s %5s %5s", arm_width, "arm", "shape", "D", "aval",
                "unset");
  out += buf;
  for (int n : ns) {
    std::snprintf(buf, sizeof buf, " %20s", ("J_" + std::to_string(n) + " [95%]").c_str());
    out += buf;
  }
  out += "  mean_s  arch  side  order    phi  awake\n";
  for (const StudyRow& r : rows) {
    const GroupStatistics& g = r.stats;
    const Summary& s = g.summary;
    std::snprintf(buf, sizeof buf, "%-*s %-9s %5s %5lld %5lld", arm_width, r.arm.c_str(),
                  shape_name(g.shape).c_str(), format_double(g.aperture).c_str(),
                  static_cast<long long>(g.avalanches), static_cast<long long>(s.unsettled));
    out += buf;
    for (int n : ns) {
      const Proportion& j = s.jamming.at(n);
      std::snprintf(buf, sizeof buf, " %5.3f [%5.3f,%5.3f]", j.value, j.low, j.high);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, " %7.1f %5.2f %5.2f %6.3f %6.3f %6.1f\n", s.mean_s, s.mean_arch,
                  g.arch_side_share.value, g.packing_order.value, g.packing_fraction.value,
                  g.awake_grains.value);
    out += buf;
  }
  return out;
}

std::string study_diagnostics_table(const std::vector<StudyRow>& rows) {
  std::string out =
      "diagnostics, 95% intervals: arch side-to-side share and windows ended asleep over the "
      "clogs, packing over the fills, grains awake at the end over the avalanches\n";
  char buf[512];
  const int arm_width = arm_column_width(rows);
  std::snprintf(buf, sizeof buf, "%-*s %-9s %5s %5s %19s %19s %5s %19s %19s %5s %22s\n", arm_width,
                "arm", "shape", "D", "clogs", "side [95%]", "asleep [95%]", "fills", "phi [95%]",
                "order [95%]", "aval", "awake [95%]");
  out += buf;
  for (const StudyRow& r : rows) {
    const GroupStatistics& g = r.stats;
    const auto& side = g.arch_side_share;
    const auto& phi = g.packing_fraction;
    const auto& order = g.packing_order;
    const auto& awake = g.awake_grains;
    std::snprintf(
        buf, sizeof buf, "%-*s %-9s %5s %5lld %19s %19s %5lld %19s %19s %5lld %22s\n", arm_width,
        r.arm.c_str(), shape_name(g.shape).c_str(), format_double(g.aperture).c_str(),
        static_cast<long long>(side.n), with_interval(side.value, side.low, side.high, 3).c_str(),
        with_interval(g.window_asleep.value, g.window_asleep.low, g.window_asleep.high, 3).c_str(),
        static_cast<long long>(phi.n), with_interval(phi.value, phi.low, phi.high, 3).c_str(),
        with_interval(order.value, order.low, order.high, 3).c_str(),
        static_cast<long long>(awake.n),
        with_interval(awake.value, awake.low, awake.high, 1).c_str());
    out += buf;
  }
  return out;
}

std::vector<StudyShiftDifferences> study_shift_differences(
    const std::vector<StudyPairing>& pairings) {
  std::vector<StudyShiftDifferences> out;
  std::vector<std::string> arms;  // in order of first appearance
  for (const StudyPairing& p : pairings)
    if (std::find(arms.begin(), arms.end(), p.arm) == arms.end()) arms.push_back(p.arm);
  for (const std::string& arm : arms) {
    StudyShiftDifferences d{arm, "", {}};
    std::vector<PairedShift> shifts;
    for (const StudyPairing& p : pairings)
      if (p.arm == arm) {
        d.reference = p.reference;
        shifts.insert(shifts.end(), p.shifts.begin(), p.shifts.end());
      }
    // By N, the points in sweep order within each: shift_differences pairs points at one N.
    std::stable_sort(shifts.begin(), shifts.end(),
                     [](const PairedShift& a, const PairedShift& b) { return a.n < b.n; });
    d.differences = shift_differences(shifts);
    if (!d.differences.empty()) out.push_back(std::move(d));
  }
  return out;
}

std::string study_differences_csv(const std::vector<StudyShiftDifferences>& arms) {
  std::ostringstream os;
  os << "arm,reference,N,first_shape,first_aperture,first_shift,second_shape,second_aperture,"
        "second_shift,difference,low,high\n";
  const auto d = format_double;
  for (const StudyShiftDifferences& arm : arms)
    for (const ShiftDifference& x : arm.differences)
      os << arm.arm << ',' << arm.reference << ',' << x.first.n << ',' << shape_name(x.first.shape)
         << ',' << d(x.first.aperture) << ',' << d(x.first.shift) << ','
         << shape_name(x.second.shape) << ',' << d(x.second.aperture) << ',' << d(x.second.shift)
         << ',' << d(x.difference) << ',' << d(x.low) << ',' << d(x.high) << '\n';
  return os.str();
}

std::string study_paired_csv(const std::vector<StudyPairing>& pairings) {
  std::ostringstream os;
  os << "arm,reference,sweep,shape,aperture,N,pairs,only_arm,only_reference,both,shift,"
        "shift_low,shift_high,mcnemar_p\n";
  const auto d = format_double;
  for (const StudyPairing& pairing : pairings)
    for (const PairedShift& p : pairing.shifts)
      os << pairing.arm << ',' << pairing.reference << ',' << pairing.sweep << ','
         << shape_name(p.shape) << ',' << d(p.aperture) << ',' << p.n << ',' << p.pairs << ','
         << p.only_a << ',' << p.only_b << ',' << p.both << ',' << d(p.shift) << ',' << d(p.low)
         << ',' << d(p.high) << ',' << d(p.p_value) << '\n';
  return os.str();
}

}  // namespace clogbox
