// Names of the enums and the one validate() every front end goes through.
#include "clogbox/config.h"

#include <cmath>
#include <sstream>

#include "clogbox/geometry.h"
#include "clogbox/protocol.h"

namespace clogbox {

namespace {

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::string criterion_name(SizeCriterion c) {
  switch (c) {
    case SizeCriterion::kArea:
      return "area";
    case SizeCriterion::kCircumdiameter:
      return "circumdiameter";
    case SizeCriterion::kPerimeter:
      return "perimeter";
  }
  return "unknown";
}

std::optional<SizeCriterion> parse_criterion(std::string_view name) {
  for (auto c : {SizeCriterion::kArea, SizeCriterion::kCircumdiameter, SizeCriterion::kPerimeter})
    if (name == criterion_name(c)) return c;
  return std::nullopt;
}

std::string protocol_name(Protocol p) { return protocol_info(p).name; }

std::optional<Protocol> parse_protocol(std::string_view name) {
  for (const ProtocolInfo& p : protocols())
    if (name == p.name) return p.id;
  return std::nullopt;
}

double Config::tau() const { return std::sqrt(grain_size / gravity); }
double Config::dt() const { return dt_factor * tau(); }
double Config::gravity_units() const { return gravity / grain_size; }
double Config::restitution_threshold_units() const {
  return restitution_threshold < 0 ? 1.0 : restitution_threshold * std::sqrt(gravity_units());
}

std::string wall_model_name(WallModel w) { return w == WallModel::kBox ? "box" : "edge"; }
std::string settle_rule_name(SettleRule r) {
  return r == SettleRule::kEnergy ? "energy" : r == SettleRule::kAsleep ? "asleep" : "speed";
}
std::string fill_mode_name(FillMode f) {
  return f == FillMode::kColumn ? "column" : f == FillMode::kLayers ? "layers" : "box";
}

namespace {

// Collects the errors of one validate() call, in the order the checks run.
struct Checks {
  const Config& c;
  std::vector<ConfigError> errors;
  void fail(const char* field, std::string message) {
    errors.push_back({field, std::move(message)});
  }
  // NaN fails every comparison, so each check is written as "accept only if in range".
  static bool in_range(double v, double lo, double hi) {
    return std::isfinite(v) && v >= lo && v <= hi;
  }
  // The groups of checks, in the order validate() runs them.
  void grains();
  void box();
  void solver();
  void protocol_and_knobs();
  void capacity();
};

// The grains and their material.
void Checks::grains() {
  if (!is_known_shape(c.shape)) fail("shape", "unknown shape; allowed: " + shape_names_joined());
  if (!(c.grains >= 1 && c.grains <= 200000))
    fail("grains", std::to_string(c.grains) + " grains; allowed: 1 to 200000");
  if (!in_range(c.density, 1e-9, 1e9) || c.density <= 0)
    fail("density", num(c.density) + " kg/m^2; allowed: 1e-9 to 1e9 kg/m^2");
  if (!in_range(c.friction, 0, 10)) fail("friction", num(c.friction) + "; allowed: 0 to 10");
  if (!in_range(c.restitution, 0, 1)) fail("restitution", num(c.restitution) + "; allowed: 0 to 1");
  if (!in_range(c.grain_size, 1e-6, 1e3))
    fail("grain-size", num(c.grain_size) + " m; allowed: 1e-6 to 1000 m");
  if (!in_range(c.gravity, 1e-6, 1e6))
    fail("gravity", num(c.gravity) + " m/s^2; allowed: 1e-6 to 1e6 m/s^2");
}

// The box and the aperture, against the grain's size.
void Checks::box() {
  const bool known_shape = is_known_shape(c.shape);
  // The size checks below need a geometry: the disk's stands in for an unknown shape.
  const GrainGeometry g = make_grain_geometry(known_shape ? c.shape : Shape::kDisk, c.criterion);
  const double grain_width = 2 * g.circumradius;
  if (!in_range(c.width, 2.0, 1000.0)) fail("width", num(c.width) + " d; allowed: 2 to 1000 d");
  if (!in_range(c.height, 2.0, 10000.0))
    fail("height", num(c.height) + " d; allowed: 2 to 10000 d");
  // Narrower than the grain at its narrowest, no grain can ever pass (and the clog rule finds no
  // grain over a vanishing gap): refused rather than recorded as s = 0.
  const double narrowest = g.min_width;
  if (!std::isfinite(c.aperture) || c.aperture <= 0)
    fail("aperture", num(c.aperture) + " d; allowed: greater than 0 and less than the width");
  else if (c.aperture < narrowest)
    fail("aperture", num(c.aperture) + " d is narrower than any " + shape_name(c.shape) + " (" +
                         num(narrowest) +
                         " d across at its narrowest); allowed: " + num(narrowest) + " d or more");
  else if (std::isfinite(c.width) && c.width - 2 * grain_width < narrowest)
    // No aperture fits: the silo is too narrow for this shape whatever D is (and "up to width -
    // 2 grain widths" would be a negative number).
    fail("width", num(c.width) + " d is too narrow for a silo of " + shape_name(c.shape) +
                      "s: the narrowest aperture a " + shape_name(c.shape) + " passes (" +
                      num(narrowest) + " d) and a grain width of base on each side (" +
                      num(2 * grain_width) + " d in all) need " + num(narrowest + 2 * grain_width) +
                      " d; allowed: " + num(narrowest + 2 * grain_width) + " d or more");
  else if (std::isfinite(c.width) && c.aperture > c.width - 2 * grain_width)
    fail("aperture", num(c.aperture) + " d is too wide for a silo " + num(c.width) +
                         " d wide; allowed: up to width - 2 grain widths = " +
                         num(c.width - 2 * grain_width) + " d");
}

// The solver and the durations of the phases.
void Checks::solver() {
  if (!in_range(c.dt_factor, 1e-5, 0.5))
    fail("dt-factor", num(c.dt_factor) + "; allowed: 1e-5 to 0.5 (units of sqrt(d/g))");
  if (!(c.velocity_iterations >= 1 && c.velocity_iterations <= 1000))
    fail("velocity-iterations", std::to_string(c.velocity_iterations) + "; allowed: 1 to 1000");
  if (!(c.position_iterations >= 1 && c.position_iterations <= 1000))
    fail("position-iterations", std::to_string(c.position_iterations) + "; allowed: 1 to 1000");
  if (!in_range(c.clog_timeout, 1e-3, 1e5))
    fail("clog-timeout", num(c.clog_timeout) + " s; allowed: 0.001 to 100000 s");
  if (!in_range(c.settle_speed, 1e-9, 10))
    fail("settle-speed", num(c.settle_speed) + "; allowed: 1e-9 to 10 (units of sqrt(g d))");
  if (!in_range(c.settle_min_time, 0, 1e5))
    fail("settle-min-time", num(c.settle_min_time) + " s; allowed: 0 to 100000 s");
  if (!in_range(c.settle_max_time, 1e-3, 1e5) || c.settle_max_time < c.settle_min_time)
    fail("settle-max-time",
         num(c.settle_max_time) + " s; allowed: 0.001 to 100000 s and at least settle-min-time");
  if (!in_range(c.max_discharge_time, 1e-3, 1e7) || c.max_discharge_time < c.clog_timeout)
    fail("max-discharge-time",
         num(c.max_discharge_time) + " s; allowed: at least clog-timeout, up to 1e7 s");
  if (!in_range(c.quiescence_speed, 1e-12, 1))
    fail("quiescence-speed",
         num(c.quiescence_speed) + "; allowed: 1e-12 to 1 (units of sqrt(g d))");
  if (!in_range(c.quiescence_time, 0, 1e5))
    fail("quiescence-time", num(c.quiescence_time) + " s; allowed: 0 to 100000 s");
}

// The protocols' parameters and the knobs of docs/fidelity.md.
void Checks::protocol_and_knobs() {
  if (!(c.avalanches >= 1 && c.avalanches <= 1000000))
    fail("avalanches", std::to_string(c.avalanches) + "; allowed: 1 to 1000000");
  if (!(c.taps >= 0 && c.taps <= 100000))
    fail("taps", std::to_string(c.taps) + "; allowed: 0 to 100000");
  if (!in_range(c.tap_intensity, 0, 1000))
    fail("tap-intensity", num(c.tap_intensity) + "; allowed: 0 to 1000 (units of g)");
  if (!in_range(c.tap_duration, 1e-4, 10))
    fail("tap-duration", num(c.tap_duration) + " s; allowed: 0.0001 to 10 s");

  if (!std::isfinite(c.restitution_threshold) || c.restitution_threshold > 100)
    fail("restitution-threshold",
         num(c.restitution_threshold) +
             "; allowed: 0 to 100 (units of sqrt(g d)), or negative for Box2D's stock 1 d/s");
  if (!in_range(c.polygon_skin, 0.001, 0.25))
    fail("polygon-skin", num(c.polygon_skin) + " d; allowed: 0.001 to 0.25 d");
  // Above Box2D's own limit cannot be emulated: Box2D would cut those contacts itself.
  if (!in_range(c.block_solver_limit, 1, 1000))
    fail("block-solver-limit",
         num(c.block_solver_limit) + "; allowed: 1 to 1000 (Box2D 2.4's own; Box2D 2.1's: 100)");
  // Above Box2D's own tolerance cannot be emulated (Box2D has stopped by then); at 1 slop or less
  // Baumgarte's correction, which stops at one slop, could never reach it.
  if (!in_range(c.position_tolerance, 1.01, 3))
    fail("position-tolerance", num(c.position_tolerance) +
                                   " slops; allowed: 1.01 to 3 linear slops (Box2D 2.4's own: 3; "
                                   "Box2D 2.1's: 1.5)");
  if (c.settle_rule == SettleRule::kAsleep && !c.sleep)
    fail("settle-rule", "'asleep' needs sleeping; allowed with --sleep off: speed, energy");
}

// More grains than can ever be placed.
void Checks::capacity() {
  const GrainGeometry g =
      make_grain_geometry(is_known_shape(c.shape) ? c.shape : Shape::kDisk, c.criterion);
  // More grains than can ever be placed: the fill extends the walls upward, but a column
  // more than 50 times the silo's height is not a silo any more.
  if (std::isfinite(c.width) && std::isfinite(c.height) && c.width >= 2 && c.height >= 2 &&
      c.grains >= 1) {
    // Random placement reaches at most ~55% for disks and less for polygons; 0.3 is safe.
    const double capacity = 0.3 * c.width * (50 * c.height) / g.area;
    if (c.grains > capacity)
      fail("grains", std::to_string(c.grains) + " grains cannot be placed in a silo " +
                         num(c.width) + " d wide (walls extended to 50 x height); allowed: up to " +
                         std::to_string(static_cast<long long>(capacity)));
  }
}

}  // namespace

std::vector<ConfigError> validate(const Config& c) {
  Checks k{c, {}};
  k.grains();
  k.box();
  k.solver();
  k.protocol_and_knobs();
  k.capacity();
  return std::move(k.errors);
}

std::string format_errors(const std::vector<ConfigError>& errors) {
  std::string out;
  for (const auto& e : errors) {
    if (!out.empty()) out += "; ";
    out += e.field + ": " + e.message;
  }
  return out;
}

}  // namespace clogbox
