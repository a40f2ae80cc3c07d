// The configuration of one silo experiment. Defaults are the paper's (README, physics); every value
// can be changed by the front ends, and every front end goes through validate() before using a
// Config.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clogbox {

// Grain shapes: a disk or a regular polygon. The value is the shape's stable id, stored in
// journals and mixed into run seeds: never change or reuse one (for the built-in polygons it is
// their vertex count). Each shape is a part of its own (engine/src/shapes/), registered once.
enum class Shape : int {
  kDisk = 0,
  kTriangle = 3,
  kSquare = 4,
  kPentagon = 5,
  kHexagon = 6,
  kHeptagon = 7,
  kOctagon = 8
};

// How polygons are sized relative to the disk of diameter d (README, physics: "Grains").
enum class SizeCriterion { kArea, kCircumdiameter, kPerimeter };

// How avalanches are produced (docs/physics.md, "One avalanche" and "Other protocols").
enum class Protocol { kRefill, kUnclog, kTap };

// Modelling choices the paper leaves open (docs/fidelity.md). Each is uniform for every shape.
// Walls, base and aperture edges: Box2D edge shapes, or polygon boxes (Box2D before 2.2 had no
// edge shape, so a program of the paper's time built its silo from boxes).
enum class WallModel { kEdge, kBox };
// When settling ends: every grain slower than settle_speed (rim speed of rotation included); the
// mean kinetic energy per grain below that of a grain moving at settle_speed; every grain asleep.
enum class SettleRule { kSpeed, kEnergy, kAsleep };
// How the grains are placed before settling: random sequential addition in the box; the same in
// a column twice the silo's height (the grains fall further and hit harder); or in layers of
// about a hundred grains, each dropped onto the pile a few tau after the previous one.
enum class FillMode { kBox, kColumn, kLayers };
// How Box2D picks the face a contact of two polygons is built on: among every face, the other
// polygon's only if clearly better (Box2D 2.3 on); or by a local climb from the face towards the
// other's centroid, with Box2D 2.2's tolerances (2.1 and 2.2). Emulated (reference_face.h).
enum class ReferenceFace { kGlobal, kHillClimb };

// These read the shape registry (engine/src/shapes/shape_registry.cpp).
std::string shape_name(Shape shape);  // "unknown" for an id nobody registered
std::optional<Shape> parse_shape(std::string_view name);
bool is_known_shape(Shape shape);
std::vector<Shape> all_shapes();   // in registration order: disk, triangle ... octagon
std::string shape_names_joined();  // "disk, triangle, square, ..." for error messages

std::string criterion_name(SizeCriterion c);
std::optional<SizeCriterion> parse_criterion(std::string_view name);
std::string protocol_name(Protocol p);
std::optional<Protocol> parse_protocol(std::string_view name);
std::string wall_model_name(WallModel w);
std::string settle_rule_name(SettleRule r);
std::string fill_mode_name(FillMode f);

struct Config {
  // Grains.
  Shape shape = Shape::kDisk;
  SizeCriterion criterion = SizeCriterion::kArea;
  int grains = 2000;
  double density = 0.01;      // kg/m^2 (material density of the 2D grains)
  double friction = 0.5;      // Coulomb coefficient, grain-grain and grain-wall
  double restitution = 0.05;  // grain-grain and grain-wall
  double grain_size = 0.01;   // d in metres: the disk's diameter, the length unit
  double gravity = 9.8;       // m/s^2, along -y

  // Silo, in units of d.
  double width = 20.0;
  double height = 180.0;
  double aperture = 3.5;  // D, centred in the flat base

  // Integrator: dt = dt_factor * sqrt(d/g); Box2D solver iterations.
  double dt_factor = 0.025;
  int velocity_iterations = 20;
  int position_iterations = 20;

  // Protocol.
  Protocol protocol = Protocol::kRefill;
  double clog_timeout = 5.0;  // s of simulated time with no grain passing -> the run ends
  // Settling ends when every grain is slower than settle_speed (units of sqrt(g d)), checked
  // after at least settle_min_time; a run still moving at settle_max_time is "unsettled".
  double settle_speed = 0.01;
  double settle_min_time = 0.2;   // s
  double settle_max_time = 20.0;  // s
  // Discharge is given up (outcome "timeout") after this much simulated time; it only guards
  // against a silo that never clogs nor empties (grains rolling forever on the flat base).
  double max_discharge_time = 600.0;  // s

  // Approximate end of the clog window (issue 5): off by default. When on, the window closes as
  // soon as every grain in the silo has been slower than quiescence_speed (units of sqrt(g d))
  // for quiescence_time seconds. The exact end (every body asleep) is always on.
  bool quiescence_shortcut = false;
  double quiescence_speed = 1e-3;
  double quiescence_time = 0.5;

  // unclog protocol: avalanches per fill.
  int avalanches = 10;
  // tap protocol: number of taps and peak acceleration of each half-sine pulse (units of g).
  int taps = 0;
  double tap_intensity = 2.0;
  double tap_duration = 0.05;  // s, length of one half-sine pulse

  // Modelling choices (docs/fidelity.md); the defaults are what clogbox has always done.
  WallModel walls = WallModel::kEdge;
  bool sleep = true;  // Box2D may put resting bodies to sleep (and the clog window may end early)
  SettleRule settle_rule = SettleRule::kSpeed;
  FillMode fill = FillMode::kBox;
  bool warm_starting = true;  // Box2D reuses last step's contact impulses
  bool continuous = true;     // Box2D's continuous collision (time of impact) against the walls
  // Contacts closing slower than this do not bounce, in units of sqrt(g d). Negative: Box2D's
  // stock threshold, 1 length unit (one d) per second, whatever g and d are.
  double restitution_threshold = -1;
  // The skin Box2D rounds every polygon and wall edge by (b2_polygonRadius), in d. Box2D's is
  // 0.01 of its length unit; a program whose world had d = 0.1 unit would have a skin of 0.1 d.
  // Disks have none. The fill keeps grains this far apart and from the walls.
  double polygon_skin = 0.01;
  // Box2D solves a side-to-side (two-point) contact as one 2x2 system unless its condition
  // number exceeds this; then at its first point only. 1000 is Box2D 2.4's own (and that of
  // every release since 2011); Box2D 2.1 had 100. A lower value is emulated (block_solver_limit.h).
  double block_solver_limit = 1000;
  ReferenceFace reference_face = ReferenceFace::kGlobal;
  // Box2D's position solver stops once no contact is deeper than this many linear slops: 3 in
  // Box2D 2.2.1 and later (2.4 included), 1.5 in Box2D 2.1. A smaller value is emulated by
  // further passes after the step (position_tolerance.h).
  double position_tolerance = 3;

  uint64_t seed = 1;  // base seed of a batch, or the seed of a single run

  // Derived quantities (not settable).
  double tau() const;                          // sqrt(d/g), s
  double dt() const;                           // time step, s
  double gravity_units() const;                // g/d, the gravity in Box2D units (d/s^2)
  double restitution_threshold_units() const;  // the threshold in Box2D units (d/s)
};

struct ConfigError {
  std::string field;    // the flag / config key, e.g. "aperture"
  std::string message;  // what is wrong and what is allowed, naming the value
};

// Every problem of the configuration, by field name. Empty when the configuration is usable.
std::vector<ConfigError> validate(const Config& config);

// "field: message" lines joined by "; ", for one-line error reports.
std::string format_errors(const std::vector<ConfigError>& errors);

}  // namespace clogbox
