// `clogbox run`, --help, config files and flags: run the binary and check what it prints.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_helpers.h"
#include "clogbox/config_io.h"
#include "clogbox/simulation.h"

using namespace clitest;

TEST(CliRun, PrintsOneAvalancheAsJson) {
  const Output o =
      run(concat({"run", "--shape", "square", "--aperture", "2.5", "--seed", "7"}, tiny_silo()));
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);  // throws (fails the test) if not valid JSON
  EXPECT_EQ(j.at("configuration").at("shape"), "square");
  EXPECT_EQ(j.at("configuration").at("aperture"), 2.5);
  EXPECT_EQ(j.at("configuration").at("grains"), 60);
  EXPECT_EQ(j.at("seed"), 7);
  const std::string outcome = j.at("outcome");
  EXPECT_TRUE(outcome == "clogged" || outcome == "discharged") << outcome;
  EXPECT_GE(j.at("s").get<int>(), 0);
  EXPECT_LE(j.at("s").get<int>(), 60);
  EXPECT_EQ(j.at("s").get<int>() + j.at("remaining").get<int>(), 60);
  if (outcome == "clogged") {
    EXPECT_GT(j.at("arch").at("size").get<int>(), 0);
  }
  EXPECT_GT(j.at("timings").at("wall_s").get<double>(), 0);
  EXPECT_TRUE(j.at("state_hash").is_string());
}

TEST(CliRun, SameSeedSameAvalanche) {
  const auto args =
      concat({"run", "--shape", "disk", "--aperture", "3", "--seed", "3"}, tiny_silo());
  const auto a = nlohmann::json::parse(run(args).out);
  const auto b = nlohmann::json::parse(run(args).out);
  EXPECT_EQ(a.at("state_hash"), b.at("state_hash"));
  EXPECT_EQ(a.at("s"), b.at("s"));
}

TEST(CliRun, RunIndexGivesTheBatchSeed) {
  const Output o = run(
      concat({"run", "--seed", "5", "--run-index", "3", "--shape", "triangle", "--aperture", "3"},
             tiny_silo()));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(nlohmann::json::parse(o.out).at("seed").get<uint64_t>(),
            clogbox::derive_run_seed(5, clogbox::Shape::kTriangle, 3));
}

TEST(CliRun, ConfigFileWithFlagsOverridingIt) {
  TempDir dir("config");
  std::ofstream(dir / "c.json") << R"({"grains": 60, "width": 8, "height": 12,
    "clog-timeout": 0.5, "shape": "pentagon", "friction": 0.3, "seed": 9})";
  const Output o = run({"run", "--config", dir / "c.json", "--friction", "0.4", "--aperture", "3"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("configuration").at("shape"), "pentagon");  // from the file
  EXPECT_EQ(j.at("configuration").at("friction"), 0.4);      // the flag wins
  EXPECT_EQ(j.at("seed"), 9);
}

TEST(CliRun, HelpListsEveryConfigFlag) {
  for (const char* cmd : {"run", "batch"}) {
    const Output o = run({cmd, "--help"});
    ASSERT_EQ(o.code, 0);
    for (const auto& f : clogbox::config_fields())
      EXPECT_NE(o.out.find("--" + f.name), std::string::npos) << cmd << " --" << f.name;
    EXPECT_NE(o.out.find("--config"), std::string::npos);
  }
  for (const char* cmd : {"stats", "batch"}) {
    const Output o = run({cmd, "--help"});
    EXPECT_EQ(o.code, 0);
    EXPECT_NE(o.out.find("--N"), std::string::npos) << cmd;
  }
  const Output top = run({"--help"});
  EXPECT_EQ(top.code, 0);
  for (const char* cmd : {"run", "batch", "stats"}) EXPECT_NE(top.out.find(cmd), std::string::npos);
}
