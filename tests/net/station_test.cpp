// The instructor station over the real server on a loopback port (issue 13):
// boats keep their identity across scenario loads and removals (the same name
// gets the same id, and the connected helm steers it again); who joins and
// leaves is an event a late console sees; texts reach only that boat's helm.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <thread>

#include "test_server.h"

namespace cox::testing {
namespace {

class Station : public ServerTest {
 protected:
  /// Drives `t` at full throttle until its boat `name` moves faster than 2 kn
  /// (or `sim_s` pass); returns the speed reached.
  double DriveUntilMoving(client::Connection* t, const std::string& name, double sim_s) {
    double kn = 0;
    auto now = instructor_->WaitState(0);
    const double until = now->sim_time_s() + sim_s;
    instructor_->WaitFor(
        [&](const wire::State& s) {
          t->SendControls(1.0, wire::GEAR_FORWARD, 0);
          if (const auto* b = Boat(s, name)) kn = b->speed_kn();
          return kn > 2.0 || s.sim_time_s() >= until;
        },
        60.0);
    return kn;
  }
};

TEST_F(Station, AScenarioLoadKeepsTheIdAndTheHelmOfABoatOfTheSameName) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}, {"blue", 40, 0, 0}}));
  auto tess = Connect(wire::ROLE_TRAINEE, "tess", "red");
  const uint32_t red = tess->welcome().boat_id();
  // A new scenario lists the boats the other way round, with a third boat:
  // red keeps its id (and so the helm, the channels and the console colour).
  wire::Command load;
  load.mutable_load_scenario()->set_json(
      ScenarioJson({{"green", 0, 80, 0}, {"blue", 40, 0, 0}, {"red", 0, -40, 0}}));
  const auto r = Run(load);
  ASSERT_TRUE(r.ok()) << r.reason();
  ASSERT_EQ(r.boat_ids_size(), 3);
  EXPECT_EQ(r.boat_ids(2), red) << "red got a new id";
  EXPECT_NE(r.boat_ids(0), r.boat_ids(1));
  EXPECT_NE(r.boat_ids(0), red);
  auto st = AfterSim(0.2);
  ASSERT_TRUE(Boat(*st, "red"));
  EXPECT_EQ(Boat(*st, "red")->id(), red);
  EXPECT_EQ(Boat(*st, "red")->owner(), "tess") << "the trainee's claim was dropped";
  // The same connection steers it: no error, and it moves.
  EXPECT_GT(DriveUntilMoving(tess.get(), "red", 20), 2.0);
  for (const auto& e : tess->TakeErrors()) ADD_FAILURE() << "helm got: " << e.reason();
}

TEST_F(Station, ARemovedBoatSpawnedAgainByNameIsSteeredAgainByItsHelm) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  auto tess = Connect(wire::ROLE_TRAINEE, "tess", "red");
  const uint32_t red = tess->welcome().boat_id();
  wire::Command rm;
  rm.mutable_remove_boat()->set_boat_id(red);
  ASSERT_TRUE(Run(rm).ok());
  // While it is gone, controls are refused with a reason.
  tess->SendControls(1, wire::GEAR_FORWARD, 0);
  auto e = tess->WaitError();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code(), wire::ERROR_UNAUTHORISED);
  // Another boat spawned meanwhile never gets red's id...
  wire::Command spawn;
  spawn.mutable_spawn_boat()->set_name("green");
  auto r = Run(spawn);
  ASSERT_TRUE(r.ok()) << r.reason();
  EXPECT_NE(r.boat_ids(0), red);
  // ...red spawned again does, and the connected helm steers it.
  spawn.mutable_spawn_boat()->set_name("red");
  spawn.mutable_spawn_boat()->mutable_spawn()->set_y_m(60);
  r = Run(spawn);
  ASSERT_TRUE(r.ok()) << r.reason();
  EXPECT_EQ(r.boat_ids(0), red);
  tess->TakeErrors();
  EXPECT_GT(DriveUntilMoving(tess.get(), "red", 20), 2.0);
  for (const auto& x : tess->TakeErrors()) ADD_FAILURE() << "helm got: " << x.reason();
}

TEST_F(Station, AParkedClaimEndsWithItsSession) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  uint32_t red = 0;
  std::string key;
  {
    auto tess = Connect(wire::ROLE_TRAINEE, "tess", "red");
    red = tess->welcome().boat_id();
    key = tess->welcome().claim_key();
    wire::Command rm;
    rm.mutable_remove_boat()->set_boat_id(red);
    ASSERT_TRUE(Run(rm).ok());
  }
  // tess left while red was gone: red comes back free for anyone.
  AfterSim(0.1);
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  auto theo = Connect(wire::ROLE_TRAINEE, "theo", "red");
  EXPECT_EQ(theo->welcome().boat_id(), red);
}

TEST_F(Station, JoinsAndLeavesAreEventsAndALateConsoleGetsTheLogSoFar) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}}));
  uint32_t red = 0;
  std::string key;
  {
    auto tess = Connect(wire::ROLE_TRAINEE, "tess", "red");
    red = tess->welcome().boat_id();
    key = tess->welcome().claim_key();
    const auto seen = EventsUntil(instructor_.get(), [](const auto& es) { return Has(es, "joined", "trainee tess"); });
    ASSERT_TRUE(Has(seen, "joined", "trainee tess"));
    for (const auto& e : seen) {
      if (e.what() == "joined" && e.new_value().find("tess") != std::string::npos) {
        EXPECT_EQ(e.boat_id(), red);
        EXPECT_EQ(e.who(), "server");
      }
    }
  }
  auto left = EventsUntil(instructor_.get(), [](const auto& es) { return Has(es, "left", "trainee tess"); });
  EXPECT_TRUE(Has(left, "left", "trainee tess"));
  // A refused Hello is nobody joining or leaving.
  EXPECT_THROW(Connect(wire::ROLE_TRAINEE, "theo", "nosuchboat"), client::ConnectError);
  // The State says the claim waits for a helm that is gone.
  auto st = AfterSim(0.1);
  ASSERT_TRUE(Boat(*st, "red"));
  EXPECT_EQ(Boat(*st, "red")->owner(), "tess");
  EXPECT_FALSE(Boat(*st, "red")->owner_connected());
  // A console that comes now gets what happened before it, in order, then its own join.
  auto late = Connect(wire::ROLE_OBSERVER, "olga");
  const auto got = EventsUntil(late.get(), [](const auto& es) { return Has(es, "joined", "observer olga"); });
  ASSERT_TRUE(Has(got, "joined", "observer olga"));
  EXPECT_TRUE(Has(got, "scenario", "test"));
  EXPECT_TRUE(Has(got, "joined", "trainee tess"));
  EXPECT_TRUE(Has(got, "left", "trainee tess"));
  EXPECT_FALSE(Has(got, "joined", "theo"));
  EXPECT_FALSE(Has(got, "left", "theo"));
  for (size_t i = 1; i < got.size(); ++i) EXPECT_LE(got[i - 1].sim_time_s(), got[i].sim_time_s());
  // A trainee gets no log (it is not a console).
  auto o = Options(wire::ROLE_TRAINEE, "tess");
  o.boat_name = "red";
  o.claim_key = key;  // her helm again (coxswain-helm keeps the key)
  auto tom = std::make_unique<client::Connection>(o);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  for (const auto& e : tom->TakeEvents()) {
    EXPECT_FALSE(e.what() == "left" && e.new_value().find("tess") != std::string::npos)
        << "a trainee got the old log";
  }
}

TEST_F(Station, AnInstructorsTextReachesOnlyThatBoatsHelm) {
  StartServer();
  Load(ScenarioJson({{"red", 0, 0, 0}, {"blue", 40, 0, 0}}));
  auto tess = Connect(wire::ROLE_TRAINEE, "tess", "red");
  auto bob = Connect(wire::ROLE_TRAINEE, "bob", "blue");
  wire::Command cmd;
  cmd.mutable_send_text()->set_boat_id(tess->welcome().boat_id());
  cmd.mutable_send_text()->set_text("Slow down before the gate, then hard to port.");
  const auto r = Run(cmd);
  ASSERT_TRUE(r.ok()) << r.reason();
  std::vector<wire::TextMessage> got;
  for (int i = 0; i < 100 && got.empty(); ++i) {
    got = tess->TakeTextMessages();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].text(), "Slow down before the gate, then hard to port.");
  EXPECT_NE(got[0].from().find("ines"), std::string::npos) << got[0].from();
  EXPECT_EQ(got[0].boat_id(), tess->welcome().boat_id());
  EXPECT_TRUE(bob->TakeTextMessages().empty());
  // Refused, naming why: an empty text, a too long one, a boat nobody steers, no boat.
  cmd.mutable_send_text()->set_text("");
  EXPECT_EQ(Run(cmd).code(), wire::ERROR_OUT_OF_RANGE);
  cmd.mutable_send_text()->set_text(std::string(501, 'x'));
  auto bad = Run(cmd);
  EXPECT_EQ(bad.code(), wire::ERROR_OUT_OF_RANGE);
  EXPECT_NE(bad.reason().find("1..500"), std::string::npos) << bad.reason();
  bob.reset();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  cmd.mutable_send_text()->set_boat_id(2);
  cmd.mutable_send_text()->set_text("hello");
  bad = Run(cmd);
  EXPECT_EQ(bad.code(), wire::ERROR_NOT_FOUND);
  EXPECT_NE(bad.reason().find("no helm is connected"), std::string::npos) << bad.reason();
  cmd.mutable_send_text()->set_boat_id(99);
  EXPECT_EQ(Run(cmd).code(), wire::ERROR_NOT_FOUND);
  // The real CLI, by boat name; the real helm prints it.
  EXPECT_EQ(Shell(InstructorCommand(server_->port(), "message red Come back to the jetty")).status, 0);
  got.clear();
  for (int i = 0; i < 100 && got.empty(); ++i) {
    got = tess->TakeTextMessages();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].text(), "Come back to the jetty");
}

}  // namespace
}  // namespace cox::testing
