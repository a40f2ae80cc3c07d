// The VTK state dumps: the writer's text on a hand-built scene (outlines, offsets, fields, walls,
// the collection), the schedule of a dump on a small silo, and the physics unchanged by dumping.
// tests/cli/test_vtk_dump.py reads real dumps back with VTK itself.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "clogbox/state_dump.h"
#include "clogbox/vtk_files.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

std::string temp_dir(const std::string& name) { return temp_path("dump", name); }

// The text between <DataArray ... Name="name" ...> and </DataArray>, as numbers.
std::vector<double> array_values(const std::string& xml, const std::string& name) {
  const size_t at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const size_t start = xml.find('>', at) + 1, end = xml.find("</DataArray>", start);
  std::istringstream in(xml.substr(start, end - start));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

Frame two_squares() {
  Frame f;
  f.geometry = make_grain_geometry(Shape::kSquare, SizeCriterion::kArea);
  f.width = 10;
  f.aperture = 3;
  f.aperture_open = true;
  f.phase = Phase::kClogged;
  f.passed = 1;
  f.total_grains = 2;
  GrainState a;
  a.id = 4;
  a.x = 5;
  a.y = 1;
  a.angle = 0.5;
  a.vx = 0.25;
  a.vy = -1.5;
  a.omega = 2;
  a.contacts = 3;
  a.in_arch = true;
  GrainState b;
  b.id = 9;
  b.x = 6;
  b.y = -1;
  b.passed = true;
  f.grains = {a, b};
  f.walls = {{{0, 25}, {0, 0}}, {{10, 0}, {10, 25}}, {{0, 0}, {3.5, 0}}, {{6.5, 0}, {10, 0}}};
  return f;
}

}  // namespace

TEST(GrainOutline, PolygonsTurnWithTheGrainAndDisksGetTheirPoints) {
  const GrainGeometry sq = make_grain_geometry(Shape::kSquare, SizeCriterion::kArea);
  const auto v = grain_outline(sq, 1, 2, std::acos(-1.0) / 2, 32);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_NEAR(v[0].x, 1, 1e-12);  // the +x vertex turned a quarter turn points up
  EXPECT_NEAR(v[0].y, 2 + sq.circumradius, 1e-12);
  const GrainGeometry disk = make_grain_geometry(Shape::kDisk, SizeCriterion::kArea);
  const auto d = grain_outline(disk, 0, 0, 0, kDiskOutlinePoints);
  ASSERT_EQ(static_cast<int>(d.size()), kDiskOutlinePoints);
  for (const Vec2& p : d) EXPECT_NEAR(std::hypot(p.x, p.y), 0.5, 1e-12);
}

TEST(VtkFiles, GrainsFileHoldsEachGrainsOutlineAndState) {
  VtkFrameFacts facts;
  facts.time = 0.125;
  facts.step = 156;
  const std::string xml = grains_vtp(two_squares(), facts);
  EXPECT_NE(xml.find("NumberOfPoints=\"8\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPolys=\"2\""), std::string::npos);
  EXPECT_EQ(array_values(xml, "offsets"), (std::vector<double>{4, 8}));
  EXPECT_EQ(array_values(xml, "connectivity").size(), 8u);
  EXPECT_EQ(array_values(xml, "id"), (std::vector<double>{4, 9}));
  EXPECT_EQ(array_values(xml, "velocity"), (std::vector<double>{0.25, -1.5, 0, 0, 0, 0}));
  EXPECT_EQ(array_values(xml, "angular_velocity"), (std::vector<double>{2, 0}));
  EXPECT_EQ(array_values(xml, "contacts"), (std::vector<double>{3, 0}));
  EXPECT_EQ(array_values(xml, "passed"), (std::vector<double>{0, 1}));
  EXPECT_EQ(array_values(xml, "in_arch"), (std::vector<double>{1, 0}));
  EXPECT_EQ(array_values(xml, "TimeValue"), (std::vector<double>{0.125}));
  EXPECT_EQ(array_values(xml, "step"), (std::vector<double>{156}));
  EXPECT_EQ(array_values(xml, "clogged"), (std::vector<double>{1}));
  const std::vector<double> p = array_values(xml, "Points");
  ASSERT_EQ(p.size(), 24u);
  // Every vertex of the first square lies on its circumcircle about (5, 1), in the plane z = 0.
  const double r = two_squares().geometry.circumradius;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(std::hypot(p[3 * i] - 5, p[3 * i + 1] - 1), r, 1e-6);
    EXPECT_EQ(p[3 * i + 2], 0);
  }
}

TEST(VtkFiles, WallsFileHasTheWallsTheBaseAndTheApertureEdges) {
  const std::string xml = walls_vtp(two_squares());
  EXPECT_NE(xml.find("NumberOfVerts=\"2\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfLines=\"4\""), std::string::npos);
  EXPECT_EQ(array_values(xml, "part"), (std::vector<double>{3, 3, 1, 1, 2, 2}));
  const std::vector<double> p = array_values(xml, "Points");
  ASSERT_GE(p.size(), 6u);
  EXPECT_EQ(p[0], 3.5);  // the aperture's edges, D = 3 centred in a silo 10 d wide
  EXPECT_EQ(p[3], 6.5);
}

TEST(VtkFiles, CollectionListsEveryFrameWithItsTime) {
  const std::string pvd = pvd_collection({{0, "step_00000000.vtp"}, {0.5, "step_00000625.vtp"}});
  EXPECT_NE(pvd.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(pvd.find("timestep=\"0\" group=\"\" part=\"0\" file=\"step_00000000.vtp\""),
            std::string::npos);
  EXPECT_NE(pvd.find("timestep=\"0.5\" group=\"\" part=\"0\" file=\"step_00000625.vtp\""),
            std::string::npos);
}

TEST(DumpSchedule, EventsParseAndUnknownOnesAreRefused) {
  DumpSchedule s;
  parse_dump_events("clog,open", s);
  EXPECT_TRUE(s.at_open && s.at_clog && !s.at_end);
  EXPECT_THROW(parse_dump_events("opening", s), std::invalid_argument);
  EXPECT_THROW(parse_dump_events("open,", s), std::invalid_argument);
  EXPECT_EQ(dump_directory_name(Shape::kSquare, 3.5, 2), "square_D3.5_run2");
}

// A dump every K steps and at the clog, on a small silo: the frames are steps 0, K, 2K, ... and
// the clog's last step, their files exist, and the avalanche is the one run without a dump.
TEST(StateDump, FramesFollowTheScheduleAndThePhysicsIsUnchanged) {
  const Config c = small_silo(Shape::kSquare, 2.5);
  const Packing packing = settle_packing(c, 3);
  const RunResult plain = discharge_packing(c, packing, 3);
  ASSERT_EQ(plain.outcome, Outcome::kClogged);
  const std::string dir = temp_dir("schedule");
  std::filesystem::remove_all(dir);
  DumpSchedule schedule;
  schedule.every = 500;
  schedule.at_clog = true;
  StateDump dump(dir, schedule);
  const RunResult dumped = discharge_packing(c, packing, 3, &dump);
  EXPECT_EQ(dumped.state_hash, plain.state_hash);
  EXPECT_EQ(dumped.s, plain.s);
  const auto& frames = dump.frames();
  const int64_t last = plain.discharge_steps;
  ASSERT_EQ(static_cast<int64_t>(frames.size()), last / 500 + 1 + (last % 500 != 0));
  for (size_t i = 0; i + 1 < frames.size(); ++i)
    EXPECT_NEAR(frames[i].time, static_cast<double>(i) * 500 * c.dt(), 1e-12);
  EXPECT_NEAR(frames.back().time, static_cast<double>(last) * c.dt(), 1e-12);
  for (const PvdEntry& e : frames) EXPECT_TRUE(std::filesystem::exists(dir + "/" + e.file));
  EXPECT_TRUE(std::filesystem::exists(dir + "/walls.vtp"));
  const std::string xml = slurp(dir + "/step_" + std::string(8 - std::to_string(last).size(), '0') +
                                std::to_string(last) + ".vtp");
  std::vector<double> arch = array_values(xml, "in_arch");
  EXPECT_EQ(std::count(arch.begin(), arch.end(), 1.0), static_cast<long>(plain.arch.grains.size()));
  std::filesystem::remove_all(dir);
}
