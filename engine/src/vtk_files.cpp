// The VTK XML text of grains, walls and a .pvd collection (clogbox/vtk_files.h). Numbers are
// written with append_number (clogbox/number_format.h): the shortest text that reads back to the
// same value, whatever the locale. Box2D's state is float, so points and velocities are Float32
// and lose nothing.
#include "clogbox/vtk_files.h"

#include <cmath>

#include "clogbox/geometry.h"
#include "clogbox/number_format.h"

namespace clogbox {

namespace {

// One array; `values` already written, space-separated.
void data_array(std::string& out, const char* type, const char* name, int components,
                const std::string& values, const char* indent = "        ") {
  out += indent;
  out += "<DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += "\"";
  if (components > 1) {
    out += " NumberOfComponents=\"";
    append_number(out, components);
    out += "\"";
  }
  out += " format=\"ascii\">\n";
  out += values;
  if (!values.empty() && values.back() != '\n') out += '\n';
  out += indent;
  out += "</DataArray>\n";
}

// One field-data value (a single tuple).
template <typename T>
void field(std::string& out, const char* type, const char* name, T value) {
  out += "      <DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += "\" NumberOfTuples=\"1\" format=\"ascii\">";
  append_number(out, value);
  out += "</DataArray>\n";
}

// A list of integers, `per_line` to a line.
template <typename T>
std::string int_list(const std::vector<T>& v, size_t per_line = 20) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    append_number(s, v[i]);
    s += (i + 1) % per_line == 0 || i + 1 == v.size() ? '\n' : ' ';
  }
  return s;
}

const char* kHeader =
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
    "header_type=\"UInt64\">\n"
    "  <PolyData>\n";
const char* kFooter =
    "    </Piece>\n"
    "  </PolyData>\n"
    "</VTKFile>\n";

void piece_open(std::string& out, size_t points, size_t verts, size_t lines, size_t polys) {
  out += "    <Piece NumberOfPoints=\"";
  append_number(out, points);
  out += "\" NumberOfVerts=\"";
  append_number(out, verts);
  out += "\" NumberOfLines=\"";
  append_number(out, lines);
  out += "\" NumberOfStrips=\"0\" NumberOfPolys=\"";
  append_number(out, polys);
  out += "\">\n";
}

void points_block(std::string& out, const std::string& coordinates) {
  out += "      <Points>\n";
  data_array(out, "Float32", "Points", 3, coordinates);
  out += "      </Points>\n";
}

// A cell block (Verts, Lines or Polys): connectivity and the running end offset of each cell.
void cells_block(std::string& out, const char* tag, const std::vector<int64_t>& connectivity,
                 const std::vector<int64_t>& offsets) {
  out += "      <";
  out += tag;
  out += ">\n";
  data_array(out, "Int64", "connectivity", 1, int_list(connectivity));
  data_array(out, "Int64", "offsets", 1, int_list(offsets));
  out += "      </";
  out += tag;
  out += ">\n";
}

}  // namespace

std::string grains_vtp(const Frame& frame, const VtkFrameFacts& facts) {
  std::string points, velocity, omega, angle;
  std::vector<int32_t> id, contacts, passed, in_arch;
  std::vector<int64_t> connectivity, offsets;
  int64_t n_points = 0;
  for (const GrainState& g : frame.grains) {
    // One grain's outline to a line of points, one grain's velocity to a line.
    for (const Vec2& p : grain_outline(frame.geometry, g.x, g.y, g.angle, kDiskOutlinePoints)) {
      append_number(points, static_cast<float>(p.x));
      points += ' ';
      append_number(points, static_cast<float>(p.y));
      points += " 0 ";
      connectivity.push_back(n_points++);
    }
    points.back() = '\n';
    offsets.push_back(n_points);
    append_number(velocity, static_cast<float>(g.vx));
    velocity += ' ';
    append_number(velocity, static_cast<float>(g.vy));
    velocity += " 0\n";
    append_number(omega, static_cast<float>(g.omega));
    omega += '\n';
    append_number(angle, static_cast<float>(g.angle));
    angle += '\n';
    id.push_back(g.id);
    contacts.push_back(g.contacts);
    passed.push_back(g.passed ? 1 : 0);
    in_arch.push_back(g.in_arch ? 1 : 0);
  }
  std::string out = kHeader;
  out += "    <FieldData>\n";
  field(out, "Float64", "TimeValue", facts.time);
  field(out, "Int64", "step", facts.step);
  field(out, "Int32", "avalanche", frame.avalanche);
  field(out, "Int32", "grains_passed", frame.passed);
  field(out, "Int32", "grains_total", frame.total_grains);
  field(out, "Int32", "clogged", frame.phase == Phase::kClogged ? 1 : 0);
  field(out, "Float64", "aperture", frame.aperture);
  field(out, "Float64", "width", frame.width);
  field(out, "Float64", "grain_size", facts.grain_size);
  out += "    </FieldData>\n";
  piece_open(out, static_cast<size_t>(n_points), 0, 0, frame.grains.size());
  points_block(out, points);
  out += "      <CellData Scalars=\"contacts\" Vectors=\"velocity\">\n";
  data_array(out, "Int32", "id", 1, int_list(id));
  data_array(out, "Float32", "velocity", 3, velocity);
  data_array(out, "Float32", "angular_velocity", 1, omega);
  data_array(out, "Float32", "angle", 1, angle);
  data_array(out, "Int32", "contacts", 1, int_list(contacts));
  data_array(out, "Int32", "passed", 1, int_list(passed));
  data_array(out, "Int32", "in_arch", 1, int_list(in_arch));
  out += "      </CellData>\n";
  cells_block(out, "Polys", connectivity, offsets);
  out += kFooter;
  return out;
}

std::string walls_vtp(const Frame& frame) {
  std::string points;
  std::vector<int64_t> vert_ids, vert_offsets, line_ids, line_offsets;
  std::vector<int32_t> parts;  // verts first, then lines: VTK's order of cell data
  int64_t n = 0;
  auto point = [&](double x, double y) {
    append_number(points, static_cast<float>(x));
    points += ' ';
    append_number(points, static_cast<float>(y));
    points += " 0\n";
    return n++;
  };
  if (frame.aperture_open) {
    const double xc = frame.width / 2, half = frame.aperture / 2;
    for (const double x : {xc - half, xc + half}) {
      vert_ids.push_back(point(x, frame.base_offset));
      vert_offsets.push_back(static_cast<int64_t>(vert_ids.size()));
      parts.push_back(static_cast<int32_t>(VtkWallPart::kApertureEdge));
    }
  }
  for (const Segment& s : frame.walls) {
    line_ids.push_back(point(s.a.x, s.a.y));
    line_ids.push_back(point(s.b.x, s.b.y));
    line_offsets.push_back(static_cast<int64_t>(line_ids.size()));
    // Side walls are vertical, the base's pieces horizontal (silo_world.cpp builds no other).
    const bool vertical = std::abs(s.a.x - s.b.x) < std::abs(s.a.y - s.b.y);
    parts.push_back(static_cast<int32_t>(vertical ? VtkWallPart::kSideWall : VtkWallPart::kBase));
  }
  std::string out = kHeader;
  piece_open(out, static_cast<size_t>(n), vert_offsets.size(), line_offsets.size(), 0);
  points_block(out, points);
  out += "      <CellData Scalars=\"part\">\n";
  data_array(out, "Int32", "part", 1, int_list(parts));
  out += "      </CellData>\n";
  cells_block(out, "Verts", vert_ids, vert_offsets);
  cells_block(out, "Lines", line_ids, line_offsets);
  out += kFooter;
  return out;
}

std::string pvd_collection(const std::vector<PvdEntry>& entries) {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    out += "    <DataSet timestep=\"";
    append_number(out, e.time);
    out += "\" group=\"\" part=\"0\" file=\"";
    out += e.file;  // our own names (step_00001250.vtp): nothing to escape
    out += "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

}  // namespace clogbox
