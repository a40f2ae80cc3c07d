// DIR/batch.json: what a batch directory was started with, so --resume and stats can refuse a
// journal that belongs to another configuration.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "clogbox/batch.h"
#include "clogbox/config_io.h"
#include "clogbox/number_format.h"
#include "clogbox/precision.h"

namespace clogbox {

std::string manifest_to_json(const BatchManifest& m) {
  nlohmann::ordered_json j;
  j["program"] = "clogbox";
  j["version"] = m.program_version;
  j["config"] = nlohmann::ordered_json::parse(config_to_json(m.config, -1));
  // The sweep decides every run's shape and aperture; the base config's would only mislead.
  j["config"].erase("shape");
  j["config"].erase("aperture");
  std::vector<std::string> shapes;
  for (Shape s : m.sweep.shapes) shapes.push_back(shape_name(s));
  j["sweep"] = {{"shapes", shapes}, {"apertures", m.sweep.apertures}, {"runs", m.sweep.runs}};
  j["shard"] = {{"index", m.shard.index}, {"count", m.shard.count}};
  // Only batches that use it say so: the manifests of fixed-size batches stay as they were.
  if (m.precision.enabled())
    j["precision"] = {{"halfwidth", m.precision.halfwidth},
                      {"min_runs", m.precision.min_runs},
                      {"N", m.precision.ns}};
  if (!m.targets.empty()) {
    auto& list = j["targets"] = nlohmann::ordered_json::array();
    for (const auto& [point, runs] : m.targets)
      list.push_back(
          {{"shape", shape_name(point.first)}, {"aperture", point.second}, {"runs", runs}});
  }
  j["seed_rule"] = "run seed = derive_run_seed(config.seed, shape, run), independent of D";
  return j.dump(2) + "\n";
}

BatchManifest manifest_from_json(std::string_view text, const std::string& source) {
  BatchManifest m;
  try {
    const auto j = nlohmann::json::parse(text.begin(), text.end());
    m.program_version = j.at("version").get<std::string>();
    m.config = config_from_json(j.at("config").dump(), source + " (config)");
    for (const auto& s : j.at("sweep").at("shapes")) {
      auto shape = parse_shape(s.get<std::string>());
      if (!shape) throw std::invalid_argument("unknown shape " + s.dump());
      m.sweep.shapes.push_back(*shape);
    }
    m.sweep.apertures = j.at("sweep").at("apertures").get<std::vector<double>>();
    m.sweep.runs = j.at("sweep").at("runs").get<int64_t>();
    m.shard.index = j.at("shard").at("index").get<int>();
    m.shard.count = j.at("shard").at("count").get<int>();
    if (j.contains("precision")) {
      const auto& p = j.at("precision");
      m.precision.halfwidth = p.at("halfwidth").get<double>();
      m.precision.min_runs = p.at("min_runs").get<int64_t>();
      m.precision.ns = p.at("N").get<std::vector<int>>();
      m.precision.max_runs = m.sweep.runs;
      check_precision_rule(m.precision);
    }
    if (j.contains("targets")) {
      if (!m.precision.enabled()) throw std::invalid_argument("targets without precision");
      for (const auto& t : j.at("targets")) {
        const auto shape = parse_shape(t.at("shape").get<std::string>());
        const double d = t.at("aperture").get<double>();
        const int64_t runs = t.at("runs").get<int64_t>();
        const std::string what = t.at("shape").get<std::string>() + " D=" + format_double(d);
        if (!shape ||
            std::find(m.sweep.shapes.begin(), m.sweep.shapes.end(), *shape) ==
                m.sweep.shapes.end() ||
            std::find(m.sweep.apertures.begin(), m.sweep.apertures.end(), d) ==
                m.sweep.apertures.end())
          throw std::invalid_argument("target of " + what + ", a point not in the sweep");
        if (runs < pilot_runs(m.precision) || runs > m.precision.max_runs)
          throw std::invalid_argument("target of " + what + ": " + std::to_string(runs) +
                                      " runs, outside the pilot's " +
                                      std::to_string(pilot_runs(m.precision)) + " .. max-runs " +
                                      std::to_string(m.precision.max_runs));
        if (!m.targets.emplace(PointKey{*shape, d}, runs).second)
          throw std::invalid_argument("two targets of " + what);
      }
    }
  } catch (const ConfigFileError& e) {
    throw std::invalid_argument(e.what());
  } catch (const std::exception& e) {
    throw std::invalid_argument(source + ": not a batch manifest: " + e.what());
  }
  return m;
}

std::vector<std::string> manifest_differences(const BatchManifest& a, const BatchManifest& b,
                                              bool compare_shard) {
  std::vector<std::string> out;
  for (const auto& field : config_differences(a.config, b.config)) {
    if (field == "shape" || field == "aperture") continue;
    out.push_back(field + ": " + get_config_field(a.config, field) + " vs " +
                  get_config_field(b.config, field));
  }
  auto shapes = [](const Sweep& s) {
    std::string t;
    for (Shape x : s.shapes) {
      if (!t.empty()) t += ',';
      t += shape_name(x);
    }
    return t;
  };
  auto apertures = [](const Sweep& s) {
    std::string t;
    for (double d : s.apertures) {
      if (!t.empty()) t += ',';
      t += format_double(d);
    }
    return t;
  };
  if (shapes(a.sweep) != shapes(b.sweep))
    out.push_back("shapes: " + shapes(a.sweep) + " vs " + shapes(b.sweep));
  if (apertures(a.sweep) != apertures(b.sweep))
    out.push_back("apertures: " + apertures(a.sweep) + " vs " + apertures(b.sweep));
  if (a.sweep.runs != b.sweep.runs)
    out.push_back("runs: " + std::to_string(a.sweep.runs) + " vs " + std::to_string(b.sweep.runs));
  const auto rule = [](const PrecisionRule& r) {
    if (!r.enabled()) return std::string("off");
    std::string t = format_double(r.halfwidth) + " (min-runs " + std::to_string(r.min_runs) + ", N";
    for (int n : r.ns) {
      t += ' ';  // appended, not " " + ...: that trips a GCC 12 -Wrestrict false positive
      t += std::to_string(n);
    }
    return t + ")";
  };
  if (rule(a.precision) != rule(b.precision))
    out.push_back("precision: " + rule(a.precision) + " vs " + rule(b.precision));
  if (compare_shard && (a.shard.index != b.shard.index || a.shard.count != b.shard.count))
    out.push_back("shard: " + format_shard(a.shard) + " vs " + format_shard(b.shard));
  return out;
}

}  // namespace clogbox
