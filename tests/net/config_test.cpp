// Server config and scenario files: defaults, overrides, and errors that name the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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

}  // namespace
}  // namespace cox::app
