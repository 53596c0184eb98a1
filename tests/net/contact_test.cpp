// A contact over the real server: the real coxswain-helm's autopilot drives
// boat "red" at 10 kn through a buoy of the course while it runs a drill.
// The buoy is a floating body: it is knocked away (its live pose in the
// State moves off the chart) and comes back; the contact is exactly one
// Event naming who, what, how fast and how hard; the drill counts it.
#include <gtest/gtest.h>

#include <algorithm>

#include "test_server.h"

namespace cox::testing {
namespace {

constexpr const char* kScenario = R"({"name": "one buoy in the way",
  "boats": [{"name": "red", "spawn": {"x_m": 0.0, "y_m": 0.0, "heading_deg": 0.0}}],
  "course": {"buoys": [{"name": "G1", "x_m": -15.0, "y_m": 15.0, "side": "port"},
                       {"name": "G2", "x_m": 15.0, "y_m": 15.0, "side": "starboard"},
                       {"name": "B1", "x_m": 0.5, "y_m": 45.0, "side": "mark"},
                       {"name": "F1", "x_m": -15.0, "y_m": 90.0, "side": "port"},
                       {"name": "F2", "x_m": 15.0, "y_m": 90.0, "side": "starboard"}]},
  "exercise": {"start": "dash",
    "drills": [{"name": "dash", "time_limit_s": 120,
                "gates": [{"name": "start", "between": ["G1", "G2"], "direction_deg": 0},
                          {"name": "finish", "between": ["F1", "F2"], "direction_deg": 0}]}]}})";

class ContactServer : public ServerTest {};

const wire::BuoyPose* Pose(const wire::State& s, const std::string& name) {
  for (const auto& b : s.buoys()) {
    if (b.name() == name) return &b;
  }
  return nullptr;
}

TEST_F(ContactServer, ABuoyHitAt10KnIsOneEventWithSpeedAndImpulseAndCountsInTheDrill) {
  StartServer(4.0);
  wire::Command cmd;
  cmd.mutable_load_scenario()->set_json(kScenario);
  const auto r = Run(cmd);
  ASSERT_TRUE(r.ok()) << r.reason();
  // The buoys float where charted before anyone comes.
  auto calm = instructor_->WaitFor([](const wire::State& s) { return Pose(s, "B1") != nullptr; }, 20.0);
  ASSERT_TRUE(calm);
  ASSERT_EQ(calm->buoys_size(), 5);
  EXPECT_EQ(Pose(*calm, "B1")->index(), 2u);
  EXPECT_LT(Pose(*calm, "B1")->offset_m(), 0.2);
  EXPECT_NEAR(Pose(*calm, "B1")->position_m().x(), 0.5, 0.2);

  // Straight up the middle at 10 kn: through B1 (0.5 m to starboard of the track).
  std::string helm = COXSWAIN_BINARY_DIR "/client/coxswain-helm -q -p ";
  helm.append(std::to_string(server_->port()))
      .append(" -i alice -b red --speed 10 --duration 40 --autopilot 0,200 >/dev/null 2>&1 &");
  ASSERT_EQ(Shell(helm).status, 0);

  // Knocked off its chart position...
  auto knocked = instructor_->WaitFor(
      [](const wire::State& s) { return Pose(s, "B1") && Pose(s, "B1")->offset_m() > 1.0; }, 90.0);
  ASSERT_TRUE(knocked) << "the buoy never moved";
  // ...and the drill counted one buoy contact.
  auto counted = instructor_->WaitFor(
      [](const wire::State& s) {
        for (const auto& d : s.scoreboard()) {
          if (d.boat_name() == "red" && d.buoy_contacts() > 0) return true;
        }
        return false;
      },
      30.0);
  ASSERT_TRUE(counted) << "the drill never counted the contact";
  // Let the episode end and the boat get well past, then count the Events.
  const double t_hit = knocked->sim_time_s();
  // The mooring brings it back.
  auto back = instructor_->WaitFor(
      [](const wire::State& s) { return Pose(s, "B1") && Pose(s, "B1")->offset_m() < 1.0; }, 60.0);
  ASSERT_TRUE(back) << "the buoy never came back to its mooring";
  auto later = AfterSim(std::max(0.0, t_hit + 8.0 - back->sim_time_s()));
  ASSERT_TRUE(later);
  for (const auto& d : later->scoreboard()) {
    if (d.boat_name() == "red") {
      EXPECT_EQ(d.buoy_contacts(), 1u);
    }
  }
  int contacts = 0;
  for (const auto& e : instructor_->TakeEvents()) {
    if (e.what().find("contact") == std::string::npos) continue;
    ++contacts;
    EXPECT_EQ(e.who(), "exercise");
    EXPECT_EQ(e.what(), "buoy contact");
    EXPECT_EQ(e.contact_with(), "B1");
    EXPECT_EQ(e.boat_id(), later->boats(0).id());
    EXPECT_GT(e.relative_speed_mps(), 1.0);
    EXPECT_LT(e.relative_speed_mps(), 6.0);  // 10 kn = 5.1 m/s
    EXPECT_GT(e.impulse_ns(), 50.0);
    EXPECT_GT(e.peak_force_n(), 100.0);
    EXPECT_NEAR(e.sim_time_s(), t_hit, 3.0);
  }
  EXPECT_EQ(contacts, 1);
}

}  // namespace
}  // namespace cox::testing
