// The list of grain shapes: one line per shape. Names, parsing, the shape list of the front ends
// and the geometry all read it, so a shape registered here is known everywhere.
#include <algorithm>
#include <stdexcept>

#include "clogbox/config.h"
#include "clogbox/geometry.h"
#include "shapes/disk.h"
#include "shapes/grain_shape.h"
#include "shapes/regular_polygon.h"

namespace clogbox {

namespace {

ShapeRegistration polygon(Shape id, const char* name) {
  const int n = static_cast<int>(id);  // the built-in polygons' ids are their vertex counts
  return {id, name,
          [id, n](SizeCriterion c, float skin) { return make_regular_polygon(id, n, c, skin); }};
}

std::vector<ShapeRegistration>& registry() {
  static std::vector<ShapeRegistration> shapes = {
      {Shape::kDisk, "disk", make_disk},   polygon(Shape::kTriangle, "triangle"),
      polygon(Shape::kSquare, "square"),   polygon(Shape::kPentagon, "pentagon"),
      polygon(Shape::kHexagon, "hexagon"), polygon(Shape::kHeptagon, "heptagon"),
      polygon(Shape::kOctagon, "octagon"),
  };
  return shapes;
}

}  // namespace

const std::vector<ShapeRegistration>& shape_registry() { return registry(); }

const ShapeRegistration* find_shape_registration(Shape id) {
  for (const auto& s : registry())
    if (s.id == id) return &s;
  return nullptr;
}

void register_shape(ShapeRegistration registration) {
  if (registration.name.empty() || !registration.make)
    throw std::invalid_argument("register_shape: a shape needs a name and a factory");
  for (const auto& s : registry())
    if (s.id == registration.id || s.name == registration.name)
      throw std::invalid_argument("register_shape: id " +
                                  std::to_string(static_cast<int>(registration.id)) + " or name '" +
                                  registration.name + "' is taken by '" + s.name + "'");
  registry().push_back(std::move(registration));
}

std::unique_ptr<GrainShape> make_grain_shape(Shape id, SizeCriterion criterion, float skin) {
  const ShapeRegistration* s = find_shape_registration(id);
  if (!s)
    throw std::invalid_argument("no grain shape has id " + std::to_string(static_cast<int>(id)) +
                                "; known: " + shape_names_joined());
  return s->make(criterion, skin);
}

GrainGeometry make_grain_geometry(Shape shape, SizeCriterion criterion) {
  // The skin is Box2D's, not the geometry's: any value gives the same geometry.
  return make_grain_shape(shape, criterion, b2_polygonRadius)->geometry();
}

std::string shape_name(Shape shape) {
  const ShapeRegistration* s = find_shape_registration(shape);
  return s ? s->name : "unknown";
}

std::optional<Shape> parse_shape(std::string_view name) {
  for (const auto& s : registry())
    if (name == s.name) return s.id;
  return std::nullopt;
}

bool is_known_shape(Shape shape) { return find_shape_registration(shape) != nullptr; }

std::vector<Shape> all_shapes() {
  std::vector<Shape> ids;
  for (const auto& s : registry()) ids.push_back(s.id);
  return ids;
}

std::string shape_names_joined() {
  std::string out;
  for (const auto& s : registry()) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

}  // namespace clogbox
