// The exercise section of scenario files: the shipped seed 000 drills load,
// and a bad drill field is refused naming the file, the field and the reason.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/scenario.h"

namespace cox::app {
namespace {

constexpr const char* kScenario = COXSWAIN_SOURCE_DIR "/deploy/scenarios/seed000_drills.json";

TEST(Drills, TheShippedSeed000DrillsLoadWithTheirGatesOnTheCorridorBuoys) {
  const Scenario s = LoadScenarioFile(kScenario);
  ASSERT_TRUE(s.exercise);
  EXPECT_EQ(s.course.buoys.size(), 40u);
  std::vector<std::string> names;
  for (const auto& d : s.exercise->drills) names.push_back(d.name);
  EXPECT_EQ(names, (std::vector<std::string>{"free", "turns", "slalom", "acceleration", "cruise", "braking"}));
  const exercise::Drill* slalom = s.exercise->Find("slalom");
  ASSERT_TRUE(slalom);
  ASSERT_EQ(slalom->gates.size(), 7u);
  // P2-P3: the port line (x = -10) between y = 70 and y = 100, passed westward.
  EXPECT_DOUBLE_EQ(slalom->gates[0].a.x_m, -10.0);
  EXPECT_DOUBLE_EQ(slalom->gates[0].a.y_m, 70.0);
  EXPECT_DOUBLE_EQ(slalom->gates[0].b.y_m, 100.0);
  EXPECT_DOUBLE_EQ(slalom->gates[0].direction_deg, 270.0);
  const exercise::Drill* cruise = s.exercise->Find("cruise");
  ASSERT_TRUE(cruise);
  ASSERT_EQ(cruise->windows.size(), 1u);
  EXPECT_EQ(cruise->windows[0].from, 1u);
  EXPECT_EQ(cruise->windows[0].to, 2u);
  EXPECT_EQ(cruise->inside.size(), 4u);
  EXPECT_DOUBLE_EQ(s.exercise->weights.boat_contact, 20.0);
}

/// The refusal for the scenario with `exercise` as its exercise section.
std::string Refusal(const std::string& exercise) {
  const std::string text = R"({"name": "t", "course": {"corridor": {"x_m": 0, "y_m": 40}}, "exercise": )" +
                           exercise + "}";
  try {
    ParseScenarioText(text, "drills.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Drills, ABadDrillFieldIsRefusedByName) {
  const std::string gate = R"({"between": ["P1", "S1"], "direction_deg": 0})";
  EXPECT_EQ(Refusal(R"({"drills": [{"name": "a", "gates": [{"between": ["P1", "X9"], "direction_deg": 0}]}]})"),
            "drills.json: exercise.drills[0].gates[0].between[1]: no buoy named \"X9\" on the course");
  EXPECT_EQ(Refusal(R"({"drills": [{"name": "a", "gates": [{"between": ["P1", "S1"]}]}]})"),
            "drills.json: exercise.drills[0].gates[0].direction_deg: missing: the direction of passage");
  EXPECT_EQ(Refusal(R"({"drills": [{"name": "a", "gates": [{"between": ["P1", "S1"], "direction_deg": 90}]}]})"),
            "drills.json: exercise.drills[0].gates[0].direction_deg: runs along the gate line; it must "
            "cross it (at least 20 degrees off the line)");
  EXPECT_EQ(Refusal(R"({"drills": [{"name": "a", "gates": [)" + gate + R"(], "time_limit_s": -3}]})"),
            "drills.json: exercise.drills[0].time_limit_s: must be a number in [0, 36000]");
  EXPECT_EQ(Refusal(R"({"drills": [{"name": "a", "gates": [)" + gate + R"(], "speed": 3}]})"),
            "drills.json: exercise.drills[0].speed: unknown field");
  EXPECT_EQ(Refusal(R"({"drills": [{"name": "a", "gates": [)" + gate + "," + gate +
                    R"(], "speed_windows": [{"from": 2, "to": 1, "target_kn": 20}]}]})"),
            "drills.json: exercise.drills[0].speed_windows[0].to: must be a gate after \"from\"");
  EXPECT_EQ(Refusal(R"({"drills": [{"name": "a", "gates": []}]})"),
            "drills.json: exercise.drills[0].gates: needs an array of at least one gate");
  EXPECT_EQ(Refusal(R"({"start": "b", "drills": [{"name": "a", "gates": [)" + gate + "]}]}"),
            "drills.json: exercise.start: no drill named \"b\"");
  EXPECT_EQ(Refusal(R"({"weights": {"gate_missed": 500}, "drills": [{"name": "a", "gates": [)" + gate + "]}]}"),
            "drills.json: exercise.weights.gate_missed: must be a number in [0, 100]");
  EXPECT_EQ(Refusal(R"({"drills": [{"name": "a", "gates": [)" + gate + R"(]}, {"name": "a", "gates": [)" + gate +
                    "]}]}"),
            "drills.json: exercise.drills[1].name: two drills named \"a\"");
}

}  // namespace
}  // namespace cox::app
