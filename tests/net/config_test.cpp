// Server config and scenario files: defaults, overrides, and errors that name the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "app/config.h"
#include "app/scenario.h"

namespace cox::app {
namespace {

TEST(ServerConfig, TheExampleConfigLoads) {
  const ServerConfig c = LoadServerConfig(COXSWAIN_SOURCE_DIR "/deploy/server.json");
  EXPECT_EQ(c.port, 7700);
  EXPECT_DOUBLE_EQ(c.physics_rate_hz, 240);
  EXPECT_DOUBLE_EQ(c.state_rate_hz, 60);
  // Its scenario is found next to it, whatever the working directory.
  EXPECT_EQ(c.scenario, COXSWAIN_SOURCE_DIR "/deploy/scenarios/two_boats.json");
  EXPECT_NO_THROW(LoadScenarioFile(c.scenario));
}

TEST(ServerConfig, BadFieldsAreNamed) {
  auto err = [](const char* text) {
    try {
      ParseServerConfig(nlohmann::json::parse(text), "cfg.json");
    } catch (const ConfigFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(err(R"({"physics_rate_hz": 10})").find("cfg.json: physics_rate_hz: out of range"), std::string::npos);
  EXPECT_NE(err(R"({"prot": 1})").find("prot: unknown field"), std::string::npos);
  EXPECT_NE(err(R"({"port": "x"})").find("port: wrong type"), std::string::npos);
  EXPECT_NE(err(R"({"log_level": "loud"})").find("log_level"), std::string::npos);
  EXPECT_TRUE(err(R"({"time_scale": 4, "instructor_token": "t"})").empty());
  // PostgreSQL by URI only; the password is not repeated.
  EXPECT_EQ(err(R"({"results_url": "mysql://u:pw@h/db"})"),
            "cfg.json: results_url: mysql://u@h/db is not a PostgreSQL URI (postgresql://user@host:port/database)");
  EXPECT_TRUE(err(R"({"results_url": "postgresql://coxswain@db.centre:5432/results"})").empty());
  const ServerConfig pg = ParseServerConfig(
      nlohmann::json::parse(R"({"results_url": "postgresql://u:secret@h/db"})"), "cfg.json");
  EXPECT_EQ(ResultsLocation(pg), "postgresql://u:secret@h/db");  // wins over results_file
  EXPECT_EQ(ServerConfigToJson(pg)["results_url"], "postgresql://u@h/db");
}

TEST(Scenario, TheExampleScenarioLoads) {
  const Scenario s = LoadScenarioFile(COXSWAIN_SOURCE_DIR "/deploy/scenarios/two_boats.json");
  EXPECT_EQ(s.name, "two boats");
  ASSERT_EQ(s.boats.size(), 2u);
  EXPECT_EQ(s.boats[1].def.name, "blue");
  EXPECT_DOUBLE_EQ(s.boats[1].def.spawn.x_m, 20);
  ASSERT_TRUE(s.wind);
  EXPECT_DOUBLE_EQ(s.wind->from_deg, 270);
  ASSERT_TRUE(s.sea);
  EXPECT_EQ(s.sea->swell.size(), 1u);
  ASSERT_EQ(s.traffic.size(), 1u);
  EXPECT_EQ(s.traffic[0].waypoints.size(), 2u);
}

TEST(Scenario, ErrorsNameSourceAndField) {
  auto err = [](const std::string& text) {
    try {
      ParseScenarioText(text, "s.json");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(err(R"({"boats": [{"nam": "x"}]})").find("s.json: boats[0].nam: unknown field"), std::string::npos);
  EXPECT_NE(err(R"({"traffic": [{"name": "t"}]})").find("traffic[0].waypoints"), std::string::npos);
  EXPECT_NE(err(R"({"boats": [{"boat_file": "/no/such.json"}]})").find("boats[0].boat_file"), std::string::npos);
  EXPECT_NE(err("{not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(err(R"({"environment": {"sea": {"swell": [{"height_m": 1}]}}})").find("environment.sea"), std::string::npos);
}

TEST(Scenario, ABadBoatTypeIsRefusedNamingTheScenarioTheBoatFileAndItsField) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("cox-badtype-" + std::to_string(::getpid()));
  fs::create_directories(dir / "boats");
  // The patrol RIB with an engine that cannot idle below its limit.
  nlohmann::json boat;
  std::ifstream(COXSWAIN_SOURCE_DIR "/deploy/boats/patrol870.json") >> boat;
  boat["hull"]["mesh"]["path"] = COXSWAIN_SOURCE_DIR "/deploy/boats/meshes/patrol870.obj";
  boat["engine"]["max_rpm"] = -6300;
  std::ofstream(dir / "boats" / "bad.json") << boat.dump();
  const std::string scenario = (dir / "fleet.json").string();
  std::ofstream(scenario) << R"({"name": "fleet", "boats": [{"name": "red"},
      {"name": "patrol", "boat_file": "boats/bad.json"}]})";
  std::string what;
  try {
    LoadScenarioFile(scenario);
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  EXPECT_EQ(what.rfind(scenario + ": boats[1].boat_file: " + (dir / "boats" / "bad.json").string() + ": engine.max_rpm",
                       0),
            0u)
      << what;
  // The same file with its mesh missing names the mesh.
  boat["engine"]["max_rpm"] = 6300;
  boat["hull"]["mesh"]["path"] = "no_such.obj";
  std::ofstream(dir / "boats" / "bad.json") << boat.dump();
  what.clear();
  try {
    LoadScenarioFile(scenario);
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("boats[1].boat_file"), std::string::npos) << what;
  EXPECT_NE(what.find("hull.mesh.path"), std::string::npos) << what;
  // And the shipped two-type scenario loads, each boat with its own type.
  const Scenario two = LoadScenarioFile(COXSWAIN_SOURCE_DIR "/deploy/scenarios/two_types.json");
  ASSERT_EQ(two.boats.size(), 2u);
  EXPECT_EQ(two.boats[0].def.config.name, "Duarry Brio 620 + Suzuki DF140");
  EXPECT_EQ(two.boats[1].def.config.name, "Patrol RIB 870 + Mercury Verado 350");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cox::app
